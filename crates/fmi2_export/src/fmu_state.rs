//! FMU states (`fmi2GetFMUstate` ... `fmi2DeSerializeFMUstate`).
//!
//! A [`Snapshot`] is a clone of the model plus the FMI-layer fields
//! ([`LayerState`]: state-machine state, start/stop time, last successful
//! time), boxed behind `fmi2FMUstate`. Its first field is a tag derived from
//! the GUID, so a state of another FMU (or garbage) is refused rather than
//! misread.
//!
//! Serialized layout (little-endian, pointer-free, readable by another process):
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `b"RSFMI2ST"` |
//! | 4 | [`LAYER_FORMAT_VERSION`] |
//! | 4+n | the model's version, `M::VERSION` (u32 length + UTF-8) |
//! | 4+n | GUID (u32 length + UTF-8) |
//! | 4 | `M::STATE_FORMAT_VERSION` |
//! | 8 | payload length |
//! | 1+8+1+8+1+8 | layer: state code, start time, stop-time flag, stop time, experiment-set flag, last successful time |
//! | rest | the model: its table's stored values and internal fields ([`Table::serialize`]) |

use super::layer_state::LayerState;
use super::model::{FmuModel, ModelError};
use super::state_machine::State;
use super::table::{RestoreError, Table};

/// Bumped whenever the layout above changes.
pub const LAYER_FORMAT_VERSION: u32 = 1;
const MAGIC: &[u8; 8] = b"RSFMI2ST";
const LAYER_BYTES: usize = 1 + 8 + 1 + 8 + 1 + 8;

/// What `fmi2FMUstate` points to.
#[repr(C)]
#[derive(Clone)]
pub struct Snapshot<M: FmuModel> {
    /// Must stay the first field (checked through a pointer of unknown type).
    tag: u128,
    pub model: M,
    pub layer: LayerState,
}

impl<M: FmuModel> Snapshot<M> {
    pub fn new(tag: u128, model: M, layer: LayerState) -> Self {
        Snapshot { tag, model, layer }
    }

    /// Borrow the snapshot behind `ptr` if it carries `tag`.
    ///
    /// # Safety
    /// `ptr` must be NULL or point to a live allocation of at least 16 bytes
    /// (any snapshot of an FMU of this layer qualifies).
    pub unsafe fn from_ptr<'a>(ptr: *mut std::ffi::c_void, tag: u128) -> Result<&'a mut Self, &'static str> {
        if ptr.is_null() {
            return Err("FMU state is NULL");
        }
        let found = std::ptr::read_unaligned(ptr as *const u128);
        if found != tag {
            return Err("FMU state was not created by this FMU (or was already freed)");
        }
        Ok(&mut *(ptr as *mut Self))
    }

    /// Forget the tag before freeing, so that a dangling pointer passed again
    /// is likelier to be refused than misread.
    pub fn invalidate(&mut self) {
        self.tag = 0;
    }

    /// The serialized form (see the module docs).
    pub fn serialize(&self, table: &Table<M>, guid: &str) -> Vec<u8> {
        let mut model = Vec::with_capacity(8 * table.state_len());
        table.serialize(&self.model, &mut model);
        let mut out = Vec::with_capacity(64 + guid.len() + LAYER_BYTES + model.len());
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&LAYER_FORMAT_VERSION.to_le_bytes());
        put_str(&mut out, M::VERSION);
        put_str(&mut out, guid);
        out.extend_from_slice(&M::STATE_FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&((LAYER_BYTES + model.len()) as u64).to_le_bytes());
        let l = &self.layer;
        out.push(l.state.code());
        out.extend_from_slice(&l.start_time.to_le_bytes());
        out.push(l.stop_time.is_some() as u8);
        out.extend_from_slice(&l.stop_time.unwrap_or(0.0).to_le_bytes());
        out.push(l.experiment_set as u8);
        out.extend_from_slice(&l.last_successful_time.to_le_bytes());
        out.extend_from_slice(&model);
        out
    }

    /// Parse [`Snapshot::serialize`] output, refusing anything that is not a
    /// complete state of exactly this FMU (the message says why).
    pub fn deserialize(bytes: &[u8], table: &Table<M>, tag: u128, guid: &str) -> Result<Self, StateError> {
        let mut r = Reader { bytes, pos: 0 };
        if r.take(8)? != MAGIC {
            return Err(StateError::BadMagic);
        }
        let layer_version = r.u32()?;
        if layer_version != LAYER_FORMAT_VERSION {
            return Err(StateError::LayerFormat { found: layer_version, reads: LAYER_FORMAT_VERSION });
        }
        let version = r.str()?;
        let their_guid = r.str()?;
        let ours = M::VERSION;
        if version != ours || their_guid != guid {
            return Err(StateError::OtherFmu {
                version: version.to_string(),
                guid: their_guid.to_string(),
                our_version: ours.to_string(),
                our_guid: guid.to_string(),
            });
        }
        let model_version = r.u32()?;
        if model_version != M::STATE_FORMAT_VERSION {
            return Err(StateError::ModelFormat { found: model_version, reads: M::STATE_FORMAT_VERSION });
        }
        let payload_len = r.u64()?;
        let total = (r.pos as u64).saturating_add(payload_len);
        if (bytes.len() as u64) < total {
            return Err(StateError::Truncated { len: bytes.len(), total });
        }
        if bytes.len() as u64 > total {
            return Err(StateError::TooLong { len: bytes.len(), total });
        }
        if payload_len < LAYER_BYTES as u64 {
            return Err(StateError::ShortPayload(payload_len));
        }
        let code = r.take(1)?[0];
        let state = match State::from_code(code) {
            Some(State::Fatal) | None => return Err(StateError::StateCode(code)),
            Some(s) => s,
        };
        let start_time = r.f64()?;
        let stop_defined = r.take(1)?[0] != 0;
        let stop_time = r.f64()?;
        let experiment_set = r.take(1)?[0] != 0;
        let last_successful_time = r.f64()?;
        let mut model = M::new();
        table.deserialize(&bytes[r.pos..], &mut model).map_err(StateError::Model)?;
        model.restored().map_err(StateError::Restored)?;
        let layer = LayerState {
            state,
            start_time,
            stop_time: stop_defined.then_some(stop_time),
            experiment_set,
            last_successful_time,
        };
        Ok(Snapshot::new(tag, model, layer))
    }
}

