//! Read-back: what a wrong rotation answer is, when no named mistake explains it, so that
//! any compound slip still gets a true, specific sentence ("your q is the rotation by 120°
//! about −z"; "your matrix is not a rotation: its columns are not unit").

use super::*;

/// What a wrong rotation answer is.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Reading {
    /// A quaternion (divided by its `norm`) or a matrix (`norm` 1) read as a rotation: by
    /// `angle` degrees, 0–180, about the unit `axis` ((0, 0, 0) for no turn).
    Rotation { angle: f64, axis: [f64; 3], norm: f64 },
    /// A matrix that is no rotation, and why: `columns-not-unit`, `columns-not-perpendicular`
    /// or `reflection` (determinant −1).
    NotRotation { reason: &'static str },
    /// A rotated vector that is v turned about the problem's unit axis: by `angle` degrees,
    /// −180 to 180 (positive: the sense of the axis).
    Turned { angle: f64, axis: [f64; 3] },
    /// A rotated vector that is not v turned about the problem's unit axis: its component
    /// `along` it, where v has `expected` (a turn about the axis keeps it).
    OffAxis { along: f64, expected: f64, axis: [f64; 3] },
    /// An angle and axis (quaternion-to-axis-angle): the unit quaternion (w, x, y, z) of
    /// that turn, with w ≥ 0, to compare with q/‖q‖ (the axis divided by its length).
    AxisAngle { quaternion: [f64; 4] },
}

/// The unit quaternion of a turn by `angle` radians about `axis` (any length), w ≥ 0; none
/// for a zero axis.
pub(super) fn axis_angle_reading(angle: f64, axis: DVec3) -> Option<Reading> {
    let n = axis.try_normalize()?;
    let q = raw_rotation(n, angle);
    let q = if q.w < 0.0 { -q } else { q };
    angle.is_finite().then_some(Reading::AxisAngle { quaternion: [q.w, q.x, q.y, q.z] })
}

/// The rotation of a quaternion, as a reading (none for 0).
fn rotation_of(q: DQuat) -> Option<Reading> {
    let norm = q.length();
    let (axis, angle) = quat::to_axis_angle(q).ok()?;
    let axis = if angle == 0.0 { [0.0; 3] } else { axis.to_array() };
    Some(Reading::Rotation { angle: angle * (180.0 / PI), axis, norm })
}

impl Exercise {
    /// What a wrong answer to a part about a rotation is (a rotation quaternion, a matrix, a
    /// rotated vector); `None` for other parts, and for answers of no size.
    #[must_use]
    pub fn read_back(&self, part: &Part, value: &[f64]) -> Option<Reading> {
        if value.iter().any(|x| !x.is_finite()) {
            return None;
        }
        match (part.answer, value) {
            (AnswerKind::Quaternion, &[w, x, y, z]) if part.rotation => rotation_of(DQuat::from_xyzw(x, y, z, w)),
            (AnswerKind::Matrix, m) if m.len() == 9 => {
                let c = |j: usize| DVec3::new(m[j], m[3 + j], m[6 + j]);
                let (c0, c1, c2) = (c(0), c(1), c(2));
                if [c0, c1, c2].iter().any(|c| (c.length() - 1.0).abs() > NORM_TOLERANCE) {
                    return Some(Reading::NotRotation { reason: "columns-not-unit" });
                }
                if [c0.dot(c1), c0.dot(c2), c1.dot(c2)].iter().any(|d| d.abs() > NORM_TOLERANCE) {
                    return Some(Reading::NotRotation { reason: "columns-not-perpendicular" });
                }
                if c0.cross(c1).dot(c2) < 0.0 {
                    return Some(Reading::NotRotation { reason: "reflection" });
                }
                let q = DQuat::from_mat3(&glam::DMat3::from_cols(c0, c1, c2));
                rotation_of(q).map(|r| match r {
                    Reading::Rotation { angle, axis, .. } => Reading::Rotation { angle, axis, norm: 1.0 },
                    other => other,
                })
            }
            (AnswerKind::Vector, &[x, y, z]) => {
                let Problem::Rotate(r, v) = self.problem else {
                    return None;
                };
                let (v, a) = (v3(v), DVec3::new(x, y, z));
                let n = v3(r.dir()).normalize_or_zero(); // the axis as given (positive angles turn about it)
                let (along, expected) = (a.dot(n), v.dot(n));
                if (along - expected).abs() > NORM_TOLERANCE * v.length().max(1.0) {
                    return Some(Reading::OffAxis { along, expected, axis: n.to_array() });
                }
                let (a_perp, v_perp) = (a - along * n, v - expected * n);
                if (a_perp.length() - v_perp.length()).abs() > NORM_TOLERANCE * v.length().max(1.0) {
                    return None; // another length: length-changed says it
                }
                let angle = n.dot(v_perp.cross(a_perp)).atan2(v_perp.dot(a_perp));
                Some(Reading::Turned { angle: angle * (180.0 / PI), axis: n.to_array() })
            }
            _ => None,
        }
    }
}
