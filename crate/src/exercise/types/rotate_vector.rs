//! rotate-vector: v′ = q v q⁻¹ (in `steps` mode, q p first); the mistakes of the sense, the
//! order and the inverse.

use super::*;

/// The problem of a level, every choice an integer from `rng`.
pub(in crate::exercise) fn draw(level: u8, rng: &mut Rng) -> Problem {
    let r = match level {
        1 => aa(rng.pick(&COORD), rng.pick(&[90, -90, 270])),
        2 => {
            let axis = rng.pick(&COORD);
            aa(if rng.below(2) == 0 { axis } else { scale_i(axis, 2) }, rng.pick(&[60, 120, 45, 135, -60, 30, 150]))
        }
        _ => {
            let d = any_axis(rng, &[&COORD, &DIAG3]);
            Rot::Int([rng.pick(&[1, -1]), d[0], d[1], d[2]])
        }
    };
    // No 180° turns (q⁻¹ p q would equal q p q⁻¹) and v not along the axis (every
    // rotation about it would leave v alone).
    loop {
        let v = [rng.int(-2, 2), rng.int(-2, 2), rng.int(-2, 2)];
        if !parallel(v, r.dir()) {
            break Problem::Rotate(r, v);
        }
    }
}

/// The given values and the parts, with their solutions.
pub(in crate::exercise) fn fill(ex: &mut Exercise, r: Rot, v: [i32; 3]) {
    let g = &mut ex.given;
    r.given(g, ["axis", "angle", "q"], false);
    g.push(Given { name: "v", kind: "vector", values: xyz(v3(v)) });
    let q = r.q();
    if ex.mode == "steps" {
        ex.part("qp", AnswerKind::Quaternion, "wxyz", false, wxyz(mul(q, pure(v3(v)))));
    }
    ex.part("result", AnswerKind::Vector, "", false, xyz(rotate(q, v3(v))));
}

/// The wrong answers the classic mistakes give for the part `id`, the most specific first.
pub(in crate::exercise) fn mistakes(_ex: &Exercise, r: Rot, v: [i32; 3], id: &str, add: &mut impl FnMut(Mistake, &'static str, Vec<f64>, bool, &'static str)) {
    let (q, v, p) = (r.q(), v3(v), pure(v3(v)));
    let wrongs = r.mistaken();
    // The opposite turn: −θ for θ (the sign of sin θ/2), or q* for a q given as it
    // is; in the step where q is built.
    let opposite_step = if let Rot::Int(_) = r { "q" } else { "half-angle" };
    if id == "qp" {
        add(Mistake::CrossSign, "qp", wxyz(mul(p, q)), true, "");
        // q* p: q taken for the other sense (never q p: v is not along the axis).
        add(Mistake::OppositeSense, opposite_step, wxyz(mul(q.conjugate(), p)), true, "");
        for (m, wrong, essential) in wrongs {
            add(m, if m == Mistake::UnnormalizedAxis { "axis" } else { "half-angle" }, wxyz(mul(wrong, p)), essential, "");
        }
    } else {
        // The opposite turn q* p q and q⁻¹ p q are the same vector: for a rotation
        // given as axis and angle the sign of θ is the likelier slip, so it leads.
        if let Rot::AxisAngle { .. } = r {
            add(Mistake::OppositeSense, opposite_step, xyz(rotate(q.conjugate(), v)), true, "");
        }
        add(Mistake::ReversedOrder, "qp", xyz(rotate(q.conjugate(), v)), true, "");
        // q p q: for v ⊥ n that is v itself, so it comes before "unchanged".
        add(Mistake::MissingInverse, "qpq-inverse", xyz(mul(mul(q, p), q).xyz()), false, "");
        add(Mistake::Unchanged, "result", xyz(v), false, "");
        if let Rot::Int(_) = r {
            add(Mistake::ConjugateForInverse, "inverse", xyz(mul(mul(q, p), q.conjugate()).xyz()), true, "");
        }
        for (m, wrong, essential) in wrongs {
            let step = if m == Mistake::UnnormalizedAxis { "axis" } else { "half-angle" };
            add(m, step, xyz(rotate(wrong, v)), essential, "");
            if m == Mistake::UnnormalizedAxis {
                add(m, step, xyz(mul(mul(wrong, p), wrong.conjugate()).xyz()), essential, "");
            }
        }
    }
}

/// In `steps` mode, the other right answers of q p: (−q) p, and for a q that is not unit
/// (q/‖q‖) p and (−q/‖q‖) p (the sign and ‖q‖ cancel in q p q⁻¹).
pub(in crate::exercise) fn alternatives(ex: &Exercise, r: Rot, v: [i32; 3], k: usize) -> Vec<(Vec<f64>, Vec<RemarkCode>)> {
    if ex.parts.get(k).is_none_or(|p| p.id != "qp") {
        return Vec::new();
    }
    let (q, p) = (r.q(), pure(v3(v)));
    let mut out = vec![(wxyz(mul(-q, p)), vec![RemarkCode::Negated])];
    if (q.length() - 1.0).abs() > 1e-9 {
        let unit = q.normalize();
        out.push((wxyz(mul(unit, p)), vec![RemarkCode::Normalized]));
        out.push((wxyz(mul(-unit, p)), vec![RemarkCode::Negated, RemarkCode::Normalized]));
    }
    out
}
