//! The table on a small model as a user would grow it: declarations, sets, FMU states.

use super::vr_index::VrIndex;
use super::*;
use crate::{element_place, place};

/// A model as a user would grow it: `with_gain` adds one declaration, nothing else.
#[derive(Clone, Debug, PartialEq, Default)]
struct Model {
    torque: [f64; 6],
    mode: i32,
    enabled: bool,
    gain: f64,
    angle: f64,
    ticks: i32,
}

fn table(with_gain: bool) -> Table<Model> {
    let mut t = Table::new();
    t.parameter("mode", 1)
        .start(0)
        .rule(|m: i32| if m >= 0 { Ok(()) } else { Err("must be >= 0".into()) })
        .stored(place!(|m: Model| m.mode));
    t.parameter("enabled", 2).start(false).stored(place!(|m: Model| m.enabled));
    if with_gain {
        t.parameter("gain", 3).start(0.0).min(0.0).stored(place!(|m: Model| m.gain));
    }
    t.input("torque[{i}]", 10).elements(6).start(0.0).stored_per_element(element_place!(|m: Model, i| m.torque[i]));
    t.output("angle", 20).computed(|m: &Model| m.angle);
    t.internal("angle", place!(|m: Model| m.angle));
    t.internal("ticks", place!(|m: Model| m.ticks));
    t
}

fn sample(t: &Table<Model>) -> Model {
    let mut m = Model::default();
    for (vr, x) in (11..=16).zip([1.0, -2.0, 3.5, 1e-300, -0.0, 7.0]) {
        t.set(&mut m, vr, x, Phase::Initialized).unwrap();
    }
    t.set(&mut m, 1, 3, Phase::BeforeInitialization).unwrap();
    t.set(&mut m, 2, true, Phase::BeforeInitialization).unwrap();
    if t.lookup(3).is_some() {
        t.set(&mut m, 3, 0.25, Phase::BeforeInitialization).unwrap();
    }
    m.angle = 0.125;
    m.ticks = 42;
    m
}

fn round_trip(t: &Table<Model>, m: &Model) -> Model {
    let mut bytes = Vec::new();
    t.serialize(m, &mut bytes);
    assert_eq!(bytes.len(), 8 * t.state_len());
    let mut back = Model::default();
    t.deserialize(&bytes, &mut back).unwrap();
    back
}

#[test]
fn a_new_variable_is_serialized_and_restored_with_no_other_edit() {
    let (before, after) = (table(false), table(true));
    assert_eq!(after.state_len(), before.state_len() + 1);
    for t in [&before, &after] {
        let m = sample(t);
        assert_eq!(round_trip(t, &m), m);
    }
    assert_eq!(round_trip(&after, &sample(&after)).gain, 0.25);
}

#[test]
fn a_state_is_checked_like_a_set() {
    let t = table(true);
    let mut bytes = Vec::new();
    t.serialize(&sample(&t), &mut bytes);
    bytes[0..8].copy_from_slice(&(-1.0f64).to_le_bytes()); // mode (Integer, >= 0), the first parameter
    let e = t.deserialize(&bytes, &mut Model::default()).unwrap_err().to_string();
    assert!(e.contains("mode = -1 refused: must be >= 0"), "{e}");
    bytes[0..8].copy_from_slice(&0.5f64.to_le_bytes());
    assert!(t
        .deserialize(&bytes, &mut Model::default())
        .unwrap_err()
        .to_string()
        .contains("mode: 0.5 is not an Integer"));
    // A corrupt state's huge number is shown in scientific notation, not in 301 digits.
    bytes[0..8].copy_from_slice(&(-5.486e300f64).to_le_bytes());
    let e = t.deserialize(&bytes, &mut Model::default()).unwrap_err().to_string();
    assert!(e.contains("mode: -5.486e300 is not an Integer"), "{e}");
    let e = t.deserialize(&bytes[..bytes.len() - 1], &mut Model::default()).unwrap_err().to_string();
    assert!(e.contains("expected"), "{e}");
}

