//! `documentation/index.html` of the FMU, rendered from the variable table plus the
//! model's own text ([`DocText`]): a table of contents, an overview, the model's sections
//! (for the robot: the drawing of its zero pose, the Denavit-Hartenberg table, the equations
//! and limitations of `docs/model.md`, the link envelopes), the conventions, every variable
//! with unit, causality and description (parameters' descriptions carry their source), and
//! how to use the FMU from FMPy.

use am100ib::robot::{
    urdf::{effort_limit, link_box},
    RobotParams, DH_TABLE, LINK_ENVELOPES, N_JOINTS,
};
use fmi2_export::model_description::{sorted_variables, variability_str, xml_double};
use fmi2_export::variables::{Causality, Start, Variable};
use fmi2_export::FmuModel;

use crate::drawing::zero_pose_svg;
use crate::markdown;
use crate::section::Section;

/// What the documentation of one FMU says beyond its variable table: the rest of
/// the page is generic over the model.
#[derive(Debug, Clone)]
pub struct DocText {
    /// HTML sentence(s) after the model identifier and binary: the resources.
    pub resources: String,
    /// HTML paragraph(s) at the top of the overview: what the FMU is for.
    pub overview: String,
    /// The model's own sections, between the overview and the conventions.
    pub sections: Vec<Section>,
    /// The "Conventions" section (HTML list, without its heading).
    pub conventions: String,
    /// The comment of the FMPy example, on what its zero inputs do (`#` lines).
    pub example_comment: String,
}

/// `docs/model.md`: the equations and the limitations, one section per `##` heading.
const MODEL_MD: &str = include_str!("../../docs/model.md");

/// The robot FMU's text.
pub fn robot() -> DocText {
    let params = RobotParams::default();
    let mut sections = vec![
        Section {
            id: "zero-pose".into(),
            title: "The robot in its zero pose".into(),
            html: format!(
                "<p>Drawn from the parameter table (joint origins, joint axes, the link boxes of the \
                 URDF). All controller angles zero: upper arm vertical, forearm horizontal, wrist \
                 straight, flange facing +x. Every link frame is parallel to WORLD in this pose; each \
                 joint turns about the signed axis shown (purple).</p>\n<figure>{}</figure>\n",
                zero_pose_svg(&params)
            ),
        },
        Section { id: "dh-table".into(), title: "Denavit-Hartenberg table".into(), html: dh_table_html() },
    ];
    sections.extend(markdown::sections(MODEL_MD));
    sections.push(Section {
        id: "link-envelopes".into(),
        title: "Link envelopes".into(),
        html: envelopes_html(&params),
    });
    DocText {
        resources: "The robot's URDF (geometry, box shapes of the links, the default inertial parameters, \
                    limits and transmissions) is in <code>resources/{id}.urdf</code>."
            .into(),
        overview: ROBOT_OVERVIEW.into(),
        sections,
        conventions: CONVENTIONS.into(),
        example_comment: "# Input table: a time column plus one column per input. Here every input is held\n\
                          # at zero (no motor torque) from the start to the stop time of the default\n\
                          # experiment, so the arm moves under gravity alone."
            .into(),
    }
}

/// The controller FMU's text.
pub fn controller() -> DocText {
    DocText {
        resources: "It has no resources: its internal robot model (inverse dynamics, gear ratios, \
                    rotor inertias, friction, joint limits and maximum speeds, the drives' peak torques) \
                    is built, when initialization ends, from the robot's parameters, which it declares \
                    as the robot FMU does (the same names, units, defaults and value references): give \
                    both FMUs the same values (the SSP binds one <code>.ssv</code> to both)."
            .into(),
        overview: CONTROLLER_OVERVIEW.into(),
        sections: Vec::new(),
        conventions: CONTROLLER_CONVENTIONS.into(),
        example_comment: "# Input table: a time column plus one column per input. Here the measured angles\n\
                          # and speeds are held at zero: the torques the controller commands to a robot\n\
                          # that stays in the zero pose. In a closed loop, set joint[i].angle/speed from\n\
                          # the robot FMU's outputs before every step and give drive[i].torque to the robot."
            .into(),
    }
}

