//! One FMU instance: the model, the FMI state machine, the logger and the
//! FMI-layer fields, plus the checked, safe-Rust implementation of every call.
//!
//! `api` turns C pointers into slices and references, catches panics and
//! checks the state machine, then calls the methods here. Every method that
//! refuses a call goes through [`Instance::fail`], which logs the message
//! (always sent) and moves the instance to [`State::Error`], as the standard
//! requires after `fmi2Error`; the message says so and how to go on ([`RECOVERY`]). A refused call never leaves the model half
//! changed: a set checks every value before it writes any.

use std::collections::BTreeMap;
use std::ffi::{CStr, CString};
use std::fmt::Display;
use std::path::{Path, PathBuf};

use super::guid::snapshot_tag;
use super::layer_state::LayerState;
use super::logging::{Category, Logger};
use super::model::{FmuModel, StepOutcome};
use super::scalar::ByValue;
use super::state_machine::{Call, Interface, State};
use super::table::{Declared, Phase, Table};
use super::types::fmi2Status;
use crate::variables::{VarType, Variable};

/// An FMU instance, boxed behind `fmi2Component`.
pub struct Instance<M: FmuModel> {
    pub(crate) model: M,
    pub(crate) layer: LayerState,
    pub(crate) logger: Logger,
    /// The model's variable table (built once per instance).
    pub(crate) table: Table<M>,
    resource_dir: Option<PathBuf>,
    /// [`super::guid::guid`] of `M` and the tag of its FMU-state snapshots,
    /// computed once at instantiation.
    pub(crate) guid: String,
    pub(crate) state_tag: u128,
    /// The interface it was instantiated for (`fmuType`).
    pub(crate) interface: Interface,
    /// Model exchange: the nominal of each continuous state, in vector order (its length
    /// is the number of states); empty for co-simulation.
    pub(crate) nominals: Vec<f64>,
    /// Model exchange: the last `fmi2SetContinuousStates` was discarded (a state not
    /// finite), and no finite states, FMU state or reset came since. The instance is at its
    /// earlier states, so its derivatives and event indicators are refused with
    /// `fmi2Discard` too: a master that went on regardless gets no silently stale numbers.
    pub(crate) states_discarded: bool,
    /// The text `fmi2GetString` last returned for each String variable (by value
    /// reference), as the C string its pointer points into. Replaced only when the
    /// variable is read again with another value, so a returned pointer stays valid until
    /// then (FMI 2.0 asks less: until the next call of the instance); one per variable,
    /// nothing leaks.
    strings: BTreeMap<u32, CString>,
}

/// How a master goes on from `Error` (FMI 2.0 allows both calls there): the end of every
/// message that puts an instance in `Error` or refuses a call there.
pub const RECOVERY: &str = "to go on, call fmi2Reset (back to Instantiated, every variable at its start value) \
     or fmi2SetFMUstate with a state saved earlier by fmi2GetFMUstate";

/// Absolute + relative tolerance used to compare times.
pub fn time_tolerance(t: f64) -> f64 {
    1e-9 * t.abs().max(1.0)
}

impl<M: FmuModel> Instance<M> {
    /// `table` is `M::table()` and `guid` its GUID ([`super::guid::guid`]); `nominals`
    /// those of the continuous states for model exchange, empty for co-simulation.
    pub fn new(
        model: M,
        table: Table<M>,
        logger: Logger,
        resource_dir: Option<PathBuf>,
        guid: String,
        interface: Interface,
        nominals: Vec<f64>,
    ) -> Self {
        let state_tag = snapshot_tag(&guid);
        let layer = LayerState::fresh();
        Instance {
            model,
            layer,
            logger,
            table,
            resource_dir,
            guid,
            state_tag,
            interface,
            nominals,
            states_discarded: false,
            strings: BTreeMap::new(),
        }
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }

    pub fn state(&self) -> State {
        self.layer.state
    }

    /// The decoded `fmuResourceLocation`, if it was a usable `file:` URI.
    pub fn resource_dir(&self) -> Option<&Path> {
        self.resource_dir.as_deref()
    }

    pub fn model(&self) -> &M {
        &self.model
    }

    pub fn log(&self, status: fmi2Status, category: Category, message: impl Display) {
        self.logger.log(status, category, message);
    }

