//! FMI 3.0 (3.0.2), after `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h`.
#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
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
/// C `bool`, read as a byte (`!= 0` is true).
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = u8;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

/// `fmi3Status`.
pub type fmi3Status = c_int;
pub const fmi3OK: fmi3Status = 0;
pub const fmi3Warning: fmi3Status = 1;
pub const fmi3Discard: fmi3Status = 2;
pub const fmi3Error: fmi3Status = 3;
pub const fmi3Fatal: fmi3Status = 4;

/// `fmi3DependencyKind`.
pub type fmi3DependencyKind = c_int;
pub const fmi3Independent: fmi3DependencyKind = 0;
pub const fmi3Constant: fmi3DependencyKind = 1;
pub const fmi3Fixed: fmi3DependencyKind = 2;
pub const fmi3Tunable: fmi3DependencyKind = 3;
pub const fmi3Discrete: fmi3DependencyKind = 4;
pub const fmi3Dependent: fmi3DependencyKind = 5;

/// `fmi3IntervalQualifier`.
pub type fmi3IntervalQualifier = c_int;
pub const fmi3IntervalNotYetKnown: fmi3IntervalQualifier = 0;
pub const fmi3IntervalUnchanged: fmi3IntervalQualifier = 1;
pub const fmi3IntervalChanged: fmi3IntervalQualifier = 2;

/// `fmi3LogMessageCallback`: the message is final text (no format).
pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;

/// `fmi3IntermediateUpdateCallback`.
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

/// `fmi3ClockUpdateCallback`.
pub type fmi3ClockUpdateCallback =
    Option<unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment)>;
/// `fmi3LockPreemptionCallback` and `fmi3UnlockPreemptionCallback`.
pub type fmi3PreemptionCallback = Option<unsafe extern "C" fn()>;

// The function-pointer types of the 75 functions (`fmi3...TYPE`, FMI 3.0 §2.3, §3.2, §4.2, §5.2).

/// `fmi3Get{Float32,...,String}`: `values[nValues]`, nValues the sum of the variables' sizes.
pub type fmi3GetTYPE<T> = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *mut T,
    usize,
) -> fmi3Status;
/// `fmi3Set{Float32,...,String}`: `values[nValues]`.
pub type fmi3SetTYPE<T> = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *const T,
    usize,
) -> fmi3Status;
/// A function of the instance alone: `fmi3ExitInitializationMode`, `fmi3EnterEventMode`,
/// `fmi3Terminate`, `fmi3Reset`, the configuration modes, `fmi3EvaluateDiscreteStates`,
/// `fmi3EnterContinuousTimeMode`, `fmi3EnterStepMode`.
pub type fmi3InstanceTYPE = unsafe extern "C" fn(fmi3Instance) -> fmi3Status;
/// `valueReferences[n]`, then one array per clock (`fmi3{Get,Set}Shift*`, `Interval*`).
pub type fmi3ClockArrayTYPE<T> =
    unsafe extern "C" fn(fmi3Instance, *const fmi3ValueReference, usize, T) -> fmi3Status;

pub type fmi3GetVersionTYPE = unsafe extern "C" fn() -> *const c_char;
pub type fmi3SetDebugLoggingTYPE =
    unsafe extern "C" fn(fmi3Instance, fmi3Boolean, usize, *const fmi3String) -> fmi3Status;