/// The DH table of the kinematics, in the paper's notation, from `DH_TABLE`.
fn dh_table_html() -> String {
    let mut h = String::from(
        "<p>In the notation of the paper <i>Forward kinematics and numerical model of a Fanuc AM100iB \
         robot</i>: <code>T(i-1, i) = Rot(z, q_i) Trans(z, lambda_i) Trans(x, l_i) Rot(x, alpha_i)</code>, \
         with physical angles <code>q_i</code> (<code>q3 = J2 + J3</code>). Frame 6 is the flange frame. \
         A unit test checks that these rows give the flange pose of the chain the dynamics use.</p>\n\
         <table>\n<tr><th>i</th><th>joint angle</th><th>lambda_i (m)</th><th>l_i (m)</th><th>alpha_i (deg)</th></tr>\n",
    );
    for (i, row) in DH_TABLE.iter().enumerate() {
        let n = i + 1;
        let angle = match (i, row.angle_offset.to_degrees().round()) {
            (2, _) => "q3 = J2 + J3".to_string(),
            (_, 0.0) => format!("q{n}"),
            (_, o) => format!("q{n} {} {} deg", if o < 0.0 { "-" } else { "+" }, o.abs()),
        };
        h.push_str(&format!(
            "<tr><td>{n}</td><td>{angle}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            xml_double(row.lambda),
            xml_double(row.l),
            xml_double(row.alpha.to_degrees().round())
        ));
    }
    h.push_str("</table>\n");
    h
}

/// The boxes of the default inertias and the URDF shapes, and the URDF effort limits.
fn envelopes_html(params: &RobotParams) -> String {
    let mut h = String::from(
        "<p>The rough box of each link, edge lengths along its frame's axes, centred on its default \
         centre of mass: the default inertia of a link is that of a solid box of its mass over this \
         envelope, and the URDF's visual and collision shapes are these boxes. The URDF's effort limit \
         is the most the drive can deliver: its peak torque (<code>drive[i].peakTorque</code>) times the \
         gear ratio.</p>\n<table>\n\
         <tr><th>link</th><th>x (m)</th><th>y (m)</th><th>z (m)</th><th>centre in the link frame (m)</th>\
         <th>URDF effort limit of its joint (N.m)</th></tr>\n",
    );
    for (i, e) in LINK_ENVELOPES.iter().enumerate().take(N_JOINTS) {
        let (c, _) = link_box(i);
        h.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>({}, {}, {})</td><td>{}</td></tr>\n",
            i + 1,
            xml_double(e[0]),
            xml_double(e[1]),
            xml_double(e[2]),
            xml_double(c.x),
            xml_double(c.y),
            xml_double(c.z),
            xml_double(effort_limit(params, i))
        ));
    }
    h.push_str("</table>\n");
    h
}

const ROBOT_OVERVIEW: &str = "<p>A model of the Fanuc AM100iB (ARC Mate 100iB, also sold as M-6iB), the \
six-axis arc-welding robot of the paper <i>Forward kinematics and numerical model of a Fanuc AM100iB \
robot</i>, as an FMI 2.0 FMU for co-simulation and model exchange. As in the paper's Simulink block, the inputs are the driving \
torques on the six motor shafts and a friction torque added to each; the outputs are the joints' \
angles, speeds and accelerations, the loading torques of the members and of the motor shafts, the motor \
speeds, currents and voltages, the tool centre point (TCP) and the energy books. The geometry is exact: \
it reproduces the paper's four forward-kinematics tests on the real robot to 0.0005 mm. Masses, \
inertias, gear ratios, friction and motor constants are documented estimates (FANUC publishes none), \
each a parameter that can be replaced without rebuilding; every parameter's description gives the \
source of its default.</p>\n";

const CONTROLLER_OVERVIEW: &str = "<p>A computed-torque controller for the Fanuc AM100iB robot FMU: it \
generates a synchronised quintic point-to-point reference (one of the paper's eleven experiments, or \
any start and stop pose) and commands the motor torques that make the robot follow it, from the \
measured joint angles and speeds.</p>\n";

/// Escapes text for HTML element content and attribute values.
pub fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// The start value as written in SI, and in the display unit when there is one.
fn start_text(v: &Variable) -> String {
    match v.start {
        None => String::new(),
        // Quoted with its line breaks as \n (a program text), so that it stays in its table cell.
        Some(Start::String(ref text)) => format!("{text:?}").replace('|', "\\|"),
        Some(Start::Real(x)) => {
            let si = xml_double(x);
            match v.unit.and_then(|u| u.display) {
                Some(d) => {
                    let shown = d.factor * x + d.offset;
                    format!("{si} ({} {})", trim_display(shown), d.name)
                }
                None => si,
            }
        }
        Some(Start::Integer(i)) => i.to_string(),
        Some(Start::Boolean(b)) => b.to_string(),
    }
}

