//! `fuzz-fmi`: a stable-toolchain fuzzer over the exported FMI 2.0 and FMI 3.0 C APIs (the crate
//! `fuzz/`). The FMI 3.0 ops (`lifecycle3`, `call3`) make instances with
//! `fmi3InstantiateCoSimulation` and call `fmi3*` functions on any instance: both APIs sit on
//! one instance type, so each reaches the states the other leaves.
//!
//! Each input is a byte string that the [`arbitrary`] crate turns into a sequence of FMI calls
//! on every model of the library (the shipped ones and the test models): instantiation with good
//! and bad GUIDs, types, names and callbacks; the lifecycle in and out of order; value
//! references in and out of range; NULL arrays with `n > 0`; NaN, ±inf, huge and subnormal
//! values; negative, zero, NaN and huge steps at right and wrong communication points; FMU
//! states got, set, freed, serialized and deserialized from mutated buffers (with the checksum
//! recomputed, so the payload decoder is reached), across instances and models; loggers that
//! call back into the FMU.
//!
//! Inputs come from a corpus directory (the committed seeds in `fuzz/corpus/`) and from
//! mutations of it, driven by a seeded PRNG; an input that reaches a new (model, function,
//! status, lifecycle state) combination joins the corpus of the run. Oracles: no crash (a
//! panic escaping a call aborts the process), every value read with `fmi2OK` is finite, a
//! one-value `fmi2Set*` that returns `fmi2Discard` leaves the FMU state unchanged byte for byte,
//! and no call exceeds the watchdog (`--hang-ms`, the process aborts naming the call). Calls
//! slower than 1 s are counted and reported. The input being run is kept in
//! `target/fuzz/current.bin`, so a crash can be replayed with `--replay`.
//!
//! ```text
//! fuzz-fmi [--seconds S] [--calls N] [--seed K] [--corpus DIR] [--save-corpus DIR]
//!          [--hang-ms MS] [--replay FILE]
//! ```

use std::collections::BTreeSet;
use std::ffi::{c_char, c_int, CString};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;
use std::time::{Duration, Instant};

use arbitrary::{Result as ArbResult, Unstructured};
use quadrotor_fmu::c_api::*;
use quadrotor_fmu::c_api3::*;
use quadrotor_fmu::fmi::model::{Access, Model};
use quadrotor_fmu::fmi::registry::all_models;
use quadrotor_fmu::fmi::test_models::{Echo, Integrator};
use quadrotor_fmu::fmi::testing::TestLogger;
use quadrotor_fmu::fmi::types::*;
use quadrotor_fmu::fmi::types3::{fmi3FMUState, fmi3LogMessageCallback, fmi3Status};
use quadrotor_fmu::models::{Controller, Plant, Scenario, Sensor};

/// FMI 3.0's logger for the harness's FMI 3.0 instances: the message is read to its end (a
/// string the FMU got wrong would show up under the sanitizer-free oracle as a crash here).
unsafe extern "C" fn log3(
    _env: *mut std::ffi::c_void,
    _status: fmi3Status,
    category: *const c_char,
    message: *const c_char,
) {
    // SAFETY: FMI 3.0 passes NUL-terminated strings that live for the call.
    let n = unsafe {
        std::ffi::CStr::from_ptr(category).to_bytes().len()
            + std::ffi::CStr::from_ptr(message).to_bytes().len()
    };
    std::hint::black_box(n);
}

/// What the harness knows of a model: its GUID and its variables' value references and types.
struct ModelInfo {
    guid: CString,
    reals: Vec<u32>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
    n_vars: u32,
    /// Continuous states (Model Exchange; 0: co-simulation only).
    n_states: usize,
    /// The words of the variable names (left out of a message's shape).
    name_words: BTreeSet<String>,
}

fn info<M: Model>() -> ModelInfo {
    let mut m = ModelInfo {
        guid: CString::new(M::GUID).unwrap_or_default(),
        reals: Vec::new(),
        integers: Vec::new(),
        booleans: Vec::new(),
        n_vars: M::variables().len() as u32,
        n_states: M::CONTINUOUS_STATES.len(),
        name_words: BTreeSet::new(),
    };
    for v in M::variables() {
        for w in v.name.split(|c: char| !c.is_ascii_alphabetic()) {
            m.name_words.insert(w.to_ascii_lowercase());
        }
        match v.access {
            Access::Real { .. } => m.reals.push(v.vr),
            Access::Integer { .. } => m.integers.push(v.vr),
            Access::Boolean { .. } => m.booleans.push(v.vr),
        }
    }
    m
}

/// One live instance and what keeps its callbacks valid.
struct Slot {
    c: fmi2Component,
    model: usize,
    log: Box<TestLogger>,
    _callbacks: Box<fmi2CallbackFunctions>,
    /// The FMU time as far as the harness knows it (for valid communication points).
    t: f64,
}

/// (model, function, status, message shape) combinations reached.
type Coverage = BTreeSet<(usize, &'static str, c_int, String)>;

/// Run statistics.
#[derive(Default)]
struct Stats {
    calls: u64,
    /// Calls of the FMI 3.0 API (`fmi3*`).
    calls3: u64,
    /// Calls of a Model Exchange function, either API ([`is_model_exchange`]).
    calls_me: u64,
    inputs: u64,
    slow_calls: u64,
    max_call: Duration,
    max_call_name: &'static str,
    /// The same on the calling thread's CPU clock (insensitive to a loaded machine).
    max_cpu: Duration,
    max_cpu_name: &'static str,
    /// (model, function, status, the shape of the message logged): a cheap proxy for the
    /// paths taken, error paths included.
    coverage: Coverage,
}

/// The watchdog's view: the start of the running call (ns since `epoch`, 0 = none) and its name.
struct Watch {
    epoch: Instant,
    started_ns: AtomicU64,
    name: std::sync::Mutex<&'static str>,
}

const MAX_SLOTS: usize = 6;
const MAX_STATES: usize = 8;
const MAX_BUFFERS: usize = 6;
const SLOW: Duration = Duration::from_secs(1);

struct Harness<'a> {
    models: &'a [ModelInfo],
    slots: Vec<Slot>,
    states: Vec<fmi2FMUstate>,
    buffers: Vec<Vec<u8>>,
    stats: &'a mut Stats,
    watch: &'a Watch,
    /// The model of the slot the current call is on (for coverage).
    current_model: usize,
    /// The slot of the current call, if any (its log gives the coverage).
    current_slot: Option<usize>,
    /// Print every call (`FUZZ_TRACE=1`, with `--replay`).
    trace: bool,
}

/// `n` values drawn one after the other with `draw`.
fn draws<T>(
    u: &mut Unstructured,
    n: usize,
    draw: fn(&mut Unstructured) -> ArbResult<T>,
) -> ArbResult<Vec<T>> {
    (0..n).map(|_| draw(u)).collect()
}

/// The slice's pointer, or NULL (to pass a NULL array with n > 0).
fn ptr_or_null<T>(v: &[T], null: bool) -> *const T {
    if null {
        std::ptr::null()
    } else {
        v.as_ptr()
    }
}

/// The slice's mutable pointer, or NULL (an output array passed as NULL with n > 0).
fn mut_ptr_or_null<T>(v: &mut [T], null: bool) -> *mut T {
    if null {
        std::ptr::null_mut()
    } else {
        v.as_mut_ptr()
    }
}

fn special_f64(u: &mut Unstructured) -> ArbResult<f64> {
    const SPECIAL: [f64; 22] = [
        0.0,
        -0.0,
        1.0,
        -1.0,
        1e-3,
        0.5,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::MAX,
        f64::MIN,
        f64::MIN_POSITIVE,
        5e-324,
        -5e-324,
        1e308,
        -1e308,
        1e9,
        1e-9,
        1e4,
        100.0,
        2.0,
        std::f64::consts::PI,
    ];
    Ok(match u.int_in_range(0u8..=3)? {
        0 => *u.choose(&SPECIAL)?,
        1 => f64::from_bits(u.arbitrary()?),
        2 => f64::from(u.int_in_range(-1000i32..=1000)?) / 100.0,
        _ => f64::from(u.arbitrary::<i16>()?),
    })
}

fn special_i32(u: &mut Unstructured) -> ArbResult<i32> {
    const SPECIAL: [i32; 15] = [
        0,
        1,
        2,
        3,
        4,
        5,
        7,
        9,
        -1,
        i32::MIN,
        i32::MAX,
        1_000_000,
        250_000,
        250_001,
        100_000,
    ];
    Ok(if u.arbitrary()? {
        *u.choose(&SPECIAL)?
    } else {
        u.arbitrary()?
    })
}

fn special_bool(u: &mut Unstructured) -> ArbResult<fmi2Boolean> {
    Ok(match u.int_in_range(0u8..=3)? {
        0 => fmi2False,
        1 => fmi2True,
        2 => *u.choose(&[2, -1, i32::MIN, i32::MAX])?,
        _ => u.arbitrary()?,
    })
}