pub type fmi3InstantiateModelExchangeTYPE = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
) -> fmi3Instance;
pub type fmi3InstantiateCoSimulationTYPE = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *const fmi3ValueReference,
    usize,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
    fmi3IntermediateUpdateCallback,
) -> fmi3Instance;
pub type fmi3InstantiateScheduledExecutionTYPE = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
    fmi3ClockUpdateCallback,
    fmi3PreemptionCallback,
    fmi3PreemptionCallback,
) -> fmi3Instance;
pub type fmi3FreeInstanceTYPE = unsafe extern "C" fn(fmi3Instance);
/// `toleranceDefined`, `tolerance`, `startTime`, `stopTimeDefined`, `stopTime`.
pub type fmi3EnterInitializationModeTYPE = unsafe extern "C" fn(
    fmi3Instance,
    fmi3Boolean,
    fmi3Float64,
    fmi3Float64,
    fmi3Boolean,
    fmi3Float64,
) -> fmi3Status;
pub type fmi3ExitInitializationModeTYPE = fmi3InstanceTYPE;
pub type fmi3EnterEventModeTYPE = fmi3InstanceTYPE;
pub type fmi3TerminateTYPE = fmi3InstanceTYPE;
pub type fmi3ResetTYPE = fmi3InstanceTYPE;
pub type fmi3GetFloat32TYPE = fmi3GetTYPE<fmi3Float32>;
pub type fmi3GetFloat64TYPE = fmi3GetTYPE<fmi3Float64>;
pub type fmi3GetInt8TYPE = fmi3GetTYPE<fmi3Int8>;
pub type fmi3GetUInt8TYPE = fmi3GetTYPE<fmi3UInt8>;
pub type fmi3GetInt16TYPE = fmi3GetTYPE<fmi3Int16>;
pub type fmi3GetUInt16TYPE = fmi3GetTYPE<fmi3UInt16>;
pub type fmi3GetInt32TYPE = fmi3GetTYPE<fmi3Int32>;
pub type fmi3GetUInt32TYPE = fmi3GetTYPE<fmi3UInt32>;
pub type fmi3GetInt64TYPE = fmi3GetTYPE<fmi3Int64>;
pub type fmi3GetUInt64TYPE = fmi3GetTYPE<fmi3UInt64>;
pub type fmi3GetBooleanTYPE = fmi3GetTYPE<fmi3Boolean>;
pub type fmi3GetStringTYPE = fmi3GetTYPE<fmi3String>;
/// `valueSizes[nValues]`, `values[nValues]`.
pub type fmi3GetBinaryTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *mut usize,
    *mut fmi3Binary,
    usize,
) -> fmi3Status;
pub type fmi3GetClockTYPE = fmi3ClockArrayTYPE<*mut fmi3Clock>;
pub type fmi3SetFloat32TYPE = fmi3SetTYPE<fmi3Float32>;
pub type fmi3SetFloat64TYPE = fmi3SetTYPE<fmi3Float64>;
pub type fmi3SetInt8TYPE = fmi3SetTYPE<fmi3Int8>;
pub type fmi3SetUInt8TYPE = fmi3SetTYPE<fmi3UInt8>;
pub type fmi3SetInt16TYPE = fmi3SetTYPE<fmi3Int16>;
pub type fmi3SetUInt16TYPE = fmi3SetTYPE<fmi3UInt16>;
pub type fmi3SetInt32TYPE = fmi3SetTYPE<fmi3Int32>;
pub type fmi3SetUInt32TYPE = fmi3SetTYPE<fmi3UInt32>;
pub type fmi3SetInt64TYPE = fmi3SetTYPE<fmi3Int64>;
pub type fmi3SetUInt64TYPE = fmi3SetTYPE<fmi3UInt64>;
pub type fmi3SetBooleanTYPE = fmi3SetTYPE<fmi3Boolean>;
pub type fmi3SetStringTYPE = fmi3SetTYPE<fmi3String>;
/// `valueSizes[nValues]`, `values[nValues]`.
pub type fmi3SetBinaryTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *const usize,
    *const fmi3Binary,
    usize,
) -> fmi3Status;
pub type fmi3SetClockTYPE = fmi3ClockArrayTYPE<*const fmi3Clock>;
pub type fmi3GetNumberOfVariableDependenciesTYPE =
    unsafe extern "C" fn(fmi3Instance, fmi3ValueReference, *mut usize) -> fmi3Status;
