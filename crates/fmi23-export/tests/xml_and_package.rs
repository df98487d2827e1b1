//! modelDescription.xml / documentation generation and deterministic FMU packaging, on the
//! test models.

use fmi23_export::package::{entry_names, fmu_archive};
use fmi23_export::test_models::{Echo, Integrator, TEST_MODELS};
use fmi23_export::testing::{xml_elements, xml_find as find, Element};
use fmi23_export::{doc, units, xml, ModelEntry};

/// Every unit used by the test models has a base-unit mapping; an unknown unit is an error.
#[test]
fn every_unit_is_mapped() {
    for entry in TEST_MODELS {
        (entry.model_description)().unwrap_or_else(|e| panic!("{}: {e}", entry.model_identifier));
        (entry.documentation)().unwrap_or_else(|e| panic!("{}: {e}", entry.model_identifier));
    }
    assert!(units::base_unit("parsec").is_err());
}

fn elements(xml: &str) -> Vec<Element> {
    xml_elements(xml).expect("well-formed XML")
}

#[test]
fn integrator_model_description() {
    let x = xml::model_description::<Integrator>().unwrap();
    assert_eq!(
        x,
        xml::model_description::<Integrator>().unwrap(),
        "deterministic"
    );
    assert!(!x.contains("generationDateAndTime"));
    let els = elements(&x);
    let root = find(&els, "fmiModelDescription")[0];
    assert_eq!(root["fmiVersion"], "2.0");
    assert_eq!(root["guid"], "{5a1f0e2c-0000-4000-8000-000000000001}");
    assert_eq!(root["variableNamingConvention"], "structured");
    assert_eq!(root["numberOfEventIndicators"], "0");
    let cs = find(&els, "CoSimulation")[0];
    assert_eq!(cs["modelIdentifier"], "TestIntegrator");
    for (k, v) in [
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("providesDirectionalDerivative", "false"),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
    ] {
        assert_eq!(cs[k], v, "{k}");
    }
    let de = find(&els, "DefaultExperiment")[0];
    assert_eq!(
        (&*de["startTime"], &*de["stopTime"], &*de["stepSize"]),
        ("0", "40", "0.001")
    );
    let units: Vec<&str> = find(&els, "Unit")
        .iter()
        .map(|a| a["name"].as_str())
        .collect();
    assert_eq!(units, ["1", "m", "m/s"]);
    let base = find(&els, "BaseUnit");
    assert_eq!(base[1]["m"], "1");
    assert_eq!((&*base[1]["m"], &*base[1]["s"]), ("1", "-1"));
    let cats: Vec<&str> = find(&els, "Category")
        .iter()
        .map(|a| a["name"].as_str())
        .collect();
    for c in [
        "logStatusWarning",
        "logStatusDiscard",
        "logStatusError",
        "logStatusFatal",
        "logAll",
    ] {
        assert!(cats.contains(&c), "{c}");
    }
    let sv = find(&els, "ScalarVariable");
    assert_eq!(sv.len(), 11);
    for (i, v) in sv.iter().enumerate() {
        assert_eq!(v["valueReference"], i.to_string());
    }
    assert_eq!(sv[0]["causality"], "input");
    assert!(!sv[0].contains_key("initial"));
    assert_eq!(sv[2]["initial"], "exact");
    assert_eq!(sv[1]["initial"], "calculated");
    assert_eq!(sv[9]["causality"], "calculatedParameter");
    assert!(
        !sv[5].contains_key("description"),
        "empty description omitted"
    );
    let reals = find(&els, "Real");
    assert_eq!(reals[0]["start"], "1"); // u
    assert_eq!(reals[0]["unit"], "m/s");
    assert!(!reals[1].contains_key("start"), "outputs have no start");
    assert_eq!(find(&els, "Integer")[0]["start"], "1"); // mode
    assert_eq!(find(&els, "Boolean")[0]["start"], "false");
    // ModelStructure: y (index 2) NoInputs -> "", ky (8) AllInputs -> "1", steps (9) -> ""
    let unknowns = find(&els, "Unknown");
    let outputs: Vec<(&str, &str)> = unknowns[..3]
        .iter()
        .map(|a| (a["index"].as_str(), a["dependencies"].as_str()))
        .collect();
    assert_eq!(outputs, [("2", ""), ("8", "1"), ("9", "")]);
    // InitialUnknowns: y = y0 (4), ky = k*u (3, 1) unless test.nan_output (7), steps = 0,
    // two_k = 2k (3); always with the attribute (absent would mean "all knowns").
    let initial: Vec<(&str, &str)> = unknowns[3..]
        .iter()
        .map(|a| (a["index"].as_str(), a["dependencies"].as_str()))
        .collect();
    assert_eq!(
        initial,
        [("2", "4"), ("8", "1 3 7"), ("9", ""), ("10", "3")]
    );
    assert!(!x.contains("<Derivatives"), "no continuous states declared");
}

