//! Building a variable table with value references assigned in declaration order
//! (`variables()[i].vr == i`), so each variable is written exactly once.

use arrayvec::ArrayVec;

use crate::model::{Access, Causality, Dependencies, Names, Variability, Variable};

/// The most variables a model may declare.
pub const MAX_VARIABLES: usize = 256;

/// A finished table: fixed-capacity storage, kept in a `static` by each model, so the library
/// holds no heap memory of its own (a host that unloads it leaks nothing).
pub type Variables<M> = ArrayVec<Variable<M>, MAX_VARIABLES>;

/// Accumulates variables; `vr` is the position in the table.
pub struct Table<M: 'static> {
    vars: Variables<M>,
}

impl<M: 'static> Default for Table<M> {
    fn default() -> Self {
        Self {
            vars: ArrayVec::new(),
        }
    }
}

impl<M: 'static> Table<M> {
    #[allow(clippy::too_many_arguments)]
    fn push(
        &mut self,
        name: &'static str,
        causality: Causality,
        variability: Variability,
        unit: Option<&'static str>,
        description: &'static str,
        dependencies: Dependencies,
        access: Access<M>,
    ) -> u32 {
        let vr = self.vars.len() as u32;
        self.vars.push(Variable {
            vr,
            name,
            causality,
            variability,
            unit,
            description,
            dependencies,
            access,
        });
        vr
    }

    /// A continuous Real input.
    pub fn input(
        &mut self,
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        get: fn(&M) -> f64,
        set: fn(&mut M, f64),
    ) -> u32 {
        self.push(
            name,
            Causality::Input,
            Variability::Continuous,
            Some(unit),
            description,
            Dependencies::NONE,
            Access::Real {
                get,
                set: Some(set),
            },
        )
    }

    /// A continuous Real output; `dependencies`: the inputs it depends on at communication
    /// points and the knowns it depends on in Initialization Mode.
    pub fn output(
        &mut self,
        name: &'static str,
        unit: Option<&'static str>,
        description: &'static str,
        dependencies: Dependencies,
        get: fn(&M) -> f64,
    ) -> u32 {
        self.push(
            name,
            Causality::Output,
            Variability::Continuous,
            unit,
            description,
            dependencies,
            Access::Real { get, set: None },
        )
    }

    /// A parameter (`fixed` or `tunable`); see the [`real!`](crate::real!), [`integer!`](crate::integer!) and [`boolean!`](crate::boolean!)
    /// macros, which build `access` from one field path.
    pub fn parameter(
        &mut self,
        name: &'static str,
        variability: Variability,
        unit: Option<&'static str>,
        description: &'static str,
        access: Access<M>,
    ) -> u32 {
        self.push(
            name,
            Causality::Parameter,
            variability,
            unit,
            description,
            Dependencies::NONE,
            access,
        )
    }

    /// A calculated parameter (`fixed` or `tunable`): read only, computed from the parameters
    /// `depends_on` (its `<InitialUnknowns>` dependencies).
    pub fn calculated_parameter(
        &mut self,
        name: &'static str,
        variability: Variability,
        unit: Option<&'static str>,
        description: &'static str,
        depends_on: Names,
        get: fn(&M) -> f64,
    ) -> u32 {
        self.push(
            name,
            Causality::CalculatedParameter,
            variability,
            unit,
            description,
            Dependencies {
                step: &[],
                init: depends_on,
            },
            Access::Real { get, set: None },
        )
    }

    /// The derivative of a continuous state (Model Exchange): a continuous Real local, read
    /// only. `dependencies.step`: the inputs and states it depends on (ModelStructure
    /// `<Derivatives>`); `dependencies.init`: the inputs and parameters it depends on in
    /// Initialization Mode. The state it belongs to is named in
    /// [`Model::CONTINUOUS_STATES`](crate::model::Model::CONTINUOUS_STATES).
    pub fn derivative(
        &mut self,
        name: &'static str,
        unit: Option<&'static str>,
        description: &'static str,
        dependencies: Dependencies,
        get: fn(&M) -> f64,
    ) -> u32 {
        self.push(
            name,
            Causality::Local,
            Variability::Continuous,
            unit,
            description,
            dependencies,
            Access::Real { get, set: None },
        )
    }

    pub fn finish(self) -> Variables<M> {
        self.vars
    }
}

/// `input!(t, name, unit, description; field.path)`: a continuous Real input stored at
/// `m.field.path`.
#[macro_export]
macro_rules! input {
    ($t:ident, $name:expr, $unit:expr, $what:expr; $($field:tt)+) => {
        $t.input($name, $unit, $what, |m| m.$($field)+, |m, v| m.$($field)+ = v)
    };
}

/// `real!(t, name, variability, unit, description; field.path)`: a Real parameter stored at
/// `m.field.path`, named once, with its getter and setter generated from the one path.
#[macro_export]
macro_rules! real {
    ($t:ident, $name:expr, $var:expr, $unit:expr, $what:expr; $($field:tt)+) => {
        $t.parameter($name, $var, $unit, $what, $crate::model::Access::Real {
            get: |m| m.$($field)+,
            set: Some(|m, v| m.$($field)+ = v),
        })
    };
}

/// `integer!(t, name, variability, description; field.path)`: as [`real!`](crate::real!) for an Integer.
#[macro_export]
macro_rules! integer {
    ($t:ident, $name:expr, $var:expr, $what:expr; $($field:tt)+) => {
        $t.parameter($name, $var, None, $what, $crate::model::Access::Integer {
            get: |m| m.$($field)+,
            set: Some(|m, v| m.$($field)+ = v),
        })
    };
}

/// `boolean!(t, name, variability, description; field.path)`: as [`real!`](crate::real!) for a Boolean.
#[macro_export]
macro_rules! boolean {
    ($t:ident, $name:expr, $var:expr, $what:expr; $($field:tt)+) => {
        $t.parameter($name, $var, None, $what, $crate::model::Access::Boolean {
            get: |m| m.$($field)+,
            set: Some(|m, v| m.$($field)+ = v),
        })
    };
}