/// `dependent`, `elementIndicesOfDependent[n]`, `independents[n]`,
/// `elementIndicesOfIndependents[n]`, `dependencyKinds[n]`, `n`.
pub type fmi3GetVariableDependenciesTYPE = unsafe extern "C" fn(
    fmi3Instance,
    fmi3ValueReference,
    *mut usize,
    *mut fmi3ValueReference,
    *mut usize,
    *mut fmi3DependencyKind,
    usize,
) -> fmi3Status;
pub type fmi3GetFMUStateTYPE = unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status;
pub type fmi3SetFMUStateTYPE = unsafe extern "C" fn(fmi3Instance, fmi3FMUState) -> fmi3Status;
pub type fmi3FreeFMUStateTYPE = unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status;
pub type fmi3SerializedFMUStateSizeTYPE =
    unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut usize) -> fmi3Status;
pub type fmi3SerializeFMUStateTYPE =
    unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut fmi3Byte, usize) -> fmi3Status;
pub type fmi3DeserializeFMUStateTYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3Byte, usize, *mut fmi3FMUState) -> fmi3Status;
/// Unknowns, knowns, `seed[nSeed]`, `sensitivity[nSensitivity]` (also the adjoint's).
pub type fmi3GetDirectionalDerivativeTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *const fmi3ValueReference,
    usize,
    *const fmi3Float64,
    usize,
    *mut fmi3Float64,
    usize,
) -> fmi3Status;
pub type fmi3GetAdjointDerivativeTYPE = fmi3GetDirectionalDerivativeTYPE;
pub type fmi3EnterConfigurationModeTYPE = fmi3InstanceTYPE;
pub type fmi3ExitConfigurationModeTYPE = fmi3InstanceTYPE;
/// `intervals[n]`, `qualifiers[n]`.
pub type fmi3GetIntervalDecimalTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *mut fmi3Float64,
    *mut fmi3IntervalQualifier,
) -> fmi3Status;
/// `counters[n]`, `resolutions[n]`, `qualifiers[n]`.
pub type fmi3GetIntervalFractionTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *mut fmi3UInt64,
    *mut fmi3UInt64,
    *mut fmi3IntervalQualifier,
) -> fmi3Status;
pub type fmi3GetShiftDecimalTYPE = fmi3ClockArrayTYPE<*mut fmi3Float64>;
/// `counters[n]`, `resolutions[n]`.
pub type fmi3GetShiftFractionTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *mut fmi3UInt64,
    *mut fmi3UInt64,
) -> fmi3Status;
pub type fmi3SetIntervalDecimalTYPE = fmi3ClockArrayTYPE<*const fmi3Float64>;
/// `counters[n]`, `resolutions[n]`.
pub type fmi3SetIntervalFractionTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *const fmi3UInt64,
    *const fmi3UInt64,
) -> fmi3Status;
pub type fmi3SetShiftDecimalTYPE = fmi3ClockArrayTYPE<*const fmi3Float64>;
pub type fmi3SetShiftFractionTYPE = fmi3SetIntervalFractionTYPE;
pub type fmi3EvaluateDiscreteStatesTYPE = fmi3InstanceTYPE;
/// `discreteStatesNeedUpdate`, `terminateSimulation`, `nominalsOfContinuousStatesChanged`,
/// `valuesOfContinuousStatesChanged`, `nextEventTimeDefined`, `nextEventTime`.
pub type fmi3UpdateDiscreteStatesTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
) -> fmi3Status;

// Model exchange (FMI 3.0 §3.2).
pub type fmi3EnterContinuousTimeModeTYPE = fmi3InstanceTYPE;
/// `noSetFMUStatePriorToCurrentPoint`, `enterEventMode`, `terminateSimulation`.
pub type fmi3CompletedIntegratorStepTYPE = unsafe extern "C" fn(
    fmi3Instance,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
) -> fmi3Status;
pub type fmi3SetTimeTYPE = unsafe extern "C" fn(fmi3Instance, fmi3Float64) -> fmi3Status;
pub type fmi3SetContinuousStatesTYPE =
    unsafe extern "C" fn(fmi3Instance, *const fmi3Float64, usize) -> fmi3Status;
/// `values[n]`: the derivatives, event indicators, states or nominals.
pub type fmi3Float64ArrayTYPE =
    unsafe extern "C" fn(fmi3Instance, *mut fmi3Float64, usize) -> fmi3Status;
