//! One FMU instance: the glue state ([`Ctx`]) and the model behind an object-safe [`Slave`]
//! interface, implemented once, generically, for every `M: Model` by [`ModelSlave`].
//!
//! Nothing here allocates, looks names up or formats strings on the success path of
//! `fmi2DoStep`, `fmi2Get*` and `fmi2Set*`; only error paths do.

use core::any::Any;
use core::fmt;

use serde::{Deserialize, Serialize};

use super::log::Logger;
use super::model::{schema_hash, Access, Causality, Dependencies, Model, Variability, Variable};
use super::serial::{self, SerialError};
use super::state::{State, Status};
use super::types::{fmi2Boolean, fmi2Integer};

/// Glue state of an instance, independent of the model type.
pub(crate) struct Ctx {
    pub state: State,
    /// Internal time: the next expected communication point.
    pub time: f64,
    /// Inputs or parameters changed (or a step was taken) since outputs were last computed.
    pub stale: bool,
    /// The model's parameters have passed `apply_parameters` since they were last set before
    /// initialization (outputs are only computed from validated parameters).
    pub validated: bool,
    /// The FMI function being executed, for log messages.
    pub func: &'static str,
    pub logger: Logger,
    /// Made for Model Exchange (`fmi2ModelExchange`, `fmi3InstantiateModelExchange`): Event
    /// and Continuous-Time Mode instead of stepping; `time` is the time set by the master.
    pub model_exchange: bool,
}

impl Ctx {
    pub(crate) fn new(logger: Logger) -> Self {
        Ctx {
            state: State::Instantiated,
            time: 0.0,
            stale: true,
            validated: false,
            func: "",
            logger,
            model_exchange: false,
        }
    }

    /// Log `message` with `status` under the current function and return `status`.
    pub(crate) fn report(&self, status: Status, message: fmt::Arguments<'_>) -> Status {
        self.logger.log(status, self.func, message);
        status
    }
}

/// An opaque `fmi2FMUstate`: a boxed snapshot of some model's instance.
pub(crate) struct FmuState(pub(crate) Box<dyn Any>);

/// What an FMU state holds: the model and the glue state.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "M: Model")]
struct Snapshot<M> {
    model: M,
    time: f64,
    state: State,
    stale: bool,
}

/// The model-specific half of an instance, as called by the C entry points.
pub(crate) trait Slave {
    fn reset(&mut self);
    fn setup_experiment(&mut self, start: f64);
    fn exit_initialization_mode(&mut self, ctx: &mut Ctx) -> Status;
    fn get_real(&mut self, ctx: &mut Ctx, vr: &[u32], out: &mut [f64]) -> Status;
    /// The per-step read of one Real: what the getter of `vr` returns, NaN if `vr` is not a
    /// Real variable. Staleness is the caller's to check; a result that is not finite sends it
    /// to [`Slave::get_real`], which refreshes, checks and reports as for any call.
    fn peek_real(&self, vr: u32) -> f64;
    fn get_integer(&mut self, ctx: &mut Ctx, vr: &[u32], out: &mut [fmi2Integer]) -> Status;
    fn get_boolean(&mut self, ctx: &mut Ctx, vr: &[u32], out: &mut [fmi2Boolean]) -> Status;
    fn set_real(&mut self, ctx: &mut Ctx, vr: &[u32], values: &[f64]) -> Status;
    fn set_integer(&mut self, ctx: &mut Ctx, vr: &[u32], values: &[fmi2Integer]) -> Status;
    fn set_boolean(&mut self, ctx: &mut Ctx, vr: &[u32], values: &[fmi2Boolean]) -> Status;
    /// Refuse an access to `vr` as a variable of type `expected`, a type no model has (String;
    /// FMI 3.0's Float32, Int8, …, Binary).
    fn refuse_type(&self, ctx: &Ctx, vr: u32, expected: &str) -> Status;
    /// How many variables the table declares: value references `0..n`. FMI 3.0's independent
    /// variable `time` is value reference `n`.
    fn variable_count(&self) -> u32;
    fn do_step(&mut self, ctx: &mut Ctx, t: f64, h: f64) -> Status;
    /// Model Exchange: the number of continuous states (0: co-simulation only).
    fn state_count(&self) -> usize;
    /// The continuous states into `x` (`x.len()` = [`Slave::state_count`], checked by the
    /// caller), with the parameters applied first in Initialization Mode.
    fn continuous_states(&mut self, ctx: &mut Ctx, x: &mut [f64]) -> Status;
    /// Set the continuous states (refused, nothing changed, unless every value is finite).
    fn set_continuous_states(&mut self, ctx: &mut Ctx, x: &[f64]) -> Status;
    /// The state derivatives into `dx` (refused if one is not finite).
    fn derivatives(&mut self, ctx: &mut Ctx, dx: &mut [f64]) -> Status;
    /// The states' nominal values into `nominal`.
    fn nominals(&self, nominal: &mut [f64]);
    fn snapshot(&self, ctx: &Ctx) -> Box<dyn Any>;
    /// Overwrite `slot` with a snapshot, reusing its allocation when it holds this model's type.
    fn snapshot_into(&self, ctx: &Ctx, slot: &mut FmuState);
    fn restore(&mut self, ctx: &mut Ctx, state: &FmuState) -> Status;
    fn serialize(&self, ctx: &Ctx, state: &FmuState) -> Result<Vec<u8>, Status>;
    fn deserialize(&self, ctx: &Ctx, bytes: &[u8]) -> Result<Box<dyn Any>, Status>;
}

