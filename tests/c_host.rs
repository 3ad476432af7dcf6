//! The FMUs' shipped binaries, driven by a plain C host (`tests/c_host/host.c`) compiled
//! natively for the linux64 libraries and with MinGW for the win64 DLLs, run under Wine:
//! - the conformance matrix of `tests/support/conformance/` (the same table, the same verdicts
//!   through [`conformance::judge`]) walked through each library: the host makes the calls,
//!   and a probe call afterwards tells the state (its refusal message names it). The
//!   `Fatal` column runs on `fmus/faulty/` built by the same toolchain (a panic in the
//!   model must unwind to `fmi2Fatal`), for the robot; the controller's `Fatal` column is
//!   not walked here (the in-process walk covers it; the unwinding is the same layer's).
//! - a 2 s closed loop of the robot and the controller (1 ms steps, sequential master):
//!   every output of both FMUs at every step, the same bits from the linux64 libraries and
//!   from the win64 DLLs, but for the ten outputs computed through the C runtime's
//!   sin/cos/atan2 (TCP pose and velocity, potential energy; [`THROUGH_THE_C_RUNTIME_TRIG`]),
//!   which two C runtimes round differently in the last bits.
//!
//! Needs what `build/test` provides: the FMUs built by `build/fmu` (`FANUC_FMU`,
//! `FANUC_CONTROLLER_FMU`; their unpacked trees beside them), the faulty libraries
//! (`FANUC_FAULTY_LINUX64`, `FANUC_FAULTY_WIN64`), MinGW and `build/wine`. Hence ignored in
//! a plain `cargo test`; `build/test` runs `cargo test --release --test c_host -- --ignored`.
#![cfg(all(target_os = "linux", target_arch = "x86_64"))]

// The table and its judge are this binary's; the in-process walker is tests/fmi's, which uses
// all of the module (and reports what is dead).
#[path = "support/conformance/mod.rs"]
#[allow(dead_code)]
mod conformance;
// The FMI host, of which this binary uses a part; tests/fmi uses all of it (and reports what is dead).
#[path = "support/fmi_host.rs"]
#[allow(dead_code)]
mod fmi_host;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;

use conformance::{judge, Outcome, Subject, Walked, COLUMNS, FAULT_VALUE, NEVER_DISCARD_PROBES, TABLE};
use fanuc_am100ib::controller_fmu::ControllerFmu;
use fanuc_am100ib::robot_fmu::RobotFmu;
use fmi2_export::model_exchange::continuous_states;
use fmi2_export::state_machine::State;
use fmi2_export::types::fmi2Status;
use fmi2_export::variables::{Causality, VarType};
use fmi2_export::{guid, FmuModel};
use fmi_host::{vr_of, Msg};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const NEEDS: &str = "needs build/fmu, the faulty libraries and Wine: run by build/test";

#[derive(Debug, Clone, Copy, PartialEq)]
enum Platform {
    Linux64,
    Win64,
}

impl Platform {
    fn folder(self) -> &'static str {
        match self {
            Platform::Linux64 => "linux64",
            Platform::Win64 => "win64",
        }
    }
    fn extension(self) -> &'static str {
        match self {
            Platform::Linux64 => "so",
            Platform::Win64 => "dll",
        }
    }
    /// The path as the host on this platform opens it (Wine maps `/` to drive `Z:`).
    fn host_path(self, path: &Path) -> String {
        let path = path.canonicalize().unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        match self {
            Platform::Linux64 => path.display().to_string(),
            Platform::Win64 => format!("Z:{}", path.display()).replace('/', "\\"),
        }
    }
}

fn env_path(var: &str) -> PathBuf {
    PathBuf::from(std::env::var(var).unwrap_or_else(|_| panic!("{var} is not set ({NEEDS})")))
}

/// The library of model `M` as shipped: in the unpacked tree `build/fmu` leaves beside the .fmu.
fn shipped<M: FmuModel>(fmu_var: &str, platform: Platform) -> PathBuf {
    let lib = env_path(fmu_var).with_extension("").join("binaries").join(platform.folder()).join(format!(
        "{}.{}",
        M::MODEL_IDENTIFIER,
        platform.extension()
    ));
    assert!(lib.is_file(), "{} is missing: run build/fmu", lib.display());
    lib
}

