//! The layer's second model: three masses, each on its own spring (and damper), side by side,
//! x_i'' = (F_i - k_i x_i - c v_i) / m with c = 0.5 if damped; co-simulation (semi-implicit
//! Euler in `substeps` substeps) and model exchange (6 continuous states: the positions, then the
//! speeds). Arrays of three (not the robot's six): its positions, speeds, accelerations, forces,
//! stiffnesses and start positions; a Real, an Integer and a Boolean parameter. Nothing in it is
//! a robot's, so what works here is the layer's.

use fmi2_export::model_description::{problems, render};
use fmi2_export::model_exchange::{self as me, continuous_states};
use fmi2_export::table::Table;
use fmi2_export::types::*;
use fmi2_export::variables::Variability;
use fmi2_export::{element_place, place};
use fmi2_export::{EventInfo, FmuModel, ModelError, ModelExchange, ModelExchangeInfo, StepOutcome};

use fmi2Status::*;

use crate::fmi_host::Fmu;

/// The number of masses: the length of every array.
const N: usize = 3;

// Value references: a scalar's own; an array's base, element `i` (1-based, as in its name
// `x[i]`) at base + i.
const MASS: u32 = 1; // tunable Real parameter, > 0 (a rule)
const DAMPED: u32 = 2; // fixed Boolean parameter
const SUBSTEPS: u32 = 3; // fixed Integer parameter, >= 1 (a rule)
const STEPS: u32 = 4; // discrete Integer output
const X: u32 = 100; // x[i]: outputs, the continuous states
const V: u32 = 200; // v[i]: outputs, the derivatives of x[i] (and states)
const A: u32 = 300; // a[i]: outputs, the derivatives of v[i]
const F: u32 = 400; // F[i]: inputs
const K: u32 = 500; // k[i]: fixed parameters, >= 0
const X0: u32 = 600; // x0[i]: fixed parameters, the start positions

/// The value reference of element `i` (its index, from 0) of array `base`.
fn element(base: u32, i: usize) -> u32 {
    base + 1 + i as u32
}

/// The value references of array `base`, element by element.
fn array(base: u32) -> Vec<u32> {
    (0..N).map(|i| element(base, i)).collect()
}

#[derive(Clone, Debug, PartialEq)]
struct Springs {
    t: f64,
    x: [f64; N],
    v: [f64; N],
    f: [f64; N],
    k: [f64; N],
    x0: [f64; N],
    m: f64,
    damped: bool,
    substeps: i32,
    steps: i32,
}

impl Springs {
    fn a(&self, i: usize) -> f64 {
        let c = if self.damped { 0.5 } else { 0.0 };
        (self.f[i] - self.k[i] * self.x[i] - c * self.v[i]) / self.m
    }
}

impl FmuModel for Springs {
    const MODEL_IDENTIFIER: &'static str = "springs";
    const MODEL_NAME: &'static str = "Three masses on springs";
    const DESCRIPTION: &'static str = "test model of the FMI layer";
    const VERSION: &'static str = "0.1.0";
    const STATE_FORMAT_VERSION: u32 = 1;
    const MODEL_EXCHANGE: Option<ModelExchangeInfo> =
        Some(ModelExchangeInfo { event_indicators: 0, completed_integrator_step_not_needed: true });

