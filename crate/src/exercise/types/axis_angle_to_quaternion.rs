//! axis-angle-to-quaternion: the unit quaternion of a turn given as an integer axis and
//! whole degrees; the mistakes of the half angle, degrees and the axis length.

use super::*;

/// The problem of a level, every choice an integer from `rng`.
pub(in crate::exercise) fn draw(level: u8, rng: &mut Rng) -> Problem {
    match level {
        1 => Problem::ToQuaternion(aa(rng.pick(&COORD), rng.pick(&[60, 90, 120, 180, 240, 270, 300, -60, -90, -120, -180, -240, -270, -300]))),
        2 => {
            let axis = if rng.below(2) == 0 { scale_i(rng.pick(&COORD), rng.pick(&[2, 3])) } else { any_axis(rng, &[&DIAG2]) };
            Problem::ToQuaternion(aa(axis, rng.pick(&[60, 90, 120, 180, 240, 270, 300, -60, -90, -120])))
        }
        _ => {
            let axis = any_axis(rng, &[&DIAG2, &DIAG3, &DIAG122]);
            Problem::ToQuaternion(aa(axis, rng.pick(&[60, 90, 120, 180, 240, 270, 300, -60, -90, -120])))
        }
    }
}

/// The given values and the parts, with their solutions.
pub(in crate::exercise) fn fill(ex: &mut Exercise, r: Rot) {
    let g = &mut ex.given;
    let three = ex.level == 3;
    r.given(g, ["axis", "angle", "q"], three);
    ex.part("q", AnswerKind::Quaternion, if three { "xyzw" } else { "wxyz" }, true, wxyz(r.q()));
}

/// The wrong answers the classic mistakes give for the part `id`, the most specific first.
pub(in crate::exercise) fn mistakes(_ex: &Exercise, r: Rot, _id: &str, add: &mut impl FnMut(Mistake, &'static str, Vec<f64>, bool, &'static str)) {
    let q = r.q();
    for (m, wrong, essential) in r.mistaken() {
        add(m, if m == Mistake::UnnormalizedAxis { "axis" } else { "half-angle" }, wxyz(wrong), essential, "");
    }
    // θ about −n (−θ about n): the inverse rotation, q*; the sign of sin θ/2.
    add(Mistake::OppositeSense, "half-angle", wxyz(q.conjugate()), false, "");
    let n = DVec3::new(q.x, q.y, q.z).normalize_or_zero();
    let (s, c) = (n.dot(DVec3::new(q.x, q.y, q.z)), q.w); // sin θ/2, cos θ/2
    add(Mistake::SinCosSwapped, "q", vec![s, c * n.x, c * n.y, c * n.z], false, "");
}
