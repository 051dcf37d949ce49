//! The static description of an FMU: its variables, units and capabilities.
//!
//! This module is plain data with no dependency beyond `core`, because `build.rs` compiles
//! it too (through `#[path]`) to write `modelDescription.xml` from the very tables the FMU
//! reads and writes at run time. One table entry per variable is the only place where a
//! variable's name, value reference, causality, unit, start value and description are written.

/// FMI 2.0 causality of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the user before (or, if tunable, during) the simulation.
    Parameter,
    /// Set by the master at communication points.
    Input,
    /// Computed by the FMU and read by the master.
    Output,
    /// Internal value exposed for inspection only.
    Local,
}

/// FMI 2.0 variability of a variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization.
    Fixed,
    /// May change at communication points (tunable parameters).
    Tunable,
    /// Changes only at communication points (Integer and Boolean signals).
    Discrete,
    /// Real signal of a continuous-time system.
    Continuous,
}

/// FMI 2.0 `initial` attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    /// The start value is used as is.
    Exact,
    /// The FMU computes the value from other variables.
    Calculated,
}

/// Type and start value of a variable.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    /// Real variable, with its start value if it has one.
    Real(Option<f64>),
    /// Integer variable, with its start value if it has one.
    Integer(Option<i32>),
    /// Boolean variable, with its start value if it has one.
    Boolean(Option<bool>),
}

/// The base type of a variable, as the FMI functions `fmi2{Get,Set}{Real,Integer,Boolean}` see it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    /// `fmi2Real`
    Real,
    /// `fmi2Integer`
    Integer,
    /// `fmi2Boolean`
    Boolean,
}

/// How an output depends on the FMU's inputs (FMI 2.0 `ModelStructure/Outputs/Unknown`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dependencies {
    /// Depends on no input at the same communication point (no direct feedthrough).
    None,
    /// Depends directly on exactly these inputs, by value reference.
    On(&'static [u32]),
    /// Depends directly on every input of the FMU.
    AllInputs,
}

/// One row of a model's variable table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    /// Name, unique within the FMU.
    pub name: &'static str,
    /// Value reference, unique within the base type.
    pub vr: u32,
    /// FMI causality.
    pub causality: Causality,
    /// FMI variability.
    pub variability: Variability,
    /// Type and start value.
    pub start: Start,
    /// Unit name from [`UNITS`] (Real only).
    pub unit: Option<&'static str>,
    /// Smallest accepted value (Real and Integer); values below are refused by `fmi2Set*`.
    pub min: Option<f64>,
    /// Largest accepted value (Real and Integer); values above are refused by `fmi2Set*`.
    pub max: Option<f64>,
    /// What the variable means, written into the model description.
    pub description: &'static str,
    /// Direct dependencies of an output on inputs.
    pub dependencies: Dependencies,
}

impl Variable {
    const fn base(
        name: &'static str,
        vr: u32,
        causality: Causality,
        variability: Variability,
        start: Start,
        unit: Option<&'static str>,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            vr,
            causality,
            variability,
            start,
            unit,
            min: None,
            max: None,
            description,
            dependencies: Dependencies::None,
        }
    }

    /// A continuous Real input with its start value.
    pub const fn real_input(
        vr: u32,
        name: &'static str,
        unit: &'static str,
        start: f64,
        description: &'static str,
    ) -> Self {
        Self::base(
            name,
            vr,
            Causality::Input,
            Variability::Continuous,
            Start::Real(Some(start)),
            Some(unit),
            description,
        )
    }

    /// A continuous Real output computed by the FMU.
    pub const fn real_output(
        vr: u32,
        name: &'static str,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        Self::base(
            name,
            vr,
            Causality::Output,
            Variability::Continuous,
            Start::Real(None),
            Some(unit),
            description,
        )
    }

    /// A Real parameter, fixed after initialization.
    pub const fn real_parameter(
        vr: u32,
        name: &'static str,
        unit: &'static str,
        start: f64,
        description: &'static str,
    ) -> Self {
        Self::base(
            name,
            vr,
            Causality::Parameter,
            Variability::Fixed,
            Start::Real(Some(start)),
            Some(unit),
            description,
        )
    }

    /// An Integer parameter, fixed after initialization.
    pub const fn integer_parameter(
        vr: u32,
        name: &'static str,
        start: i32,
        description: &'static str,
    ) -> Self {
        Self::base(
            name,
            vr,
            Causality::Parameter,
            Variability::Fixed,
            Start::Integer(Some(start)),
            None,
            description,
        )
    }

    /// A Boolean parameter, fixed after initialization.
    pub const fn boolean_parameter(
        vr: u32,
        name: &'static str,
        start: bool,
        description: &'static str,
    ) -> Self {
        Self::base(
            name,
            vr,
            Causality::Parameter,
            Variability::Fixed,
            Start::Boolean(Some(start)),
            None,
            description,
        )
    }

    /// The same variable, tunable at communication points.
    pub const fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    /// The same variable with an accepted range `[min, max]` (either may be infinite).
    pub const fn range(mut self, min: f64, max: f64) -> Self {
        self.min = if min.is_finite() { Some(min) } else { None };
        self.max = if max.is_finite() { Some(max) } else { None };
        self
    }

    /// The same output, depending directly on the given inputs.
    pub const fn depends_on(mut self, inputs: &'static [u32]) -> Self {
        self.dependencies = Dependencies::On(inputs);
        self
    }

    /// The same output, depending directly on every input.
    pub const fn depends_on_all_inputs(mut self) -> Self {
        self.dependencies = Dependencies::AllInputs;
        self
    }

    /// The base type of the variable.
    pub const fn base_type(&self) -> BaseType {
        match self.start {
            Start::Real(_) => BaseType::Real,
            Start::Integer(_) => BaseType::Integer,
            Start::Boolean(_) => BaseType::Boolean,
        }
    }

    /// The FMI `initial` attribute implied by causality (FMI 2.0 table of combinations).
    pub const fn initial(&self) -> Option<Initial> {
        match self.causality {
            Causality::Parameter => Some(Initial::Exact),
            Causality::Output | Causality::Local => Some(Initial::Calculated),
            Causality::Input => None,
        }
    }
}

