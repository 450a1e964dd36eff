//! The two flights of the nominal mission, for either FMI version's units.

use crate::coupling::{self, Coupling};
use crate::master;
use crate::nominal::{self, Trajectory, Version};
use crate::unit::CoSimUnit;
use std::collections::BTreeMap;
use std::path::Path;

/// Imports, instantiates and initializes an FMU archive as the named instance.
pub type Start = fn(&Path, &str) -> Result<Box<dyn CoSimUnit>, String>;

/// The plant + controller pair, coupled as `modelDescription/connections.json` declares.
pub fn pair(start: Start, version: Version) -> Result<Trajectory, String> {
    let pair = coupling::pair()?;
    let mut units = BTreeMap::new();
    for (name, model) in &pair.instances {
        units.insert(name.clone(), start(&nominal::fmu_path(model, version), name)?);
    }
    let plant = pair
        .instances
        .iter()
        .find(|(_, model)| model.as_str() == nominal::PLANT)
        .map(|(name, _)| name.clone())
        .ok_or("no plant in the coupling")?;
    master::fly(units, &pair, &plant)
}

/// `HexaAirship` alone.
pub fn closed_loop(start: Start, version: Version) -> Result<Trajectory, String> {
    let name = "airship".to_string();
    let alone = Coupling {
        instances: BTreeMap::from([(name.clone(), nominal::CLOSED_LOOP.to_string())]),
        connections: Vec::new(),
    };
    let units = BTreeMap::from([(
        name.clone(),
        start(&nominal::fmu_path(nominal::CLOSED_LOOP, version), &name)?,
    )]);
    master::fly(units, &alone, &name)
}
