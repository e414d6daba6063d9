use super::*;
use proptest::prelude::*;
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, FRAC_PI_4};

fn n(text: &str) -> f64 {
    number(text).unwrap_or_else(|e| panic!("{text:?}: {e}"))
}

#[test]
fn notation_of_numbers() {
    let sqrt2 = 2f64.sqrt();
    for (text, value) in [
        ("0.5", 0.5),
        (".5", 0.5),
        ("1.", 1.0),
        ("1e-3", 1e-3),
        ("1E+3", 1e3),
        ("2.5e2", 250.0),
        ("1e−3", 1e-3),
        ("−0.5", -0.5),
        ("-0.5", -0.5),
        ("\u{2013}0.5", -0.5),
        ("1 \u{2013} 0.5", 0.5),
        ("1 \u{2010} 0.5", 0.5),
        ("1 \u{ff0d} 0.5", 0.5),
        ("+0.5", 0.5),
        ("--2", 2.0),
        ("1/2", 0.5),
        ("1 / 2", 0.5),
        ("3*4", 12.0),
        ("3×4", 12.0),
        ("3·4", 12.0),
        ("3÷4", 0.75),
        ("1 + 2 − 4", -1.0),
        ("2*-3", -6.0),
        ("(1 + 2) * 3", 9.0),
        ("π", PI),
        ("pi", PI),
        ("PI", PI),
        ("2π", 2.0 * PI),
        ("2 π", 2.0 * PI),
        ("2pi", 2.0 * PI),
        ("2π/3", 2.0 * PI / 3.0),
        ("1/2π", 1.0 / (2.0 * PI)),
        ("-π/4", -FRAC_PI_4),
        ("π/2", FRAC_PI_2),
        ("√2", sqrt2),
        ("√2/2", sqrt2 / 2.0),
        ("sqrt(2)/2", sqrt2 / 2.0),
        ("SQRT(2)/2", sqrt2 / 2.0),
        ("1/√2", 1.0 / sqrt2),
        ("√(1/2)", FRAC_1_SQRT_2),
        ("√ 2", sqrt2),
        ("2√3", 2.0 * 3f64.sqrt()),
        ("3√3", 3.0 * 3f64.sqrt()),
        ("√2π", sqrt2 * PI),
        ("√√16", 2.0),
        ("√1e4", 100.0),
        ("2(1+1)", 4.0),
        ("(1+1)(2)", 4.0),
        ("2sqrt(4)", 4.0),
        ("(1 + √5)/2", (1.0 + 5f64.sqrt()) / 2.0),
        ("  0.25  ", 0.25),
        ("0\u{a0}+\u{a0}1", 1.0),
        ("1e-400", 0.0),
        ("000.000", 0.0),
        ("-0", -0.0),
    ] {
        assert_eq!(n(text).to_bits(), value.to_bits(), "{text:?}");
    }
}

#[test]
fn notation_of_angles() {
    for (text, default, radians, unit, value) in [
        ("90°", AngleUnit::Radians, FRAC_PI_2, AngleUnit::Degrees, 90.0),
        ("90 °", AngleUnit::Radians, FRAC_PI_2, AngleUnit::Degrees, 90.0),
        ("90deg", AngleUnit::Radians, FRAC_PI_2, AngleUnit::Degrees, 90.0),
        ("90 DEG", AngleUnit::Radians, FRAC_PI_2, AngleUnit::Degrees, 90.0),
        ("90", AngleUnit::Degrees, FRAC_PI_2, AngleUnit::Degrees, 90.0),
        ("-45deg", AngleUnit::Radians, -FRAC_PI_4, AngleUnit::Degrees, -45.0),
        ("1.57 rad", AngleUnit::Degrees, 1.57, AngleUnit::Radians, 1.57),
        ("1.57rad", AngleUnit::Degrees, 1.57, AngleUnit::Radians, 1.57),
        ("π/2", AngleUnit::Radians, FRAC_PI_2, AngleUnit::Radians, FRAC_PI_2),
        ("π/2 rad", AngleUnit::Degrees, FRAC_PI_2, AngleUnit::Radians, FRAC_PI_2),
        ("2πrad", AngleUnit::Degrees, 2.0 * PI, AngleUnit::Radians, 2.0 * PI),
        ("180/2 deg", AngleUnit::Radians, FRAC_PI_2, AngleUnit::Degrees, 90.0),
    ] {
        let a = angle(text, default).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert_eq!(a.unit, unit, "{text:?}");
        assert_eq!(a.value, value, "{text:?}");
        assert!((a.radians - radians).abs() < 1e-15, "{text:?}: {} vs {radians}", a.radians);
    }
    assert_eq!(angle("90deg", AngleUnit::Radians).map(|a| a.radians), Ok(90.0 * PI / 180.0));
}

