//! multiply: the product q₁q₂ of two quaternions with small integer components (or of two
//! rotations at level 3); the mistakes of the order, the cross product and the dot product.

use super::*;

/// The problem of a level, every choice an integer from `rng`.
pub(in crate::exercise) fn draw(level: u8, rng: &mut Rng) -> Problem {
    match level {
        3 => loop {
            let (a, b) = (any_axis(rng, &[&COORD, &DIAG2]), any_axis(rng, &[&COORD, &DIAG2]));
            // v × v′ ≠ 0 and v·v′ ≠ 0, or a cross or dot mistake would change nothing.
            if !parallel(a, b) && dot_i(a, b) != 0 {
                let (da, db) = (rng.pick(&[90, 120, 60, 180]), rng.pick(&[90, 120, 60, -90]));
                break Problem::Multiply(rotation(a, radians(f64::from(da))), rotation(b, radians(f64::from(db))));
            }
        }
        _ => loop {
            let few = level == 1;
            let mut c = [[0i32; 4]; 2];
            for q in &mut c {
                q[0] = rng.pick(&[1, 2, -1, 3, -2]);
                for c in &mut q[1..] {
                    *c = if few && rng.below(3) == 0 { 0 } else { rng.int(-2, 2) };
                }
            }
            let (va, vb) = ([c[0][1], c[0][2], c[0][3]], [c[1][1], c[1][2], c[1][3]]);
            if !parallel(va, vb) && dot_i(va, vb) != 0 {
                break Problem::Multiply(from_ints(c[0]), from_ints(c[1]));
            }
        }
    }
}

/// The given values and the parts, with their solutions.
pub(in crate::exercise) fn fill(ex: &mut Exercise, a: DQuat, b: DQuat) {
    let g = &mut ex.given;
    g.push(Given { name: "q1", kind: "quaternion", values: wxyz(a) });
    g.push(Given { name: "q2", kind: "quaternion", values: wxyz(b) });
    ex.part("product", AnswerKind::Quaternion, "wxyz", false, wxyz(mul(a, b)));
}

/// The wrong answers the classic mistakes give for the part `id`, the most specific first.
pub(in crate::exercise) fn mistakes(_ex: &Exercise, a: DQuat, b: DQuat, _id: &str, add: &mut impl FnMut(Mistake, &'static str, Vec<f64>, bool, &'static str)) {
    let (s, v, s2, v2) = (a.w, a.xyz(), b.w, b.xyz());
    // q₂q₁ (the same as v′ × v for v × v′ in the vector part): the order first.
    add(Mistake::ReversedOrder, "vector", wxyz(mul(b, a)), true, "");
    let no_cross = v2 * s + v * s2;
    add(Mistake::MissingCross, "vector", vec![s * s2 - v.dot(v2), no_cross.x, no_cross.y, no_cross.z], true, "");
    let p = mul(a, b);
    add(Mistake::DotSign, "scalar", vec![s * s2 + v.dot(v2), p.x, p.y, p.z], true, "");
    add(Mistake::ComponentwiseProduct, "product", componentwise(a, b), false, "");
}
