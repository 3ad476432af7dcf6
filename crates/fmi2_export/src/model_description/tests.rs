//! Tests of the rendered XML (read back with quick-xml) and of the rule checks, on the
//! dummy model of [`super::testing`].

use std::collections::BTreeMap;

use super::rules::structured_name_ok;
use super::testing::*;
use super::*;
use crate::variables::*;

/// Parses the XML back with quick-xml's reader: every element as
/// (path from the root joined by '/', attributes), in document order.
fn elements(xml: &str) -> Vec<(String, BTreeMap<String, String>)> {
    use quick_xml::events::{BytesStart, Event};
    fn attrs(e: &BytesStart) -> BTreeMap<String, String> {
        e.attributes()
            .map(|a| {
                let a = a.expect("well-formed attribute");
                let key = String::from_utf8(a.key.as_ref().to_vec()).unwrap();
                (key, a.unescape_value().unwrap().into_owned())
            })
            .collect()
    }
    let mut reader = quick_xml::Reader::from_str(xml);
    reader.config_mut().check_end_names = true;
    let mut path: Vec<String> = Vec::new();
    let mut out = Vec::new();
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Start(e) => {
                path.push(String::from_utf8(e.name().as_ref().to_vec()).unwrap());
                out.push((path.join("/"), attrs(&e)));
            }
            Event::Empty(e) => {
                let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                out.push((format!("{}/{name}", path.join("/")).trim_start_matches('/').to_string(), attrs(&e)));
            }
            Event::End(_) => {
                path.pop();
            }
            Event::Text(t) => {
                assert!(t.unescape().unwrap().trim().is_empty(), "no text content")
            }
            Event::Eof => break,
            _ => {}
        }
    }
    assert!(path.is_empty(), "all elements closed");
    out
}

fn all<'a>(els: &'a [(String, BTreeMap<String, String>)], path: &str) -> Vec<&'a BTreeMap<String, String>> {
    els.iter().filter(|(p, _)| p == path).map(|(_, a)| a).collect()
}

fn one<'a>(els: &'a [(String, BTreeMap<String, String>)], path: &str) -> &'a BTreeMap<String, String> {
    let found = all(els, path);
    assert_eq!(found.len(), 1, "exactly one {path}");
    found[0]
}

const SV: &str = "fmiModelDescription/ModelVariables/ScalarVariable";

