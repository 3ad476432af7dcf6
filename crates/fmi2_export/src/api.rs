//! The generic implementation of every FMI 2.0 co-simulation function.
//!
//! Each function here has the C signature of its FMI namesake and is generic
//! over the model; [`crate::export_fmi2!`] defines the exported `fmi2...`
//! symbols that forward to them. Every entry point:
//! - returns `fmi2Error` for a NULL `fmi2Component` (nothing to log to),
//! - catches panics (`fmi2Fatal` with a log line; nothing unwinds into C),
//! - logs the call under `logCalls` when that category is on (the message is
//!   only formatted then),
//! - checks the state machine for the instance's interface and state
//!   ([`Call::allowed_for`]) and then its arguments.
//!
//! Safety: the pointer arguments must be as the FMI 2.0 standard describes
//! them (NULL is detected and refused where the standard allows a check;
//! arrays must have the given length; `c` must come from [`instantiate`] of
//! the same `M` and not be freed). The per-function `# Safety` sections are
//! therefore omitted.
#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;

use super::continuous_states::continuous_states;
use super::entry::{enter, slice, slice_mut};
use super::fmu_state::Snapshot;
use super::guid::guid_of_interfaces;
use super::instance::Instance;
use super::logging::{Category, Logger};
use super::model::FmuModel;
use super::resource::path_from_file_uri;
use super::scalar::ByValue;
use super::state_machine::{Call, Interface, State};
use super::types::*;

use fmi2Status::{fmi2Error, fmi2OK};

unsafe fn vr_list(vr: *const fmi2ValueReference, nvr: usize) -> String {
    match slice(vr, nvr) {
        Some(s) if s.len() <= 16 => format!("{s:?}"),
        Some(s) => format!("{:?}... ({} vrs)", &s[..16], s.len()),
        None => "NULL".into(),
    }
}

// ---------------------------------------------------------------------------
// Platform and version

pub fn get_types_platform() -> *const std::ffi::c_char {
    TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> *const std::ffi::c_char {
    FMI_VERSION.as_ptr()
}

// ---------------------------------------------------------------------------
// Instantiation and life cycle

/// `fmi2Instantiate` of a co-simulation-only model: `fmi2ModelExchange` is refused.
pub unsafe fn instantiate<M: FmuModel>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    catch_unwind(AssertUnwindSafe(|| unsafe {
        let args = (instance_name, fmu_type, fmu_guid, fmu_resource_location, functions, logging_on);
        instantiate_checked::<M>(args, false)
    }))
    .unwrap_or(null_mut())
}

/// `fmi2Instantiate` of a model that implements both interfaces
/// ([`super::model::ModelExchange`]): either `fmuType`.
pub unsafe fn instantiate_model_exchange<M: super::model::ModelExchange>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    catch_unwind(AssertUnwindSafe(|| unsafe {
        let args = (instance_name, fmu_type, fmu_guid, fmu_resource_location, functions, logging_on);
        instantiate_checked::<M>(args, true)
    }))
    .unwrap_or(null_mut())
}

type InstantiateArgs = (fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean);