    /// Refuse `call`: log `"{fmi2Name}: {msg}"`, saying that the instance is in `Error`
    /// and how to go on from there ([`RECOVERY`]), and go to `Error`.
    pub fn fail(&mut self, call: Call, msg: impl Display) -> fmi2Status {
        let was = self.layer.state;
        let name = call.name();
        match was {
            State::Fatal => self.log(fmi2Status::fmi2Error, Category::StatusError, format_args!("{name}: {msg}")),
            State::Error => self.log(
                fmi2Status::fmi2Error,
                Category::StatusError,
                format_args!("{name}: {msg}. The instance is in state Error since an earlier call failed: {RECOVERY}"),
            ),
            _ => {
                self.layer.state = State::Error;
                self.log(
                    fmi2Status::fmi2Error,
                    Category::StatusError,
                    format_args!("{name}: {msg}. The instance is now in state Error: {RECOVERY}"),
                )
            }
        }
        fmi2Status::fmi2Error
    }

    /// Discard `call`: log `"{fmi2Name}: {msg}"` under logStatusDiscard (always sent) and
    /// return `fmi2Discard`; the caller decides the state.
    pub fn discard(&mut self, call: Call, msg: impl Display) -> fmi2Status {
        self.log(fmi2Status::fmi2Discard, Category::StatusDiscard, format_args!("{}: {msg}", call.name()));
        fmi2Status::fmi2Discard
    }

    /// The instance is corrupt (a panic inside the model): only
    /// `fmi2FreeInstance` remains.
    pub fn fatal(&mut self, call: Call, msg: impl Display) -> fmi2Status {
        self.layer.state = State::Fatal;
        self.log(fmi2Status::fmi2Fatal, Category::StatusFatal, format_args!("{}: {msg}", call.name()));
        fmi2Status::fmi2Fatal
    }

    /// `call` is not allowed in the current state (or not for this interface).
    pub fn refuse_state(&mut self, call: Call) -> fmi2Status {
        let state = self.layer.state;
        if let Some(theirs) = call.interface().filter(|&i| i != self.interface) {
            return self.fail(
                call,
                format_args!(
                    "not allowed: a function of {} and this instance was instantiated as {}",
                    theirs.type_name(),
                    self.interface.type_name()
                ),
            );
        }
        match (call, state) {
            (Call::CancelStep, _) => self.fail(
                call,
                "not supported: fmi2DoStep is synchronous (canRunAsynchronuously=false) and never returns fmi2Pending",
            ),
            (_, State::Fatal) => self.fail(
                call,
                "not allowed in state Fatal (an earlier call failed fatally; only fmi2FreeInstance is possible)",
            ),
            _ => self.fail(call, format_args!("not allowed in state {state}")),
        }
    }

    fn phase(&self) -> Phase {
        match self.layer.state {
            State::Instantiated | State::InitializationMode => Phase::BeforeInitialization,
            _ => Phase::Initialized,
        }
    }

    /// The row of `vr` if it exists and has type `ty`; on error the message.
    fn row_of_type(&self, vr: u32, ty: VarType) -> Result<&Declared<M>, String> {
        let row = self.table.lookup(vr).ok_or_else(|| format!("unknown value reference {vr}"))?;
        let v = &row.variable;
        if v.var_type != ty {
            return Err(format!("value reference {vr} ('{}') is a {:?} variable, not {ty:?}", v.name, v.var_type));
        }
        Ok(row)
    }

    /// The row of `vr` if it may be set now with a value of type `ty`.
    fn settable_row(&self, vr: u32, ty: VarType) -> Result<&Declared<M>, String> {
        let row = self.row_of_type(vr, ty)?;
        let v: &Variable = &row.variable;
        let state = self.layer.state;
        let ok = match state {
            State::Instantiated | State::InitializationMode => v.settable_before_init(),
            State::StepComplete | State::EventMode => v.settable_during_step(),
            State::ContinuousTimeMode => v.settable_in_continuous_time(),
            _ => false,
        };
        if ok {
            return Ok(row);
        }
        let mut refusal = format!(
            "variable '{}' (value reference {vr}, causality {:?}, variability {:?}) cannot be set in state {state}",
            v.name, v.causality, v.variability
        );
        if let Some(hint) = &row.not_settable_hint {
            refusal += &format!(": {hint}");
        }
        Err(refusal)
    }