/// The generic glue for model `M`.
pub(crate) struct ModelSlave<M: Model> {
    pub model: M,
    /// `M`'s Real variables by value reference, resolved once when the instance is made: the
    /// per-step path of `fmi2GetReal` and `fmi2SetReal` is an index into it.
    reals: Box<[RealSlot<M>]>,
}

/// What the per-step path needs of one value reference (all `None` for a variable that is not
/// a Real; `reals` is as long as the table).
struct RealSlot<M: 'static> {
    /// The getter of a Real variable.
    get: Option<fn(&M) -> f64>,
    /// The setter of a Real input: settable in every state, never validated.
    input: Option<fn(&mut M, f64)>,
    /// The input is among the declared dependencies (at communication points or in
    /// Initialization Mode) of some output, calculated parameter or state derivative, or the
    /// model has a local variable: setting it makes the outputs stale. An input nothing depends
    /// on (the scenario's: no direct feedthrough) leaves them as they are, so they are not
    /// recomputed before the next `fmi2Get*` or step. (The plant's inputs feed its derivatives,
    /// so they count, though its `update_outputs` does nothing.)
    feeds: bool,
}

impl<M: Model> RealSlot<M> {
    /// The slots of `M`'s table, in value-reference order.
    fn table() -> Box<[RealSlot<M>]> {
        let table = M::variables();
        // Every name some unknown depends on, sorted, to look the inputs up in.
        let mut known: Vec<&str> = table
            .iter()
            .flat_map(|v| {
                let d = v.dependencies;
                Dependencies::names(d.step).chain(Dependencies::names(d.init))
            })
            .collect();
        known.sort_unstable();
        known.dedup();
        let locals = table.iter().any(|v| v.causality == Causality::Local);
        table
            .iter()
            .map(|v| match v.access {
                Access::Real { get, set } => {
                    let input =
                        v.causality == Causality::Input && v.variability != Variability::Constant;
                    RealSlot {
                        get: Some(get),
                        input: set.filter(|_| input),
                        feeds: input && (locals || known.binary_search(&v.name).is_ok()),
                    }
                }
                _ => RealSlot {
                    get: None,
                    input: None,
                    feeds: false,
                },
            })
            .collect()
    }
}

impl<M: Model> ModelSlave<M> {
    pub(crate) fn boxed() -> Box<dyn Slave> {
        Box::new(ModelSlave {
            model: M::default(),
            reals: RealSlot::<M>::table(),
        })
    }
}

/// A value type of the FMI C API and how to reach it in an [`Access`].
trait Scalar: Copy + fmt::Display + 'static {
    type C: Copy;
    const NAME: &'static str;
    #[allow(clippy::type_complexity)]
    fn access<M>(a: &Access<M>) -> Option<(fn(&M) -> Self, Option<fn(&mut M, Self)>)>;
    fn from_c(c: Self::C) -> Self;
    fn to_c(self) -> Self::C;
    fn is_finite(self) -> bool;
}