unsafe fn instantiate_checked<M: FmuModel>(args: InstantiateArgs, model_exchange: bool) -> fmi2Component {
    let (instance_name, fmu_type, fmu_guid, fmu_resource_location, functions, logging_on) = args;
    // Without callbacks there is nobody to tell why; the standard requires them.
    let Some(functions) = functions.as_ref() else { return null_mut() };
    if functions.logger.is_none() {
        return null_mut();
    }
    let name = if instance_name.is_null() { c"" } else { CStr::from_ptr(instance_name) };
    let logger = Logger::new(functions.logger, functions.componentEnvironment, name.into(), logging_on != 0);
    let refuse = |msg: String| {
        logger.log(fmi2Error, Category::StatusError, format_args!("fmi2Instantiate: {msg}"));
        null_mut()
    };
    if instance_name.is_null() {
        return refuse("instanceName is NULL".into());
    }
    let interface = if fmu_type == fmi2CoSimulation {
        Interface::CoSimulation
    } else if fmu_type == fmi2ModelExchange && model_exchange {
        Interface::ModelExchange
    } else if fmu_type == fmi2ModelExchange {
        return refuse("fmuType fmi2ModelExchange is not supported: this FMU implements co-simulation only".into());
    } else {
        return refuse(format!("unknown fmuType {fmu_type}"));
    };
    if fmu_guid.is_null() {
        return refuse("fmuGUID is NULL".into());
    }
    // One table for the GUID and the instance: building it is most of an instantiation.
    let table = M::table();
    let variables = table.variables();
    let ours = guid_of_interfaces(M::MODEL_IDENTIFIER, M::VERSION, &variables, M::MODEL_EXCHANGE);
    let theirs = CStr::from_ptr(fmu_guid).to_string_lossy();
    if theirs != ours.as_str() {
        return refuse(format!(
            "GUID {theirs} does not match this FMU's GUID {ours} (modelDescription.xml and binary are from different builds)"
        ));
    }
    let resource_dir = if fmu_resource_location.is_null() {
        logger.log(fmi2Status::fmi2Warning, Category::StatusWarning, "fmi2Instantiate: fmuResourceLocation is NULL");
        None
    } else {
        let uri = CStr::from_ptr(fmu_resource_location).to_string_lossy();
        match path_from_file_uri(&uri) {
            Ok(p) => Some(p),
            Err(e) => {
                logger.log(fmi2Status::fmi2Warning, Category::StatusWarning, format_args!("fmi2Instantiate: {e}"));
                None
            }
        }
    };
    let nominals = match interface {
        Interface::CoSimulation => Vec::new(),
        Interface::ModelExchange => continuous_states(&variables).iter().map(|s| s.nominal).collect(),
    };
    let instance = Box::new(Instance::<M>::new(M::new(), table, logger, resource_dir, ours, interface, nominals));
    Box::into_raw(instance) as fmi2Component
}

pub unsafe fn free_instance<M: FmuModel>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let ptr = c as *mut Instance<M>;
    let _ = catch_unwind(AssertUnwindSafe(|| unsafe {
        let inst = &*ptr;
        if inst.logger.enabled(Category::Calls) {
            inst.log(fmi2OK, Category::Calls, "fmi2FreeInstance()");
        }
        drop(Box::from_raw(ptr));
    }));
}

pub unsafe fn set_debug_logging<M: FmuModel>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let call = Call::SetDebugLogging;
    enter::<M>(
        c,
        call,
        || format!("loggingOn={logging_on}, nCategories={n_categories}"),
        |inst| unsafe {
            let Some(cats) = slice(categories, n_categories) else {
                return inst.fail(call, format_args!("categories is NULL (nCategories = {n_categories})"));
            };
            if let Some(i) = cats.iter().position(|p| p.is_null()) {
                return inst.fail(call, format_args!("categories[{i}] is NULL"));
            }
            let names: Vec<&CStr> = cats.iter().map(|&p| CStr::from_ptr(p)).collect();
            match inst.logger.set_debug_logging(logging_on != 0, &names) {
                Ok(()) => fmi2OK,
                // A misspelt category should not end the simulation (fmi2Error would leave the
                // instance in Error): nothing is changed, and the message, sent even with the
                // status categories off (as FMI 2.0 has it for fmi2Warning), lists the known names.
                Err(e) => {
                    inst.logger.send(
                        fmi2Status::fmi2Warning,
                        Category::StatusWarning,
                        format_args!("{}: {e}; no category was changed, call again with known names", call.name()),
                    );
                    fmi2Status::fmi2Warning
                }
            }
        },
    )
}

pub unsafe fn setup_experiment<M: FmuModel>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    let args = || {
        format!("toleranceDefined={tolerance_defined}, tolerance={tolerance}, startTime={start_time}, stopTimeDefined={stop_time_defined}, stopTime={stop_time}")
    };
    enter::<M>(c, Call::SetupExperiment, args, |inst| {
        inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
    })
}

pub unsafe fn enter_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    enter::<M>(c, Call::EnterInitializationMode, String::new, Instance::enter_initialization_mode)
}

pub unsafe fn exit_initialization_mode<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    enter::<M>(c, Call::ExitInitializationMode, String::new, Instance::exit_initialization_mode)
}

pub unsafe fn terminate<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    enter::<M>(c, Call::Terminate, String::new, Instance::terminate)
}

pub unsafe fn reset<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    enter::<M>(c, Call::Reset, String::new, Instance::reset)
}

// ---------------------------------------------------------------------------
// Getting and setting variables

