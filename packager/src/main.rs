//! `packager [--model robot|controller] --lib <library> [--lib <library>…] --out <dir> [--repo <dir>] [--no-update-committed]`
//!
//! Builds `<out>/<modelIdentifier>.fmu` (and the unpacked tree `<out>/<modelIdentifier>/`)
//! for one model:
//! - `robot` (default): `FanucAM100iB.fmu` from the libraries of `fmus/robot/`, committed
//!   copy `modelDescription/modelDescription.xml`, the URDF in `resources/`;
//! - `controller`: `FanucAM100iBController.fmu` from the libraries of `fmus/controller/`,
//!   committed copy `modelDescription/FanucAM100iBController.xml`, no resources.
//!
//! Each: `modelDescription.xml` rendered from the variable table, each `--lib` in the
//! folder of its platform, told from its header (`platform.rs`: an x86-64 ELF shared
//! library as `binaries/linux64/<modelIdentifier>.so`, an x86-64 DLL as
//! `binaries/win64/<modelIdentifier>.dll`; `build/fmu` passes both), and the HTML
//! documentation in `documentation/`. Also refreshes the committed copy unless
//! `--no-update-committed`.

mod archive;
mod docs;
mod drawing;
mod generation_date;
mod markdown;
mod platform;
mod section;

use std::fs;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fmi2_export::model_description;
use fmi2_export::FmuModel;
use platform::Platform;

/// The committed copies of the modelDescriptions, relative to the repository root.
pub const COMMITTED_COPY: &str = "modelDescription/modelDescription.xml";
pub const CONTROLLER_COMMITTED_COPY: &str = "modelDescription/FanucAM100iBController.xml";

/// What is packaged besides the model's own table: where its committed
/// modelDescription lives, its resources and the text of its documentation.
#[derive(Debug, Clone)]
pub struct Target {
    pub committed: &'static str,
    /// `resources/<modelIdentifier>.urdf`, when the FMU has one.
    pub urdf: Option<String>,
    pub docs: docs::DocText,
    /// `generationDateAndTime` of the packaged modelDescription (the committed copy has none).
    pub generated: Option<String>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum ModelKind {
    Robot,
    Controller,
}

#[derive(Debug)]
struct Options {
    model: ModelKind,
    libs: Vec<PathBuf>,
    out: PathBuf,
    repo: PathBuf,
    update_committed: bool,
}

const USAGE: &str = "usage: packager [--model robot|controller] --lib <library> [--lib <library>...] --out <dir> \
                     [--repo <dir>] [--no-update-committed]\n  each --lib: the model's FMU library for one platform \
                     (x86-64 ELF .so for linux64, x86-64 DLL for win64), e.g. \
                     target/x86_64-unknown-linux-gnu/release/libfanuc_am100ib_robot_fmu.so";

fn parse_args(args: impl Iterator<Item = String>) -> Result<Options, String> {
    let mut model = ModelKind::Robot;
    let mut libs = Vec::new();
    let mut out = None;
    let mut repo = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/.."));
    let mut update_committed = true;
    let mut args = args.peekable();
    while let Some(arg) = args.next() {
        let mut value = |name: &str| args.next().ok_or(format!("{name} needs a value"));
        match arg.as_str() {
            "--model" => {
                model = match value("--model")?.as_str() {
                    "robot" => ModelKind::Robot,
                    "controller" => ModelKind::Controller,
                    other => return Err(format!("unknown model {other} (robot or controller)\n{USAGE}")),
                }
            }
            "--lib" => libs.push(PathBuf::from(value("--lib")?)),
            "--out" => out = Some(PathBuf::from(value("--out")?)),
            "--repo" => repo = PathBuf::from(value("--repo")?),
            "--no-update-committed" => update_committed = false,
            "-h" | "--help" => return Err(USAGE.to_string()),
            other => return Err(format!("unknown argument {other}\n{USAGE}")),
        }
    }
    if libs.is_empty() {
        return Err(format!("--lib is required\n{USAGE}"));
    }
    Ok(Options { model, libs, out: out.ok_or(format!("--out is required\n{USAGE}"))?, repo, update_committed })
}

/// What [`package`] produced.
#[derive(Debug)]
pub struct Packaged {
    pub fmu: PathBuf,
    /// `Some(true)` when the committed copy was rewritten, `Some(false)` when it was
    /// already current, `None` when it was not looked at.
    pub committed_updated: Option<bool>,
    /// True when the committed copy differs from this build's modelDescription.
    pub committed_stale: bool,
}

/// Packages model `M` with its shared libraries `libs` (one per platform), as `target` says.
pub fn package<M: FmuModel>(
    libs: &[PathBuf],
    out: &Path,
    repo: Option<&Path>,
    update_committed: bool,
    target: &Target,
) -> Result<Packaged, String> {
    let problems = model_description::problems::<M>();
    if !problems.is_empty() {
        return Err(format!("the variable table breaks FMI 2.0 rules:\n  {}", problems.join("\n  ")));
    }
    let id = M::MODEL_IDENTIFIER;
    let binaries = read_libraries(libs)?;
    let xml = model_description::render::<M>();
    let packaged_xml = model_description::render_generated::<M>(target.generated.as_deref());
    let unpacked = out.join(id);
    if unpacked.exists() {
        fs::remove_dir_all(&unpacked).map_err(|e| format!("cannot clear {}: {e}", unpacked.display()))?;
    }
    let paths: Vec<String> = binaries.iter().map(|(platform, _)| platform.path_in_fmu(id)).collect();
    let html = docs::index_html::<M>(&target.docs, &paths);
    let mut files: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".to_string(), packaged_xml.as_bytes()),
        ("documentation/index.html".to_string(), html.as_bytes()),
    ];
    files.extend(binaries.iter().map(|(platform, bytes)| (platform.path_in_fmu(id), bytes.as_slice())));
    if let Some(urdf) = &target.urdf {
        files.push((format!("resources/{id}.urdf"), urdf.as_bytes()));
    }
    for (name, bytes) in &files {
        write_file(&unpacked.join(name), bytes)?;
    }
    let fmu = out.join(format!("{id}.fmu"));
    archive::zip_dir(&unpacked, &fmu).map_err(|e| format!("cannot write {}: {e}", fmu.display()))?;