impl Scalar for f64 {
    type C = f64;
    const NAME: &'static str = "Real";
    fn access<M>(a: &Access<M>) -> Option<(fn(&M) -> f64, Option<fn(&mut M, f64)>)> {
        match *a {
            Access::Real { get, set } => Some((get, set)),
            _ => None,
        }
    }
    fn from_c(c: f64) -> f64 {
        c
    }
    fn to_c(self) -> f64 {
        self
    }
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
}

impl Scalar for i32 {
    type C = fmi2Integer;
    const NAME: &'static str = "Integer";
    fn access<M>(a: &Access<M>) -> Option<(fn(&M) -> i32, Option<fn(&mut M, i32)>)> {
        match *a {
            Access::Integer { get, set } => Some((get, set)),
            _ => None,
        }
    }
    fn from_c(c: fmi2Integer) -> i32 {
        c
    }
    fn to_c(self) -> fmi2Integer {
        self
    }
    fn is_finite(self) -> bool {
        true
    }
}

impl Scalar for bool {
    type C = fmi2Boolean;
    const NAME: &'static str = "Boolean";
    fn access<M>(a: &Access<M>) -> Option<(fn(&M) -> bool, Option<fn(&mut M, bool)>)> {
        match *a {
            Access::Boolean { get, set } => Some((get, set)),
            _ => None,
        }
    }
    fn from_c(c: fmi2Boolean) -> bool {
        c != 0
    }
    fn to_c(self) -> fmi2Boolean {
        fmi2Boolean::from(self)
    }
    fn is_finite(self) -> bool {
        true
    }
}

/// The FMI type name of a variable.
pub(crate) fn type_name<M>(a: &Access<M>) -> &'static str {
    match a {
        Access::Real { .. } => "Real",
        Access::Integer { .. } => "Integer",
        Access::Boolean { .. } => "Boolean",
    }
}

/// Why `var` may not be set in `state`, if it may not (FMI 2.0 section 4.2.4).
/// A parameter changed by the current `fmi2Set*` call while stepping.
struct Undo<M: 'static, T> {
    var: &'static Variable<M>,
    set: fn(&mut M, T),
    old: T,
    new: T,
}

fn set_refusal<M>(var: &Variable<M>, state: State) -> Option<&'static str> {
    match (var.causality, var.variability) {
        (_, Variability::Constant) => Some("constants cannot be set"),
        (Causality::Input, _) => None,
        (Causality::Parameter, _) if state == State::ContinuousTimeMode => Some(
            "parameters cannot be set in Continuous-Time Mode (tunable ones in Event Mode only)",
        ),
        (Causality::Parameter, Variability::Tunable) => None,
        (Causality::Parameter, _) => match state {
            State::Instantiated | State::InitializationMode => None,
            _ => Some("fixed parameters can only be set before fmi2ExitInitializationMode"),
        },
        (Causality::Output | Causality::CalculatedParameter | Causality::Local, _) => {
            Some("only inputs and parameters can be set")
        }
    }
}

fn lookup<M: Model>(ctx: &Ctx, vr: u32) -> Result<&'static Variable<M>, Status> {
    M::variables()
        .get(vr as usize)
        .ok_or_else(|| unknown::<M>(ctx, vr))
}

/// A step refused or failed: `message` logged, `fmi2Error` (out of line: the per-step path of
/// `fmi2DoStep` keeps no formatting machinery).
#[cold]
#[inline(never)]
fn step_refused(ctx: &Ctx, message: fmt::Arguments<'_>) -> Status {
    ctx.report(Status::Error, message)
}

/// Report `vr` as unknown to `M`.
fn unknown<M: Model>(ctx: &Ctx, vr: u32) -> Status {
    ctx.report(
        Status::Error,
        format_args!(
            "unknown value reference {vr} (model {})",
            M::MODEL_IDENTIFIER
        ),
    )
}

fn mismatch<M>(ctx: &Ctx, var: &Variable<M>, expected: &str) -> Status {
    ctx.report(
        Status::Error,
        format_args!(
            "variable {} (value reference {}) is of type {}, not {expected}",
            var.name,
            var.vr,
            type_name(&var.access)
        ),
    )
}

