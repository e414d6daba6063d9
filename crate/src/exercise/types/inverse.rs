//! inverse: the conjugate, the norm and the inverse of a quaternion with integer
//! components; the mistakes of each.

use super::*;

/// The problem of a level, every choice an integer from `rng`.
pub(in crate::exercise) fn draw(level: u8, rng: &mut Rng) -> Problem {
    loop {
        let mut c = [0i32; 4];
        if level == 1 {
            c[0] = rng.pick(&[1, -1, 2, -2, 3, -3]);
            c[1 + rng.below(3)] = rng.pick(&[1, -1, 2, -2, 3, -3]);
        } else {
            c[0] = rng.pick(&[1, -1, 2, -2]);
            for x in &mut c[1..] {
                *x = if level == 3 { rng.pick(&[1, -1, 2, -2, 3]) } else { rng.int(-2, 2) };
            }
        }
        // w ≠ 0 and v ≠ 0: then ‖q‖ ≠ 1, −q ≠ q* and q ≠ q*, so every mistake shows.
        if c[0] != 0 && c[1..] != [0, 0, 0] {
            break Problem::Inverse(c);
        }
    }
}

/// The given values and the parts, with their solutions.
pub(in crate::exercise) fn fill(ex: &mut Exercise, c: [i32; 4]) {
    let g = &mut ex.given;
    let q = from_ints(c);
    g.push(Given { name: "q", kind: "quaternion", values: wxyz(q) });
    let n2 = q.length_squared();
    ex.part("conjugate", AnswerKind::Quaternion, "wxyz", false, wxyz(q.conjugate()));
    ex.part("norm", AnswerKind::Number, "", false, vec![n2.sqrt()]);
    ex.part("inverse", AnswerKind::Quaternion, "wxyz", false, wxyz(q.conjugate() / n2));
}

/// The wrong answers the classic mistakes give for the part `id`, the most specific first.
pub(in crate::exercise) fn mistakes(_ex: &Exercise, c: [i32; 4], id: &str, add: &mut impl FnMut(Mistake, &'static str, Vec<f64>, bool, &'static str)) {
    let q = from_ints(c);
    let (n2, conj) = (q.length_squared(), q.conjugate());
    let v2 = n2 - q.w * q.w; // x² + y² + z²
    match id {
        "conjugate" => {
            add(Mistake::SignOfConjugate, "conjugate", wxyz(-q), true, "");
            add(Mistake::SignOfConjugate, "conjugate", wxyz(-conj), true, "");
            add(Mistake::Unchanged, "conjugate", wxyz(q), false, "");
        }
        "norm" => {
            add(Mistake::NormSquaredForNorm, "norm", vec![n2], true, "");
            add(Mistake::NormWithoutScalar, "norm-squared", vec![v2.sqrt()], false, "");
            add(Mistake::NormWithoutScalar, "norm-squared", vec![v2], false, "");
        }
        _ => {
            add(Mistake::ConjugateForInverse, "inverse", wxyz(conj), true, "");
            add(Mistake::NormForNormSquared, "inverse", wxyz(conj / n2.sqrt()), true, "");
            add(Mistake::NormWithoutScalar, "norm-squared", wxyz(conj / v2), false, "");
            // The conjugate's signs wrong inside the inverse: named in the inverse
            // step, where they are (the conjugate part may be right): q itself,
            // every sign flipped, or the real part flipped instead of the vector.
            add(Mistake::SignOfConjugate, "inverse", wxyz(q / n2), true, "unconjugated");
            add(Mistake::SignOfConjugate, "inverse", wxyz(-q / n2), true, "all-negated");
            add(Mistake::SignOfConjugate, "inverse", wxyz(-conj / n2), true, "scalar-negated");
            let recip = |x: f64| if x == 0.0 { 0.0 } else { 1.0 / x };
            add(Mistake::ComponentwiseReciprocal, "inverse", vec![recip(q.w), recip(q.x), recip(q.y), recip(q.z)], false, "");
            add(Mistake::Unchanged, "inverse", wxyz(q), false, "");
        }
    }
}
