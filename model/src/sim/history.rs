//! Recorded time histories of a closed-loop run, with CSV output.

use crate::frames::Euler123;
use nalgebra::{Vector3, Vector6};
use std::io::{self, Write};

/// One recorded instant. Commands are those applied from `time_s` on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub time_s: f64,
    /// Position `r_G`, m.
    pub position_m: Vector3<f64>,
    /// Velocity `v_G`, m/s.
    pub velocity_m_s: Vector3<f64>,
    /// 1-2-3 Euler angles, rad.
    pub euler: Euler123,
    /// Body rate `Omega`, rad/s.
    pub body_rate_rad_s: Vector3<f64>,
    /// Rotor speeds, rad/s.
    pub rotor_speed_rad_s: Vector6<f64>,
    /// Rotor speed commands, rad/s.
    pub rotor_speed_cmd_rad_s: Vector6<f64>,
    /// Force command `Fbar_G` in `S_G`, N.
    pub force_cmd_g_n: Vector3<f64>,
    /// Force magnitude command `Fbar_c`, N.
    pub force_magnitude_cmd_n: f64,
    /// Torque command `Tbar_c`, N m.
    pub torque_cmd_b_n_m: Vector3<f64>,
    /// Position reference `rbar`, m.
    pub reference_m: Vector3<f64>,
    /// Aerostatic lift `F_b`, N.
    pub lift_n: f64,
}

/// A time history: samples in increasing time.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    /// The samples.
    pub samples: Vec<Sample>,
}

/// CSV column names, in the order [`History::write_csv`] writes them.
pub const CSV_COLUMNS: &[&str] = &[
    "time_s",
    "r1_m",
    "r2_m",
    "r3_m",
    "v1_m_s",
    "v2_m_s",
    "v3_m_s",
    "phi_rad",
    "theta_rad",
    "psi_rad",
    "Omega1_rad_s",
    "Omega2_rad_s",
    "Omega3_rad_s",
    "omega1_rad_s",
    "omega2_rad_s",
    "omega3_rad_s",
    "omega4_rad_s",
    "omega5_rad_s",
    "omega6_rad_s",
    "omega_cmd1_rad_s",
    "omega_cmd2_rad_s",
    "omega_cmd3_rad_s",
    "omega_cmd4_rad_s",
    "omega_cmd5_rad_s",
    "omega_cmd6_rad_s",
    "F_cmd1_N",
    "F_cmd2_N",
    "F_cmd3_N",
    "F_cmd_N",
    "T_cmd1_N_m",
    "T_cmd2_N_m",
    "T_cmd3_N_m",
    "r_ref1_m",
    "r_ref2_m",
    "r_ref3_m",
    "F_b_N",
];

impl History {
    /// Writes the history as CSV with a header of [`CSV_COLUMNS`], full precision.
    pub fn write_csv(&self, mut out: impl Write) -> io::Result<()> {
        writeln!(out, "{}", CSV_COLUMNS.join(","))?;
        for s in &self.samples {
            let mut row: Vec<f64> = vec![s.time_s];
            row.extend(s.position_m.iter());
            row.extend(s.velocity_m_s.iter());
            row.extend(s.euler.to_array());
            row.extend(s.body_rate_rad_s.iter());
            row.extend(s.rotor_speed_rad_s.iter());
            row.extend(s.rotor_speed_cmd_rad_s.iter());
            row.extend(s.force_cmd_g_n.iter());
            row.push(s.force_magnitude_cmd_n);
            row.extend(s.torque_cmd_b_n_m.iter());
            row.extend(s.reference_m.iter());
            row.push(s.lift_n);
            let text: Vec<String> = row.iter().map(|x| format!("{x:e}")).collect();
            writeln!(out, "{}", text.join(","))?;
        }
        Ok(())
    }

    /// The sample closest to `time_s`.
    pub fn at(&self, time_s: f64) -> Option<&Sample> {
        self.samples
            .iter()
            .min_by(|a, b| (a.time_s - time_s).abs().total_cmp(&(b.time_s - time_s).abs()))
    }
}