impl<M: Model> ModelSlave<M> {
    /// Recompute the outputs if an input or parameter changed since they were last computed.
    ///
    /// In Initialization Mode (and in `error` after a failed call) the start values set since
    /// the last validation are applied first, as `fmi2ExitInitializationMode` will apply them
    /// (idempotent): the outputs read there are those of the parameters as set, and none is
    /// computed from an invalid one (a negative torque limit made a clamp panic: fmi2Fatal).
    /// Nothing here allocates unless it fails.
    fn refresh_outputs(&mut self, ctx: &mut Ctx) -> Status {
        if ctx.stale {
            let failed = Self::failure_status(ctx);
            if !ctx.validated {
                if let Err(e) = self.model.apply_parameters() {
                    return ctx.report(
                        failed,
                        format_args!(
                            "cannot compute outputs, invalid start values: {e}{}",
                            Self::still_in(ctx)
                        ),
                    );
                }
                ctx.validated = true;
            }
            if let Err(e) = self.model.update_outputs() {
                return ctx.report(
                    failed,
                    format_args!("computing outputs failed: {e}{}", Self::still_in(ctx)),
                );
            }
            ctx.stale = false;
        }
        Status::Ok
    }

    /// [`Slave::get_real`]: with the outputs up to date (recomputed first if they are stale),
    /// the run of values the slots take (each value reference an index into them), then the
    /// general path from the first value they do not take (an unknown reference, another type,
    /// a value that is not finite), which reports it as before.
    #[inline(never)]
    fn get_reals(&mut self, ctx: &mut Ctx, vr: &[u32], out: &mut [f64]) -> Status {
        let n = vr.len().min(out.len());
        if n == 0 {
            return Status::Ok;
        }
        if ctx.stale {
            let s = self.refresh_outputs(ctx);
            if s != Status::Ok {
                return s;
            }
        }
        let mut done = 0;
        while done < n {
            let Some(get) = self.real_getter(vr[done]) else {
                break;
            };
            let v = get(&self.model);
            if !v.is_finite() {
                break;
            }
            out[done] = v;
            done += 1;
        }
        if done == n {
            return Status::Ok;
        }
        self.get::<f64>(ctx, &vr[done..], &mut out[done..])
    }

    /// [`Slave::set_real`]: the run of finite Real inputs at the head of the call, each stored
    /// through its slot (no check that cannot fail for an input: settable in every state, never
    /// validated), marking the outputs stale if one of them feeds an output; then the general
    /// path from the first value that is anything else, as if it had stored the run.
    #[inline(never)]
    fn set_reals(&mut self, ctx: &mut Ctx, vr: &[u32], values: &[f64]) -> Status {
        let n = vr.len().min(values.len());
        let mut done = 0;
        while done < n && self.set_input(ctx, vr[done], values[done]) {
            done += 1;
        }
        if done == n {
            return Status::Ok;
        }
        self.set::<f64>(ctx, &vr[done..], &values[done..])
    }

    /// The getter of the Real variable `vr`, if it is one.
    #[inline(always)]
    fn real_getter(&self, vr: u32) -> Option<fn(&M) -> f64> {
        self.reals.get(vr as usize).and_then(|s| s.get)
    }

    /// Store `v` if `vr` is a Real input and `v` is finite (marking the outputs stale first if
    /// the input feeds one); whether it did.
    #[inline(always)]
    fn set_input(&mut self, ctx: &mut Ctx, vr: u32, v: f64) -> bool {
        let Some(slot) = self.reals.get(vr as usize) else {
            return false;
        };
        let Some(set) = slot.input else {
            return false;
        };
        if !v.is_finite() {
            return false;
        }
        ctx.stale |= slot.feeds;
        set(&mut self.model, v);
        true
    }

    /// How a `fmi2Get*` that cannot hand out its values fails: in Initialization Mode with
    /// [`Status::Refused`] (`fmi2Error`, the instance stays there: the start values can still
    /// be corrected), elsewhere with `fmi2Error` (the instance goes to `error`).
    fn failure_status(ctx: &Ctx) -> Status {
        if ctx.state == State::InitializationMode {
            Status::Refused
        } else {
            Status::Error
        }
    }

