//! Exercises: the notations students write are read (the tables of accepted and refused
//! answers), and the parser + checker survive random input.

mod exercise_common;

use exercise_common::*;
use proptest::prelude::*;
use quatlab::exercise::{check, check_parts, Exercise, Kind};
use quatlab::ErrorCode;

#[test]
fn notation_table_for_a_quarter_turn_about_z() {
    // 90° about z: q = √2/2 + √2/2 k.
    let ex = find("axis-angle-to-quaternion", 1, "", |e| {
        e.given[0].values == [0.0, 0.0, 1.0] && e.given[1].values[1] == 90.0
    });
    for (answer, correct, code) in [
        ("√2/2 + √2/2 k", true, None),
        ("√2/2 + √2/2k", true, None),
        ("sqrt(2)/2 + sqrt(2)/2 k", true, None),
        ("1/√2 + 1/√2 k", true, None),
        ("0.7071 + 0.7071k", true, None),
        ("0.707 + 0.707k", true, None),
        ("(√2/2, [0, 0, √2/2])", true, None),
        ("(√2/2, (0, 0, √2/2))", true, None),
        ("[√2/2, 0, 0, √2/2]", true, None),
        ("√2/2 0 0 √2/2", true, None),
        ("-√2/2 - √2/2 k", true, None), // −q: the same rotation
        ("0.7 + 0.7k", false, Some("rounded-too-far")), // √2/2 to one decimal: beyond the tolerance
        ("k", false, Some("full-angle")), // cos 90°, sin 90°
        ("[0, 0, √2/2, √2/2]", false, Some("component-order")), // w last, but the order is w first
        ("cos(45°) + sin(45°)k", true, None),
        ("cos 45° + sin 45° k", true, None),
        ("cos(pi/4) + sin(pi/4)k", true, None),
        ("0,7071 + 0,7071k", true, None), // decimal commas, where no comma separates numbers
        ("(1 + k)/√2", true, None),
        ("cos(45) + sin(45)k", false, Some("degrees-as-radians")), // no unit: cos 45 rad
    ] {
        assert_eq!(verdict(&ex, answer), (correct, code), "{answer}");
    }
}

#[test]
fn notation_table_for_lists_in_stated_order() {
    // Level 3 states x, y, z, w for plain lists.
    let ex = find("axis-angle-to-quaternion", 3, "", |e| e.given[0].values == [1.0, 1.0, 1.0] && e.given[1].values[1] == 120.0);
    assert_eq!(ex.parts[0].order, "xyzw");
    // 120° about (1,1,1): q = 1/2 + 1/2 i + 1/2 j + 1/2 k, the same in either order; so find
    // one that is not symmetric.
    let ex = find("axis-angle-to-quaternion", 3, "", |e| e.given[0].values == [1.0, 1.0, 0.0] && e.given[1].values[1] == 90.0);
    // 90° about (1,1,0)/√2: q = √2/2 + ½ i + ½ j.
    for (answer, correct, code) in [
        ("[1/2, 1/2, 0, √2/2]", true, None),
        ("[0.5, 0.5, 0, 0.7071]", true, None),
        ("√2/2 + 1/2 i + 1/2 j", true, None),
        ("(√2/2, [1/2, 1/2, 0])", true, None),
        ("[√2/2, 1/2, 1/2, 0]", false, Some("component-order")),
        ("√2/2 + √2/2 i + √2/2 j", false, Some("unnormalized-axis")),
    ] {
        assert_eq!(verdict(&ex, answer), (correct, code), "{answer}");
    }
}

const H: f64 = std::f64::consts::FRAC_1_SQRT_2;

