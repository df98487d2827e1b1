//! The FMI 3.0 co-simulation `modelDescription.xml`, generated from the same variable table as
//! the FMI 2.0 one ([`crate::xml`]), whose decisions it keeps: causality, variability,
//! `initial`, start values, units, descriptions and `<ModelStructure>` dependencies.
//!
//! What FMI 3.0 changes: `instantiationToken` (= `M::GUID`) instead of `guid`; typed variable
//! elements (`Real` → `<Float64>`, `Integer` → `<Int32>`, `Boolean` → `<Boolean>`); one
//! variable with `causality="independent"`, [`TIME_NAME`], at value reference
//! [`time_value_reference`] (the first after the table's, which are `0..N`), listed first;
//! `<ModelStructure>` lists `<Output>` and `<InitialUnknown>` by value reference, with
//! `dependencies` as value references and a `dependenciesKind` of `dependent` for each (both
//! empty for an unknown that depends on nothing, as FMI 2.0's `dependencies=""`).
//!
//! [`time_value_reference`] is compiled without feature `tools` too, for the C API; the XML
//! generator needs `tools`.

use super::model::Model;

/// The name of the independent variable (simulation time).
pub const TIME_NAME: &str = "time";

/// The value reference of the independent variable [`TIME_NAME`] of model `M` in FMI 3.0: the
/// number of variables in its table (whose value references are `0..N`).
pub fn time_value_reference<M: Model>() -> u32 {
    // The table's capacity (`table::MAX_VARIABLES`) is far below u32::MAX.
    u32::try_from(M::variables().len()).unwrap_or(u32::MAX)
}

#[cfg(feature = "tools")]
pub use generate::model_description3;

#[cfg(feature = "tools")]
mod generate {
    use super::{time_value_reference, TIME_NAME};
    use crate::model::{Access, Model, Variable};
    use crate::xml::{
        check_table, default_experiment, log_categories, number_list, root_attributes, start_value,
        state_of, structure, table_units, type_attributes, unit_definitions, variable_attributes,
        Structure, Xml, XmlError,
    };

    /// The unit of [`TIME_NAME`], declared in `<UnitDefinitions>` whether or not the table uses it.
    const TIME_UNIT: &str = "s";