/// A dependency that names no variable, or one of the wrong kind, is refused when the XML is
/// generated.
#[test]
fn wrong_dependencies_are_refused() {
    use fmi23_export::model::Variable;
    use fmi23_export::model::{Access, Causality as C, Dependencies, Names, Variability as V};
    struct M(f64);
    let var = |vr, name, causality, variability, step: Names, init: Names| Variable::<M> {
        vr,
        name,
        causality,
        variability,
        unit: None,
        description: "",
        dependencies: Dependencies { step, init },
        access: Access::Real {
            get: |m| m.0,
            set: Some(|m, v| m.0 = v),
        },
    };
    let check = |causality, step: Names, init: Names| {
        let vars = [
            var(0, "u", C::Input, V::Continuous, &[], &[]),
            var(1, "p", C::Parameter, V::Fixed, &[], &[]),
            var(2, "y", C::Output, V::Continuous, &[], &[]),
            var(3, "w", causality, V::Fixed, step, init),
        ];
        xml::check_dependencies(&vars, &vars[3], &[]).map_err(|e| e.0)
    };
    let output = |step, init| {
        let vars = [
            var(0, "u", C::Input, V::Continuous, &[], &[]),
            var(1, "p", C::Parameter, V::Fixed, &[], &[]),
            var(2, "y", C::Output, V::Continuous, &[], &[]),
            var(3, "w", C::Output, V::Continuous, step, init),
        ];
        xml::check_dependencies(&vars, &vars[3], &[]).map_err(|e| e.0)
    };
    assert_eq!(output(&[&["u"]], &[&["u", "p"]]), Ok(()));
    assert_eq!(
        output(&[&["p"]], &[]),
        Err("w: dependency p is not an input".into())
    );
    assert_eq!(
        output(&[&["v"]], &[]),
        Err("w: dependency v is not a variable".into())
    );
    assert_eq!(
        output(&[], &[&["y"]]),
        Err("w: initialization dependency y is neither an input nor a variable with initial = exact".into())
    );
    assert_eq!(check(C::CalculatedParameter, &[], &[&["p"]]), Ok(()));
    assert_eq!(
        check(C::CalculatedParameter, &[], &[&["u"]]),
        Err("w: initialization dependency u of a calculated parameter is not a parameter".into())
    );
    assert_eq!(
        check(C::Parameter, &[], &[&["p"]]),
        Err("w: only initial unknowns have dependencies in Initialization Mode".into())
    );
    assert_eq!(
        check(C::CalculatedParameter, &[&["u"]], &[]),
        Err(
            "w: only outputs and state derivatives have dependencies at communication points"
                .into()
        )
    );
    // A state derivative (Model Exchange): inputs and states at communication points, knowns in
    // Initialization Mode; neither a parameter nor an output that is not a state.
    let derivative = |step, init| {
        use fmi23_export::model::ContinuousState;
        let vars = [
            var(0, "u", C::Input, V::Continuous, &[], &[]),
            var(1, "p", C::Parameter, V::Fixed, &[], &[]),
            var(2, "y", C::Output, V::Continuous, &[], &[]),
            var(3, "w", C::Local, V::Continuous, step, init),
            var(4, "x", C::Output, V::Continuous, &[], &[]),
        ];
        let states = [ContinuousState {
            state: "x",
            derivative: "w",
        }];
        xml::check_dependencies(&vars, &vars[3], &states).map_err(|e| e.0)
    };
    assert_eq!(derivative(&[&["u", "x"]], &[&["u", "p"]]), Ok(()));
    assert_eq!(
        derivative(&[&["p"]], &[]),
        Err("w: dependency p is neither an input nor a state".into())
    );
    assert_eq!(
        derivative(&[&["y"]], &[]),
        Err("w: dependency y is neither an input nor a state".into())
    );
    assert_eq!(
        derivative(&[], &[&["y"]]),
        Err("w: initialization dependency y is neither an input nor a variable with initial = exact".into())
    );
    // Without the state the local is no derivative, and has no dependencies at all.
    assert_eq!(
        check(C::Local, &[&["u"]], &[]),
        Err(
            "w: only outputs and state derivatives have dependencies at communication points"
                .into()
        )
    );
}

