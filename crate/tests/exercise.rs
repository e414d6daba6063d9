//! Exercises: every type generates solvable problems, every diagnosis code is produced by
//! its mistake (and never by the right answer), the notations students write are read,
//! and the parser + checker survive random input.

use proptest::prelude::*;
use quatlab::exercise::{self, check, AnswerKind, Exercise, Kind, Mistake, Part, Rng, NORM_TOLERANCE, TOLERANCE};
use quatlab::ErrorCode;
use std::collections::HashSet;

const SEEDS: u32 = 1000;

/// Every (type, level, mode) combination.
fn variants() -> Vec<(Kind, u8, bool)> {
    let mut out = Vec::new();
    for kind in Kind::ALL {
        for level in 1..=3 {
            out.push((kind, level, false));
            if kind == Kind::RotateVector {
                out.push((kind, level, true));
            }
        }
    }
    out
}

/// A value written as a student might: notation `style` picks among the accepted ones.
fn text(part: &Part, v: &[f64], style: usize) -> String {
    let n = |x: f64| format!("{x}");
    match part.answer {
        AnswerKind::Quaternion => match style % 3 {
            0 => format!("{} + {}i + {}j + {}k", n(v[0]), n(v[1]), n(v[2]), n(v[3])),
            1 => format!("({}, [{}, {}, {}])", n(v[0]), n(v[1]), n(v[2]), n(v[3])),
            _ if part.order == "xyzw" => format!("[{}, {}, {}, {}]", n(v[1]), n(v[2]), n(v[3]), n(v[0])),
            _ => format!("[{}, {}, {}, {}]", n(v[0]), n(v[1]), n(v[2]), n(v[3])),
        },
        AnswerKind::Vector | AnswerKind::Axis => format!("({}, {}, {})", n(v[0]), n(v[1]), n(v[2])),
        AnswerKind::Number => n(v[0]),
        AnswerKind::Angle => match style % 2 {
            0 => format!("{} rad", n(v[0])),
            _ => format!("{}°", n(v[1])),
        },
        AnswerKind::Matrix => match style % 2 {
            0 => v.chunks(3).map(|r| format!("{} {} {}", n(r[0]), n(r[1]), n(r[2]))).collect::<Vec<_>>().join("; "),
            _ => format!(
                "[{}]",
                v.chunks(3).map(|r| format!("[{}, {}, {}]", n(r[0]), n(r[1]), n(r[2]))).collect::<Vec<_>>().join(", ")
            ),
        },
    }
}

fn solution_texts(ex: &Exercise, style: usize) -> Vec<String> {
    ex.parts.iter().map(|p| text(p, &p.solution, style)).collect()
}

fn run(ex: &Exercise, answers: &[String]) -> Vec<exercise::PartCheck> {
    let refs: Vec<&str> = answers.iter().map(String::as_str).collect();
    check(ex, &refs).unwrap_or_else(|e| panic!("{} seed {}: {answers:?} did not read: {e}", ex.kind.name(), ex.seed))
}

/// The largest component difference, relative as the checker measures it.
fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs() / y.abs().max(1.0)).fold(0.0, f64::max)
}

fn apart(a: &[f64], b: &[f64], either_sign: bool) -> f64 {
    let d = distance(a, b);
    if either_sign {
        d.min(distance(a, &b.iter().map(|x| -x).collect::<Vec<_>>()))
    } else {
        d
    }
}

#[test]
fn splitmix64_matches_the_reference_sequence() {
    // The reference outputs of SplitMix64 seeded with 0 (as used to seed xoshiro).
    let mut rng = Rng::new(0);
    let got: Vec<u64> = (0..3).map(|_| rng.next_u64()).collect();
    assert_eq!(got, [0xE220_A839_7B1D_CDAF, 0x6E78_9E6A_A1B9_65F4, 0x06C4_5D18_8009_454F], "SplitMix64 test vector");
}

#[test]
fn a_seed_gives_the_same_problem_in_every_version() {
    // Pinned: changing the generator would change problems that teachers have handed out.
    let ex = exercise::generate("rotate-vector", 7, 1, "").unwrap();
    let json = serde_json::to_value(&ex).unwrap();
    assert_eq!(json["given"][0]["values"], serde_json::json!([0.0, -1.0, 0.0]), "axis of rotate-vector seed 7: {json}");
    assert_eq!(json["given"][1]["values"][1], -90.0, "angle: {json}");
    assert_eq!(json["given"][2]["values"], serde_json::json!([2.0, -1.0, -2.0]), "vector: {json}");
    for (kind, level, steps) in variants() {
        let a = serde_json::to_string(&Exercise::new(kind, 12345, level, steps)).unwrap();
        let b = serde_json::to_string(&Exercise::new(kind, 12345, level, steps)).unwrap();
        assert_eq!(a, b, "{} level {level}: the same seed, the same problem", kind.name());
    }
}