    /// `fmi2Get{Real,Integer,Boolean}` on checked slices (`vrs.len() == out.len()`).
    pub fn get_values<T: ByValue>(&mut self, call: Call, vrs: &[u32], out: &mut [T::C]) -> fmi2Status {
        let phase = self.phase();
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let value = self.row_of_type(vr, T::TYPE).map(|row| row.get::<T>(&self.model, phase));
            match value {
                Ok(Some(v)) => *slot = v.to_c(),
                Ok(None) => unreachable!("the row's type was checked"),
                Err(msg) => return self.fail(call, msg),
            }
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2Set{Real,Integer,Boolean}`: every value reference and every value is
    /// checked before any value is written, so a refused call changes nothing.
    pub fn set_values<T: ByValue>(&mut self, call: Call, vrs: &[u32], values: &[T::C]) -> fmi2Status {
        for (&vr, &value) in vrs.iter().zip(values) {
            let checked =
                self.settable_row(vr, T::TYPE).and_then(|row| row.check(&T::from_c(value)).map_err(|e| e.to_string()));
            if let Err(msg) = checked {
                return self.fail(call, msg);
            }
        }
        let phase = self.phase();
        for (&vr, &value) in vrs.iter().zip(values) {
            let row = self.table.lookup(vr).expect("checked above");
            if let Err(msg) = row.write(&mut self.model, phase, T::from_c(value)) {
                return self.fatal(call, format_args!("a checked value could not be written: {msg}"));
            }
        }
        if !vrs.is_empty() {
            self.model.values_changed();
            self.report(call);
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2GetString` on checked slices (`vrs.len() == out.len()`): each pointer is into
    /// the instance's copy of the text (its `strings`), valid until that
    /// variable is read again with another value or the instance is freed.
    pub fn get_strings(&mut self, call: Call, vrs: &[u32], out: &mut [*const std::ffi::c_char]) -> fmi2Status {
        let phase = self.phase();
        for (&vr, slot) in vrs.iter().zip(out.iter_mut()) {
            let row = match self.row_of_type(vr, VarType::String) {
                Ok(row) => row,
                Err(msg) => return self.fail(call, msg),
            };
            let text: String = row.get(&self.model, phase).expect("the row's type was checked");
            let kept = match self.strings.get(&vr) {
                Some(kept) if kept.as_bytes() == text.as_bytes() => kept,
                _ => match CString::new(text) {
                    Ok(c) => self.strings.entry(vr).insert_entry(c).into_mut(),
                    Err(e) => {
                        // A set and a restored state refuse a NUL; only a model's own
                        // write can put one there.
                        let msg = format!(
                            "'{}' holds a NUL character (at byte {}), which a C string cannot hold",
                            row.variable.name,
                            e.nul_position()
                        );
                        return self.fail(call, msg);
                    }
                },
            };
            *slot = kept.as_ptr();
        }
        fmi2Status::fmi2OK
    }

    /// `fmi2SetString` on checked slices (`None`: a NULL pointer). Each text is copied in
    /// (the instance owns it; nothing of the caller's is kept) after every value reference
    /// and every text is checked (not NULL, UTF-8, the variable's rule): a refused call
    /// changes nothing.
    pub fn set_strings(&mut self, call: Call, vrs: &[u32], values: &[Option<&CStr>]) -> fmi2Status {
        let mut texts = Vec::with_capacity(vrs.len());
        for (k, (&vr, value)) in vrs.iter().zip(values).enumerate() {
            let checked = self.settable_row(vr, VarType::String).and_then(|row| {
                let name = &row.variable.name;
                let value = value.ok_or_else(|| format!("value[{k}] for '{name}' (value reference {vr}) is NULL"))?;
                let text = value.to_str().map_err(|e| {
                    format!("value[{k}] for '{name}' (value reference {vr}) is not UTF-8 ({e}); nothing was set")
                })?;
                let text = text.to_owned();
                row.check(&text).map_err(|e| e.to_string())?;
                Ok(text)
            });
            match checked {
                Ok(text) => texts.push(text),
                Err(msg) => return self.fail(call, msg),
            }
        }
        let phase = self.phase();
        for (&vr, text) in vrs.iter().zip(texts) {
            let row = self.table.lookup(vr).expect("checked above");
            if let Err(msg) = row.write(&mut self.model, phase, text) {
                return self.fatal(call, format_args!("a checked value could not be written: {msg}"));
            }
        }
        if !vrs.is_empty() {
            self.model.values_changed();
            self.report(call);
        }
        fmi2Status::fmi2OK
    }

    /// Log the model's warnings ([`FmuModel::report`]) as those of `call`.
    pub(super) fn report(&mut self, call: Call) {
        let Instance { model, logger, .. } = self;
        model.report(&mut |warning| {
            logger.log(fmi2Status::fmi2Warning, Category::StatusWarning, format_args!("{}: {warning}", call.name()))
        });
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> fmi2Status {
        let call = Call::SetupExperiment;
        if !start.is_finite() {
            return self.fail(call, format_args!("startTime must be finite, got {start}"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return self.fail(call, format_args!("stopTime {stop} must be finite and >= startTime {start}"));
            }
        }
        self.model.set_start_time(start);
        self.layer.start_time = start;
        self.layer.stop_time = stop;
        self.layer.experiment_set = true;
        self.layer.last_successful_time = start;
        fmi2Status::fmi2OK
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        if !self.layer.experiment_set {
            // The standard requires fmi2SetupExperiment first; be lenient
            // and use the default experiment's start time.
            let start = M::default_experiment().0;
            self.log(
                fmi2Status::fmi2Warning,
                Category::StatusWarning,
                format_args!(
                    "fmi2EnterInitializationMode: fmi2SetupExperiment was not called; using startTime {start}"
                ),
            );
            self.model.set_start_time(start);
            self.layer.start_time = start;
            self.layer.last_successful_time = start;
        }
        self.layer.state = State::InitializationMode;
        fmi2Status::fmi2OK
    }

    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        match self.model.exit_initialization() {
            Ok(()) => {
                self.report(Call::ExitInitializationMode);
                self.layer.state = match self.interface {
                    Interface::CoSimulation => State::StepComplete,
                    Interface::ModelExchange => State::EventMode,
                };
                self.layer.last_successful_time = self.model.time();
                fmi2Status::fmi2OK
            }
            Err(e) => self.fail(Call::ExitInitializationMode, e),
        }
    }

    pub fn terminate(&mut self) -> fmi2Status {
        self.layer.state = State::Terminated;
        fmi2Status::fmi2OK
    }

    /// Back to a fresh model in `Instantiated`; name, logger and logging
    /// settings stay.
    pub fn reset(&mut self) -> fmi2Status {
        self.model = M::new();
        self.layer = LayerState::fresh();
        self.states_discarded = false;
        fmi2Status::fmi2OK
    }

    pub fn do_step(&mut self, time: f64, step: f64) -> fmi2Status {
        let call = Call::DoStep;
        if !(step.is_finite() && step > 0.0) {
            return self.fail(call, format_args!("communicationStepSize must be > 0 and finite, got {step}"));
        }
        let now = self.model.time();
        if !time.is_finite() || (time - now).abs() > time_tolerance(now) {
            return self
                .fail(call, format_args!("currentCommunicationPoint {time} is not the FMU's current time {now}"));
        }
        let end = time + step;
        if let Some(stop) = self.layer.stop_time {
            if end > stop + time_tolerance(stop) {
                return self.fail(call, format_args!("step from {time} to {end} goes beyond stopTime {stop}"));
            }
        }
        match self.model.do_step(time, step) {
            StepOutcome::Completed => {
                self.layer.last_successful_time = self.model.time();
                fmi2Status::fmi2OK
            }
            StepOutcome::Discarded { last_successful_time, reason } => {
                self.layer.last_successful_time = last_successful_time;
                self.layer.state = State::StepFailed;
                self.discard(
                    call,
                    format_args!("step from {time} by {step} discarded at {last_successful_time}: {reason}"),
                )
            }
        }
    }

    /// A status kind this FMU does not provide: `fmi2Discard`, as the
    /// standard says for unavailable status values (the state is unchanged).
    pub fn status_unavailable(&mut self, call: Call, kind: i32) -> fmi2Status {
        let why = match kind {
            0 => "fmi2DoStepStatus is only defined after fmi2DoStep returned fmi2Pending, which this synchronous FMU never does",
            1 => "fmi2PendingStatus is only defined after fmi2DoStep returned fmi2Pending, which this synchronous FMU never does",
            2 => "fmi2LastSuccessfulTime is a Real status (use fmi2GetRealStatus)",
            3 => "fmi2Terminated is a Boolean status (use fmi2GetBooleanStatus)",
            _ => "unknown fmi2StatusKind",
        };
        self.discard(call, format_args!("status kind {kind} not available: {why}"))
    }
}
