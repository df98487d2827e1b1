//! The FMI 2.0.4 state machines, co-simulation and Model Exchange, on one set of states: status,
//! and which function may be called in which state (the tables of sections 4.2.4 and 3.2.3 of
//! the standard); FMI 3.0's on the same states ([`fmi3`]).

use serde::{Deserialize, Serialize};

use super::types::fmi2Status;

/// Co-simulation state of one instance (`startAndEnd` is "no instance").
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
    /// Model Exchange: Event Mode (after `fmi2ExitInitializationMode`, `fmi2EnterEventMode`).
    EventMode,
    /// Model Exchange: Continuous-Time Mode (after `fmi2EnterContinuousTimeMode`).
    ContinuousTimeMode,
}

impl State {
    /// Every state an instance can be in, for table-driven checks.
    pub const ALL: [State; 11] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
        State::EventMode,
        State::ContinuousTimeMode,
    ];

    /// Whether this is a state of Model Exchange only (an instance made for co-simulation never
    /// enters one, nor a Model Exchange instance a state of co-simulation only).
    pub const fn model_exchange_only(self) -> bool {
        matches!(self, State::EventMode | State::ContinuousTimeMode)
    }

    /// Whether this is a state of co-simulation only.
    pub const fn co_simulation_only(self) -> bool {
        matches!(
            self,
            State::StepComplete | State::StepInProgress | State::StepFailed | State::StepCanceled
        )
    }

    /// This state's bit in a [`Func::mask`].
    pub const fn bit(self) -> u16 {
        1 << self as u16
    }
}

const INSTANTIATED: u16 = State::Instantiated.bit();
const INIT: u16 = State::InitializationMode.bit();
const STEP_COMPLETE: u16 = State::StepComplete.bit();
const STEP_IN_PROGRESS: u16 = State::StepInProgress.bit();
const STEP_FAILED: u16 = State::StepFailed.bit();
const STEP_CANCELED: u16 = State::StepCanceled.bit();
const TERMINATED: u16 = State::Terminated.bit();
const ERROR: u16 = State::Error.bit();
const EVENT: u16 = State::EventMode.bit();
const CONTINUOUS: u16 = State::ContinuousTimeMode.bit();
/// The two states of Model Exchange between initialization and termination.
const ME: u16 = EVENT | CONTINUOUS;

/// A glue-internal status; ordered so that "worst status wins" is `max`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    /// `fmi2Error` that leaves the lifecycle state as it is: an `fmi2Get*` in Initialization
    /// Mode whose outputs cannot be computed from the start values set so far. FMI 2.0 has no
    /// `fmi2Discard` for `fmi2Get*` in co-simulation, so the call is an error; but the cause is
    /// a value the master may still correct in this mode (and `fmi2ExitInitializationMode`
    /// refuses it anyway), so the instance stays in `initializationMode` instead of `error`.
    Refused,
    Error,
    Fatal,
}

impl From<Status> for fmi2Status {
    fn from(s: Status) -> Self {
        match s {
            Status::Ok => fmi2Status::fmi2OK,
            Status::Warning => fmi2Status::fmi2Warning,
            Status::Discard => fmi2Status::fmi2Discard,
            Status::Refused | Status::Error => fmi2Status::fmi2Error,
            Status::Fatal => fmi2Status::fmi2Fatal,
        }
    }
}

/// One FMI function: its name (for log messages) and the states it may be called in.
#[derive(Debug)]
pub struct Func {
    pub name: &'static str,
    pub mask: u16,
}

impl Func {
    /// Whether the function may be called in `state`.
    pub const fn allowed_in(&self, state: State) -> bool {
        self.mask & state.bit() != 0
    }
}

macro_rules! funcs {
    ($($id:ident = $name:literal : $mask:expr;)*) => {
        $(
            #[doc = concat!("`", $name, "`")]
            pub const $id: Func = Func { name: $name, mask: $mask };
        )*
        /// Every function that takes an instance, for table-driven checks.
        pub const ALL_FUNCS: &[&Func] = &[$(&$id),*];
    };
}

// The functions common to both interfaces are allowed in the Model Exchange states as FMI 2.0's
// table of section 3.2.3 allows them (a co-simulation instance never enters those states, so
// its table, section 4.2.4, is unchanged).
const ANY_BUT_FATAL: u16 = INSTANTIATED
    | INIT
    | STEP_COMPLETE
    | STEP_IN_PROGRESS
    | STEP_FAILED
    | STEP_CANCELED
    | TERMINATED
    | ERROR
    | ME;
