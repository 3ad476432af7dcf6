//! Misuse of the real robot FMU ([`RobotFmu`]) through its C API:
//! - the conformance matrices of `tests/support/conformance/` (every function in every
//!   state, with status, message and the state afterwards), co-simulation and model
//!   exchange (`conformance/model_exchange.rs`: 44 functions in 8 columns, and the 10
//!   model-exchange functions refused on a co-simulation instance);
//! - serialized FMU states of another FMU version or truncated, refused with
//!   a clear message through the exported `fmi2*` symbols, the instance still
//!   usable after restoring a good state.
//!
//! Concurrency (8 instances on 4 threads), serialized states across instances
//! and the zero-allocation step loop are in `tests/fmi/robot_fmu_api.rs` and
//! `tests/no_alloc_step.rs`; a serialized state restored in a new process is in
//! `tests/python/test_cosimulation.py`.
#![cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]

use crate::conformance;
use crate::fmi_host;

use std::ffi::c_char;
use std::ptr::null_mut;

use conformance::Subject;
use fanuc_am100ib::robot_fmu::RobotFmu;
use fmi2_export::state_machine::State;
use fmi2_export::types::fmi2Status::*;
use fmi2_export::FmuModel;
use fmi_host::{vr_of, Fmu};

// The Subject adapter of RobotFmu is in tests/support/conformance/subjects.rs.

#[test]
fn the_subject_value_references_are_the_named_variables() {
    let name = |vr: u32| RobotFmu::variables().into_iter().find(|v| v.value_reference == vr).unwrap().name;
    assert_eq!(name(RobotFmu::real_input()), "drive[2].friction");
    assert_eq!(name(RobotFmu::real()), "joint[1].angle");
    assert_eq!(name(RobotFmu::boolean().unwrap()), "hardStops.enabled");
}

#[test]
fn every_function_in_every_state_for_the_robot() {
    assert_eq!(conformance::walk::<RobotFmu>(), conformance::Walked { checked: 34 * 8, unreachable: 0 });
}

#[test]
fn every_function_in_every_model_exchange_state_for_the_robot() {
    let walked = conformance::model_exchange::walk::<RobotFmu>();
    assert_eq!(walked, conformance::Walked { checked: 44 * 8, unreachable: 0 });
}

#[test]
fn the_model_exchange_functions_are_refused_on_a_co_simulation_instance() {
    let walked = conformance::model_exchange::walk_refusals_on_co_simulation::<RobotFmu>();
    assert_eq!(walked, conformance::Walked { checked: 10 * 8, unreachable: 0 });
}

/// Deserialize `bytes` through the exported symbol; the status and the last message.
fn exported_deserialize(f: &Fmu<RobotFmu>, bytes: &[u8]) -> (fmi2_export::types::fmi2Status, String) {
    let mut s = null_mut();
    let st = unsafe { crate::fmi2DeSerializeFMUstate(f.c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s) };
    if !s.is_null() {
        unsafe { crate::fmi2FreeFMUstate(f.c, &mut s) };
    }
    (st, f.last())
}

#[test]
fn serialized_states_of_another_version_or_truncated_are_refused_through_the_exported_api() {
    let a = conformance::in_state::<RobotFmu>(State::StepComplete);
    let good = a.serialized_state();
    let n = good.len();
    let version = env!("CARGO_PKG_VERSION");
    // The crate version string starts at byte 16 (after magic, layer version, u32 length).
    assert_eq!(&good[16..16 + version.len()], version.as_bytes());
    let mut other_version = good.clone();
    other_version[16] = if other_version[16] == b'9' { b'8' } else { b'9' };
    let theirs = String::from_utf8(other_version[16..16 + version.len()].to_vec()).unwrap();
    let angles = [1, 2, 3].map(|i| vr_of::<RobotFmu>(&format!("joint[{i}].angle")));

    let cases: Vec<(&str, Vec<u8>, String)> = vec![
        ("another FMU version", other_version, format!("state is from FMU version {theirs}")),
        ("truncated by one byte", good[..n - 1].to_vec(), format!("truncated: {} bytes of {n}", n - 1)),
        ("truncated to half", good[..n / 2].to_vec(), format!("truncated: {} bytes of {n}", n / 2)),
        ("header only", good[..20].to_vec(), "truncated: 20 bytes of at least".into()),
        ("empty", Vec::new(), "truncated: 0 bytes of at least 8".into()),
    ];
    let expected = {
        let b = conformance::in_state::<RobotFmu>(State::Instantiated);
        b.init();
        b.advance(0.01);
        (0..20).map(|_| (b.advance(0.01), b.get_real(&angles).1)).collect::<Vec<_>>()
    };
    for (what, bytes, needle) in cases {
        let b = Fmu::<RobotFmu>::new("restored");
        let (st, msg) = exported_deserialize(&b, &bytes);
        assert_eq!(st, fmi2Error, "{what}");
        assert!(
            msg.starts_with("fmi2DeSerializeFMUstate: ") && msg.contains(&needle),
            "{what}: {msg:?} lacks {needle:?}"
        );
        assert_eq!(b.state(), State::Error, "{what}");
        // Still usable: the good state restores (allowed in Error) and continues
        // exactly like the instance it came from.
        let mut s = null_mut();
        let st = unsafe { crate::fmi2DeSerializeFMUstate(b.c, good.as_ptr() as *const c_char, n, &mut s) };
        assert_eq!(st, fmi2OK, "{}", b.last());
        assert_eq!(unsafe { crate::fmi2SetFMUstate(b.c, s) }, fmi2OK);
        assert_eq!(unsafe { crate::fmi2FreeFMUstate(b.c, &mut s) }, fmi2OK);
        assert_eq!(b.state(), State::StepComplete);
        let got: Vec<_> = (0..20).map(|_| (b.advance(0.01), b.get_real(&angles).1)).collect();
        assert_eq!(got.len(), expected.len());
        for (g, e) in got.iter().zip(&expected) {
            assert_eq!(g.0, e.0);
            assert_eq!(
                g.1.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                e.1.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
            );
        }
    }
}

#[test]
fn a_huge_communication_step_is_discarded_at_once_not_a_hang() {
    for h in [1e300, f64::MAX, 1e9] {
        let f = conformance::in_state::<RobotFmu>(State::StepComplete);
        let t0 = f.time();
        let mut saved = f.snapshot();
        let started = std::time::Instant::now();
        assert_eq!(f.advance(h), fmi2Discard, "h = {h}");
        assert!(started.elapsed().as_secs_f64() < 1.0, "h = {h}");
        assert!(
            f.last().contains("more than 10000000") && f.last().contains("use a shorter communication step"),
            "{}",
            f.last()
        );
        assert_eq!(f.state(), State::StepFailed);
        assert_eq!(f.time(), t0);
        let mut last = f64::NAN;
        assert_eq!(
            unsafe { crate::fmi2GetRealStatus(f.c, fmi2_export::types::fmi2LastSuccessfulTime, &mut last) },
            fmi2OK
        );
        assert_eq!(last, t0);
        assert_eq!(unsafe { crate::fmi2SetFMUstate(f.c, saved) }, fmi2OK);
        assert_eq!(f.advance(0.01), fmi2OK, "{}", f.last());
        f.free_state(&mut saved);
    }
}