#[test]
fn notation_of_lists_and_vectors() {
    let h = 1.0 / 2f64.sqrt();
    let r2 = 2f64.sqrt() / 2.0;
    for (text, values) in [
        ("0 0 1", vec![0.0, 0.0, 1.0]),
        ("0, 0, 1", vec![0.0, 0.0, 1.0]),
        ("0,0,1", vec![0.0, 0.0, 1.0]),
        ("[0, 0, 1]", vec![0.0, 0.0, 1.0]),
        ("[0 0 1]", vec![0.0, 0.0, 1.0]),
        (" ( 0 , 0 , 1 ) ", vec![0.0, 0.0, 1.0]),
        ("(1/√2, 0, 1/√2)", vec![h, 0.0, h]),
        ("(1/√2) 0 (1/√2)", vec![h, 0.0, h]),
        ("√2/2 0 √2/2", vec![r2, 0.0, r2]),
        ("1 / 2, 3", vec![0.5, 3.0]),
        ("-1 -2 −3", vec![-1.0, -2.0, -3.0]),
        ("0\t0\n1", vec![0.0, 0.0, 1.0]),
        ("5", vec![5.0]),
    ] {
        assert_eq!(list(text), Ok(values.clone()), "{text:?}");
        assert_eq!(list_of(text, values.len(), "the list"), Ok(values), "{text:?}");
    }
    assert_eq!(vector("(1/√2, 0, 1/√2)"), Ok(DVec3::new(h, 0.0, h)));
    assert_eq!(list_at_most("1 2 3", 3), Ok(vec![1.0, 2.0, 3.0]));
    assert!(list_at_most("1 2 3 4", 3).is_err());
}

fn q(w: f64, x: f64, y: f64, z: f64) -> DQuat {
    DQuat::from_xyzw(x, y, z, w)
}

#[test]
fn a_scaled_quaternion_in_parentheses() {
    let r2 = 2f64.sqrt() / 2.0;
    let wxyz = ComponentOrder::Wxyz;
    for (text, expected) in [
        ("(1 + i + j + k)/2", q(0.5, 0.5, 0.5, 0.5)),
        ("(1+i+j+k) / 2", q(0.5, 0.5, 0.5, 0.5)),
        ("1/2 (1 + i + j + k)", q(0.5, 0.5, 0.5, 0.5)),
        ("0.5(1 - j)", q(0.5, 0.0, -0.5, 0.0)),
        ("(√2/2)(1 + k)", q(r2, 0.0, 0.0, r2)),
        ("√2/2 · (1 + k)", q(r2, 0.0, 0.0, r2)),
        ("2*(i)", q(0.0, 2.0, 0.0, 0.0)),
        ("(1 − i)/√2", q(r2, -r2, 0.0, 0.0)),
        ("-(1 + i)/2", q(-0.5, -0.5, 0.0, 0.0)),
        ("((1 + i)/2)", q(0.5, 0.5, 0.0, 0.0)),
        ("√3/2 + k/2", q(3f64.sqrt() / 2.0, 0.0, 0.0, 0.5)),
        ("-k/2 + 2i/3", q(0.0, 2.0 / 3.0, 0.0, -0.5)),
        ("1/2 - j / 2", q(0.5, 0.0, -0.5, 0.0)),
        ("√2/2 i/2", q(0.0, r2 / 2.0, 0.0, 0.0)),
        ("(1 + i + i)/2", q(0.5, 1.0, 0.0, 0.0)),
    ] {
        let got = quaternion(text, wxyz).unwrap_or_else(|e| panic!("{text:?}: {}", e.message()));
        assert!(got.abs_diff_eq(expected, 1e-15), "{text:?}: {got:?}");
    }
    // Not scaled groups: a list, and the (s, [v]) form, read as before.
    assert_eq!(quaternion("(1, [0, 0, 0])", wxyz), Ok(DQuat::IDENTITY));
    assert_eq!(quaternion("(0.5) 0 0 1", wxyz).map(|q| q.w), Ok(0.5));
    for (text, position) in [("(1 + i)/0", 8), ("(1 + i)/", 8), ("(1 + i) 2", 8), ("k/0", 2), ("k/", 2), ("k/2/", 4)] {
        let e = quaternion(text, wxyz).expect_err(text);
        assert_eq!((e.code, e.position), (ErrorCode::Parse, Some(position)), "{text:?}: {}", e.message());
    }
}