const FREE_LIKE: u16 =
    INSTANTIATED | INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR | ME;
const GET_LIKE: u16 = INIT | STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR | ME;
// Inputs in every Model Exchange state; tunable parameters in Event Mode only (checked per
// variable, `set_refusal`).
const SET_LIKE: u16 = INSTANTIATED | INIT | STEP_COMPLETE | ME;
const STATUS_LIKE: u16 = STEP_COMPLETE | STEP_IN_PROGRESS | STEP_FAILED | TERMINATED;

funcs! {
    SET_DEBUG_LOGGING = "fmi2SetDebugLogging": ANY_BUT_FATAL;
    // The standard forbids fmi2FreeInstance in `fatal`; the glue still releases the memory there
    // (it is the only way out of that state), so `Fatal` is added to the mask.
    FREE_INSTANCE = "fmi2FreeInstance": FREE_LIKE | State::Fatal.bit();
    SETUP_EXPERIMENT = "fmi2SetupExperiment": INSTANTIATED;
    ENTER_INITIALIZATION_MODE = "fmi2EnterInitializationMode": INSTANTIATED;
    EXIT_INITIALIZATION_MODE = "fmi2ExitInitializationMode": INIT;
    TERMINATE = "fmi2Terminate": STEP_COMPLETE | STEP_FAILED | ME;
    RESET = "fmi2Reset": FREE_LIKE;
    GET_REAL = "fmi2GetReal": GET_LIKE;
    GET_INTEGER = "fmi2GetInteger": GET_LIKE;
    GET_BOOLEAN = "fmi2GetBoolean": GET_LIKE;
    GET_STRING = "fmi2GetString": GET_LIKE;
    SET_REAL = "fmi2SetReal": SET_LIKE;
    SET_INTEGER = "fmi2SetInteger": SET_LIKE;
    SET_BOOLEAN = "fmi2SetBoolean": SET_LIKE;
    SET_STRING = "fmi2SetString": SET_LIKE;
    GET_FMU_STATE = "fmi2GetFMUstate": FREE_LIKE;
    SET_FMU_STATE = "fmi2SetFMUstate": FREE_LIKE;
    FREE_FMU_STATE = "fmi2FreeFMUstate": FREE_LIKE;
    SERIALIZED_FMU_STATE_SIZE = "fmi2SerializedFMUstateSize": FREE_LIKE;
    SERIALIZE_FMU_STATE = "fmi2SerializeFMUstate": FREE_LIKE;
    DESERIALIZE_FMU_STATE = "fmi2DeSerializeFMUstate": FREE_LIKE;
    GET_DIRECTIONAL_DERIVATIVE = "fmi2GetDirectionalDerivative": GET_LIKE;
    SET_REAL_INPUT_DERIVATIVES = "fmi2SetRealInputDerivatives": INSTANTIATED | INIT | STEP_COMPLETE;
    GET_REAL_OUTPUT_DERIVATIVES = "fmi2GetRealOutputDerivatives":
        STEP_COMPLETE | STEP_FAILED | STEP_CANCELED | TERMINATED | ERROR;
    DO_STEP = "fmi2DoStep": STEP_COMPLETE;
    CANCEL_STEP = "fmi2CancelStep": STEP_IN_PROGRESS;
    GET_STATUS = "fmi2GetStatus": STATUS_LIKE;
    GET_REAL_STATUS = "fmi2GetRealStatus": STATUS_LIKE;
    GET_INTEGER_STATUS = "fmi2GetIntegerStatus": STATUS_LIKE;
    GET_BOOLEAN_STATUS = "fmi2GetBooleanStatus": STATUS_LIKE;
    GET_STRING_STATUS = "fmi2GetStringStatus": STATUS_LIKE;
    // Model Exchange (FMI 2.0 section 3.2.3).
    ENTER_EVENT_MODE = "fmi2EnterEventMode": ME;
    NEW_DISCRETE_STATES = "fmi2NewDiscreteStates": EVENT;
    ENTER_CONTINUOUS_TIME_MODE = "fmi2EnterContinuousTimeMode": EVENT;
    COMPLETED_INTEGRATOR_STEP = "fmi2CompletedIntegratorStep": CONTINUOUS;
    SET_TIME = "fmi2SetTime": ME;
    SET_CONTINUOUS_STATES = "fmi2SetContinuousStates": CONTINUOUS;
    GET_DERIVATIVES = "fmi2GetDerivatives": INIT | ME | TERMINATED | ERROR;
    GET_EVENT_INDICATORS = "fmi2GetEventIndicators": INIT | ME | TERMINATED | ERROR;
    GET_CONTINUOUS_STATES = "fmi2GetContinuousStates": INIT | ME | TERMINATED | ERROR;
    GET_NOMINALS_OF_CONTINUOUS_STATES = "fmi2GetNominalsOfContinuousStates":
        INSTANTIATED | INIT | ME | TERMINATED | ERROR;
}

