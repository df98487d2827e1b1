//! Building a variable table with value references assigned in declaration order
//! (`variables()[i].vr == i`), so each variable is written exactly once.

use crate::fmi::model::{Access, Causality, Dependencies, Variability, Variable};

/// Accumulates variables; `vr` is the position in the table.
pub struct Table<M: 'static> {
    vars: Vec<Variable<M>>,
}

impl<M: 'static> Default for Table<M> {
    fn default() -> Self {
        Self { vars: Vec::new() }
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
            Dependencies::NoInputs,
            Access::Real {
                get,
                set: Some(set),
            },
        )
    }

    /// A continuous Real output.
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

    /// A Real parameter (`fixed` or `tunable`).
    pub fn real(
        &mut self,
        name: &'static str,
        variability: Variability,
        unit: Option<&'static str>,
        description: &'static str,
        get: fn(&M) -> f64,
        set: fn(&mut M, f64),
    ) -> u32 {
        self.push(
            name,
            Causality::Parameter,
            variability,
            unit,
            description,
            Dependencies::NoInputs,
            Access::Real {
                get,
                set: Some(set),
            },
        )
    }

    /// An Integer parameter.
    pub fn integer(
        &mut self,
        name: &'static str,
        variability: Variability,
        description: &'static str,
        get: fn(&M) -> i32,
        set: fn(&mut M, i32),
    ) -> u32 {
        self.push(
            name,
            Causality::Parameter,
            variability,
            None,
            description,
            Dependencies::NoInputs,
            Access::Integer {
                get,
                set: Some(set),
            },
        )
    }

    /// A Boolean parameter.
    pub fn boolean(
        &mut self,
        name: &'static str,
        variability: Variability,
        description: &'static str,
        get: fn(&M) -> bool,
        set: fn(&mut M, bool),
    ) -> u32 {
        self.push(
            name,
            Causality::Parameter,
            variability,
            None,
            description,
            Dependencies::NoInputs,
            Access::Boolean {
                get,
                set: Some(set),
            },
        )
    }

    pub fn finish(self) -> Vec<Variable<M>> {
        self.vars
    }
}