#[test]
fn notation_of_quaternions() {
    let r2 = 2f64.sqrt() / 2.0;
    for (text, value) in [
        ("0.5 + 0.5i - 0.5j + 0.5k", q(0.5, 0.5, -0.5, 0.5)),
        ("0.5+0.5i-0.5j+0.5k", q(0.5, 0.5, -0.5, 0.5)),
        ("0.5k + 0.5 − 0.5j + 0.5i", q(0.5, 0.5, -0.5, 0.5)),
        ("i", q(0.0, 1.0, 0.0, 0.0)),
        ("-k", q(0.0, 0.0, 0.0, -1.0)),
        ("1 - k", q(1.0, 0.0, 0.0, -1.0)),
        ("√2/2 + √2/2 k", q(r2, 0.0, 0.0, r2)),
        ("√2/2 + √2/2k", q(r2, 0.0, 0.0, r2)),
        ("(√2/2)i", q(0.0, r2, 0.0, 0.0)),
        ("0.5*i + 0.5 * j", q(0.0, 0.5, 0.5, 0.0)),
        ("2πj", q(0.0, 0.0, 2.0 * PI, 0.0)),
        ("pii", q(0.0, PI, 0.0, 0.0)),
        ("1 + -2i", q(1.0, -2.0, 0.0, 0.0)),
        ("3", q(3.0, 0.0, 0.0, 0.0)),
        ("√2 / 2", q(r2, 0.0, 0.0, 0.0)),
        ("1e-3i", q(0.0, 1e-3, 0.0, 0.0)),
        ("(1 + i)", q(1.0, 1.0, 0.0, 0.0)),
        ("(0.5, [0.5, -0.5, 0.5])", q(0.5, 0.5, -0.5, 0.5)),
        ("(0.5, (0.5, -0.5, 0.5))", q(0.5, 0.5, -0.5, 0.5)),
        ("(0.5, [0.5 -0.5 0.5])", q(0.5, 0.5, -0.5, 0.5)),
        ("0.5, [0.5, -0.5, 0.5]", q(0.5, 0.5, -0.5, 0.5)),
        ("1 0 0 0", q(1.0, 0.0, 0.0, 0.0)),
        ("[1, 2, 3, 4]", q(1.0, 2.0, 3.0, 4.0)),
        ("(√2/2, 0, 0, √2/2)", q(r2, 0.0, 0.0, r2)),
    ] {
        let got = quaternion(text, ComponentOrder::Wxyz).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert_eq!(got, value, "{text:?}");
    }
    assert_eq!(quaternion("1 + 2", ComponentOrder::Wxyz), Ok(q(3.0, 0.0, 0.0, 0.0)), "terms add up");
    assert_eq!(quaternion("1 2 3 4", ComponentOrder::Xyzw), Ok(q(4.0, 1.0, 2.0, 3.0)));
    assert_eq!(quaternion("0.5 + 0.5i", ComponentOrder::Xyzw), Ok(q(0.5, 0.5, 0.0, 0.0)));
}

#[test]
fn notation_of_matrices() {
    let id3 = vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
    for text in [
        "[[1,0,0],[0,1,0],[0,0,1]]",
        "[[1, 0, 0], [0, 1, 0], [0, 0, 1]]",
        "[[1, 0, 0],\n [0, 1, 0],\n [0, 0, 1]]",
        "[[1. 0. 0.]\n [0. 1. 0.]\n [0. 0. 1.]]",
        "((1,0,0),(0,1,0),(0,0,1))",
        "[1 0 0] [0 1 0] [0 0 1]",
        "1 0 0; 0 1 0; 0 0 1",
        "[1 0 0; 0 1 0; 0 0 1]",
        "1, 0, 0; 0, 1, 0; 0, 0, 1",
        "1 0 0\n0 1 0\n0 0 1\n",
        "1 0 0\r\n0 1 0\r\n0 0 1",
        "1 0 0 0 1 0 0 0 1",
        "[1, 0, 0, 0, 1, 0, 0, 0, 1]",
    ] {
        assert_eq!(matrix(text, 3), Ok(id3.clone()), "{text:?}");
    }
    let m = matrix("1 2 3 4; 5 6 7 8; 9 10 11 12; 13 14 15 16", 4).unwrap_or_default();
    assert_eq!(m, (1..=16).map(f64::from).collect::<Vec<_>>(), "row-major as written");
    assert_eq!(matrix("1", 2).map_err(|e| e.code), Err(ErrorCode::OutOfRange));
}

/// (text, position, a word of the message)
fn expect_error(result: Result<impl std::fmt::Debug>, text: &str, position: usize, word: &str) {
    match result {
        Ok(v) => panic!("{text:?} read as {v:?}"),
        Err(e) => {
            assert_eq!(e.code, ErrorCode::Parse, "{text:?}");
            assert_eq!(e.position, Some(position), "{text:?}: {}", e.message());
            assert!(e.message().contains(word), "{text:?}: {:?} lacks {word:?}", e.message());
            assert!(e.message().contains(&format!("column {}", position + 1)), "{text:?}: {}", e.message());
        }
    }
}

