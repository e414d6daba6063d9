//! Checking split from reading (issue 22: the checker can run in a wasm module without the
//! parser): reading each answer with `read_part` and checking the values with `check_read`
//! is what `check` does with the texts; the component-order mistake needs no text, only the
//! answer read in the other order.

mod exercise_common;

use exercise_common::{solution_texts, variants};
use quatlab::exercise::{check, check_read, read_part, AnswerKind, Exercise, Kind, Mistake, ReadAnswer};

#[test]
fn the_component_order_mistake_comes_from_the_other_reading_alone() {
    for seed in 0..40 {
        let ex = Exercise::new(Kind::Multiply, seed, 1, false);
        let s = ex.parts[0].solution.clone();
        // Not a rotation of the same size read the other way round: only then is it named.
        let rotated = vec![s[1], s[2], s[3], s[0]];
        if rotated == s {
            continue;
        }
        let with = check_read(&ex, vec![ReadAnswer { value: rotated.clone(), other_order: Some(s.clone()) }]);
        let without = check_read(&ex, vec![ReadAnswer { value: rotated, other_order: None }]);
        assert!(with[0].diagnoses.iter().any(|d| d.code == Mistake::ComponentOrder), "seed {seed}: {:?}", with[0].diagnoses);
        assert!(!without[0].diagnoses.iter().any(|d| d.code == Mistake::ComponentOrder), "seed {seed}: {:?}", without[0].diagnoses);
    }
}

#[test]
fn checking_what_read_part_read_is_checking_the_texts() {
    for (kind, level, steps) in variants() {
        for seed in 0..30 {
            let ex = Exercise::new(kind, seed, level, steps);
            let answers = solution_texts(&ex, seed as usize);
            let texts: Vec<&str> = answers.iter().map(String::as_str).collect();
            let read: Vec<_> = ex.parts.iter().zip(&texts).map(|(p, t)| read_part(p, t).unwrap()).collect();
            let checked = check_read(&ex, read);
            assert!(checked.iter().all(|c| c.correct), "{} seed {seed} level {level}: {answers:?}", kind.name());
            assert_eq!(format!("{checked:?}"), format!("{:?}", check(&ex, &texts).unwrap()));
        }
    }
}

#[test]
fn a_quaternion_part_is_also_read_in_the_other_order_and_other_parts_are_not() {
    let ex = Exercise::new(Kind::Multiply, 3, 1, false);
    let part = &ex.parts[0];
    let read = read_part(part, "[1, 2, 3, 4]").unwrap();
    assert_eq!(read.value, [1.0, 2.0, 3.0, 4.0]);
    assert_eq!(read.other_order.as_deref(), Some(&[4.0, 1.0, 2.0, 3.0][..]));
    // Hamilton form reads the same in either order: the other reading is the same values.
    assert_eq!(read_part(part, "1 + 2i").unwrap().other_order.as_deref(), Some(&[1.0, 2.0, 0.0, 0.0][..]));
    let rotate = Exercise::new(Kind::RotateVector, 3, 1, false);
    let vector = rotate.parts.iter().find(|p| p.answer == AnswerKind::Vector).unwrap();
    assert_eq!(read_part(vector, "(1, 2, 3)").unwrap().other_order, None);
}
