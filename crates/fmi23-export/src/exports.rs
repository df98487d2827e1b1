//! The exported FMI 2.0 co-simulation C API.
//!
//! Every entry point is one call to [`guard`], which checks the instance pointer and the state
//! table, catches panics (a panic is logged, returns `fmi2Fatal` and leaves the instance in the
//! `fatal` state, which refuses every further call but `fmi2FreeInstance`), and moves the instance
//! to the `error` state when a call fails with `fmi2Error` (except a read in Initialization Mode
//! refused for a start value that can still be corrected: [`Status::Refused`]).
//!
//! A call on an instance that is already inside a call (a logger callback that calls back into
//! the FMU, or two threads breaking FMI's one-caller-per-instance rule) is refused with
//! `fmi2Error`, unlogged (logging would call the re-entering logger again) and without touching
//! the instance, which goes on with the outer call.
#![allow(non_snake_case, clippy::missing_safety_doc)]
#![deny(unsafe_op_in_unsafe_fn)]

use core::cell::UnsafeCell;
use core::ffi::{c_char, CStr};
use core::sync::atomic::{AtomicBool, Ordering};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::entry::ModelEntry;
use super::instance::{Ctx, FmuState, Slave};
use super::log::Logger;
use super::registry;
use super::state::{self as st, Func, State, Status};
use super::types::*;

/// An instance as seen through `fmi2Component`: a busy flag, and the instance proper, reached
/// only by the call that set the flag.
pub(crate) struct Component {
    busy: AtomicBool,
    inner: UnsafeCell<Instance>,
}

/// The instance proper: glue state and model.
pub(crate) struct Instance {
    pub(crate) ctx: Ctx,
    pub(crate) slave: Box<dyn Slave>,
}

fn panic_message(payload: &(dyn core::any::Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "(no message)"
    }
}

/// Run `body` on the instance `c` as FMI function `f`; see the module documentation.
///
/// # Safety
/// `c` must be NULL or a pointer returned by `fmi2Instantiate` and not yet freed.
pub(crate) unsafe fn guard(
    c: fmi2Component,
    f: &'static Func,
    body: impl FnOnce(&mut Instance) -> Status,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: per this function's contract `c` points to a live `Component` created by
    // `fmi2Instantiate` (a `Box<Component>`). Only a shared reference is formed here: a
    // re-entrant or concurrent call may hold one too.
    let comp = unsafe { &*c.cast::<Component>() };
    if comp
        .busy
        .compare_exchange(false, true, Ordering::Acquire, Ordering::Relaxed)
        .is_err()
    {
        return fmi2Status::fmi2Error;
    }
    // SAFETY: the busy flag was clear and is now set by this call, so no other reference to the
    // instance exists until it is cleared below; every other call is refused above.
    let inst = unsafe { &mut *comp.inner.get() };
    let status = checked(inst, f, body);
    comp.busy.store(false, Ordering::Release);
    status
}

/// The state-table check, the panic barrier and the state update of [`guard`]. What a call
/// that succeeds passes through is inlined into each entry point; the rest (refusals, panics,
/// failed calls) is out of line, so that the path of `fmi2OK` stays short.
#[inline(always)]
fn checked(
    inst: &mut Instance,
    f: &'static Func,
    body: impl FnOnce(&mut Instance) -> Status,
) -> fmi2Status {
    inst.ctx.func = f.name;
    if !f.allowed_in(inst.ctx.state) {
        return refuse_sequence(inst);
    }
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Status::Ok) => fmi2Status::fmi2OK,
        Ok(status) => settle(inst, status),
        Err(payload) => panicked(inst, payload),
    }
}

/// A call the state table does not allow in the instance's state: logged, `fmi2Error`, and the
/// instance goes to `error` (unless it is `fatal`).
#[cold]
#[inline(never)]
fn refuse_sequence(inst: &mut Instance) -> fmi2Status {
    let state = inst.ctx.state;
    inst.ctx.report(
        Status::Error,
        format_args!("illegal call sequence: not allowed in state {state:?}"),
    );
    if state != State::Fatal {
        inst.ctx.state = State::Error;
    }
    fmi2Status::fmi2Error
}

/// A panic in the body: logged, `fmi2Fatal`, and the instance goes to `fatal`.
#[cold]
#[inline(never)]
fn panicked(inst: &mut Instance, payload: Box<dyn core::any::Any + Send>) -> fmi2Status {
    let status = inst.ctx.report(
        Status::Fatal,
        format_args!("panic in the model: {}", panic_message(&*payload)),
    );
    settle(inst, status)
}

/// The state update after a body that did not return `Ok`: `fatal` after `fmi2Fatal`, `error`
/// after `fmi2Error` (unless already `fatal`); the status as the C API's.
#[inline(never)]
fn settle(inst: &mut Instance, status: Status) -> fmi2Status {
    match status {
        Status::Fatal => inst.ctx.state = State::Fatal,
        Status::Error if inst.ctx.state != State::Fatal => inst.ctx.state = State::Error,
        _ => {}
    }
    status.into()
}

