//! The exported FMI 3.0 C API (co-simulation and Model Exchange), over the same instances, variable tables, guard and
//! state table as FMI 2.0's ([`exports`](super::exports), [`state::fmi3`](super::state::fmi3)).
//!
//! What FMI 3.0 changes, and how the glue meets it:
//! - one entry point per type: `fmi3GetFloat64`/`fmi3SetFloat64` are FMI 2.0's Real access,
//!   `Int32` its Integer, `Boolean` its Boolean (a C `bool`, read as a byte); the types no model
//!   has (Float32, Int8 … UInt64, String, Binary) refuse every value reference. Every variable
//!   is a scalar, so `nValues` must equal `nValueReferences`;
//! - the independent variable `time`, value reference = the table's length
//!   ([`time_value_reference`](super::xml3::time_value_reference)), read as the instance's time and never set;
//! - `fmi3EnterInitializationMode` takes FMI 2.0's `fmi2SetupExperiment` arguments;
//! - `fmi3DoStep` reports `eventHandlingNeeded`, `terminateSimulation` and `earlyReturn` (always
//!   false: no events, no early return) and `lastSuccessfulTime`;
//! - the logger is FMI 3.0's `logMessage` (no format; NULL logs nothing);
//! - Model Exchange, for a model with continuous states, as FMI 2.0's: Event Mode after
//!   initialization, Continuous-Time Mode, states, derivatives and nominals; no event
//!   indicators, nothing discrete;
//! - Scheduled Execution, Event Mode in co-simulation, clocks and Configuration Mode are not
//!   provided (`hasEventMode="false"`; `eventModeUsed = true` is refused at instantiation): their
//!   functions exist, as the standard requires, and are refused in every state.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
#![deny(unsafe_op_in_unsafe_fn)]

use core::ffi::c_char;

use super::entry::ModelEntry;
use super::exports::{
    c_str_or_empty, create, free_instance, guard, null_arg, slice, slice_mut, Instance,
};
use super::log::Logger;
use super::state::{fmi3 as st, Func, Status};
use super::types::{fmi2Boolean, fmi2Byte};
use super::types3::*;

/// [`guard`] with FMI 3.0's status.
///
/// # Safety
/// As [`guard`]: `c` NULL or a live instance.
#[inline(always)]
unsafe fn g(
    c: fmi3Instance,
    f: &'static Func,
    body: impl FnOnce(&mut Instance) -> Status,
) -> fmi3Status {
    // SAFETY: forwarded from this function's contract.
    unsafe { guard(c, f, body) }.into()
}

impl Instance {
    /// `nValues` must equal `nValueReferences`: every variable is a scalar.
    fn scalars(&self, n: usize, n_values: usize) -> Result<(), Status> {
        if n == n_values {
            return Ok(());
        }
        Err(self.ctx.report(
            Status::Error,
            format_args!(
                "nValues = {n_values} for {n} value references: every variable is a scalar"
            ),
        ))
    }

    /// `fmi3GetFloat64`: FMI 2.0's Real read, and `time`.
    ///
    /// # Safety
    /// `vr` and `out` NULL or valid for `n` elements.
    #[inline(always)]
    unsafe fn get_float64(&mut self, vr: *const u32, n: usize, out: *mut f64, nv: usize) -> Status {
        if let Err(s) = self.scalars(n, nv) {
            return s;
        }
        let time_vr = self.slave.variable_count();
        // SAFETY: forwarded from this function's contract.
        let Some(vrs) = (unsafe { slice(vr, n) }) else {
            return null_arg(&self.ctx, "valueReferences[]");
        };
        if !vrs.contains(&time_vr) {
            // SAFETY: forwarded from this function's contract.
            return unsafe { self.get_real(vr, n, out) };
        }
        // SAFETY: forwarded from this function's contract.
        let Some(outs) = (unsafe { slice_mut(out, n) }) else {
            return null_arg(&self.ctx, "values[]");
        };
        let mut worst = Status::Ok;
        for (r, o) in vrs.iter().zip(outs.iter_mut()) {
            let s = if *r == time_vr {
                *o = self.ctx.time;
                Status::Ok
            } else {
                // SAFETY: one element each, both valid references.
                unsafe { self.get_real(r, 1, o) }
            };
            worst = worst.max(s);
            if worst >= Status::Refused {
                break;
            }
        }
        worst
    }

