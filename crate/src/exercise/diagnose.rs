//! Diagnosis: which classic mistakes reproduce a wrong answer, then the fallbacks (an
//! answer right but for its rounding, a rotation of the wrong size).

use super::verdict::{matches, near, negated};
use super::*;

/// Every mistake that reproduces `value`, once each, in the order of [`Exercise::mistakes`];
/// then, when none does, `rounded-too-far` or the size fallbacks.
pub(super) fn diagnose(ex: &Exercise, k: usize, part: &Part, value: &[f64], other_order: Option<&[f64]>) -> Vec<Diagnosis> {
    let mut out: Vec<Diagnosis> = Vec::new();
    for c in ex.mistakes(k) {
        if matches(value, &c.value, part.rotation) && !out.iter().any(|d| d.code == c.mistake) {
            out.push(Diagnosis { code: c.mistake, step: c.step, form: c.form });
        }
    }
    if part.answer == AnswerKind::Quaternion {
        // A list of four read in the other order: the text reads differently then.
        if let Some(v) = other_order {
            if v != value && matches(v, &part.solution, part.rotation) {
                let step = match ex.kind {
                    Kind::Multiply => "product",
                    Kind::RotateVector => "qp",
                    Kind::Compose => "product",
                    _ => part.id,
                };
                out.push(Diagnosis::new(Mistake::ComponentOrder, step));
            }
        }
    }
    if out.is_empty() {
        let mut rights = vec![part.solution.clone()];
        if part.rotation {
            rights.push(negated(&part.solution));
        }
        rights.extend(ex.alternatives(k).into_iter().map(|(s, _)| s));
        if rights.iter().any(|r| rounded_too_far(value, r)) {
            out.push(Diagnosis::new(Mistake::RoundedTooFar, last_step(ex, part)));
        } else if let Some(d) = size_changed(ex, part, value) {
            out.push(d);
        }
    }
    out
}

/// Whether `value` is `exact` but for the rounding: each component within the tolerance, or
/// the exact one written to 1–3 decimals (rounded or cut), not all 0, and not right.
pub(super) fn rounded_too_far(value: &[f64], exact: &[f64]) -> bool {
    let tolerance = TOLERANCE * size(exact);
    let written = |x: f64, y: f64| {
        [10.0, 100.0, 1000.0].iter().any(|scale: &f64| {
            let (rounded, cut) = ((y * scale).round() / scale, (y * scale).trunc() / scale);
            (x - rounded).abs() < 1e-9 || (x - cut).abs() < 1e-9
        })
    };
    value.len() == exact.len()
        && value.iter().any(|x| *x != 0.0)
        && !near(value, exact)
        && value.iter().zip(exact).all(|(x, y)| (x - y).abs() <= tolerance || written(*x, *y))
}

/// The fallback when no mistake fits: a rotation quaternion that is not unit, or a rotated
/// vector that is not as long as v (beyond [`NORM_TOLERANCE`]).
fn size_changed(ex: &Exercise, part: &Part, value: &[f64]) -> Option<Diagnosis> {
    let length = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    match (ex.problem, part.answer) {
        (_, AnswerKind::Quaternion) if part.rotation && value.len() == 4 => {
            ((length(value) - 1.0).abs() > NORM_TOLERANCE).then_some(Diagnosis::new(Mistake::NotUnit, last_step(ex, part)))
        }
        (Problem::Rotate(_, v), AnswerKind::Vector) if value.len() == 3 => {
            let want = v3(v).length();
            ((length(value) - want).abs() > NORM_TOLERANCE * want.max(1.0)).then_some(Diagnosis::new(Mistake::LengthChanged, "result"))
        }
        _ => None,
    }
}

/// The solution step that gives a part's answer.
fn last_step(ex: &Exercise, part: &Part) -> &'static str {
    match ex.kind {
        Kind::Compose => "product",
        Kind::Slerp => "result",
        _ => part.id,
    }
}