    let (mut committed_updated, mut committed_stale) = (None, false);
    if let Some(repo) = repo {
        let committed = repo.join(target.committed);
        let current = fs::read_to_string(&committed).ok();
        let same = current.as_deref() == Some(xml.as_str());
        if update_committed {
            if !same {
                write_file(&committed, xml.as_bytes())?;
            }
            committed_updated = Some(!same);
        } else {
            committed_stale = !same;
        }
    }
    Ok(Packaged { fmu, committed_updated, committed_stale })
}

/// Each library with its platform; at most one per platform.
fn read_libraries(libs: &[PathBuf]) -> Result<Vec<(Platform, Vec<u8>)>, String> {
    let mut binaries: Vec<(Platform, Vec<u8>)> = Vec::new();
    for lib in libs {
        let bytes = fs::read(lib).map_err(|e| format!("cannot read --lib {}: {e}", lib.display()))?;
        let platform = Platform::of_library(&bytes).map_err(|e| format!("--lib {} {e}", lib.display()))?;
        if binaries.iter().any(|(p, _)| *p == platform) {
            return Err(format!("--lib {}: a second library for {platform}; give one per platform", lib.display()));
        }
        binaries.push((platform, bytes));
    }
    if binaries.is_empty() {
        return Err("no --lib: an FMU needs a library for at least one platform".into());
    }
    binaries.sort_by_key(|(p, _)| *p);
    Ok(binaries)
}

