//! The building blocks of the problems: tables of nice axes and angles, integer vector
//! helpers, a rotation as the problem gives it ([`Rot`]), and pushing a part; what every
//! exercise type in `types/` draws and builds its parts from.

use super::*;

// ---------------------------------------------------------------------------------------
// Tables of nice values

pub(super) const COORD: [[i32; 3]; 6] = [[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]];
/// Length √2, one of each ± pair.
pub(super) const DIAG2: [[i32; 3]; 6] = [[1, 1, 0], [1, 0, 1], [0, 1, 1], [1, -1, 0], [-1, 0, 1], [0, 1, -1]];
/// Length √3, one of each ± pair.
pub(super) const DIAG3: [[i32; 3]; 4] = [[1, 1, 1], [1, 1, -1], [1, -1, 1], [-1, 1, 1]];
/// Length 3 (unit axes (1, 2, 2)/3), one of each ± pair.
pub(super) const DIAG122: [[i32; 3]; 12] = [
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
pub(super) const TURNS: [i32; 12] = [60, 90, 120, 240, 270, 300, -60, -90, -120, -240, -270, -300];
/// As [`TURNS`] with half turns, for one sense each.
pub(super) const TURNS_POSITIVE: [i32; 7] = [60, 90, 120, 180, 240, 270, 300];

pub(super) fn cross_i(a: [i32; 3], b: [i32; 3]) -> [i32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

pub(super) fn dot_i(a: [i32; 3], b: [i32; 3]) -> i32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(super) fn parallel(a: [i32; 3], b: [i32; 3]) -> bool {
    cross_i(a, b) == [0; 3]
}

pub(super) fn scale_i(a: [i32; 3], k: i32) -> [i32; 3] {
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
    pub(super) fn mistaken(self) -> Vec<(Mistake, DQuat, bool)> {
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
    pub(super) fn given(self, out: &mut Vec<Given>, names: [&'static str; 3], in_radians: bool) {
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

/// An axis of one of `families`, either sense.
pub(super) fn any_axis(rng: &mut Rng, families: &[&[[i32; 3]]]) -> [i32; 3] {
    let family = rng.pick(families);
    let axis = rng.pick(family);
    scale_i(axis, rng.pick(&[1, -1]))
}

/// A unit quaternion: a turn by one of `degs` about an axis of one of `families`.
pub(super) fn turn(rng: &mut Rng, families: &[&[[i32; 3]]], degs: &[i32]) -> DQuat {
    let axis = any_axis(rng, families);
    rotation(axis, radians(f64::from(rng.pick(degs))))
}

/// (w₁w₂, x₁x₂, y₁y₂, z₁z₂).
pub(super) fn componentwise(a: DQuat, b: DQuat) -> Vec<f64> {
    vec![a.w * b.w, a.x * b.x, a.y * b.y, a.z * b.z]
}

/// A rotation by whole degrees about an integer axis, given as axis and angle.
pub(super) fn aa(axis: [i32; 3], deg: i32) -> Rot {
    Rot::AxisAngle { axis, deg, shown_q: false }
}

impl Exercise {
    #[inline(never)]
    pub(super) fn part(&mut self, id: &'static str, answer: AnswerKind, order: &'static str, rotation: bool, solution: Vec<f64>) {
        self.parts.push(Part { id, answer, order, rotation, solution });
    }
}
