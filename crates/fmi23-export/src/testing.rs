//! Test support (feature `test-models`): callbacks whose logger is the C variadic function in
//! `test_logger.c` and records every message.

use core::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

use super::types::{fmi2CallbackFunctions, fmi2Status};

extern "C" {
    fn fmi23_export_test_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: fmi2Status,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

/// One logged message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Record {
    pub status: c_int,
    pub instance: String,
    pub category: String,
    /// The format string the FMU passed (must be `%s`).
    pub format: String,
    pub message: String,
}

#[repr(C)]
struct Env {
    sink: unsafe extern "C" fn(
        *mut c_void,
        c_int,
        *const c_char,
        *const c_char,
        *const c_char,
        *const c_char,
    ),
    ctx: *mut c_void,
}

/// Called with each record from inside the logger callback (to test re-entry).
pub type Hook = Box<dyn FnMut(&Record) + Send>;

/// A recording logger; keep it alive (boxed, it does not move) while instances use it.
pub struct TestLogger {
    env: Env,
    records: Mutex<Vec<Record>>,
    hook: Mutex<Option<Hook>>,
}

fn lossy(p: *const c_char) -> String {
    if p.is_null() {
        "<NULL>".to_owned()
    } else {
        // SAFETY: the C logger passes NUL-terminated strings that live for the call.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn sink(
    ctx: *mut c_void,
    status: c_int,
    instance: *const c_char,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    // SAFETY: `ctx` is the `TestLogger` that built the callbacks and outlives the instances.
    let logger = unsafe { &*ctx.cast::<TestLogger>() };
    let r = Record {
        status,
        instance: lossy(instance),
        category: lossy(category),
        format: lossy(format),
        message: lossy(message),
    };
    // A hook that makes the FMU log again finds the lock taken and is skipped, not deadlocked.
    if let Ok(mut h) = logger.hook.try_lock() {
        if let Some(f) = h.as_mut() {
            f(&r);
        }
    }
    if let Ok(mut v) = logger.records.lock() {
        v.push(r);
    }
}

impl TestLogger {
    /// A new logger (boxed so that its address is stable).
    pub fn new() -> Box<TestLogger> {
        let mut b = Box::new(TestLogger {
            env: Env {
                sink,
                ctx: core::ptr::null_mut(),
            },
            records: Mutex::new(Vec::new()),
            hook: Mutex::new(None),
        });
        let p: *mut TestLogger = &mut *b;
        b.env.ctx = p.cast();
        b
    }

    /// Callbacks for `fmi2Instantiate` logging into this logger.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: Some(fmi23_export_test_logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (&self.env as *const Env).cast_mut().cast(),
        }
    }

    /// Call `hook` with every record from inside the callback, before it is recorded.
    pub fn set_hook(&self, hook: Option<Hook>) {
        if let Ok(mut h) = self.hook.lock() {
            *h = hook;
        }
    }

    /// Take the recorded messages.
    pub fn take(&self) -> Vec<Record> {
        self.records
            .lock()
            .map(|mut v| std::mem::take(&mut *v))
            .unwrap_or_default()
    }
}

