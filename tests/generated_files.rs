//! The committed generated files (modelDescription/*.xml, modelDescription/fmi3/*.xml,
//! docs/interface.md) are what the code
//! generates, and every unit of the shipped models is mapped. The generic XML and packaging
//! tests, on the test models, are in crates/fmi23-export/tests/xml_and_package.rs.

use quadrotor_fmu::fmi::test_models::TEST_MODELS;
use quadrotor_fmu::fmi::units;

/// The committed files must be what the code generates: FMI 2.0 in modelDescription/, FMI 3.0
/// in modelDescription/fmi3/.
#[test]
fn committed_model_descriptions_are_up_to_date() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription");
    for entry in quadrotor_fmu::MODELS {
        for (dir, generate) in [
            (dir.to_owned(), entry.model_description),
            (format!("{dir}/fmi3"), entry.model_description3),
        ] {
            let path = format!("{dir}/{}.xml", entry.model_identifier);
            let generated = generate().expect("generate");
            let committed = std::fs::read_to_string(&path).unwrap_or_default();
            assert!(
                committed == generated,
                "{path} differs from the generated XML; regenerate with `make xml`"
            );
        }
    }
}

/// The committed interface table in docs/ must be what the code generates.
#[test]
fn committed_interface_table_is_up_to_date() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/interface.md");
    let generated = quadrotor_fmu::interface_markdown().expect("generate");
    let committed = std::fs::read_to_string(path).unwrap_or_default();
    assert!(
        committed == generated,
        "{path} differs from the generated table; regenerate with `make xml`"
    );
}

/// Every unit used by any model has a base-unit mapping.
#[test]
fn every_unit_is_mapped() {
    for entry in quadrotor_fmu::MODELS.iter().chain(TEST_MODELS) {
        (entry.model_description)().unwrap_or_else(|e| panic!("{}: {e}", entry.model_identifier));
        (entry.model_description3)().unwrap_or_else(|e| panic!("{}: {e}", entry.model_identifier));
        (entry.documentation)().unwrap_or_else(|e| panic!("{}: {e}", entry.model_identifier));
    }
    assert!(units::base_unit("parsec").is_err());
}