#[test]
fn errors_name_the_position() {
    for (text, position, word) in [
        ("1 +", 3, "expected a number"),
        ("(1", 2, "\")\" to close"),
        ("1/0", 2, "division by zero"),
        ("1/(1-1)", 2, "division by zero"),
        ("abc", 0, "\"abc\""),
        ("√", 1, "end of text"),
        ("√-1", 1, "expected a number"),
        ("√(0-1)", 0, "negative"),
        ("1..2", 2, "\".\""),
        ("1 2", 2, "expected an operator"),
        ("π2", 1, "\"2\""),
        ("", 0, "end of text"),
        (".", 0, "expected a number"),
        ("1e", 1, "\"e\""),
        ("1e400", 0, "too large"),
        ("1e308*10", 5, "too large"),
        ("sqrt 2", 5, "after sqrt"),
        ("1)", 1, "\")\""),
        ("1\u{200b}", 1, "U+200B"),
        ("1 º", 2, "U+00BA"),
    ] {
        expect_error(number(text), text, position, word);
    }
    for text in ["90 degrees?", "90 degrees", "90 radian"] {
        expect_error(angle(text, AngleUnit::Radians), text, 3, "expected a unit");
    }
    expect_error(angle("90 deg?", AngleUnit::Radians), "90 deg?", 6, "expected the end");
    expect_error(angle("90 deg 5", AngleUnit::Radians), "", 7, "expected the end");
    // A word that is no number is named, not counted as one.
    expect_error(vector("1 2 3 x"), "1 2 3 x", 6, "\"x\"");
    expect_error(vector("1, 2, 3, 🙂"), "1, 2, 3, 🙂", 9, "🙂");
    for (text, position, word) in [
        ("0.5 + 0.5q", 9, "expected i, j, k"),
        ("2ij", 2, "expected an operator or the end"),
        ("1 +", 3, "a number or i, j, k"),
        ("(0.5, [1, 2])", 11, "expected 3 numbers for the vector part, got 2"),
        ("1 2 3", 5, "expected 4 numbers for the quaternion, got 3"),
        ("1, 2, 3, 4, 5", 12, "extra from column 13"),
        ("[1, 2, 3, 4", 11, "\"]\" to close the \"[\" at column 1"),
        ("(1, 2, 3, 4]", 11, "\")\" to close"),
    ] {
        expect_error(quaternion(text, ComponentOrder::Wxyz), text, position, word);
    }
    for (text, position, word) in [
        ("1 / 2 0", 6, "expected 3 numbers for the vector, got 4 (extra from column 7) — separate numbers with commas"),
        ("1 / 2", 2, "expected a number — separate numbers with commas"),
        ("(1 + 2) 0 0", 8, "got 5 (extra from column 9) — separate numbers with commas"),
        ("1 2", 3, "got 2 (missing at column 4)"),
        ("[1 2]", 4, "missing at column 5"),
        ("1 2 3 4", 6, "got 4"),
        ("1,,2", 2, "expected a number"),
        ("1, 2, 3,", 8, "nothing stands between these commas"),
        ("0, 0 1, 2", 5, "expected an operator or \",\""),
        ("[0, 0, 1", 8, "\"]\" to close"),
        ("[[0, 0, 1]]", 1, "\"[\""),
    ] {
        expect_error(vector(text), text, position, word);
    }
    assert!(!vector("1 2 3 4").unwrap_err().message().contains("commas"), "no hint without operators");
    expect_error(list(""), "", 0, "expected a number");
    expect_error(list("[]"), "[]", 1, "expected a number");
    for (text, position, word) in [
        ("1 0 0; 0 1; 0 0 1", 10, "expected 3 numbers for row 2, got 2"),
        ("[[1,0,0],[0,1,0,5],[0,0,1]]", 16, "row 2"),
        ("1 0 0; 0 1 0", 12, "expected 3 rows for a 3×3 matrix, got 2"),
        ("1 0 0; 0 1 0; 0 0 1; 0 0 0", 21, "got 4 (extra from column 22)"),
        ("1 0 0 0 1 0 0 0", 15, "expected 9 numbers for a 3×3 matrix, got 8"),
        ("[[1,0,0],[0,1,0],[0,0,x]]", 22, "\"x\""),
    ] {
        expect_error(matrix(text, 3), text, position, word);
    }
}

#[test]
fn nesting_is_bounded() {
    let nested = |d: usize| format!("{}1{}", "(".repeat(d), ")".repeat(d));
    assert_eq!(number(&nested(MAX_DEPTH)), Ok(1.0));
    expect_error(number(&nested(MAX_DEPTH + 1)), "65 levels", MAX_DEPTH, &format!("at most {MAX_DEPTH} levels"));
    assert_eq!(number(&format!("{}16", "√".repeat(MAX_DEPTH))).map(|v| v > 0.0), Ok(true));
    assert!(number(&format!("{}16", "√".repeat(MAX_DEPTH + 1))).is_err());
    for text in ["(".repeat(100_000), "√".repeat(100_000), format!("{}1", "-".repeat(100_000)), "[".repeat(50_000)] {
        let r = number(&text);
        assert!(r.is_ok() || r.as_ref().is_err_and(|e| e.code == ErrorCode::Parse));
        let _ = quaternion(&text, ComponentOrder::Wxyz);
        let _ = matrix(&text, 4);
    }
    assert_eq!(number(&format!("{}1", "-".repeat(100_001))), Ok(-1.0));
    for text in [format!("{}1", "sin ".repeat(100_000)), format!("{}0", "acos(".repeat(100_000))] {
        let e = angle(&text, AngleUnit::Radians).expect_err("too deep");
        assert_eq!(e.reason(), Some(Reason::TooDeep), "{}", e.message());
    }
}

