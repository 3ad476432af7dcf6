//! The FMI 2.0 co-simulation state machine (FMI 2.0.x, section 4.2.4): the
//! states of an instance and which function may be called in which state.
//!
//! The table follows the standard's "allowed function calls" table for
//! co-simulation (the same table the Modelica Reference-FMUs encode as masks).
//! `StepInProgress` and `StepCanceled` are not modelled: `fmi2DoStep` is
//! synchronous (`canRunAsynchronuously="false"`), never returns `fmi2Pending`,
//! so neither state can be reached.
//!
//! Error handling per the standard: a function that returns `fmi2Error` puts
//! the instance into [`State::Error`], where only getters, the FMU-state
//! functions (to restore an earlier state), `fmi2SetDebugLogging`,
//! `fmi2Reset` and `fmi2FreeInstance` are allowed. `fmi2Fatal` (only after an
//! internal panic) leaves `fmi2FreeInstance` as the only call.

use std::fmt;

/// State of one instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    /// `fmi2DoStep` returned `fmi2Discard`.
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl State {
    const fn bit(self) -> u16 {
        1 << (self as u16)
    }

    /// Stable code for the serialized FMU state.
    pub const fn code(self) -> u8 {
        self as u8
    }

    pub fn from_code(code: u8) -> Option<State> {
        use State::*;
        [Instantiated, InitializationMode, StepComplete, StepFailed, Terminated, Error, Fatal]
            .into_iter()
            .find(|s| s.code() == code)
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

/// The FMI functions that take an instance, for state checks and messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Call {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

const INSTANTIATED: u16 = State::Instantiated.bit();
const INIT: u16 = State::InitializationMode.bit();
const STEP_COMPLETE: u16 = State::StepComplete.bit();
const STEP_FAILED: u16 = State::StepFailed.bit();
const TERMINATED: u16 = State::Terminated.bit();
const ERROR: u16 = State::Error.bit();
const FATAL: u16 = State::Fatal.bit();

/// Every state in which the instance is usable at all.
const ALIVE: u16 = INSTANTIATED | INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
/// Where variables can be read (not before initialization mode).
const READABLE: u16 = INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
/// `fmi2GetStatus` and friends.
const STATUS: u16 = STEP_COMPLETE | STEP_FAILED | TERMINATED;

impl Call {
    /// The C name, e.g. `"fmi2DoStep"`.
    pub fn name(self) -> &'static str {
        use Call::*;
        match self {
            SetDebugLogging => "fmi2SetDebugLogging",
            FreeInstance => "fmi2FreeInstance",
            SetupExperiment => "fmi2SetupExperiment",
            EnterInitializationMode => "fmi2EnterInitializationMode",
            ExitInitializationMode => "fmi2ExitInitializationMode",
            Terminate => "fmi2Terminate",
            Reset => "fmi2Reset",
            GetReal => "fmi2GetReal",
            GetInteger => "fmi2GetInteger",
            GetBoolean => "fmi2GetBoolean",
            GetString => "fmi2GetString",
            SetReal => "fmi2SetReal",
            SetInteger => "fmi2SetInteger",
            SetBoolean => "fmi2SetBoolean",
            SetString => "fmi2SetString",
            GetFMUstate => "fmi2GetFMUstate",
            SetFMUstate => "fmi2SetFMUstate",
            FreeFMUstate => "fmi2FreeFMUstate",
            SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            SerializeFMUstate => "fmi2SerializeFMUstate",
            DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            DoStep => "fmi2DoStep",
            CancelStep => "fmi2CancelStep",
            GetStatus => "fmi2GetStatus",
            GetRealStatus => "fmi2GetRealStatus",
            GetIntegerStatus => "fmi2GetIntegerStatus",
            GetBooleanStatus => "fmi2GetBooleanStatus",
            GetStringStatus => "fmi2GetStringStatus",
        }
    }

    fn allowed_mask(self) -> u16 {
        use Call::*;
        match self {
            SetDebugLogging => ALIVE,
            // Freeing must always be possible, even after fmi2Fatal.
            FreeInstance => ALIVE | FATAL,
            SetupExperiment | EnterInitializationMode => INSTANTIATED,
            ExitInitializationMode => INIT,
            Terminate => STEP_COMPLETE | STEP_FAILED,
            Reset => ALIVE,
            GetReal | GetInteger | GetBoolean | GetString => READABLE,
            SetReal | SetInteger | SetBoolean | SetString => INSTANTIATED | INIT | STEP_COMPLETE,
            GetFMUstate
            | SetFMUstate
            | FreeFMUstate
            | SerializedFMUstateSize
            | SerializeFMUstate
            | DeSerializeFMUstate => ALIVE,
            GetDirectionalDerivative => READABLE,
            SetRealInputDerivatives => INSTANTIATED | INIT | STEP_COMPLETE,
            GetRealOutputDerivatives => STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR,
            DoStep => STEP_COMPLETE,
            // Only in StepInProgress, which a synchronous FMU never reaches.
            CancelStep => 0,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => STATUS,
        }
    }

    /// True when the standard allows this call in `state`.
    pub fn allowed_in(self, state: State) -> bool {
        self.allowed_mask() & state.bit() != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_codes_round_trip() {
        for code in 0..=6u8 {
            assert_eq!(State::from_code(code).unwrap().code(), code);
        }
        assert_eq!(State::from_code(7), None);
    }

    #[test]
    fn a_few_table_entries() {
        assert!(Call::DoStep.allowed_in(State::StepComplete));
        assert!(!Call::DoStep.allowed_in(State::Instantiated));
        assert!(!Call::GetReal.allowed_in(State::Instantiated));
        assert!(Call::GetReal.allowed_in(State::Error));
        assert!(!Call::SetReal.allowed_in(State::StepFailed));
        assert!(Call::SetFMUstate.allowed_in(State::Instantiated));
        assert!(Call::FreeInstance.allowed_in(State::Fatal));
        assert!(!Call::Reset.allowed_in(State::Fatal));
    }
}
