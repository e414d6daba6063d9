//! slerp: q₁ to q₂ at u along the shorter arc (both when they are equally short); the long
//! way, the weights and the straight lines.

use super::*;
use crate::slerp;

/// The problem of a level, every choice an integer from `rng`.
pub(in crate::exercise) fn draw(level: u8, rng: &mut Rng) -> Problem {
    loop {
        // q₂ = q₁ r with r a turn by 2ω about an axis not along q₁'s: then q₁·q₂ = cos ω
        // and q₂ turns about another axis. ω = 60° with u = ¼ or ¾ (the arc at 15° and
        // 45°); level 2 also ω = 90° with u = ⅓, ⅔, ⅙, ⅚, where q₁·q₂ = 0 and both arcs
        // are equally short. u ≠ ½, so that nlerp and swapped weights are wrong. Level 3
        // writes q₂ as −q₁ r, so that q₁·q₂ < 0 and the shortest path needs the negation.
        let families: &[&[[i32; 3]]] = if level == 1 { &[&COORD] } else { &[&COORD, &DIAG2] };
        let (a, b) = (any_axis(rng, families), any_axis(rng, families));
        if parallel(a, b) {
            continue;
        }
        let alpha = rng.pick(if level == 1 { &[60, 90, -60, -90][..] } else { &[60, 90, 120, -60, -90, -120][..] });
        let (twice_omega, n, d) = if level == 2 && rng.below(3) == 0 {
            rng.pick(&[(180, 1, 3), (180, 2, 3), (180, 1, 6), (180, 5, 6)])
        } else {
            rng.pick(&[(120, 1, 4), (120, 3, 4)])
        };
        let q1 = rotation(a, radians(f64::from(alpha)));
        let q2 = mul(q1, rotation(b, radians(f64::from(twice_omega * rng.pick(&[1, -1])))));
        break Problem::Slerp(q1, if level == 3 { -q2 } else { q2 }, f64::from(n) / f64::from(d));
    }
}

/// The given values and the parts, with their solutions.
pub(in crate::exercise) fn fill(ex: &mut Exercise, a: DQuat, b: DQuat, u: f64) {
    let g = &mut ex.given;
    g.push(Given { name: "q1", kind: "quaternion", values: wxyz(a) });
    g.push(Given { name: "q2", kind: "quaternion", values: wxyz(b) });
    g.push(Given { name: "u", kind: "number", values: vec![u] });
    let s = slerp::slerp(a, b, u, true).unwrap_or(a);
    ex.part("q", AnswerKind::Quaternion, "wxyz", true, wxyz(s));
}

/// The wrong answers the classic mistakes give for the part `id`, the most specific first.
pub(in crate::exercise) fn mistakes(ex: &Exercise, a: DQuat, b: DQuat, u: f64, _id: &str, add: &mut impl FnMut(Mistake, &'static str, Vec<f64>, bool, &'static str)) {
    slerp_mistakes(a, b, u, ex.equal_arcs(), &mut *add);
    // The inverse rotation of a right answer (the conjugate): the other sense.
    let right = std::iter::once(ex.parts.first().map_or_else(Vec::new, |p| p.solution.clone())).chain(ex.other_solutions(0));
    for s in right.filter(|s| s.len() == 4) {
        add(Mistake::OppositeSense, "result", vec![s[0], -s[1], -s[2], -s[3]], false, "");
    }
}

/// The slerp mistakes, the most specific first: the long way (which at u = ½ is also the
/// long-way nlerp), then the weights, then the straight lines.
fn slerp_mistakes(a: DQuat, b: DQuat, u: f64, equal_arcs: bool, add: &mut impl FnMut(Mistake, &'static str, Vec<f64>, bool, &'static str)) {
    let near = if a.dot(b) < 0.0 { -b } else { b };
    if near != b && !equal_arcs {
        add(Mistake::LongWay, "dot", wxyz(slerp::slerp(a, b, u, false).unwrap_or(a)), true, "");
    }
    // At equal arcs either end is right, and so are the mistakes made on the way to either.
    let ends: &[DQuat] = if equal_arcs { &[near, -near] } else { &[near] };
    for &end in ends {
        add(Mistake::SwappedWeights, "weights", wxyz(slerp::slerp(a, end, 1.0 - u, false).unwrap_or(a)), true, "");
        let omega = slerp::arc_angle_between(a, end);
        // ω taken as the rotation angle between them (twice the angle on the sphere), and
        // ω in degrees put into sin as if it were radians.
        for (m, w) in [(Mistake::FullAngle, 2.0 * omega), (Mistake::DegreesInWeights, omega * (180.0 / PI))] {
            let sin = w.sin();
            if sin.abs() > 1e-9 {
                let step = if m == Mistake::FullAngle { "omega" } else { "weights" };
                add(m, step, wxyz(a * (((1.0 - u) * w).sin() / sin) + end * ((u * w).sin() / sin)), false, "");
            }
        }
    }
    for end in [near, -near] {
        let lerp = a * (1.0 - u) + end * u;
        add(Mistake::LerpForSlerp, "weights", wxyz(lerp), true, "");
        add(Mistake::LerpForSlerp, "weights", wxyz(lerp.normalize()), false, "");
    }
}

/// The other right answer: at equal arcs, the end of the other arc.
pub(in crate::exercise) fn alternatives(ex: &Exercise, a: DQuat, b: DQuat, u: f64, k: usize) -> Vec<(Vec<f64>, Vec<RemarkCode>)> {
    if k != 0 || !ex.equal_arcs() {
        return Vec::new();
    }
    let near = if a.dot(b) < 0.0 { -b } else { b };
    vec![(wxyz(slerp::slerp(a, -near, u, false).unwrap_or(a)), Vec::new())]
}

impl Exercise {
    /// Whether this is a slerp problem with q₁·q₂ = 0, where both arcs are equally short.
    #[must_use]
    pub fn equal_arcs(&self) -> bool {
        matches!(self.problem, Problem::Slerp(a, b, _) if a.dot(b).abs() < slerp::EQUAL_ARCS_DOT)
    }
}