/// A step size: mostly sensible, often hostile.
fn step_size(u: &mut Unstructured) -> ArbResult<f64> {
    Ok(match u.int_in_range(0u8..=5)? {
        0..=2 => *u.choose(&[1e-3, 1e-2, 1e-4, 0.1])?,
        3 => *u.choose(&[
            0.0,
            -1e-3,
            f64::NAN,
            f64::INFINITY,
            1e9,
            1e300,
            5e-324,
            100.0,
            100.001,
            1e4,
            f64::MAX,
        ])?,
        _ => special_f64(u)?,
    })
}

/// Whether `name` is a function of Model Exchange (FMI 2.0 chapter 3, FMI 3.0 chapter 3).
fn is_model_exchange(name: &str) -> bool {
    const ME: [&str; 14] = [
        "InstantiateModelExchange",
        "EnterEventMode",
        "NewDiscreteStates",
        "UpdateDiscreteStates",
        "EnterContinuousTimeMode",
        "CompletedIntegratorStep",
        "SetTime",
        "SetContinuousStates",
        "GetDerivatives",
        "GetContinuousStateDerivatives",
        "GetEventIndicators",
        "GetContinuousStates",
        "GetNominalsOfContinuousStates",
        "GetNumberOfContinuousStates",
    ];
    let base = name.get(4..).unwrap_or("");
    ME.contains(&base)
}