/// A slice from a C array; `None` if `n > 0` and the pointer is NULL.
///
/// # Safety
/// If non-NULL, `p` must point to `n` valid, initialised `T` that outlive `'a`.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL and, per this function's contract, valid for `n` elements.
        Some(unsafe { core::slice::from_raw_parts(p, n) })
    }
}

/// A mutable slice from a C array; `None` if `n > 0` and the pointer is NULL.
///
/// # Safety
/// If non-NULL, `p` must point to `n` writable `T`, not aliased, that outlive `'a`.
pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-NULL and, per this function's contract, valid and unaliased for `n`.
        Some(unsafe { core::slice::from_raw_parts_mut(p, n) })
    }
}

#[cold]
#[inline(never)]
pub(crate) fn null_arg(ctx: &Ctx, what: &str) -> Status {
    ctx.report(Status::Error, format_args!("argument {what} is NULL"))
}

type GetFn<T> = fn(&mut dyn Slave, &mut Ctx, &[u32], &mut [T]) -> Status;
type SetFn<T> = fn(&mut dyn Slave, &mut Ctx, &[u32], &[T]) -> Status;

impl Instance {
    /// # Safety
    /// `vr` and `out` must be NULL or valid for `n` elements.
    pub(crate) unsafe fn get<T>(
        &mut self,
        vr: *const u32,
        n: usize,
        out: *mut T,
        g: GetFn<T>,
    ) -> Status {
        // SAFETY: forwarded from this function's contract.
        let (vr, out) = unsafe { (slice(vr, n), slice_mut(out, n)) };
        match (vr, out) {
            (Some(vr), Some(out)) => g(&mut *self.slave, &mut self.ctx, vr, out),
            (None, _) => null_arg(&self.ctx, "vr[]"),
            (_, None) => null_arg(&self.ctx, "value[]"),
        }
    }

    /// # Safety
    /// `vr` and `values` must be NULL or valid for `n` elements.
    pub(crate) unsafe fn set<T>(
        &mut self,
        vr: *const u32,
        n: usize,
        values: *const T,
        s: SetFn<T>,
    ) -> Status {
        // SAFETY: forwarded from this function's contract.
        let (vr, values) = unsafe { (slice(vr, n), slice(values, n)) };
        match (vr, values) {
            (Some(vr), Some(values)) => s(&mut *self.slave, &mut self.ctx, vr, values),
            (None, _) => null_arg(&self.ctx, "vr[]"),
            (_, None) => null_arg(&self.ctx, "value[]"),
        }
    }

    /// `fmi2GetReal`. One value, with the outputs up to date, is the per-step path
    /// (fmucontainer's runtime reads every output in a call of its own): one index into the
    /// model's slots and its getter. Anything else, or a value that is not finite, takes the
    /// general path, which refreshes the outputs, checks and reports.
    ///
    /// # Safety
    /// `vr` and `out` must be NULL or valid for `n` elements.
    #[inline(always)]
    pub(crate) unsafe fn get_real(&mut self, vr: *const u32, n: usize, out: *mut f64) -> Status {
        if n == 1 && !self.ctx.stale && !vr.is_null() && !out.is_null() {
            // SAFETY: non-NULL and, per this function's contract, valid for one element.
            let v = self.slave.peek_real(unsafe { *vr });
            if v.is_finite() {
                // SAFETY: as above.
                unsafe { *out = v };
                return Status::Ok;
            }
        }
        // SAFETY: forwarded from this function's contract.
        unsafe { self.get_reals(vr, n, out) }
    }

    /// The general path of `fmi2GetReal` (out of line, so that the per-step path keeps few
    /// registers).
    ///
    /// # Safety
    /// As [`Instance::get_real`].
    #[inline(never)]
    pub(crate) unsafe fn get_reals(&mut self, vr: *const u32, n: usize, out: *mut f64) -> Status {
        // SAFETY: forwarded from this function's contract.
        unsafe { self.get(vr, n, out, |s, x, r, o| s.get_real(x, r, o)) }
    }

    /// Variables of type `ty` do not exist (String; FMI 3.0's Float32, Int8, …): any value
    /// reference is unknown or of another type.
    ///
    /// # Safety
    /// `vr` must be NULL or valid for `n` elements.
    pub(crate) unsafe fn refuse_values(
        &mut self,
        vr: *const u32,
        n: usize,
        values_null: bool,
        ty: &str,
    ) -> Status {
        // SAFETY: forwarded from this function's contract.
        match unsafe { slice(vr, n) } {
            None => null_arg(&self.ctx, "vr[]"),
            Some(_) if values_null && n > 0 => null_arg(&self.ctx, "value[]"),
            Some([]) => Status::Ok,
            Some([first, ..]) => self.slave.refuse_type(&self.ctx, *first, ty),
        }
    }