    /// The FMI 3.0 element of a variable's type.
    fn type_element<M>(a: &Access<M>) -> &'static str {
        match a {
            Access::Real { .. } => "Float64",
            Access::Integer { .. } => "Int32",
            Access::Boolean { .. } => "Boolean",
        }
    }

    /// The FMI 3.0 `modelDescription.xml` of model `M` (deterministic: no generation date).
    pub fn model_description3<M: Model>() -> Result<String, XmlError> {
        check_table::<M>()?;
        let vars: &[Variable<M>] = M::variables();
        if vars.iter().any(|v| v.name == TIME_NAME) {
            return Err(XmlError(format!(
                "{}: {TIME_NAME}: the name of FMI 3.0's independent variable",
                M::MODEL_IDENTIFIER
            )));
        }
        let default = M::default();
        let mut x = Xml::new();
        x.decl()?;
        x.start(
            "fmiModelDescription",
            &root_attributes::<M>("3.0", "instantiationToken"),
        )?;
        if !M::CONTINUOUS_STATES.is_empty() {
            x.empty(
                "ModelExchange",
                &[
                    ("modelIdentifier", M::MODEL_IDENTIFIER),
                    ("canGetAndSetFMUState", "true"),
                    ("canSerializeFMUState", "true"),
                    ("providesDirectionalDerivatives", "false"),
                    ("providesAdjointDerivatives", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("needsExecutionTool", "false"),
                    ("needsCompletedIntegratorStep", "false"),
                ],
            )?;
        }
        x.empty(
            "CoSimulation",
            &[
                ("modelIdentifier", M::MODEL_IDENTIFIER),
                ("canHandleVariableCommunicationStepSize", "true"),
                ("canGetAndSetFMUState", "true"),
                ("canSerializeFMUState", "true"),
                ("providesDirectionalDerivatives", "false"),
                ("providesAdjointDerivatives", "false"),
                ("hasEventMode", "false"),
                ("providesIntermediateUpdate", "false"),
                ("canReturnEarlyAfterIntermediateUpdate", "false"),
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("needsExecutionTool", "false"),
            ],
        )?;
        let mut units = table_units(vars);
        if let Err(at) = units.binary_search(&TIME_UNIT) {
            units.insert(at, TIME_UNIT);
        }
        unit_definitions(&mut x, &units)?;
        // Units reach the variables through a type per unit (`declaredType`), as the Reference
        // FMUs write them, rather than a `unit` attribute on each variable: both are FMI 3.0, and
        // rust-fmi's importer (the `fmi` crate, 0.8) refuses the attribute form.
        x.start("TypeDefinitions", &[])?;
        for u in &units {
            x.empty("Float64Type", &[("name", u), ("unit", u)])?;
        }
        x.end("TypeDefinitions")?;
        log_categories(&mut x, "fmi3")?;
        default_experiment(&mut x)?;

        x.start("ModelVariables", &[])?;
        let time_vr = time_value_reference::<M>().to_string();
        x.empty(
            "Float64",
            &[
                ("name", TIME_NAME),
                ("valueReference", &time_vr),
                ("causality", "independent"),
                ("variability", "continuous"),
                ("description", "Simulation time"),
                ("declaredType", TIME_UNIT),
            ],
        )?;
        for v in vars {
            let vr = v.vr.to_string();
            let start = start_value(v, &default);
            let mut attrs = variable_attributes(v, &vr);
            attrs.extend(
                type_attributes(v, &start)
                    .into_iter()
                    .map(|(k, val)| (if k == "unit" { "declaredType" } else { k }, val)),
            );
            let state = state_of(vars, v, M::CONTINUOUS_STATES).map(|i| vars[i].vr.to_string());
            if let Some(state) = &state {
                attrs.push(("derivative", state));
            }

            x.empty(type_element(&v.access), &attrs)?;
        }
        x.end("ModelVariables")?;

        // Value references instead of FMI 2.0's 1-based indices; ContinuousStateDerivative only
        // for a Model Exchange model, no EventIndicator (no event indicators, no event mode).
        let Structure {
            outputs,
            derivatives,
            initial_unknowns,
        } = structure::<M>();
        x.start("ModelStructure", &[])?;
        for (list, element) in [
            (outputs, "Output"),
            (derivatives, "ContinuousStateDerivative"),
            (initial_unknowns, "InitialUnknown"),
        ] {
            for u in list {
                let vr = vars[u.index].vr.to_string();
                let deps = number_list(u.dependencies.iter().map(|&i| vars[i].vr as usize));
                let kinds = vec!["dependent"; u.dependencies.len()].join(" ");
                x.empty(
                    element,
                    &[
                        ("valueReference", &vr),
                        ("dependencies", &deps),
                        ("dependenciesKind", &kinds),
                    ],
                )?;
            }
        }
        x.end("ModelStructure")?;
        x.end("fmiModelDescription")?;
        x.finish()
    }
}

#[cfg(all(test, feature = "tools", feature = "test-models"))]
mod tests {
    use std::collections::HashMap;

    use super::{model_description3, time_value_reference};
    use crate::test_models::{Echo, Integrator};
    use crate::testing::{xml_elements, xml_find as find};
    use crate::xml::model_description;

    fn elements(xml: &str) -> Vec<(String, HashMap<String, String>)> {
        xml_elements(xml).expect("well-formed XML")
    }