#[test]
fn notation_of_functions_with_exact_values() {
    let (h, r3) = (FRAC_1_SQRT_2, 3f64.sqrt());
    for (text, value) in [
        ("sin(30°)", 0.5),
        ("sin 30°", 0.5),
        ("sin30°", 0.5),
        ("SIN(30 DEG)", 0.5),
        ("sin(π/6)", 0.5),
        ("cos(60°)", 0.5),
        ("cos(pi/3)", 0.5),
        ("cos(90°)", 0.0),
        ("cos(π/2)", 0.0),
        ("cos 180°", -1.0),
        ("cos(π rad)", -1.0),
        ("sin(-30°)", -0.5),
        ("sin -30°", -0.5),
        ("-sin 30°", -0.5),
        ("cos(45°)", h),
        ("sin(45°)", h),
        ("sin(π/4)", h),
        ("cos(pi/4)", h),
        ("cos 30°", r3 / 2.0),
        ("sin(60°)", r3 / 2.0),
        ("tan(45°)", 1.0),
        ("tan 60°", r3),
        ("tan(-45°)", -1.0),
        ("tan(0)", 0.0),
        ("2sin(30°)", 1.0),
        ("2 cos 60°", 1.0),
        ("sin(30°)/2", 0.25),
        ("sin 30° + 1", 1.5),
        ("sin 30° - cos 60°", 0.0),
        ("(sin 30°)/2", 0.25),
        ("sin(1)", 1f64.sin()),
        ("cos 1.5", 1.5f64.cos()),
        ("sin 2π", 0.0),
        ("cos(acos(0.25))", 0.25f64.acos().cos()),
        ("0,5", 0.5),
        ("-0,25", -0.25),
        ("1,5e2", 150.0),
        ("(0,5 + 1)", 1.5),
    ] {
        assert_eq!(n(text).to_bits(), value.to_bits(), "{text:?}: {}", n(text));
    }
}

#[test]
fn inverse_functions_give_angles_in_radians() {
    for (text, radians) in [
        ("acos(0.5)", 0.5f64.acos()),
        ("arccos(0.5)", 0.5f64.acos()),
        ("2acos(√2/2)", FRAC_PI_2),
        ("2 arccos(0,7071)", 2.0 * 0.7071f64.acos()),
        ("asin(1)", FRAC_PI_2),
        ("arcsin 1", FRAC_PI_2),
        ("atan(1)", FRAC_PI_4),
        ("ARCTAN(1) + atan(1)", FRAC_PI_2),
        ("2atan(1) rad", FRAC_PI_2),
        ("2atan(1)rad", FRAC_PI_2),
    ] {
        for default in [AngleUnit::Radians, AngleUnit::Degrees] {
            let a = angle(text, default).unwrap_or_else(|e| panic!("{text:?}: {e}"));
            assert_eq!((a.radians, a.value, a.unit), (radians, radians, AngleUnit::Radians), "{text:?}");
        }
    }
    let a = angle("22,5°", AngleUnit::Radians).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!((a.value, a.unit), (22.5, AngleUnit::Degrees), "a decimal comma in an angle");
}

#[test]
fn notation_of_trigonometric_quaternions_and_scaled_vectors() {
    let (h, r3) = (FRAC_1_SQRT_2, 1.0 / 3f64.sqrt());
    for (text, value) in [
        ("cos(45°) - sin(45°)j", q(h, 0.0, -h, 0.0)),
        ("cos(pi/4) - sin(pi/4)j", q(h, 0.0, -h, 0.0)),
        ("cos 45° + sin 45° k", q(h, 0.0, 0.0, h)),
        ("cos(30°) + sin(30°)i", q(3f64.sqrt() / 2.0, 0.5, 0.0, 0.0)),
        ("cos(60°) + sin(60°)·k", q(0.5, 0.0, 0.0, 3f64.sqrt() / 2.0)),
        ("sin(30°) + sin(30°)i + sin(30°)j + sin(30°)k", q(0.5, 0.5, 0.5, 0.5)),
        ("0,7071 - 0,7071j", q(0.7071, 0.0, -0.7071, 0.0)),
        ("0,5 + 0,5i + 0,5j + 0,5k", q(0.5, 0.5, 0.5, 0.5)),
        ("(1, 1, 1, 1)/2", q(0.5, 0.5, 0.5, 0.5)),
        ("[1, 0, 0, 1]/√2", q(1.0 / 2f64.sqrt(), 0.0, 0.0, 1.0 / 2f64.sqrt())),
        ("(cos 45°, [0, 0, sin 45°])", q(h, 0.0, 0.0, h)),
    ] {
        let got = quaternion(text, ComponentOrder::Wxyz).unwrap_or_else(|e| panic!("{text:?}: {e}"));
        assert_eq!(got, value, "{text:?}");
    }
    for (text, value) in [
        ("(1, -1, 1)/√3", DVec3::new(r3, -r3, r3)),
        ("(1, -1, 1) / sqrt(3)", DVec3::new(r3, -r3, r3)),
        ("[1, 1, 0]/√2", DVec3::new(1.0 / 2f64.sqrt(), 1.0 / 2f64.sqrt(), 0.0)),
        ("(1,2,2)/3", DVec3::new(1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0)),
        ("1/√3 (1, -1, 1)", DVec3::new(r3, -r3, r3)),
        ("(1/√3)(1, -1, 1)", DVec3::new(r3, -r3, r3)),
        ("2·(0.5, 0, 0)", DVec3::new(1.0, 0.0, 0.0)),
        ("-(1, 0, 0)", DVec3::new(-1.0, 0.0, 0.0)),
        ("(2, 0, 0)*0.5", DVec3::new(1.0, 0.0, 0.0)),
        ("((3, 0, 4)/5)", DVec3::new(0.6, 0.0, 0.8)),
        ("(sin 30°, cos 60°, cos(90°))", DVec3::new(0.5, 0.5, 0.0)),
        ("0,0,1", DVec3::new(0.0, 0.0, 1.0)),
    ] {
        assert_eq!(vector(text), Ok(value), "{text:?}");
    }
}

