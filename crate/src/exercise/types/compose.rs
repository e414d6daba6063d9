//! compose: q = q₁q₂, q₂ applied first; the mistakes of the order, the sense, and of adding
//! for multiplying.

use super::*;

/// The problem of a level, every choice an integer from `rng`.
pub(in crate::exercise) fn draw(level: u8, rng: &mut Rng) -> Problem {
    loop {
        let shown_q = level == 3;
        let families: &[&[[i32; 3]]] = if shown_q { &[&COORD, &DIAG2] } else { &[&COORD] };
        let (a, b) = (any_axis(rng, families), any_axis(rng, families));
        let degs: &[i32] = if level == 1 { &[90, -90] } else { &[90, 180, 60, 120, -90] };
        let (da, db) = (rng.pick(degs), rng.pick(degs));
        // Non-parallel axes, and not two half turns (q₁q₂ = −q₂q₁ for perpendicular
        // half turns: the same rotation, so the order could not show).
        if !(parallel(a, b) || da == 180 && db == 180) {
            break Problem::Compose(Rot::AxisAngle { axis: a, deg: da, shown_q }, Rot::AxisAngle { axis: b, deg: db, shown_q });
        }
    }
}

/// The given values and the parts, with their solutions.
pub(in crate::exercise) fn fill(ex: &mut Exercise, r1: Rot, r2: Rot) {
    let g = &mut ex.given;
    r1.given(g, ["axis1", "angle1", "q1"], false);
    r2.given(g, ["axis2", "angle2", "q2"], false);
    ex.part("q", AnswerKind::Quaternion, "wxyz", true, wxyz(mul(r1.q(), r2.q())));
}

/// The wrong answers the classic mistakes give for the part `id`, the most specific first.
pub(in crate::exercise) fn mistakes(_ex: &Exercise, r1: Rot, r2: Rot, _id: &str, add: &mut impl FnMut(Mistake, &'static str, Vec<f64>, bool, &'static str)) {
    let (q1, q2) = (r1.q(), r2.q());
    add(Mistake::ReversedOrder, "product", wxyz(mul(q2, q1)), true, "");
    // The inverse of the combined rotation, (q₁q₂)*, and both turns taken the
    // other way, q₁*q₂* (the same rotation as q when both are half turns).
    add(Mistake::OppositeSense, "product", wxyz(mul(q1, q2).conjugate()), false, "inverse");
    add(Mistake::OppositeSense, "q1", wxyz(mul(q1.conjugate(), q2.conjugate())), false, "both");
    // One factor built with the opposite angle (only where it is built from one).
    if !matches!(r1, Rot::AxisAngle { shown_q: true, .. }) {
        add(Mistake::OppositeSense, "q1", wxyz(mul(q1.conjugate(), q2)), false, "q1");
        add(Mistake::OppositeSense, "q2", wxyz(mul(q1, q2.conjugate())), false, "q2");
    }
    add(Mistake::ComponentwiseProduct, "product", componentwise(q1, q2), false, "");
    add(Mistake::AddedInsteadOfMultiplied, "product", wxyz(q1 + q2), false, "");
    add(Mistake::AddedInsteadOfMultiplied, "product", wxyz((q1 + q2).normalize()), false, "");
    if let (Rot::AxisAngle { axis: a1, deg: d1, shown_q: false }, Rot::AxisAngle { axis: a2, deg: d2, shown_q: false }) = (r1, r2) {
        // The rotation vectors θ₁n₁ + θ₂n₂ added, and read back as axis and angle.
        let sum = v3(a1).normalize() * radians(f64::from(d1)) + v3(a2).normalize() * radians(f64::from(d2));
        add(Mistake::AddedInsteadOfMultiplied, "product", wxyz(raw_rotation(sum.normalize_or_zero(), sum.length())), false, "");
    }
    let (w1, w2) = (r1.mistaken(), r2.mistaken());
    for (m, a, _) in &w1 {
        if let Some((_, b, _)) = w2.iter().find(|(m2, ..)| m2 == m) {
            add(*m, "q1", wxyz(mul(*a, *b)), false, "both");
        }
    }
    // The full angle in one factor only.
    let full = |w: &[(Mistake, DQuat, bool)]| w.iter().find(|(m, ..)| *m == Mistake::FullAngle).map(|(_, q, _)| *q);
    if let (Some(a), Some(b)) = (full(&w1), full(&w2)) {
        add(Mistake::FullAngle, "q1", wxyz(mul(a, q2)), false, "q1");
        add(Mistake::FullAngle, "q2", wxyz(mul(q1, b)), false, "q2");
    }
}