/// A display-unit value to 6 significant decimals, without trailing zeros.
fn trim_display(x: f64) -> String {
    let s = format!("{x:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

fn range_text(v: &Variable) -> String {
    match (v.min, v.max) {
        (None, None) => String::new(),
        (lo, hi) => format!("{} .. {}", lo.map(xml_double).unwrap_or_default(), hi.map(xml_double).unwrap_or_default()),
    }
}

fn unit_text(v: &Variable) -> String {
    match v.unit {
        None => String::new(),
        Some(u) => match u.display {
            Some(d) => format!("{} (display {})", u.name, d.name),
            None => u.name.to_string(),
        },
    }
}

/// One table of variables; `None` when no variable has one of `causalities`.
fn variable_table(title: &str, intro: &str, vars: &[&Variable]) -> Option<String> {
    if vars.is_empty() {
        return None;
    }
    let mut h = format!(
        "<h2 id=\"{}\">{}</h2>\n<p>{}</p>\n<table>\n<tr><th>name</th><th>vr</th><th>type</th>\
         <th>variability</th><th>unit</th><th>start</th><th>min .. max</th><th>description</th></tr>\n",
        esc(&anchor(title)),
        esc(title),
        intro
    );
    for v in vars {
        h.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&v.name),
            v.value_reference,
            v.var_type,
            variability_str(v.variability),
            esc(&unit_text(v)),
            esc(&start_text(v)),
            esc(&range_text(v)),
            esc(&v.description)
        ));
    }
    h.push_str("</table>\n");
    Some(h)
}

/// The pasteable FMPy example, with the FMU's real input names.
pub fn fmpy_example<M: FmuModel>(text: &DocText) -> String {
    let variables = sorted_variables::<M>();
    let inputs: Vec<&str> =
        variables.iter().filter(|v| v.causality == Causality::Input).map(|v| v.name.as_str()).collect();
    let outputs: Vec<&str> =
        variables.iter().filter(|v| v.causality == Causality::Output).map(|v| v.name.as_str()).take(3).collect();
    format!(
        r#"import numpy as np
from fmpy import simulate_fmu

fmu = "{id}.fmu"
inputs = {inputs:?}
{comment}
signals = np.zeros(2, dtype=[("time", np.float64)] + [(name, np.float64) for name in inputs])
signals["time"] = [0.0, {stop}]
result = simulate_fmu(fmu, input=signals, output={outputs:?})
print(result[-1])  # SI units
"#,
        id = M::MODEL_IDENTIFIER,
        comment = text.example_comment,
        stop = xml_double(M::default_experiment().1),
    )
}

/// The variable tables: title, introduction and variables of each.
fn variable_sections<'a>(
    pick: &dyn Fn(&[Causality]) -> Vec<&'a Variable>,
) -> Vec<(&'static str, &'static str, Vec<&'a Variable>)> {
    vec![
        ("Inputs", "Set by the master before every step.", pick(&[Causality::Input])),
        ("Outputs", "Valid after initialization and after every step.", pick(&[Causality::Output])),
        (
            "Parameters",
            "Set before initialization (tunable ones also between steps). Each description \
             ends with where its default comes from; estimates can be replaced by identified \
             values without rebuilding the FMU.",
            pick(&[Causality::Parameter]),
        ),
        (
            "Calculated parameters",
            "Computed by the FMU from the parameters during initialization.",
            pick(&[Causality::CalculatedParameter]),
        ),
        ("Other variables", "Local and independent variables.", pick(&[Causality::Local, Causality::Independent])),
    ]
}

/// "binary `a`" or "binaries `a` and `b`" (one library per platform).
fn binaries_sentence(binaries: &[String]) -> String {
    let code: Vec<String> = binaries.iter().map(|b| format!("<code>{}</code>", esc(b))).collect();
    match code.as_slice() {
        [one] => format!("binary {one}"),
        [rest @ .., last] => format!("binaries {} and {last}", rest.join(", ")),
        [] => "no binary".to_string(),
    }
}

fn anchor(title: &str) -> String {
    title.to_lowercase().replace(' ', "-")
}