/// (text, position, reason)
fn expect_reason(result: Result<impl std::fmt::Debug>, text: &str, position: usize, reason: Reason) {
    match result {
        Ok(v) => panic!("{text:?} read as {v:?}"),
        Err(e) => {
            assert_eq!((e.code, e.position, e.reason()), (ErrorCode::Parse, Some(position), Some(reason)), "{text:?}: {}", e.message());
            assert!(e.message().contains(&format!("column {}", position + 1)), "{text:?}: {}", e.message());
        }
    }
}

#[test]
fn every_parse_error_has_a_reason() {
    use Reason::*;
    for (text, position, reason) in [
        ("cos(", 4, UnexpectedEnd),
        ("cos 45°)", 7, UnexpectedCharacter),
        ("sin()", 4, UnexpectedCharacter),
        ("cos(45°", 7, Unclosed),
        ("cos π/4", 5, NeedsParentheses),
        ("sin 30° * 2", 8, NeedsParentheses),
        ("sqrt 2", 5, NeedsParentheses),
        ("tan(90°)", 0, OutOfDomain),
        ("2 tan 270°", 2, OutOfDomain),
        ("acos(0.5)", 0, MisplacedAngle),
        ("sinh(1)", 3, UnknownWord),
        ("abc", 0, UnknownWord),
        ("1 +", 3, UnexpectedEnd),
        ("1 +  ", 3, UnexpectedEnd),
        ("", 0, Empty),
        ("   ", 3, Empty),
        ("1/0", 2, DivisionByZero),
        ("√(0-1)", 0, NegativeRoot),
        ("1e400", 0, TooLarge),
        ("0,5, 1", 3, UnexpectedCharacter),
        ("1 #", 2, UnexpectedCharacter),
    ] {
        expect_reason(number(text), text, position, reason);
    }
    for (text, position, reason) in [
        ("asin(2)", 0, OutOfDomain),
        ("acos(0.5)°", 9, MisplacedAngle),
        ("2 acos(0.5) deg", 12, MisplacedAngle),
        ("sin(90°/3)", 7, Unclosed),
        ("45Â°", 2, Encoding),
        ("90 degrees", 3, UnknownWord),
    ] {
        expect_reason(angle(text, AngleUnit::Degrees), text, position, reason);
    }
    assert!(angle("45Â°", AngleUnit::Degrees).is_err_and(|e| e.message().contains("<meta charset=\"utf-8\">")));
    for (text, position, reason) in [
        ("(0,5, 1)", 2, DecimalComma),
        ("0,7071, 0, 0,7071", 1, DecimalComma),
        ("(1, -1, 1)/0", 11, DivisionByZero),
        ("(1, -1, 1)/", 11, UnexpectedEnd),
        ("(1, -1, 1) 3", 11, UnexpectedCharacter),
        ("(1, 0, 0)/1e-320", 10, TooLarge),
        ("(acos(1), 0, 0)", 1, MisplacedAngle),
        ("1 / 2 0", 6, SpacesInList),
        ("1 / 2", 2, SpacesInList),
        ("[1, 2", 5, Unclosed),
        ("√2/2 + √2/2k", 7, QuaternionForVector),
        ("(0.5, 0.5i, 0)", 9, QuaternionForVector),
        ("(0, 1,, 0)", 6, MissingNumber),
        ("(1, 2, 3,)", 9, MissingNumber),
        ("1, , 2, 3", 3, MissingNumber),
        ("(, 1, 2)", 1, MissingNumber),
        ("0.7071 +", 8, UnexpectedEnd),
        ("(0.7071 0 -)", 11, UnexpectedEnd),
        ("", 0, Empty),
        ("  ", 2, Empty),
    ] {
        expect_reason(vector(text), text, position, reason);
    }
    for (text, position, reason) in [
        ("(1 + i)(1 + j)", 7, QuaternionProduct),
        ("1/(1 + i)", 2, RealOnly),
        ("0,5, 0,5, 0,5, 0,5", 1, DecimalComma),
        ("cos(45°) - sin(45°)q", 19, UnknownWord),
        ("(1 + i)/0", 8, DivisionByZero),
    ] {
        expect_reason(quaternion(text, ComponentOrder::Wxyz), text, position, reason);
    }
    let counts = |r: Result<Vec<f64>>| r.map_err(|e| (e.reason(), e.counts()));
    assert_eq!(counts(list_of("1, 2, 3, 4", 3, "the vector")), Err((Some(QuaternionForVector), Some((3, 4)))));
    assert_eq!(counts(list_of("1 2", 3, "the axis")), Err((Some(WrongCount), Some((3, 2)))));
    assert_eq!(counts(read("1, 2, 3", Form::Quaternion(ComponentOrder::Wxyz))), Err((Some(VectorForQuaternion), Some((4, 3)))));
    assert_eq!(counts(matrix("1 0 0; 0 1 0", 3)), Err((Some(WrongCount), Some((3, 2)))));
}