/// The frame of every `fmi2Get*`: `vr` and `value` as slices of `nvr` (NULL refused with its
/// name), handed to `body`.
unsafe fn get_into<M: FmuModel, C>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut C,
    body: impl FnOnce(&mut Instance<M>, &[u32], &mut [C]) -> fmi2Status,
) -> fmi2Status {
    enter::<M>(
        c,
        call,
        || format!("vr={}, nvr={nvr}", vr_list(vr, nvr)),
        |inst| unsafe {
            let Some(vrs) = slice(vr, nvr) else { return inst.fail(call, format_args!("vr is NULL (nvr = {nvr})")) };
            let Some(out) = slice_mut(value, nvr) else {
                return inst.fail(call, format_args!("value is NULL (nvr = {nvr})"));
            };
            body(inst, vrs, out)
        },
    )
}

/// The frame of every `fmi2Set*`, as [`get_into`].
unsafe fn set_from<M: FmuModel, C>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const C,
    body: impl FnOnce(&mut Instance<M>, &[u32], &[C]) -> fmi2Status,
) -> fmi2Status {
    enter::<M>(
        c,
        call,
        || format!("vr={}, nvr={nvr}", vr_list(vr, nvr)),
        |inst| unsafe {
            let Some(vrs) = slice(vr, nvr) else { return inst.fail(call, format_args!("vr is NULL (nvr = {nvr})")) };
            let Some(values) = slice(value, nvr) else {
                return inst.fail(call, format_args!("value is NULL (nvr = {nvr})"));
            };
            body(inst, vrs, values)
        },
    )
}

unsafe fn get_scalars<M: FmuModel, T: ByValue>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T::C,
) -> fmi2Status {
    get_into::<M, _>(c, call, vr, nvr, value, |inst, vrs, out| inst.get_values::<T>(call, vrs, out))
}

unsafe fn set_scalars<M: FmuModel, T: ByValue>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T::C,
) -> fmi2Status {
    set_from::<M, _>(c, call, vr, nvr, value, |inst, vrs, values| inst.set_values::<T>(call, vrs, values))
}

pub unsafe fn get_real<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_scalars::<M, f64>(c, Call::GetReal, vr, nvr, value)
}

pub unsafe fn get_integer<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    get_scalars::<M, i32>(c, Call::GetInteger, vr, nvr, value)
}

pub unsafe fn get_boolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_scalars::<M, bool>(c, Call::GetBoolean, vr, nvr, value)
}

pub unsafe fn set_real<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_scalars::<M, f64>(c, Call::SetReal, vr, nvr, value)
}

pub unsafe fn set_integer<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    set_scalars::<M, i32>(c, Call::SetInteger, vr, nvr, value)
}

pub unsafe fn set_boolean<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_scalars::<M, bool>(c, Call::SetBoolean, vr, nvr, value)
}

pub unsafe fn get_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let call = Call::GetString;
    get_into::<M, _>(c, call, vr, nvr, value, |inst, vrs, out| inst.get_strings(call, vrs, out))
}

pub unsafe fn set_string<M: FmuModel>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let call = Call::SetString;
    set_from::<M, _>(c, call, vr, nvr, value, |inst, vrs, values| {
        // Borrowed for the call only: set_strings copies each text in.
        let texts: Vec<Option<&CStr>> =
            values.iter().map(|&p| (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) })).collect();
        inst.set_strings(call, vrs, &texts)
    })
}

// ---------------------------------------------------------------------------
// FMU state

pub unsafe fn get_fmu_state<M: FmuModel>(c: fmi2Component, fmu_state: *mut fmi2FMUstate) -> fmi2Status {
    let call = Call::GetFMUstate;
    enter::<M>(
        c,
        call,
        || format!("FMUstate={fmu_state:?}"),
        |inst| unsafe {
            if fmu_state.is_null() {
                return inst.fail(call, "FMUstate is NULL");
            }
            if (*fmu_state).is_null() {
                let snapshot = Snapshot::new(inst.state_tag, inst.model.clone(), inst.layer);
                *fmu_state = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate;
                return fmi2OK;
            }
            match Snapshot::<M>::from_ptr(*fmu_state, inst.state_tag) {
                Ok(snapshot) => {
                    snapshot.model.clone_from(&inst.model);
                    snapshot.layer = inst.layer;
                    fmi2OK
                }
                Err(e) => inst.fail(call, format_args!("*FMUstate: {e}")),
            }
        },
    )
}