    /// The tail of a refused read's message in Initialization Mode.
    fn still_in(ctx: &Ctx) -> &'static str {
        if ctx.state == State::InitializationMode {
            " (the instance stays in initializationMode: set a valid value and read again)"
        } else {
            ""
        }
    }

    /// `fmi2Get<T>`, every check on every value. The Real per-step path
    /// ([`Slave::get_real`]) hands what it does not take itself to this.
    #[inline(never)]
    fn get<T: Scalar>(&mut self, ctx: &mut Ctx, vr: &[u32], out: &mut [T::C]) -> Status {
        if vr.is_empty() {
            return Status::Ok;
        }
        let s = self.refresh_outputs(ctx);
        if s != Status::Ok {
            return s;
        }
        let table = M::variables();
        for (&r, o) in vr.iter().zip(out.iter_mut()) {
            let var = match table.get(r as usize) {
                Some(v) => v,
                None => return unknown::<M>(ctx, r),
            };
            let Some((get, _)) = T::access(&var.access) else {
                return mismatch(ctx, var, T::NAME);
            };
            let v = get(&self.model);
            // Never hand out a non-finite value, whatever the causality (a calculated parameter
            // can overflow; a forged FMU state can hold NaN anywhere).
            if !v.is_finite() {
                return ctx.report(
                    Self::failure_status(ctx),
                    format_args!(
                        "{} {} is not finite ({v}){}",
                        var.causality.name(),
                        var.name,
                        Self::still_in(ctx)
                    ),
                );
            }
            *o = v.to_c();
        }
        Status::Ok
    }

    /// Set `values` at `vr`. A call is one transaction for the parameters it changes while
    /// stepping: they are validated together once (so `x.p` and `x.q` can change together), and
    /// if the model refuses the combination the model is put back exactly as it was before the
    /// call's parameters were stored, derived quantities included (`fmi2Discard`). A call that
    /// fails with `fmi2Error` part-way also restores the parameters it had changed. Inputs stored
    /// by the call stay stored.
    #[inline(never)]
    fn set<T: Scalar>(&mut self, ctx: &mut Ctx, vr: &[u32], values: &[T::C]) -> Status {
        // A run of finite inputs at the head of the call, stored with no check that cannot fail
        // for them (an input is settable in every state, never validated, only marks the
        // outputs stale: here any input, the conservative choice for the types without
        // slots). The general path below takes the rest of the call from the first value that
        // is anything else, as if it had stored the run. Reals come here only from their
        // first value [`Slave::set_real`] did not take.
        let table = M::variables();
        let mut done = 0;
        for (&r, &c) in vr.iter().zip(values.iter()) {
            let Some(var) = table.get(r as usize) else {
                break;
            };
            let (Causality::Input, Some((_, Some(set)))) = (var.causality, T::access(&var.access))
            else {
                break;
            };
            if var.variability == Variability::Constant {
                break;
            }
            let v = T::from_c(c);
            if !v.is_finite() {
                break;
            }
            set(&mut self.model, v);
            done += 1;
        }
        if done > 0 {
            ctx.stale = true;
        }
        if done == vr.len().min(values.len()) {
            return Status::Ok;
        }
        let (vr, values) = (&vr[done.min(vr.len())..], &values[done.min(values.len())..]);
        let mut worst = Status::Ok;
        // Parameters changed while stepping. Allocated only when a
        // call sets a parameter after initialization, never for inputs.
        let mut undo: Vec<Undo<M, T>> = Vec::new();
        for (&r, &c) in vr.iter().zip(values.iter()) {
            let var = match lookup::<M>(ctx, r) {
                Ok(v) => v,
                Err(s) => return self.rollback(&undo, s),
            };
            let Some((get, set)) = T::access(&var.access) else {
                let s = mismatch(ctx, var, T::NAME);
                return self.rollback(&undo, s);
            };
            if let Some(reason) = set_refusal(var, ctx.state) {
                let s = ctx.report(
                    Status::Error,
                    format_args!(
                        "cannot set {} {} (value reference {r}): {reason}",
                        var.causality.name(),
                        var.name
                    ),
                );
                return self.rollback(&undo, s);
            }
            let Some(set) = set else {
                let s = ctx.report(
                    Status::Error,
                    format_args!("variable {} has no setter", var.name),
                );
                return self.rollback(&undo, s);
            };
            let v = T::from_c(c);
            if !v.is_finite() {
                worst = worst.max(ctx.report(
                    Status::Discard,
                    format_args!("{}: value {v} is not finite; not stored", var.name),
                ));
                continue;
            }
            let validate = var.causality == Causality::Parameter
                && !matches!(ctx.state, State::Instantiated | State::InitializationMode);
            if validate {
                undo.push(Undo {
                    var,
                    set,
                    old: get(&self.model),
                    new: v,
                });
            } else {
                ctx.stale = true;
                if var.causality == Causality::Parameter {
                    ctx.validated = false;
                }
            }
            set(&mut self.model, v);
        }
        if undo.is_empty() {
            return worst;
        }
        // The setters only store values; derived quantities change in `apply_parameters`
        // alone. This copy (no heap: the models are plain values) holds them as they were.
        let before = self.model.clone();
        match self.model.apply_parameters() {
            Ok(()) => {
                ctx.stale = true;
                worst
            }
            Err(e) => {
                self.model = before;
                let status = self.rollback(&undo, Status::Discard);
                let list = |f: &dyn Fn(&Undo<M, T>) -> String| {
                    undo.iter().map(f).collect::<Vec<_>>().join(", ")
                };
                let names = list(&|u| u.var.name.to_owned());
                let new = list(&|u| u.new.to_string());
                let old = list(&|u| u.old.to_string());
                let (value, restore) = if undo.len() == 1 {
                    ("value", "")
                } else {
                    ("values", " (refused together)")
                };
                worst.max(ctx.report(
                    status,
                    format_args!("{names}: {value} {new} refused{restore}, {old} kept: {e}"),
                ))
            }
        }
    }

    /// Put back the old values of the parameters in `undo` (newest first); `status`. The
    /// derived quantities were not touched since the call began, so nothing is re-applied.
    fn rollback<T: Scalar>(&mut self, undo: &[Undo<M, T>], status: Status) -> Status {
        for u in undo.iter().rev() {
            (u.set)(&mut self.model, u.old);
        }
        status
    }

    fn snap(&self, ctx: &Ctx) -> Snapshot<M> {
        Snapshot {
            model: self.model.clone(),
            time: ctx.time,
            state: ctx.state,
            stale: ctx.stale,
        }
    }

    fn foreign(ctx: &Ctx) -> Status {
        ctx.report(
            Status::Error,
            format_args!(
                "the FMU state does not belong to model {}",
                M::MODEL_IDENTIFIER
            ),
        )
    }
}