impl Harness<'_> {
    /// Time one FMI call under the watchdog and record it.
    fn call<T>(&mut self, name: &'static str, f: impl FnOnce() -> T) -> T {
        if let Ok(mut n) = self.watch.name.lock() {
            *n = name;
        }
        let start = Instant::now();
        let ns = start.duration_since(self.watch.epoch).as_nanos() as u64;
        self.watch.started_ns.store(ns.max(1), Ordering::SeqCst);
        if self.trace {
            eprintln!("  model {} {name}", self.current_model);
        }
        let cpu0 = thread_cpu_time();
        let r = f();
        let cpu = thread_cpu_time().saturating_sub(cpu0);
        let took = start.elapsed();
        self.watch.started_ns.store(0, Ordering::SeqCst);
        self.stats.calls += 1;
        self.stats.calls3 += u64::from(name.starts_with("fmi3"));
        self.stats.calls_me += u64::from(is_model_exchange(name));
        if cpu > self.stats.max_cpu {
            self.stats.max_cpu = cpu;
            self.stats.max_cpu_name = name;
        }
        if took > self.stats.max_call {
            self.stats.max_call = took;
            self.stats.max_call_name = name;
        }
        if took > SLOW {
            self.stats.slow_calls += 1;
            eprintln!("fuzz-fmi: slow call {name}: {took:?} (CPU {cpu:?})");
        }
        r
    }

    fn status(&mut self, name: &'static str, f: impl FnOnce() -> fmi2Status) -> fmi2Status {
        let s = self.call(name, f);
        let model = self.current_model;
        let mut shape = String::new();
        if let Some(slot) = self.current_slot.and_then(|i| self.slots.get(i)) {
            let names = &self.models[slot.model].name_words;
            for r in slot.log.take() {
                // The words of the reason, not the values or the variable names.
                for w in r.message.split(|c: char| !c.is_ascii_alphabetic()) {
                    let w = w.to_ascii_lowercase();
                    if w.len() >= 4 && !names.contains(&w) {
                        shape.push_str(&w);
                        shape.push(' ');
                    }
                }
                shape.push('|');
            }
        }
        self.stats.coverage.insert((model, name, s as c_int, shape));
        s
    }

    fn slot(&mut self, u: &mut Unstructured) -> ArbResult<Option<usize>> {
        if self.slots.is_empty() {
            return Ok(None);
        }
        let i = u.choose_index(self.slots.len())?;
        self.current_model = self.slots[i].model;
        self.current_slot = Some(i);
        Ok(Some(i))
    }

    /// Value references: of the right type, any of the model, out of range.
    fn vrs(&self, u: &mut Unstructured, model: usize, typed: &[u32]) -> ArbResult<Vec<u32>> {
        let n = match u.int_in_range(0u8..=9)? {
            0 => 0,
            1..=6 => 1,
            _ => u.int_in_range(2usize..=12)?,
        };
        let mut v = Vec::with_capacity(n);
        for _ in 0..n {
            let r = match u.int_in_range(0u8..=9)? {
                0..=6 if !typed.is_empty() => *u.choose(typed)?,
                7 => u.int_in_range(0..=self.models[model].n_vars + 2)?,
                8 => *u.choose(&[u32::MAX, self.models[model].n_vars, 1 << 31])?,
                _ => u.arbitrary()?,
            };
            v.push(r);
        }
        Ok(v)
    }

    fn instantiate(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let model = u.choose_index(self.models.len())?;
        let bogus = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap_or_default();
        let guid = match u.int_in_range(0u8..=9)? {
            0 => None,
            1 => Some(&bogus),
            _ => Some(&self.models[model].guid),
        };
        let fmu_type = match u.int_in_range(0u8..=7)? {
            0 => fmi2ModelExchange,
            1 => u.arbitrary()?,
            _ => fmi2CoSimulation,
        };
        let name_kind = u.int_in_range(0u8..=7)?;
        let name = CString::new(if name_kind == 1 { "" } else { "fuzz%s%n" }).unwrap_or_default();
        let logging = special_bool(u)?;
        let log = TestLogger::new();
        let mut callbacks = Box::new(log.callbacks());
        let cb_kind = u.int_in_range(0u8..=11)?;
        if cb_kind == 0 {
            callbacks.logger = None;
        }
        let reenter = u.int_in_range(0u8..=5)? == 0;
        let name_p = if name_kind == 0 {
            std::ptr::null()
        } else {
            name.as_ptr()
        };
        let guid_p = guid.map_or(std::ptr::null(), |g| g.as_ptr());
        let cb_p: *const fmi2CallbackFunctions = if cb_kind == 1 {
            std::ptr::null()
        } else {
            &*callbacks
        };
        self.current_model = model;
        self.current_slot = None;
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let c = self.call("fmi2Instantiate", || unsafe {
            fmi2Instantiate(
                name_p,
                fmu_type,
                guid_p,
                c"file:///nonexistent".as_ptr(),
                cb_p,
                fmi2False,
                logging,
            )
        });
        if c.is_null() {
            self.stats
                .coverage
                .insert((model, "fmi2Instantiate", -1, String::new()));
            return Ok(());
        }
        let ok = self.models[model].guid.as_ptr() == guid_p;
        assert!(ok, "fmi2Instantiate accepted a bad GUID");
        if reenter {
            // A logger that calls back into the FMU it logs for: every such call is refused.
            let raw = c as usize;
            let step: f64 = special_f64(u)?;
            log.set_hook(Some(Box::new(move |_r| {
                let c = raw as fmi2Component;
                let mut y = 0.0;
                let vr = 0u32;
                // SAFETY (harness): `c` is live while it logs; the calls must be refused.
                let s = unsafe {
                    [
                        fmi2DoStep(c, 0.0, step, fmi2True),
                        fmi2GetReal(c, &vr, 1, &mut y),
                        fmi2Reset(c),
                    ]
                };
                assert_eq!(s, [fmi2Status::fmi2Error; 3], "re-entrant call accepted");
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                unsafe { fmi2FreeInstance(c) };
            })));
        }
        if self.slots.len() >= MAX_SLOTS {
            let old = self.slots.swap_remove(0);
            self.free(old);
        }
        self.slots.push(Slot {
            c,
            model,
            log,
            _callbacks: callbacks,
            t: 0.0,
        });
        Ok(())
    }

    fn free(&mut self, s: Slot) {
        self.current_model = s.model;
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        self.call("fmi2FreeInstance", || unsafe { fmi2FreeInstance(s.c) });
        drop(s);
    }

    /// Instantiated → stepComplete in one op (so random inputs reach the stepping states).
    fn lifecycle(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let model = u.choose_index(self.models.len())?;
        let log = TestLogger::new();
        let callbacks = Box::new(log.callbacks());
        let guid = self.models[model].guid.as_ptr();
        self.current_model = model;
        self.current_slot = None;
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let c = self.call("fmi2Instantiate", || unsafe {
            fmi2Instantiate(
                c"fuzz".as_ptr(),
                fmi2CoSimulation,
                guid,
                std::ptr::null(),
                &*callbacks,
                fmi2False,
                fmi2True,
            )
        });
        assert!(!c.is_null(), "instantiate with a good GUID failed");
        let start = if u.ratio(1, 4)? { special_f64(u)? } else { 0.0 };
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let s = self.status("fmi2SetupExperiment", || unsafe {
            fmi2SetupExperiment(c, fmi2False, 0.0, start, fmi2False, 0.0)
        });
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        self.status("fmi2EnterInitializationMode", || unsafe {
            fmi2EnterInitializationMode(c)
        });
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        self.status("fmi2ExitInitializationMode", || unsafe {
            fmi2ExitInitializationMode(c)
        });
        if self.slots.len() >= MAX_SLOTS {
            let old = self.slots.swap_remove(0);
            self.free(old);
        }
        let t = if s == fmi2Status::fmi2OK { start } else { 0.0 };
        self.slots.push(Slot {
            c,
            model,
            log,
            _callbacks: callbacks,
            t,
        });
        Ok(())
    }

    fn get_real(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let (c, m) = (self.slots[i].c, self.slots[i].model);
        let mut vr = self.vrs(u, m, &self.models[m].reals)?;
        let null_vr = u.ratio(1, 20)?;
        let null_out = u.ratio(1, 20)?;
        if (null_vr || null_out) && vr.is_empty() {
            vr.push(0); // a NULL array with n > 0; the other array is valid for n
        }
        let n = vr.len();
        let mut out = vec![f64::MIN; n];
        let vp = if null_vr {
            std::ptr::null()
        } else {
            vr.as_ptr()
        };
        let op = mut_ptr_or_null(&mut out, null_out);
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let s = self.status("fmi2GetReal", || unsafe { fmi2GetReal(c, vp, n, op) });
        if s == fmi2Status::fmi2OK {
            for (r, v) in vr.iter().zip(&out) {
                assert!(v.is_finite(), "fmi2GetReal returned OK with vr {r} = {v}");
            }
        }
        Ok(())
    }

    fn get_other(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let (c, m) = (self.slots[i].c, self.slots[i].model);
        let which = u.int_in_range(0u8..=2)?;
        let typed = match which {
            0 => self.models[m].integers.clone(),
            1 => self.models[m].booleans.clone(),
            _ => Vec::new(),
        };
        let mut vr = self.vrs(u, m, &typed)?;
        let null_out = u.ratio(1, 20)?;
        if null_out && vr.is_empty() {
            vr.push(0);
        }
        let mut ints = vec![0 as c_int; vr.len().max(1)];
        let mut strs: Vec<fmi2String> = vec![std::ptr::null(); vr.len().max(1)];
        let n = vr.len();
        match which {
            0 => {
                let p = mut_ptr_or_null(&mut ints, null_out);
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2GetInteger", || unsafe {
                    fmi2GetInteger(c, vr.as_ptr(), n, p)
                });
            }
            1 => {
                let p = mut_ptr_or_null(&mut ints, null_out);
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2GetBoolean", || unsafe {
                    fmi2GetBoolean(c, vr.as_ptr(), n, p)
                });
            }
            _ => {
                let p = mut_ptr_or_null(&mut strs, null_out);
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2GetString", || unsafe {
                    fmi2GetString(c, vr.as_ptr(), n, p)
                });
            }
        }
        Ok(())
    }

    /// The serialized FMU state of slot `i`, if it can be taken (for the discard oracle).
    fn fingerprint(&mut self, i: usize) -> Option<Vec<u8>> {
        let c = self.slots[i].c;
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let s = self.call("fmi2GetFMUstate", || unsafe { fmi2GetFMUstate(c, &mut st) });
        if s != fmi2Status::fmi2OK {
            return None;
        }
        let mut size = 0usize;
        let mut out = None;
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let s = self.call("fmi2SerializedFMUstateSize", || unsafe {
            fmi2SerializedFMUstateSize(c, st, &mut size)
        });
        if s == fmi2Status::fmi2OK {
            let mut buf = vec![0u8; size];
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            let s = self.call("fmi2SerializeFMUstate", || unsafe {
                fmi2SerializeFMUstate(c, st, buf.as_mut_ptr().cast(), size)
            });
            if s == fmi2Status::fmi2OK {
                out = Some(buf);
            }
        }
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        self.call("fmi2FreeFMUstate", || unsafe {
            fmi2FreeFMUstate(c, &mut st)
        });
        out
    }

    fn set(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let (c, m) = (self.slots[i].c, self.slots[i].model);
        let which = u.int_in_range(0u8..=9)?;
        let typed = match which {
            0..=5 => self.models[m].reals.clone(),
            6 | 7 => self.models[m].integers.clone(),
            8 => self.models[m].booleans.clone(),
            _ => Vec::new(),
        };
        let mut vr = self.vrs(u, m, &typed)?;
        let null_vr = u.ratio(1, 25)?;
        let null_val = u.ratio(1, 25)?;
        if (null_vr || null_val) && vr.is_empty() {
            vr.push(0); // a NULL array with n > 0; the other array is valid for n
        }
        let n = vr.len();
        let n_arg = n;
        let vp = ptr_or_null(&vr, null_vr);
        let before = if n == 1 { self.fingerprint(i) } else { None };
        let s = match which {
            0..=5 => {
                let vals = draws(u, n.max(1), special_f64)?;
                let p = ptr_or_null(&vals, null_val);
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2SetReal", || unsafe { fmi2SetReal(c, vp, n_arg, p) })
            }
            6 | 7 => {
                let vals = draws(u, n.max(1), special_i32)?;
                let p = ptr_or_null(&vals, null_val);
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2SetInteger", || unsafe {
                    fmi2SetInteger(c, vp, n_arg, p)
                })
            }
            8 => {
                let vals = draws(u, n.max(1), special_bool)?;
                let p = ptr_or_null(&vals, null_val);
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2SetBoolean", || unsafe {
                    fmi2SetBoolean(c, vp, n_arg, p)
                })
            }
            _ => {
                let texts = [c"".as_ptr(), c"%s%n".as_ptr(), std::ptr::null()];
                let vals: Vec<*const c_char> = (0..n.max(1)).map(|k| texts[k % 3]).collect();
                let p = ptr_or_null(&vals, null_val);
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2SetString", || unsafe {
                    fmi2SetString(c, vp, n_arg, p)
                })
            }
        };
        if s == fmi2Status::fmi2Discard && !null_vr && !null_val {
            if let Some(b) = before {
                let after = self.fingerprint(i);
                assert!(
                    after.as_ref() == Some(&b),
                    "a one-value fmi2Set* returned fmi2Discard but changed the FMU state \
                     (vr {vr:?}, model {m})"
                );
            }
        }
        Ok(())
    }

    fn do_step(&mut self, u: &mut Unstructured, burst: bool) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let (c, m) = (self.slots[i].c, self.slots[i].model);
        let count = if burst {
            u.int_in_range(1usize..=64)?
        } else {
            1
        };
        let h = if burst {
            *u.choose(&[1e-3, 1e-2, 1e-4])?
        } else {
            step_size(u)?
        };
        for _ in 0..count {
            let t = match (burst, u.int_in_range(0u8..=7)?) {
                (true, _) | (false, 0..=5) => self.slots[i].t,
                (false, 6) => self.slots[i].t + h,
                _ => special_f64(u)?,
            };
            if burst && !self.models[m].reals.is_empty() && u.ratio(1, 3)? {
                let vr = *u.choose(&self.models[m].reals)?;
                let v = special_f64(u)?;
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2SetReal", || unsafe { fmi2SetReal(c, &vr, 1, &v) });
            }
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            let s = self.status("fmi2DoStep", || unsafe { fmi2DoStep(c, t, h, fmi2True) });
            if s == fmi2Status::fmi2OK {
                self.slots[i].t = t + h;
            } else if burst {
                break;
            }
        }
        Ok(())
    }

    fn simple(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let c = self.slots[i].c;
        match u.int_in_range(0u8..=6)? {
            0 => {
                let (tol, start, stop) = (special_f64(u)?, special_f64(u)?, special_f64(u)?);
                let (a, b) = (special_bool(u)?, special_bool(u)?);
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                let s = self.status("fmi2SetupExperiment", || unsafe {
                    fmi2SetupExperiment(c, a, tol, start, b, stop)
                });
                if s == fmi2Status::fmi2OK {
                    self.slots[i].t = start;
                }
            }
            1 => {
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2EnterInitializationMode", || unsafe {
                    fmi2EnterInitializationMode(c)
                });
            }
            2 => {
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2ExitInitializationMode", || unsafe {
                    fmi2ExitInitializationMode(c)
                });
            }
            3 => {
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2Terminate", || unsafe { fmi2Terminate(c) });
            }
            4 => {
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                if self.status("fmi2Reset", || unsafe { fmi2Reset(c) }) == fmi2Status::fmi2OK {
                    self.slots[i].t = 0.0;
                }
            }
            5 => {
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2CancelStep", || unsafe { fmi2CancelStep(c) });
            }
            _ => {
                let s = self.slots.swap_remove(i);
                self.free(s);
            }
        }
        Ok(())
    }

    fn status_queries(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let c = self.slots[i].c;
        let kind: fmi2StatusKind = if u.arbitrary()? {
            u.int_in_range(0..=3)?
        } else {
            u.arbitrary()?
        };
        let null = u.ratio(1, 10)?;
        let mut st = fmi2Status::fmi2OK;
        let mut r = 0.0;
        let mut n: c_int = 0;
        let mut p: fmi2String = std::ptr::null();
        macro_rules! q {
            ($f:ident, $v:expr) => {{
                let v = if null { std::ptr::null_mut() } else { $v };
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status(stringify!($f), || unsafe { $f(c, kind, v) });
            }};
        }
        match u.int_in_range(0u8..=4)? {
            0 => q!(fmi2GetStatus, &mut st),
            1 => q!(fmi2GetRealStatus, &mut r),
            2 => q!(fmi2GetIntegerStatus, &mut n),
            3 => q!(fmi2GetBooleanStatus, &mut n),
            _ => q!(fmi2GetStringStatus, &mut p),
        }
        Ok(())
    }

    fn unsupported(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let c = self.slots[i].c;
        let n = u.int_in_range(0usize..=3)?;
        use std::ptr::{null, null_mut};
        match u.int_in_range(0u8..=3)? {
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            0 => self.status("fmi2GetDirectionalDerivative", || unsafe {
                fmi2GetDirectionalDerivative(c, null(), n, null(), n, null(), null_mut())
            }),
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            1 => self.status("fmi2SetRealInputDerivatives", || unsafe {
                fmi2SetRealInputDerivatives(c, null(), n, null(), null())
            }),
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            2 => self.status("fmi2GetRealOutputDerivatives", || unsafe {
                fmi2GetRealOutputDerivatives(c, null(), n, null(), null_mut())
            }),
            _ => {
                let cats = [
                    c"logEvents".as_ptr(),
                    c"logStatusDiscard".as_ptr(),
                    c"logAll".as_ptr(),
                    c"noSuchCategory".as_ptr(),
                    c"%s%n".as_ptr(),
                    std::ptr::null(),
                ];
                let mut list = Vec::new();
                for _ in 0..n {
                    list.push(*u.choose(&cats)?);
                }
                let on = special_bool(u)?;
                let p = if u.ratio(1, 8)? {
                    std::ptr::null()
                } else {
                    list.as_ptr()
                };
                let k = if p.is_null() { n.max(1) } else { n };
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2SetDebugLogging", || unsafe {
                    fmi2SetDebugLogging(c, on, k, p)
                })
            }
        };
        Ok(())
    }

    fn get_state(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let c = self.slots[i].c;
        if u.ratio(1, 20)? {
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            self.status("fmi2GetFMUstate", || unsafe {
                fmi2GetFMUstate(c, std::ptr::null_mut())
            });
            return Ok(());
        }
        // Into a fresh pointer or over an existing state (of any instance or model).
        if !self.states.is_empty() && u.arbitrary()? {
            let k = u.choose_index(self.states.len())?;
            let mut st = self.states[k];
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            self.status("fmi2GetFMUstate", || unsafe { fmi2GetFMUstate(c, &mut st) });
            assert_eq!(st, self.states[k], "an existing FMU state was not reused");
        } else {
            let mut st: fmi2FMUstate = std::ptr::null_mut();
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            let s = self.status("fmi2GetFMUstate", || unsafe { fmi2GetFMUstate(c, &mut st) });
            if s == fmi2Status::fmi2OK {
                assert!(!st.is_null());
                self.keep_state(st);
            } else {
                assert!(st.is_null());
            }
        }
        Ok(())
    }

    fn keep_state(&mut self, st: fmi2FMUstate) {
        if self.states.len() >= MAX_STATES {
            let old = self.states.swap_remove(0);
            self.release_state(old);
        }
        self.states.push(st);
    }

    /// Free a state through any live instance (the glue's states do not belong to one), or a
    /// temporary one.
    fn release_state(&mut self, mut st: fmi2FMUstate) {
        if let Some(s) = self.slots.first() {
            let c = s.c;
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            let r = self.call("fmi2FreeFMUstate", || unsafe {
                fmi2FreeFMUstate(c, &mut st)
            });
            if r == fmi2Status::fmi2OK {
                return;
            }
        }
        let log = TestLogger::new();
        let cb = log.callbacks();
        let guid = self.models[0].guid.as_ptr();
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let c = unsafe {
            fmi2Instantiate(
                c"free".as_ptr(),
                fmi2CoSimulation,
                guid,
                std::ptr::null(),
                &cb,
                fmi2False,
                fmi2False,
            )
        };
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let r = unsafe { fmi2FreeFMUstate(c, &mut st) };
        assert_eq!(r, fmi2Status::fmi2OK, "freeing a state failed");
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        unsafe { fmi2FreeInstance(c) };
    }

    fn set_state(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let c = self.slots[i].c;
        let st = if self.states.is_empty() || u.ratio(1, 20)? {
            std::ptr::null_mut()
        } else {
            self.states[u.choose_index(self.states.len())?]
        };
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let s = self.status("fmi2SetFMUstate", || unsafe { fmi2SetFMUstate(c, st) });
        if s == fmi2Status::fmi2OK {
            // The time came from the state: ask the FMU.
            let mut t = 0.0;
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            let r = unsafe { fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t) };
            if r == fmi2Status::fmi2OK {
                self.slots[i].t = t;
            }
        }
        Ok(())
    }

    fn free_state(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let c = self.slots[i].c;
        match u.int_in_range(0u8..=3)? {
            0 => {
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2FreeFMUstate", || unsafe {
                    fmi2FreeFMUstate(c, std::ptr::null_mut())
                });
            }
            1 => {
                let mut st: fmi2FMUstate = std::ptr::null_mut();
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                self.status("fmi2FreeFMUstate", || unsafe {
                    fmi2FreeFMUstate(c, &mut st)
                });
            }
            _ if !self.states.is_empty() => {
                let k = u.choose_index(self.states.len())?;
                let mut st = self.states[k];
                // SAFETY: every pointer passed is NULL or valid for the length passed, and
                // every instance and FMU state is live (the harness's invariant).
                let s = self.status("fmi2FreeFMUstate", || unsafe {
                    fmi2FreeFMUstate(c, &mut st)
                });
                if s == fmi2Status::fmi2OK {
                    assert!(st.is_null(), "fmi2FreeFMUstate did not clear the pointer");
                    self.states.swap_remove(k);
                }
            }
            _ => {}
        }
        Ok(())
    }

    fn serialize(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let c = self.slots[i].c;
        let st = if self.states.is_empty() || u.ratio(1, 20)? {
            std::ptr::null_mut()
        } else {
            self.states[u.choose_index(self.states.len())?]
        };
        let mut size = 0usize;
        let null_size = u.ratio(1, 20)?;
        let sp = if null_size {
            std::ptr::null_mut()
        } else {
            &mut size
        };
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let s = self.status("fmi2SerializedFMUstateSize", || unsafe {
            fmi2SerializedFMUstateSize(c, st, sp)
        });
        if s != fmi2Status::fmi2OK {
            return Ok(());
        }
        let wrong = match u.int_in_range(0u8..=9)? {
            0 => size.saturating_sub(1),
            1 => size + 1,
            2 => 0,
            _ => size,
        };
        let mut buf = vec![0u8; wrong.max(size)];
        let null_buf = u.ratio(1, 20)?;
        let bp = mut_ptr_or_null(&mut buf, null_buf).cast();
        // SAFETY: every pointer passed is NULL or valid for the length passed, and
        // every instance and FMU state is live (the harness's invariant).
        let s = self.status("fmi2SerializeFMUstate", || unsafe {
            fmi2SerializeFMUstate(c, st, bp, wrong)
        });
        if s == fmi2Status::fmi2OK {
            assert_eq!(wrong, size);
            buf.truncate(size);
            if self.buffers.len() >= MAX_BUFFERS {
                self.buffers.swap_remove(0);
            }
            self.buffers.push(buf);
        }
        Ok(())
    }

    fn deserialize(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let c = self.slots[i].c;
        let mut buf = if self.buffers.is_empty() || u.ratio(1, 10)? {
            let n = u.int_in_range(0usize..=64)?;
            let mut b = b"QFMUSTAT\x02\x00".to_vec();
            b.extend_from_slice(u.bytes(n.min(u.len()))?);
            b
        } else {
            self.buffers[u.choose_index(self.buffers.len())?].clone()
        };
        // Mutate, then (often) re-seal with a valid CRC so the payload decoder is reached.
        let mutations = u.int_in_range(0u8..=4)?;
        for _ in 0..mutations {
            if buf.is_empty() {
                break;
            }
            let at = u.choose_index(buf.len())?;
            match u.int_in_range(0u8..=5)? {
                0 => buf[at] ^= 1 << u.int_in_range(0u8..=7)?,
                1 => buf[at] = u.arbitrary()?,
                2 => buf.truncate(at),
                3 => {
                    let extra = u.int_in_range(1usize..=16)?;
                    for _ in 0..extra {
                        buf.insert(at, u.arbitrary()?);
                    }
                }
                4 => {
                    // A length or version field at an extreme.
                    let v: [u8; 8] =
                        *u.choose(&[[0xff; 8], [0; 8], [0x7f, 0, 0, 0, 0, 0, 0, 0]])?;
                    let end = (at + 8).min(buf.len());
                    buf[at..end].copy_from_slice(&v[..end - at]);
                }
                _ => {
                    let end = (at + 8).min(buf.len());
                    for b in &mut buf[at..end] {
                        *b = u.arbitrary()?;
                    }
                }
            }
        }
        if buf.len() >= 4 && u.ratio(3, 4)? {
            let n = buf.len() - 4;
            let crc = crc32fast::hash(&buf[..n]).to_le_bytes();
            buf[n..].copy_from_slice(&crc);
        }
        let null_buf = u.ratio(1, 30)?;
        let size = if null_buf {
            buf.len().max(1)
        } else {
            buf.len()
        };
        let bp = if null_buf {
            std::ptr::null()
        } else {
            buf.as_ptr().cast()
        };
        if !self.states.is_empty() && u.ratio(1, 3)? {
            let k = u.choose_index(self.states.len())?;
            let mut st = self.states[k];
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            self.status("fmi2DeSerializeFMUstate", || unsafe {
                fmi2DeSerializeFMUstate(c, bp, size, &mut st)
            });
            assert_eq!(st, self.states[k], "an existing FMU state was not reused");
        } else if u.ratio(1, 20)? {
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            self.status("fmi2DeSerializeFMUstate", || unsafe {
                fmi2DeSerializeFMUstate(c, bp, size, std::ptr::null_mut())
            });
        } else {
            let mut st: fmi2FMUstate = std::ptr::null_mut();
            // SAFETY: every pointer passed is NULL or valid for the length passed, and
            // every instance and FMU state is live (the harness's invariant).
            let s = self.status("fmi2DeSerializeFMUstate", || unsafe {
                fmi2DeSerializeFMUstate(c, bp, size, &mut st)
            });
            if s == fmi2Status::fmi2OK {
                self.keep_state(st);
            } else {
                assert!(st.is_null(), "a refused deserialization returned a state");
            }
        }
        Ok(())
    }

    /// [`Harness::status`] for an FMI 3.0 call (its status as FMI 2.0's of the same number).
    fn status3(&mut self, name: &'static str, f: impl FnOnce() -> fmi3Status) -> fmi3Status {
        let mut out = fmi3Status::fmi3OK;
        self.status(name, || {
            out = f();
            match out {
                fmi3Status::fmi3OK => fmi2Status::fmi2OK,
                fmi3Status::fmi3Warning => fmi2Status::fmi2Warning,
                fmi3Status::fmi3Discard => fmi2Status::fmi2Discard,
                fmi3Status::fmi3Error => fmi2Status::fmi2Error,
                fmi3Status::fmi3Fatal => fmi2Status::fmi2Fatal,
            }
        });
        out
    }

    /// An FMI 3.0 instance (good or bad token, Event Mode asked for, with or without a logger),
    /// initialised or not. It joins the slots: every op, FMI 2.0's too, may then drive it (one
    /// instance type behind both APIs), as the FMI 3.0 ops drive the FMI 2.0-made ones.
    fn lifecycle3(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let model = u.choose_index(self.models.len())?;
        let bogus = CString::new("{00000000-0000-0000-0000-000000000000}").unwrap_or_default();
        let token = match u.int_in_range(0u8..=9)? {
            0 => std::ptr::null(),
            1 => bogus.as_ptr(),
            _ => self.models[model].guid.as_ptr(),
        };
        let event_mode = u8::from(u.ratio(1, 10)?);
        let logger: fmi3LogMessageCallback = if u.ratio(1, 4)? { None } else { Some(log3) };
        let logging = u8::from(u.arbitrary::<bool>()?);
        let model_exchange = u.ratio(1, 3)?;
        self.current_model = model;
        self.current_slot = None;
        let (c, f, good) = if model_exchange {
            // SAFETY: every pointer passed is NULL or valid (the token and name
            // NUL-terminated); the logger ignores its environment.
            let c = self.call("fmi3InstantiateModelExchange", || unsafe {
                fmi3InstantiateModelExchange(
                    c"fuzz3me".as_ptr(),
                    token,
                    std::ptr::null(),
                    0,
                    logging,
                    std::ptr::null_mut(),
                    logger,
                )
            });
            let good = token == self.models[model].guid.as_ptr() && self.models[model].n_states > 0;
            (c, "fmi3InstantiateModelExchange", good)
        } else {
            // SAFETY: every pointer passed is NULL or valid (the token and name
            // NUL-terminated); no intermediate-update callback; the logger ignores its
            // environment.
            let c = self.call("fmi3InstantiateCoSimulation", || unsafe {
                fmi3InstantiateCoSimulation(
                    c"fuzz3".as_ptr(),
                    token,
                    std::ptr::null(),
                    0,
                    logging,
                    event_mode,
                    0,
                    std::ptr::null(),
                    0,
                    std::ptr::null_mut(),
                    logger,
                    None,
                )
            });
            let good = token == self.models[model].guid.as_ptr() && event_mode == 0;
            (c, "fmi3InstantiateCoSimulation", good)
        };
        assert_eq!(!c.is_null(), good, "{f}: token {good}");
        if c.is_null() {
            self.stats.coverage.insert((model, f, -1, String::new()));
            return Ok(());
        }
        let mut t = 0.0;
        if u.ratio(3, 4)? {
            let start = if u.ratio(1, 4)? { special_f64(u)? } else { 0.0 };
            // SAFETY: `c` is live.
            let s = self.status3("fmi3EnterInitializationMode", || unsafe {
                fmi3EnterInitializationMode(c, 0, 0.0, start, 0, 0.0)
            });
            // SAFETY: `c` is live.
            self.status3("fmi3ExitInitializationMode", || unsafe {
                fmi3ExitInitializationMode(c)
            });
            if s == fmi3Status::fmi3OK {
                t = start;
            }
        }
        if self.slots.len() >= MAX_SLOTS {
            let old = self.slots.swap_remove(0);
            self.free(old);
        }
        let log = TestLogger::new();
        let callbacks = Box::new(log.callbacks());
        self.slots.push(Slot {
            c,
            model,
            log,
            _callbacks: callbacks,
            t,
        });
        Ok(())
    }

    /// One FMI 3.0 call with drawn arguments on any instance.
    fn call3(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let (c, m) = (self.slots[i].c, self.slots[i].model);
        let time_vr = self.models[m].n_vars;
        match u.int_in_range(0u8..=11)? {
            0 | 1 => {
                let mut vr = self.vrs(u, m, &self.models[m].reals)?;
                if u.ratio(1, 4)? {
                    vr.push(time_vr);
                }
                let n = vr.len();
                let nv = if u.ratio(1, 10)? { n + 1 } else { n };
                let mut out = vec![f64::MIN; nv];
                let null = u.ratio(1, 20)?;
                let op = mut_ptr_or_null(&mut out, null);
                // SAFETY: `vr` holds `n` values, `out` `nv` >= n (or NULL); `c` is live.
                let s = self.status3("fmi3GetFloat64", || unsafe {
                    fmi3GetFloat64(c, vr.as_ptr(), n, op, nv)
                });
                if s == fmi3Status::fmi3OK {
                    for (r, v) in vr.iter().zip(&out) {
                        assert!(
                            v.is_finite(),
                            "fmi3GetFloat64 returned OK with vr {r} = {v}"
                        );
                    }
                }
            }
            2 | 3 => {
                let mut vr = self.vrs(u, m, &self.models[m].reals)?;
                if u.ratio(1, 10)? {
                    vr.push(time_vr);
                }
                let v: Vec<f64> = (0..vr.len())
                    .map(|_| special_f64(u))
                    .collect::<ArbResult<_>>()?;
                // SAFETY: both arrays hold `vr.len()` values; `c` is live.
                self.status3("fmi3SetFloat64", || unsafe {
                    fmi3SetFloat64(c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len())
                });
            }
            4 => {
                let vr = self.vrs(u, m, &self.models[m].integers)?;
                let v: Vec<i32> = (0..vr.len())
                    .map(|_| special_i32(u))
                    .collect::<ArbResult<_>>()?;
                let mut out = vec![0i32; vr.len()];
                // SAFETY: every array holds `vr.len()` values; `c` is live.
                unsafe {
                    if u.arbitrary()? {
                        self.status3("fmi3SetInt32", || {
                            fmi3SetInt32(c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len())
                        });
                    } else {
                        self.status3("fmi3GetInt32", || {
                            fmi3GetInt32(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), out.len())
                        });
                    }
                }
            }
            5 => {
                let vr = self.vrs(u, m, &self.models[m].booleans)?;
                // Any byte as a C bool in; only false/true written out.
                let bytes: Vec<u8> = (0..vr.len())
                    .map(|_| u.arbitrary())
                    .collect::<ArbResult<_>>()?;
                let mut out = vec![false; vr.len()];
                // SAFETY: every array holds `vr.len()` values; `c` is live.
                unsafe {
                    if u.arbitrary()? {
                        self.status3("fmi3SetBoolean", || {
                            fmi3SetBoolean(c, vr.as_ptr(), vr.len(), bytes.as_ptr(), bytes.len())
                        });
                    } else {
                        self.status3("fmi3GetBoolean", || {
                            fmi3GetBoolean(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), out.len())
                        });
                    }
                }
            }
            6 | 7 => {
                let h = step_size(u)?;
                let t = match u.int_in_range(0u8..=7)? {
                    0..=5 => self.slots[i].t,
                    6 => self.slots[i].t + h,
                    _ => special_f64(u)?,
                };
                let null_last = u.ratio(1, 20)?;
                let (mut e, mut term, mut early, mut last) = (true, true, true, f64::NAN);
                let lp: *mut f64 = if null_last {
                    std::ptr::null_mut()
                } else {
                    &mut last
                };
                // SAFETY: the out-pointers are valid or NULL; `c` is live.
                let s = self.status3("fmi3DoStep", || unsafe {
                    fmi3DoStep(c, t, h, 0, &mut e, &mut term, &mut early, lp)
                });
                if s == fmi3Status::fmi3OK {
                    assert!(
                        !e && !term && !early && last.is_finite(),
                        "fmi3DoStep({t}, {h}) returned OK with eventHandlingNeeded {e}, \
                         terminateSimulation {term}, earlyReturn {early}, lastSuccessfulTime {last}"
                    );
                    self.slots[i].t = t + h;
                }
            }
            8 => {
                // SAFETY: `c` is live; the other calls take no pointer.
                let (name, s) = unsafe {
                    match u.int_in_range(0u8..=5)? {
                        0 => ("fmi3Terminate", fmi3Terminate(c)),
                        1 => ("fmi3Reset", fmi3Reset(c)),
                        2 => ("fmi3ExitInitializationMode", fmi3ExitInitializationMode(c)),
                        3 => {
                            let start = special_f64(u)?;
                            (
                                "fmi3EnterInitializationMode",
                                fmi3EnterInitializationMode(c, 1, 1e-6, start, 0, 0.0),
                            )
                        }
                        4 => ("fmi3EnterEventMode", fmi3EnterEventMode(c)),
                        _ => ("fmi3SetTime", fmi3SetTime(c, 1.0)),
                    }
                };
                self.status3(name, || s);
                if name == "fmi3Reset" && s == fmi3Status::fmi3OK {
                    self.slots[i].t = 0.0;
                }
            }
            9 => {
                let vr = self.vrs(u, m, &[])?;
                let mut x = vec![0.0f32; vr.len()];
                // SAFETY: arrays of `vr.len()`; `c` is live.
                self.status3("fmi3GetFloat32", || unsafe {
                    fmi3GetFloat32(c, vr.as_ptr(), vr.len(), x.as_mut_ptr(), x.len())
                });
            }
            10 => {
                let mut st: fmi3FMUState = std::ptr::null_mut();
                // SAFETY: `c` is live; `st` a fresh slot.
                let s = self.status3("fmi3GetFMUState", || unsafe { fmi3GetFMUState(c, &mut st) });
                if s == fmi3Status::fmi3OK {
                    assert!(!st.is_null());
                    self.keep_state(st);
                }
            }
            _ => {
                if !self.states.is_empty() {
                    let st = self.states[u.choose_index(self.states.len())?];
                    // SAFETY: `c` and `st` are live.
                    self.status3("fmi3SetFMUState", || unsafe { fmi3SetFMUState(c, st) });
                }
            }
        }
        Ok(())
    }

    /// One Model Exchange call, FMI 2.0's or 3.0's, with drawn arguments on any instance (most
    /// refused on a co-simulation one), or a few explicit Euler steps of the states. Oracles:
    /// states, derivatives and nominals handed out with OK are finite (nominals positive), the
    /// number of states is the model's.
    fn model_exchange(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        let Some(i) = self.slot(u)? else {
            return Ok(());
        };
        let (c, m) = (self.slots[i].c, self.slots[i].model);
        let n_states = self.models[m].n_states;
        let n = match u.int_in_range(0u8..=9)? {
            0 => 0,
            1 => n_states + 1,
            2 => u.int_in_range(0usize..=40)?,
            _ => n_states,
        };
        let null = u.ratio(1, 20)?;
        let fmi3 = u.arbitrary::<bool>()?;
        let mut buf = vec![f64::MIN; n.max(1)];
        let out = mut_ptr_or_null(&mut buf, null);
        let read = |s_ok: bool, what: &str, buf: &[f64], positive: bool| {
            if s_ok {
                for (k, v) in buf[..n].iter().enumerate() {
                    assert!(v.is_finite(), "{what} returned OK with [{k}] = {v}");
                    assert!(!positive || *v > 0.0, "{what} returned OK with [{k}] = {v}");
                }
            }
        };
        match u.int_in_range(0u8..=10)? {
            0 => {
                let t = if u.ratio(1, 2)? {
                    special_f64(u)?
                } else {
                    self.slots[i].t
                };
                if fmi3 {
                    // SAFETY: `c` is live.
                    self.status3("fmi3SetTime", || unsafe { fmi3SetTime(c, t) });
                } else {
                    // SAFETY: `c` is live.
                    self.status("fmi2SetTime", || unsafe { fmi2SetTime(c, t) });
                }
            }
            1 => {
                let x: Vec<f64> = draws(u, n.max(1), special_f64)?;
                let p = ptr_or_null(&x, null);
                if fmi3 {
                    // SAFETY: `x` holds `n` values (or is NULL); `c` is live.
                    self.status3("fmi3SetContinuousStates", || unsafe {
                        fmi3SetContinuousStates(c, p, n)
                    });
                } else {
                    // SAFETY: as above.
                    self.status("fmi2SetContinuousStates", || unsafe {
                        fmi2SetContinuousStates(c, p, n)
                    });
                }
            }
            2 => {
                let ok = if fmi3 {
                    // SAFETY: `buf` holds `n` values (or is NULL); `c` is live.
                    self.status3("fmi3GetContinuousStateDerivatives", || unsafe {
                        fmi3GetContinuousStateDerivatives(c, out, n)
                    }) == fmi3Status::fmi3OK
                } else {
                    // SAFETY: as above.
                    self.status("fmi2GetDerivatives", || unsafe {
                        fmi2GetDerivatives(c, out, n)
                    }) == fmi2Status::fmi2OK
                };
                read(ok, "the derivatives", &buf, false);
            }
            3 => {
                let ok = if fmi3 {
                    // SAFETY: `buf` holds `n` values (or is NULL); `c` is live.
                    self.status3("fmi3GetContinuousStates", || unsafe {
                        fmi3GetContinuousStates(c, out, n)
                    }) == fmi3Status::fmi3OK
                } else {
                    // SAFETY: as above.
                    self.status("fmi2GetContinuousStates", || unsafe {
                        fmi2GetContinuousStates(c, out, n)
                    }) == fmi2Status::fmi2OK
                };
                read(ok, "the states", &buf, false);
            }
            4 => {
                let ok = if fmi3 {
                    // SAFETY: `buf` holds `n` values (or is NULL); `c` is live.
                    self.status3("fmi3GetNominalsOfContinuousStates", || unsafe {
                        fmi3GetNominalsOfContinuousStates(c, out, n)
                    }) == fmi3Status::fmi3OK
                } else {
                    // SAFETY: as above.
                    self.status("fmi2GetNominalsOfContinuousStates", || unsafe {
                        fmi2GetNominalsOfContinuousStates(c, out, n)
                    }) == fmi2Status::fmi2OK
                };
                read(ok, "the nominals", &buf, true);
            }
            5 => {
                if fmi3 {
                    // SAFETY: `buf` holds `n` values (or is NULL); `c` is live.
                    self.status3("fmi3GetEventIndicators", || unsafe {
                        fmi3GetEventIndicators(c, out, n)
                    });
                } else {
                    // SAFETY: as above.
                    self.status("fmi2GetEventIndicators", || unsafe {
                        fmi2GetEventIndicators(c, out, n)
                    });
                }
            }
            6 => {
                let (name, s) = match (fmi3, u.int_in_range(0u8..=2)?) {
                    // SAFETY (all): `c` is live.
                    (false, 0) => ("fmi2EnterEventMode", unsafe { fmi2EnterEventMode(c) }),
                    (false, 1) => ("fmi2EnterContinuousTimeMode", unsafe {
                        fmi2EnterContinuousTimeMode(c)
                    }),
                    (false, _) => {
                        let mut info = fmi2EventInfo::default();
                        let p: *mut fmi2EventInfo = if null {
                            std::ptr::null_mut()
                        } else {
                            &mut info
                        };
                        ("fmi2NewDiscreteStates", unsafe {
                            fmi2NewDiscreteStates(c, p)
                        })
                    }
                    (true, k) => {
                        let s = match k {
                            0 => unsafe { fmi3EnterEventMode(c) },
                            1 => unsafe { fmi3EnterContinuousTimeMode(c) },
                            _ => {
                                let mut f = [false; 5];
                                let mut t = 0.0;
                                let [a, b, d, e, g] = &mut f;
                                let a: *mut bool = if null { std::ptr::null_mut() } else { a };
                                unsafe { fmi3UpdateDiscreteStates(c, a, b, d, e, g, &mut t) }
                            }
                        };
                        self.status3(
                            [
                                "fmi3EnterEventMode",
                                "fmi3EnterContinuousTimeMode",
                                "fmi3UpdateDiscreteStates",
                            ][usize::from(k)],
                            || s,
                        );
                        return Ok(());
                    }
                };
                self.status(name, || s);
            }
            7 => {
                let (mut a, mut b) = (fmi2True, fmi2True);
                let pa: *mut fmi2Boolean = if null { std::ptr::null_mut() } else { &mut a };
                if fmi3 {
                    let (mut a3, mut b3) = (true, true);
                    let pa3: *mut bool = if null { std::ptr::null_mut() } else { &mut a3 };
                    // SAFETY: the out-pointers are valid or NULL; `c` is live.
                    self.status3("fmi3CompletedIntegratorStep", || unsafe {
                        fmi3CompletedIntegratorStep(c, 1, pa3, &mut b3)
                    });
                } else {
                    // SAFETY: as above.
                    self.status("fmi2CompletedIntegratorStep", || unsafe {
                        fmi2CompletedIntegratorStep(c, fmi2True, pa, &mut b)
                    });
                }
            }
            8 => {
                let (mut k, mut ni) = (usize::MAX, usize::MAX);
                // SAFETY: `c` is live; the out-pointers are valid.
                let s = self.status3("fmi3GetNumberOfContinuousStates", || unsafe {
                    fmi3GetNumberOfContinuousStates(c, &mut k)
                });
                if s == fmi3Status::fmi3OK {
                    assert_eq!(k, n_states, "fmi3GetNumberOfContinuousStates");
                }
                // SAFETY: as above.
                let s = self.status3("fmi3GetNumberOfEventIndicators", || unsafe {
                    fmi3GetNumberOfEventIndicators(c, &mut ni)
                });
                if s == fmi3Status::fmi3OK {
                    assert_eq!(ni, 0, "fmi3GetNumberOfEventIndicators");
                }
            }
            _ => {
                // A few explicit Euler steps of the states, as an integrator would take them.
                let h = step_size(u)?;
                let mut x = vec![0.0; n_states];
                let mut dx = vec![0.0; n_states];
                for _ in 0..u.int_in_range(1u8..=8)? {
                    // SAFETY: `x` and `dx` hold `n_states` values; `c` is live.
                    let got = self.status("fmi2GetContinuousStates", || unsafe {
                        fmi2GetContinuousStates(c, x.as_mut_ptr(), n_states)
                    }) == fmi2Status::fmi2OK
                        && self.status("fmi2GetDerivatives", || unsafe {
                            fmi2GetDerivatives(c, dx.as_mut_ptr(), n_states)
                        }) == fmi2Status::fmi2OK;
                    if !got {
                        break;
                    }
                    assert!(x.iter().chain(&dx).all(|v| v.is_finite()), "{x:?} {dx:?}");
                    for (xi, di) in x.iter_mut().zip(&dx) {
                        *xi += h * di;
                    }
                    // SAFETY: as above.
                    self.status("fmi2SetContinuousStates", || unsafe {
                        fmi2SetContinuousStates(c, x.as_ptr(), n_states)
                    });
                }
            }
        }
        Ok(())
    }

    fn op(&mut self, u: &mut Unstructured) -> ArbResult<()> {
        match u.int_in_range(0u8..=25)? {
            21 => self.lifecycle3(u),
            22 | 23 => self.call3(u),
            24 | 25 => self.model_exchange(u),
            0 => self.instantiate(u),
            1 | 2 => self.lifecycle(u),
            3 | 4 => self.get_real(u),
            5 => self.get_other(u),
            6..=8 => self.set(u),
            9 | 10 => self.do_step(u, false),
            11 => self.do_step(u, true),
            12 => self.simple(u),
            13 => self.status_queries(u),
            14 => self.unsupported(u),
            15 => self.get_state(u),
            16 => self.set_state(u),
            17 => self.free_state(u),
            18 => self.serialize(u),
            19 => self.deserialize(u),
            _ => {
                let (a, b) = (fmi2GetVersion(), fmi2GetTypesPlatform());
                assert!(!a.is_null() && !b.is_null());
                Ok(())
            }
        }
    }

    /// Free everything the input left.
    fn cleanup(&mut self) {
        while let Some(st) = self.states.pop() {
            self.release_state(st);
        }
        while let Some(s) = self.slots.pop() {
            s.log.set_hook(None);
            self.free(s);
        }
        self.buffers.clear();
    }
}

