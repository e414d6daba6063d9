//! Exercises: every type generates solvable problems from a stable seed, with stable names,
//! a large pool of problems, and slerp problems that need slerp.

mod exercise_common;

use exercise_common::*;
use quatlab::exercise::{self, AnswerKind, Exercise, Kind, Mistake, RemarkCode, Rng, TOLERANCE};
use quatlab::ErrorCode;
use std::collections::HashSet;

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

/// The tables the TypeScript unions are generated from (examples/exercise_tables.rs) list
/// every kind and remark once, in declaration order.
#[test]
fn answer_kinds_and_remark_codes_are_all_listed_in_order() {
    for (i, a) in AnswerKind::ALL.iter().enumerate() {
        assert_eq!(*a as usize, i, "AnswerKind::ALL is in declaration order");
        assert_eq!(AnswerKind::parse(a.name()), Ok(*a));
    }
    for (i, r) in RemarkCode::ALL.iter().enumerate() {
        assert_eq!(*r as usize, i, "RemarkCode::ALL is in declaration order (the code table is indexed by it)");
    }
    let codes: HashSet<&str> = RemarkCode::ALL.iter().map(|r| r.code()).collect();
    assert_eq!(codes.len(), RemarkCode::ALL.len(), "every remark code is distinct");
    assert_eq!(RemarkCode::ReadBack.code(), "read-back");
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
