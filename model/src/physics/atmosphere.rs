//! Ambient densities from the ideal gas law (56).

use crate::params::{Ambient, VehicleParams};

/// Air and helium densities, kg/m^3.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Densities {
    /// Air density `rho_air`, kg/m^3.
    pub air_kg_m3: f64,
    /// Helium density `rho_helium`, kg/m^3.
    pub helium_kg_m3: f64,
}

impl Densities {
    /// `rho_q = p / (R_q T)` (56), with air and helium at the same T and p.
    pub fn of(ambient: &Ambient, vehicle: &VehicleParams) -> Self {
        let p_over_t = ambient.pressure_pa / ambient.temperature_k;
        Self {
            air_kg_m3: p_over_t / vehicle.r_air_j_kg_k,
            helium_kg_m3: p_over_t / vehicle.r_helium_j_kg_k,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nominal_densities_match_model_md() {
        let rho = Densities::of(&Ambient::NOMINAL, &VehicleParams::default());
        // docs/model.md section 2: 1.2047 and 0.166414 kg/m^3 (the paper rounds
        // them to 1.204 and 0.1664).
        assert!((rho.air_kg_m3 - 1.2047).abs() < 5e-5, "{rho:?}");
        assert!((rho.helium_kg_m3 - 0.16641).abs() < 5e-6, "{rho:?}");
    }

    #[test]
    fn density_scales_with_p_over_t() {
        let v = VehicleParams::default();
        let hot_thin = Ambient {
            temperature_k: 313.15,
            pressure_pa: 0.7739 * 101_325.0,
        };
        let ratio = Densities::of(&hot_thin, &v).air_kg_m3 / Densities::of(&Ambient::NOMINAL, &v).air_kg_m3;
        assert!((ratio - 0.7739 * 293.15 / 313.15).abs() < 1e-14);
    }
}