fn faulty(platform: Platform) -> PathBuf {
    env_path(match platform {
        Platform::Linux64 => "FANUC_FAULTY_LINUX64",
        Platform::Win64 => "FANUC_FAULTY_WIN64",
    })
}

/// The C host for `platform`, compiled once per test process.
fn host(platform: Platform) -> &'static Path {
    static LINUX: OnceLock<PathBuf> = OnceLock::new();
    static WINDOWS: OnceLock<PathBuf> = OnceLock::new();
    let (cell, compiler, name, libs): (_, _, _, &[&str]) = match platform {
        Platform::Linux64 => (&LINUX, "cc", "host", &["-ldl"]),
        Platform::Win64 => (&WINDOWS, "x86_64-w64-mingw32-gcc", "host.exe", &["-static"]),
    };
    cell.get_or_init(|| {
        let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
        let status = Command::new(compiler)
            .args(["-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-o"])
            .arg(&out)
            .arg(Path::new(ROOT).join("tests/c_host/host.c"))
            .args(libs)
            .status()
            .unwrap_or_else(|e| panic!("{compiler}: {e} (build/win64 installs MinGW)"));
        assert!(status.success(), "{compiler} failed on tests/c_host/host.c");
        out
    })
}

/// Run the host on `plan`; its standard output (it exits non-zero when a call it needs fails).
/// With `FANUC_C_HOST_PLANS=DIR`, the plan is also written to `DIR/<name>.plan`, to rerun the
/// host by hand (`host < DIR/<name>.plan`).
fn run_host(platform: Platform, plan: &str, name: &str) -> String {
    if let Ok(dir) = std::env::var("FANUC_C_HOST_PLANS") {
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(Path::new(&dir).join(format!("{name}-{}.plan", platform.folder())), plan).unwrap();
    }
    let mut command = match platform {
        Platform::Linux64 => Command::new(host(platform)),
        Platform::Win64 => {
            let mut c = Command::new(Path::new(ROOT).join("build/wine"));
            c.arg(host(platform));
            c
        }
    };
    // Standard error is shown only on failure: the faulty library's panics print there.
    let mut child = command
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("{platform:?} host: {e}"));
    // Written from a thread: the host answers while it reads, and both pipes are bounded.
    let mut stdin = child.stdin.take().unwrap();
    let plan = plan.to_string();
    let writer = std::thread::spawn(move || stdin.write_all(plan.as_bytes()));
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap().expect("the host reads its whole plan");
    let text = String::from_utf8(out.stdout).expect("the host prints UTF-8");
    let errors = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success(),
        "{platform:?} host failed ({}): {}\nstderr: {}",
        out.status,
        tail(&text),
        tail(&errors)
    );
    text
}

/// The last lines of `text`, each cut to 200 characters.
fn tail(text: &str) -> String {
    let lines: Vec<String> = text.lines().map(|l| l.chars().take(200).collect()).collect();
    lines[lines.len().saturating_sub(5)..].join("\n")
}

// --- the conformance walk -------------------------------------------------------------

fn column_name(column: Option<State>) -> String {
    column.map_or("NULL".to_string(), |s| s.to_string())
}

/// The probe that tells the state after a call: the function allowed (and harmless) in
/// exactly one state and refused in every other, where its message names the state.
fn probe() -> (&'static str, State) {
    let mut found = TABLE.iter().filter_map(|(name, row)| {
        let states = COLUMNS.iter().zip(row).filter_map(|(c, e)| c.map(|s| (s, *e)));
        let allowed: Vec<State> = states.clone().filter(|(_, e)| *e != conformance::E::No).map(|(s, _)| s).collect();
        let only = *allowed.first()?;
        (allowed.len() == 1 && states.clone().any(|(s, e)| s == only && e == conformance::E::Pass))
            .then_some((*name, only))
    });
    found.next().expect("the table has a function allowed in exactly one state")
}