impl<M: Model> Slave for ModelSlave<M> {
    fn reset(&mut self) {
        self.model = M::default();
    }

    fn setup_experiment(&mut self, start: f64) {
        self.model.setup_experiment(start);
    }

    fn exit_initialization_mode(&mut self, ctx: &mut Ctx) -> Status {
        ctx.stale = true;
        match self.model.apply_parameters() {
            Ok(()) => {
                ctx.validated = true;
                Status::Ok
            }
            Err(e) => ctx.report(Status::Error, format_args!("invalid start values: {e}")),
        }
    }

    fn get_real(&mut self, ctx: &mut Ctx, vr: &[u32], out: &mut [f64]) -> Status {
        self.get_reals(ctx, vr, out)
    }
    #[inline]
    fn peek_real(&self, vr: u32) -> f64 {
        match self.real_getter(vr) {
            Some(get) => get(&self.model),
            None => f64::NAN,
        }
    }
    fn get_integer(&mut self, ctx: &mut Ctx, vr: &[u32], out: &mut [fmi2Integer]) -> Status {
        self.get::<i32>(ctx, vr, out)
    }
    fn get_boolean(&mut self, ctx: &mut Ctx, vr: &[u32], out: &mut [fmi2Boolean]) -> Status {
        self.get::<bool>(ctx, vr, out)
    }
    /// One finite value of a Real input (fmucontainer's runtime sets every input in a call of
    /// its own) is the per-step path: stored through its slot. Anything else goes to the
    /// general path ([`ModelSlave::set_reals`]).
    fn set_real(&mut self, ctx: &mut Ctx, vr: &[u32], values: &[f64]) -> Status {
        if let ([r], [v]) = (vr, values) {
            if self.set_input(ctx, *r, *v) {
                return Status::Ok;
            }
        }
        self.set_reals(ctx, vr, values)
    }
    fn set_integer(&mut self, ctx: &mut Ctx, vr: &[u32], values: &[fmi2Integer]) -> Status {
        self.set::<i32>(ctx, vr, values)
    }
    fn set_boolean(&mut self, ctx: &mut Ctx, vr: &[u32], values: &[fmi2Boolean]) -> Status {
        self.set::<bool>(ctx, vr, values)
    }

