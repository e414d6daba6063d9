//! Generation: the problem of a (type, seed, level, mode), every choice an integer from
//! [`Rng`], and the wrong answers the classic mistakes give for each of its parts.

use super::*;

// ---------------------------------------------------------------------------------------
// Tables of nice values

const COORD: [[i32; 3]; 6] = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]];
/// Length √2, one of each ± pair.
const DIAG2: [[i32; 3]; 6] = [[1, 1, 0], [1, 0, 1], [0, 1, 1], [1, -1, 0], [-1, 0, 1], [0, 1, -1]];
/// Length √3, one of each ± pair.
const DIAG3: [[i32; 3]; 4] = [[1, 1, 1], [1, 1, -1], [1, -1, 1], [-1, 1, 1]];
/// Length 3 (unit axes (1, 2, 2)/3), one of each ± pair.
const DIAG122: [[i32; 3]; 12] = [
    [1, 2, 2],
    [-1, 2, 2],
    [1, -2, 2],
    [1, 2, -2],
    [2, 1, 2],
    [-2, 1, 2],
    [2, -1, 2],
    [2, 1, -2],
    [2, 2, 1],
    [-2, 2, 1],
    [2, -2, 1],
    [2, 2, -1],
];
/// Angles whose halves have nice sines and cosines, no half turns (their matrices are
/// symmetric) and no whole ones.
const TURNS: [i32; 12] = [60, 90, 120, 240, 270, 300, -60, -90, -120, -240, -270, -300];
/// As [`TURNS`] with half turns, for one sense each.
const TURNS_POSITIVE: [i32; 7] = [60, 90, 120, 180, 240, 270, 300];

