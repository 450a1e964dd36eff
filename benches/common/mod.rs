//! Code shared by the bench scenes and the instruction-count driver.

pub mod fmu_driver;
