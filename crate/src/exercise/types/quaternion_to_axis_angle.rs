//! quaternion-to-axis-angle: the angle (0°–180°) and unit axis of a quaternion (not unit at
//! level 3). The angle and the axis are checked together, since θ about n and −θ (or
//! 360° − θ) about −n are the same rotation; a wrong pair is blamed on the part that must
//! change, given that the angle asked is from 0° to 180°.

use super::super::readback::axis_angle_reading;
use super::super::verdict::{near, same_angle};
use super::*;

/// The problem of a level, every choice an integer from `rng`.
pub(in crate::exercise) fn draw(level: u8, rng: &mut Rng) -> Problem {
    match level {
        1 => Problem::ToAxisAngle(turn(rng, &[&COORD, &DIAG2], &TURNS_POSITIVE)),
        2 => Problem::ToAxisAngle(turn(rng, &[&DIAG2, &DIAG3, &DIAG122], &TURNS_POSITIVE)),
        _ => {
            // Not unit: k times a rotation, with k = √2 giving integers such as 1 + i.
            let k = rng.pick(&[2.0, 3.0, 0.5, std::f64::consts::SQRT_2]);
            Problem::ToAxisAngle(turn(rng, &[&COORD, &DIAG2, &DIAG3], &TURNS_POSITIVE) * k)
        }
    }
}

/// The given values and the parts, with their solutions.
pub(in crate::exercise) fn fill(ex: &mut Exercise, q: DQuat) {
    let g = &mut ex.given;
    g.push(Given { name: "q", kind: "quaternion", values: wxyz(q) });
    let (axis, angle) = quat::to_axis_angle(q).unwrap_or((DVec3::X, 0.0));
    ex.part("angle", AnswerKind::Angle, "", false, vec![angle, angle * (180.0 / PI)]);
    ex.part("axis", AnswerKind::Axis, "", false, xyz(axis));
}

/// The verdicts on the angle and the axis of `q`, read as `read` (angle, axis).
pub(in crate::exercise) fn check(ex: &Exercise, q: DQuat, read: &[Vec<f64>]) -> Vec<PartCheck> {
    let get = |k: usize| ex.parts.get(k).map_or(&[][..], |p| &p.solution[..]);
    let (theta, n) = (get(0).first().copied().unwrap_or(0.0), get(1));
    let n = DVec3::new(n.first().copied().unwrap_or(1.0), n.get(1).copied().unwrap_or(0.0), n.get(2).copied().unwrap_or(0.0));
    let angle = read.first().cloned().unwrap_or_default();
    let axis = read.get(1).cloned().unwrap_or_default();
    let a = DVec3::new(axis.first().copied().unwrap_or(0.0), axis.get(1).copied().unwrap_or(0.0), axis.get(2).copied().unwrap_or(0.0));
    let (rad, written, unit_flag) = (angle.first().copied().unwrap_or(0.0), angle.get(1).copied().unwrap_or(0.0), angle.get(2).copied().unwrap_or(0.0));
    // +1 along n, −1 along −n, 0 otherwise; then whether it is a unit vector.
    let along = a.cross(n).length() <= TOLERANCE * a.length().max(1.0) && a.length() > TOLERANCE;
    let sign = if along { a.dot(n).signum() } else { 0.0 };
    let unit = near(&axis, &n.to_array()) || near(&axis, &(-n).to_array());
    // A half turn (or none) is the same about n and −n.
    let either_way = same_angle(theta, -theta);
    // An angle in the range asked, 0°–180°: then only θ about n is right.
    let in_range = (-TOLERANCE..=PI + TOLERANCE).contains(&rad);
    let flipped_axis = sign < 0.0 && in_range && !either_way;
    let mut axis_check = PartCheck::new("axis", unit && !flipped_axis, axis);
    if !unit && along {
        axis_check.diagnoses.push(Diagnosis::new(Mistake::UnnormalizedAxis, "axis"));
    }
    if flipped_axis {
        // θ asked between 0° and 180°: the axis is n as q gives it, not −n.
        axis_check.diagnoses.push(Diagnosis::new(Mistake::OppositeSense, "axis"));
    }
    // The angles that go with the axis given: θ about n; about −n, θ is blamed on the axis
    // and −θ (300° for 60°) is the same rotation; either, when the axis is not along n.
    let targets: Vec<f64> = if sign > 0.0 { vec![theta] } else { vec![theta, -theta] };
    let any = |f: &dyn Fn(f64) -> bool| targets.iter().any(|t| f(*t));
    let mut angle_check = PartCheck::new("angle", any(&|t| same_angle(rad, t)), angle);
    if angle_check.correct && !in_range {
        // The same rotation, but the angle is outside the 0°–180° asked (300° about −n).
        angle_check.remarks.push(Remark::new(RemarkCode::OutsideRange));
    }
    if !angle_check.correct {
        // 2 arccos w of q as given, when q is not unit (and arccos w exists).
        let raw = ((q.length() - 1.0).abs() > 1e-9 && q.w.abs() <= 1.0).then(|| 2.0 * q.w.acos());
        let fits = [
            (Mistake::OppositeSense, "angle", sign > 0.0 && same_angle(rad, -theta)),
            (Mistake::DegreesAsRadians, "angle", unit_flag == 2.0 && any(&|t| same_angle(radians(written), t))),
            (Mistake::HalfAngle, "angle", any(&|t| same_angle(rad, t / 2.0) || same_angle(rad, -t / 2.0))),
            (Mistake::UnnormalizedQuaternion, "normalize", raw.is_some_and(|r| same_angle(rad, r) || same_angle(rad, -r))),
        ];
        angle_check.diagnoses = fits.iter().filter(|f| f.2).map(|&(code, step, _)| Diagnosis::new(code, step)).collect();
    }
    // A wrong pair no mistake explains: the rotation it is, as a unit quaternion.
    let mut out = vec![angle_check, axis_check];
    if out.iter().all(|c| c.diagnoses.is_empty()) {
        if let (Some(c), Some(reading)) = (out.iter_mut().find(|c| !c.correct), axis_angle_reading(rad, a)) {
            c.remarks.push(Remark { reading: Some(reading), ..Remark::new(RemarkCode::ReadBack) });
        }
    }
    out
}