#[test]
fn exercise_data_is_camel_case_with_stable_names() {
    let ex = exercise::generate("rotate-vector", 3, 2, "steps").unwrap();
    let json = serde_json::to_value(&ex).unwrap();
    assert_eq!(json["type"], "rotate-vector");
    assert_eq!(json["mode"], "steps");
    assert_eq!(json["parts"][0]["id"], "qp");
    assert_eq!(json["parts"][0]["answer"], "quaternion");
    assert_eq!(json["parts"][0]["order"], "wxyz");
    assert_eq!(json["parts"][1]["answer"], "vector");
    assert!(json.get("problem").is_none(), "internal data stays inside");
}

#[test]
fn names_and_codes_are_distinct_and_in_order() {
    for (i, m) in Mistake::ALL.iter().enumerate() {
        assert_eq!(*m as usize, i, "Mistake::ALL is in declaration order (the code table is indexed by it)");
    }
    for (i, k) in Kind::ALL.iter().enumerate() {
        assert_eq!(*k as usize, i, "Kind::ALL is in declaration order");
        assert_eq!(Kind::parse(k.name()), Ok(*k));
    }
    let codes: HashSet<&str> = Mistake::ALL.iter().map(|m| m.code()).collect();
    assert_eq!(codes.len(), Mistake::ALL.len(), "every code is distinct");
    assert_eq!(Mistake::FullAngle.code(), "full-angle");
    assert_eq!(Mistake::OppositeSense.code(), "opposite-sense");
    for name in ["quaternion", "vector", "axis", "number", "angle", "matrix"] {
        assert_eq!(AnswerKind::parse(name).map(AnswerKind::name), Ok(name));
    }
    assert_eq!(AnswerKind::parse("tensor").unwrap_err().code, ErrorCode::InvalidArgument);
}

#[test]
fn bad_arguments_are_typed_errors() {
    assert_eq!(exercise::generate("rotate", 1, 1, "").unwrap_err().code, ErrorCode::InvalidArgument);
    assert_eq!(exercise::generate("slerp", 1, 0, "").unwrap_err().code, ErrorCode::OutOfRange);
    assert_eq!(exercise::generate("slerp", 1, 4, "").unwrap_err().code, ErrorCode::OutOfRange);
    assert_eq!(exercise::generate("slerp", 1, 1, "steps").unwrap_err().code, ErrorCode::InvalidArgument);
    assert!(exercise::generate("slerp", 1, 1, "final").is_ok());
}

#[test]
fn every_type_generates_solvable_problems() {
    for (kind, level, steps) in variants() {
        for seed in 0..SEEDS {
            let ex = Exercise::new(kind, seed, level, steps);
            let what = format!("{} level {level} seed {seed}", kind.name());
            assert!(!ex.parts.is_empty() && !ex.given.is_empty(), "{what}: has a question and an answer");
            for p in &ex.parts {
                assert!(p.solution.iter().all(|x| x.is_finite()), "{what}: solution {:?}", p.solution);
            }
            for v in ex.given.iter().flat_map(|g| &g.values) {
                assert!(v.is_finite(), "{what}: given {:?}", ex.given);
            }
            let verdicts = run(&ex, &solution_texts(&ex, seed as usize));
            for v in &verdicts {
                assert!(v.correct && v.diagnoses.is_empty() && v.credit == 1.0, "{what}: its own solution is right: {v:?}");
            }
            // The mistakes the generator promises to keep apart from the right answer.
            for (k, part) in ex.parts.iter().enumerate() {
                for c in ex.mistakes(k).iter().filter(|c| c.essential) {
                    let d = apart(&c.value, &part.solution, part.rotation);
                    assert!(d > 4.0 * TOLERANCE, "{what}: {} gives the right answer {:?} (apart by {d})", c.mistake.code(), part.solution);
                }
            }
        }
    }
}

/// Whether `value` is one of the right answers of part `k`.
fn right_answer(ex: &Exercise, k: usize, value: &[f64]) -> bool {
    let part = &ex.parts[k];
    std::iter::once(part.solution.clone()).chain(ex.other_solutions(k)).any(|s| apart(value, &s, part.rotation) <= 2.0 * TOLERANCE)
}

