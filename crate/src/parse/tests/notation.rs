//! What each notation reads to: numbers, angles, lists and vectors, quaternions, matrices,
//! and the functions with exact values.

use super::*;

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