fn state_from_probe(status: fmi2Status, text: &str) -> State {
    let (probe, only) = probe();
    if status == fmi2Status::fmi2OK {
        return only;
    }
    let named = text
        .strip_prefix(&format!("{probe}: not allowed in state "))
        .and_then(|rest| rest.split_whitespace().next())
        // The recovery advice follows the state name after a full stop.
        .map(|word| word.trim_end_matches('.'))
        .unwrap_or_else(|| panic!("probe {probe} answered {status:?} {text:?}: no state named"));
    COLUMNS
        .iter()
        .flatten()
        .copied()
        .find(|s| s.to_string() == named)
        .unwrap_or_else(|| panic!("unknown state {named}"))
}

fn parse_status(s: &str) -> fmi2Status {
    use fmi2Status::*;
    [fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending][s.parse::<usize>().unwrap()]
}

/// One reported block: its header and its outcome.
fn parse_blocks(report: &str) -> Vec<(String, Outcome)> {
    let mut blocks = Vec::new();
    let mut lines = report.lines();
    while let Some(header) = lines.next() {
        if header.starts_with("walked ") {
            continue;
        }
        assert!(header.starts_with("cell ") || header.starts_with("nodiscard "), "unexpected host line {header:?}");
        let mut outcome = Outcome { status: None, messages: Vec::new(), after: None };
        for line in lines.by_ref() {
            let (kind, rest) = line.split_once(' ').unwrap_or((line, ""));
            match kind {
                "end" => break,
                "status" if rest == "void" => outcome.status = None,
                "status" => outcome.status = Some(parse_status(rest)),
                "message" => {
                    let mut parts = rest.splitn(3, ' ');
                    let status = parse_status(parts.next().unwrap());
                    let category = parts.next().unwrap_or("").to_string();
                    let text = parts.next().unwrap_or("").to_string();
                    outcome.messages.push(Msg { instance: "conformance".into(), status, category, text });
                }
                "probe" => {
                    let (status, text) = rest.split_once(' ').unwrap_or((rest, ""));
                    outcome.after = Some(state_from_probe(parse_status(status), text));
                }
                _ => panic!("{header}: host says {line:?}"),
            }
        }
        blocks.push((header.to_string(), outcome));
    }
    blocks
}

/// Walk the table for `M` through `lib` (and the `Fatal` column through `faulty`, if given).
fn walk<M: Subject>(platform: Platform, lib: &Path, faulty: Option<&Path>) -> Walked {
    let optional = |vr: Option<u32>| vr.map_or("none".to_string(), |v| v.to_string());
    let mut plan = format!(
        "walk\nlib {}\nguid {}\nreal_input {}\ndiscarding {}\nreal {}\ninteger {}\nboolean {}\nfault_value {:e}\nprobe {}\n",
        platform.host_path(lib),
        guid::<M>(),
        M::real_input(),
        M::DISCARDING_INPUT.map_or("none".to_string(), |x| format!("{x:e}")),
        M::real(),
        optional(M::integer()),
        optional(M::boolean()),
        FAULT_VALUE,
        probe().0
    );
    if let Some(faulty) = faulty {
        plan += &format!("faulty {}\n", platform.host_path(faulty));
    }
    let mut walked = Walked { checked: 0, unreachable: 0 };
    let mut cells = Vec::new();
    for (name, row) in TABLE {
        for (column, expect) in COLUMNS.into_iter().zip(row) {
            let skipped = (column == Some(State::StepFailed) && M::DISCARDING_INPUT.is_none())
                || (column == Some(State::Fatal) && faulty.is_none());
            if skipped {
                walked.unreachable += 1;
                continue;
            }
            plan += &format!("cell {name} {}\n", column_name(column));
            cells.push((name, column, expect));
        }
    }
    if M::DISCARDING_INPUT.is_none() {
        for (input, h) in NEVER_DISCARD_PROBES {
            plan += &format!("nodiscard {input:e} {h:e}\n");
        }
    }
    let report = run_host(platform, &plan, &format!("walk-{}", M::MODEL_IDENTIFIER));
    let blocks = parse_blocks(&report);
    let (cell_blocks, probes) = blocks.split_at(cells.len().min(blocks.len()));
    assert_eq!(cell_blocks.len(), cells.len(), "{platform:?}: the host reported {} cells", cell_blocks.len());
    for ((name, column, expect), (header, outcome)) in cells.iter().zip(cell_blocks) {
        assert_eq!(header, &format!("cell {name} {}", column_name(*column)));
        judge(name, *column, *expect, outcome);
        walked.checked += 1;
    }
    for (header, outcome) in probes {
        assert_eq!(outcome.status, Some(fmi2Status::fmi2OK), "{platform:?} {header}: must complete");
        assert_eq!(outcome.after, Some(State::StepComplete), "{platform:?} {header}");
    }
    assert_eq!(probes.len(), if M::DISCARDING_INPUT.is_none() { NEVER_DISCARD_PROBES.len() } else { 0 });
    walked
}