#[test]
fn sets_are_checked_and_computed_values_refused() {
    let t = table(true);
    let mut m = Model::default();
    let e = t.set(&mut m, 3, -1.0, Phase::BeforeInitialization).unwrap_err().to_string();
    assert_eq!(e, "gain = -1 refused: below its minimum 0; nothing was set");
    assert!(t
        .set(&mut m, 11, f64::NAN, Phase::Initialized)
        .unwrap_err()
        .to_string()
        .contains("torque[1] = NaN refused: not finite"));
    assert!(t.set(&mut m, 20, 1.0, Phase::Initialized).unwrap_err().to_string().contains("angle is computed"));
    assert!(t.set(&mut m, 2, 1.0, Phase::Initialized).unwrap_err().to_string().contains("enabled is not a Real"));
    assert_eq!(m, Model::default());
    assert_eq!(t.get::<f64>(&m, 20, Phase::Initialized), Some(0.0));
    assert_eq!(t.get::<i32>(&m, 20, Phase::Initialized), None);
}

#[test]
fn value_references_of_any_size_are_found_and_listed_in_order() {
    let mut t = table(true);
    let before = t.variables().len();
    for vr in [u32::MAX, VrIndex::DENSE, VrIndex::DENSE - 1, 70_000] {
        t.output(&format!("out{vr}"), vr).computed(move |_: &Model| f64::from(vr));
    }
    let m = Model::default();
    for vr in [VrIndex::DENSE - 1, VrIndex::DENSE, 70_000, u32::MAX] {
        assert_eq!(t.get::<f64>(&m, vr, Phase::Initialized), Some(f64::from(vr)));
    }
    for vr in [0, 4, 17, 21, VrIndex::DENSE + 1, u32::MAX - 1] {
        assert!(t.lookup(vr).is_none(), "{vr}");
    }
    let vrs: Vec<u32> = t.variables().iter().map(|v| v.value_reference).collect();
    let mut sorted = vrs.clone();
    sorted.sort();
    assert_eq!(vrs, sorted);
    assert_eq!(vrs.len(), before + 4);
}

#[test]
#[should_panic(expected = "value reference 70000 declared twice (out70000 and again)")]
fn a_large_value_reference_is_declared_once() {
    let mut t = table(true);
    t.output("out70000", 70_000).computed(|_: &Model| 0.0);
    t.output("again", 70_000).computed(|_: &Model| 0.0);
}

#[test]
#[should_panic(expected = "value reference 3 declared twice")]
fn a_value_reference_is_declared_once() {
    let mut t = table(true);
    t.parameter("again", 3).start(0.0).stored(place!(|m: Model| m.gain));
}

#[test]
fn a_rule_is_of_any_type_and_checked_like_the_range() {
    let mut t = table(true);
    t.parameter("armed", 4)
        .start(false)
        .rule(|on: bool| if on { Err("cannot be armed in this test".into()) } else { Ok(()) })
        .stored(place!(|m: Model| m.enabled));
    let mut m = Model::default();
    assert_eq!(t.set(&mut m, 4, false, Phase::BeforeInitialization), Ok(()));
    let e = t.set(&mut m, 4, true, Phase::BeforeInitialization).unwrap_err().to_string();
    assert_eq!(e, "armed = true refused: cannot be armed in this test; nothing was set");
    assert!(!m.enabled);
}

#[test]
#[should_panic(expected = "count: a rule of another type than the binding")]
fn a_rule_of_another_type_than_the_binding_is_refused_at_the_declaration() {
    let mut t = table(true);
    t.parameter("count", 4)
        .start(0)
        .rule(|x: f64| if x > 0.0 { Ok(()) } else { Err("> 0".into()) })
        .stored(place!(|m: Model| m.mode));
}

#[test]
fn internal_elements_are_as_many_as_the_model_says() {
    #[derive(Clone, Default)]
    struct Three {
        q: [f64; 3],
    }
    let mut t = Table::<Three>::new();
    t.internal_elements("q", 3, element_place!(|m: Three, i| m.q[i]));
    assert_eq!(t.state_len(), 3);
    let mut bytes = Vec::new();
    t.serialize(&Three { q: [1.0, 2.0, 3.0] }, &mut bytes);
    let mut back = Three::default();
    t.deserialize(&bytes, &mut back).unwrap();
    assert_eq!(back.q, [1.0, 2.0, 3.0]);
    bytes[16..24].copy_from_slice(&f64::NAN.to_le_bytes());
    let e = t.deserialize(&bytes, &mut Three::default()).unwrap_err().to_string();
    assert_eq!(e, "q[3] = NaN is not finite");
}