    /// `(valueReference, dependencies, dependenciesKind)` of the `element`s of ModelStructure.
    fn structure<'a>(
        els: &'a [(String, HashMap<String, String>)],
        element: &str,
    ) -> Vec<(&'a str, &'a str, &'a str)> {
        find(els, element)
            .into_iter()
            .map(|a| {
                (
                    a["valueReference"].as_str(),
                    a["dependencies"].as_str(),
                    a["dependenciesKind"].as_str(),
                )
            })
            .collect()
    }

    #[test]
    fn root_co_simulation_and_time() {
        let x = model_description3::<Integrator>().unwrap();
        assert_eq!(
            x,
            model_description3::<Integrator>().unwrap(),
            "deterministic"
        );
        assert!(!x.contains("generationDateAndTime"));
        let els = elements(&x);
        let root = find(&els, "fmiModelDescription")[0];
        assert_eq!(root["fmiVersion"], "3.0");
        assert_eq!(
            root["instantiationToken"],
            "{5a1f0e2c-0000-4000-8000-000000000001}"
        );
        assert_eq!(root["modelName"], "TestIntegrator");
        assert!(!root.contains_key("guid") && !root.contains_key("numberOfEventIndicators"));
        let cs = find(&els, "CoSimulation")[0];
        assert_eq!(cs["modelIdentifier"], "TestIntegrator");
        assert_eq!(cs["canGetAndSetFMUState"], "true");
        assert_eq!(cs["hasEventMode"], "false");
        // The time variable comes first, after the table's value references 0..=10.
        assert_eq!(time_value_reference::<Integrator>(), 11);
        let vars = find(&els, "ModelVariables");
        assert_eq!(vars.len(), 1);
        let (first, attrs) = &els[els.iter().position(|(n, _)| n == "ModelVariables").unwrap() + 1];
        assert_eq!(first, "Float64");
        for (k, v) in [
            ("name", "time"),
            ("valueReference", "11"),
            ("causality", "independent"),
            ("variability", "continuous"),
            ("declaredType", "s"),
        ] {
            assert_eq!(attrs[k], v, "{k}");
        }
        assert!(!attrs.contains_key("unit"), "units come through the types");
        assert!(!attrs.contains_key("start") && !attrs.contains_key("initial"));
        // Its unit is declared although the table has no "s"; log categories name fmi3.
        let units: Vec<&str> = find(&els, "Unit")
            .iter()
            .map(|a| a["name"].as_str())
            .collect();
        assert_eq!(units, ["1", "m", "m/s", "s"]);
        // One Float64Type per unit, named after it, carrying it.
        let types: Vec<(&str, &str)> = find(&els, "Float64Type")
            .iter()
            .map(|a| (a["name"].as_str(), a["unit"].as_str()))
            .collect();
        assert_eq!(types, [("1", "1"), ("m", "m"), ("m/s", "m/s"), ("s", "s")]);
        let cats = find(&els, "Category");
        assert!(cats
            .iter()
            .any(|c| c["description"] == "Function calls returning fmi3Error"));
        assert!(!x.contains("returning fmi2"));
    }

    #[test]
    fn variables_keep_the_fmi2_decisions() {
        let x = model_description3::<Integrator>().unwrap();
        let els = elements(&x);
        let floats = find(&els, "Float64");
        assert_eq!(floats.len(), 1 + 7, "time and the table's Reals");
        let u = floats[1];
        assert_eq!(
            (
                &*u["name"],
                &*u["causality"],
                &*u["start"],
                &*u["declaredType"]
            ),
            ("u", "input", "1", "m/s")
        );
        assert!(!u.contains_key("initial"));
        assert_eq!(floats[2]["initial"], "calculated");
        assert!(!floats[2].contains_key("start"), "outputs have no start");
        let mode = find(&els, "Int32")[0];
        assert_eq!((&*mode["name"], &*mode["start"]), ("mode", "1"));
        let booleans = find(&els, "Boolean");
        assert_eq!(booleans[0]["name"], "test.panic_in_step");
        assert_eq!(booleans[0]["start"], "false");
        assert_eq!(booleans[0]["initial"], "exact");
        assert!(
            !booleans[0].contains_key("description"),
            "empty description omitted"
        );
        // The same variables, attributes and order as the FMI 2.0 description.
        let fmi2 = elements(&model_description::<Integrator>().unwrap());
        let scalar = find(&fmi2, "ScalarVariable");
        let typed: Vec<_> = els
            .iter()
            .skip_while(|(n, _)| n != "ModelVariables")
            .skip(2)
            .take_while(|(n, _)| n != "ModelStructure")
            .map(|(_, a)| a)
            .collect();
        assert_eq!(typed.len(), scalar.len());
        for (v3, v2) in typed.iter().zip(scalar) {
            for k in [
                "name",
                "valueReference",
                "causality",
                "variability",
                "initial",
            ] {
                assert_eq!(v3.get(k), v2.get(k), "{k} of {}", v2["name"]);
            }
        }
    }

    #[test]
    fn model_structure_in_value_references() {
        let els = elements(&model_description3::<Integrator>().unwrap());
        // y (1) depends on nothing, ky (7) on u (0), steps (8) on nothing.
        assert_eq!(
            structure(&els, "Output"),
            [("1", "", ""), ("7", "0", "dependent"), ("8", "", "")]
        );
        // y = y0 (3), ky = k·u (2, 0) unless test.nan_output (6), steps = 0, two_k = 2k (2).
        assert_eq!(
            structure(&els, "InitialUnknown"),
            [
                ("1", "3", "dependent"),
                ("7", "0 2 6", "dependent dependent dependent"),
                ("8", "", ""),
                ("9", "2", "dependent"),
            ]
        );
        let echo = elements(&model_description3::<Echo>().unwrap());
        let deps: Vec<&str> = structure(&echo, "Output").iter().map(|o| o.1).collect();
        assert_eq!(deps, ["0", "1", "2"]);
        assert!(find(&echo, "Int32")
            .iter()
            .all(|v| !v.contains_key("declaredType")));
    }
}