    /// `fmi3SetFloat64`: FMI 2.0's Real write; `time` cannot be set.
    ///
    /// # Safety
    /// `vr` and `values` NULL or valid for `n` elements.
    #[inline(always)]
    unsafe fn set_float64(&mut self, vr: *const u32, n: usize, v: *const f64, nv: usize) -> Status {
        if let Err(s) = self.scalars(n, nv) {
            return s;
        }
        let time_vr = self.slave.variable_count();
        // SAFETY: forwarded from this function's contract.
        if let Some(vrs) = unsafe { slice(vr, n) } {
            if vrs.contains(&time_vr) {
                return self.ctx.report(
                    Status::Error,
                    format_args!(
                        "the independent variable time (value reference {time_vr}) cannot be set"
                    ),
                );
            }
        }
        // SAFETY: forwarded from this function's contract.
        unsafe { self.set(vr, n, v, |s, x, r, v| s.set_real(x, r, v)) }
    }

    /// `fmi3GetBoolean`: FMI 2.0's Boolean read, one value at a time into C `bool`s.
    ///
    /// # Safety
    /// `vr` and `out` NULL or valid for `n` elements.
    unsafe fn get_boolean3(
        &mut self,
        vr: *const u32,
        n: usize,
        out: *mut bool,
        nv: usize,
    ) -> Status {
        if let Err(s) = self.scalars(n, nv) {
            return s;
        }
        // SAFETY: forwarded from this function's contract.
        let (vrs, outs) = unsafe { (slice(vr, n), slice_mut(out, n)) };
        let (Some(vrs), Some(outs)) = (vrs, outs) else {
            return null_arg(
                &self.ctx,
                if vr.is_null() {
                    "valueReferences[]"
                } else {
                    "values[]"
                },
            );
        };
        let mut worst = Status::Ok;
        for (r, o) in vrs.iter().zip(outs.iter_mut()) {
            let mut b: [fmi2Boolean; 1] = [0];
            let s = self
                .slave
                .get_boolean(&mut self.ctx, core::slice::from_ref(r), &mut b);
            worst = worst.max(s);
            if worst >= Status::Refused {
                break;
            }
            *o = b[0] != 0;
        }
        worst
    }

    /// `fmi3SetBoolean`: FMI 2.0's Boolean write; each C `bool` read as its byte.
    ///
    /// # Safety
    /// `vr` and `values` NULL or valid for `n` elements.
    unsafe fn set_boolean3(&mut self, vr: *const u32, n: usize, v: *const u8, nv: usize) -> Status {
        if let Err(s) = self.scalars(n, nv) {
            return s;
        }
        // SAFETY: forwarded from this function's contract.
        let (vrs, values) = unsafe { (slice(vr, n), slice(v, n)) };
        let (Some(vrs), Some(values)) = (vrs, values) else {
            return null_arg(
                &self.ctx,
                if vr.is_null() {
                    "valueReferences[]"
                } else {
                    "values[]"
                },
            );
        };
        let mut worst = Status::Ok;
        for (r, b) in vrs.iter().zip(values) {
            let b: [fmi2Boolean; 1] = [fmi2Boolean::from(*b != 0)];
            let s = self
                .slave
                .set_boolean(&mut self.ctx, core::slice::from_ref(r), &b);
            worst = worst.max(s);
            if worst >= Status::Refused {
                break;
            }
        }
        worst
    }

    /// `fmi3EnterInitializationMode`: FMI 2.0's `fmi2SetupExperiment`, then its
    /// `fmi2EnterInitializationMode`.
    fn enter_initialization_mode3(&mut self, start: f64) -> Status {
        let s = self.setup_experiment(start);
        if s != Status::Ok {
            return s;
        }
        self.enter_initialization_mode()
    }