fn walk_both(platform: Platform) {
    let robot = shipped::<RobotFmu>("FANUC_FMU", platform);
    let controller = shipped::<ControllerFmu>("FANUC_CONTROLLER_FMU", platform);
    let faulty = faulty(platform);
    assert_eq!(walk::<RobotFmu>(platform, &robot, Some(&faulty)), Walked { checked: 34 * 8, unreachable: 0 });
    // StepFailed cannot be reached (the controller never discards); Fatal only on the robot.
    assert_eq!(walk::<ControllerFmu>(platform, &controller, None), Walked { checked: 34 * 6, unreachable: 34 * 2 });
}

#[test]
#[ignore = "needs build/fmu, the faulty libraries and Wine: run by build/test"]
fn conformance_matrix_through_the_linux64_libraries() {
    walk_both(Platform::Linux64);
}

#[test]
#[ignore = "needs build/fmu, the faulty libraries and Wine: run by build/test"]
fn conformance_matrix_through_the_win64_dlls_under_wine() {
    walk_both(Platform::Win64);
}

// --- the closed loop --------------------------------------------------------------------

/// `M`'s Real variables of `causality`: names and value references.
fn of<M: FmuModel>(causality: Causality) -> Vec<(String, u32)> {
    M::variables()
        .into_iter()
        .filter(|v| v.causality == causality && v.var_type == VarType::Real)
        .map(|v| (v.name, v.value_reference))
        .collect()
}

/// 2 s of robot and controller in closed loop: every robot and controller output at every
/// 1 ms step, as the host printed it (the bits of each double).
fn closed_loop(platform: Platform, robot: &Path, controller: &Path, name: &str) -> String {
    let robot_out = of::<RobotFmu>(Causality::Output);
    let controller_out = of::<ControllerFmu>(Causality::Output);
    let mut plan = format!(
        "run\nrobot {} {}\ncontroller {} {}\n",
        platform.host_path(robot),
        guid::<RobotFmu>(),
        platform.host_path(controller),
        guid::<ControllerFmu>()
    );
    // Wired by name: every controller input from the robot output of that name, every
    // robot input from the controller output of that name (drive[i].friction stays 0).
    let wires = |from: &[(String, u32)], to: &[(String, u32)]| -> Vec<(u32, u32)> {
        to.iter().filter_map(|(n, t)| from.iter().find(|(m, _)| m == n).map(|(_, f)| (*f, *t))).collect()
    };
    let to_controller = wires(&robot_out, &of::<ControllerFmu>(Causality::Input));
    let to_robot = wires(&controller_out, &of::<RobotFmu>(Causality::Input));
    assert_eq!((to_controller.len(), to_robot.len()), (12, 6), "angles and speeds to the controller, torques back");
    for (f, t) in to_controller {
        plan += &format!("to_controller {f} {t}\n");
    }
    for (f, t) in to_robot {
        plan += &format!("to_robot {f} {t}\n");
    }
    let vrs = |v: &[(String, u32)]| v.iter().map(|(_, vr)| vr.to_string()).collect::<Vec<_>>().join(" ");
    plan += &format!("print robot {}\nprint controller {}\nsteps 2000 1e-3\n", vrs(&robot_out), vrs(&controller_out));
    let out = run_host(platform, &plan, name);
    assert!(out.ends_with("ran 2000\n"), "{platform:?}: {}", tail(&out));
    out
}