/// A unit and its exponents of SI base units (FMI 2.0 `UnitDefinitions/Unit/BaseUnit`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UnitDefinition {
    /// Unit name as variables refer to it.
    pub name: &'static str,
    /// Exponent of kg.
    pub kg: i8,
    /// Exponent of m.
    pub m: i8,
    /// Exponent of s.
    pub s: i8,
    /// Exponent of rad.
    pub rad: i8,
}

const fn unit(name: &'static str, kg: i8, m: i8, s: i8, rad: i8) -> UnitDefinition {
    UnitDefinition {
        name,
        kg,
        m,
        s,
        rad,
    }
}

/// Every unit used by the project's FMUs. A model description lists the ones it uses.
pub const UNITS: &[UnitDefinition] = &[
    unit("1", 0, 0, 0, 0),
    unit("s", 0, 0, 1, 0),
    unit("1/s", 0, 0, -1, 0),
    unit("kg", 1, 0, 0, 0),
    unit("m", 0, 1, 0, 0),
    unit("m/s", 0, 1, -1, 0),
    unit("m/s2", 0, 1, -2, 0),
    unit("N", 1, 1, -2, 0),
    unit("kg.m2", 1, 2, 0, 0),
    unit("rad", 0, 0, 0, 1),
    unit("rad/s", 0, 0, -1, 1),
    unit("rad/s2", 0, 0, -2, 1),
    unit("%", 0, 0, 0, 0),
];

/// The log categories every FMU of the project declares, with their descriptions.
pub const LOG_CATEGORIES: &[(&str, &str)] = &[
    (
        "logStatusWarning",
        "Messages reported with status fmi2Warning",
    ),
    (
        "logStatusDiscard",
        "Messages reported with status fmi2Discard",
    ),
    ("logStatusError", "Messages reported with status fmi2Error"),
    ("logStatusFatal", "Messages reported with status fmi2Fatal"),
    (
        "logEvents",
        "Initialization, disturbance onset and other events",
    ),
    (
        "logAll",
        "Every call of an fmi2 function, with its arguments",
    ),
];

/// Everything the model description says about one FMU beyond its variables.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelInfo {
    /// `modelName` and `modelIdentifier` (the shared library is `<identifier>.so`).
    pub identifier: &'static str,
    /// One-line description.
    pub description: &'static str,
    /// The variable table.
    pub variables: &'static [Variable],
    /// Default experiment: start, stop and communication step size, in seconds.
    pub default_experiment: (f64, f64, f64),
}

impl ModelInfo {
    /// The table row with value reference `vr` of base type `base_type`.
    ///
    /// Value references are the rows' positions in the table (checked by each model's tests),
    /// so the look-up is an index, not a search: it sits on the path of every `fmi2Get*`.
    pub fn variable(&self, base_type: BaseType, vr: u32) -> Option<&'static Variable> {
        let variables: &'static [Variable] = self.variables;
        variables
            .get(vr as usize)
            .filter(|v| v.vr == vr && v.base_type() == base_type)
    }
}