/// The whole `index.html`; `binaries` are the FMU's library paths (`binaries/<platform>/..`),
/// named in the overview as packaged.
pub fn index_html<M: FmuModel>(text: &DocText, binaries: &[String]) -> String {
    let variables = sorted_variables::<M>();
    let pick =
        |cs: &[Causality]| -> Vec<&Variable> { variables.iter().filter(|v| cs.contains(&v.causality)).collect() };
    let (start, stop, step) = M::default_experiment();
    let mut h = String::new();
    h.push_str(&format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{name}</title>\n<style>\n\
         body {{ font-family: sans-serif; max-width: 72em; margin: 1em auto; padding: 0 1em; }}\n\
         table {{ border-collapse: collapse; margin-bottom: 1.5em; }}\n\
         th, td {{ border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }}\n\
         th {{ background: #eee; }}\npre {{ background: #f6f6f6; padding: 0.8em; overflow-x: auto; }}\n\
         nav ol {{ columns: 2; }}\nfigure {{ margin: 0; overflow-x: auto; }}\n\
         </style>\n</head>\n<body>\n<h1>{name}</h1>\n<p>{desc}</p>\n",
        name = esc(M::MODEL_NAME),
        desc = esc(M::DESCRIPTION)
    ));
    let (tables, toc_tables): (Vec<String>, Vec<(String, String)>) = variable_sections(&pick)
        .into_iter()
        .filter_map(|(title, intro, vars)| {
            variable_table(title, intro, &vars).map(|t| (t, (anchor(title), title.to_string())))
        })
        .unzip();
    let mut toc = vec![("overview".to_string(), "Overview".to_string())];
    toc.extend(text.sections.iter().map(|s| (s.id.clone(), s.title.clone())));
    toc.push(("conventions".into(), "Conventions".into()));
    toc.extend(toc_tables);
    toc.push(("units".into(), "Units".into()));
    toc.push(("fmpy".into(), "Using the FMU from FMPy".into()));
    h.push_str("<nav>\n<h2>Contents</h2>\n<ol>\n");
    for (id, title) in &toc {
        h.push_str(&format!("<li><a href=\"#{}\">{}</a></li>\n", esc(id), esc(title)));
    }
    h.push_str("</ol>\n</nav>\n");
    h.push_str("<h2 id=\"overview\">Overview</h2>\n");
    h.push_str(&text.overview);
    h.push_str(&format!(
        "<p>FMI 2.0 {interfaces} FMU, model identifier <code>{id}</code>, \
         {binaries}. {resources} Default experiment: \
         start {start} s, stop {stop} s, communication step {step} s; the FMU accepts any \
         communication step size.</p>\n",
        interfaces = match M::MODEL_EXCHANGE {
            None => "co-simulation".to_string(),
            Some(me) => format!(
                "co-simulation and model-exchange ({} continuous states, {} event indicators)",
                fmi2_export::model_exchange::continuous_states(&M::variables()).len(),
                me.event_indicators
            ),
        },
        id = esc(M::MODEL_IDENTIFIER),
        binaries = binaries_sentence(binaries),
        resources = text.resources.replace("{id}", &esc(M::MODEL_IDENTIFIER)),
        start = xml_double(start),
        stop = xml_double(stop),
        step = xml_double(step)
    ));
    for section in &text.sections {
        h.push_str(&format!("<h2 id=\"{}\">{}</h2>\n{}", esc(&section.id), esc(&section.title), section.html));
    }
    h.push_str("<h2 id=\"conventions\">Conventions</h2>\n");
    h.push_str(&text.conventions);
    for t in &tables {
        h.push_str(t);
    }
    h.push_str(&units_table(&variables));
    h.push_str(
        "<h2 id=\"fmpy\">Using the FMU from FMPy</h2>\n<p>With <code>pip install fmpy numpy</code>:</p>\n<pre><code>",
    );
    h.push_str(&esc(&fmpy_example::<M>(text)));
    h.push_str("</code></pre>\n</body>\n</html>\n");
    h
}

fn units_table(variables: &[Variable]) -> String {
    let mut units: Vec<_> = variables.iter().filter_map(|v| v.unit).collect();
    units.sort_by_key(|u| u.name);
    units.dedup_by_key(|u| u.name);
    if units.is_empty() {
        return String::new();
    }
    let mut h = String::from(
        "<h2 id=\"units\">Units</h2>\n<p>Values are exchanged in SI units; the display unit is \
         what tools show (display = factor &#215; value + offset).</p>\n<table>\n\
         <tr><th>unit</th><th>SI base</th><th>display unit</th><th>factor</th><th>offset</th></tr>\n",
    );
    for u in units {
        let b = u.base;
        let base: Vec<String> = [("kg", b.kg), ("m", b.m), ("s", b.s), ("A", b.a), ("rad", b.rad)]
            .iter()
            .filter(|(_, e)| *e != 0)
            .map(|(n, e)| if *e == 1 { n.to_string() } else { format!("{n}^{e}") })
            .collect();
        let (dn, df, doff) = match u.display {
            Some(d) => (d.name.to_string(), xml_double(d.factor), xml_double(d.offset)),
            None => (String::new(), String::new(), String::new()),
        };
        h.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(u.name),
            esc(&base.join(" ")),
            esc(&dn),
            df,
            doff
        ));
    }
    h.push_str("</table>\n");
    h
}