fn cross_i(a: [i32; 3], b: [i32; 3]) -> [i32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn dot_i(a: [i32; 3], b: [i32; 3]) -> i32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn parallel(a: [i32; 3], b: [i32; 3]) -> bool {
    cross_i(a, b) == [0; 3]
}

fn scale_i(a: [i32; 3], k: i32) -> [i32; 3] {
    [a[0] * k, a[1] * k, a[2] * k]
}

impl Rot {
    #[inline(never)]
    pub(super) fn q(self) -> DQuat {
        match self {
            Rot::AxisAngle { axis, deg, .. } => rotation(axis, radians(f64::from(deg))),
            Rot::Int(c) => from_ints(c),
        }
    }

    /// The integer direction of the axis.
    pub(super) fn dir(self) -> [i32; 3] {
        match self {
            Rot::AxisAngle { axis, .. } => axis,
            Rot::Int(c) => [c[1], c[2], c[3]],
        }
    }

    /// The quaternions the angle and axis mistakes build, for a rotation given as axis and
    /// angle: (mistake, q, essential).
    #[inline(never)]
    fn mistaken(self) -> Vec<(Mistake, DQuat, bool)> {
        let mut out = Vec::new();
        if let Rot::AxisAngle { axis, deg, shown_q: false } = self {
            let d = f64::from(deg);
            out.push((Mistake::FullAngle, rotation(axis, 2.0 * radians(d)), true));
            out.push((Mistake::DegreesAsRadians, rotation(axis, d), false));
            if dot_i(axis, axis) != 1 {
                out.push((Mistake::UnnormalizedAxis, raw_rotation(v3(axis), radians(d)), true));
            }
        }
        out
    }

    #[inline(never)]
    fn given(self, out: &mut Vec<Given>, names: [&'static str; 3], in_radians: bool) {
        match self {
            Rot::AxisAngle { axis, deg, shown_q: false } => {
                out.push(Given { name: names[0], kind: "axis", values: xyz(v3(axis)) });
                let d = f64::from(deg);
                out.push(Given { name: names[1], kind: "angle", values: vec![radians(d), d, f64::from(u8::from(in_radians))] });
            }
            _ => out.push(Given { name: names[2], kind: "quaternion", values: wxyz(self.q()) }),
        }
    }
}

/// Builds the exercise of a type, seed, level (1–3) and mode (`final`, or `steps` for
/// rotate-vector; empty means `final`).
///
/// # Errors
/// [`ErrorCode::InvalidArgument`] for an unknown type or mode; [`ErrorCode::OutOfRange`]
/// for a level outside 1–3.
pub fn generate(kind: &str, seed: u32, level: u32, mode: &str) -> Result<Exercise> {
    let kind = Kind::parse(kind)?;
    if !(1..=3).contains(&level) {
        return Err(Error::new(ErrorCode::OutOfRange, format!("level must be 1, 2 or 3, got {level}")));
    }
    let steps = match mode {
        "" | "final" => false,
        "steps" if kind == Kind::RotateVector => true,
        _ => {
            return Err(Error::new(
                ErrorCode::InvalidArgument,
                format!("unknown mode \"{mode}\" for {}: expected \"final\"{}", kind.name(), if kind == Kind::RotateVector { " or \"steps\"" } else { "" }),
            ))
        }
    };
    Ok(Exercise::new(kind, seed, level as u8, steps))
}

/// An axis of one of `families`, either sense.
fn any_axis(rng: &mut Rng, families: &[&[[i32; 3]]]) -> [i32; 3] {
    let family = rng.pick(families);
    let axis = rng.pick(family);
    scale_i(axis, rng.pick(&[1, -1]))
}

/// A unit quaternion: a turn by one of `degs` about an axis of one of `families`.
fn turn(rng: &mut Rng, families: &[&[[i32; 3]]], degs: &[i32]) -> DQuat {
    let axis = any_axis(rng, families);
    rotation(axis, radians(f64::from(rng.pick(degs))))
}

/// The problem of a type and level, every choice an integer from `rng`.
#[inline(never)]
fn draw(kind: Kind, level: u8, rng: &mut Rng) -> Problem {
    let aa = |axis, deg| Rot::AxisAngle { axis, deg, shown_q: false };
    match (kind, level) {
        (Kind::AxisAngleToQuaternion, 1) => Problem::ToQuaternion(aa(rng.pick(&COORD), rng.pick(&[60, 90, 120, 180, 240, 270, 300, -60, -90, -120, -180, -240, -270, -300]))),
        (Kind::AxisAngleToQuaternion, 2) => {
            let axis = if rng.below(2) == 0 { scale_i(rng.pick(&COORD), rng.pick(&[2, 3])) } else { any_axis(rng, &[&DIAG2]) };
            Problem::ToQuaternion(aa(axis, rng.pick(&[60, 90, 120, 180, 240, 270, 300, -60, -90, -120])))
        }
        (Kind::AxisAngleToQuaternion, _) => {
            let axis = any_axis(rng, &[&DIAG2, &DIAG3, &DIAG122]);
            Problem::ToQuaternion(aa(axis, rng.pick(&[60, 90, 120, 180, 240, 270, 300, -60, -90, -120])))
        }
        (Kind::Multiply, 3) => loop {
            let (a, b) = (any_axis(rng, &[&COORD, &DIAG2]), any_axis(rng, &[&COORD, &DIAG2]));
            // v × v′ ≠ 0 and v·v′ ≠ 0, or a cross or dot mistake would change nothing.
            if !parallel(a, b) && dot_i(a, b) != 0 {
                let (da, db) = (rng.pick(&[90, 120, 60, 180]), rng.pick(&[90, 120, 60, -90]));
                break Problem::Multiply(rotation(a, radians(f64::from(da))), rotation(b, radians(f64::from(db))));
            }
        },
        (Kind::Multiply, _) => loop {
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
        },
        (Kind::Inverse, _) => loop {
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
        },
        (Kind::RotateVector, _) => {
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
        (Kind::Compose, _) => loop {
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
        },
        (Kind::ToMatrix, _) => {
            let families: &[&[[i32; 3]]] = match level {
                1 => &[&COORD, &DIAG2],
                2 => &[&COORD, &DIAG2, &DIAG3, &DIAG122],
                _ => &[&DIAG2, &DIAG3, &DIAG122],
            };
            Problem::ToMatrix(turn(rng, families, &TURNS), level == 3)
        }
        (Kind::Slerp, _) => loop {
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
        },
        (Kind::QuaternionToAxisAngle, 1) => Problem::ToAxisAngle(turn(rng, &[&COORD, &DIAG2], &TURNS_POSITIVE)),
        (Kind::QuaternionToAxisAngle, 2) => Problem::ToAxisAngle(turn(rng, &[&DIAG2, &DIAG3, &DIAG122], &TURNS_POSITIVE)),
        (Kind::QuaternionToAxisAngle, _) => {
            // Not unit: k times a rotation, with k = √2 giving integers such as 1 + i.
            let k = rng.pick(&[2.0, 3.0, 0.5, std::f64::consts::SQRT_2]);
            Problem::ToAxisAngle(turn(rng, &[&COORD, &DIAG2, &DIAG3], &TURNS_POSITIVE) * k)
        }
    }
}

impl Exercise {
    /// The exercise of a type, seed, level (clamped to 1–3) and mode.
    #[must_use]
    pub fn new(kind: Kind, seed: u32, level: u8, steps: bool) -> Exercise {
        let level = level.clamp(1, 3);
        // The type and level are mixed into the state, so that seed 7 is a different draw
        // for each type and level.
        let mut rng = Rng::new(u64::from(seed) ^ ((kind as u64 + 1) << 40) ^ (u64::from(level) << 56));
        let problem = draw(kind, level, &mut rng);
        let mut ex = Exercise { kind, seed, level, mode: if steps { "steps" } else { "final" }, given: Vec::new(), parts: Vec::new(), problem };
        ex.fill();
        ex
    }

    #[inline(never)]
    fn part(&mut self, id: &'static str, answer: AnswerKind, order: &'static str, rotation: bool, solution: Vec<f64>) {
        self.parts.push(Part { id, answer, order, rotation, solution });
    }

    #[inline(never)]
    fn fill(&mut self) {
        let g = &mut self.given;
        let three = self.level == 3;
        match self.problem {
            Problem::ToQuaternion(r) => {
                r.given(g, ["axis", "angle", "q"], three);
                self.part("q", AnswerKind::Quaternion, if three { "xyzw" } else { "wxyz" }, true, wxyz(r.q()));
            }
            Problem::Multiply(a, b) => {
                g.push(Given { name: "q1", kind: "quaternion", values: wxyz(a) });
                g.push(Given { name: "q2", kind: "quaternion", values: wxyz(b) });
                self.part("product", AnswerKind::Quaternion, "wxyz", false, wxyz(mul(a, b)));
            }
            Problem::Inverse(c) => {
                let q = from_ints(c);
                g.push(Given { name: "q", kind: "quaternion", values: wxyz(q) });
                let n2 = q.length_squared();
                self.part("conjugate", AnswerKind::Quaternion, "wxyz", false, wxyz(q.conjugate()));
                self.part("norm", AnswerKind::Number, "", false, vec![n2.sqrt()]);
                self.part("inverse", AnswerKind::Quaternion, "wxyz", false, wxyz(q.conjugate() / n2));
            }
            Problem::Rotate(r, v) => {
                r.given(g, ["axis", "angle", "q"], false);
                g.push(Given { name: "v", kind: "vector", values: xyz(v3(v)) });
                let q = r.q();
                if self.mode == "steps" {
                    self.part("qp", AnswerKind::Quaternion, "wxyz", false, wxyz(mul(q, pure(v3(v)))));
                }
                self.part("result", AnswerKind::Vector, "", false, xyz(rotate(q, v3(v))));
            }
            Problem::Compose(r1, r2) => {
                r1.given(g, ["axis1", "angle1", "q1"], false);
                r2.given(g, ["axis2", "angle2", "q2"], false);
                self.part("q", AnswerKind::Quaternion, "wxyz", true, wxyz(mul(r1.q(), r2.q())));
            }
            Problem::ToMatrix(q, xyzw) => {
                g.push(Given { name: "q", kind: if xyzw { "quaternion-xyzw" } else { "quaternion" }, values: wxyz(q) });
                self.part("matrix", AnswerKind::Matrix, "", false, matrix3(q));
            }
            Problem::Slerp(a, b, u) => {
                g.push(Given { name: "q1", kind: "quaternion", values: wxyz(a) });
                g.push(Given { name: "q2", kind: "quaternion", values: wxyz(b) });
                g.push(Given { name: "u", kind: "number", values: vec![u] });
                let s = slerp::slerp(a, b, u, true).unwrap_or(a);
                self.part("q", AnswerKind::Quaternion, "wxyz", true, wxyz(s));
            }
            Problem::ToAxisAngle(q) => {
                g.push(Given { name: "q", kind: "quaternion", values: wxyz(q) });
                let (axis, angle) = quat::to_axis_angle(q).unwrap_or((DVec3::X, 0.0));
                self.part("angle", AnswerKind::Angle, "", false, vec![angle, angle * (180.0 / PI)]);
                self.part("axis", AnswerKind::Axis, "", false, xyz(axis));
            }
        }
    }

    /// Whether this is a slerp problem with q₁·q₂ = 0, where both arcs are equally short.
    #[must_use]
    pub fn equal_arcs(&self) -> bool {
        matches!(self.problem, Problem::Slerp(a, b, _) if a.dot(b).abs() < slerp::EQUAL_ARCS_DOT)
    }

    /// The right answers of part `k` besides its solution: at equal arcs, the other arc; in
    /// rotate-vector's steps, (−q) p, and for a q that is not unit (q/‖q‖) p and (−q/‖q‖) p
    /// (the same rotation: the sign and ‖q‖ cancel in q p q⁻¹).
    #[must_use]
    pub fn other_solutions(&self, k: usize) -> Vec<Vec<f64>> {
        self.alternatives(k).into_iter().map(|(s, _)| s).collect()
    }

    /// [`Self::other_solutions`], each with the remarks that say why it is right.
    pub(super) fn alternatives(&self, k: usize) -> Vec<(Vec<f64>, Vec<RemarkCode>)> {
        match self.problem {
            Problem::Slerp(a, b, u) if k == 0 && self.equal_arcs() => {
                let near = if a.dot(b) < 0.0 { -b } else { b };
                vec![(wxyz(slerp::slerp(a, -near, u, false).unwrap_or(a)), Vec::new())]
            }
            Problem::Rotate(r, v) if self.parts.get(k).is_some_and(|p| p.id == "qp") => {
                let (q, p) = (r.q(), pure(v3(v)));
                let mut out = vec![(wxyz(mul(-q, p)), vec![RemarkCode::Negated])];
                if (q.length() - 1.0).abs() > 1e-9 {
                    let unit = q.normalize();
                    out.push((wxyz(mul(unit, p)), vec![RemarkCode::Normalized]));
                    out.push((wxyz(mul(-unit, p)), vec![RemarkCode::Negated, RemarkCode::Normalized]));
                }
                out
            }
            _ => Vec::new(),
        }
    }

    /// The wrong answers the checker recognizes for part `k`, the most specific first (the
    /// component-order mistake and the angle–axis pairs of quaternion-to-axis-angle are
    /// checked on the text read, and are not listed here).
    #[must_use]
    pub fn mistakes(&self, k: usize) -> Vec<Candidate> {
        let mut out = Vec::new();
        let id = self.parts.get(k).map_or("", |p| p.id);
        let mut add = |mistake, step, value: Vec<f64>, essential, form| candidate(&mut out, Candidate { mistake, step, value, essential, form });
        match self.problem {
            Problem::ToQuaternion(r) => {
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
            Problem::Multiply(a, b) => {
                let (s, v, s2, v2) = (a.w, a.xyz(), b.w, b.xyz());
                // q₂q₁ (the same as v′ × v for v × v′ in the vector part): the order first.
                add(Mistake::ReversedOrder, "vector", wxyz(mul(b, a)), true, "");
                let no_cross = v2 * s + v * s2;
                add(Mistake::MissingCross, "vector", vec![s * s2 - v.dot(v2), no_cross.x, no_cross.y, no_cross.z], true, "");
                let p = mul(a, b);
                add(Mistake::DotSign, "scalar", vec![s * s2 + v.dot(v2), p.x, p.y, p.z], true, "");
                add(Mistake::ComponentwiseProduct, "product", componentwise(a, b), false, "");
            }
            Problem::Inverse(c) => {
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
            Problem::Rotate(r, v) => {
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
            Problem::Compose(r1, r2) => {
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
            Problem::ToMatrix(q, xyzw) => {
                add(Mistake::Transpose, "matrix", matrix3(q.conjugate()), true, "");
                // The half angle of q (w = cos θ/2) taken for θ: the matrix of the turn by 2θ,
                // that of q². 2θ is −θ for θ = ±120°: the transpose too, both named then.
                add(Mistake::FullAngle, "matrix", matrix3(mul(q, q)), false, "");
                if xyzw {
                    // The list x, y, z, w read as w, x, y, z.
                    add(Mistake::ComponentOrder, "q", matrix3(DQuat::from_xyzw(q.y, q.z, q.w, q.x)), false, "");
                }
            }
            Problem::Slerp(a, b, u) => {
                slerp_mistakes(a, b, u, self.equal_arcs(), &mut add);
                // The inverse rotation of a right answer (the conjugate): the other sense.
                let right = std::iter::once(self.parts.first().map_or_else(Vec::new, |p| p.solution.clone())).chain(self.other_solutions(0));
                for s in right.filter(|s| s.len() == 4) {
                    add(Mistake::OppositeSense, "result", vec![s[0], -s[1], -s[2], -s[3]], false, "");
                }
            }
            Problem::ToAxisAngle(_) => {}
        }
        out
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

/// (w₁w₂, x₁x₂, y₁y₂, z₁z₂).
fn componentwise(a: DQuat, b: DQuat) -> Vec<f64> {
    vec![a.w * b.w, a.x * b.x, a.y * b.y, a.z * b.z]
}

#[inline(never)]
fn candidate(out: &mut Vec<Candidate>, c: Candidate) {
    if c.value.iter().all(|x| x.is_finite()) && !out.iter().any(|o: &Candidate| o.mistake == c.mistake && o.value == c.value) {
        out.push(c);
    }
}