    /// `fmi3DoStep`'s body.
    ///
    /// # Safety
    /// The four out-pointers NULL or writable.
    unsafe fn do_step3(
        &mut self,
        t: f64,
        h: f64,
        event_handling_needed: *mut bool,
        terminate: *mut bool,
        early_return: *mut bool,
        last_successful_time: *mut f64,
    ) -> Status {
        for (p, what) in [
            (event_handling_needed, "eventHandlingNeeded"),
            (terminate, "terminateSimulation"),
            (early_return, "earlyReturn"),
        ] {
            if p.is_null() {
                return null_arg(&self.ctx, what);
            }
        }
        if last_successful_time.is_null() {
            return null_arg(&self.ctx, "lastSuccessfulTime");
        }
        let s = self.slave.do_step(&mut self.ctx, t, h);
        // SAFETY: each non-NULL (checked above) and writable per this function's contract.
        unsafe {
            *event_handling_needed = false;
            *terminate = false;
            *early_return = false;
            *last_successful_time = self.ctx.time;
        }
        s
    }
}

/// Why `fmi3GetNumberOfVariableDependencies` and `fmi3GetVariableDependencies` are refused.
const DEPENDENCIES: &str =
    "variable dependencies at run time (modelDescription.xml's ModelStructure has them)";

/// `fmi3Instantiate*` for an interface the glue does not provide: logged through `logMessage`
/// (when given), NULL.
fn refuse_interface(
    f: &'static str,
    log_message: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    what: &str,
) -> fmi3Instance {
    Logger::new3(log_message, env, true).log(
        Status::Error,
        f,
        format_args!("{what} is not supported: this FMU provides co-simulation only"),
    );
    core::ptr::null_mut()
}

// ---------------------------------------------------------------------------------------------
// The C API bodies. Each function forwards to `guard` (through `g`) or to `create`; the SAFETY
// arguments are the caller's obligations under the FMI 3.0 standard, passed on unchanged. The
// exported symbols are defined by `export_fmus!` in the model crate, each a call to its
// namesake here.
// ---------------------------------------------------------------------------------------------

pub extern "C" fn fmi3GetVersion() -> *const c_char {
    fmi3Version.as_ptr()
}

pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3BooleanIn,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `categories`.
    unsafe {
        g(instance, &st::SET_DEBUG_LOGGING, |i| {
            i.set_debug_logging(fmi2Boolean::from(loggingOn != 0), nCategories, categories)
        })
    }
}

/// `fmi3InstantiateCoSimulation` over `models` (the list [`export_fmus!`](crate::export_fmus)
/// defines, plus the test models with the `test-models` feature).
///
/// # Safety
/// As `fmi3InstantiateCoSimulation`: pointer arguments NULL or valid as FMI 3.0 requires.
pub unsafe fn instantiate_co_simulation_from(
    models: &'static [ModelEntry],
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3BooleanIn,
    loggingOn: fmi3BooleanIn,
    eventModeUsed: fmi3BooleanIn,
    _earlyReturnAllowed: fmi3BooleanIn,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    _nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    const F: &str = "fmi3InstantiateCoSimulation";
    // SAFETY: per the master's obligations `instanceName` is NULL or NUL-terminated.
    let name = unsafe { c_str_or_empty(instanceName) };
    let logger = Logger::new3(logMessage, instanceEnvironment, loggingOn != 0);
    let supported = |logger: &Logger| {
        if eventModeUsed == 0 {
            return true;
        }
        logger.log(
            Status::Error,
            F,
            format_args!("eventModeUsed = true is not supported (hasEventMode=\"false\")"),
        );
        false
    };
    // SAFETY: per the master's obligations `instantiationToken` is NULL or NUL-terminated.
    unsafe {
        create(
            models,
            F,
            logger,
            name,
            instantiationToken,
            "instantiationToken",
            false,
            supported,
        )
    }
}

/// `fmi3InstantiateModelExchange` over `models`, for a model with continuous states.
///
/// # Safety
/// As `fmi3InstantiateModelExchange`: pointer arguments NULL or valid as FMI 3.0 requires.
pub unsafe fn instantiate_model_exchange_from(
    models: &'static [ModelEntry],
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3BooleanIn,
    loggingOn: fmi3BooleanIn,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: per the master's obligations `instanceName` is NULL or NUL-terminated.
    let name = unsafe { c_str_or_empty(instanceName) };
    let logger = Logger::new3(logMessage, instanceEnvironment, loggingOn != 0);
    // SAFETY: per the master's obligations `instantiationToken` is NULL or NUL-terminated.
    unsafe {
        create(
            models,
            "fmi3InstantiateModelExchange",
            logger,
            name,
            instantiationToken,
            "instantiationToken",
            true,
            |_| true,
        )
    }
}

pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3BooleanIn,
    _loggingOn: fmi3BooleanIn,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3PreemptionCallback,
    _unlockPreemption: fmi3PreemptionCallback,
) -> fmi3Instance {
    refuse_interface(
        "fmi3InstantiateScheduledExecution",
        logMessage,
        instanceEnvironment,
        "Scheduled Execution",
    )
}

pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: the master's FMI obligations on `instance`.
    unsafe { free_instance(instance, &st::FREE_INSTANCE) }
}

pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    _toleranceDefined: fmi3BooleanIn,
    _tolerance: fmi3Float64,
    startTime: fmi3Float64,
    _stopTimeDefined: fmi3BooleanIn,
    _stopTime: fmi3Float64,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`.
    unsafe {
        g(instance, &st::ENTER_INITIALIZATION_MODE, |i| {
            i.enter_initialization_mode3(startTime)
        })
    }
}

pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`.
    unsafe {
        g(
            instance,
            &st::EXIT_INITIALIZATION_MODE,
            Instance::exit_initialization_mode,
        )
    }
}

pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`.
    unsafe { g(instance, &st::TERMINATE, Instance::terminate) }
}

pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`.
    unsafe { g(instance, &st::RESET, Instance::reset) }
}

// Inlined into the exported symbol of `export_fmus!`: a per-step call.
#[inline]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and the arrays.
    unsafe {
        g(instance, &st::GET_FLOAT64, |i| {
            i.get_float64(valueReferences, nValueReferences, values, nValues)
        })
    }
}

// Inlined into the exported symbol of `export_fmus!`: a per-step call.
#[inline]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and the arrays.
    unsafe {
        g(instance, &st::SET_FLOAT64, |i| {
            i.set_float64(valueReferences, nValueReferences, values, nValues)
        })
    }
}

pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and the arrays.
    unsafe {
        g(instance, &st::GET_INT32, |i| {
            match i.scalars(nValueReferences, nValues) {
                Ok(()) => i.get(valueReferences, nValueReferences, values, |s, x, r, o| {
                    s.get_integer(x, r, o)
                }),
                Err(s) => s,
            }
        })
    }
}

pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and the arrays.
    unsafe {
        g(instance, &st::SET_INT32, |i| {
            match i.scalars(nValueReferences, nValues) {
                Ok(()) => i.set(valueReferences, nValueReferences, values, |s, x, r, v| {
                    s.set_integer(x, r, v)
                }),
                Err(s) => s,
            }
        })
    }
}

pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and the arrays.
    unsafe {
        g(instance, &st::GET_BOOLEAN, |i| {
            i.get_boolean3(valueReferences, nValueReferences, values, nValues)
        })
    }
}

pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3BooleanIn,
    nValues: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and the arrays.
    unsafe {
        g(instance, &st::SET_BOOLEAN, |i| {
            i.set_boolean3(valueReferences, nValueReferences, values, nValues)
        })
    }
}

/// The getter and setter of a type no model has: every value reference is refused (unknown, or
/// of another type), an empty call is `fmi3OK`.
macro_rules! refused_type {
    ($($get:ident, $set:ident, $t:ty, $gf:ident, $sf:ident, $name:literal;)*) => {$(
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $t,
            _nValues: usize,
        ) -> fmi3Status {
            // SAFETY: the master's FMI obligations on `instance` and `valueReferences`; `values`
            // is only checked for NULL.
            unsafe {
                g(instance, &st::$gf, |i| {
                    i.refuse_values(valueReferences, nValueReferences, values.is_null(), $name)
                })
            }
        }

        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $t,
            _nValues: usize,
        ) -> fmi3Status {
            // SAFETY: as the getter's.
            unsafe {
                g(instance, &st::$sf, |i| {
                    i.refuse_values(valueReferences, nValueReferences, values.is_null(), $name)
                })
            }
        }
    )*};
}

