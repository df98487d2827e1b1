//! The registry of exported models: one cdylib serves every model in it, dispatching on the GUID
//! passed to `fmi2Instantiate`. The list itself, and the exported symbols, are the
//! [`export_fmus!`](crate::export_fmus) invocation in the model crate.

use super::entry::ModelEntry;

/// Declare the models this library exports as FMUs, in one list, and export the FMI 2.0 C API:
/// `export_fmus!(crate::models::Controller, crate::models::Plant);` at the root of the crate
/// built as the `cdylib` defines
/// - `pub static MODELS: &[ModelEntry]`, the list (for the XML generator and the packager), and
/// - `pub mod c_api`, the 44 `#[no_mangle] extern "C" fn fmi2*` entry points (co-simulation and Model
///   Exchange), each a call to its
///   namesake in [`exports`](crate::exports); `fmi2Instantiate` dispatches on the GUID over
///   `MODELS` (plus the test models with the `test-models` feature);
/// - `pub mod c_api3`, the FMI 3.0 entry points (`fmi3*`, every function of `fmi3Functions.h`),
///   each a call to its namesake in [`exports3`](crate::exports3);
///   `fmi3InstantiateCoSimulation` dispatches on the instantiation token (the GUID) likewise.
///
/// Invoke it once per shared library: two invocations would define each symbol twice.
#[macro_export]
macro_rules! export_fmus {
    ($($model:ty),* $(,)?) => {
        /// The models this library exports (each packaged as its own FMU).
        pub static MODELS: &[$crate::ModelEntry] =
            &[$($crate::ModelEntry::of::<$model>()),*];

        /// The exported FMI 2.0 C API, co-simulation and Model Exchange (defined by
        /// `fmi23_export::export_fmus!`).
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub mod c_api {
            use super::MODELS;
            use $crate::types::*;
            use ::core::ffi::c_char;

                #[no_mangle]
                pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                    $crate::exports::fmi2GetTypesPlatform()
                }

                #[no_mangle]
                pub extern "C" fn fmi2GetVersion() -> *const c_char {
                    $crate::exports::fmi2GetVersion()
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize, categories: *const fmi2String) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SetDebugLogging(c, loggingOn, nCategories, categories) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2Instantiate(instanceName: fmi2String, fmuType: fmi2Type, fmuGUID: fmi2String, _fmuResourceLocation: fmi2String, functions: *const fmi2CallbackFunctions, _visible: fmi2Boolean, loggingOn: fmi2Boolean) -> fmi2Component {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::instantiate_from(MODELS, instanceName, fmuType, fmuGUID, _fmuResourceLocation, functions, _visible, loggingOn) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2FreeInstance(c) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SetupExperiment(c: fmi2Component, _toleranceDefined: fmi2Boolean, _tolerance: fmi2Real, startTime: fmi2Real, _stopTimeDefined: fmi2Boolean, _stopTime: fmi2Real) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SetupExperiment(c, _toleranceDefined, _tolerance, startTime, _stopTimeDefined, _stopTime) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2EnterInitializationMode(c) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2ExitInitializationMode(c) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2Terminate(c) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2Reset(c) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Real) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetReal(c, vr, nvr, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Integer) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetInteger(c, vr, nvr, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2Boolean) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetBoolean(c, vr, nvr, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetString(c, vr, nvr, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Real) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SetReal(c, vr, nvr, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Integer) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SetInteger(c, vr, nvr, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SetBoolean(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2Boolean) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SetBoolean(c, vr, nvr, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SetString(c, vr, nvr, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetFMUstate(c, FMUstate) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SetFMUstate(c, FMUstate) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2FreeFMUstate(c, FMUstate) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SerializedFMUstateSize(c, FMUstate, size) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: usize) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SerializeFMUstate(c, FMUstate, serializedState, size) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2DeSerializeFMUstate(c, serializedState, size, FMUstate) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetDirectionalDerivative(c: fmi2Component, _vUnknown_ref: *const fmi2ValueReference, _nUnknown: usize, _vKnown_ref: *const fmi2ValueReference, _nKnown: usize, _dvKnown: *const fmi2Real, _dvUnknown: *mut fmi2Real) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetDirectionalDerivative(c, _vUnknown_ref, _nUnknown, _vKnown_ref, _nKnown, _dvKnown, _dvUnknown) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SetRealInputDerivatives(c: fmi2Component, _vr: *const fmi2ValueReference, _nvr: usize, _order: *const fmi2Integer, _value: *const fmi2Real) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SetRealInputDerivatives(c, _vr, _nvr, _order, _value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(c: fmi2Component, _vr: *const fmi2ValueReference, _nvr: usize, _order: *const fmi2Integer, _value: *mut fmi2Real) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetRealOutputDerivatives(c, _vr, _nvr, _order, _value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2DoStep(c: fmi2Component, currentCommunicationPoint: fmi2Real, communicationStepSize: fmi2Real, _noSetFMUStatePriorToCurrentPoint: fmi2Boolean) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2DoStep(c, currentCommunicationPoint, communicationStepSize, _noSetFMUStatePriorToCurrentPoint) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2CancelStep(c) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetStatus(c, s, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetRealStatus(c, s, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Integer) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetIntegerStatus(c, s, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetBooleanStatus(c, s, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetStringStatus(c, s, value) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2EnterEventMode(c) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, eventInfo: *mut fmi2EventInfo) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2NewDiscreteStates(c, eventInfo) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2EnterContinuousTimeMode(c) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2CompletedIntegratorStep(c: fmi2Component, noSetFMUStatePriorToCurrentPoint: fmi2Boolean, enterEventMode: *mut fmi2Boolean, terminateSimulation: *mut fmi2Boolean) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2CompletedIntegratorStep(c, noSetFMUStatePriorToCurrentPoint, enterEventMode, terminateSimulation) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SetTime(c, time) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, x: *const fmi2Real, nx: usize) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2SetContinuousStates(c, x, nx) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, derivatives: *mut fmi2Real, nx: usize) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetDerivatives(c, derivatives, nx) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, eventIndicators: *mut fmi2Real, ni: usize) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetEventIndicators(c, eventIndicators, ni) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, x: *mut fmi2Real, nx: usize) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetContinuousStates(c, x, nx) }
                }

                #[no_mangle]
                pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, x_nominal: *mut fmi2Real, nx: usize) -> fmi2Status {
                    // SAFETY: the master's FMI 2.0 obligations on the arguments, passed on unchanged.
                    unsafe { $crate::exports::fmi2GetNominalsOfContinuousStates(c, x_nominal, nx) }
                }
        }

        /// The exported FMI 3.0 C API, co-simulation and Model Exchange (defined by
        /// `fmi23_export::export_fmus!`).
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub mod c_api3 {
            use super::MODELS;
            use $crate::types3::*;
            use ::core::ffi::c_char;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                $crate::exports3::fmi3GetVersion()
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3BooleanIn, loggingOn: fmi3BooleanIn, eventModeUsed: fmi3BooleanIn, earlyReturnAllowed: fmi3BooleanIn, requiredIntermediateVariables: *const fmi3ValueReference, nRequiredIntermediateVariables: usize, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback, intermediateUpdate: fmi3IntermediateUpdateCallback) -> fmi3Instance {
                // SAFETY: the master's FMI 3.0 obligations on the arguments, passed on unchanged.
                unsafe { $crate::exports3::instantiate_co_simulation_from(MODELS, instanceName, instantiationToken, resourcePath, visible, loggingOn, eventModeUsed, earlyReturnAllowed, requiredIntermediateVariables, nRequiredIntermediateVariables, instanceEnvironment, logMessage, intermediateUpdate) }
            }

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(instanceName: fmi3String, instantiationToken: fmi3String, resourcePath: fmi3String, visible: fmi3BooleanIn, loggingOn: fmi3BooleanIn, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback) -> fmi3Instance {
                // SAFETY: the master's FMI 3.0 obligations on the arguments, passed on unchanged.
                unsafe { $crate::exports3::instantiate_model_exchange_from(MODELS, instanceName, instantiationToken, resourcePath, visible, loggingOn, instanceEnvironment, logMessage) }
            }

            $crate::__forward_fmi3! {
        fn fmi3SetDebugLogging(instance: fmi3Instance, loggingOn: fmi3BooleanIn, nCategories: usize, categories: *const fmi3String) -> fmi3Status;
        fn fmi3InstantiateScheduledExecution(_instanceName: fmi3String, _instantiationToken: fmi3String, _resourcePath: fmi3String, _visible: fmi3BooleanIn, _loggingOn: fmi3BooleanIn, instanceEnvironment: fmi3InstanceEnvironment, logMessage: fmi3LogMessageCallback, _clockUpdate: fmi3ClockUpdateCallback, _lockPreemption: fmi3PreemptionCallback, _unlockPreemption: fmi3PreemptionCallback) -> fmi3Instance;
        fn fmi3FreeInstance(instance: fmi3Instance);
        fn fmi3EnterInitializationMode(instance: fmi3Instance, _toleranceDefined: fmi3BooleanIn, _tolerance: fmi3Float64, startTime: fmi3Float64, _stopTimeDefined: fmi3BooleanIn, _stopTime: fmi3Float64) -> fmi3Status;
        fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status;
        fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status;
        fn fmi3Reset(instance: fmi3Instance) -> fmi3Status;
        fn fmi3GetFloat64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Float64, nValues: usize) -> fmi3Status;
        fn fmi3SetFloat64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Float64, nValues: usize) -> fmi3Status;
        fn fmi3GetInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int32, nValues: usize) -> fmi3Status;
        fn fmi3SetInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int32, nValues: usize) -> fmi3Status;
        fn fmi3GetBoolean(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Boolean, nValues: usize) -> fmi3Status;
        fn fmi3SetBoolean(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3BooleanIn, nValues: usize) -> fmi3Status;
        fn fmi3GetBinary(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, _valueSizes: *mut usize, values: *mut fmi3Binary, _nValues: usize) -> fmi3Status;
        fn fmi3SetBinary(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, _valueSizes: *const usize, values: *const fmi3Binary, _nValues: usize) -> fmi3Status;
        fn fmi3GetNumberOfVariableDependencies(instance: fmi3Instance, _valueReference: fmi3ValueReference, _nDependencies: *mut usize) -> fmi3Status;
        fn fmi3GetVariableDependencies(instance: fmi3Instance, _dependent: fmi3ValueReference, _elementIndicesOfDependent: *mut usize, _independents: *mut fmi3ValueReference, _elementIndicesOfIndependents: *mut usize, _dependencyKinds: *mut fmi3DependencyKind, _nDependencies: usize) -> fmi3Status;
        fn fmi3GetFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
        fn fmi3SetFMUState(instance: fmi3Instance, FMUState: fmi3FMUState) -> fmi3Status;
        fn fmi3FreeFMUState(instance: fmi3Instance, FMUState: *mut fmi3FMUState) -> fmi3Status;
        fn fmi3SerializedFMUStateSize(instance: fmi3Instance, FMUState: fmi3FMUState, size: *mut usize) -> fmi3Status;
        fn fmi3SerializeFMUState(instance: fmi3Instance, FMUState: fmi3FMUState, serializedState: *mut fmi3Byte, size: usize) -> fmi3Status;
        fn fmi3DeserializeFMUState(instance: fmi3Instance, serializedState: *const fmi3Byte, size: usize, FMUState: *mut fmi3FMUState) -> fmi3Status;
        fn fmi3GetDirectionalDerivative(instance: fmi3Instance, _unknowns: *const fmi3ValueReference, _nUnknowns: usize, _knowns: *const fmi3ValueReference, _nKnowns: usize, _seed: *const fmi3Float64, _nSeed: usize, _sensitivity: *mut fmi3Float64, _nSensitivity: usize) -> fmi3Status;
        fn fmi3GetAdjointDerivative(instance: fmi3Instance, _unknowns: *const fmi3ValueReference, _nUnknowns: usize, _knowns: *const fmi3ValueReference, _nKnowns: usize, _seed: *const fmi3Float64, _nSeed: usize, _sensitivity: *mut fmi3Float64, _nSensitivity: usize) -> fmi3Status;
        fn fmi3GetOutputDerivatives(instance: fmi3Instance, _valueReferences: *const fmi3ValueReference, _nValueReferences: usize, _orders: *const fmi3Int32, _values: *mut fmi3Float64, _nValues: usize) -> fmi3Status;
        fn fmi3DoStep(instance: fmi3Instance, currentCommunicationPoint: fmi3Float64, communicationStepSize: fmi3Float64, _noSetFMUStatePriorToCurrentPoint: fmi3BooleanIn, eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean, earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64) -> fmi3Status;
        fn fmi3GetFloat32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Float32, _nValues: usize) -> fmi3Status;
        fn fmi3SetFloat32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Float32, _nValues: usize) -> fmi3Status;
        fn fmi3GetInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int8, _nValues: usize) -> fmi3Status;
        fn fmi3SetInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int8, _nValues: usize) -> fmi3Status;
        fn fmi3GetUInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt8, _nValues: usize) -> fmi3Status;
        fn fmi3SetUInt8(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt8, _nValues: usize) -> fmi3Status;
        fn fmi3GetInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int16, _nValues: usize) -> fmi3Status;
        fn fmi3SetInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int16, _nValues: usize) -> fmi3Status;
        fn fmi3GetUInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt16, _nValues: usize) -> fmi3Status;
        fn fmi3SetUInt16(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt16, _nValues: usize) -> fmi3Status;
        fn fmi3GetUInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt32, _nValues: usize) -> fmi3Status;
        fn fmi3SetUInt32(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt32, _nValues: usize) -> fmi3Status;
        fn fmi3GetInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3Int64, _nValues: usize) -> fmi3Status;
        fn fmi3SetInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3Int64, _nValues: usize) -> fmi3Status;
        fn fmi3GetUInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3UInt64, _nValues: usize) -> fmi3Status;
        fn fmi3SetUInt64(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3UInt64, _nValues: usize) -> fmi3Status;
        fn fmi3GetString(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *mut fmi3String, _nValues: usize) -> fmi3Status;
        fn fmi3SetString(instance: fmi3Instance, valueReferences: *const fmi3ValueReference, nValueReferences: usize, values: *const fmi3String, _nValues: usize) -> fmi3Status;
        fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status;
        fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status;
        fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status;
        fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status;
        fn fmi3GetClock(instance: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _values: *mut fmi3Clock) -> fmi3Status;
        fn fmi3SetClock(instance: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _values: *const fmi3BooleanIn) -> fmi3Status;
        fn fmi3GetIntervalDecimal(instance: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _intervals: *mut fmi3Float64, _qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
        fn fmi3GetIntervalFraction(instance: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64, _qualifiers: *mut fmi3IntervalQualifier) -> fmi3Status;
        fn fmi3GetShiftDecimal(instance: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _shifts: *mut fmi3Float64) -> fmi3Status;
        fn fmi3GetShiftFraction(instance: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _counters: *mut fmi3UInt64, _resolutions: *mut fmi3UInt64) -> fmi3Status;
        fn fmi3SetIntervalDecimal(instance: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _intervals: *const fmi3Float64) -> fmi3Status;
        fn fmi3SetIntervalFraction(instance: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) -> fmi3Status;
        fn fmi3SetShiftDecimal(instance: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _shifts: *const fmi3Float64) -> fmi3Status;
        fn fmi3SetShiftFraction(instance: fmi3Instance, _vr: *const fmi3ValueReference, _n: usize, _counters: *const fmi3UInt64, _resolutions: *const fmi3UInt64) -> fmi3Status;
        fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status;
        fn fmi3UpdateDiscreteStates(instance: fmi3Instance, _discreteStatesNeedUpdate: *mut fmi3Boolean, _terminateSimulation: *mut fmi3Boolean, _nominalsOfContinuousStatesChanged: *mut fmi3Boolean, _valuesOfContinuousStatesChanged: *mut fmi3Boolean, _nextEventTimeDefined: *mut fmi3Boolean, _nextEventTime: *mut fmi3Float64) -> fmi3Status;
        fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status;
        fn fmi3CompletedIntegratorStep(instance: fmi3Instance, _noSetFMUStatePriorToCurrentPoint: fmi3BooleanIn, _enterEventMode: *mut fmi3Boolean, _terminateSimulation: *mut fmi3Boolean) -> fmi3Status;
        fn fmi3SetTime(instance: fmi3Instance, _time: fmi3Float64) -> fmi3Status;
        fn fmi3SetContinuousStates(instance: fmi3Instance, _x: *const fmi3Float64, _n: usize) -> fmi3Status;
        fn fmi3GetContinuousStateDerivatives(instance: fmi3Instance, _dx: *mut fmi3Float64, _n: usize) -> fmi3Status;
        fn fmi3GetEventIndicators(instance: fmi3Instance, _z: *mut fmi3Float64, _n: usize) -> fmi3Status;
        fn fmi3GetContinuousStates(instance: fmi3Instance, _x: *mut fmi3Float64, _n: usize) -> fmi3Status;
        fn fmi3GetNominalsOfContinuousStates(instance: fmi3Instance, _nominals: *mut fmi3Float64, _n: usize) -> fmi3Status;
        fn fmi3GetNumberOfEventIndicators(instance: fmi3Instance, _n: *mut usize) -> fmi3Status;
        fn fmi3GetNumberOfContinuousStates(instance: fmi3Instance, _n: *mut usize) -> fmi3Status;
        fn fmi3ActivateModelPartition(instance: fmi3Instance, _clockReference: fmi3ValueReference, _activationTime: fmi3Float64) -> fmi3Status;
            }
        }
    };
}