/// Run one input; returns the number of FMI calls it made.
fn run_input(data: &[u8], models: &[ModelInfo], stats: &mut Stats, watch: &Watch) -> u64 {
    let calls = stats.calls;
    let mut h = Harness {
        models,
        slots: Vec::new(),
        states: Vec::new(),
        buffers: Vec::new(),
        stats,
        watch,
        current_model: 0,
        current_slot: None,
        trace: std::env::var_os("FUZZ_TRACE").is_some(),
    };
    let mut u = Unstructured::new(data);
    let mut ops = 0;
    while !u.is_empty() && ops < 512 {
        if h.op(&mut u).is_err() {
            break;
        }
        ops += 1;
        // Keep the recorded messages from piling up.
        for s in &h.slots {
            s.log.take();
        }
    }
    h.cleanup();
    h.stats.inputs += 1;
    h.stats.calls - calls
}

fn mutate(rng: &mut fastrand::Rng, corpus: &[Vec<u8>]) -> Vec<u8> {
    if corpus.is_empty() || rng.u8(..10) == 0 {
        let n = rng.usize(1..2048);
        return (0..n).map(|_| rng.u8(..)).collect();
    }
    let mut d = corpus[rng.usize(..corpus.len())].clone();
    for _ in 0..rng.usize(1..8) {
        let len = d.len();
        match rng.u8(..7) {
            0 if len > 0 => {
                let i = rng.usize(..len);
                d[i] ^= 1 << rng.u8(..8);
            }
            1 if len > 0 => {
                let i = rng.usize(..len);
                d[i] = rng.u8(..);
            }
            2 => {
                let at = rng.usize(..=len);
                let n = rng.usize(1..64);
                let chunk: Vec<u8> = (0..n).map(|_| rng.u8(..)).collect();
                d.splice(at..at, chunk);
            }
            3 if len > 1 => {
                let a = rng.usize(..len);
                let b = rng.usize(a..len);
                d.drain(a..b);
            }
            4 if len > 1 => {
                // Duplicate a chunk (repeats whole call sequences).
                let a = rng.usize(..len);
                let b = rng.usize(a..len.min(a + 256));
                let chunk = d[a..b].to_vec();
                let at = rng.usize(..=d.len());
                d.splice(at..at, chunk);
            }
            5 => {
                // Splice with another input.
                let o = &corpus[rng.usize(..corpus.len())];
                if !o.is_empty() {
                    let a = rng.usize(..o.len());
                    let at = rng.usize(..=d.len());
                    d.truncate(at);
                    d.extend_from_slice(&o[a..]);
                }
            }
            _ => {}
        }
    }
    d.truncate(8192);
    d
}

