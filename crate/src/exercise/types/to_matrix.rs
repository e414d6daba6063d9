//! to-matrix: the rotation matrix of a unit quaternion (at level 3 given as x, y, z, w);
//! the transpose, the full angle and the component order.

use super::*;

/// The problem of a level, every choice an integer from `rng`.
pub(in crate::exercise) fn draw(level: u8, rng: &mut Rng) -> Problem {
    let families: &[&[[i32; 3]]] = match level {
        1 => &[&COORD, &DIAG2],
        2 => &[&COORD, &DIAG2, &DIAG3, &DIAG122],
        _ => &[&DIAG2, &DIAG3, &DIAG122],
    };
    Problem::ToMatrix(turn(rng, families, &TURNS), level == 3)
}

/// The given values and the parts, with their solutions.
pub(in crate::exercise) fn fill(ex: &mut Exercise, q: DQuat, xyzw: bool) {
    let g = &mut ex.given;
    g.push(Given { name: "q", kind: if xyzw { "quaternion-xyzw" } else { "quaternion" }, values: wxyz(q) });
    ex.part("matrix", AnswerKind::Matrix, "", false, matrix3(q));
}

/// The wrong answers the classic mistakes give for the part `id`, the most specific first.
pub(in crate::exercise) fn mistakes(_ex: &Exercise, q: DQuat, xyzw: bool, _id: &str, add: &mut impl FnMut(Mistake, &'static str, Vec<f64>, bool, &'static str)) {
    add(Mistake::Transpose, "matrix", matrix3(q.conjugate()), true, "");
    // The half angle of q (w = cos θ/2) taken for θ: the matrix of the turn by 2θ,
    // that of q². 2θ is −θ for θ = ±120°: the transpose too, both named then.
    add(Mistake::FullAngle, "matrix", matrix3(mul(q, q)), false, "");
    if xyzw {
        // The list x, y, z, w read as w, x, y, z.
        add(Mistake::ComponentOrder, "q", matrix3(DQuat::from_xyzw(q.y, q.z, q.w, q.x)), false, "");
    }
}