    fn table() -> Table<Self> {
        let mut t = Table::new();
        t.parameter("m", MASS)
            .variability(Variability::Tunable)
            .description("mass of each")
            .start(1.0)
            .rule(|m: f64| if m > 0.0 { Ok(()) } else { Err("must be > 0".into()) })
            .stored(place!(|s: Self| s.m));
        t.parameter("damped", DAMPED)
            .description("c = 0.5 when true, else 0")
            .start(false)
            .stored(place!(|s: Self| s.damped));
        t.parameter("substeps", SUBSTEPS)
            .description("Euler substeps per communication step")
            .start(4)
            .rule(|n: i32| if n >= 1 { Ok(()) } else { Err("must be >= 1".into()) })
            .stored(place!(|s: Self| s.substeps));
        t.parameter("k[{i}]", K)
            .elements(N)
            .min(0.0)
            .description_per_element(|i| format!("stiffness of spring {}", i + 1))
            .start_per_element(|i| 10.0 * (i + 1) as f64)
            .stored_per_element(element_place!(|s: Self, i| s.k[i]));
        t.parameter("x0[{i}]", X0)
            .elements(N)
            .description("x[{i}] at the start")
            .start(0.1)
            .stored_per_element(element_place!(|s: Self, i| s.x0[i]));
        t.input("F[{i}]", F)
            .elements(N)
            .description("force on mass {i}")
            .start(0.0)
            .stored_per_element(element_place!(|s: Self, i| s.f[i]));
        t.output("x[{i}]", X)
            .elements(N)
            .description("position of mass {i}")
            .initial_depends_on_per_element(|i| vec![element(X0, i)])
            .depends_on_states_per_element(|i| vec![element(X, i)])
            .computed_per_element(|s: &Self, i| s.x[i]);
        t.output("v[{i}]", V)
            .elements(N)
            .description("speed of mass {i}")
            .derivative_of(X)
            .initial_depends_on_per_element(|_| Vec::new())
            .depends_on_states_per_element(|i| vec![element(V, i)])
            .computed_per_element(|s: &Self, i| s.v[i]);
        t.output("a[{i}]", A)
            .elements(N)
            .description("acceleration of mass {i}")
            .derivative_of(V)
            .depends_on_per_element(|i| vec![element(F, i)])
            .depends_on_states_per_element(|i| vec![element(X, i), element(V, i)])
            .computed_per_element(|s: &Self, i| s.a(i));
        t.output("steps", STEPS)
            .variability(Variability::Discrete)
            .description("communication steps done")
            .computed(|s: &Self| s.steps);
        t.internal("t", place!(|s: Self| s.t));
        t.internal_elements("x", N, element_place!(|s: Self, i| s.x[i]));
        t.internal_elements("v", N, element_place!(|s: Self, i| s.v[i]));
        t.internal("steps", place!(|s: Self| s.steps));
        t
    }

    fn default_experiment() -> (f64, f64, f64) {
        (0.0, 10.0, 0.01)
    }

    fn new() -> Self {
        Springs {
            t: 0.0,
            x: [0.1; N],
            v: [0.0; N],
            f: [0.0; N],
            k: [10.0, 20.0, 30.0],
            x0: [0.1; N],
            m: 1.0,
            damped: false,
            substeps: 4,
            steps: 0,
        }
    }

