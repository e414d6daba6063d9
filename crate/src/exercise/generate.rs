//! Generation: the problem of a (type, seed, level, mode), every choice an integer from
//! [`Rng`], and the wrong answers the classic mistakes give for each of its parts; each type
//! does its own (`types/`), this dispatches.

use super::types::{
    axis_angle_to_quaternion, compose, euler_to_quaternion, inverse, multiply, quaternion_to_axis_angle, quaternion_to_euler, rotate_vector, slerp, to_matrix,
};
use super::*;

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

/// The problem of a type and level, every choice an integer from `rng`.
#[inline(never)]
fn draw(kind: Kind, level: u8, rng: &mut Rng) -> Problem {
    match kind {
        Kind::AxisAngleToQuaternion => axis_angle_to_quaternion::draw(level, rng),
        Kind::Multiply => multiply::draw(level, rng),
        Kind::Inverse => inverse::draw(level, rng),
        Kind::RotateVector => rotate_vector::draw(level, rng),
        Kind::Compose => compose::draw(level, rng),
        Kind::ToMatrix => to_matrix::draw(level, rng),
        Kind::Slerp => slerp::draw(level, rng),
        Kind::QuaternionToAxisAngle => quaternion_to_axis_angle::draw(level, rng),
        Kind::EulerToQuaternion => euler_to_quaternion::draw(level, rng),
        Kind::QuaternionToEuler => quaternion_to_euler::draw(level, rng),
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
    fn fill(&mut self) {
        match self.problem {
            Problem::ToQuaternion(r) => axis_angle_to_quaternion::fill(self, r),
            Problem::Multiply(a, b) => multiply::fill(self, a, b),
            Problem::Inverse(c) => inverse::fill(self, c),
            Problem::Rotate(r, v) => rotate_vector::fill(self, r, v),
            Problem::Compose(r1, r2) => compose::fill(self, r1, r2),
            Problem::ToMatrix(q, xyzw) => to_matrix::fill(self, q, xyzw),
            Problem::Slerp(a, b, u) => slerp::fill(self, a, b, u),
            Problem::ToAxisAngle(q) => quaternion_to_axis_angle::fill(self, q),
            Problem::EulerToQuaternion(e) => euler_to_quaternion::fill(self, e),
            Problem::QuaternionToEuler(e) => quaternion_to_euler::fill(self, e),
        }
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
            Problem::Slerp(a, b, u) => slerp::alternatives(self, a, b, u, k),
            Problem::Rotate(r, v) => rotate_vector::alternatives(self, r, v, k),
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
            Problem::ToQuaternion(r) => axis_angle_to_quaternion::mistakes(self, r, id, &mut add),
            Problem::Multiply(a, b) => multiply::mistakes(self, a, b, id, &mut add),
            Problem::Inverse(c) => inverse::mistakes(self, c, id, &mut add),
            Problem::Rotate(r, v) => rotate_vector::mistakes(self, r, v, id, &mut add),
            Problem::Compose(r1, r2) => compose::mistakes(self, r1, r2, id, &mut add),
            Problem::ToMatrix(q, xyzw) => to_matrix::mistakes(self, q, xyzw, id, &mut add),
            Problem::Slerp(a, b, u) => slerp::mistakes(self, a, b, u, id, &mut add),
            Problem::EulerToQuaternion(e) => euler_to_quaternion::mistakes(e, &mut add),
            Problem::ToAxisAngle(_) | Problem::QuaternionToEuler(_) => {}
        }
        out
    }
}

#[inline(never)]
fn candidate(out: &mut Vec<Candidate>, c: Candidate) {
    if c.value.iter().all(|x| x.is_finite()) && !out.iter().any(|o: &Candidate| o.mistake == c.mistake && o.value == c.value) {
        out.push(c);
    }
}