    fn refuse_type(&self, ctx: &Ctx, vr: u32, expected: &str) -> Status {
        match lookup::<M>(ctx, vr) {
            Ok(var) => mismatch(ctx, var, expected),
            Err(s) => s,
        }
    }

    fn variable_count(&self) -> u32 {
        // The slots are as long as the table, whose length the registry bounds far below 2^32.
        self.reals.len() as u32
    }

    fn do_step(&mut self, ctx: &mut Ctx, t: f64, h: f64) -> Status {
        // Positive and finite: `h·0 = ±0` exactly when `h` is finite (NaN for ±∞ and NaN, which
        // then fail the comparison), written so that it compiles to two comparisons and not to
        // a classification of `h`'s bits (what `h.is_finite()` here became).
        let valid_h = h > 0.0 && h * 0.0 == 0.0;
        if !valid_h {
            return step_refused(
                ctx,
                format_args!("communication step size must be positive and finite, got {h}"),
            );
        }
        let tol = 1e-9 * ctx.time.abs().max(1.0);
        let in_sync = (t - ctx.time).abs() <= tol;
        if !in_sync {
            return step_refused(
                ctx,
                format_args!(
                    "currentCommunicationPoint {t} does not match the FMU time {}",
                    ctx.time
                ),
            );
        }
        // The step's end must be finite too: finite `t` and `h` can overflow the FMU time to ∞
        // (t = 1e300, h = f64::MAX; found by the fuzzer through fmi3DoStep). Same test as above.
        if (t + h) * 0.0 != 0.0 {
            return step_refused(
                ctx,
                format_args!("the step from {t} by {h} ends past the largest finite time"),
            );
        }
        if ctx.stale {
            let s = self.refresh_outputs(ctx);
            if s != Status::Ok {
                return s;
            }
        }
        match self.model.do_step(t, h) {
            Ok(()) => {
                ctx.time = t + h;
                Status::Ok
            }
            Err(e) => step_refused(ctx, format_args!("step from t = {t} failed: {e}")),
        }
    }

    fn state_count(&self) -> usize {
        M::CONTINUOUS_STATES.len()
    }

    fn continuous_states(&mut self, ctx: &mut Ctx, x: &mut [f64]) -> Status {
        let s = self.refresh_outputs(ctx);
        if s != Status::Ok {
            return s;
        }
        self.model.continuous_states(x);
        // Never hand out a non-finite value, as `get`: a restored FMU state (one deserialized
        // from a forged buffer) can hold NaN anywhere (fuzzer finding 8).
        match x.iter().position(|v| !v.is_finite()) {
            None => Status::Ok,
            Some(i) => ctx.report(
                Self::failure_status(ctx),
                format_args!(
                    "state {} = {} is not finite{}",
                    M::CONTINUOUS_STATES[i].state,
                    x[i],
                    Self::still_in(ctx)
                ),
            ),
        }
    }