    fn set_start_time(&mut self, start_time: f64) {
        self.t = start_time;
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.x = self.x0;
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64) -> StepOutcome {
        let h = step / f64::from(self.substeps);
        for _ in 0..self.substeps {
            for i in 0..N {
                self.v[i] += h * self.a(i);
                self.x[i] += h * self.v[i];
            }
        }
        self.t = time + step;
        self.steps += 1;
        StepOutcome::Completed
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn restored(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
}

impl ModelExchange for Springs {
    fn set_time(&mut self, time: f64) {
        self.t = time;
    }

    fn continuous_states(&self, x: &mut [f64]) {
        x[..N].copy_from_slice(&self.x);
        x[N..].copy_from_slice(&self.v);
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        self.x.copy_from_slice(&x[..N]);
        self.v.copy_from_slice(&x[N..]);
    }

    fn derivatives(&self, dx: &mut [f64]) -> Result<(), ModelError> {
        dx[..N].copy_from_slice(&self.v);
        for i in 0..N {
            dx[N + i] = self.a(i);
        }
        Ok(())
    }

    fn event_indicators(&self, _z: &mut [f64]) {}

    fn new_discrete_states(&mut self) -> EventInfo {
        EventInfo::default()
    }
}

type S = Springs;

#[test]
fn an_array_is_its_count_of_variables_named_and_numbered_by_element() {
    let variables = S::variables();
    let by_vr = |vr: u32| variables.iter().find(|v| v.value_reference == vr).unwrap_or_else(|| panic!("no {vr}"));
    assert_eq!(variables.len(), 4 + 6 * N);
    for (base, name) in [(X, "x"), (V, "v"), (A, "a"), (F, "F"), (K, "k"), (X0, "x0")] {
        for i in 1..=N as u32 {
            assert_eq!(by_vr(base + i).name, format!("{name}[{i}]"));
        }
        assert!(variables.iter().all(|v| v.value_reference != base && v.value_reference != base + N as u32 + 1));
    }
    let k2 = by_vr(K + 2);
    assert_eq!(k2.description, "stiffness of spring 2");
    assert_eq!(k2.start, Some(fmi2_export::variables::Start::Real(20.0)));
    assert_eq!(by_vr(X0 + 3).description, "x[3] at the start");
    let a2 = by_vr(A + 2);
    assert_eq!((a2.input_dependencies.clone(), a2.state_dependencies.clone()), (vec![F + 2], vec![X + 2, V + 2]));
    assert_eq!((a2.derivative_of, by_vr(V + 3).derivative_of), (Some(V + 2), Some(X + 3)));
    assert_eq!(by_vr(X + 1).initial_dependencies, Some(vec![X0 + 1]));

    let layout = continuous_states(&variables);
    let states: Vec<u32> = layout.iter().map(|s| s.state).collect();
    let derivatives: Vec<u32> = layout.iter().map(|s| s.derivative).collect();
    assert_eq!(states, [array(X), array(V)].concat());
    assert_eq!(derivatives, [array(V), array(A)].concat());

    assert_eq!(problems::<S>(), Vec::<String>::new());
    let xml = render::<S>();
    assert!(xml.contains("<ModelExchange modelIdentifier=\"springs\""), "{xml}");
    for i in 1..=N {
        assert!(xml.contains(&format!("name=\"k[{i}]\"")), "k[{i}] in {xml}");
    }
}

#[test]
fn co_simulation_of_the_arrays_matches_the_model_stepped_directly() {
    let fmu = Fmu::<S>::new("springs");
    assert_eq!(fmu.set_real(&array(K), &[5.0, 50.0, 500.0]), fmi2OK);
    assert_eq!(fmu.set_real(&array(X0), &[0.3, -0.2, 0.1]), fmi2OK);
    assert_eq!(fmu.set_integer(&[SUBSTEPS], &[7]), fmi2OK);
    assert_eq!(fmu.set_boolean(&[DAMPED], &[fmi2True]), fmi2OK);
    fmu.init();
    assert_eq!(fmu.set_real(&array(F), &[1.0, 0.0, -2.0]), fmi2OK);

    let mut m = S::new();
    m.k = [5.0, 50.0, 500.0];
    m.x0 = [0.3, -0.2, 0.1];
    m.substeps = 7;
    m.damped = true;
    m.exit_initialization().unwrap();
    m.f = [1.0, 0.0, -2.0];
    let outputs = [array(X), array(V), array(A)].concat();
    for n in 0..50 {
        assert_eq!(fmu.advance(0.01), fmi2OK);
        assert_eq!(m.do_step(f64::from(n) * 0.01, 0.01), StepOutcome::Completed);
        let expected: Vec<u64> = [m.x, m.v, [m.a(0), m.a(1), m.a(2)]].concat().iter().map(|x| x.to_bits()).collect();
        let (status, got) = fmu.get_real(&outputs);
        assert_eq!(status, fmi2OK);
        assert_eq!(got.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), expected, "step {n}");
    }
    assert_eq!(fmu.get_integer(&[STEPS]), (fmi2OK, vec![50]));
    assert!(m.x.iter().zip([0.3, -0.2, 0.1]).all(|(x, x0)| x != &x0), "the masses moved");
}

#[test]
fn model_exchange_of_the_arrays_through_the_c_api() {
    let fmu = Fmu::<S>::new_model_exchange("springs");
    assert_eq!(fmu.set_real(&array(X0), &[0.3, -0.2, 0.1]), fmi2OK);
    fmu.init();
    assert_eq!(fmu.set_real(&array(F), &[1.0, 2.0, 3.0]), fmi2OK);
    assert_eq!(unsafe { me::enter_continuous_time_mode::<S>(fmu.c) }, fmi2OK);
    let nx = continuous_states(&S::variables()).len();
    assert_eq!(nx, 2 * N);
    let mut x = vec![0.0; nx];
    assert_eq!(unsafe { me::get_continuous_states::<S>(fmu.c, x.as_mut_ptr(), nx) }, fmi2OK);
    assert_eq!(x, [0.3, -0.2, 0.1, 0.0, 0.0, 0.0]);
    let mut nominals = vec![0.0; nx];
    assert_eq!(unsafe { me::get_nominals_of_continuous_states::<S>(fmu.c, nominals.as_mut_ptr(), nx) }, fmi2OK);
    assert_eq!(nominals, vec![1.0; nx]);

    let x = [0.5, 0.25, -1.0, 2.0, -3.0, 4.0];
    assert_eq!(unsafe { me::set_continuous_states::<S>(fmu.c, x.as_ptr(), nx) }, fmi2OK);
    let mut dx = vec![0.0; nx];
    assert_eq!(unsafe { me::get_derivatives::<S>(fmu.c, dx.as_mut_ptr(), nx) }, fmi2OK);
    let k = [10.0, 20.0, 30.0];
    let a: Vec<f64> = (0..N).map(|i| (f64::from(i as u32 + 1) - k[i] * x[i]) / 1.0).collect();
    assert_eq!(dx, [&x[N..], &a[..]].concat());
    let (status, outputs) = fmu.get_real(&array(A));
    assert_eq!((status, outputs), (fmi2OK, a));

    // One state too many is refused with the count it has.
    let mut wrong = vec![0.0; nx + 1];
    assert_eq!(unsafe { me::get_derivatives::<S>(fmu.c, wrong.as_mut_ptr(), nx + 1) }, fmi2Error);
    assert!(fmu.last().contains("nx = 7, but this FMU has 6"), "{}", fmu.last());
}

#[test]
fn a_state_saves_every_element_and_sets_are_checked_by_type() {
    // The stored variables (m, damped, substeps, k[3], x0[3], F[3]) and the internal fields
    // (t, x[3], v[3], steps): internal_elements declares as many as the model's arrays have.
    assert_eq!(S::table().state_len(), 3 + 3 * N + 1 + 2 * N + 1);
    let fmu = Fmu::<S>::new("springs");
    fmu.refused(fmu.set_real(&[K + 2], &[-1.0]), &["k[2] = -1 refused: below its minimum 0; nothing was set"]);
    fmu.reset();
    fmu.refused(fmu.set_integer(&[SUBSTEPS], &[0]), &["substeps = 0 refused: must be >= 1"]);
    fmu.reset();
    fmu.refused(fmu.set_real(&[MASS], &[0.0]), &["m = 0 refused: must be > 0"]);
    fmu.reset();
    fmu.init();
    assert_eq!(fmu.set_real(&array(F), &[3.0, -1.0, 0.5]), fmi2OK);
    assert_eq!(fmu.advance(0.1), fmi2OK);
    let saved = fmu.serialized_state();
    let outputs = [array(X), array(V)].concat();
    let before = fmu.get_real(&outputs);
    assert_eq!(fmu.advance(0.1), fmi2OK);
    assert_ne!(fmu.get_real(&outputs), before);
    fmu.restore_serialized(&saved);
    assert_eq!(fmu.get_real(&outputs), before);
    assert_eq!(fmu.get_integer(&[STEPS]), (fmi2OK, vec![1]));
    assert_eq!(fmu.advance(0.1), fmi2OK);
}
