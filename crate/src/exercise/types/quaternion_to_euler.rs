//! quaternion-to-euler: the three Euler angles of a unit quaternion in a given order and
//! frame, in the order of the sequence. The angles are checked together: every triple that
//! gives the rotation is right (the other set, (a + 180°, 180° − b, c + 180°) for a
//! Tait–Bryan order, says so in a remark; at gimbal lock, where only the sum or difference
//! of the first and third angles is determined, any that gives it is right, with a remark
//! that says why). A wrong triple is diagnosed by the readings that would make it right:
//! the other frame, the sequence backwards, the angles in x, y, z order, degrees as radians.

use super::super::verdict::{matches, same_angle};
use super::euler_to_quaternion::{draw_set, EulerSet};
use super::*;
use crate::euler::{from_euler, to_euler};

/// Level 3 draws lock: the middle angle at ±90° (Tait–Bryan) or 180° (proper Euler).
pub(in crate::exercise) fn draw(level: u8, rng: &mut Rng) -> Problem {
    let mut e = draw_set(level, rng);
    if level == 3 && rng.below(3) == 0 {
        e.deg[1] = if e.order.is_proper() { 180 } else if rng.below(2) == 0 { 90 } else { -90 };
    }
    Problem::QuaternionToEuler(e)
}

/// Whether the middle angle (degrees) is at gimbal lock for the order.
pub(in crate::exercise) fn locked(e: EulerSet) -> bool {
    if e.order.is_proper() {
        e.deg[1].rem_euclid(180) == 0
    } else {
        e.deg[1].rem_euclid(180) == 90
    }
}

/// The canonical angles (radians) of the rotation: to_euler's.
fn canonical(e: EulerSet) -> [f64; 3] {
    to_euler(e.q(), e.order, e.frame).unwrap_or([0.0; 3])
}

pub(in crate::exercise) fn fill(ex: &mut Exercise, e: EulerSet) {
    ex.given.push(e.given_sequence());
    ex.given.push(Given { name: "q", kind: "quaternion", values: wxyz(e.q()) });
    for (k, id) in ["angle1", "angle2", "angle3"].into_iter().enumerate() {
        let a = canonical(e)[k];
        ex.part(id, AnswerKind::Angle, "", false, vec![a, a * (180.0 / PI)]);
    }
}

/// The verdicts on the three angles, read as `read` (each radians, as written, unit flag).
pub(in crate::exercise) fn check(ex: &Exercise, e: EulerSet, read: &[Vec<f64>]) -> Vec<PartCheck> {
    let q = wxyz(e.q());
    let get = |k: usize, j: usize| read.get(k).and_then(|v| v.get(j)).copied().unwrap_or(f64::NAN);
    let angles = [get(0, 0), get(1, 0), get(2, 0)];
    let gives = |a: [f64; 3], order, frame| from_euler(a, order, frame).map(|r| matches(&wxyz(r), &q, true)).unwrap_or(false);
    let right = gives(angles, e.order, e.frame);
    let solution: Vec<f64> = ex.parts.iter().map(|p| p.solution[0]).collect();
    let mut out: Vec<PartCheck> = ex
        .parts
        .iter()
        .enumerate()
        .map(|(k, p)| PartCheck::new(p.id, right || same_angle(angles[k], solution[k]), read.get(k).cloned().unwrap_or_default()))
        .collect();
    if right {
        let canonical = (0..3).all(|k| same_angle(angles[k], solution[k]));
        if !canonical {
            // Problems are at lock or 30° or more from it: at lock, any split of the sum (difference) is right.
            let code = if locked(e) { RemarkCode::GimbalLock } else { RemarkCode::OtherAngles };
            for c in &mut out {
                c.remarks.push(Remark::new(code));
            }
        }
        return out;
    }
    // The readings that make the triple right: each named on every wrong part.
    let mut found: Vec<Mistake> = Vec::new();
    if gives(angles, e.order, e.other_frame()) {
        found.push(Mistake::IntrinsicForExtrinsic);
    }
    if gives(angles, e.reversed_order(), e.frame) {
        found.push(Mistake::ReversedAxisOrder);
    }
    if let Some(sequence) = e.xyz_reading(angles) {
        if gives(sequence, e.order, e.frame) {
            found.push(Mistake::AngleOrder);
        }
    }
    // Numbers without a unit (read as radians) that are right as degrees.
    let bare = (0..3).any(|k| get(k, 2) == 2.0);
    let as_degrees = [0, 1, 2].map(|k| if get(k, 2) == 2.0 { radians(get(k, 1)) } else { angles[k] });
    if bare && gives(as_degrees, e.order, e.frame) {
        found.push(Mistake::DegreesAsRadians);
    }
    let steps = ["frame", "order", "angles", "units"];
    for c in out.iter_mut().filter(|c| !c.correct) {
        c.diagnoses = found
            .iter()
            .map(|m| {
                let step = match m {
                    Mistake::IntrinsicForExtrinsic => steps[0],
                    Mistake::ReversedAxisOrder => steps[1],
                    Mistake::AngleOrder => steps[2],
                    _ => steps[3],
                };
                Diagnosis::new(*m, step)
            })
            .collect();
    }
    out
}
