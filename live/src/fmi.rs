//! The runner as an FMI 2.0 master: a shipped `.fmu` unpacked, its linux64 library opened with
//! `dlopen` (as any master does, not the Rust model linked in), the `fmi2*` functions resolved
//! by name, the value references read from its `modelDescription.xml` by variable name.
//!
//! The C types are `fmi2_export::types` (the FMI 2.0 headers in Rust, the project's one copy).
//! The logger: Rust defines no variadic functions, so the callback is a non-variadic
//! `extern "C"` function taking the one argument of the format `"%s"` (all this project's
//! FMUs log through `"%s"`) as a sixth parameter, passed as the variadic pointer type: the same
//! argument passing on the System V x86-64 ABI (as `tests/support/fmi_host.rs` does).
//! A message logged during a step is printed to stderr: it happens on an error only.

use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr, CString};
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

use fmi2_export::types::*;

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Setup = unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status;
type Plain = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);
type SetReal = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status;
type SetInteger =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> fmi2Status;
type SetBoolean =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;

/// An FMU unpacked: its model identifier, GUID, variables and library.
#[derive(Debug, Clone)]
pub struct Unpacked {
    /// The `.fmu` file it came from.
    pub fmu: PathBuf,
    pub dir: PathBuf,
    pub model_identifier: String,
    pub guid: String,
    /// Variable name -> value reference.
    pub variables: HashMap<String, u32>,
}

impl Unpacked {
    /// Unpacks `fmu` into `into` (a folder of its own, replaced) and reads its modelDescription.
    pub fn open(fmu: &Path, into: &Path) -> Result<Unpacked, String> {
        let file = fs::File::open(fmu).map_err(|e| format!("{}: {e} (build/fmu builds the FMUs)", fmu.display()))?;
        let mut archive =
            zip::ZipArchive::new(file).map_err(|e| format!("{}: not an FMU (zip): {e}", fmu.display()))?;
        let _ = fs::remove_dir_all(into);
        archive.extract(into).map_err(|e| format!("{}: cannot unpack into {}: {e}", fmu.display(), into.display()))?;
        let mut xml = String::new();
        fs::File::open(into.join("modelDescription.xml"))
            .and_then(|mut f| f.read_to_string(&mut xml))
            .map_err(|e| format!("{}: no modelDescription.xml: {e}", fmu.display()))?;
        let (model_identifier, guid, variables) = read_model_description(&xml)?;
        Ok(Unpacked { fmu: fmu.to_path_buf(), dir: into.to_path_buf(), model_identifier, guid, variables })
    }

    /// The value reference of variable `name`.
    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.variables.get(name).copied().ok_or_else(|| format!("{} has no variable {name}", self.model_identifier))
    }

    /// The value references of `pattern` with `{i}` = 1..=6.
    pub fn axes(&self, pattern: &str) -> Result<[u32; 6], String> {
        let mut vrs = [0; 6];
        for (k, vr) in vrs.iter_mut().enumerate() {
            *vr = self.vr(&pattern.replace("{i}", &(k + 1).to_string()))?;
        }
        Ok(vrs)
    }

    pub fn library(&self) -> PathBuf {
        self.dir.join("binaries/linux64").join(format!("{}.so", self.model_identifier))
    }
}

/// Model identifier, GUID and the name -> value reference map of a modelDescription.
fn read_model_description(xml: &str) -> Result<(String, String, HashMap<String, u32>), String> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut id, mut guid, mut vars) = (None, None, HashMap::new());
    loop {
        match reader.read_event().map_err(|e| format!("modelDescription.xml: {e}"))? {
            Event::Eof => break,
            Event::Start(e) | Event::Empty(e) => {
                let attr = |name: &[u8]| -> Option<String> {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == name)
                        .map(|a| a.unescape_value().map(|v| v.into_owned()).unwrap_or_default())
                };
                match e.name().as_ref() {
                    b"fmiModelDescription" => guid = attr(b"guid"),
                    b"CoSimulation" => id = attr(b"modelIdentifier"),
                    b"ScalarVariable" => {
                        if let (Some(n), Some(vr)) = (attr(b"name"), attr(b"valueReference")) {
                            vars.insert(n, vr.parse().map_err(|_| format!("valueReference {vr:?} of a variable"))?);
                        }
                    }
                    _ => {}
                }
            }
            _ => {}
        }
    }
    Ok((
        id.ok_or("modelDescription.xml: no <CoSimulation modelIdentifier>")?,
        guid.ok_or("modelDescription.xml: no guid")?,
        vars,
    ))
}

unsafe extern "C" fn log_to_stderr(
    _env: fmi2ComponentEnvironment,
    instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    _format: fmi2String,
    arg: *const c_char,
) {
    let s =
        |p: *const c_char| if p.is_null() { String::new() } else { CStr::from_ptr(p).to_string_lossy().into_owned() };
    eprintln!("[{}] {:?} {}: {}", s(instance), status, s(category), s(arg));
}

fn logger() -> fmi2CallbackLogger {
    type Fixed =
        unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, *const c_char);
    // SAFETY: see the module doc (one `char*` argument after the format "%s").
    Some(unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...),
        >(log_to_stderr)
    })
}

/// One co-simulation instance of a shipped FMU's library.
pub struct Instance {
    lib: *mut c_void,
    c: fmi2Component,
    name: String,
    setup: Setup,
    enter: Plain,
    exit: Plain,
    terminate: Plain,
    free: Free,
    set_real: SetReal,
    get_real: GetReal,
    set_integer: SetInteger,
    set_boolean: SetBoolean,
    do_step: DoStep,
    /// Past fmi2EnterInitializationMode (fmi2Terminate is for then only).
    entered: bool,
    // Kept alive for the instance's lifetime (the FMU may keep the pointer).
    _callbacks: Box<fmi2CallbackFunctions>,
}