/// The outputs computed through the C runtime's `sin`, `cos` and `atan2` (the link poses of
/// `robot::kinematics::link_poses` and the W, P, R of `wpr_from_rotation`): glibc's on linux64,
/// `msvcrt.dll`'s on win64 (under Wine, Wine's; on Windows, Microsoft's), which are different
/// implementations, each within an ulp or so: the robot's TCP and potential energy, and the
/// controller's `reference.tcp.*` (the kinematics of its reference). Everything else (the
/// integration, all joint, motor and energy outputs, the controller's torques, references and
/// errors) uses none of them and must give the same bits.
const THROUGH_THE_C_RUNTIME_TRIG: [&str; 17] = [
    "robot tcp.x",
    "robot tcp.y",
    "robot tcp.z",
    "robot tcp.w",
    "robot tcp.p",
    "robot tcp.r",
    "robot tcp.vx",
    "robot tcp.vy",
    "robot tcp.vz",
    "robot robot.potentialEnergy",
    "controller reference.tcp.x",
    "controller reference.tcp.y",
    "controller reference.tcp.z",
    "controller reference.tcp.w",
    "controller reference.tcp.p",
    "controller reference.tcp.r",
    "controller reference.tcp.speed",
];

/// [`closed_loop`] of the shipped libraries of `platform`.
fn shipped_closed_loop(platform: Platform, name: &str) -> String {
    let robot = shipped::<RobotFmu>("FANUC_FMU", platform);
    closed_loop(platform, &robot, &shipped::<ControllerFmu>("FANUC_CONTROLLER_FMU", platform), name)
}

/// Compare two closed-loop reports value by value: variables not in `tolerated` must have the
/// same bits at every step; those in it may differ by `relative * max(1, |value|)` (SI units).
/// Panics naming, for each variable that breaks this, the first step, the number of steps and
/// the largest difference; returns, for the tolerated ones that differ, the same summary.
fn compare_bits(a: &str, b: &str, what: &str, tolerated: &[&str], relative: f64) -> Vec<String> {
    let names: Vec<String> =
        output_names::<RobotFmu>("robot").chain(output_names::<ControllerFmu>("controller")).collect();
    compare_named_bits(a, b, what, &names, tolerated, relative)
}

/// The Real outputs of `M` as the comparisons name them: "`model` name".
fn output_names<M: FmuModel>(model: &str) -> impl Iterator<Item = String> + '_ {
    of::<M>(Causality::Output).into_iter().map(move |(n, _)| format!("{model} {n}"))
}

/// The number of the robot's continuous states (model exchange).
fn robot_states() -> usize {
    continuous_states(&RobotFmu::variables()).len()
}

/// [`compare_bits`] of reports whose columns are `names`.
fn compare_named_bits(
    a: &str,
    b: &str,
    what: &str,
    names: &[String],
    tolerated: &[&str],
    relative: f64,
) -> Vec<String> {
    let rows = |text: &str| -> Vec<Vec<u64>> {
        let data = text.lines().filter(|l| !l.starts_with("ran "));
        data.map(|l| l.split(' ').skip(1).map(|w| u64::from_str_radix(w, 16).unwrap()).collect()).collect()
    };
    let (ra, rb) = (rows(a), rows(b));
    assert_eq!(ra.len(), rb.len(), "{what}: number of steps");
    // Per variable: first step, steps that differ, largest difference in ulp and in value.
    let mut differing: Vec<(usize, usize, usize, u64, f64)> = Vec::new();
    for (step, (x, y)) in ra.iter().zip(&rb).enumerate() {
        assert_eq!((x.len(), y.len()), (names.len(), names.len()), "{what}: step {step}");
        for (i, (p, q)) in x.iter().zip(y).enumerate() {
            if p != q {
                let ulps = (*p as i64).wrapping_sub(*q as i64).unsigned_abs();
                let (u, v) = (f64::from_bits(*p), f64::from_bits(*q));
                let relative = (u - v).abs() / u.abs().max(1.0);
                match differing.iter_mut().find(|d| d.0 == i) {
                    Some(d) => (d.2, d.3, d.4) = (d.2 + 1, d.3.max(ulps), d.4.max(relative)),
                    None => differing.push((i, step, 1, ulps, relative)),
                }
            }
        }
    }
    let summary = |(i, first, n, ulps, rel): &(usize, usize, usize, u64, f64)| {
        format!("{}: from step {first}, {n} steps, up to {ulps} ulp ({rel:.1e} relative)", names[*i])
    };
    let (allowed, broken): (Vec<_>, Vec<_>) =
        differing.iter().partition(|d| tolerated.contains(&names[d.0].as_str()) && d.4 <= relative);
    let broken: Vec<String> = broken.into_iter().map(summary).collect();
    assert!(broken.is_empty(), "{what}: {} variables differ:\n  {}", broken.len(), broken.join("\n  "));
    let same = names.len() - allowed.len();
    eprintln!("{what}: {} steps; {same} of {} outputs have the same bits at every step", ra.len(), names.len());
    let allowed: Vec<String> = allowed.into_iter().map(summary).collect();
    for line in &allowed {
        eprintln!("  {line}");
    }
    allowed
}