#[test]
fn every_diagnosis_code_is_produced_by_its_mistake() {
    let mut produced: HashSet<Mistake> = HashSet::new();
    let mut by_kind: HashSet<(Kind, Mistake)> = HashSet::new();
    for (kind, level, steps) in variants() {
        for seed in 0..SEEDS {
            let ex = Exercise::new(kind, seed, level, steps);
            let right = solution_texts(&ex, 0);
            for (k, part) in ex.parts.iter().enumerate() {
                let mistakes = ex.mistakes(k);
                for c in &mistakes {
                    if right_answer(&ex, k, &c.value) {
                        continue; // coincides with a right answer here: "correct" wins
                    }
                    let mut answers = right.clone();
                    answers[k] = text(part, &c.value, seed as usize);
                    let verdict = &run(&ex, &answers)[k];
                    let what = format!("{} level {level} seed {seed}: {} answer {:?}", kind.name(), c.mistake.code(), answers[k]);
                    assert!(!verdict.correct && verdict.credit < 1.0, "{what} is wrong");
                    // Every mistake that gives the same value is named, each once, in the
                    // order of the list (the most specific first).
                    let mut same: Vec<Mistake> = Vec::new();
                    // (component-order is also read from the text: a list may read both ways.)
                    for o in mistakes.iter().filter(|o| o.mistake != Mistake::ComponentOrder && apart(&c.value, &o.value, part.rotation) <= 2.0 * TOLERANCE) {
                        if !same.contains(&o.mistake) {
                            same.push(o.mistake);
                        }
                    }
                    let found: Vec<Mistake> = verdict.diagnoses.iter().map(|d| d.code).filter(|m| *m != Mistake::ComponentOrder).collect();
                    assert_eq!(found, same, "{what}");
                    assert!(verdict.diagnoses.iter().any(|d| d.code == c.mistake), "{what}: {:?}", verdict.diagnoses);
                    produced.insert(c.mistake);
                    by_kind.insert((kind, c.mistake));
                }
                if part.answer == AnswerKind::Quaternion {
                    // The list written in the other order.
                    let v = &part.solution;
                    let swapped = if part.order == "xyzw" {
                        format!("[{}, {}, {}, {}]", v[0], v[1], v[2], v[3])
                    } else {
                        format!("[{}, {}, {}, {}]", v[1], v[2], v[3], v[0])
                    };
                    let mut answers = right.clone();
                    answers[k] = swapped;
                    let verdict = &run(&ex, &answers)[k];
                    if !verdict.correct && verdict.diagnoses.iter().any(|d| d.code == Mistake::ComponentOrder) {
                        produced.insert(Mistake::ComponentOrder);
                    }
                }
            }
            if kind == Kind::QuaternionToAxisAngle {
                axis_angle_mistakes(&ex, &mut produced);
            }
            size_mistakes(&ex, &mut produced);
            rounding_mistakes(&ex, &mut produced);
        }
    }
    let missing: Vec<&str> = Mistake::ALL.iter().filter(|m| !produced.contains(m)).map(|m| m.code()).collect();
    assert!(missing.is_empty(), "codes never produced by their mistake: {missing:?}");
    // Every slerp mistake can fire, swapped weights included (u ≠ ½).
    for m in [Mistake::LerpForSlerp, Mistake::LongWay, Mistake::SwappedWeights, Mistake::FullAngle, Mistake::DegreesInWeights] {
        assert!(by_kind.contains(&(Kind::Slerp, m)), "slerp never diagnoses {}", m.code());
    }
    // The inverse rotation is named wherever the answer is a rotation.
    for kind in [Kind::AxisAngleToQuaternion, Kind::RotateVector, Kind::Compose, Kind::Slerp] {
        assert!(by_kind.contains(&(kind, Mistake::OppositeSense)), "{} never diagnoses opposite-sense", kind.name());
    }
    // In multiply q₂q₁ is the reversed order, never a cross-sign of its own.
    assert!(by_kind.contains(&(Kind::Multiply, Mistake::ReversedOrder)));
    assert!(!by_kind.contains(&(Kind::Multiply, Mistake::CrossSign)), "multiply names q₂q₁ once, as the order");
}

/// The fallbacks: a rotation quaternion that is not unit (`not-unit`), a rotated vector of
/// another length (`length-changed`); never for an answer of the right size, nor for one
/// only rounded too far.
fn size_mistakes(ex: &Exercise, produced: &mut HashSet<Mistake>) {
    let right = solution_texts(ex, 0);
    for (k, part) in ex.parts.iter().enumerate() {
        let code = match part.answer {
            AnswerKind::Quaternion if part.rotation => Mistake::NotUnit,
            AnswerKind::Vector if ex.kind == Kind::RotateVector => Mistake::LengthChanged,
            _ => continue,
        };
        let scaled = |f: f64| part.solution.iter().map(|x| x * f).collect::<Vec<_>>();
        let s = &part.solution;
        // The same size, wrong: q times i (unit), v′ with its components cycled.
        let same_size = if s.len() == 4 { vec![-s[1], s[0], s[3], -s[2]] } else { vec![s[1], s[2], s[0]] };
        for (value, fits) in [(scaled(2.0), true), (scaled(0.5), true), (scaled(1.0 + NORM_TOLERANCE / 2.0), false), (same_size, false)] {
            if right_answer(ex, k, &value) {
                continue;
            }
            let mut answers = right.clone();
            answers[k] = text(part, &value, ex.seed as usize);
            let verdict = &run(ex, &answers)[k];
            let what = format!("{} level {} seed {}: {:?}", ex.kind.name(), ex.level, ex.seed, answers[k]);
            assert!(!verdict.correct, "{what} is wrong");
            let other = ex.mistakes(k).iter().any(|c| apart(&value, &c.value, part.rotation) <= 2.0 * TOLERANCE);
            if fits && !other && !verdict.diagnoses.iter().any(|d| d.code == Mistake::ComponentOrder) {
                assert_eq!(codes(verdict), [code.code()], "{what}");
                produced.insert(code);
            } else if !fits {
                assert!(!verdict.diagnoses.iter().any(|d| d.code == code), "{what}: the right size: {:?}", verdict.diagnoses);
            } else {
                assert!(!verdict.diagnoses.iter().any(|d| d.code == code), "{what}: a mistake that fits comes instead: {:?}", verdict.diagnoses);
            }
        }
    }
}