// The instance is used by one thread at a time (the FMI rule): moved to the loop's thread.
unsafe impl Send for Instance {}

fn status(name: &str, what: &str, s: fmi2Status) -> Result<(), String> {
    match s {
        fmi2Status::fmi2OK | fmi2Status::fmi2Warning => Ok(()),
        other => Err(format!("{name}: {what} returned {other:?} (its message is above)")),
    }
}

impl Instance {
    /// Opens the library of `fmu` and instantiates it for co-simulation as `name`.
    pub fn new(fmu: &Unpacked, name: &str) -> Result<Instance, String> {
        let path = fmu.library();
        let cpath = CString::new(path.to_string_lossy().as_bytes()).map_err(|e| e.to_string())?;
        // SAFETY: dlopen of a path; the library stays open until drop (RTLD_LOCAL: the two
        // FMUs' global fmi2* symbols do not meet).
        let lib = unsafe { libc::dlopen(cpath.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if lib.is_null() {
            let e = unsafe { CStr::from_ptr(libc::dlerror()) }.to_string_lossy().into_owned();
            return Err(format!("{}: {e}", path.display()));
        }
        macro_rules! sym {
            ($name:literal, $ty:ty) => {{
                let p = unsafe { libc::dlsym(lib, concat!($name, "\0").as_ptr() as *const c_char) };
                if p.is_null() {
                    return Err(format!("{}: no symbol {}", path.display(), $name));
                }
                // SAFETY: the FMI 2.0 signature of that symbol.
                unsafe { std::mem::transmute::<*mut c_void, $ty>(p) }
            }};
        }
        let instantiate = sym!("fmi2Instantiate", Instantiate);
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: logger(),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        let cname = CString::new(name).map_err(|e| e.to_string())?;
        let guid = CString::new(fmu.guid.as_str()).map_err(|e| e.to_string())?;
        let resources = CString::new(format!("file://{}", fmu.dir.join("resources").display())).unwrap();
        let c = unsafe {
            instantiate(
                cname.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                fmi2False,
                fmi2False,
            )
        };
        let mut inst = Instance {
            lib,
            c,
            name: name.to_string(),
            setup: sym!("fmi2SetupExperiment", Setup),
            enter: sym!("fmi2EnterInitializationMode", Plain),
            exit: sym!("fmi2ExitInitializationMode", Plain),
            terminate: sym!("fmi2Terminate", Plain),
            free: sym!("fmi2FreeInstance", Free),
            set_real: sym!("fmi2SetReal", SetReal),
            get_real: sym!("fmi2GetReal", GetReal),
            set_integer: sym!("fmi2SetInteger", SetInteger),
            set_boolean: sym!("fmi2SetBoolean", SetBoolean),
            do_step: sym!("fmi2DoStep", DoStep),
            entered: false,
            _callbacks: callbacks,
        };
        if c.is_null() {
            inst.c = std::ptr::null_mut();
            return Err(format!("{name}: fmi2Instantiate refused (its message is above)"));
        }
        Ok(inst)
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    /// `fmi2SetupExperiment` from `start`, `fmi2EnterInitializationMode`.
    pub fn enter_initialization(&mut self, start: f64) -> Result<(), String> {
        status(&self.name, "fmi2SetupExperiment", unsafe {
            (self.setup)(self.c, fmi2False, 0.0, start, fmi2False, 0.0)
        })?;
        status(&self.name, "fmi2EnterInitializationMode", unsafe { (self.enter)(self.c) })?;
        self.entered = true;
        Ok(())
    }

    pub fn exit_initialization(&self) -> Result<(), String> {
        status(&self.name, "fmi2ExitInitializationMode", unsafe { (self.exit)(self.c) })
    }

    pub fn set_real(&self, vr: &[u32], v: &[f64]) -> Result<(), String> {
        assert_eq!(vr.len(), v.len());
        status(&self.name, "fmi2SetReal", unsafe { (self.set_real)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) })
    }

    pub fn get_real(&self, vr: &[u32], out: &mut [f64]) -> Result<(), String> {
        assert_eq!(vr.len(), out.len());
        status(&self.name, "fmi2GetReal", unsafe { (self.get_real)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) })
    }

    pub fn set_integer(&self, vr: &[u32], v: &[i32]) -> Result<(), String> {
        assert_eq!(vr.len(), v.len());
        status(&self.name, "fmi2SetInteger", unsafe { (self.set_integer)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) })
    }

    pub fn set_boolean(&self, vr: &[u32], v: &[bool]) -> Result<(), String> {
        assert_eq!(vr.len(), v.len());
        let v: Vec<fmi2Boolean> = v.iter().map(|&b| if b { fmi2True } else { fmi2False }).collect();
        status(&self.name, "fmi2SetBoolean", unsafe { (self.set_boolean)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) })
    }

    /// `fmi2DoStep(t, h)`; on failure a static message (no allocation on the loop's path
    /// but for the error itself).
    pub fn do_step(&self, t: f64, h: f64) -> Result<(), String> {
        status(&self.name, "fmi2DoStep", unsafe { (self.do_step)(self.c, t, h, fmi2True) })
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        unsafe {
            if !self.c.is_null() {
                if self.entered {
                    (self.terminate)(self.c);
                }
                (self.free)(self.c);
            }
            libc::dlclose(self.lib);
        }
    }
}