pub unsafe fn set_fmu_state<M: FmuModel>(c: fmi2Component, fmu_state: fmi2FMUstate) -> fmi2Status {
    let call = Call::SetFMUstate;
    enter::<M>(
        c,
        call,
        || format!("FMUstate={fmu_state:?}"),
        |inst| unsafe {
            match Snapshot::<M>::from_ptr(fmu_state, inst.state_tag) {
                Ok(snapshot) => match snapshot.layer.state.interface() {
                    Some(theirs) if theirs != inst.interface() => {
                        let state = snapshot.layer.state;
                        inst.fail(
                            call,
                            format_args!(
                                "the FMU state is of an instance of {} (state {state}), this one is of {}",
                                theirs.type_name(),
                                inst.interface().type_name()
                            ),
                        )
                    }
                    _ => {
                        inst.model.clone_from(&snapshot.model);
                        inst.layer = snapshot.layer;
                        inst.states_discarded = false;
                        fmi2OK
                    }
                },
                Err(e) => inst.fail(call, e),
            }
        },
    )
}

pub unsafe fn free_fmu_state<M: FmuModel>(c: fmi2Component, fmu_state: *mut fmi2FMUstate) -> fmi2Status {
    let call = Call::FreeFMUstate;
    enter::<M>(
        c,
        call,
        || format!("FMUstate={fmu_state:?}"),
        |inst| unsafe {
            if fmu_state.is_null() {
                return inst.fail(call, "FMUstate is NULL");
            }
            if (*fmu_state).is_null() {
                return fmi2OK;
            }
            match Snapshot::<M>::from_ptr(*fmu_state, inst.state_tag) {
                Ok(snapshot) => {
                    snapshot.invalidate();
                    drop(Box::from_raw(snapshot as *mut Snapshot<M>));
                    *fmu_state = null_mut();
                    fmi2OK
                }
                Err(e) => inst.fail(call, format_args!("*FMUstate: {e}")),
            }
        },
    )
}

pub unsafe fn serialized_fmu_state_size<M: FmuModel>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let call = Call::SerializedFMUstateSize;
    enter::<M>(
        c,
        call,
        || format!("FMUstate={fmu_state:?}"),
        |inst| unsafe {
            if size.is_null() {
                return inst.fail(call, "size is NULL");
            }
            match Snapshot::<M>::from_ptr(fmu_state, inst.state_tag) {
                Ok(snapshot) => {
                    *size = snapshot.serialize(&inst.table, &inst.guid).len();
                    fmi2OK
                }
                Err(e) => inst.fail(call, e),
            }
        },
    )
}

pub unsafe fn serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let call = Call::SerializeFMUstate;
    enter::<M>(
        c,
        call,
        || format!("FMUstate={fmu_state:?}, size={size}"),
        |inst| unsafe {
            let snapshot = match Snapshot::<M>::from_ptr(fmu_state, inst.state_tag) {
                Ok(s) => s,
                Err(e) => return inst.fail(call, e),
            };
            let bytes = snapshot.serialize(&inst.table, &inst.guid);
            if size != bytes.len() {
                return inst.fail(
                    call,
                    format_args!("size {size} is not the size fmi2SerializedFMUstateSize returns ({})", bytes.len()),
                );
            }
            let Some(out) = slice_mut(serialized_state as *mut u8, size) else {
                return inst.fail(call, "serializedState is NULL");
            };
            out.copy_from_slice(&bytes);
            fmi2OK
        },
    )
}

pub unsafe fn de_serialize_fmu_state<M: FmuModel>(
    c: fmi2Component,
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    let call = Call::DeSerializeFMUstate;
    enter::<M>(
        c,
        call,
        || format!("size={size}, FMUstate={fmu_state:?}"),
        |inst| unsafe {
            if fmu_state.is_null() {
                return inst.fail(call, "FMUstate is NULL");
            }
            let Some(bytes) = slice(serialized_state as *const u8, size) else {
                return inst.fail(call, "serializedState is NULL");
            };
            let snapshot = match Snapshot::<M>::deserialize(bytes, &inst.table, inst.state_tag, &inst.guid) {
                Ok(s) => s,
                Err(e) => return inst.fail(call, e),
            };
            if (*fmu_state).is_null() {
                *fmu_state = Box::into_raw(Box::new(snapshot)) as fmi2FMUstate;
                return fmi2OK;
            }
            match Snapshot::<M>::from_ptr(*fmu_state, inst.state_tag) {
                Ok(existing) => {
                    *existing = snapshot;
                    fmi2OK
                }
                Err(e) => inst.fail(call, format_args!("*FMUstate: {e}")),
            }
        },
    )
}