/// A right answer rounded to one decimal: where that is beyond the tolerance and no
/// mistake gives it, `rounded-too-far` (and never a wrong norm).
fn rounding_mistakes(ex: &Exercise, produced: &mut HashSet<Mistake>) {
    let right = solution_texts(ex, 0);
    for (k, part) in ex.parts.iter().enumerate() {
        if matches!(part.answer, AnswerKind::Angle | AnswerKind::Axis) {
            continue;
        }
        let value: Vec<f64> = part.solution.iter().map(|x| (x * 10.0).round() / 10.0).collect();
        if right_answer(ex, k, &value) || ex.mistakes(k).iter().any(|c| apart(&value, &c.value, part.rotation) <= 2.0 * TOLERANCE) {
            continue;
        }
        let mut answers = right.clone();
        answers[k] = text(part, &value, 0);
        let verdict = &run(ex, &answers)[k];
        let what = format!("{} level {} seed {}: {:?}", ex.kind.name(), ex.level, ex.seed, answers[k]);
        assert!(!verdict.correct, "{what} is wrong");
        assert_eq!(codes(verdict), ["rounded-too-far"], "{what}");
        produced.insert(Mistake::RoundedTooFar);
    }
}

#[test]
fn the_reported_answers_are_named() {
    // Issue 14: −90° about y, q = √2/2 − √2/2 j.
    let ex = exercise::generate("axis-angle-to-quaternion", 0, 1, "").unwrap();
    assert_eq!(ex.given[0].values, [0.0, 1.0, 0.0]);
    assert_eq!(ex.given[1].values[1], -90.0);
    assert_eq!(verdict(&ex, "0.7071 + 0.7071j"), (false, Some("opposite-sense")), "+90°: the other way");
    assert_eq!(verdict(&ex, "-0.7071 - 0.7071j"), (false, Some("opposite-sense")), "−q* is the other way too");
    assert_eq!(verdict(&ex, "1.4142 - 1.4142j"), (false, Some("not-unit")));
    assert_eq!(verdict(&ex, "0.7 - 0.7j").1, Some("rounded-too-far"), "rounded too far, not a wrong norm");
    // multiply seed 1: q₁ = 1 + 2i, q₂ = −2 + 2i + 2j − 2k; q₂q₁ is the order, and only that.
    let ex = exercise::generate("multiply", 1, 1, "").unwrap();
    assert_eq!(ex.given[0].values, [1.0, 2.0, 0.0, 0.0]);
    let (q1, q2) = (given_q(&ex, "q1"), given_q(&ex, "q2"));
    let r = q2 * q1;
    let v = run(&ex, &[text(&ex.parts[0], &[r.w, r.x, r.y, r.z], 0)]);
    assert_eq!(codes(&v[0]), ["reversed-order"]);
    assert_eq!(v[0].diagnoses[0].step, "vector");
    // rotate-vector: a vector of another length.
    let ex = exercise::generate("rotate-vector", 7, 1, "").unwrap();
    assert_eq!(verdict(&ex, "(4, -2, -4)"), (false, Some("length-changed")));
}

#[test]
fn inverse_two_wrong_parts_each_named() {
    // q = 1 + i + j: ‖q‖² = 3; the norm answered 3 and the inverse q*/√3.
    let ex = find("inverse", 2, "", |e| e.given[0].values == [1.0, 1.0, 1.0, 0.0]);
    let v = check(&ex, &["1 - i - j", "3", "(1 - i - j)/√3"]).unwrap();
    assert!(v[0].correct);
    assert_eq!(codes(&v[1]), ["norm-squared-for-norm"]);
    assert_eq!(codes(&v[2]), ["norm-for-norm-squared"]);
}

/// The angle–axis mistakes of quaternion-to-axis-angle, built from the solution.
fn axis_angle_mistakes(ex: &Exercise, produced: &mut HashSet<Mistake>) {
    let (theta, deg) = (ex.parts[0].solution[0], ex.parts[0].solution[1]);
    let n = &ex.parts[1].solution;
    let axis = |k: f64| format!("({}, {}, {})", k * n[0], k * n[1], k * n[2]);
    let cases = [
        (format!("{deg}"), axis(1.0), Some(Mistake::DegreesAsRadians), 0),
        (format!("{}", theta / 2.0), axis(1.0), Some(Mistake::HalfAngle), 0),
        (format!("{}°", deg / 2.0), axis(-1.0), Some(Mistake::HalfAngle), 0),
        (format!("{}°", -deg), axis(1.0), Some(Mistake::OppositeSense), 0),
        (format!("{deg}°"), axis(2.0), Some(Mistake::UnnormalizedAxis), 1),
        (format!("{}°", 360.0 - deg), axis(-1.0), None, 0),
        (format!("{}°", -deg), axis(-1.0), None, 0),
    ];
    let q = &ex.given[0].values;
    let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    let raw = 2.0 * q[0].acos(); // 2 arccos w of q as given
    let cases = cases.into_iter().chain(
        ((norm - 1.0).abs() > 1e-9 && q[0].abs() <= 1.0 && (raw - theta).abs() > 0.05 && (raw - theta.mul_add(-1.0, 2.0 * std::f64::consts::PI)).abs() > 0.05)
            .then(|| (format!("{raw}"), axis(1.0), Some(Mistake::UnnormalizedQuaternion), 0)),
    );
    for (angle, axis, expected, part) in cases {
        let verdicts = run(ex, &[angle.clone(), axis.clone()]);
        let what = format!("seed {} level {} ({angle}, {axis}), solution ({deg}°, {n:?})", ex.seed, ex.level);
        if (deg - 180.0).abs() < 1e-9 && expected == Some(Mistake::OppositeSense) {
            assert!(verdicts[0].correct, "{what}: at 180° the sense does not matter");
            continue;
        }
        match expected {
            None => assert!(verdicts.iter().all(|v| v.correct), "{what}: the same rotation: {verdicts:?}"),
            Some(m) => {
                assert!(!verdicts[part].correct, "{what}: {verdicts:?}");
                assert!(verdicts[part].diagnoses.iter().any(|d| d.code == m), "{what}: {verdicts:?}");
                produced.insert(m);
            }
        }
    }
}

