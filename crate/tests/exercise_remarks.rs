//! Exercises: the remarks on answers (−q, equal arcs, follow-through, an angle outside
//! 0°–180°) and how verdicts serialize.

mod exercise_common;

use exercise_common::*;
use quatlab::exercise::{self, check, Exercise, Kind, Mistake};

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

#[test]
fn verdicts_serialize_with_diagnoses_remarks_and_credit() {
    let ex = find("inverse", 1, "", |e| e.given[0].values == [1.0, 1.0, 0.0, 0.0]);
    let v = serde_json::to_value(check(&ex, &["1 - i", "2", "(1 - i)/4"]).unwrap()).unwrap();
    assert_eq!(v[1]["diagnoses"], serde_json::json!([{ "code": "norm-squared-for-norm", "step": "norm" }]));
    assert_eq!(v[2]["remarks"], serde_json::json!([{ "code": "follow-through", "parts": ["norm"] }]));
    assert_eq!(v[2]["credit"], 0.5);
    assert_eq!(v[0]["remarks"], serde_json::json!([]));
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
