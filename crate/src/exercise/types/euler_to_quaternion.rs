//! euler-to-quaternion: the unit quaternion of three Euler angles (whole degrees) in a given
//! order and frame; the mistakes of the frame (intrinsic for extrinsic), the sequence read
//! backwards, the angles taken in x, y, z order instead of the sequence's, degrees put in as
//! radians and the full angles in place of the half angles. Also the shared pieces of
//! quaternion-to-euler (`EulerSet`, the mistaken readings).

use super::*;
use crate::euler::{from_euler, EulerOrder, Frame};

/// An Euler problem: the order, the frame and the angles in whole degrees, in the order of the sequence.
#[derive(Clone, Copy, Debug)]
pub(in crate::exercise) struct EulerSet {
    pub order: EulerOrder,
    pub frame: Frame,
    pub deg: [i32; 3],
}

const TAIT_BRYAN: [EulerOrder; 6] = [EulerOrder::XYZ, EulerOrder::XZY, EulerOrder::YXZ, EulerOrder::YZX, EulerOrder::ZXY, EulerOrder::ZYX];
const OUTER: [i32; 10] = [30, 45, 60, 90, 120, -30, -45, -60, -90, -120];
const MIDDLE_TAIT_BRYAN: [i32; 6] = [30, 45, 60, -30, -45, -60];
const MIDDLE_PROPER: [i32; 5] = [30, 45, 60, 90, 120];

impl EulerSet {
    /// The angles in radians.
    pub fn radians(self) -> [f64; 3] {
        self.deg.map(|d| radians(f64::from(d)))
    }

    /// The quaternion of `angles` (radians) in this order and frame (identity for non-finite angles: never right).
    pub fn q_of(self, angles: [f64; 3]) -> DQuat {
        from_euler(angles, self.order, self.frame).unwrap_or(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0))
    }

    pub fn q(self) -> DQuat {
        self.q_of(self.radians())
    }

    pub fn other_frame(self) -> Frame {
        match self.frame {
            Frame::Intrinsic => Frame::Extrinsic,
            Frame::Extrinsic => Frame::Intrinsic,
        }
    }

    /// The sequence read backwards (ZYX for XYZ; a proper order is its own reverse).
    pub fn reversed_order(self) -> EulerOrder {
        // Compared letter by letter, not through EulerOrder::parse: its error message (and
        // the formatting behind it) would be linked into the exercise module for nothing.
        let name = self.order.name().as_bytes();
        let reversed = |o: &EulerOrder| o.name().bytes().eq(name.iter().rev().copied());
        EulerOrder::ALL.into_iter().find(reversed).unwrap_or(self.order)
    }

    /// Where (Tait–Bryan orders but XYZ) the angles read in x, y, z order differ from the
    /// sequence's: the angle about the sequence's k-th axis is then the one written in the
    /// place of that axis's letter (x first). `angles` are in sequence order.
    pub fn xyz_reading(self, angles: [f64; 3]) -> Option<[f64; 3]> {
        if self.order.is_proper() || self.order == EulerOrder::XYZ {
            return None;
        }
        let letter = |k: usize| (self.order.name().as_bytes()[k] - b'X') as usize;
        Some([angles[letter(0)], angles[letter(1)], angles[letter(2)]])
    }

    /// The given values: the sequence (its index in `EulerOrder::ALL`, 0 intrinsic or 1 extrinsic).
    pub fn given_sequence(self) -> Given {
        let order = EulerOrder::ALL.iter().position(|o| *o == self.order).unwrap_or(0) as f64;
        Given { name: "sequence", kind: "euler-sequence", values: vec![order, if self.frame == Frame::Intrinsic { 0.0 } else { 1.0 }] }
    }
}

/// The problem of a level, every choice an integer from `rng`: level 1 Tait–Bryan orders,
/// intrinsic; level 2 Tait–Bryan in either frame; level 3 any of the 12 in either frame.
pub(in crate::exercise) fn draw_set(level: u8, rng: &mut Rng) -> EulerSet {
    let order = match level {
        1 | 2 => rng.pick(&TAIT_BRYAN),
        _ => rng.pick(&EulerOrder::ALL),
    };
    let frame = if level == 1 { Frame::Intrinsic } else { rng.pick(&Frame::ALL) };
    let middle = if order.is_proper() { rng.pick(&MIDDLE_PROPER) } else { rng.pick(&MIDDLE_TAIT_BRYAN) };
    // The first and third angles differ, so that reading the sequence backwards changes the rotation.
    let first = rng.pick(&OUTER);
    let mut third = rng.pick(&OUTER);
    if third == first {
        third = -first;
    }
    EulerSet { order, frame, deg: [first, middle, third] }
}

pub(in crate::exercise) fn draw(level: u8, rng: &mut Rng) -> Problem {
    Problem::EulerToQuaternion(draw_set(level, rng))
}

/// The given values and the part, with its solution.
pub(in crate::exercise) fn fill(ex: &mut Exercise, e: EulerSet) {
    let r = e.radians();
    ex.given.push(e.given_sequence());
    ex.given.push(Given { name: "angles", kind: "euler-angles", values: vec![r[0], r[1], r[2], f64::from(e.deg[0]), f64::from(e.deg[1]), f64::from(e.deg[2])] });
    ex.part("q", AnswerKind::Quaternion, "wxyz", true, wxyz(e.q()));
}

/// The wrong answers the classic mistakes give, the most specific first.
pub(in crate::exercise) fn mistakes(e: EulerSet, add: &mut impl FnMut(Mistake, &'static str, Vec<f64>, bool, &'static str)) {
    let r = e.radians();
    let other = from_euler(r, e.order, e.other_frame()).unwrap_or(DQuat::IDENTITY);
    add(Mistake::IntrinsicForExtrinsic, "frame", wxyz(other), false, "");
    let backwards = from_euler(r, e.reversed_order(), e.frame).unwrap_or(DQuat::IDENTITY);
    add(Mistake::ReversedAxisOrder, "order", wxyz(backwards), false, "");
    if let Some(xyz) = e.xyz_reading(r) {
        add(Mistake::AngleOrder, "angles", wxyz(e.q_of(xyz)), false, "");
    }
    add(Mistake::DegreesAsRadians, "half-angles", wxyz(e.q_of(e.deg.map(f64::from))), false, "");
    // (cos θ, sin θ n) for each turn is the turn by 2θ.
    add(Mistake::FullAngle, "half-angles", wxyz(e.q_of(r.map(|a| 2.0 * a))), false, "");
}