fn close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && distance(a, b) < 1e-12
}

/// Finds the first seed whose problem `wanted` accepts.
fn find(kind: &str, level: u32, mode: &str, wanted: impl Fn(&Exercise) -> bool) -> Exercise {
    (0..10_000).map(|s| exercise::generate(kind, s, level, mode).unwrap()).find(|e| wanted(e)).expect("a seed with that problem")
}

fn verdict(ex: &Exercise, answer: &str) -> (bool, Option<&'static str>) {
    let v = check(ex, &[answer]).unwrap_or_else(|e| panic!("{answer:?}: {e}"));
    (v[0].correct, v[0].diagnosis().map(|d| d.code.code()))
}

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

#[test]
fn products_do_not_accept_the_negated_answer() {
    let ex = exercise::generate("multiply", 5, 1, "").unwrap();
    let s = &ex.parts[0].solution;
    let minus: Vec<f64> = s.iter().map(|x| -x).collect();
    let v = run(&ex, &[text(&ex.parts[0], &minus, 0)]);
    assert!(!v[0].correct, "−(q₁q₂) is not q₁q₂");
    let ex = exercise::generate("compose", 5, 1, "").unwrap();
    let minus: Vec<f64> = ex.parts[0].solution.iter().map(|x| -x).collect();
    assert!(run(&ex, &[text(&ex.parts[0], &minus, 0)])[0].correct, "a rotation: −q is the same");
}