/// The FMI 3.0 functions (co-simulation, section 4.2 of FMI 3.0.2, and Model Exchange, section
/// 3.2), on the same states: FMI 3.0's Step Mode is [`State::StepComplete`]; a co-simulation
/// instance is made with `eventModeUsed = false` (the only kind the glue makes:
/// `hasEventMode="false"`), so only a Model Exchange instance enters Event Mode; none enters
/// Configuration or Reconfiguration Mode, so the functions of those modes, of Scheduled
/// Execution and of clocks are allowed in no state (mask 0).
pub mod fmi3 {
    use super::*;

    const STEP: u16 = STEP_COMPLETE;
    const GET_LIKE3: u16 = INIT | STEP | TERMINATED | ERROR | ME;
    const SET_LIKE3: u16 = INSTANTIATED | INIT | STEP | ME;
    const FREE_LIKE3: u16 = INSTANTIATED | INIT | STEP | TERMINATED | ERROR | ME;
    const NEVER: u16 = 0;

    funcs! {
        SET_DEBUG_LOGGING = "fmi3SetDebugLogging": ANY_BUT_FATAL;
        // As fmi2FreeInstance: also in `fatal`, the only way out of it.
        FREE_INSTANCE = "fmi3FreeInstance": FREE_LIKE3 | State::Fatal.bit();
        ENTER_INITIALIZATION_MODE = "fmi3EnterInitializationMode": INSTANTIATED;
        EXIT_INITIALIZATION_MODE = "fmi3ExitInitializationMode": INIT;
        ENTER_EVENT_MODE = "fmi3EnterEventMode": ME;
        TERMINATE = "fmi3Terminate": STEP | ME;
        RESET = "fmi3Reset": FREE_LIKE3;
        GET_FLOAT64 = "fmi3GetFloat64": GET_LIKE3;
        GET_INT32 = "fmi3GetInt32": GET_LIKE3;
        GET_BOOLEAN = "fmi3GetBoolean": GET_LIKE3;
        // The types no model of the glue has: any value reference is refused.
        GET_FLOAT32 = "fmi3GetFloat32": GET_LIKE3;
        GET_INT8 = "fmi3GetInt8": GET_LIKE3;
        GET_UINT8 = "fmi3GetUInt8": GET_LIKE3;
        GET_INT16 = "fmi3GetInt16": GET_LIKE3;
        GET_UINT16 = "fmi3GetUInt16": GET_LIKE3;
        GET_UINT32 = "fmi3GetUInt32": GET_LIKE3;
        GET_INT64 = "fmi3GetInt64": GET_LIKE3;
        GET_UINT64 = "fmi3GetUInt64": GET_LIKE3;
        GET_STRING = "fmi3GetString": GET_LIKE3;
        GET_BINARY = "fmi3GetBinary": GET_LIKE3;
        SET_FLOAT64 = "fmi3SetFloat64": SET_LIKE3;
        SET_INT32 = "fmi3SetInt32": SET_LIKE3;
        SET_BOOLEAN = "fmi3SetBoolean": SET_LIKE3;
        SET_FLOAT32 = "fmi3SetFloat32": SET_LIKE3;
        SET_INT8 = "fmi3SetInt8": SET_LIKE3;
        SET_UINT8 = "fmi3SetUInt8": SET_LIKE3;
        SET_INT16 = "fmi3SetInt16": SET_LIKE3;
        SET_UINT16 = "fmi3SetUInt16": SET_LIKE3;
        SET_UINT32 = "fmi3SetUInt32": SET_LIKE3;
        SET_INT64 = "fmi3SetInt64": SET_LIKE3;
        SET_UINT64 = "fmi3SetUInt64": SET_LIKE3;
        SET_STRING = "fmi3SetString": SET_LIKE3;
        SET_BINARY = "fmi3SetBinary": SET_LIKE3;
        GET_CLOCK = "fmi3GetClock": NEVER;
        SET_CLOCK = "fmi3SetClock": NEVER;
        GET_NUMBER_OF_VARIABLE_DEPENDENCIES = "fmi3GetNumberOfVariableDependencies": FREE_LIKE3;
        GET_VARIABLE_DEPENDENCIES = "fmi3GetVariableDependencies": FREE_LIKE3;
        GET_FMU_STATE = "fmi3GetFMUState": FREE_LIKE3;
        SET_FMU_STATE = "fmi3SetFMUState": FREE_LIKE3;
        FREE_FMU_STATE = "fmi3FreeFMUState": FREE_LIKE3;
        SERIALIZED_FMU_STATE_SIZE = "fmi3SerializedFMUStateSize": FREE_LIKE3;
        SERIALIZE_FMU_STATE = "fmi3SerializeFMUState": FREE_LIKE3;
        DESERIALIZE_FMU_STATE = "fmi3DeserializeFMUState": FREE_LIKE3;
        GET_DIRECTIONAL_DERIVATIVE = "fmi3GetDirectionalDerivative": GET_LIKE3;
        GET_ADJOINT_DERIVATIVE = "fmi3GetAdjointDerivative": GET_LIKE3;
        ENTER_CONFIGURATION_MODE = "fmi3EnterConfigurationMode": NEVER;
        EXIT_CONFIGURATION_MODE = "fmi3ExitConfigurationMode": NEVER;
        GET_INTERVAL_DECIMAL = "fmi3GetIntervalDecimal": NEVER;
        GET_INTERVAL_FRACTION = "fmi3GetIntervalFraction": NEVER;
        GET_SHIFT_DECIMAL = "fmi3GetShiftDecimal": NEVER;
        GET_SHIFT_FRACTION = "fmi3GetShiftFraction": NEVER;
        SET_INTERVAL_DECIMAL = "fmi3SetIntervalDecimal": NEVER;
        SET_INTERVAL_FRACTION = "fmi3SetIntervalFraction": NEVER;
        SET_SHIFT_DECIMAL = "fmi3SetShiftDecimal": NEVER;
        SET_SHIFT_FRACTION = "fmi3SetShiftFraction": NEVER;
        EVALUATE_DISCRETE_STATES = "fmi3EvaluateDiscreteStates": NEVER;
        UPDATE_DISCRETE_STATES = "fmi3UpdateDiscreteStates": EVENT;
        // Model Exchange (section 3.2 of FMI 3.0.2), as FMI 2.0's.
        ENTER_CONTINUOUS_TIME_MODE = "fmi3EnterContinuousTimeMode": EVENT;
        COMPLETED_INTEGRATOR_STEP = "fmi3CompletedIntegratorStep": CONTINUOUS;
        SET_TIME = "fmi3SetTime": ME;
        SET_CONTINUOUS_STATES = "fmi3SetContinuousStates": CONTINUOUS;
        GET_CONTINUOUS_STATE_DERIVATIVES = "fmi3GetContinuousStateDerivatives":
            INIT | ME | TERMINATED | ERROR;
        GET_EVENT_INDICATORS = "fmi3GetEventIndicators": INIT | ME | TERMINATED | ERROR;
        GET_CONTINUOUS_STATES = "fmi3GetContinuousStates": INIT | ME | TERMINATED | ERROR;
        GET_NOMINALS_OF_CONTINUOUS_STATES = "fmi3GetNominalsOfContinuousStates":
            INSTANTIATED | INIT | ME | TERMINATED | ERROR;
        GET_NUMBER_OF_EVENT_INDICATORS = "fmi3GetNumberOfEventIndicators": FREE_LIKE3;
        GET_NUMBER_OF_CONTINUOUS_STATES = "fmi3GetNumberOfContinuousStates": FREE_LIKE3;
        ENTER_STEP_MODE = "fmi3EnterStepMode": NEVER;
        GET_OUTPUT_DERIVATIVES = "fmi3GetOutputDerivatives": STEP | TERMINATED | ERROR;
        DO_STEP = "fmi3DoStep": STEP;
        ACTIVATE_MODEL_PARTITION = "fmi3ActivateModelPartition": NEVER;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fatal_refuses_everything_but_free() {
        for f in ALL_FUNCS {
            assert_eq!(
                f.allowed_in(State::Fatal),
                f.name == "fmi2FreeInstance",
                "{}",
                f.name
            );
        }
    }

    #[test]
    fn do_step_only_in_step_complete() {
        for s in State::ALL {
            assert_eq!(DO_STEP.allowed_in(s), s == State::StepComplete);
        }
    }
}