#[test]
fn notation_table_for_angles_vectors_and_matrices() {
    let ex = find("quaternion-to-axis-angle", 1, "", |e| close(&e.given[0].values, &[H, 0.0, 0.0, H]));
    for (angle, axis, correct) in [
        ("90°", "(0, 0, 1)", [true, true]),
        ("90deg", "[0, 0, 1]", [true, true]),
        ("90 DEG", "0 0 1", [true, true]),
        ("π/2", "(0, 0, 1)", [true, true]),
        ("pi/2 rad", "(0, 0, 1)", [true, true]),
        ("1.5708", "(0, 0, 1)", [true, true]),
        ("270°", "(0, 0, -1)", [true, true]),
        ("-90°", "(0, 0, −1)", [true, true]),
        ("90", "(0, 0, 1)", [false, true]),
        ("2acos(√2/2)", "(0, 0, 1)", [true, true]),
        ("2 arccos(0.7071)", "(0, 0, 1)", [true, true]),
        ("2·atan(1)", "[0, 0, 1]", [true, true]),
        ("90,0°", "(0, 0, 2)/2", [true, true]),
    ] {
        let v = check(&ex, &[angle, axis]).unwrap();
        assert_eq!([v[0].correct, v[1].correct], correct, "({angle}, {axis}): {v:?}");
    }
    let ex = find("to-matrix", 1, "", |e| close(&e.given[0].values, &[H, 0.0, 0.0, H]));
    for (answer, correct, code) in [
        ("0 -1 0; 1 0 0; 0 0 1", true, None),
        ("[[0, -1, 0], [1, 0, 0], [0, 0, 1]]", true, None),
        ("[0 -1 0] [1 0 0] [0 0 1]", true, None),
        ("0 -1 0\n1 0 0\n0 0 1", true, None),
        ("0 -1 0 0; 1 0 0 0; 0 0 1 0; 0 0 0 1", true, None),
        ("0 -1 0 0; 1 0 0 0; 0 0 1 0; 0 0 0 2", false, None),
        ("0 1 0; -1 0 0; 0 0 1", false, Some("transpose")),
    ] {
        assert_eq!(verdict(&ex, answer), (correct, code), "{answer}");
    }
    let ex = find("rotate-vector", 1, "", |e| {
        e.given[0].values == [0.0, 0.0, 1.0] && e.given[1].values[1] == 90.0 && e.given[2].values == [1.0, 0.0, 0.0]
    });
    for (answer, correct, code) in [
        ("(0, 1, 0)", true, None),
        ("0 1 0", true, None),
        ("[0, 1, 0]", true, None),
        ("(0, sin 90°, cos 90°)", true, None),
        ("(0, 2, 0)/2", true, None),
        ("(0, 0,5, 0)", false, None), // a decimal comma among separators: not read, see below
        ("(0, -1, 0)", false, Some("opposite-sense")), // −θ (also q⁻¹ p q: the same vector)
        ("(-1, 0, 0)", false, Some("full-angle")),
    ] {
        if answer.contains("0,5") {
            let e = check(&ex, &[answer]).unwrap_err();
            assert_eq!((e.position, e.reason()), (Some(5), Some(quatlab::parse::Reason::DecimalComma)), "{answer}: {e}");
            continue;
        }
        assert_eq!(verdict(&ex, answer), (correct, code), "{answer}");
    }
    let e = check(&ex, &["(0, 1"]).unwrap_err();
    assert_eq!((e.code, e.position), (ErrorCode::Parse, Some(5)), "an unclosed vector: {e}");
}

fn any_variant() -> impl Strategy<Value = (Kind, u32, u8, bool)> {
    (0usize..8, any::<u32>(), 1u8..=3, any::<bool>()).prop_map(|(k, seed, level, steps)| {
        let kind = Kind::ALL[k];
        (kind, seed, level, steps && kind == Kind::RotateVector)
    })
}

fn reads_or_fails_cleanly(ex: &Exercise, answers: &[&str]) -> std::result::Result<(), TestCaseError> {
    match check(ex, answers) {
        Ok(v) => prop_assert_eq!(v.len(), ex.parts.len()),
        Err(e) => {
            prop_assert_eq!(e.code, ErrorCode::Parse, "{}", e);
            prop_assert!(e.position.is_some(), "a parse error has a position");
        }
    }
    Ok(())
}

proptest! {
    // Time-bounded: a few hundred cases each keep the run to a second or two.
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn random_text_never_panics((kind, seed, level, steps) in any_variant(), a in any::<String>(), b in any::<String>(), c in any::<String>()) {
        let ex = Exercise::new(kind, seed, level, steps);
        reads_or_fails_cleanly(&ex, &[&a, &b, &c])?;
    }

    #[test]
    fn grammar_like_text_never_panics(
        (kind, seed, level, steps) in any_variant(),
        a in "[0-9.eE+\\-−*/()\\[\\],; \n√πpisqrtdegradijk°]{0,40}",
        b in "[0-9.+\\-/()\\[\\], √°ijk]{0,24}",
    ) {
        let ex = Exercise::new(kind, seed, level, steps);
        reads_or_fails_cleanly(&ex, &[&a, &b, &a])?;
    }

    #[test]
    fn random_answers_get_a_verdict((kind, seed, level, steps) in any_variant(), noise in prop::collection::vec(-1e3f64..1e3, 16), style in 0usize..6) {
        let ex = Exercise::new(kind, seed, level, steps);
        let answers: Vec<String> = ex.parts.iter().enumerate().map(|(k, p)| {
            let v: Vec<f64> = p.solution.iter().enumerate().map(|(i, x)| x + noise[(i + 3 * k) % 16] * f64::from(u8::from(style > 2))).collect();
            text(p, &v, style)
        }).collect();
        let refs: Vec<&str> = answers.iter().map(String::as_str).collect();
        let v = check(&ex, &refs);
        prop_assert!(v.is_ok(), "{:?}: {:?}", answers, v);
    }
}

#[test]
fn check_parts_names_the_part_that_cannot_be_read() {
    let ex = find("inverse", 1, "", |e| e.given[0].values == [1.0, 1.0, 0.0, 0.0]);
    let (part, e) = check_parts(&ex, &["1 - i", "√2 +", "(1 - i)/"]).unwrap_err();
    assert_eq!((part, e.code, e.position), (1, ErrorCode::Parse, Some(4)), "the first unreadable answer: {e}");
    assert_eq!(check(&ex, &["1 - i", "√2 +", "(1 - i)/"]).unwrap_err(), e, "check gives the same error");
    let (part, _) = check_parts(&ex, &["1 - i", "√2"]).unwrap_err();
    assert_eq!(part, 2, "a missing answer is empty, and cannot be read");
    assert_eq!(check_parts(&ex, &["1 - i", "√2", "(1 - i)/2"]).map(|v| v.len()), Ok(3));
}