    /// # Safety
    /// `categories` must be NULL or valid for `n` NUL-terminated strings.
    pub(crate) unsafe fn set_debug_logging(
        &mut self,
        on: fmi2Boolean,
        n: usize,
        categories: *const fmi2String,
    ) -> Status {
        // SAFETY: forwarded from this function's contract.
        let Some(cats) = (unsafe { slice(categories, n) }) else {
            return null_arg(&self.ctx, "categories[]");
        };
        if cats.iter().any(|p| p.is_null()) {
            return null_arg(&self.ctx, "categories[i]");
        }
        // SAFETY: each pointer is non-NULL and, per this function's contract, NUL-terminated.
        let names = cats.iter().map(|&p| unsafe { CStr::from_ptr(p) });
        match self.ctx.logger.set_debug_logging(on != fmi2False, names) {
            Ok(()) => Status::Ok,
            Err(e) => self.ctx.report(Status::Error, format_args!("{e}")),
        }
    }

    pub(crate) fn setup_experiment(&mut self, start: f64) -> Status {
        if !start.is_finite() {
            return self.ctx.report(
                Status::Error,
                format_args!("startTime {start} is not finite"),
            );
        }
        self.ctx.time = start;
        self.slave.setup_experiment(start);
        Status::Ok
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> Status {
        self.ctx.state = State::InitializationMode;
        Status::Ok
    }

    pub(crate) fn exit_initialization_mode(&mut self) -> Status {
        let s = self.slave.exit_initialization_mode(&mut self.ctx);
        if s <= Status::Warning {
            self.ctx.state = if self.ctx.model_exchange {
                State::EventMode
            } else {
                State::StepComplete
            };
        }
        s
    }

    // Model Exchange. The models have no event indicators and no discrete states: an event
    // changes nothing, and the states' nominal values never change.

    /// `fmi2SetTime`, `fmi3SetTime`: the model's equations do not depend on time; the time is
    /// kept for `fmi2GetRealStatus` and FMI 3.0's `time` variable.
    pub(crate) fn set_time(&mut self, t: f64) -> Status {
        if !t.is_finite() {
            return self
                .ctx
                .report(Status::Error, format_args!("time {t} is not finite"));
        }
        self.ctx.time = t;
        Status::Ok
    }

    pub(crate) fn enter_event_mode(&mut self) -> Status {
        self.ctx.state = State::EventMode;
        Status::Ok
    }

    pub(crate) fn enter_continuous_time_mode(&mut self) -> Status {
        self.ctx.state = State::ContinuousTimeMode;
        Status::Ok
    }

    /// `n`, the length the master passed for an array of one value per continuous state, is
    /// the number of states (else logged, `fmi2Error`).
    pub(crate) fn check_state_count(&self, n: usize, what: &str) -> Status {
        let expected = self.slave.state_count();
        if n == expected {
            Status::Ok
        } else {
            self.ctx.report(
                Status::Error,
                format_args!("{what}: {n} values for {expected} continuous states"),
            )
        }
    }

    /// `fmi2GetContinuousStates` and the like: `n` values into `out` by `f`.
    ///
    /// # Safety
    /// `out` must be NULL or valid for `n` writes.
    pub(crate) unsafe fn state_array(
        &mut self,
        out: *mut f64,
        n: usize,
        what: &str,
        f: impl FnOnce(&mut dyn Slave, &mut Ctx, &mut [f64]) -> Status,
    ) -> Status {
        let s = self.check_state_count(n, what);
        if s != Status::Ok {
            return s;
        }
        // SAFETY: forwarded from this function's contract.
        let Some(out) = (unsafe { slice_mut(out, n) }) else {
            return null_arg(&self.ctx, what);
        };
        f(&mut *self.slave, &mut self.ctx, out)
    }

    /// `fmi2SetContinuousStates`, `fmi3SetContinuousStates`.
    ///
    /// # Safety
    /// `x` must be NULL or valid for `n` reads.
    pub(crate) unsafe fn set_continuous_states(&mut self, x: *const f64, n: usize) -> Status {
        let s = self.check_state_count(n, "x[]");
        if s != Status::Ok {
            return s;
        }
        // SAFETY: forwarded from this function's contract.
        let Some(x) = (unsafe { slice(x, n) }) else {
            return null_arg(&self.ctx, "x[]");
        };
        self.slave.set_continuous_states(&mut self.ctx, x)
    }

    /// `fmi2GetEventIndicators`, `fmi3GetEventIndicators`: there are none, so `n` must be 0.
    pub(crate) fn no_event_indicators(&self, n: usize) -> Status {
        if n == 0 {
            Status::Ok
        } else {
            self.ctx.report(
                Status::Error,
                format_args!("{n} event indicators asked for; the model has none"),
            )
        }
    }

    /// `fmi2Error` naming the first NULL among a call's out-arguments (`(is NULL, name)`), before
    /// any of them is written: a call that fails writes none of its out-arguments.
    pub(crate) fn refuse_null_outs(&self, outs: &[(bool, &str)]) -> Status {
        match outs.iter().find(|(null, _)| *null) {
            Some((_, what)) => null_arg(&self.ctx, what),
            None => Status::Ok,
        }
    }

    /// Write `v` to every out-argument of `outs` (`(pointer, name)`), or, if one is NULL, report
    /// it and write none ([`Instance::refuse_null_outs`]).
    ///
    /// # Safety
    /// Each pointer must be NULL or valid for a write.
    pub(crate) unsafe fn write_outs<T: Copy>(&self, outs: &[(*mut T, &str)], v: T) -> Status {
        for &(p, what) in outs {
            if p.is_null() {
                return null_arg(&self.ctx, what);
            }
        }
        for &(p, _) in outs {
            // SAFETY: non-NULL (checked above) and, per this function's contract, valid for a
            // write.
            unsafe { p.write(v) };
        }
        Status::Ok
    }

    /// Write `v` to `p` (an FMI out-argument), or report NULL.
    ///
    /// # Safety
    /// `p` must be NULL or valid for a write.
    pub(crate) unsafe fn write_out<T>(&self, p: *mut T, v: T, what: &str) -> Status {
        if p.is_null() {
            return null_arg(&self.ctx, what);
        }
        // SAFETY: non-NULL and, per this function's contract, valid for a write.
        unsafe { p.write(v) };
        Status::Ok
    }

    pub(crate) fn terminate(&mut self) -> Status {
        self.ctx.state = State::Terminated;
        Status::Ok
    }

    pub(crate) fn reset(&mut self) -> Status {
        self.slave.reset();
        self.ctx.time = 0.0;
        self.ctx.stale = true;
        self.ctx.validated = false;
        self.ctx.state = State::Instantiated;
        Status::Ok
    }

    /// # Safety
    /// `slot` must be NULL or valid for reads and writes; `*slot` NULL or a live FMU state.
    pub(crate) unsafe fn get_fmu_state(&mut self, slot: *mut fmi2FMUstate) -> Status {
        if slot.is_null() {
            return null_arg(&self.ctx, "FMUstate");
        }
        // SAFETY: `slot` is non-NULL and valid per this function's contract.
        let existing = unsafe { *slot }.cast::<FmuState>();
        if existing.is_null() {
            let boxed = Box::new(FmuState(self.slave.snapshot(&self.ctx)));
            // SAFETY: as above.
            unsafe { *slot = Box::into_raw(boxed).cast() };
        } else {
            // SAFETY: a non-NULL `*slot` is a live FmuState from fmi2GetFMUstate or
            // fmi2DeSerializeFMUstate, per this function's contract.
            self.slave
                .snapshot_into(&self.ctx, unsafe { &mut *existing });
        }
        Status::Ok
    }

    /// # Safety
    /// `state` must be NULL or a live FMU state.
    pub(crate) unsafe fn set_fmu_state(&mut self, state: fmi2FMUstate) -> Status {
        // SAFETY: per this function's contract a non-NULL `state` is a live `FmuState`.
        match unsafe { state.cast::<FmuState>().as_ref() } {
            Some(s) => self.slave.restore(&mut self.ctx, s),
            None => null_arg(&self.ctx, "FMUstate"),
        }
    }

    /// # Safety
    /// `slot` must be NULL or valid; `*slot` NULL or a live FMU state.
    pub(crate) unsafe fn free_fmu_state(&mut self, slot: *mut fmi2FMUstate) -> Status {
        if slot.is_null() {
            return Status::Ok;
        }
        // SAFETY: `slot` is valid per this function's contract; a non-NULL `*slot` is a live
        // `FmuState` that was leaked from a Box, freed here exactly once and then cleared.
        unsafe {
            let p = (*slot).cast::<FmuState>();
            if !p.is_null() {
                drop(Box::from_raw(p));
            }
            *slot = core::ptr::null_mut();
        }
        Status::Ok
    }

    /// # Safety
    /// `state` must be NULL or a live FMU state.
    unsafe fn serialized(&mut self, state: fmi2FMUstate) -> Result<Vec<u8>, Status> {
        // SAFETY: per this function's contract a non-NULL `state` is a live `FmuState`.
        match unsafe { state.cast::<FmuState>().as_ref() } {
            Some(s) => self.slave.serialize(&self.ctx, s),
            None => Err(null_arg(&self.ctx, "FMUstate")),
        }
    }

    /// # Safety
    /// As [`Instance::serialized`]; `size` NULL or writable.
    pub(crate) unsafe fn serialized_size(
        &mut self,
        state: fmi2FMUstate,
        size: *mut usize,
    ) -> Status {
        if size.is_null() {
            return null_arg(&self.ctx, "size");
        }
        // SAFETY: forwarded from this function's contract.
        match unsafe { self.serialized(state) } {
            Ok(bytes) => {
                // SAFETY: `size` is non-NULL and writable per this function's contract.
                unsafe { *size = bytes.len() };
                Status::Ok
            }
            Err(s) => s,
        }
    }

    /// # Safety
    /// As [`Instance::serialized`]; `buf` NULL or writable for `size` bytes.
    pub(crate) unsafe fn serialize(
        &mut self,
        state: fmi2FMUstate,
        buf: *mut fmi2Byte,
        size: usize,
    ) -> Status {
        // SAFETY: forwarded from this function's contract.
        let bytes = match unsafe { self.serialized(state) } {
            Ok(b) => b,
            Err(s) => return s,
        };
        if bytes.len() != size {
            return self.ctx.report(
                Status::Error,
                format_args!("buffer size {size} != serialized size {}", bytes.len()),
            );
        }
        // SAFETY: `buf` is NULL or writable for `size` bytes per this function's contract.
        match unsafe { slice_mut(buf.cast::<u8>(), size) } {
            Some(out) => {
                out.copy_from_slice(&bytes);
                Status::Ok
            }
            None => null_arg(&self.ctx, "serializedState"),
        }
    }

    /// # Safety
    /// `buf` NULL or readable for `size` bytes; `slot` NULL or valid, `*slot` NULL or live.
    pub(crate) unsafe fn deserialize(
        &mut self,
        buf: *const fmi2Byte,
        size: usize,
        slot: *mut fmi2FMUstate,
    ) -> Status {
        if slot.is_null() {
            return null_arg(&self.ctx, "FMUstate");
        }
        // SAFETY: forwarded from this function's contract.
        let Some(bytes) = (unsafe { slice(buf.cast::<u8>(), size) }) else {
            return null_arg(&self.ctx, "serializedState");
        };
        let snapshot = match self.slave.deserialize(&self.ctx, bytes) {
            Ok(s) => s,
            Err(s) => return s,
        };
        // SAFETY: `slot` is valid per this function's contract; a non-NULL `*slot` is a live
        // FmuState whose content is replaced in place.
        unsafe {
            match (*slot).cast::<FmuState>().as_mut() {
                Some(existing) => existing.0 = snapshot,
                None => *slot = Box::into_raw(Box::new(FmuState(snapshot))).cast(),
            }
        }
        Status::Ok
    }

    pub(crate) fn unsupported(&self, what: &str) -> Status {
        self.ctx
            .report(Status::Error, format_args!("not supported: {what}"))
    }

    /// # Safety
    /// `value` must be NULL or writable.
    /// A status kind this function does not provide → `fmi2Discard` (FMI 2.0 section 4.2.3),
    /// the instance unchanged.
    unsafe fn write_status<T>(&self, value: *mut T, v: Option<T>, kind: fmi2StatusKind) -> Status {
        if value.is_null() {
            return null_arg(&self.ctx, "value");
        }
        let Some(v) = v else {
            return self.ctx.report(
                Status::Discard,
                format_args!(
                    "status kind {kind} is not provided by this function (the FMU never \
                     returns fmi2Pending)"
                ),
            );
        };
        // SAFETY: non-NULL and writable per this function's contract.
        unsafe { value.write(v) };
        Status::Ok
    }
}

/// `fmi2Instantiate` body: never panics across the boundary, NULL on any failure.
///
/// # Safety
/// Pointer arguments must be NULL or valid as the FMI 2.0 standard requires.
unsafe fn instantiate(
    models: &'static [ModelEntry],
    name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    const F: &str = "fmi2Instantiate";
    // SAFETY: per this function's contract `functions` is NULL or valid.
    let Some(callbacks) = (unsafe { functions.as_ref() }) else {
        return core::ptr::null_mut();
    };
    // SAFETY: per this function's contract `name` is NULL or NUL-terminated.
    let name_c = unsafe { c_str_or_empty(name) };
    let Some(logger) = Logger::new(callbacks, name_c, logging_on != fmi2False) else {
        return core::ptr::null_mut();
    };
    let supported = |logger: &Logger| {
        if fmu_type == fmi2CoSimulation || fmu_type == fmi2ModelExchange {
            return true;
        }
        logger.log(
            Status::Error,
            F,
            format_args!(
                "fmuType {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
            ),
        );
        false
    };
    let me = fmu_type == fmi2ModelExchange;
    // SAFETY: forwarded from this function's contract.
    unsafe { create(models, F, logger, name_c, guid, "fmuGUID", me, supported) }
}

/// The C string at `p`, or `""` for NULL.
///
/// # Safety
/// `p` must be NULL or NUL-terminated and outlive `'a`.
pub(crate) unsafe fn c_str_or_empty<'a>(p: *const c_char) -> &'a CStr {
    if p.is_null() {
        c""
    } else {
        // SAFETY: non-NULL and NUL-terminated per this function's contract.
        unsafe { CStr::from_ptr(p) }
    }
}

/// What both FMI versions' instantiation share, once the logger is made: the instance name and
/// the GUID (FMI 3.0's instantiation token: the same string) checked, `supported` asked about
/// the rest of the arguments (it logs why not), the model found by GUID, the instance made.
/// Never panics across the boundary; NULL on any failure. `f` names the function in messages,
/// `token` the GUID's argument; `model_exchange`: an instance for Model Exchange, refused for a
/// model without continuous states.
///
/// # Safety
/// `guid` must be NULL or NUL-terminated.
#[allow(clippy::too_many_arguments)]
pub(crate) unsafe fn create(
    models: &'static [ModelEntry],
    f: &'static str,
    logger: Logger,
    name: &CStr,
    guid: *const c_char,
    token: &str,
    model_exchange: bool,
    supported: impl FnOnce(&Logger) -> bool,
) -> *mut core::ffi::c_void {
    let result = catch_unwind(AssertUnwindSafe(|| {
        if name.is_empty() {
            logger.log(
                Status::Error,
                f,
                format_args!("instanceName must be a non-empty string"),
            );
            return None;
        }
        if !supported(&logger) {
            return None;
        }
        if guid.is_null() {
            logger.log(Status::Error, f, format_args!("{token} is NULL"));
            return None;
        }
        // SAFETY: non-NULL and NUL-terminated per this function's contract.
        let guid = unsafe { CStr::from_ptr(guid) };
        let Some(entry) = registry::find_by_guid(models, guid.to_bytes()) else {
            logger.log(
                Status::Error,
                f,
                format_args!(
                    "no model with GUID {:?} in this binary",
                    guid.to_string_lossy()
                ),
            );
            return None;
        };
        let slave = (entry.new_slave)();
        if model_exchange && slave.state_count() == 0 {
            logger.log(
                Status::Error,
                f,
                format_args!(
                    "model {} has no continuous states: co-simulation only",
                    entry.model_identifier
                ),
            );
            return None;
        }
        Some((slave, entry))
    }));
    match result {
        Ok(Some((slave, entry))) => {
            let mut ctx = Ctx::new(logger);
            ctx.model_exchange = model_exchange;
            ctx.logger.log(
                Status::Ok,
                f,
                format_args!("instantiated model {}", entry.model_identifier),
            );
            let comp = Component {
                busy: AtomicBool::new(false),
                inner: UnsafeCell::new(Instance { ctx, slave }),
            };
            Box::into_raw(Box::new(comp)).cast()
        }
        Ok(None) => core::ptr::null_mut(),
        Err(payload) => {
            logger.log(
                Status::Fatal,
                f,
                format_args!("panic: {}", panic_message(&*payload)),
            );
            core::ptr::null_mut()
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The C API bodies. Each function forwards to `guard` (or `instantiate`); the SAFETY arguments
// are the caller's obligations under the FMI 2.0 standard, passed on unchanged. They are not
// `#[no_mangle]` here: `export_fmus!` defines the exported symbols in the model crate (the one
// that becomes the cdylib), each a call to the function of the same name here.
// ---------------------------------------------------------------------------------------------

pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    fmi2TypesPlatform.as_ptr()
}

pub extern "C" fn fmi2GetVersion() -> *const c_char {
    fmi2Version.as_ptr()
}

pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `categories`.
    unsafe {
        guard(c, &st::SET_DEBUG_LOGGING, |i| {
            i.set_debug_logging(loggingOn, nCategories, categories)
        })
    }
}

/// `fmi2Instantiate` over `models` (the list [`export_fmus!`](crate::export_fmus) defines, plus the
/// test models with the `test-models` feature): the body of the exported `fmi2Instantiate`.
///
/// # Safety
/// As `fmi2Instantiate`: pointer arguments NULL or valid as the FMI 2.0 standard requires.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_from(
    models: &'static [ModelEntry],
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    // SAFETY: the master's FMI obligations on the string and callback pointers.
    unsafe { instantiate(models, instanceName, fmuType, fmuGUID, functions, loggingOn) }
}

pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: the master's FMI obligations on `c`.
    unsafe { free_instance(c, &st::FREE_INSTANCE) }
}

