//! [`CoSimUnit`] over the `fmi` crate's FMI 3.0 co-simulation import.
//!
//! rust-fmi 0.8.0 reads the `<BaseUnit>` exponents of kelvin and ampere as
//! attributes `k` and `a`, and refuses unknown attributes, so it rejects
//! every FMI 3.0 model description that defines a unit with kelvin in it the
//! standard's way (`K="1"`, fmi3Unit.xsd). [`import`] therefore unpacks the
//! archive itself and hands the crate the description with those two
//! attribute names in lower case; everything else is the crate's own import.

use crate::unit::CoSimUnit;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::instance::InstanceCS;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use std::collections::HashMap;
use std::path::Path;

/// The model description with `<BaseUnit K=".." A="..">` spelled as rust-fmi 0.8.0 reads it.
pub fn with_crate_base_unit_spelling(xml: &str) -> String {
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    while let Some(start) = rest.find("<BaseUnit") {
        let end = start + rest[start..].find('>').unwrap_or(rest.len() - start);
        out.push_str(&rest[..start]);
        out.push_str(&rest[start..end].replace(" K=\"", " k=\"").replace(" A=\"", " a=\""));
        rest = &rest[end..];
    }
    out.push_str(rest);
    out
}

/// The crate's FMI 3.0 import of the archive `fmu` (see the module documentation).
pub fn import(fmu: &Path) -> Result<Fmi3Import, String> {
    let context = |e: &dyn std::fmt::Display| format!("{}: {e}", fmu.display());
    let file = std::fs::File::open(fmu).map_err(|e| context(&e))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| context(&e))?;
    let directory = tempfile::Builder::new()
        .prefix("hexa-airship-fmi3")
        .tempdir()
        .map_err(|e| context(&e))?;
    archive.extract(directory.path()).map_err(|e| context(&e))?;
    let xml = std::fs::read_to_string(directory.path().join("modelDescription.xml")).map_err(|e| context(&e))?;
    Fmi3Import::new(directory, &with_crate_base_unit_spelling(&xml)).map_err(|e| context(&e))
}

/// An FMI 3.0 co-simulation instance, instantiated and initialized at t = 0.
pub struct Fmi3Unit {
    // Field order: the instance is freed before the import that holds its library.
    instance: InstanceCS,
    refs: HashMap<String, u32>,
    _import: Fmi3Import,
}

impl Fmi3Unit {
    /// Imports the archive `fmu`, instantiates it as `name` and initializes it.
    pub fn start(fmu: &Path, name: &str) -> Result<Self, String> {
        let import = import(fmu)?;
        let refs = import
            .model_description()
            .model_variables
            .iter_abstract()
            .map(|v| (v.name().to_owned(), v.value_reference()))
            .collect();
        let mut instance = import
            .instantiate_cs(name, false, false, false, false, &[])
            .map_err(|e| format!("fmi3InstantiateCoSimulation {name}: {e}"))?;
        instance
            .enter_initialization_mode(None, 0.0, None)
            .map_err(|e| format!("fmi3EnterInitializationMode {name}: {e}"))?;
        instance
            .exit_initialization_mode()
            .map_err(|e| format!("fmi3ExitInitializationMode {name}: {e}"))?;
        Ok(Self {
            instance,
            refs,
            _import: import,
        })
    }
}

/// [`crate::flights::Start`] for FMI 3.0.
pub fn start(fmu: &Path, name: &str) -> Result<Box<dyn CoSimUnit>, String> {
    Ok(Box::new(Fmi3Unit::start(fmu, name)?))
}

impl CoSimUnit for Fmi3Unit {
    fn value_reference(&self, name: &str) -> Result<u32, String> {
        self.refs
            .get(name)
            .copied()
            .ok_or_else(|| format!("no variable {name}"))
    }

    fn get_real(&mut self, refs: &[u32]) -> Result<Vec<f64>, String> {
        let mut values = vec![0.0; refs.len()];
        self.instance
            .get_float64(refs, &mut values)
            .map_err(|e| format!("fmi3GetFloat64: {e}"))?;
        Ok(values)
    }

    fn set_real(&mut self, refs: &[u32], values: &[f64]) -> Result<(), String> {
        self.instance
            .set_float64(refs, values)
            .map(|_| ())
            .map_err(|e| format!("fmi3SetFloat64: {e}"))
    }

    fn do_step(&mut self, t_s: f64, dt_s: f64) -> Result<(), String> {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
        self.instance
            .do_step(t_s, dt_s, true, &mut event, &mut terminate, &mut early, &mut last)
            .map_err(|e| format!("fmi3DoStep at t = {t_s} s: {e}"))?;
        if terminate || early || last != t_s + dt_s {
            return Err(format!(
                "fmi3DoStep at t = {t_s} s: terminate = {terminate}, early return = {early}, last time {last} s"
            ));
        }
        Ok(())
    }
}

impl Drop for Fmi3Unit {
    fn drop(&mut self) {
        // fmi3FreeInstance is the crate's Drop of the instance; terminate first.
        let _ = self.instance.terminate();
    }
}

#[cfg(test)]
mod tests {
    use super::with_crate_base_unit_spelling;

    #[test]
    fn only_the_base_unit_exponents_are_respelled() {
        let xml = r#"<Unit name="K"><BaseUnit K="1"/></Unit><Float64 name="K" A="2"/><BaseUnit kg="1" A="-1" K="2"/>"#;
        assert_eq!(
            with_crate_base_unit_spelling(xml),
            r#"<Unit name="K"><BaseUnit k="1"/></Unit><Float64 name="K" A="2"/><BaseUnit kg="1" a="-1" k="2"/>"#
        );
    }
}
