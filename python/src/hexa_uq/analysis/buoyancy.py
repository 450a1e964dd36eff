"""The static hold-altitude offset of docs/model.md section 9, with every
constant read from the FMUs' declared start values.

With the plant at (T, p) and the controller at its own (T_c, p_c), a hold
settles where the position law (33) makes up the difference in net lift:
offset = dF / (m_c K1_33), dF = (plant lift - weight) - (controller's lift -
weight), lift - weight = V g p/(R_air T) - (m_t + V p/(R_helium T)) g (7), (56),
m_c = m_t + V p_c/(R_helium T_c)."""

from __future__ import annotations

from dataclasses import dataclass

from ..flight import Ambient
from ..fmu.archive import FmuArchive


@dataclass(frozen=True)
class Buoyancy:
    """Balloon volume V (m3), gravity g (m/s2), empty mass m_t (kg), gas constants (J/(kg K))."""

    volume_m3: float
    gravity_m_s2: float
    empty_mass_kg: float
    r_air_j_kg_k: float
    r_helium_j_kg_k: float

    @classmethod
    def of(cls, fmu: FmuArchive) -> Buoyancy:
        return cls(*(fmu.start_real(n) for n in ("V", "g", "m_t", "R_air", "R_helium")))

    def mass_kg(self, ambient: Ambient) -> float:
        """m_t + V rho_helium."""
        rho_helium = ambient.pressure_pa / (self.r_helium_j_kg_k * ambient.temperature_k)
        return self.empty_mass_kg + self.volume_m3 * rho_helium

    def net_lift_n(self, ambient: Ambient) -> float:
        """Aerostatic lift minus weight, N (negative: the rotors carry the rest)."""
        rho_air = ambient.pressure_pa / (self.r_air_j_kg_k * ambient.temperature_k)
        return self.volume_m3 * self.gravity_m_s2 * rho_air - self.mass_kg(ambient) * self.gravity_m_s2


@dataclass(frozen=True)
class HoldOffsetModel:
    plant: Buoyancy
    controller: Buoyancy  # the controller's design model
    k1_z_per_s2: float  # K1_33
    controller_nominal: Ambient  # T_nom, p_nom

    @classmethod
    def of(cls, plant: FmuArchive, controller: FmuArchive) -> HoldOffsetModel:
        nominal = Ambient(controller.start_real("T_nom"), controller.start_real("p_nom"))
        return cls(Buoyancy.of(plant), Buoyancy.of(controller), controller.start_real("K1[3]"), nominal)

    def offset_m(self, plant_ambient: Ambient, controller_ambient: Ambient | None = None) -> float:
        """Static altitude offset at a hold, m (controller at T_nom, p_nom unless given)."""
        assumed = controller_ambient if controller_ambient is not None else self.controller_nominal
        d_f = self.plant.net_lift_n(plant_ambient) - self.controller.net_lift_n(assumed)
        return d_f / (self.controller.mass_kg(assumed) * self.k1_z_per_s2)