/// `fmi2FreeInstance` and `fmi3FreeInstance` (`f`): the instance released when the state table
/// allows it.
///
/// # Safety
/// `c` must be NULL or a live instance, not used by the caller afterwards.
pub(crate) unsafe fn free_instance(c: *mut core::ffi::c_void, f: &'static Func) {
    // SAFETY: `c` is NULL or a live instance. When the guard lets the call through, the Box made
    // at instantiation is dropped after the guard's borrow has ended; the master does not use
    // `c` afterwards.
    unsafe {
        if guard(c, f, |_| Status::Ok) == fmi2Status::fmi2OK {
            drop(Box::from_raw(c.cast::<Component>()));
        }
    }
}

pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    _stopTimeDefined: fmi2Boolean,
    _stopTime: fmi2Real,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`.
    unsafe { guard(c, &st::SETUP_EXPERIMENT, |i| i.setup_experiment(startTime)) }
}

pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`.
    unsafe {
        guard(
            c,
            &st::ENTER_INITIALIZATION_MODE,
            Instance::enter_initialization_mode,
        )
    }
}

pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`.
    unsafe {
        guard(
            c,
            &st::EXIT_INITIALIZATION_MODE,
            Instance::exit_initialization_mode,
        )
    }
}

pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`.
    unsafe { guard(c, &st::TERMINATE, Instance::terminate) }
}

pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`.
    unsafe { guard(c, &st::RESET, Instance::reset) }
}

// Inlined into the exported symbol of `export_fmus!`: a per-step call, one jump less.
#[inline]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`, `vr` and `value`.
    unsafe { guard(c, &st::GET_REAL, |i| i.get_real(vr, nvr, value)) }
}

pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`, `vr` and `value`.
    unsafe {
        guard(c, &st::GET_INTEGER, |i| {
            i.get(vr, nvr, value, |s, x, r, o| s.get_integer(x, r, o))
        })
    }
}

pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`, `vr` and `value`.
    unsafe {
        guard(c, &st::GET_BOOLEAN, |i| {
            i.get(vr, nvr, value, |s, x, r, o| s.get_boolean(x, r, o))
        })
    }
}

pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `vr`; `value` is only checked for NULL.
    unsafe {
        guard(c, &st::GET_STRING, |i| {
            i.refuse_values(vr, nvr, value.is_null(), "String")
        })
    }
}

// Inlined into the exported symbol of `export_fmus!`: a per-step call, one jump less.
#[inline]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`, `vr` and `value`.
    unsafe {
        guard(c, &st::SET_REAL, |i| {
            i.set(vr, nvr, value, |s, x, r, v| s.set_real(x, r, v))
        })
    }
}

pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`, `vr` and `value`.
    unsafe {
        guard(c, &st::SET_INTEGER, |i| {
            i.set(vr, nvr, value, |s, x, r, v| s.set_integer(x, r, v))
        })
    }
}

pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`, `vr` and `value`.
    unsafe {
        guard(c, &st::SET_BOOLEAN, |i| {
            i.set(vr, nvr, value, |s, x, r, v| s.set_boolean(x, r, v))
        })
    }
}

pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `vr`; `value` is only checked for NULL.
    unsafe {
        guard(c, &st::SET_STRING, |i| {
            i.refuse_values(vr, nvr, value.is_null(), "String")
        })
    }
}

pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `FMUstate`.
    unsafe { guard(c, &st::GET_FMU_STATE, |i| i.get_fmu_state(FMUstate)) }
}

pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `FMUstate`.
    unsafe { guard(c, &st::SET_FMU_STATE, |i| i.set_fmu_state(FMUstate)) }
}

pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `FMUstate`.
    unsafe { guard(c, &st::FREE_FMU_STATE, |i| i.free_fmu_state(FMUstate)) }
}

pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`, `FMUstate` and `size`.
    unsafe {
        guard(c, &st::SERIALIZED_FMU_STATE_SIZE, |i| {
            i.serialized_size(FMUstate, size)
        })
    }
}

pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`, `FMUstate` and `serializedState`.
    unsafe {
        guard(c, &st::SERIALIZE_FMU_STATE, |i| {
            i.serialize(FMUstate, serializedState, size)
        })
    }
}

pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`, `serializedState` and `FMUstate`.
    unsafe {
        guard(c, &st::DESERIALIZE_FMU_STATE, |i| {
            i.deserialize(serializedState, size, FMUstate)
        })
    }
}

pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`; the arrays are not accessed.
    unsafe {
        guard(c, &st::GET_DIRECTIONAL_DERIVATIVE, |i| {
            i.unsupported("directional derivatives (providesDirectionalDerivative=false)")
        })
    }
}

pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`; the arrays are not accessed.
    unsafe {
        guard(c, &st::SET_REAL_INPUT_DERIVATIVES, |i| {
            i.unsupported("input derivatives (canInterpolateInputs=false)")
        })
    }
}

pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`; the arrays are not accessed.
    unsafe {
        guard(c, &st::GET_REAL_OUTPUT_DERIVATIVES, |i| {
            i.unsupported("output derivatives (maxOutputDerivativeOrder=0)")
        })
    }
}

// Inlined into the exported symbol of `export_fmus!`: a per-step call, one jump less.
#[inline]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`.
    unsafe {
        guard(c, &st::DO_STEP, |i| {
            i.slave
                .do_step(&mut i.ctx, currentCommunicationPoint, communicationStepSize)
        })
    }
}

pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`. Only allowed in stepInProgress, which this
    // FMU never enters (fmi2DoStep never returns fmi2Pending), so the guard always refuses it.
    unsafe {
        guard(c, &st::CANCEL_STEP, |i| {
            i.unsupported("fmi2CancelStep without a pending step")
        })
    }
}

pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `value`.
    unsafe { guard(c, &st::GET_STATUS, |i| i.write_status(value, None, s)) }
}

pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `value`.
    unsafe {
        guard(c, &st::GET_REAL_STATUS, |i| {
            i.write_status(
                value,
                (s == fmi2LastSuccessfulTime).then_some(i.ctx.time),
                s,
            )
        })
    }
}

pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `value`.
    unsafe {
        guard(c, &st::GET_INTEGER_STATUS, |i| {
            i.write_status(value, None, s)
        })
    }
}

pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `value`.
    unsafe {
        guard(c, &st::GET_BOOLEAN_STATUS, |i| {
            i.write_status(value, (s == fmi2Terminated).then_some(fmi2False), s)
        })
    }
}

pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `value`.
    unsafe {
        guard(c, &st::GET_STRING_STATUS, |i| {
            i.write_status(value, None, s)
        })
    }
}

// ---------------------------------------------------------------------------------------------
// Model Exchange (FMI 2.0 chapter 3), for a model with continuous states
// (`Model::CONTINUOUS_STATES`): an instance made with `fmi2ModelExchange` goes from
// Initialization Mode to Event Mode; the functions below move it between Event and
// Continuous-Time Mode and hand the states and their derivatives to the master's integrator.
// A co-simulation instance never enters those modes, so the guard refuses them there.
// ---------------------------------------------------------------------------------------------

pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`.
    unsafe { guard(c, &st::ENTER_EVENT_MODE, Instance::enter_event_mode) }
}

pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: fmi2Component,
    eventInfo: *mut fmi2EventInfo,
) -> fmi2Status {
    // No discrete states, no time events: nothing changes, nothing more is needed.
    let info = fmi2EventInfo::default();
    // SAFETY: the master's FMI obligations on `c` and `eventInfo`.
    unsafe {
        guard(c, &st::NEW_DISCRETE_STATES, |i| {
            i.write_out(eventInfo, info, "eventInfo")
        })
    }
}

pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`.
    unsafe {
        guard(
            c,
            &st::ENTER_CONTINUOUS_TIME_MODE,
            Instance::enter_continuous_time_mode,
        )
    }
}

pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: fmi2Component,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
    enterEventMode: *mut fmi2Boolean,
    terminateSimulation: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and the two out-arguments.
    unsafe {
        guard(c, &st::COMPLETED_INTEGRATOR_STEP, |i| {
            let outs = [
                (enterEventMode, "enterEventMode"),
                (terminateSimulation, "terminateSimulation"),
            ];
            i.write_outs(&outs, fmi2False)
        })
    }
}

pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`.
    unsafe { guard(c, &st::SET_TIME, |i| i.set_time(time)) }
}

pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `x`.
    unsafe {
        guard(c, &st::SET_CONTINUOUS_STATES, |i| {
            i.set_continuous_states(x, nx)
        })
    }
}

pub unsafe extern "C" fn fmi2GetDerivatives(
    c: fmi2Component,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `derivatives`.
    unsafe {
        guard(c, &st::GET_DERIVATIVES, |i| {
            i.state_array(derivatives, nx, "derivatives[]", |s, ctx, dx| {
                s.derivatives(ctx, dx)
            })
        })
    }
}

pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: fmi2Component,
    _eventIndicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c`; the array is not accessed (it has no element).
    unsafe { guard(c, &st::GET_EVENT_INDICATORS, |i| i.no_event_indicators(ni)) }
}

pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `x`.
    unsafe {
        guard(c, &st::GET_CONTINUOUS_STATES, |i| {
            i.state_array(x, nx, "x[]", |s, ctx, x| s.continuous_states(ctx, x))
        })
    }
}

pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: fmi2Component,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    // SAFETY: the master's FMI obligations on `c` and `x_nominal`.
    unsafe {
        guard(c, &st::GET_NOMINALS_OF_CONTINUOUS_STATES, |i| {
            i.state_array(x_nominal, nx, "x_nominal[]", |s, _, n| {
                s.nominals(n);
                Status::Ok
            })
        })
    }
}