#[test]
fn echo_dependencies_and_no_empty_containers() {
    let x = xml::model_description::<Echo>().unwrap();
    let els = elements(&x);
    let deps: Vec<&str> = find(&els, "Unknown")[..3]
        .iter()
        .map(|a| a["dependencies"].as_str())
        .collect();
    assert_eq!(deps, ["1", "2", "3"]);
    for empty in [
        "<UnitDefinitions/>",
        "<Outputs/>",
        "<InitialUnknowns/>",
        "<LogCategories/>",
        "=\"\" ",
    ] {
        assert!(!x.contains(empty) || empty == "=\"\" ", "{empty}");
    }
}

#[test]
fn documentation_lists_the_variables() {
    let html = doc::documentation::<Integrator>().unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    for needle in [
        "<td>ky</td>",
        "<td>m/s</td>",
        "<td>calculatedParameter</td>",
        "<td></td>",
    ] {
        assert!(html.contains(needle), "{needle}");
    }
    assert!(!html.contains("<td/>"));
}

fn entry() -> &'static ModelEntry {
    &TEST_MODELS[0]
}

#[test]
fn packaging_is_deterministic_and_complete() {
    let so = b"\x7fELF fake shared object".to_vec();
    let dll = b"MZ fake dll".to_vec();
    let a = fmu_archive(entry(), &so, Some(&dll)).unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1100));
    let b = fmu_archive(entry(), &so, Some(&dll)).unwrap();
    assert!(a == b, "two packagings differ");
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(a)).unwrap();
    let names: Vec<String> = (0..z.len())
        .map(|i| z.by_index(i).unwrap().name().unwrap().into_owned())
        .collect();
    assert_eq!(names, entry_names("TestIntegrator", true));
    use std::io::Read;
    let mut md = String::new();
    z.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut md)
        .unwrap();
    assert_eq!(md, xml::model_description::<Integrator>().unwrap());
    let mut bin = Vec::new();
    z.by_name("binaries/linux64/TestIntegrator.so")
        .unwrap()
        .read_to_end(&mut bin)
        .unwrap();
    assert_eq!(bin, so);
    let f = z.by_name("binaries/win64/TestIntegrator.dll").unwrap();
    assert_eq!(f.unix_mode(), Some(0o100755));
}

/// Without the win64 DLL (no mingw-w64 on the machine) the archive carries linux64 only, the
/// rest unchanged.
#[test]
fn packaging_linux64_only() {
    let so = b"\x7fELF fake shared object".to_vec();
    let both = fmu_archive(entry(), &so, Some(b"MZ fake dll")).unwrap();
    let linux = fmu_archive(entry(), &so, None).unwrap();
    let names = |bytes: Vec<u8>| {
        let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
        (0..z.len())
            .map(|i| z.by_index(i).unwrap().name().unwrap().into_owned())
            .collect::<Vec<_>>()
    };
    assert_eq!(
        names(linux.clone()),
        [
            "modelDescription.xml",
            "binaries/linux64/TestIntegrator.so",
            "documentation/index.html"
        ]
    );
    assert_eq!(names(linux), entry_names("TestIntegrator", false));
    let mut with_dll = entry_names("TestIntegrator", false);
    with_dll.insert(2, "binaries/win64/TestIntegrator.dll".into());
    assert_eq!(names(both), with_dll);
}

/// `write_linux64_fmu`: the archive `fmu_archive` builds, at `<out>/<id>.fmu`; an unreadable
/// library is an error that names it.
#[test]
fn write_linux64_fmu_writes_the_archive_and_names_a_missing_library() {
    use fmi23_export::package::write_linux64_fmu;
    let dir = std::env::temp_dir().join(format!("fmi23-export-write-{}", std::process::id()));
    let so = dir.join("lib.so");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(&so, b"not really a library").unwrap();
    let entry = &TEST_MODELS[0];
    let out = dir.join("out");
    let path = write_linux64_fmu(entry, &so, &out).unwrap();
    assert_eq!(path, out.join(format!("{}.fmu", entry.model_identifier)));
    let expected = fmu_archive(entry, b"not really a library", None).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), expected);
    let missing = dir.join("absent.so");
    let err = write_linux64_fmu(entry, &missing, &out).unwrap_err();
    assert!(err.to_string().contains("absent.so"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The names and bytes of every file of a zip archive, in archive order.
fn archive_files(bytes: &[u8]) -> Vec<(String, Vec<u8>)> {
    use std::io::Read;
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut data = Vec::new();
            f.read_to_end(&mut data).unwrap();
            (f.name().unwrap().into_owned(), data)
        })
        .collect()
}