#[test]
fn inverse_parts_are_checked_separately() {
    let ex = find("inverse", 1, "", |e| e.given[0].values == [1.0, 1.0, 0.0, 0.0]);
    // q = 1 + i: q* = 1 − i, ‖q‖ = √2, q⁻¹ = ½ − ½ i.
    let v = check(&ex, &["1 - i", "√2", "1/2 - 1/2 i"]).unwrap();
    assert!(v.iter().all(|p| p.correct), "{v:?}");
    let v = check(&ex, &["-1 - i", "2", "1 - i"]).unwrap();
    let codes: Vec<_> = v.iter().map(|p| p.diagnosis().map(|d| d.code.code())).collect();
    assert_eq!(codes, [Some("sign-of-conjugate"), Some("norm-squared-for-norm"), Some("conjugate-for-inverse")]);
    // q*/‖q‖ instead of q*/‖q‖², written divided or expanded: the source document's slip.
    for inverse in ["(1 - i)/√2", "√2/2 - √2/2 i"] {
        let v = check(&ex, &["1 - i", "√2", inverse]).unwrap();
        assert_eq!(v[2].diagnosis().map(|d| d.code), Some(Mistake::NormForNormSquared), "{inverse}");
    }
    assert!(check(&ex, &["1 - i", "√2", "(1 - i)/2"]).unwrap()[2].correct, "q*/‖q‖² written divided");
    let e = check(&ex, &["1 - i", "√2", "(1 - i)/"]).unwrap_err();
    assert_eq!((e.code, e.position), (ErrorCode::Parse, Some(8)), "a divisor is missing at the end: {e}");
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

/// The distinct problems (given values, to 1e-9, −0 counted as 0) of a type and level over
/// `seeds` seeds.
fn pool(kind: Kind, level: u8, seeds: u32) -> usize {
    let key = |ex: Exercise| -> Vec<(&str, Vec<i64>)> {
        ex.given.iter().map(|g| (g.name, g.values.iter().map(|v| (v * 1e9).round() as i64).collect())).collect()
    };
    let shown: HashSet<_> = (0..seeds).map(|s| key(Exercise::new(kind, s, level, false))).collect();
    shown.len()
}

#[test]
fn every_type_has_a_large_pool_of_problems() {
    for kind in Kind::ALL {
        for level in 1..=3 {
            let (n, least) = (pool(kind, level, 5000), if level == 1 { 60 } else { 200 });
            assert!(n >= least, "{} level {level}: {n} distinct problems over 5000 seeds, want {least}", kind.name());
        }
    }
}

#[test]
fn slerp_problems_need_slerp() {
    for level in 1..=3 {
        let (mut rejected, mut axes_differ) = (0, 0);
        for seed in 0..SEEDS {
            let ex = Exercise::new(Kind::Slerp, seed, level, false);
            let g = |k: usize| glam::DQuat::from_xyzw(ex.given[k].values[1], ex.given[k].values[2], ex.given[k].values[3], ex.given[k].values[0]);
            let (a, b, u) = (g(0), g(1), ex.given[2].values[0]);
            assert!((u - 0.5).abs() > 0.1, "level {level} seed {seed}: u = {u}");
            let nlerp = quatlab::slerp::nlerp(a, b, u, true).unwrap();
            let nlerp = [nlerp.w, nlerp.x, nlerp.y, nlerp.z];
            let right = std::iter::once(ex.parts[0].solution.clone()).chain(ex.other_solutions(0));
            if right.into_iter().all(|s| apart(&nlerp, &s, true) > TOLERANCE) {
                rejected += 1;
            }
            if a.xyz().cross(b.xyz()).length() > 1e-6 {
                axes_differ += 1;
            }
        }
        assert!(rejected * 10 >= SEEDS * 9, "level {level}: nlerp is wrong in only {rejected} of {SEEDS} problems");
        assert_eq!(axes_differ, SEEDS, "level {level}: q₁ and q₂ turn about different axes");
    }
}

#[test]
fn the_long_way_leads_where_it_equals_a_straight_line() {
    // At level 3 every problem needs the negation; the long-way answer is named long-way
    // first, whatever else (a long-way nlerp at u = ½) gives the same value.
    for seed in 0..SEEDS {
        let ex = Exercise::new(Kind::Slerp, seed, 3, false);
        let long = ex.mistakes(0).into_iter().find(|c| c.mistake == Mistake::LongWay).expect("level 3 needs the negation");
        let v = run(&ex, &[text(&ex.parts[0], &long.value, 0)]);
        assert_eq!(v[0].diagnosis().map(|d| (d.code, d.step)), Some((Mistake::LongWay, "dot")), "seed {seed}: {:?}", v[0]);
    }
}

#[test]
fn equal_arcs_are_both_accepted_and_said_so() {
    let ex = find("slerp", 2, "", Exercise::equal_arcs);
    let other = ex.other_solutions(0);
    assert_eq!(other.len(), 1, "the other arc");
    assert!(apart(&other[0], &ex.parts[0].solution, true) > 0.1, "the two arcs end at different values");
    for value in [&ex.parts[0].solution, &other[0]] {
        let v = run(&ex, &[text(&ex.parts[0], value, 0)]);
        assert!(v[0].correct, "{value:?}: {:?}", v[0]);
        assert!(v[0].remarks.iter().any(|r| r.code == exercise::RemarkCode::EqualArcs), "{:?}", v[0]);
    }
    assert!(!Exercise::new(Kind::Slerp, 1, 1, false).equal_arcs(), "level 1 has one shortest arc");
}

fn given_q(ex: &Exercise, name: &str) -> glam::DQuat {
    let v = &ex.given.iter().find(|g| g.name == name).unwrap().values;
    glam::DQuat::from_xyzw(v[1], v[2], v[3], v[0])
}

#[test]
fn compose_means_q1_q2_with_q2_applied_first() {
    for seed in 0..100 {
        let ex = Exercise::new(Kind::Compose, seed, 3, false);
        let (q1, q2) = (given_q(&ex, "q1"), given_q(&ex, "q2"));
        let q = q1 * q2;
        assert!(close(&ex.parts[0].solution, &[q.w, q.x, q.y, q.z]), "seed {seed}: q = q₁q₂");
        let r = q2 * q1;
        let v = run(&ex, &[text(&ex.parts[0], &[r.w, r.x, r.y, r.z], 0)]);
        assert_eq!(v[0].diagnosis().map(|d| d.code), Some(Mistake::ReversedOrder), "seed {seed}: q₂q₁ is the reversed order");
    }
}

fn codes(v: &exercise::PartCheck) -> Vec<&'static str> {
    v.diagnoses.iter().map(|d| d.code.code()).collect()
}

#[test]
fn mistakes_that_give_the_same_value_are_all_named() {
    // 60° about z: the full angle (cos 60°, sin 60° k) is (sin 30°, cos 30° k).
    let ex = find("axis-angle-to-quaternion", 1, "", |e| e.given[0].values == [0.0, 0.0, 1.0] && e.given[1].values[1] == 60.0);
    let v = check(&ex, &["1/2 + √3/2 k"]).unwrap();
    assert_eq!(codes(&v[0]), ["full-angle", "sin-cos-swapped"]);
    // 120° about z: the full angle (240°) is −120°, the reversed order.
    let ex = find("rotate-vector", 2, "", |e| e.given[0].values == [0.0, 0.0, 1.0] && e.given[1].values[1] == 120.0 && e.given[2].values == [1.0, 0.0, 0.0]);
    let h = 3f64.sqrt() / 2.0;
    let v = run(&ex, &[format!("(-0.5, {}, 0)", -h)]);
    assert_eq!(codes(&v[0]), ["opposite-sense", "reversed-order", "full-angle"]);
}