fn write_file(path: &Path, bytes: &[u8]) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    fs::write(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

fn robot_target() -> Target {
    Target {
        committed: COMMITTED_COPY,
        urdf: Some(am100ib::robot::urdf::to_urdf(&am100ib::robot::RobotParams::default())),
        docs: docs::robot(),
        generated: None,
    }
}

fn controller_target() -> Target {
    Target { committed: CONTROLLER_COMMITTED_COPY, urdf: None, docs: docs::controller(), generated: None }
}

fn main() -> ExitCode {
    let opts = match parse_args(std::env::args().skip(1)) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("packager: {e}");
            return ExitCode::from(2);
        }
    };
    let generated = generation_date::generation_date(&opts.repo);
    let (target, result) = match opts.model {
        ModelKind::Robot => {
            let t = Target { generated, ..robot_target() };
            let r = package::<fanuc_am100ib::robot_fmu::RobotFmu>(
                &opts.libs,
                &opts.out,
                Some(&opts.repo),
                opts.update_committed,
                &t,
            );
            (t, r)
        }
        ModelKind::Controller => {
            let t = Target { generated, ..controller_target() };
            let r = package::<fanuc_am100ib::controller_fmu::ControllerFmu>(
                &opts.libs,
                &opts.out,
                Some(&opts.repo),
                opts.update_committed,
                &t,
            );
            (t, r)
        }
    };
    let committed = target.committed;
    match result {
        Ok(p) => {
            match p.committed_updated {
                Some(true) => eprintln!("packager: updated {committed}: the FMU's interface changed, commit it"),
                _ if p.committed_stale => eprintln!(
                    "packager: warning: {committed} differs from this build's modelDescription.xml \
                     (not updated: --no-update-committed); run build/fmu and commit it"
                ),
                _ => {}
            }
            println!("{}", p.fmu.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("packager: {e}");
            ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::model_description::testing::Dummy;
    use platform::tests::fake_library;

    /// Fake libraries of `platforms` in `dir` (headers only).
    fn libraries(dir: &Path, platforms: &[Platform]) -> Vec<PathBuf> {
        platforms
            .iter()
            .map(|&p| {
                let lib = dir.join(format!("lib-{p}.{}", p.extension()));
                fs::write(&lib, fake_library(p)).unwrap();
                lib
            })
            .collect()
    }

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("packager-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn packages_an_fmu_and_keeps_the_committed_copy_current() {
        let dir = scratch("package");
        // The DLL first: the order of --lib does not matter.
        let lib = libraries(&dir, &[Platform::Win64, Platform::Linux64]);
        let out = dir.join("out");
        let repo = dir.join("repo");

        let t =
            Target { urdf: Some("<robot/>".into()), generated: Some("2026-12-16T18:55:14Z".into()), ..robot_target() };
        let p = package::<Dummy>(&lib, &out, Some(&repo), false, &t).unwrap();
        assert!(p.committed_stale, "no committed copy yet");
        assert!(!repo.join(COMMITTED_COPY).exists(), "--no-update-committed writes nothing");

        let p = package::<Dummy>(&lib, &out, Some(&repo), true, &t).unwrap();
        assert_eq!(p.committed_updated, Some(true));
        let p = package::<Dummy>(&lib, &out, Some(&repo), true, &t).unwrap();
        assert_eq!(p.committed_updated, Some(false), "unchanged the second time");
        assert_eq!(fs::read_to_string(repo.join(COMMITTED_COPY)).unwrap(), model_description::render::<Dummy>());

        let mut zip = zip::ZipArchive::new(fs::File::open(&p.fmu).unwrap()).unwrap();
        let names: Vec<String> = zip.file_names().map(String::from).collect();
        assert_eq!(
            names,
            [
                "binaries/linux64/Dummy.so",
                "binaries/win64/Dummy.dll",
                "documentation/index.html",
                "modelDescription.xml",
                "resources/Dummy.urdf"
            ]
        );
        let mut dll = Vec::new();
        std::io::Read::read_to_end(&mut zip.by_name("binaries/win64/Dummy.dll").unwrap(), &mut dll).unwrap();
        assert_eq!(dll, fake_library(Platform::Win64));
        let mut md = String::new();
        std::io::Read::read_to_string(&mut zip.by_name("modelDescription.xml").unwrap(), &mut md).unwrap();
        assert_eq!(md, model_description::render_generated::<Dummy>(Some("2026-12-16T18:55:14Z")));
        let mut html = String::new();
        std::io::Read::read_to_string(&mut zip.by_name("documentation/index.html").unwrap(), &mut html).unwrap();
        assert!(
            html.contains("binaries <code>binaries/linux64/Dummy.so</code> and <code>binaries/win64/Dummy.dll</code>"),
            "the overview names both packaged libraries"
        );
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn refuses_a_library_of_no_platform_and_two_of_one() {
        let dir = scratch("not-a-library");
        let text = dir.join("lib.so");
        fs::write(&text, b"text").unwrap();
        let err = package::<Dummy>(std::slice::from_ref(&text), &dir, None, false, &controller_target()).unwrap_err();
        assert!(err.contains("lib.so is neither an ELF shared library nor a Windows DLL"), "{err}");
        let mut twice = libraries(&dir, &[Platform::Linux64]);
        twice.push(twice[0].clone());
        let err = package::<Dummy>(&twice, &dir, None, false, &controller_target()).unwrap_err();
        assert!(err.contains("a second library for linux64"), "{err}");
        let err = package::<Dummy>(&[], &dir, None, false, &controller_target()).unwrap_err();
        assert!(err.contains("no --lib"), "{err}");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn arguments() {
        let args = |a: &[&str]| parse_args(a.iter().map(|s| s.to_string()));
        let o = args(&["--lib", "a.so", "--out", "o", "--no-update-committed", "--lib", "a.dll"]).unwrap();
        assert_eq!(
            (o.libs, o.out, o.update_committed),
            (vec![PathBuf::from("a.so"), PathBuf::from("a.dll")], PathBuf::from("o"), false)
        );
        assert!(args(&["--out", "o"]).unwrap_err().contains("--lib is required"));
        assert!(args(&["--lib"]).unwrap_err().contains("needs a value"));
        assert!(args(&["--bogus"]).unwrap_err().contains("unknown argument"));
        assert_eq!(args(&["--lib", "a.so", "--out", "o"]).unwrap().model, ModelKind::Robot);
        assert_eq!(
            args(&["--model", "controller", "--lib", "a.so", "--out", "o"]).unwrap().model,
            ModelKind::Controller
        );
        assert!(args(&["--model", "plc"]).unwrap_err().contains("unknown model plc"));
    }

    #[test]
    fn controller_documentation_lists_every_variable_and_no_urdf() {
        use fanuc_am100ib::controller_fmu::ControllerFmu;
        let html = docs::index_html::<ControllerFmu>(&docs::controller(), &[]);
        for v in ControllerFmu::variables() {
            assert!(html.contains(&format!("<code>{}</code>", docs::esc(&v.name))), "{}", v.name);
        }
        assert!(html.contains("from the robot's parameters") && !html.contains(".urdf"));
        let dir = scratch("controller");
        let lib = libraries(&dir, &[Platform::Linux64]);
        let p = package::<ControllerFmu>(&lib, &dir, Some(&dir), true, &controller_target()).unwrap();
        assert_eq!(p.fmu, dir.join("FanucAM100iBController.fmu"));
        let zip = zip::ZipArchive::new(fs::File::open(&p.fmu).unwrap()).unwrap();
        let names: Vec<&str> = zip.file_names().collect();
        assert_eq!(
            names,
            ["binaries/linux64/FanucAM100iBController.so", "documentation/index.html", "modelDescription.xml"]
        );
        assert!(dir.join(CONTROLLER_COMMITTED_COPY).is_file());
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn documentation_lists_every_variable() {
        let html = docs::index_html::<Dummy>(&docs::robot(), &[]);
        for v in Dummy::variables() {
            assert!(html.contains(&format!("<code>{}</code>", docs::esc(&v.name))), "{}", v.name);
        }
        assert!(html.contains("theta3 = J2 + J3"));
        assert!(docs::fmpy_example::<Dummy>(&docs::robot()).contains("\"drive[1].torque\""));
    }
}