refused_type! {
    fmi3GetFloat32, fmi3SetFloat32, fmi3Float32, GET_FLOAT32, SET_FLOAT32, "Float32";
    fmi3GetInt8, fmi3SetInt8, fmi3Int8, GET_INT8, SET_INT8, "Int8";
    fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8, GET_UINT8, SET_UINT8, "UInt8";
    fmi3GetInt16, fmi3SetInt16, fmi3Int16, GET_INT16, SET_INT16, "Int16";
    fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16, GET_UINT16, SET_UINT16, "UInt16";
    fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32, GET_UINT32, SET_UINT32, "UInt32";
    fmi3GetInt64, fmi3SetInt64, fmi3Int64, GET_INT64, SET_INT64, "Int64";
    fmi3GetUInt64, fmi3SetUInt64, fmi3UInt64, GET_UINT64, SET_UINT64, "UInt64";
    fmi3GetString, fmi3SetString, fmi3String, GET_STRING, SET_STRING, "String";
}

pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    values: *mut fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `valueReferences`; `values` is only
    // checked for NULL.
    unsafe {
        g(instance, &st::GET_BINARY, |i| {
            i.refuse_values(
                valueReferences,
                nValueReferences,
                values.is_null(),
                "Binary",
            )
        })
    }
}

pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    values: *const fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    // SAFETY: as fmi3GetBinary's.
    unsafe {
        g(instance, &st::SET_BINARY, |i| {
            i.refuse_values(
                valueReferences,
                nValueReferences,
                values.is_null(),
                "Binary",
            )
        })
    }
}

pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `FMUState`.
    unsafe { g(instance, &st::GET_FMU_STATE, |i| i.get_fmu_state(FMUState)) }
}

pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `FMUState`.
    unsafe { g(instance, &st::SET_FMU_STATE, |i| i.set_fmu_state(FMUState)) }
}

pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `FMUState`.
    unsafe {
        g(instance, &st::FREE_FMU_STATE, |i| {
            i.free_fmu_state(FMUState)
        })
    }
}

pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`, `FMUState` and `size`.
    unsafe {
        g(instance, &st::SERIALIZED_FMU_STATE_SIZE, |i| {
            i.serialized_size(FMUState, size)
        })
    }
}

pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`, `FMUState` and `serializedState`
    // (bytes, whatever C calls them).
    unsafe {
        g(instance, &st::SERIALIZE_FMU_STATE, |i| {
            i.serialize(FMUState, serializedState.cast::<fmi2Byte>(), size)
        })
    }
}

pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`, `serializedState` and `FMUState`.
    unsafe {
        g(instance, &st::DESERIALIZE_FMU_STATE, |i| {
            i.deserialize(serializedState.cast::<fmi2Byte>(), size, FMUState)
        })
    }
}

// Inlined into the exported symbol of `export_fmus!`: a per-step call.
#[inline]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3BooleanIn,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and the four out-pointers.
    unsafe {
        g(instance, &st::DO_STEP, |i| {
            i.do_step3(
                currentCommunicationPoint,
                communicationStepSize,
                eventHandlingNeeded,
                terminateSimulation,
                earlyReturn,
                lastSuccessfulTime,
            )
        })
    }
}

/// Functions of capabilities the FMUs do not declare, and of the modes and interfaces an
/// instance of the glue never enters or provides (Event Mode, Configuration Mode, clocks, Model
/// Exchange, Scheduled Execution): present, as FMI 3.0 requires; refused by the state table
/// (the latter in every state) or, where the table allows the call, by the body (logged,
/// `fmi3Error`).
macro_rules! unsupported {
    ($($name:ident ( $($arg:ident : $t:ty),* ) => $f:ident, $what:expr;)*) => {$(
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $t),*) -> fmi3Status {
            // SAFETY: the master's FMI obligations on `instance`; the other arguments are not
            // accessed.
            unsafe { g(instance, &st::$f, |i| i.unsupported($what)) }
        }
    )*};
}

unsupported! {
    fmi3GetNumberOfVariableDependencies(_valueReference: fmi3ValueReference, _n: *mut usize)
        => GET_NUMBER_OF_VARIABLE_DEPENDENCIES, DEPENDENCIES;
    fmi3GetVariableDependencies(_dependent: fmi3ValueReference,
        _elementIndicesOfDependent: *mut usize, _independents: *mut fmi3ValueReference,
        _elementIndicesOfIndependents: *mut usize, _dependencyKinds: *mut fmi3DependencyKind,
        _nDependencies: usize) => GET_VARIABLE_DEPENDENCIES, DEPENDENCIES;
    fmi3GetDirectionalDerivative(_unknowns: *const fmi3ValueReference, _nUnknowns: usize,
        _knowns: *const fmi3ValueReference, _nKnowns: usize, _seed: *const fmi3Float64,
        _nSeed: usize, _sensitivity: *mut fmi3Float64, _nSensitivity: usize)
        => GET_DIRECTIONAL_DERIVATIVE, "directional derivatives (providesDirectionalDerivatives=false)";
    fmi3GetAdjointDerivative(_unknowns: *const fmi3ValueReference, _nUnknowns: usize,
        _knowns: *const fmi3ValueReference, _nKnowns: usize, _seed: *const fmi3Float64,
        _nSeed: usize, _sensitivity: *mut fmi3Float64, _nSensitivity: usize)
        => GET_ADJOINT_DERIVATIVE, "adjoint derivatives (providesAdjointDerivatives=false)";
    fmi3GetOutputDerivatives(_valueReferences: *const fmi3ValueReference, _nValueReferences: usize,
        _orders: *const fmi3Int32, _values: *mut fmi3Float64, _nValues: usize)
        => GET_OUTPUT_DERIVATIVES, "output derivatives (maxOutputDerivativeOrder=0)";
    fmi3EnterStepMode() => ENTER_STEP_MODE, "Event Mode";
    fmi3EnterConfigurationMode() => ENTER_CONFIGURATION_MODE, "structural parameters";
    fmi3ExitConfigurationMode() => EXIT_CONFIGURATION_MODE, "structural parameters";
    fmi3GetClock(_vr: *const fmi3ValueReference, _n: usize, _values: *mut fmi3Clock)
        => GET_CLOCK, "clocks";
    fmi3SetClock(_vr: *const fmi3ValueReference, _n: usize, _values: *const fmi3BooleanIn)
        => SET_CLOCK, "clocks";
    fmi3GetIntervalDecimal(_vr: *const fmi3ValueReference, _n: usize, _intervals: *mut fmi3Float64,
        _qualifiers: *mut fmi3IntervalQualifier) => GET_INTERVAL_DECIMAL, "clocks";
    fmi3GetIntervalFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64,
        _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier)
        => GET_INTERVAL_FRACTION, "clocks";
    fmi3GetShiftDecimal(_vr: *const fmi3ValueReference, _n: usize, _shifts: *mut fmi3Float64)
        => GET_SHIFT_DECIMAL, "clocks";
    fmi3GetShiftFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64,
        _resolutions: *mut fmi3UInt64) => GET_SHIFT_FRACTION, "clocks";
    fmi3SetIntervalDecimal(_vr: *const fmi3ValueReference, _n: usize, _intervals: *const fmi3Float64)
        => SET_INTERVAL_DECIMAL, "clocks";
    fmi3SetIntervalFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64,
        _resolutions: *const fmi3UInt64) => SET_INTERVAL_FRACTION, "clocks";
    fmi3SetShiftDecimal(_vr: *const fmi3ValueReference, _n: usize, _shifts: *const fmi3Float64)
        => SET_SHIFT_DECIMAL, "clocks";
    fmi3SetShiftFraction(_vr: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64,
        _resolutions: *const fmi3UInt64) => SET_SHIFT_FRACTION, "clocks";
    fmi3EvaluateDiscreteStates() => EVALUATE_DISCRETE_STATES, "Event Mode";
    fmi3ActivateModelPartition(_clockReference: fmi3ValueReference, _activationTime: fmi3Float64)
        => ACTIVATE_MODEL_PARTITION, "Scheduled Execution";
}

// ---------------------------------------------------------------------------------------------
// Model Exchange (FMI 3.0 chapter 3), as FMI 2.0's ([`exports`](super::exports)): an instance
// made by `fmi3InstantiateModelExchange` goes from Initialization Mode to Event Mode; no event
// indicators, no discrete states, nominal values that never change.
// ---------------------------------------------------------------------------------------------

pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`.
    unsafe { g(instance, &st::ENTER_EVENT_MODE, Instance::enter_event_mode) }
}

pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and the six out-pointers.
    unsafe {
        g(instance, &st::UPDATE_DISCRETE_STATES, |i| {
            let flags = [
                (discreteStatesNeedUpdate, "discreteStatesNeedUpdate"),
                (terminateSimulation, "terminateSimulation"),
                (
                    nominalsOfContinuousStatesChanged,
                    "nominalsOfContinuousStatesChanged",
                ),
                (
                    valuesOfContinuousStatesChanged,
                    "valuesOfContinuousStatesChanged",
                ),
                (nextEventTimeDefined, "nextEventTimeDefined"),
            ];
            let [a, b, c, d, e] = flags.map(|(p, what)| (p.is_null(), what));
            let outs = [a, b, c, d, e, (nextEventTime.is_null(), "nextEventTime")];
            match i.refuse_null_outs(&outs) {
                Status::Ok => i.write_outs(&flags, false).max(i.write_out(
                    nextEventTime,
                    0.0,
                    "nextEventTime",
                )),
                refused => refused,
            }
        })
    }
}

pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`.
    unsafe {
        g(
            instance,
            &st::ENTER_CONTINUOUS_TIME_MODE,
            Instance::enter_continuous_time_mode,
        )
    }
}

pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    _noSetFMUStatePriorToCurrentPoint: fmi3BooleanIn,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and the two out-pointers.
    unsafe {
        g(instance, &st::COMPLETED_INTEGRATOR_STEP, |i| {
            let outs = [
                (enterEventMode, "enterEventMode"),
                (terminateSimulation, "terminateSimulation"),
            ];
            i.write_outs(&outs, false)
        })
    }
}

pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`.
    unsafe { g(instance, &st::SET_TIME, |i| i.set_time(time)) }
}

pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `continuousStates`.
    unsafe {
        g(instance, &st::SET_CONTINUOUS_STATES, |i| {
            i.set_continuous_states(continuousStates, nContinuousStates)
        })
    }
}

pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `derivatives`.
    unsafe {
        g(instance, &st::GET_CONTINUOUS_STATE_DERIVATIVES, |i| {
            i.state_array(
                derivatives,
                nContinuousStates,
                "derivatives[]",
                |s, ctx, dx| s.derivatives(ctx, dx),
            )
        })
    }
}

pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    _eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance`; the array is not accessed (it has no
    // element).
    unsafe {
        g(instance, &st::GET_EVENT_INDICATORS, |i| {
            i.no_event_indicators(nEventIndicators)
        })
    }
}

pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `continuousStates`.
    unsafe {
        g(instance, &st::GET_CONTINUOUS_STATES, |i| {
            i.state_array(
                continuousStates,
                nContinuousStates,
                "continuousStates[]",
                |s, ctx, x| s.continuous_states(ctx, x),
            )
        })
    }
}

pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `nominals`.
    unsafe {
        g(instance, &st::GET_NOMINALS_OF_CONTINUOUS_STATES, |i| {
            i.state_array(nominals, nContinuousStates, "nominals[]", |s, _, n| {
                s.nominals(n);
                Status::Ok
            })
        })
    }
}

pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `nEventIndicators`.
    unsafe {
        g(instance, &st::GET_NUMBER_OF_EVENT_INDICATORS, |i| {
            i.write_out(nEventIndicators, 0, "nEventIndicators")
        })
    }
}

pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    // SAFETY: the master's FMI obligations on `instance` and `nContinuousStates`.
    unsafe {
        g(instance, &st::GET_NUMBER_OF_CONTINUOUS_STATES, |i| {
            let n = i.slave.state_count();
            i.write_out(nContinuousStates, n, "nContinuousStates")
        })
    }
}