/// The FMI 3.0 archive: deterministic, the FMI 3.0 description, each binary at its platform
/// tuple in a fixed order whatever the order given, executable; each platform at most once.
#[test]
fn fmi3_packaging_is_deterministic_and_complete() {
    use fmi23_export::package::{entry_names3, fmu3_archive, Platform3 as P};
    let (so, dll, arm) = (
        &b"\x7fELF x86-64"[..],
        &b"MZ dll"[..],
        &b"\x7fELF aarch64"[..],
    );
    let all = [
        (P::Aarch64Linux, arm),
        (P::X86_64Linux, so),
        (P::X86_64Windows, dll),
    ];
    let a = fmu3_archive(entry(), &all, None).unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1100));
    let b = fmu3_archive(entry(), &all, None).unwrap();
    assert!(a == b, "two packagings differ");
    let files = archive_files(&a);
    let names: Vec<&str> = files.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "modelDescription.xml",
            "binaries/x86_64-linux/TestIntegrator.so",
            "binaries/x86_64-windows/TestIntegrator.dll",
            "binaries/aarch64-linux/TestIntegrator.so",
            "documentation/index.html",
        ]
    );
    assert_eq!(names, entry_names3("TestIntegrator", &P::ALL));
    let md = String::from_utf8(files[0].1.clone()).unwrap();
    assert_eq!(md, (entry().model_description3)().unwrap());
    assert!(md.contains("fmiVersion=\"3.0\""));
    assert_eq!((&*files[1].1, &*files[2].1, &*files[3].1), (so, dll, arm));
    assert_eq!(files[4].1, (entry().documentation)().unwrap().into_bytes());
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(a)).unwrap();
    assert_eq!(
        z.by_name("binaries/aarch64-linux/TestIntegrator.so")
            .unwrap()
            .unix_mode(),
        Some(0o100755)
    );

    let linux = fmu3_archive(entry(), &[(P::X86_64Linux, so)], None).unwrap();
    let names: Vec<String> = archive_files(&linux).into_iter().map(|(n, _)| n).collect();
    assert_eq!(names, entry_names3("TestIntegrator", &[P::X86_64Linux]));
    assert!(fmu3_archive(entry(), &[], None).is_err());
    let twice = fmu3_archive(
        entry(),
        &[(P::X86_64Linux, so), (P::X86_64Linux, arm)],
        None,
    );
    assert!(twice.unwrap_err().to_string().contains("x86_64-linux"));
}

/// The revision is stamped into the FMI 3.0 description as into the FMI 2.0 one: `version` and
/// `generationTool` of the root only, the rest as generated.
#[test]
fn fmi3_archive_stamps_the_revision() {
    use fmi23_export::package::{fmu3_archive, stamp_revision, Platform3};
    let generated = (entry().model_description3)().unwrap();
    let stamped = stamp_revision(&generated, "0123abcd4567-dirty").unwrap();
    let expected = generated
        .replacen(
            " version=\"0.1.0\"",
            " version=\"0.1.0+git.0123abcd4567-dirty\"",
            1,
        )
        .replacen(
            "generationTool=\"fmi23-export 0.1.0\"",
            "generationTool=\"fmi23-export 0.1.0 (git 0123abcd4567-dirty)\"",
            1,
        );
    assert_ne!(stamped, generated);
    assert_eq!(stamped, expected);
    assert!(stamped.contains("fmiVersion=\"3.0\""));
    let fmu = fmu3_archive(
        entry(),
        &[(Platform3::X86_64Linux, b"so")],
        Some("0123abcd4567-dirty"),
    )
    .unwrap();
    assert_eq!(archive_files(&fmu)[0].1, stamped.into_bytes());
    let bad = fmu3_archive(entry(), &[(Platform3::X86_64Linux, b"so")], Some("a b"));
    assert!(bad.is_err());
}