fn load_corpus(dir: &Path) -> Vec<Vec<u8>> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|r| r.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    files.sort();
    files.iter().filter_map(|p| std::fs::read(p).ok()).collect()
}

struct Options {
    seconds: f64,
    calls: u64,
    seed: u64,
    corpus: PathBuf,
    save: Option<PathBuf>,
    hang_ms: u64,
    replay: Option<PathBuf>,
    minimize: Option<PathBuf>,
}

fn options() -> Result<Options, String> {
    let mut o = Options {
        seconds: 60.0,
        calls: u64::MAX,
        seed: 1,
        corpus: PathBuf::from("fuzz/corpus"),
        save: None,
        hang_ms: 20_000,
        replay: None,
        minimize: None,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut val = || args.next().ok_or(format!("{a} needs a value"));
        let bad = |e: &dyn std::fmt::Display| format!("{a}: {e}");
        match a.as_str() {
            "--seconds" => o.seconds = val()?.parse().map_err(|e| bad(&e))?,
            "--calls" => o.calls = val()?.parse().map_err(|e| bad(&e))?,
            "--seed" => o.seed = val()?.parse().map_err(|e| bad(&e))?,
            "--corpus" => o.corpus = PathBuf::from(val()?),
            "--save-corpus" => o.save = Some(PathBuf::from(val()?)),
            "--hang-ms" => o.hang_ms = val()?.parse().map_err(|e| bad(&e))?,
            "--replay" => o.replay = Some(PathBuf::from(val()?)),
            "--minimize" => o.minimize = Some(PathBuf::from(val()?)),
            _ => return Err(format!("unknown argument {a} (see the source's header)")),
        }
    }
    Ok(o)
}