const CONVENTIONS: &str = r#"<ul>
<li><b>Joint angles</b> are given in the controller's (teach pendant's) convention, as in the
paper's tables: J3 is the forearm angle relative to the horizontal, not relative to the upper
arm. The physical angle of the J3 axis is <code>theta3 = J2 + J3</code>; the J3 motor and gear
act on that physical axis. All other joints: physical angle = controller angle. The start
state is given by the parameters <code>joint[i].initialAngle</code> and
<code>joint[i].initialSpeed</code> (same convention); the outputs <code>joint[i].angle</code> and
<code>joint[i].speed</code> start from them.</li>
<li><b>Zero pose</b>: upper arm vertical, forearm horizontal, wrist straight, flange pointing
along +X.</li>
<li><b>WORLD frame</b>: the robot's WORLD frame, as used by the teach pendant and the paper's
tables, with its origin on the J1 axis at the height of the J2 axis (0.450 m above the base
plate), z up. TCP position and velocity outputs are in this frame.</li>
<li><b>Drive train</b>: the torque inputs act on the motor shafts; each joint is driven
through its gear ratio. An external friction torque input is added algebraically to the
driving torque on the same motor shaft (see the inputs' descriptions for the sign).</li>
<li><b>Units</b>: every value is exchanged in SI units (rad, m, s, N.m, W, J); angles are
displayed in degrees and lengths in millimetres.</li>
</ul>
"#;

const CONTROLLER_CONVENTIONS: &str = r#"<ul>
<li><b>Joint angles</b> (inputs, references, tracking errors, trajectory start and stop) are
in the controller's convention, as the robot FMU outputs them and as in the paper's tables: J3
is the forearm angle relative to the horizontal. The control law works on the physical axes
(<code>theta3 = J2 + J3</code>), where the motors act.</li>
<li><b>Loop</b>: right under a sequential and a Jacobi master. When <code>joint[i].angle</code>
and <code>joint[i].speed</code> are set (the robot's outputs at the current time),
<code>drive[i].torque</code> is the control law on them at once, for a master that then gives it
to the robot for the step from <code>t</code>. At the end of every step it is the law on the
robot's state predicted for the step's end with the controller's own model, under the torque
it output before: what a Jacobi master (FMPy's <code>simulate_ssp</code>, libcosim), which
gives the robot the controller's output after its previous step, needs. Inputs set at the
start time do not count (a master's connectors may still be 0.0 there): the controller starts
from the trajectory's start pose at rest. Stable for communication steps below
<code>1 / (2 pi control.bandwidth)</code> (15.9 ms at 10 Hz) under either master. The command is
limited to the drives' peak torques (24 N.m on J1-J3, 4.5 N.m on J4-J6). The trajectory's time
starts at the experiment's start time.</li>
<li><b>Trajectory</b>: every moving joint follows the same quintic time scaling (zero speed
and acceleration at both ends), so all start and stop together; the duration is the shortest
that keeps every joint within <code>trajectory.override</code> times its maximum speed.</li>
<li><b>Control</b>: computed torque, the inverse dynamics of the robot model at the reference
(through the gears and rotor inertias, friction feedforward) plus PD feedback with both poles
of every axis at <code>2 pi control.bandwidth</code> (critically damped).</li>
<li><b>Units</b>: every value is exchanged in SI units (rad, rad/s, s, N.m, Hz); angles are
displayed in degrees.</li>
</ul>
"#;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_markup() {
        assert_eq!(esc("a<b & \"c\"'"), "a&lt;b &amp; &quot;c&quot;&#39;");
    }

    #[test]
    fn display_values_are_trimmed() {
        assert_eq!(trim_display(90.0000000001), "90");
        assert_eq!(trim_display(-0.0000001), "0");
        assert_eq!(trim_display(28.64788975654116), "28.64789");
    }
}
