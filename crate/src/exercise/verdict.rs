//! What a check gives back (the verdict on a part, its diagnoses and remarks), how an answer
//! is read, and the comparisons every check is made of; apart from `check`, so that the
//! per-type checks (`axis_angle`, `diagnose`) and `check` all import it and not each other.

use super::*;

/// Reads an answer in the notation of its kind; quaternion lists of four in `order`.
///
/// Values: (w, x, y, z); (x, y, z); the number; for angles (radians, the number as
/// written, 0 = rad, 1 = deg, 2 = no unit: radians); for matrices the 9 values (3×3) or 16
/// (4×4) row-major, as written.
///
/// # Errors
/// [`ErrorCode::Parse`] at the offending character.
pub fn read_answer(kind: AnswerKind, order: ComponentOrder, text: &str) -> Result<Vec<f64>> {
    match kind {
        AnswerKind::Quaternion => read(text, Form::Quaternion(order)),
        AnswerKind::Vector => read(text, Form::List(Count::Exactly(3), "the vector")),
        AnswerKind::Axis => read(text, Form::List(Count::Exactly(3), "the axis")),
        AnswerKind::Number => read(text, Form::Number),
        AnswerKind::Angle => {
            let mut v = read(text, Form::Angle(AngleUnit::Radians))?;
            // A bare number reads differently with degrees as the default.
            let as_degrees = read(text, Form::Angle(AngleUnit::Degrees))?;
            if as_degrees.get(2) != v.get(2) {
                if let Some(unit) = v.get_mut(2) {
                    *unit = 2.0;
                }
            }
            Ok(v)
        }
        AnswerKind::Matrix => read(text, Form::Matrix(3)).or_else(|e| read(text, Form::Matrix(4)).map_err(|_| e)),
    }
}

/// The order of a part's list of four.
pub(super) fn order_of(part: &Part) -> ComponentOrder {
    if part.order == "xyzw" {
        ComponentOrder::Xyzw
    } else {
        ComponentOrder::Wxyz
    }
}

/// A mistake that reproduces an answer, and the id of the solution step where it happens.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Diagnosis {
    pub code: Mistake,
    pub step: &'static str,
    /// Which wrong form of the mistake gave the answer, where it has several (see
    /// [`Candidate::form`]); empty otherwise.
    #[serde(skip_serializing_if = "str::is_empty")]
    pub form: &'static str,
}

impl Diagnosis {
    pub(super) fn new(code: Mistake, step: &'static str) -> Diagnosis {
        Diagnosis { code, step, form: "" }
    }
}

/// A note on an answer that is not a mistake of its own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RemarkCode {
    /// −q accepted for q: the same rotation (in rotate-vector's steps, (−q) p for q p).
    Negated,
    /// q₁·q₂ = 0 in slerp: both arcs are equally short, and both are accepted (said on
    /// right answers only).
    EqualArcs,
    /// Wrong, but right for the student's own wrong earlier answer(s): half credit.
    FollowThrough,
    /// quaternion-to-axis-angle: the same rotation, with an angle outside 0°–180° (300°
    /// about −n for 60° about n): right, but not in the range asked.
    OutsideRange,
    /// rotate-vector's steps: (q/‖q‖) p accepted for q p: the same rotation, since ‖q‖
    /// cancels in q p q⁻¹.
    Normalized,
    /// A wrong rotation answer that no named mistake explains, read back: the rotation it
    /// is, or why it is none ([`Reading`]).
    ReadBack,
    /// quaternion-to-euler at gimbal lock: only the sum (or difference) of the first and
    /// third angles is determined, so any split of it is right.
    GimbalLock,
    /// quaternion-to-euler: the other set of angles of the same rotation (a + 180°,
    /// 180° − b, c + 180° for a Tait–Bryan order): right, not the one in the usual ranges.
    OtherAngles,
}

impl RemarkCode {
    /// Every remark, in declaration order (the order of its code table).
    pub const ALL: [RemarkCode; 8] = [
        RemarkCode::Negated,
        RemarkCode::EqualArcs,
        RemarkCode::FollowThrough,
        RemarkCode::OutsideRange,
        RemarkCode::Normalized,
        RemarkCode::ReadBack,
        RemarkCode::GimbalLock,
        RemarkCode::OtherAngles,
    ];

    /// The stable code: `negated`, `equal-arcs`, `follow-through`, `outside-range`,
    /// `normalized`, `read-back`, `gimbal-lock`, `other-angles`.
    #[must_use]
    pub fn code(self) -> &'static str {
        ["negated", "equal-arcs", "follow-through", "outside-range", "normalized", "read-back", "gimbal-lock", "other-angles"][self as usize]
    }
}

impl Serialize for RemarkCode {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.serialize_str(self.code())
    }
}

/// A remark on one part.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Remark {
    pub code: RemarkCode,
    /// For follow-through: the ids of the earlier parts whose wrong answers it follows.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub parts: Vec<&'static str>,
    /// For read-back: what the answer is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reading: Option<Reading>,
}

impl Remark {
    pub(super) fn new(code: RemarkCode) -> Remark {
        Remark { code, parts: Vec::new(), reading: None }
    }
}

/// The verdict on one part.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PartCheck {
    pub part: &'static str,
    pub correct: bool,
    /// 1 when right, ½ for follow-through, else 0.
    pub credit: f64,
    /// Every mistake that reproduces the answer, the most specific first (empty when right
    /// or when no known mistake fits).
    pub diagnoses: Vec<Diagnosis>,
    pub remarks: Vec<Remark>,
    /// The answer as read (see [`read_answer`]).
    pub parsed: Vec<f64>,
}

impl PartCheck {
    pub(super) fn new(part: &'static str, correct: bool, parsed: Vec<f64>) -> PartCheck {
        PartCheck { part, correct, credit: if correct { 1.0 } else { 0.0 }, diagnoses: Vec::new(), remarks: Vec::new(), parsed }
    }

    /// The most specific mistake, if any.
    #[must_use]
    pub fn diagnosis(&self) -> Option<&Diagnosis> {
        self.diagnoses.first()
    }
}

#[inline(never)]
pub(super) fn near(a: &[f64], b: &[f64]) -> bool {
    let tolerance = TOLERANCE * size(b);
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tolerance)
}

pub(super) fn negated(v: &[f64]) -> Vec<f64> {
    v.iter().map(|x| -x).collect()
}

/// `a` matches `b`, or −b where the sign does not matter.
#[inline(never)]
pub(super) fn matches(a: &[f64], b: &[f64], either_sign: bool) -> bool {
    near(a, b) || (either_sign && near(a, &negated(b)))
}

/// Whether two angles (radians) are the same turn, within the tolerance.
#[inline(never)]
pub(super) fn same_angle(a: f64, b: f64) -> bool {
    // floor, not rem_euclid: the same reduction without pulling fmod into the wasm.
    let turns = (a - b) / (2.0 * PI);
    let d = (turns - turns.floor()) * (2.0 * PI);
    d.min(2.0 * PI - d) <= TOLERANCE
}