    fn set_continuous_states(&mut self, ctx: &mut Ctx, x: &[f64]) -> Status {
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            return ctx.report(
                Status::Error,
                format_args!(
                    "state {} = {} is not finite; no state set",
                    M::CONTINUOUS_STATES[i].state,
                    x[i]
                ),
            );
        }
        self.model.set_continuous_states(x);
        ctx.stale = true;
        Status::Ok
    }

    fn derivatives(&mut self, ctx: &mut Ctx, dx: &mut [f64]) -> Status {
        let s = self.refresh_outputs(ctx);
        if s != Status::Ok {
            return s;
        }
        if let Err(e) = self.model.derivatives(dx) {
            return ctx.report(
                Self::failure_status(ctx),
                format_args!("computing the derivatives failed: {e}"),
            );
        }
        match dx.iter().position(|v| !v.is_finite()) {
            None => Status::Ok,
            Some(i) => ctx.report(
                Self::failure_status(ctx),
                format_args!(
                    "derivative {} = {} is not finite{}",
                    M::CONTINUOUS_STATES[i].derivative,
                    dx[i],
                    Self::still_in(ctx)
                ),
            ),
        }
    }

    fn nominals(&self, nominal: &mut [f64]) {
        self.model.nominals(nominal);
    }

    fn snapshot(&self, ctx: &Ctx) -> Box<dyn Any> {
        Box::new(self.snap(ctx))
    }

    fn snapshot_into(&self, ctx: &Ctx, slot: &mut FmuState) {
        match slot.0.downcast_mut::<Snapshot<M>>() {
            Some(s) => {
                s.model.clone_from(&self.model);
                s.time = ctx.time;
                s.state = ctx.state;
                s.stale = ctx.stale;
            }
            None => slot.0 = self.snapshot(ctx),
        }
    }

    /// Restore semantics: the model's values and the FMU time come from the state; the
    /// lifecycle state stays what it is (a state taken before initialization can be set while
    /// stepping and the other way round), except in `error`, where a restore is the standard's
    /// way to go on and brings back the lifecycle state the snapshot was taken in. Set into a
    /// stepping state, the snapshot's parameters are validated first (refused with `fmi2Error`
    /// and the model unchanged if invalid); a snapshot taken before initialization is then
    /// applied as `fmi2ExitInitializationMode` would.
    fn restore(&mut self, ctx: &mut Ctx, state: &FmuState) -> Status {
        let Some(s) = state.0.downcast_ref::<Snapshot<M>>() else {
            return Self::foreign(ctx);
        };
        if !super::state::GET_FMU_STATE.allowed_in(s.state) {
            // Only a forged serialized state can claim one (fatal, stepInProgress).
            return ctx.report(
                Status::Error,
                format_args!(
                    "the FMU state claims lifecycle state {:?}, which no fmi2GetFMUstate \
                     records; not restored",
                    s.state
                ),
            );
        }
        let target = if ctx.state == State::Error {
            s.state
        } else {
            ctx.state
        };
        let foreign_kind = if ctx.model_exchange {
            target.co_simulation_only()
        } else {
            target.model_exchange_only()
        };
        if foreign_kind {
            // Only from `error`: a state taken by an instance of the other interface would
            // bring back a lifecycle state this instance cannot be in.
            return ctx.report(
                Status::Error,
                format_args!(
                    "the FMU state was taken in state {:?}, which an instance made for {} \
                     cannot enter; not restored",
                    s.state,
                    if ctx.model_exchange {
                        "Model Exchange"
                    } else {
                        "co-simulation"
                    }
                ),
            );
        }
        let before_init = |st: State| matches!(st, State::Instantiated | State::InitializationMode);
        if before_init(target) {
            self.model.clone_from(&s.model);
            ctx.stale = true;
            ctx.validated = false;
        } else {
            let mut applied = s.model.clone();
            if let Err(e) = applied.apply_parameters() {
                return ctx.report(
                    Status::Error,
                    format_args!("the FMU state holds invalid parameters, not restored: {e}"),
                );
            }
            if before_init(s.state) {
                self.model = applied;
                ctx.stale = true;
            } else {
                self.model.clone_from(&s.model);
                ctx.stale = s.stale;
            }
            ctx.validated = true;
        }
        ctx.time = s.time;
        ctx.state = target;
        Status::Ok
    }

    fn serialize(&self, ctx: &Ctx, state: &FmuState) -> Result<Vec<u8>, Status> {
        let Some(s) = state.0.downcast_ref::<Snapshot<M>>() else {
            return Err(Self::foreign(ctx));
        };
        match postcard::to_allocvec(s) {
            Ok(payload) => Ok(serial::encode(M::GUID, schema_hash::<M>(), &payload)),
            Err(e) => Err(ctx.report(
                Status::Error,
                format_args!("serializing the state failed: {e}"),
            )),
        }
    }

    fn deserialize(&self, ctx: &Ctx, bytes: &[u8]) -> Result<Box<dyn Any>, Status> {
        let decoded = serial::decode(M::GUID, schema_hash::<M>(), bytes).and_then(|payload| {
            match postcard::take_from_bytes::<Snapshot<M>>(payload) {
                Ok((s, [])) => Ok(s),
                Ok((_, rest)) => Err(SerialError::Payload(format!(
                    "{} trailing bytes",
                    rest.len()
                ))),
                Err(e) => Err(SerialError::Payload(e.to_string())),
            }
        });
        match decoded {
            Ok(s) => Ok(Box::new(s)),
            Err(e) => Err(ctx.report(Status::Error, format_args!("{e}"))),
        }
    }
}