#[test]
fn missing_inverse_leads_where_q_p_q_leaves_v_alone() {
    // v ⊥ n: q p q = p, so the answer v is both "missing inverse" and "unchanged".
    let ex = find("rotate-vector", 1, "", |e| e.given[0].values == [0.0, 0.0, 1.0] && e.given[2].values[2] == 0.0);
    let v = &ex.given[2].values;
    let verdict = run(&ex, &[format!("({}, {}, 0)", v[0], v[1])]);
    assert_eq!(codes(&verdict[0]), ["missing-inverse", "unchanged"]);
    // v not ⊥ n: q p q differs from v.
    let ex = find("rotate-vector", 1, "", |e| e.given[0].values == [0.0, 0.0, 1.0] && e.given[1].values[1] == 90.0 && e.given[2].values == [1.0, 0.0, 1.0]);
    // q = (√2/2)(1 + k), p = i + k: q p q = ½ (1 + k)(i + k)(1 + k) = −1 + i, vector part (1, 0, 0).
    assert_eq!(codes(&run(&ex, &["(1, 0, 0)".to_owned()])[0]), ["missing-inverse"]);
}

#[test]
fn remarks_negated_and_follow_through() {
    let ex = exercise::generate("compose", 5, 1, "").unwrap();
    let minus: Vec<f64> = ex.parts[0].solution.iter().map(|x| -x).collect();
    let v = run(&ex, &[text(&ex.parts[0], &minus, 0)]);
    assert!(v[0].correct && v[0].remarks.iter().any(|r| r.code == exercise::RemarkCode::Negated), "{:?}", v[0]);
    assert!(run(&ex, &solution_texts(&ex, 0))[0].remarks.is_empty(), "q itself needs no remark");
    // q = 1 + i: ‖q‖ given as 2 (the square), and q⁻¹ = q*/2² from it.
    let ex = find("inverse", 1, "", |e| e.given[0].values == [1.0, 1.0, 0.0, 0.0]);
    let v = check(&ex, &["1 - i", "2", "(1 - i)/4"]).unwrap();
    assert!(!v[2].correct && v[2].credit == 0.5, "{:?}", v[2]);
    let follow = v[2].remarks.iter().find(|r| r.code == exercise::RemarkCode::FollowThrough).expect("follow-through");
    assert_eq!(follow.parts, ["norm"]);
    // Its own conjugate with the wrong sign, and its own norm: both named.
    let v = check(&ex, &["-1 - i", "2", "(-1 - i)/4"]).unwrap();
    assert_eq!(v[2].remarks.iter().map(|r| r.parts.clone()).collect::<Vec<_>>(), [vec!["conjugate", "norm"]]);
    // An unrelated wrong inverse earns nothing.
    assert_eq!(check(&ex, &["1 - i", "2", "7"]).unwrap()[2].credit, 0.0);
    // rotate-vector in steps: the result from the student's own (full-angle) q p, where
    // (their q p) q⁻¹ is a vector (real part 0): only then could their q p do the job.
    let (mut followed, mut refused) = (0, 0);
    for seed in 0..50 {
        let ex = Exercise::new(Kind::RotateVector, seed, 2, true);
        let wrong = ex.mistakes(0).into_iter().find(|c| c.mistake == Mistake::FullAngle).unwrap();
        let p = glam::DQuat::from_xyzw(wrong.value[1], wrong.value[2], wrong.value[3], wrong.value[0]);
        let q = given_q_or_axis(&ex);
        let own = p * q.inverse();
        let r = own.xyz();
        let v = run(&ex, &[text(&ex.parts[0], &wrong.value, 0), format!("({}, {}, {})", r.x, r.y, r.z)]);
        if v[1].correct {
            continue; // the full angle happens to give the right vector
        }
        if own.w.abs() < 1e-9 {
            assert_eq!(v[1].credit, 0.5, "seed {seed}: {:?}", v[1]);
            assert_eq!(v[1].remarks[0].parts, ["qp"]);
            followed += 1;
        } else {
            assert_eq!(v[1].credit, 0.0, "seed {seed}: (their q p) q⁻¹ has real part {}: no vector, no follow-through: {:?}", own.w, v[1]);
            refused += 1;
        }
    }
    assert!(followed > 0 && refused > 0, "both cases seen: {followed} followed, {refused} refused");
}

fn given_q_or_axis(ex: &Exercise) -> glam::DQuat {
    let (a, t) = (&ex.given[0].values, ex.given[1].values[0]);
    glam::DQuat::from_axis_angle(glam::DVec3::new(a[0], a[1], a[2]).normalize(), t)
}