/// Why `fmi2DeSerializeFMUstate` refused a serialized state ([`Snapshot::deserialize`]):
/// anything that is not a complete state of exactly this FMU.
#[derive(Debug, Clone, PartialEq)]
pub enum StateError {
    /// The bytes do not begin as a serialized state of this layer.
    BadMagic,
    /// The FMI layer's part has another format version.
    LayerFormat {
        /// The version in the state.
        found: u32,
        /// The version this FMU reads.
        reads: u32,
    },
    /// A state of another FMU, or of another version of it.
    OtherFmu {
        /// The FMU version in the state.
        version: String,
        /// The GUID in the state.
        guid: String,
        /// This FMU's version.
        our_version: String,
        /// This FMU's GUID.
        our_guid: String,
    },
    /// The model's part has another format version ([`FmuModel::STATE_FORMAT_VERSION`]).
    ModelFormat {
        /// The version in the state.
        found: u32,
        /// The version this FMU reads.
        reads: u32,
    },
    /// Fewer bytes than the header says the state has.
    Truncated {
        /// The bytes given.
        len: usize,
        /// The bytes of the state.
        total: u64,
    },
    /// Fewer bytes than the header itself needs.
    TruncatedHeader {
        /// The bytes given.
        len: usize,
        /// The bytes needed at least.
        at_least: usize,
    },
    /// More bytes than the header says the state has.
    TooLong {
        /// The bytes given.
        len: usize,
        /// The bytes of the state.
        total: u64,
    },
    /// A payload shorter than the FMI layer's fields (bytes).
    ShortPayload(u64),
    /// A state-machine code that is not a state a snapshot can hold.
    StateCode(u8),
    /// The FMU version or GUID in the header is not UTF-8.
    HeaderNotUtf8,
    /// The model's values were refused.
    Model(RestoreError),
    /// The model refused the restored values as a whole ([`FmuModel::restored`]).
    Restored(ModelError),
}

impl std::fmt::Display for StateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StateError::BadMagic => f.write_str("not a serialized FMU state of this FMU (bad magic bytes)"),
            StateError::LayerFormat { found, reads } => {
                write!(f, "state has FMI-layer format version {found}, this FMU reads version {reads}")
            }
            StateError::OtherFmu { version, guid, our_version, our_guid } => {
                write!(f, "state is from FMU version {version} (GUID {guid}), this is {our_version} (GUID {our_guid})")
            }
            StateError::ModelFormat { found, reads } => {
                write!(f, "state has model state format version {found}, this FMU reads version {reads}")
            }
            StateError::Truncated { len, total } => write!(f, "truncated: {len} bytes of {total}"),
            StateError::TruncatedHeader { len, at_least } => write!(f, "truncated: {len} bytes of at least {at_least}"),
            StateError::TooLong { len, total } => write!(f, "{len} bytes given, but the state has {total}"),
            StateError::ShortPayload(n) => write!(f, "payload of {n} bytes is shorter than the FMI-layer fields"),
            StateError::StateCode(code) => write!(f, "invalid FMI state code {code}"),
            StateError::HeaderNotUtf8 => f.write_str("header string is not UTF-8"),
            StateError::Model(e) => write!(f, "model state: {e}"),
            StateError::Restored(e) => write!(f, "model state: {e}"),
        }
    }
}

impl std::error::Error for StateError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            StateError::Model(e) => Some(e),
            StateError::Restored(e) => Some(e),
            _ => None,
        }
    }
}

fn put_str(out: &mut Vec<u8>, s: &str) {
    out.extend_from_slice(&(s.len() as u32).to_le_bytes());
    out.extend_from_slice(s.as_bytes());
}

struct Reader<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], StateError> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or(StateError::TruncatedHeader { len: self.bytes.len(), at_least: self.pos.saturating_add(n) })?;
        let s = &self.bytes[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    fn u32(&mut self) -> Result<u32, StateError> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap_or_default()))
    }
    fn u64(&mut self) -> Result<u64, StateError> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap_or_default()))
    }
    fn f64(&mut self) -> Result<f64, StateError> {
        self.u64().map(f64::from_bits)
    }
    fn str(&mut self) -> Result<&'a str, StateError> {
        let n = self.u32()? as usize;
        std::str::from_utf8(self.take(n)?).map_err(|_| StateError::HeaderNotUtf8)
    }
}