/// The DLLs a shipped win64 library may import (docs/building.md, "Platforms"): what
/// Windows 10 and Wine 8 both have. A new one (e.g. `bcryptprimitives.dll`, which a
/// `HashMap`'s random seed pulls in) makes Wine refuse the DLL with "error 126".
const WIN64_IMPORTS: [&str; 4] = ["KERNEL32.dll", "msvcrt.dll", "ntdll.dll", "api-ms-win-core-synch-l1-2-0.dll"];

#[test]
#[ignore = "needs build/fmu, the faulty libraries and Wine: run by build/test"]
fn the_win64_dlls_import_only_what_windows_and_wine_both_have() {
    for lib in [
        shipped::<RobotFmu>("FANUC_FMU", Platform::Win64),
        shipped::<ControllerFmu>("FANUC_CONTROLLER_FMU", Platform::Win64),
    ] {
        let out = Command::new("x86_64-w64-mingw32-objdump")
            .arg("-p")
            .arg(&lib)
            .output()
            .unwrap_or_else(|e| panic!("x86_64-w64-mingw32-objdump: {e} (build/win64 installs MinGW)"));
        assert!(out.status.success(), "objdump -p {} failed", lib.display());
        let text = String::from_utf8_lossy(&out.stdout);
        let imports: Vec<&str> = text.lines().filter_map(|l| l.trim().strip_prefix("DLL Name: ")).collect();
        let extra: Vec<&&str> = imports.iter().filter(|d| !WIN64_IMPORTS.contains(d)).collect();
        assert!(extra.is_empty(), "{} imports {extra:?} beyond {WIN64_IMPORTS:?}", lib.display());
        assert!(imports.contains(&"KERNEL32.dll"), "{}: no imports read from objdump:\n{text}", lib.display());
    }
}

#[test]
#[ignore = "needs build/fmu, the faulty libraries and Wine: run by build/test"]
fn closed_loop_linux64_and_win64_give_the_same_bits_but_for_the_c_runtime_trig() {
    let linux = shipped_closed_loop(Platform::Linux64, "closed-loop");
    let windows = shipped_closed_loop(Platform::Win64, "closed-loop");
    // 1e-14 relative to max(1, |value|): far below any physical meaning, some 30 times the
    // differences of the two C runtimes here (at most 3.5e-16, 1.5 ulp of 1).
    compare_bits(&linux, &windows, "2 s closed loop, linux64 vs win64", &THROUGH_THE_C_RUNTIME_TRIG, 1e-14);
    // Not a constant run: the robot moves (experiment 1 of the controller).
    let first = linux.lines().next().unwrap();
    let last = linux.lines().nth(2000).unwrap();
    assert_ne!(first.split(' ').nth(1), last.split(' ').nth(1), "joint[1].angle must change");
}

