//! Unit definitions for `modelDescription.xml`: SI base-unit exponents and
//! display units (FMI 2.0 section 2.2.2). `display = factor * value + offset`.

/// A display unit of a unit.
pub struct DisplayUnit {
    /// Its name.
    pub name: &'static str,
    /// `factor` in `display = factor * value + offset`.
    pub factor: f64,
    /// `offset` in `display = factor * value + offset`.
    pub offset: f64,
}

/// A unit with its SI base-unit exponents (kg, m, s, K, rad) and display units.
pub struct UnitDef {
    /// Unit name as used in the variables' `unit` attribute.
    pub name: &'static str,
    /// Exponents of kg, m, s, K, rad.
    pub base: [i32; 5],
    /// Display units.
    pub display: &'static [DisplayUnit],
}

const DEG: DisplayUnit = DisplayUnit {
    name: "deg",
    factor: 180.0 / std::f64::consts::PI,
    offset: 0.0,
};

/// Every unit the models use.
pub const UNITS: &[UnitDef] = &[
    UnitDef {
        name: "1",
        base: [0, 0, 0, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "m",
        base: [0, 1, 0, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "m/s",
        base: [0, 1, -1, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "m/s2",
        base: [0, 1, -2, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "m3",
        base: [0, 3, 0, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "rad",
        base: [0, 0, 0, 0, 1],
        display: &[DEG],
    },
    UnitDef {
        name: "rad/s",
        base: [0, 0, -1, 0, 1],
        display: &[DisplayUnit {
            name: "rpm",
            factor: 30.0 / std::f64::consts::PI,
            offset: 0.0,
        }],
    },
    UnitDef {
        name: "rad/s2",
        base: [0, 0, -2, 0, 1],
        display: &[],
    },
    UnitDef {
        name: "s",
        base: [0, 0, 1, 0, 0],
        display: &[DisplayUnit {
            name: "ms",
            factor: 1e3,
            offset: 0.0,
        }],
    },
    UnitDef {
        name: "1/s",
        base: [0, 0, -1, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "1/s2",
        base: [0, 0, -2, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "kg",
        base: [1, 0, 0, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "kg.m2",
        base: [1, 2, 0, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "kg/m3",
        base: [1, -3, 0, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "N",
        base: [1, 1, -2, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "N.m",
        base: [1, 2, -2, 0, 0],
        display: &[],
    },
    UnitDef {
        name: "N.s2/rad2",
        base: [1, 1, 0, 0, -2],
        display: &[],
    },
    UnitDef {
        name: "N.m.s2/rad2",
        base: [1, 2, 0, 0, -2],
        display: &[],
    },
    UnitDef {
        name: "J/(kg.K)",
        base: [0, 2, -2, -1, 0],
        display: &[],
    },
    UnitDef {
        name: "K",
        base: [0, 0, 0, 1, 0],
        display: &[DisplayUnit {
            name: "degC",
            factor: 1.0,
            offset: -273.15,
        }],
    },
    UnitDef {
        name: "Pa",
        base: [1, -1, -2, 0, 0],
        display: &[
            DisplayUnit {
                name: "atm",
                factor: 1.0 / 101_325.0,
                offset: 0.0,
            },
            DisplayUnit {
                name: "kPa",
                factor: 1e-3,
                offset: 0.0,
            },
        ],
    },
];

/// The definition of `name`, if the table has it.
pub fn find(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|u| u.name == name)
}
