//! String variables through the C API, on the dummy's `program` parameter (a tunable String
//! whose start has line breaks, quotes, `<`, `&`, a tab and non-ASCII text): get and set,
//! the refusals (NULL, not UTF-8, the variable's rule, wrong type), the lifetime of a returned
//! pointer, the modelDescription read back, and FMU states (in memory and serialized, and a
//! corrupt serialized String refused).

use std::ffi::{c_char, CStr};
use std::ptr::{null, null_mut};

use fmi2Status::*;
use fmi2_export::types::*;
use fmi2_export::{api, Direct};

use crate::dummy::*;
use crate::fmi_host;

type Fmu = fmi_host::Fmu<D>;

/// `fmi2GetString` of `vrs`: the status and the returned pointers.
fn get(fmu: &Fmu, vrs: &[u32]) -> (fmi2Status, Vec<fmi2String>) {
    let mut out = vec![null(); vrs.len()];
    let status = unsafe { api::get_string::<D>(fmu.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
    (status, out)
}

/// The text behind a pointer `fmi2GetString` returned.
fn text(p: fmi2String) -> String {
    unsafe { CStr::from_ptr(p) }.to_str().expect("UTF-8").to_owned()
}

/// `program` read through `fmi2GetString`.
fn program(fmu: &Fmu) -> String {
    let (status, out) = get(fmu, &[PROGRAM]);
    assert_eq!(status, fmi2OK, "{}", fmu.last());
    text(out[0])
}

/// `fmi2SetString` of NUL-terminated byte strings (`None`: a NULL pointer).
fn set(fmu: &Fmu, vrs: &[u32], values: &[Option<&[u8]>]) -> fmi2Status {
    let owned: Vec<Option<Vec<u8>>> = values.iter().map(|v| v.map(|b| [b, &[0]].concat())).collect();
    let ptrs: Vec<fmi2String> =
        owned.iter().map(|v| v.as_ref().map_or(null(), |b| b.as_ptr() as *const c_char)).collect();
    unsafe { api::set_string::<D>(fmu.c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) }
}

#[test]
fn the_start_value_reads_back_and_a_set_is_copied_in() {
    let fmu = Fmu::new("strings");
    assert_eq!(fmu.model().program, PROGRAM_START);
    let new = "/PROG  WELD\n1: L P[2] 50mm/sec FINE ; ! naïve \"seam\" <1> & <2>\n/END\n";
    let mut buffer = new.as_bytes().to_vec();
    assert_eq!(set(&fmu, &[PROGRAM], &[Some(&buffer)]), fmi2OK, "{}", fmu.last());
    buffer.fill(b'x'); // the caller's buffer is its own again: nothing of it is kept
    assert_eq!(fmu.model().program, new);
    // fmi2Get* is allowed from InitializationMode on.
    assert_eq!(fmu.setup(), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    assert_eq!(program(&fmu), new);
    assert_eq!(fmu.reset(), fmi2OK);

    // A tunable parameter: settable between steps too, and read in any state.
    fmu.init();
    assert_eq!(set(&fmu, &[PROGRAM], &[Some("ÄÖÜ 溶接".as_bytes())]), fmi2OK, "{}", fmu.last());
    assert_eq!(program(&fmu), "ÄÖÜ 溶接");
}

#[test]
fn a_returned_pointer_stays_valid_until_the_variable_is_read_again_with_another_value() {
    let fmu = Fmu::initialized("pointers");
    let (_, first) = get(&fmu, &[PROGRAM, PROGRAM]);
    assert_eq!(first[0], first[1], "one copy per variable");
    assert_eq!(fmu.advance(0.01), fmi2OK);
    assert_eq!(text(first[0]), PROGRAM_START, "valid after other calls");
    let (_, again) = get(&fmu, &[PROGRAM]);
    assert_eq!(again[0], first[0], "an unchanged value is the same pointer");

    assert_eq!(set(&fmu, &[PROGRAM], &[Some(b"second")]), fmi2OK);
    assert_eq!(text(first[0]), PROGRAM_START, "a set does not free what was returned");
    assert_eq!(program(&fmu), "second");
}

#[test]
fn null_not_utf8_and_blank_texts_are_refused_and_change_nothing() {
    let cases: [(&[Option<&[u8]>], &str); 4] = [
        (&[None], "fmi2SetString: value[0] for 'program' (value reference 9) is NULL"),
        (
            &[Some(b"ok"), Some(b"\xffbad")],
            "value[1] for 'program' (value reference 9) is not UTF-8 (invalid utf-8 sequence of 1 bytes from index 0)",
        ),
        (
            &[Some(b"ok"), Some(b" \n\t")],
            r#"fmi2SetString: program = " \n\t" refused: must not be blank; nothing was set"#,
        ),
        (&[Some(b"ok"), Some(b"x")], ""),
    ];
    for (values, needle) in cases {
        let fmu = Fmu::initialized("refusals");
        let vrs = vec![PROGRAM; values.len()];
        if needle.is_empty() {
            assert_eq!(set(&fmu, &vrs, values), fmi2OK, "{}", fmu.last());
            assert_eq!(program(&fmu), "x", "the last of several values for one variable is the one kept");
            continue;
        }
        fmu.refused(set(&fmu, &vrs, values), &[needle]);
        assert_eq!(fmu.model().program, PROGRAM_START, "{needle}: a refused set changes nothing");
    }
    // A NULL value array with values to set.
    let fmu = Fmu::initialized("null array");
    fmu.refused(
        unsafe { api::set_string::<D>(fmu.c, &PROGRAM, 1, null()) },
        &["fmi2SetString: value is NULL (nvr = 1)"],
    );
    let fmu = Fmu::initialized("null out");
    fmu.refused(
        unsafe { api::get_string::<D>(fmu.c, &PROGRAM, 1, null_mut()) },
        &["fmi2GetString: value is NULL (nvr = 1)"],
    );
}

#[test]
fn the_model_description_carries_the_start_text_exactly() {
    let xml = fmi2_export::model_description::render::<D>();
    assert!(xml.contains("&#10;"), "line feeds in an attribute are character references");
    assert!(fmi2_export::model_description::problems::<D>().is_empty());
    // Read back as any XML parser would (attribute values normalized, references resolved).
    let mut reader = quick_xml::Reader::from_str(&xml);
    let mut in_program = false;
    let mut start = None;
    loop {
        match reader.read_event().expect("well-formed XML") {
            quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e) => {
                let attr = |key: &[u8]| {
                    e.try_get_attribute(key)
                        .unwrap()
                        .map(|a| a.decode_and_unescape_value(reader.decoder()).unwrap().into_owned())
                };
                match e.name().as_ref() {
                    b"ScalarVariable" => in_program = attr(b"name").as_deref() == Some("program"),
                    b"String" if in_program => start = attr(b"start"),
                    _ => {}
                }
            }
            quick_xml::events::Event::Eof => break,
            _ => {}
        }
    }
    assert_eq!(start.as_deref(), Some(PROGRAM_START));
}

#[test]
fn fmu_states_hold_the_text_in_memory_and_serialized() {
    let fmu = Fmu::initialized("states");
    assert_eq!(set(&fmu, &[PROGRAM], &[Some("saved ✓\n".as_bytes())]), fmi2OK);
    let mut s = fmu.snapshot();
    let bytes = fmu.serialize(s);
    assert_eq!(set(&fmu, &[PROGRAM], &[Some(b"changed")]), fmi2OK);
    assert_eq!(fmu.set_state(s), fmi2OK, "{}", fmu.last());
    assert_eq!(program(&fmu), "saved ✓\n");
    fmu.free_state(&mut s);

    let other = Fmu::new("restored");
    other.restore_serialized(&bytes);
    assert_eq!(program(&other), "saved ✓\n");
    assert_eq!(other.serialized_state(), bytes, "re-serializing gives the same bytes");
}

#[test]
fn a_corrupt_serialized_text_is_refused_naming_the_variable() {
    let fmu = Fmu::initialized("corrupt");
    let good = fmu.serialized_state();
    // The text's encoding: its length (u64) right before its bytes.
    let at = good
        .windows(PROGRAM_START.len())
        .position(|w| w == PROGRAM_START.as_bytes())
        .expect("the text is in the state");
    assert_eq!(u64::from_le_bytes(good[at - 8..at].try_into().unwrap()), PROGRAM_START.len() as u64);
    let check = |bytes: &[u8], needle: &str| {
        let f = Fmu::initialized("refused");
        let mut out = null_mut();
        f.refused(f.deserialize(bytes, &mut out), &[needle]);
        assert!(out.is_null(), "nothing is allocated for a refused state");
        assert_eq!(f.model().program, PROGRAM_START);
    };
    let left = good.len() - at;
    let mut bad = good.clone();
    bad[at - 8..at].copy_from_slice(&u64::MAX.to_le_bytes());
    check(
        &bad,
        &format!("program: not a String in the state: its length is {} bytes, but only {left} are left", u64::MAX),
    );
    let mut bad = good.clone();
    bad[at - 8..at].copy_from_slice(&((PROGRAM_START.len() + 1) as u64).to_le_bytes());
    check(&bad, "the model state has");
    let mut bad = good.clone();
    bad[at] = 0xff;
    check(&bad, "program: not a String in the state: not UTF-8");
    let mut bad = good.clone();
    bad[at] = 0;
    check(&bad, "program = \"\\0PROG  HOME\\n1:");
    check(&bad, "refused: contains a NUL character (at byte 0)");
}

#[test]
fn direct_reads_and_sets_strings_with_the_same_checks() {
    let mut d = Direct::<D>::new();
    assert_eq!(d.get::<String>(PROGRAM).unwrap(), PROGRAM_START);
    d.set(&[(PROGRAM, "direct".to_owned())]).unwrap();
    assert_eq!(d.model().program, "direct");
    let e = d.set(&[(PROGRAM, String::new())]).unwrap_err().to_string();
    assert_eq!(e, r#"program = "" refused: must not be blank; nothing was set"#);
    // A long text is cut in the message after 60 characters.
    let e = d.set(&[(PROGRAM, " \n".repeat(50))]).unwrap_err().to_string();
    assert_eq!(
        e,
        format!("program = {:?}... (100 bytes) refused: must not be blank; nothing was set", " \n".repeat(30))
    );
    let restored = Direct::<D>::deserialize(&d.serialize(), false).unwrap();
    assert_eq!(restored.model().program, "direct");
}