/// The shipped robot library of `platform` in model exchange for 2 s under the host's
/// explicit Euler (0.1 ms) with state events: constant drive torques and friction inputs that
/// throw J2 into its hard stop, with a 6 kg payload (`tests/data/impact_run.txt`, the inputs of
/// `tests/python/reference_runs.py`'s impact run). Every robot output and every continuous
/// state each 5 ms, as the host printed them.
fn model_exchange_run(platform: Platform) -> String {
    let vr = vr_of::<RobotFmu>;
    let lib = shipped::<RobotFmu>("FANUC_FMU", platform);
    let mut plan = format!("me\nlib {}\nguid {}\n", platform.host_path(&lib), guid::<RobotFmu>());
    let inputs =
        std::fs::read_to_string(format!("{ROOT}/tests/data/impact_run.txt")).expect("tests/data/impact_run.txt");
    for line in inputs.lines().filter(|l| !l.trim().is_empty() && !l.starts_with('#')) {
        let [name, value] = line.split_whitespace().collect::<Vec<_>>()[..] else {
            panic!("impact_run.txt: {line:?} is not \"variable value\"")
        };
        let value: f64 = value.parse().unwrap_or_else(|e| panic!("impact_run.txt: {line:?}: {e}"));
        plan += &format!("set {} {value}\n", vr(name));
    }
    let outputs = of::<RobotFmu>(Causality::Output);
    let states = robot_states();
    let indicators = RobotFmu::MODEL_EXCHANGE.expect("the robot has model exchange").event_indicators;
    let vrs = outputs.iter().map(|(_, vr)| vr.to_string()).collect::<Vec<_>>().join(" ");
    plan += &format!("print {vrs}\nstates {states}\nindicators {indicators}\nsteps 20000 1e-4 50\n");
    let out = run_host(platform, &plan, "model-exchange");
    assert!(out.lines().last().unwrap_or("").starts_with("ran 20000 events "), "{platform:?}: {}", tail(&out));
    out
}

#[test]
#[ignore = "needs build/fmu, the faulty libraries and Wine: run by build/test"]
fn model_exchange_linux64_and_win64_give_the_same_bits_but_for_the_c_runtime_trig() {
    let linux = model_exchange_run(Platform::Linux64);
    let windows = model_exchange_run(Platform::Win64);
    let names: Vec<String> =
        output_names::<RobotFmu>("robot").chain((0..robot_states()).map(|k| format!("x[{k}]"))).collect();
    compare_named_bits(
        &linux,
        &windows,
        "2 s of model exchange, linux64 vs win64 (outputs and states)",
        &names,
        &THROUGH_THE_C_RUNTIME_TRIG,
        1e-14,
    );
    // The same events at the same steps, and at least one: J2 hits its stop.
    let (ran_linux, ran_windows) = (linux.lines().last().unwrap(), windows.lines().last().unwrap());
    assert_eq!(ran_linux, ran_windows, "the event count");
    let events: u32 = ran_linux.rsplit(' ').next().unwrap().parse().unwrap();
    assert!(events >= 1, "the run must cross an event indicator: {ran_linux}");
    eprintln!("model exchange under Wine: {ran_windows}");
}

/// A one-time proof, by hand: the zig-linked glibc 2.17 libraries give the bits of the
/// default link (rustup's toolchain, the system's gcc as linker), whose libraries
/// `cargo build --release -p fanuc_am100ib_robot_fmu -p fanuc_am100ib_controller_fmu`
/// leaves in `FANUC_DEFAULT_LINK_DIR` (e.g. `target/release`).
#[test]
#[ignore = "by hand: FANUC_DEFAULT_LINK_DIR=target/release (see its doc)"]
fn zig_glibc_2_17_libraries_give_the_bits_of_the_default_link() {
    let p = Platform::Linux64;
    let dir = env_path("FANUC_DEFAULT_LINK_DIR");
    let default = closed_loop(
        p,
        &dir.join("libfanuc_am100ib_robot_fmu.so"),
        &dir.join("libfanuc_am100ib_controller_fmu.so"),
        "closed-loop-default-link",
    );
    let shipped = shipped_closed_loop(p, "closed-loop");
    // The same C runtime (this machine's glibc): every output, every bit.
    compare_bits(&default, &shipped, "2 s closed loop, default link vs zig glibc 2.17", &[], 0.0);
}