/// The test harness over a C API: `Fmu` (one instance with a recording logger, driven through
/// the exported `fmi2*` functions), `instantiate_raw`, the status constants, `vr` and `vrs`.
/// Invoke it where the C API (`export_fmus!`'s `c_api::*`), [`crate::types`]`::*`,
/// [`crate::model::Model`], [`TestLogger`] and [`Record`] are in scope: the glue's own tests
/// and a dependent crate's tests share this one copy.
#[macro_export]
macro_rules! fmu_test_harness {
    () => {
        pub const OK: fmi2Status = fmi2Status::fmi2OK;
        pub const DISCARD: fmi2Status = fmi2Status::fmi2Discard;
        pub const ERROR: fmi2Status = fmi2Status::fmi2Error;
        pub const FATAL: fmi2Status = fmi2Status::fmi2Fatal;

        pub const H: f64 = 1e-3;

        /// One instance plus its logger and callbacks (kept alive as long as the instance).
        pub struct Fmu {
            pub c: fmi2Component,
            pub log: Box<TestLogger>,
            pub callbacks: Box<fmi2CallbackFunctions>,
            pub t: f64,
        }

        pub fn instantiate_raw(
            guid: &str,
            fmu_type: fmi2Type,
            logging_on: bool,
        ) -> (fmi2Component, Box<TestLogger>, Box<fmi2CallbackFunctions>) {
            let log = TestLogger::new();
            let callbacks = Box::new(log.callbacks());
            let name = ::std::ffi::CString::new("inst").unwrap();
            let guid = ::std::ffi::CString::new(guid).unwrap();
            let c = unsafe {
                fmi2Instantiate(
                    name.as_ptr(),
                    fmu_type,
                    guid.as_ptr(),
                    std::ptr::null(),
                    &*callbacks,
                    fmi2False,
                    if logging_on { fmi2True } else { fmi2False },
                )
            };
            (c, log, callbacks)
        }

        impl Fmu {
            pub fn new<M: Model>() -> Fmu {
                let (c, log, callbacks) = instantiate_raw(M::GUID, fmi2CoSimulation, true);
                assert!(!c.is_null(), "instantiate {}", M::MODEL_IDENTIFIER);
                log.take();
                Fmu {
                    c,
                    log,
                    callbacks,
                    t: 0.0,
                }
            }

            /// Instantiated → stepComplete at t = 0.
            pub fn initialized<M: Model>() -> Fmu {
                let f = Fmu::new::<M>();
                f.init();
                f
            }

            pub fn init(&self) {
                unsafe {
                    assert_eq!(
                        fmi2SetupExperiment(self.c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
                        OK
                    );
                    assert_eq!(fmi2EnterInitializationMode(self.c), OK);
                    assert_eq!(
                        fmi2ExitInitializationMode(self.c),
                        OK,
                        "{:?}",
                        self.log.take()
                    );
                }
            }

            pub fn set_real(&self, vr: u32, v: f64) -> fmi2Status {
                unsafe { fmi2SetReal(self.c, &vr, 1, &v) }
            }
            pub fn set_integer(&self, vr: u32, v: i32) -> fmi2Status {
                unsafe { fmi2SetInteger(self.c, &vr, 1, &v) }
            }
            pub fn set_boolean(&self, vr: u32, v: bool) -> fmi2Status {
                let b = if v { fmi2True } else { fmi2False };
                unsafe { fmi2SetBoolean(self.c, &vr, 1, &b) }
            }
            pub fn get_real(&self, vr: u32) -> (fmi2Status, f64) {
                let mut v = f64::MIN;
                let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut v) };
                (s, v)
            }
            pub fn real(&self, vr: u32) -> f64 {
                let (s, v) = self.get_real(vr);
                assert_eq!(s, OK, "get_real({vr}): {:?}", self.log.take());
                v
            }
            pub fn get_integer(&self, vr: u32) -> (fmi2Status, i32) {
                let mut v = i32::MIN;
                let s = unsafe { fmi2GetInteger(self.c, &vr, 1, &mut v) };
                (s, v)
            }
            pub fn get_boolean(&self, vr: u32) -> (fmi2Status, fmi2Boolean) {
                let mut v = -1;
                let s = unsafe { fmi2GetBoolean(self.c, &vr, 1, &mut v) };
                (s, v)
            }
            /// fmi2DoStep at the instance's own time.
            pub fn step(&mut self, h: f64) -> fmi2Status {
                let s = unsafe { fmi2DoStep(self.c, self.t, h, fmi2True) };
                if s == OK {
                    self.t += h;
                }
                s
            }
            pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
                unsafe { fmi2DoStep(self.c, t, h, fmi2True) }
            }

            /// The records logged since the last call.
            pub fn logs(&self) -> Vec<Record> {
                self.log.take()
            }

            /// Asserts a message containing `needle` was logged (with format "%s") and returns it.
            pub fn assert_logged(&self, needle: &str) -> Record {
                let logs = self.logs();
                for r in &logs {
                    assert_eq!(r.format, "%s", "message passed as format: {r:?}");
                }
                logs.iter()
                    .find(|r| r.message.contains(needle))
                    .cloned()
                    .unwrap_or_else(|| panic!("no log message containing {needle:?} in {logs:#?}"))
            }
        }

        impl Drop for Fmu {
            fn drop(&mut self) {
                unsafe { fmi2FreeInstance(self.c) };
            }
        }

        /// The value reference of variable `name` of model `M` (panics naming a missing one).
        pub fn vr<M: Model>(name: &str) -> u32 {
            M::variables()
                .iter()
                .find(|v| v.name == name)
                .unwrap_or_else(|| panic!("no variable {name}"))
                .vr
        }

        /// The value references of `names`, in order.
        pub fn vrs<M: Model>(names: &[&str]) -> Vec<u32> {
            names.iter().map(|n| vr::<M>(n)).collect()
        }
    };
}

/// A parsed XML element (feature `tools`): its name and attributes.
#[cfg(feature = "tools")]
pub type Element = (String, std::collections::HashMap<String, String>);

/// Every element of `xml` in document order, with its attributes unescaped (feature `tools`):
/// what the tests of the generated descriptions look at.
#[cfg(feature = "tools")]
#[allow(deprecated)] // unescape_value: the generated XML has no entities to resolve.
pub fn xml_elements(xml: &str) -> Result<Vec<Element>, String> {
    use quick_xml::events::Event;
    let mut r = quick_xml::Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        match r.read_event().map_err(|e| format!("XML: {e}"))? {
            Event::Start(e) | Event::Empty(e) => {
                let mut attrs = std::collections::HashMap::new();
                for a in e.attributes() {
                    let a = a.map_err(|e| format!("XML attribute: {e}"))?;
                    let value = a.unescape_value().map_err(|e| format!("XML value: {e}"))?;
                    attrs.insert(a.key.into_inner().to_owned(), value.into_owned());
                }
                out.push((e.name().into_inner().to_owned(), attrs));
            }
            Event::Eof => return Ok(out),
            _ => {}
        }
    }
}

/// The attributes of the elements named `name` in `elements`, in document order.
#[cfg(feature = "tools")]
pub fn xml_find<'a>(
    elements: &'a [Element],
    name: &str,
) -> Vec<&'a std::collections::HashMap<String, String>> {
    elements
        .iter()
        .filter(|(n, _)| n == name)
        .map(|(_, a)| a)
        .collect()
}
