//! Exercises: every diagnosis code is produced by its mistake (and never by the right
//! answer), and the mistakes named for answers students gave.

mod exercise_common;

use exercise_common::*;
use quatlab::exercise::{self, check, AnswerKind, Exercise, Kind, Mistake, NORM_TOLERANCE, TOLERANCE};
use quatlab::ErrorCode;
use std::collections::HashSet;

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