#[test]
fn root_and_cosimulation_attributes() {
    let xml = render::<Dummy>();
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription"));
    let els = elements(&xml);
    let root = one(&els, "fmiModelDescription");
    assert_eq!(root["fmiVersion"], "2.0");
    assert_eq!(root["modelName"], Dummy::MODEL_NAME, "escaped and read back");
    assert_eq!(root["guid"], crate::guid::<Dummy>());
    assert_eq!(root["variableNamingConvention"], "structured");
    assert!(root["generationTool"].starts_with("fmi2_export "));
    assert_eq!(root["version"], Dummy::VERSION);
    assert_eq!(root["license"], "MIT");
    assert!(!root.contains_key("generationDateAndTime"), "the committed form has no date");
    assert!(!root.contains_key("numberOfEventIndicators"));
    let cs = one(&els, "fmiModelDescription/CoSimulation");
    assert_eq!(cs["modelIdentifier"], "Dummy");
    for (k, v) in [
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canInterpolateInputs", "false"),
        ("canRunAsynchronuously", "false"),
        ("providesDirectionalDerivative", "false"),
        ("needsExecutionTool", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ] {
        assert_eq!(cs[k], v, "{k}");
    }
    assert!(all(&els, "fmiModelDescription/ModelExchange").is_empty());
    let de = one(&els, "fmiModelDescription/DefaultExperiment");
    assert_eq!((de["startTime"].as_str(), de["stopTime"].as_str(), de["stepSize"].as_str()), ("0", "2", "0.001"));
    let cats = all(&els, "fmiModelDescription/LogCategories/Category");
    assert_eq!(cats.len(), crate::LOG_CATEGORIES.len());
    assert_eq!(cats[0]["name"], crate::LOG_CATEGORIES[0].0);
}

#[test]
fn the_packaged_form_differs_only_by_its_generation_date() {
    let dated = render_generated::<Dummy>(Some("2026-12-16T18:55:14Z"));
    let root = one(&elements(&dated), "fmiModelDescription").clone();
    assert_eq!(root["generationDateAndTime"], "2026-12-16T18:55:14Z");
    assert_eq!(dated.replace(" generationDateAndTime=\"2026-12-16T18:55:14Z\"", ""), render::<Dummy>());
}
#[test]
fn element_order_follows_the_schema() {
    let els = elements(&render::<Dummy>());
    let top: Vec<&str> =
        els.iter().filter_map(|(p, _)| p.strip_prefix("fmiModelDescription/")).filter(|p| !p.contains('/')).collect();
    assert_eq!(
        top,
        ["CoSimulation", "UnitDefinitions", "LogCategories", "DefaultExperiment", "ModelVariables", "ModelStructure"]
    );
}

#[test]
fn units_are_distinct_with_base_and_display_units() {
    let els = elements(&render::<Dummy>());
    let units = all(&els, "fmiModelDescription/UnitDefinitions/Unit");
    let names: Vec<&str> = units.iter().map(|u| u["name"].as_str()).collect();
    assert_eq!(names, ["N.m", "rad", "s"]);
    let base = all(&els, "fmiModelDescription/UnitDefinitions/Unit/BaseUnit");
    assert_eq!(base.len(), 3);
    assert_eq!(base[0].iter().map(|(k, v)| format!("{k}={v}")).collect::<Vec<_>>(), ["kg=1", "m=2", "s=-2"]);
    assert_eq!(base[1]["rad"], "1");
    let display = one(&els, "fmiModelDescription/UnitDefinitions/Unit/DisplayUnit");
    assert_eq!(display["name"], "deg");
    assert_eq!(display["factor"].parse::<f64>().unwrap(), 57.29577951308232);
    assert!(!display.contains_key("offset"));
}

#[test]
fn variables_in_value_reference_order_with_their_attributes() {
    let els = elements(&render::<Dummy>());
    let svs = all(&els, SV);
    let vrs: Vec<u32> = svs.iter().map(|a| a["valueReference"].parse().unwrap()).collect();
    assert_eq!(vrs, [0, 5, 7, 8, 9, 20, 21, 30, 31, 32, 40]);
    let time = svs[0];
    assert_eq!(
        (time["name"].as_str(), time["causality"].as_str(), time["variability"].as_str()),
        ("time", "independent", "continuous")
    );
    assert!(!time.contains_key("initial"));
    let angle = svs[7];
    assert_eq!(angle["name"], "joint[1].angle");
    assert_eq!(angle["initial"], "exact");
    assert_eq!(angle["description"], "the joint[1].angle");
    assert!(!svs[8].contains_key("initial"), "initial only written when the table has one");

    let types: Vec<&str> =
        els.iter().filter_map(|(p, _)| p.strip_prefix("fmiModelDescription/ModelVariables/ScalarVariable/")).collect();
    assert_eq!(types, ["Real", "Real", "Real", "Integer", "Boolean", "Real", "Real", "Real", "Real", "Real", "Real"]);
    let reals = all(&els, &format!("{SV}/Real"));
    assert!(!reals[0].contains_key("start"), "independent variable has no start");
    assert_eq!(reals[1]["start"], "160");
    assert_eq!(reals[1]["min"], "1");
    assert!(!reals[2].contains_key("start"), "calculated parameter has no start");
    assert_eq!((reals[3]["unit"].as_str(), reals[3].get("displayUnit")), ("N.m", None));
    assert_eq!(
        (reals[5]["unit"].as_str(), reals[5]["displayUnit"].as_str(), reals[5]["start"].as_str()),
        ("rad", "deg", "0.5")
    );
    assert_eq!(reals[7]["start"].parse::<f64>().unwrap(), 1.0e-3);
    assert_eq!(one(&els, &format!("{SV}/Integer"))["start"], "3");
    assert_eq!(one(&els, &format!("{SV}/Boolean"))["start"], "true");
}

#[test]
fn outputs_list_input_dependencies_as_indices() {
    let els = elements(&render::<Dummy>());
    let outputs = all(&els, "fmiModelDescription/ModelStructure/Outputs/Unknown");
    let got: Vec<(&str, &str, &str)> = outputs
        .iter()
        .map(|u| (u["index"].as_str(), u["dependencies"].as_str(), u["dependenciesKind"].as_str()))
        .collect();
    // joint[1].angle (index 8), motor[1].torque (9) fed through from inputs vr 20, 21
    // at indices 6 and 7, drives.energy (10).
    assert_eq!(got, [("8", "", ""), ("9", "6 7", "dependent dependent"), ("10", "", "")]);
}

#[test]
fn initial_unknowns_follow_fmi2_section_2_2_8() {
    let els = elements(&render::<Dummy>());
    let iu: Vec<&str> = all(&els, "fmiModelDescription/ModelStructure/InitialUnknowns/Unknown")
        .iter()
        .map(|u| u["index"].as_str())
        .collect();
    // calculated parameter (3), calculated output (9), approx output (10);
    // not the exact output (8), inputs, parameters, the local or time.
    assert_eq!(iu, ["3", "9", "10"]);
    // motor[1].torque depends at the start on drive[1].ratio (index 2) and the input
    // drive[1].torque (6), sorted; the others on every Known (no attribute).
    let deps: Vec<(Option<&String>, Option<&String>)> =
        all(&els, "fmiModelDescription/ModelStructure/InitialUnknowns/Unknown")
            .iter()
            .map(|u| (u.get("dependencies"), u.get("dependenciesKind")))
            .collect();
    let (two, kinds) = ("2 6".to_string(), "dependent dependent".to_string());
    assert_eq!(deps, [(None, None), (Some(&two), Some(&kinds)), (None, None)]);
}

#[test]
fn effective_initial_defaults() {
    use Causality as C;
    use Variability as V;
    let e = |c, v| effective_initial(&var("x", 0, c, v));
    assert_eq!(e(C::Parameter, V::Fixed), Some(Initial::Exact));
    assert_eq!(e(C::CalculatedParameter, V::Tunable), Some(Initial::Calculated));
    assert_eq!(e(C::Output, V::Continuous), Some(Initial::Calculated));
    assert_eq!(e(C::Output, V::Constant), Some(Initial::Exact));
    assert_eq!(e(C::Input, V::Continuous), None);
    assert_eq!(e(C::Independent, V::Continuous), None);
}

#[test]
fn problems_are_found() {
    use Causality as C;
    use Variability as V;
    let check = |vars: Vec<Variable>| table_problems(&vars);
    assert!(check(vec![var("u", 1, C::Input, V::Continuous)])[0].contains("needs a start"));
    assert!(check(vec![Variable { start: Some(Start::Real(1.0)), ..var("y", 1, C::Output, V::Continuous) }])[0]
        .contains("must not have a start"));
    assert!(check(vec![Variable { start: Some(Start::Real(1.0)), ..var("p", 1, C::Parameter, V::Continuous) }])[0]
        .contains("not allowed"));
    assert!(check(vec![Variable {
        initial: Some(Initial::Exact),
        start: Some(Start::Real(0.0)),
        ..var("u", 1, C::Input, V::Continuous)
    }])[0]
        .contains("initial Exact is not allowed"));
    let p = Variable { start: Some(Start::Real(0.0)), ..var("p", 1, C::Parameter, V::Fixed) };
    assert!(check(vec![p.clone(), Variable { input_dependencies: vec![1], ..var("y", 2, C::Output, V::Continuous) }])
        [0]
    .contains("not an input"));
    let y = Variable { initial_dependencies: Some(vec![1]), ..var("y", 2, C::Output, V::Continuous) };
    assert!(check(vec![p.clone(), y.clone()]).is_empty(), "a parameter is known at the start");
    let out = Variable { initial_dependencies: Some(vec![2]), ..var("z", 3, C::Output, V::Continuous) };
    assert!(check(vec![p.clone(), y.clone(), out])[0].contains("not known in Initialization Mode"));
    let q = Variable { name: "q".into(), value_reference: 4, initial_dependencies: Some(vec![1]), ..p.clone() };
    assert!(check(vec![p.clone(), q])[0].contains("only InitialUnknowns"));
    assert!(check(vec![p.clone(), Variable { value_reference: 0, ..p.clone() }])
        .iter()
        .any(|m| m.contains("not unique")));
    assert!(check(vec![Variable { name: "1x".into(), ..p.clone() }])[0].contains("structured name"));
    let other_rad = Unit { display: None, ..RAD };
    assert!(check(vec![
        Variable { unit: Some(RAD), ..var("a", 1, C::Output, V::Continuous) },
        Variable { unit: Some(other_rad), ..var("b", 2, C::Output, V::Continuous) },
    ])[0]
        .contains("defined differently"));
}

#[test]
fn structured_names() {
    for ok in ["time", "drive[1].torque", "tcp.vx", "a[1,2].b_c", "der(x)", "der(a.b,2)", "'quoted name'"] {
        assert!(structured_name_ok(ok), "{ok}");
    }
    for bad in ["", "1a", "a..b", "a[]", "a[x]", "a.", "drive[1]torque", "a b"] {
        assert!(!structured_name_ok(bad), "{bad}");
    }
}

#[test]
fn doubles_round_trip() {
    for x in [0.0, 1.0, -0.5, 1e-3, 57.29577951308232, 1e300, 5e-324, f64::MAX, 0.1 + 0.2] {
        assert_eq!(xml_double(x).parse::<f64>().unwrap(), x);
    }
    assert_eq!(xml_double(1.0), "1");
    assert_eq!(xml_double(f64::INFINITY), "INF");
    assert_eq!(xml_double(f64::NEG_INFINITY), "-INF");
}

#[test]
fn dummy_table_has_no_problems() {
    assert_eq!(problems::<Dummy>(), Vec::<String>::new());
}

#[test]
fn string_variables_follow_their_rules() {
    use Causality as C;
    use Variability as V;
    let text = |t: &str| Some(Start::String(t.to_owned()));
    let string = |name: &str, c, v| Variable { var_type: VarType::String, unit: None, ..var(name, 1, c, v) };
    let check = |v: Variable| table_problems(&[v]);
    assert!(check(Variable { start: text("a\n<b> & \"c\""), ..string("p", C::Parameter, V::Tunable) }).is_empty());
    assert!(check(Variable { start: text("x"), ..string("u", C::Input, V::Continuous) })
        .iter()
        .any(|p| p.contains("only Real variables may be continuous")));
    assert!(check(Variable { start: text("a\0b"), ..string("p", C::Parameter, V::Fixed) })
        .iter()
        .any(|p| p.contains("start text contains a NUL character")));
    assert!(check(Variable { start: Some(Start::Real(1.0)), ..string("p", C::Parameter, V::Fixed) })
        .iter()
        .any(|p| p.contains("start value is not of type String")));
    assert!(check(Variable { start: text("1"), ..var("p", 1, C::Parameter, V::Fixed) })
        .iter()
        .any(|p| p.contains("start value is not of type Real")));
}