/// The `#[no_mangle]` FMI 3.0 entry points of [`export_fmus!`](crate::export_fmus), each a call
/// to its namesake in [`exports3`](crate::exports3) with the same arguments.
#[doc(hidden)]
#[macro_export]
macro_rules! __forward_fmi3 {
    ($(fn $name:ident($($arg:ident: $t:ty),* $(,)?) $(-> $ret:ty)?;)*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $name($($arg: $t),*) $(-> $ret)? {
            // SAFETY: the master's FMI 3.0 obligations on the arguments, passed on unchanged.
            unsafe { $crate::exports3::$name($($arg),*) }
        }
    )*};
}

/// Every model `fmi2Instantiate` can create: `models` (the `MODELS` of
/// [`export_fmus!`](crate::export_fmus)) and, with the `test-models` feature, the test models.
pub fn all_models(models: &'static [ModelEntry]) -> impl Iterator<Item = &'static ModelEntry> {
    models.iter().chain(test_models().iter())
}

#[cfg(feature = "test-models")]
fn test_models() -> &'static [ModelEntry] {
    super::test_models::TEST_MODELS
}

#[cfg(not(feature = "test-models"))]
fn test_models() -> &'static [ModelEntry] {
    &[]
}

/// The model with this GUID among [`all_models`]`(models)`.
pub fn find_by_guid(models: &'static [ModelEntry], guid: &[u8]) -> Option<&'static ModelEntry> {
    all_models(models).find(|e| e.guid.as_bytes() == guid)
}
