//! Hand-written FMI 3.0 C types (`fmi3PlatformTypes.h`, `fmi3FunctionTypes.h`), no bindgen.
//!
//! As in [`types`](super::types), what the *caller* passes in is read without trusting it: a C
//! `bool` (`fmi3Boolean`) is taken as a byte ([`fmi3BooleanIn`]), since a Rust `bool` holding any
//! value but 0 or 1 would be undefined behaviour.
#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use core::ffi::{c_char, c_void};

use super::state::Status;
use super::types::fmi2Status;

/// Opaque pointer to an FMU instance.
pub type fmi3Instance = *mut c_void;
/// Opaque pointer the master passes back to its callbacks.
pub type fmi3InstanceEnvironment = *mut c_void;
/// Opaque pointer to a saved FMU state.
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// A C `bool` written by the FMU (always 0 or 1).
pub type fmi3Boolean = bool;
/// A C `bool` passed in by the master, read as its byte: non-zero is true.
pub type fmi3BooleanIn = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = bool;

/// `fmi3Version` as returned by `fmi3GetVersion`.
pub const fmi3Version: &core::ffi::CStr = c"3.0";

/// Return status of every FMI 3.0 function (only ever produced by the FMU).
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum fmi3Status {
    fmi3OK = 0,
    fmi3Warning = 1,
    fmi3Discard = 2,
    fmi3Error = 3,
    fmi3Fatal = 4,
}

impl From<fmi2Status> for fmi3Status {
    /// The same outcome under FMI 3.0's name (`fmi2Pending`, which FMI 3.0 lacks and the glue
    /// never returns, as an error).
    fn from(s: fmi2Status) -> Self {
        match s {
            fmi2Status::fmi2OK => fmi3Status::fmi3OK,
            fmi2Status::fmi2Warning => fmi3Status::fmi3Warning,
            fmi2Status::fmi2Discard => fmi3Status::fmi3Discard,
            fmi2Status::fmi2Error | fmi2Status::fmi2Pending => fmi3Status::fmi3Error,
            fmi2Status::fmi2Fatal => fmi3Status::fmi3Fatal,
        }
    }
}

impl From<Status> for fmi3Status {
    fn from(s: Status) -> Self {
        fmi2Status::from(s).into()
    }
}

/// `fmi3DependencyKind`.
pub type fmi3DependencyKind = core::ffi::c_int;
/// `fmi3IntervalQualifier`.
pub type fmi3IntervalQualifier = core::ffi::c_int;

/// The master's logger: not variadic (FMI 3.0 passes the finished message), and optional.
pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;

/// `fmi3IntermediateUpdateCallback` (never called: `providesIntermediateUpdate="false"`).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        intermediateUpdateTime: fmi3Float64,
        intermediateVariableSetRequested: fmi3Boolean,
        intermediateVariableGetAllowed: fmi3Boolean,
        intermediateStepFinished: fmi3Boolean,
        canReturnEarly: fmi3Boolean,
        earlyReturnRequested: *mut fmi3Boolean,
        earlyReturnTime: *mut fmi3Float64,
    ),
>;

/// `fmi3ClockUpdateCallback` (scheduled execution, not supported).
pub type fmi3ClockUpdateCallback =
    Option<unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment)>;
/// `fmi3LockPreemptionCallback` / `fmi3UnlockPreemptionCallback` (scheduled execution).
pub type fmi3PreemptionCallback = Option<unsafe extern "C" fn()>;