fn main() {
    let opt = match options() {
        Ok(o) => o,
        Err(e) => {
            eprintln!("fuzz-fmi: {e}");
            std::process::exit(2);
        }
    };
    let watch = Arc::new(Watch {
        epoch: Instant::now(),
        started_ns: AtomicU64::new(0),
        name: std::sync::Mutex::new(""),
    });
    // A panic inside an FMU call is caught by the glue (fmi2Fatal, the instance is lost): each
    // one but the test model's requested panic is a finding, recorded here by location. Panics
    // of the harness itself (oracle failures) print as usual and end the run.
    let panics: Arc<std::sync::Mutex<std::collections::BTreeMap<String, u64>>> = Arc::default();
    {
        let default_hook = std::panic::take_hook();
        let panics = Arc::clone(&panics);
        let watch = Arc::clone(&watch);
        std::panic::set_hook(Box::new(move |p| {
            let payload = p.payload();
            let msg = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            if msg == "test panic requested" {
                return;
            }
            if watch.started_ns.load(Ordering::SeqCst) == 0 {
                default_hook(p);
                return;
            }
            let at = p.location().map(|l| l.to_string()).unwrap_or_default();
            let key = format!("{msg} (at {at})");
            if let Ok(mut m) = panics.lock() {
                let n = m.entry(key.clone()).or_insert(0);
                if *n == 0 {
                    eprintln!("fuzz-fmi: PANIC inside an FMU call: {key}");
                }
                *n += 1;
            }
        }));
    }
    let models = vec![
        info::<Controller>(),
        info::<Plant>(),
        info::<Scenario>(),
        info::<Sensor>(),
        info::<Integrator>(),
        info::<Echo>(),
    ];
    assert_eq!(
        models.len(),
        all_models(quadrotor_fmu::MODELS).count(),
        "a model is missing"
    );
    {
        let watch = Arc::clone(&watch);
        let limit = opt.hang_ms;
        std::thread::spawn(move || loop {
            std::thread::sleep(Duration::from_millis(100));
            let s = watch.started_ns.load(Ordering::SeqCst);
            if s == 0 {
                continue;
            }
            let now = watch.epoch.elapsed().as_nanos() as u64;
            if now.saturating_sub(s) > limit * 1_000_000 {
                let name = watch.name.lock().map(|n| *n).unwrap_or("?");
                eprintln!(
                    "fuzz-fmi: HANG: {name} has run for more than {limit} ms; the input is \
                     target/fuzz/current.bin (replay with --replay)"
                );
                std::process::abort();
            }
        });
    }
    let mut stats = Stats::default();
    if let Some(file) = &opt.replay {
        let data = std::fs::read(file).unwrap_or_default();
        let n = run_input(&data, &models, &mut stats, &watch);
        println!(
            "fuzz-fmi: replayed {} ({} bytes): {n} calls",
            file.display(),
            data.len()
        );
        std::process::exit(report_panics(&panics));
    }
    if let Some(out) = &opt.minimize {
        minimize(&opt.corpus, out, &models, &watch);
        std::process::exit(report_panics(&panics));
    }
    let _ = std::fs::create_dir_all("target/fuzz");
    let current = Path::new("target/fuzz/current.bin");
    let mut corpus = load_corpus(&opt.corpus);
    let seeds = corpus.len();
    let mut rng = fastrand::Rng::with_seed(opt.seed);
    let start = Instant::now();
    let budget = Duration::from_secs_f64(opt.seconds);
    let mut next_report = Duration::from_secs(10);
    let mut added = 0usize;
    let mut k = 0usize;
    while start.elapsed() < budget && stats.calls < opt.calls {
        // First every seed as it is, then mutations.
        let data = if k < seeds {
            corpus[k].clone()
        } else {
            mutate(&mut rng, &corpus)
        };
        k += 1;
        let _ = std::fs::write(current, &data);
        let before = stats.coverage.len();
        run_input(&data, &models, &mut stats, &watch);
        let panicked = panics.lock().map(|m| m.len()).unwrap_or(0) > 0;
        if panicked {
            let name = format!("target/fuzz/panic-{:08x}.bin", crc32fast::hash(&data));
            let _ = std::fs::write(&name, &data);
            eprintln!("fuzz-fmi: the input is {name} (replay with --replay)");
            break;
        }
        if stats.coverage.len() > before && k > seeds {
            corpus.push(data.clone());
            added += 1;
            if let Some(dir) = &opt.save {
                let _ = std::fs::create_dir_all(dir);
                let name = format!("{:08x}.bin", crc32fast::hash(&data));
                let _ = std::fs::write(dir.join(name), &data);
            }
        }
        if start.elapsed() > next_report {
            next_report += Duration::from_secs(60);
            eprintln!(
                "fuzz-fmi: {:.0} s, {} inputs, {} calls, coverage {}, longest call {:?} ({}), \
                 most CPU {:?} ({})",
                start.elapsed().as_secs_f64(),
                stats.inputs,
                stats.calls,
                stats.coverage.len(),
                stats.max_call,
                stats.max_call_name,
                stats.max_cpu,
                stats.max_cpu_name
            );
        }
    }
    let _ = std::fs::remove_file(current);
    println!(
        "fuzz-fmi: {} inputs ({} seeds, {added} new), {} FMI calls ({} FMI 3.0, {} Model \
         Exchange) in {:.1} s, coverage {} (model, function, status, reason) combinations, \
         longest call {:.3} ms wall ({}), {:.3} ms CPU ({}), {} calls over 1 s",
        stats.inputs,
        seeds,
        stats.calls,
        stats.calls3,
        stats.calls_me,
        start.elapsed().as_secs_f64(),
        stats.coverage.len(),
        stats.max_call.as_secs_f64() * 1e3,
        stats.max_call_name,
        stats.max_cpu.as_secs_f64() * 1e3,
        stats.max_cpu_name,
        stats.slow_calls,
    );
    std::process::exit(report_panics(&panics));
}