#[test]
fn verdicts_serialize_with_diagnoses_remarks_and_credit() {
    let ex = find("inverse", 1, "", |e| e.given[0].values == [1.0, 1.0, 0.0, 0.0]);
    let v = serde_json::to_value(check(&ex, &["1 - i", "2", "(1 - i)/4"]).unwrap()).unwrap();
    assert_eq!(v[1]["diagnoses"], serde_json::json!([{ "code": "norm-squared-for-norm", "step": "norm" }]));
    assert_eq!(v[2]["remarks"], serde_json::json!([{ "code": "follow-through", "parts": ["norm"] }]));
    assert_eq!(v[2]["credit"], 0.5);
    assert_eq!(v[0]["remarks"], serde_json::json!([]));
}

fn quat_text(q: glam::DQuat) -> String {
    format!("{} + {}i + {}j + {}k", q.w, q.x, q.y, q.z).replace("+ -", "- ")
}

#[test]
fn rotate_vector_opposite_sense_is_named_in_both_steps_and_follows_through() {
    // Seed 7 in steps (the reviewer's): q* p for q p, then q* p q for v′.
    for (level, seed) in [(1u8, 7u32), (2, 7), (3, 7), (1, 3), (3, 11)] {
        let ex = Exercise::new(Kind::RotateVector, seed, level, true);
        let given_q = ex.given.iter().find(|g| g.name == "q");
        let q = match given_q {
            Some(g) => glam::DQuat::from_xyzw(g.values[1], g.values[2], g.values[3], g.values[0]),
            None => given_q_or_axis(&ex),
        };
        let v = ex.given.iter().find(|g| g.name == "v").unwrap().values.clone();
        let p = glam::DQuat::from_xyzw(v[0], v[1], v[2], 0.0);
        let qp = q.conjugate() * p;
        let what = format!("level {level} seed {seed}");
        // The opposite turn of v, as the student's own q (q*) gives it: q* p (q*)⁻¹.
        let own = (qp * (q / q.length_squared())).xyz(); // (q*)⁻¹ = q/‖q‖²
        let answers = [quat_text(qp), format!("({}, {}, {})", own.x, own.y, own.z)];
        let r = check(&ex, &[&answers[0], &answers[1]]).unwrap();
        assert!(!r[0].correct, "{what}");
        let first = r[0].diagnoses.iter().find(|d| d.code == Mistake::OppositeSense).unwrap_or_else(|| panic!("{what}: {:?}", r[0]));
        assert_eq!(first.step, if given_q.is_some() { "q" } else { "half-angle" }, "{what}");
        assert!(!r[1].correct, "{what}");
        assert_eq!(r[1].credit, 0.5, "{what}: consistent with their own q p and q: {:?}", r[1]);
        assert_eq!(r[1].remarks.iter().find(|m| m.code == exercise::RemarkCode::FollowThrough).map(|m| m.parts.clone()), Some(vec!["qp"]), "{what}");
        if given_q.is_none() {
            // Unit q: the same vector as q⁻¹ p q; the sign of θ leads, the order second.
            assert_eq!(codes(&r[1])[..2], ["opposite-sense", "reversed-order"], "{what}");
            // Alone (q p right), the opposite v′ earns nothing.
            let right = solution_texts(&ex, 0);
            let alone = check(&ex, &[&right[0], &answers[1]]).unwrap();
            assert_eq!(alone[1].credit, 0.0, "{what}");
        } else {
            // q given as it is: no angle to negate; q⁻¹ p q is the name of that vector.
            assert_eq!(codes(&r[1]).first(), Some(&"reversed-order"), "{what}");
        }
        // A wrong q p that is not the opposite turn does not excuse the conjugate's v′.
        let other = quat_text(p * q);
        let unrelated = check(&ex, &[&other, &answers[1]]).unwrap();
        if !unrelated[0].diagnoses.iter().any(|d| d.code == Mistake::OppositeSense) {
            assert_eq!(unrelated[1].credit, 0.0, "{what}: {:?}", unrelated[1]);
        }
    }
}

#[test]
fn an_angle_outside_0_to_180_is_right_with_a_remark() {
    let ex = Exercise::new(Kind::QuaternionToAxisAngle, 9, 2, false);
    let (theta, n) = (ex.parts[0].solution[1], ex.parts[1].solution.clone());
    let axis = |s: f64| format!("({}, {}, {})", s * n[0], s * n[1], s * n[2]);
    let remark = |angle: String, s: f64| {
        let r = check(&ex, &[&angle, &axis(s)]).unwrap();
        assert!(r[0].correct && r[1].correct, "{angle} {s}: {r:?}");
        r[0].remarks.iter().map(|m| m.code.code()).collect::<Vec<_>>()
    };
    assert_eq!(remark(format!("{}°", 360.0 - theta), -1.0), ["outside-range"]);
    assert_eq!(remark(format!("{}°", -theta), -1.0), ["outside-range"]);
    assert_eq!(remark(format!("{}°", 360.0 + theta), 1.0), ["outside-range"]);
    assert!(remark(format!("{theta}°"), 1.0).is_empty());
    assert_eq!(exercise::RemarkCode::OutsideRange.code(), "outside-range");
    let json = serde_json::to_value(check(&ex, &[&format!("{}°", 360.0 - theta), &axis(-1.0)]).unwrap()).unwrap();
    assert_eq!(json[0]["remarks"], serde_json::json!([{ "code": "outside-range" }]));
}