// ---------------------------------------------------------------------------
// Unsupported optional features

unsafe fn unsupported<M: FmuModel>(c: fmi2Component, call: Call, why: &'static str) -> fmi2Status {
    enter::<M>(c, call, String::new, |inst| inst.fail(call, format_args!("not supported ({why})")))
}

pub unsafe fn get_directional_derivative<M: FmuModel>(
    c: fmi2Component,
    _v_unknown_ref: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    unsupported::<M>(c, Call::GetDirectionalDerivative, "providesDirectionalDerivative=false")
}

pub unsafe fn set_real_input_derivatives<M: FmuModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsupported::<M>(c, Call::SetRealInputDerivatives, "canInterpolateInputs=false")
}

pub unsafe fn get_real_output_derivatives<M: FmuModel>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsupported::<M>(c, Call::GetRealOutputDerivatives, "MaxOutputDerivativeOrder=0")
}

// ---------------------------------------------------------------------------
// Stepping and status

pub unsafe fn do_step<M: FmuModel>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    let args = || {
        format!("currentCommunicationPoint={current_communication_point}, communicationStepSize={communication_step_size}, noSetFMUStatePriorToCurrentPoint={no_set_fmu_state_prior_to_current_point}")
    };
    enter::<M>(c, Call::DoStep, args, |inst| inst.do_step(current_communication_point, communication_step_size))
}

pub unsafe fn cancel_step<M: FmuModel>(c: fmi2Component) -> fmi2Status {
    // Never allowed (see `Call::CancelStep`); `enter` logs why.
    enter::<M>(c, Call::CancelStep, String::new, |_| fmi2Error)
}

/// Common frame of the `fmi2Get*Status` functions: NULL `value` check, then `answer`.
unsafe fn status<M: FmuModel, T>(
    c: fmi2Component,
    call: Call,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance<M>) -> Option<T>,
) -> fmi2Status {
    enter::<M>(
        c,
        call,
        || format!("s={kind}"),
        |inst| unsafe {
            if value.is_null() {
                return inst.fail(call, "value is NULL");
            }
            match answer(inst) {
                Some(v) => {
                    *value = v;
                    fmi2OK
                }
                None => inst.status_unavailable(call, kind),
            }
        },
    )
}

pub unsafe fn get_status<M: FmuModel>(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Status) -> fmi2Status {
    status::<M, _>(c, Call::GetStatus, s, value, |_| None)
}

pub unsafe fn get_real_status<M: FmuModel>(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
    status::<M, _>(c, Call::GetRealStatus, s, value, |inst| {
        (s == fmi2LastSuccessfulTime).then_some(inst.layer.last_successful_time)
    })
}

pub unsafe fn get_integer_status<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    status::<M, _>(c, Call::GetIntegerStatus, s, value, |_| None)
}

pub unsafe fn get_boolean_status<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // The FMU never asks the master to end the simulation.
    status::<M, _>(c, Call::GetBooleanStatus, s, value, |_| (s == fmi2Terminated).then_some(fmi2False))
}

pub unsafe fn get_string_status<M: FmuModel>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    status::<M, _>(c, Call::GetStringStatus, s, value, |_| None)
}

// ---------------------------------------------------------------------------
// Diagnostics (not part of FMI; for tests and tools)

/// The state-machine state of an instance, `None` for NULL.
pub unsafe fn state_of<M: FmuModel>(c: fmi2Component) -> Option<State> {
    (c as *const Instance<M>).as_ref().map(Instance::state)
}

/// The decoded resource directory of an instance.
pub unsafe fn resource_dir_of<'a, M: FmuModel>(c: fmi2Component) -> Option<&'a std::path::Path> {
    (c as *const Instance<M>).as_ref().and_then(Instance::resource_dir)
}

/// Access to the wrapped model (read only).
pub unsafe fn model_of<'a, M: FmuModel>(c: fmi2Component) -> Option<&'a M> {
    (c as *const Instance<M>).as_ref().map(Instance::model)
}
