//! The errors: where they are, how deep a text may nest, and the reason each one gives.

use super::*;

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
fn errors_have_positions_only_when_about_text() {
    let e = Error::new(ErrorCode::ZeroAxis, "no axis");
    assert_eq!(e.position, None);
    let p = Error::parse_at(3, "here");
    assert_eq!((p.code, p.position, p.message()), (ErrorCode::Parse, Some(3), "here".into()));
}