pub type fmi3GetContinuousStateDerivativesTYPE = fmi3Float64ArrayTYPE;
pub type fmi3GetEventIndicatorsTYPE = fmi3Float64ArrayTYPE;
pub type fmi3GetContinuousStatesTYPE = fmi3Float64ArrayTYPE;
pub type fmi3GetNominalsOfContinuousStatesTYPE = fmi3Float64ArrayTYPE;
pub type fmi3GetNumberOfEventIndicatorsTYPE =
    unsafe extern "C" fn(fmi3Instance, *mut usize) -> fmi3Status;
pub type fmi3GetNumberOfContinuousStatesTYPE =
    unsafe extern "C" fn(fmi3Instance, *mut usize) -> fmi3Status;

// Co-simulation (FMI 3.0 §4.2).
pub type fmi3EnterStepModeTYPE = fmi3InstanceTYPE;
/// `valueReferences[n]`, `orders[n]`, `values[nValues]`.
pub type fmi3GetOutputDerivativesTYPE = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *const fmi3Int32,
    *mut fmi3Float64,
    usize,
) -> fmi3Status;
/// `currentCommunicationPoint`, `communicationStepSize`, `noSetFMUStatePriorToCurrentPoint`,
/// then the out-arguments `eventHandlingNeeded`, `terminateSimulation`, `earlyReturn`,
/// `lastSuccessfulTime`.
pub type fmi3DoStepTYPE = unsafe extern "C" fn(
    fmi3Instance,
    fmi3Float64,
    fmi3Float64,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
) -> fmi3Status;

// Scheduled execution (FMI 3.0 §5.2).
pub type fmi3ActivateModelPartitionTYPE =
    unsafe extern "C" fn(fmi3Instance, fmi3ValueReference, fmi3Float64) -> fmi3Status;

/// The 75 functions an FMI 3.0 binary exports whatever its interface types (FMI 3.0 §2.5;
/// FMPy resolves all of them), sorted.
pub const FUNCTIONS: [&str; 75] = [
    "fmi3ActivateModelPartition",
    "fmi3CompletedIntegratorStep",
    "fmi3DeserializeFMUState",
    "fmi3DoStep",
    "fmi3EnterConfigurationMode",
    "fmi3EnterContinuousTimeMode",
    "fmi3EnterEventMode",
    "fmi3EnterInitializationMode",
    "fmi3EnterStepMode",
    "fmi3EvaluateDiscreteStates",
    "fmi3ExitConfigurationMode",
    "fmi3ExitInitializationMode",
    "fmi3FreeFMUState",
    "fmi3FreeInstance",
    "fmi3GetAdjointDerivative",
    "fmi3GetBinary",
    "fmi3GetBoolean",
    "fmi3GetClock",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetContinuousStates",
    "fmi3GetDirectionalDerivative",
    "fmi3GetEventIndicators",
    "fmi3GetFMUState",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt16",
    "fmi3GetInt32",
    "fmi3GetInt64",
    "fmi3GetInt8",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetOutputDerivatives",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3GetString",
    "fmi3GetUInt16",
    "fmi3GetUInt32",
    "fmi3GetUInt64",
    "fmi3GetUInt8",
    "fmi3GetVariableDependencies",
    "fmi3GetVersion",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateScheduledExecution",
    "fmi3Reset",
    "fmi3SerializeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SetBinary",
    "fmi3SetBoolean",
    "fmi3SetClock",
    "fmi3SetContinuousStates",
    "fmi3SetDebugLogging",
    "fmi3SetFMUState",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt16",
    "fmi3SetInt32",
    "fmi3SetInt64",
    "fmi3SetInt8",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3SetString",
    "fmi3SetTime",
    "fmi3SetUInt16",
    "fmi3SetUInt32",
    "fmi3SetUInt64",
    "fmi3SetUInt8",
    "fmi3Terminate",
    "fmi3UpdateDiscreteStates",
];
