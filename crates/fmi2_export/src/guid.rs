//! The FMU's GUID: a deterministic hash of everything the modelDescription
//! says about the interface, so that a binary and a modelDescription.xml
//! that do not belong together are refused by `fmi2Instantiate`.
//!
//! [`guid`] is the single source: `fmi2Instantiate` compares against it and the
//! modelDescription generator writes it. The hash is 128-bit FNV-1a over a
//! length-prefixed, tagged encoding of the model identifier, the model's
//! version (`FmuModel::VERSION`) and every field of every variable (the encoding is independent of
//! `Debug` output and of enum discriminant layout). The tag of the FMU-state snapshots
//! ([`snapshot_tag`]) is derived from it too.

use super::model::{FmuModel, ModelExchangeInfo};
use crate::variables::{Causality, Initial, Start, Unit, VarType, Variability, Variable};

const FNV_OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
const FNV_PRIME: u128 = 0x0000000001000000000000000000013B;

/// 128-bit FNV-1a.
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    bytes.iter().fold(FNV_OFFSET, |h, &b| (h ^ b as u128).wrapping_mul(FNV_PRIME))
}

/// The GUID of model `M`, formatted `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid<M: FmuModel>() -> String {
    guid_of_interfaces(M::MODEL_IDENTIFIER, M::VERSION, &M::variables(), M::MODEL_EXCHANGE)
}

/// The GUID from its parts, of a co-simulation-only FMU.
pub fn guid_from_parts(model_identifier: &str, version: &str, variables: &[Variable]) -> String {
    guid_of_interfaces(model_identifier, version, variables, None)
}

/// The GUID from its parts (what [`guid`] hashes): with `model_exchange`, the FMU declares
/// `<ModelExchange>` too (hashed only then, so that a co-simulation-only GUID stays as it was).
pub fn guid_of_interfaces(
    model_identifier: &str,
    version: &str,
    variables: &[Variable],
    model_exchange: Option<ModelExchangeInfo>,
) -> String {
    let mut enc = Encoder(Vec::with_capacity(256 * variables.len().max(1)));
    enc.str(model_identifier);
    enc.str(version);
    enc.u64(variables.len() as u64);
    for v in variables {
        enc.variable(v);
    }
    if let Some(me) = model_exchange {
        enc.u8(b'X');
        enc.u64(me.event_indicators as u64);
        // Hashed only when set, so that the GUIDs of FMUs that do not set it stay as they were.
        if me.completed_integrator_step_not_needed {
            enc.u8(b'C');
        }
    }
    format_guid(fnv1a_128(&enc.0))
}

fn format_guid(h: u128) -> String {
    let hex = format!("{h:032x}");
    format!("{{{}-{}-{}-{}-{}}}", &hex[0..8], &hex[8..12], &hex[12..16], &hex[16..20], &hex[20..32])
}

struct Encoder(Vec<u8>);

impl Encoder {
    fn u8(&mut self, b: u8) {
        self.0.push(b);
    }
    fn u64(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    fn f64(&mut self, x: f64) {
        self.u64(x.to_bits());
    }
    fn str(&mut self, s: &str) {
        self.u64(s.len() as u64);
        self.0.extend_from_slice(s.as_bytes());
    }
    fn opt_f64(&mut self, x: Option<f64>) {
        match x {
            None => self.u8(0),
            Some(x) => {
                self.u8(1);
                self.f64(x);
            }
        }
    }

    fn variable(&mut self, v: &Variable) {
        self.str(&v.name);
        self.u64(v.value_reference as u64);
        self.u8(match v.var_type {
            VarType::Real => 1,
            VarType::Integer => 2,
            VarType::Boolean => 3,
            VarType::String => 4,
        });
        self.u8(match v.causality {
            Causality::Parameter => 1,
            Causality::CalculatedParameter => 2,
            Causality::Input => 3,
            Causality::Output => 4,
            Causality::Local => 5,
            Causality::Independent => 6,
        });
        self.u8(match v.variability {
            Variability::Constant => 1,
            Variability::Fixed => 2,
            Variability::Tunable => 3,
            Variability::Discrete => 4,
            Variability::Continuous => 5,
        });
        self.u8(match v.initial {
            None => 0,
            Some(Initial::Exact) => 1,
            Some(Initial::Approx) => 2,
            Some(Initial::Calculated) => 3,
        });
        match &v.unit {
            None => self.u8(0),
            Some(u) => {
                self.u8(1);
                self.unit(u);
            }
        }
        self.str(&v.description);
        match &v.start {
            None => self.u8(0),
            Some(Start::Real(x)) => {
                self.u8(1);
                self.f64(*x);
            }
            Some(Start::Integer(i)) => {
                self.u8(2);
                self.u64(*i as i64 as u64);
            }
            Some(Start::Boolean(b)) => {
                self.u8(3);
                self.u8(*b as u8);
            }
            Some(Start::String(text)) => {
                self.u8(4);
                self.str(text);
            }
        }
        self.u64(v.input_dependencies.len() as u64);
        for &d in &v.input_dependencies {
            self.u64(d as u64);
        }
        // Hashed only when present, under a tag of its own, so that the GUIDs of tables
        // without InitialUnknowns dependencies stay what they were.
        if let Some(deps) = &v.initial_dependencies {
            self.u8(0xd1);
            self.u64(deps.len() as u64);
            for &d in deps {
                self.u64(d as u64);
            }
        }
        self.opt_f64(v.min);
        self.opt_f64(v.max);
        // The model-exchange attributes only where a variable has one, so that the GUID
        // of a co-simulation-only model is the one it had before they existed.
        if !v.state_dependencies.is_empty() || v.derivative_of.is_some() || v.nominal.is_some() {
            self.u8(b'M');
            self.u64(v.state_dependencies.len() as u64);
            for &d in &v.state_dependencies {
                self.u64(d as u64);
            }
            self.u64(v.derivative_of.map_or(u64::MAX, u64::from));
            self.opt_f64(v.nominal);
        }
    }

    fn unit(&mut self, u: &Unit) {
        self.str(u.name);
        for e in [u.base.kg, u.base.m, u.base.s, u.base.a, u.base.rad] {
            self.u64(e as i64 as u64);
        }
        match &u.display {
            None => self.u8(0),
            Some(d) => {
                self.u8(1);
                self.str(d.name);
                self.f64(d.factor);
                self.f64(d.offset);
            }
        }
    }
}

/// The tag of the FMU-state snapshots of the FMU with this GUID (the first field of a
/// [`Snapshot`](crate::Snapshot), by which a state of another FMU is refused).
pub fn snapshot_tag(guid: &str) -> u128 {
    fnv1a_128(guid.as_bytes()) ^ 0x5354_4154_4500_0000_0000_0000_0000_0000
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv_known_values() {
        // Published FNV-1a 128-bit test vectors.
        assert_eq!(fnv1a_128(b""), 0x6c62272e07bb014262b821756295c58d);
        assert_eq!(fnv1a_128(b"a"), 0xd228cb696f1a8caf78912b704e4a8964);
    }

    #[test]
    fn format_is_8_4_4_4_12() {
        let g = format_guid(0x0123456789abcdef0011223344556677);
        assert_eq!(g, "{01234567-89ab-cdef-0011-223344556677}");
    }
}
