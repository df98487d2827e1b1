//! Every registered (shipped) model through the C API: lifecycle, finite outputs, and FMU state
//! get/set and serialization reproducing the rest of the run bit for bit.

mod common;
use common::*;
use quick_xml::events::Event;
use quick_xml::Reader;
use std::ffi::CString;

/// Value references of the Real outputs, from the generated modelDescription.xml.
fn real_outputs(xml: &str) -> Vec<u32> {
    let mut r = Reader::from_str(xml);
    let (mut out, mut current): (Vec<u32>, Option<u32>) = (Vec::new(), None);
    loop {
        match r.read_event().expect("XML") {
            Event::Start(e) | Event::Empty(e) => match e.name().into_inner() {
                "ScalarVariable" => {
                    let attr = |k: &str| {
                        e.try_get_attribute(k)
                            .ok()
                            .flatten()
                            .map(|a| a.value.to_string())
                    };
                    current = (attr("causality").as_deref() == Some("output"))
                        .then(|| attr("valueReference").and_then(|v| v.parse().ok()))
                        .flatten();
                }
                "Real" => out.extend(current.take()),
                _ => current = None,
            },
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

fn outputs(c: fmi2Component, vrs: &[u32]) -> Vec<u64> {
    let mut v = vec![0.0; vrs.len()];
    unsafe { assert_eq!(fmi2GetReal(c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()), OK) };
    assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
    v.iter().map(|x| x.to_bits()).collect()
}

fn run(c: fmi2Component, t0: f64, steps: usize, vrs: &[u32]) -> Vec<u64> {
    let mut all = Vec::new();
    for i in 0..steps {
        let t = t0 + i as f64 * H;
        assert_eq!(unsafe { fmi2DoStep(c, t, H, fmi2True) }, OK, "step {i}");
        all.extend(outputs(c, vrs));
    }
    all
}

#[test]
fn registered_models_run_and_restore_bit_for_bit() {
    for entry in quadrotor_fmu::MODELS {
        let vrs = real_outputs(&(entry.model_description)().unwrap());
        assert!(!vrs.is_empty(), "{}", entry.model_identifier);
        let log = TestLogger::new();
        let cb = log.callbacks();
        let name = CString::new(entry.model_identifier).unwrap();
        let guid = CString::new(entry.guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &cb,
                0,
                1,
            )
        };
        assert!(!c.is_null(), "{}: {:?}", entry.model_identifier, log.take());
        unsafe {
            assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(c), OK);
            assert_eq!(fmi2ExitInitializationMode(c), OK, "{:?}", log.take());
        }
        outputs(c, &vrs);
        run(c, 0.0, 50, &vrs);
        let t = 50.0 * H;
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let mut size = 0;
        unsafe {
            assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
            assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        }
        let mut buf = vec![0u8; size];
        unsafe {
            assert_eq!(
                fmi2SerializeFMUstate(c, s, buf.as_mut_ptr().cast(), size),
                OK
            )
        };
        let first = run(c, t, 200, &vrs);
        unsafe { assert_eq!(fmi2SetFMUstate(c, s), OK) };
        assert_eq!(
            run(c, t, 200, &vrs),
            first,
            "{}: get/set state",
            entry.model_identifier
        );
        let mut s2: fmi2FMUstate = std::ptr::null_mut();
        unsafe {
            assert_eq!(
                fmi2DeSerializeFMUstate(c, buf.as_ptr().cast(), size, &mut s2),
                OK
            );
            assert_eq!(fmi2SetFMUstate(c, s2), OK);
        }
        assert_eq!(
            run(c, t, 200, &vrs),
            first,
            "{}: serialized state",
            entry.model_identifier
        );
        unsafe {
            assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
            assert_eq!(fmi2FreeFMUstate(c, &mut s2), OK);
            assert_eq!(fmi2Terminate(c), OK);
            fmi2FreeInstance(c);
        }
        let errors: Vec<_> = log.take().into_iter().filter(|r| r.status >= 2).collect();
        assert!(errors.is_empty(), "{errors:?}");
    }
}