#[test]
fn reasons_have_distinct_stable_names() {
    for (k, r) in Reason::ALL.iter().enumerate() {
        assert_eq!(*r as usize, k, "in order");
        assert!(Reason::ALL.iter().filter(|o| o.name() == r.name()).count() == 1, "{}", r.name());
    }
    assert_eq!((Reason::UnexpectedEnd.name(), Reason::WrongCount.name()), ("unexpected-end", "wrong-count"));
}

#[test]
fn decimals_round_correctly() {
    for text in [
        "1.7976931348623157e308",
        "1.7976931348623158e308",
        "2.2250738585072014e-308",
        "2.2250738585072011e-308",
        "4.9406564584124654e-324",
        "2.4703282292062328e-324",
        "2.4703282292062327e-324",
        "9007199254740993",
        "9007199254740992.000000000000000000001",
        "123456789012345678901234567890",
        "0.1",
        "0.30000000000000004",
        "1e23",
        "8.98846567431158e307",
        "2.225073858507201136057409796709131975934819546351645648e-308",
    ] {
        let expected: f64 = text.parse().unwrap_or(f64::NAN);
        assert_eq!(n(text).to_bits(), expected.to_bits(), "{text}");
    }
    expect_error(number("1.7976931348623159e308"), "max + ulp/2", 0, "too large");
    let long = format!("0.{}1e1000", "0".repeat(999));
    assert_eq!(n(&long), 1.0, "leading zeros of any length are exact");
    let many = format!("1.{}1", "0".repeat(2000));
    assert_eq!(n(&many), 1.0, "digits past the kept ones still round");
    let halfway = format!("9007199254740993{}", "0".repeat(900));
    assert_eq!(n(&format!("{halfway}e-900")), 9007199254740992.0, "tie to even");
    assert_eq!(n(&format!("{halfway}1e-901")), 9007199254740994.0, "a distant digit breaks the tie");
}

#[test]
fn errors_have_positions_only_when_about_text() {
    let e = Error::new(ErrorCode::ZeroAxis, "no axis");
    assert_eq!(e.position, None);
    let p = Error::parse_at(3, "here");
    assert_eq!((p.code, p.position, p.message()), (ErrorCode::Parse, Some(3), "here".into()));
}

/// Checks one outcome of property (a): Ok, or a Parse error inside the text.
fn well_behaved<T>(text: &str, r: Result<T>) -> std::result::Result<(), TestCaseError> {
    if let Err(e) = r {
        prop_assert_eq!(e.code, ErrorCode::Parse, "{:?}: {}", text, e);
        let len = text.chars().count();
        prop_assert!(e.position.is_some_and(|p| p <= len), "{:?}: position {:?} > {}", text, e.position, len);
        prop_assert!(e.reason().is_some(), "{:?}: a reason for {}", text, e);
    }
    Ok(())
}

fn all_readers(text: &str) -> std::result::Result<(), TestCaseError> {
    well_behaved(text, number(text))?;
    well_behaved(text, angle(text, AngleUnit::Degrees))?;
    well_behaved(text, list(text))?;
    well_behaved(text, list_of(text, 3, "the axis"))?;
    well_behaved(text, vector(text))?;
    well_behaved(text, quaternion(text, ComponentOrder::Wxyz))?;
    well_behaved(text, quaternion(text, ComponentOrder::Xyzw))?;
    well_behaved(text, matrix(text, 3))?;
    well_behaved(text, matrix(text, 4))
}

