//! Any text reads or fails cleanly, decimals round as the standard library does, and what
//! is written in any notation reads back.

use super::*;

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