/// CPU time of the calling thread.
fn thread_cpu_time() -> Duration {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec; CLOCK_THREAD_CPUTIME_ID needs nothing else.
    let r = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    if r != 0 {
        return Duration::ZERO;
    }
    Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32)
}

/// Write to `out` a small subset of the corpus with the same coverage (greedy set cover,
/// smallest inputs first among equals).
fn minimize(dir: &Path, out: &Path, models: &[ModelInfo], watch: &Watch) {
    let mut entries: Vec<(Vec<u8>, Coverage)> = Vec::new();
    for data in load_corpus(dir) {
        let mut stats = Stats::default();
        run_input(&data, models, &mut stats, watch);
        // Coarser than the run's coverage (the first three words of each message), so the
        // committed seed corpus stays small.
        let coarse = stats
            .coverage
            .into_iter()
            .map(|(m, f, s, shape)| {
                let head: Vec<&str> = shape.split(' ').take(3).collect();
                (m, f, s, head.join(" "))
            })
            .collect();
        entries.push((data, coarse));
    }
    let total: BTreeSet<_> = entries.iter().flat_map(|e| e.1.iter().cloned()).collect();
    let mut covered = BTreeSet::new();
    let mut chosen = Vec::new();
    loop {
        let best = entries
            .iter()
            .enumerate()
            .map(|(i, e)| {
                (
                    e.1.difference(&covered).count(),
                    std::cmp::Reverse(e.0.len()),
                    i,
                )
            })
            .max();
        match best {
            Some((gain, _, i)) if gain > 0 => {
                covered.extend(entries[i].1.iter().cloned());
                chosen.push(i);
            }
            _ => break,
        }
    }
    let _ = std::fs::create_dir_all(out);
    for &i in &chosen {
        let data = &entries[i].0;
        let name = format!("{:08x}.bin", crc32fast::hash(data));
        let _ = std::fs::write(out.join(name), data);
    }
    println!(
        "fuzz-fmi: minimized {} inputs to {} with the same coverage ({})",
        entries.len(),
        chosen.len(),
        total.len()
    );
}

/// Print the panics caught inside FMU calls; the exit status (1 if there was any).
fn report_panics(panics: &std::sync::Mutex<std::collections::BTreeMap<String, u64>>) -> i32 {
    let m = panics.lock().map(|m| m.clone()).unwrap_or_default();
    if m.is_empty() {
        println!("fuzz-fmi: no crash, hang, panic or oracle failure");
        return 0;
    }
    for (k, n) in &m {
        println!("fuzz-fmi: FAILED: {n} panic(s) inside FMU calls: {k}");
    }
    1
}