fn hamilton_text(v: [f64; 4], signs: bool) -> String {
    let term = |c: f64, unit: &str| {
        if signs && c.is_sign_negative() {
            format!(" - {}{unit}", -c)
        } else {
            format!(" + {c}{unit}")
        }
    };
    format!("{}{}{}{}", v[0], term(v[1], "i"), term(v[2], "j"), term(v[3], "k"))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn any_text_reads_or_fails_cleanly(text in any::<String>()) {
        all_readers(&text)?;
    }

    #[test]
    fn grammar_like_text_reads_or_fails_cleanly(
        text in "[0-9.eE+\\-−*/×·÷()\\[\\],; \n√πpisqrtdegradijk°cosntahÂ]{0,40}"
    ) {
        all_readers(&text)?;
    }

    #[test]
    fn rust_formatting_reads_back_exactly(x in any::<f64>().prop_filter("finite", |x| x.is_finite())) {
        for text in [format!("{x}"), format!("{x:e}"), format!("{x:E}"), format!("{x:?}")] {
            prop_assert_eq!(number(&text).map(f64::to_bits), Ok(x.to_bits()), "{}", text);
        }
    }

    #[test]
    fn decimals_match_std(digits in "[0-9]{1,40}", point in 0usize..40, exp in -400i32..400) {
        let cut = point.min(digits.len());
        let text = format!("{}.{}e{exp}", &digits[..cut], &digits[cut..]);
        let expected: f64 = text.parse().unwrap_or(f64::NAN);
        match number(&text) {
            Ok(v) => prop_assert_eq!(v.to_bits(), expected.to_bits(), "{}", text),
            Err(_) => prop_assert!(expected.is_infinite(), "{}", text),
        }
    }

    #[test]
    fn sin_and_cos_of_angles_written_as_text(d in -720.0f64..720.0, x in -10.0f64..10.0) {
        for (unit, radians) in [("°", d.to_radians()), (" deg", d.to_radians()), ("", x), (" rad", x)] {
            let v = if unit.is_empty() || unit == " rad" { x } else { d };
            let (c, s) = (number(&format!("cos({v}{unit})")), number(&format!("sin {v}{unit}")));
            prop_assert!(c.is_ok() && s.is_ok(), "{} {}: {:?} {:?}", v, unit, c, s);
            let (c, s) = (c.unwrap_or_default(), s.unwrap_or_default());
            prop_assert!((c * c + s * s - 1.0).abs() <= 4e-15, "cos² + sin² of {}{}: {}", v, unit, c * c + s * s);
            prop_assert!((c - radians.cos()).abs() <= 1e-14 && (s - radians.sin()).abs() <= 1e-14, "{}{}", v, unit);
        }
        // The rotation by d about z, as students write it, is a unit quaternion.
        let q = quaternion(&format!("cos({}°) + sin({}°)k", d / 2.0, d / 2.0), ComponentOrder::Wxyz);
        prop_assert!(q.is_ok_and(|q| (q.length() - 1.0).abs() <= 4e-15));
    }

    #[test]
    fn inverse_functions_undo_the_functions(d in -89.0f64..89.0, x in -1.0f64..=1.0) {
        for (name, expected) in [("asin", x.asin()), ("acos", x.acos()), ("atan", x.atan())] {
            let a = angle(&format!("{name}({x})"), AngleUnit::Radians);
            prop_assert!(a.as_ref().is_ok_and(|a| (a.radians - expected).abs() <= 4e-16 * expected.abs().max(1.0)), "{}({}): {:?}", name, x, a);
        }
        let a = angle(&format!("asin(sin({d}°))"), AngleUnit::Degrees);
        prop_assert!(a.is_ok_and(|a| (a.radians - d.to_radians()).abs() <= 1e-14 && a.unit == AngleUnit::Radians), "{}", d);
        let a = angle(&format!("2 atan(tan {}°)", d / 2.0), AngleUnit::Degrees);
        prop_assert!(a.is_ok_and(|a| (a.radians - d.to_radians()).abs() <= 1e-14), "{}", d);
    }

    #[test]
    fn scaled_vectors_and_decimal_commas_read_as_the_plain_ones(v in prop::array::uniform3(-1e3f64..1e3), k in 1e-3f64..1e3, int in 0u32..1000, frac in "[0-9]{1,8}") {
        let text = format!("({}, {}, {})/{k}", v[0], v[1], v[2]);
        let got = vector(&text);
        prop_assert!(got.is_ok(), "{}: {:?}", text, got);
        let expected = DVec3::from_array(v) / k;
        prop_assert!((got.unwrap_or_default() - expected).length() <= 1e-15 * expected.length().max(1.0), "{}", text);
        prop_assert_eq!(number(&format!("{int},{frac}")), number(&format!("{int}.{frac}")));
        prop_assert_eq!(number(&format!("-{int},{frac}i")).is_err(), true, "no unit in a number");
        let hamilton = format!("{int},{frac} - {int},{frac}k");
        let point = format!("{int}.{frac} - {int}.{frac}k");
        prop_assert_eq!(quaternion(&hamilton, ComponentOrder::Wxyz), quaternion(&point, ComponentOrder::Wxyz));
    }

    #[test]
    fn quaternions_read_back_in_every_notation(v in prop::array::uniform4(-1e3f64..1e3)) {
        let expected = q(v[0], v[1], v[2], v[3]);
        let wxyz = format!("{}, {}, {}, {}", v[0], v[1], v[2], v[3]);
        for (text, order) in [
            (hamilton_text(v, false), ComponentOrder::Wxyz),
            (hamilton_text(v, true), ComponentOrder::Wxyz),
            (format!("{}k + {}j + {}i + {}", v[3], v[2], v[1], v[0]), ComponentOrder::Xyzw),
            (format!("({}, [{}, {}, {}])", v[0], v[1], v[2], v[3]), ComponentOrder::Xyzw),
            (format!("({:e}, ({:e}, {:e}, {:e}))", v[0], v[1], v[2], v[3]), ComponentOrder::Wxyz),
            (wxyz.clone(), ComponentOrder::Wxyz),
            (format!("[{wxyz}]"), ComponentOrder::Wxyz),
            (format!("{} {} {} {}", v[0], v[1], v[2], v[3]), ComponentOrder::Wxyz),
            (format!("({} {} {} {})", v[1], v[2], v[3], v[0]), ComponentOrder::Xyzw),
        ] {
            let got = quaternion(&text, order);
            prop_assert!(got.is_ok(), "{}: {:?}", text, got);
            let got = got.unwrap_or_default();
            prop_assert!((got - expected).length() <= 1e-12, "{}: {:?}", text, got);
        }
    }
}
