//! Checking: reading typed answers, comparing them with the solution, naming every mistake
//! that reproduces a wrong one, and the remarks (−q, equal arcs, follow-through).

use super::axis_angle::check_axis_angle;
use super::diagnose::diagnose;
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
}

impl RemarkCode {
    /// The stable code: `negated`, `equal-arcs`, `follow-through`, `outside-range`,
    /// `normalized`, `read-back`.
    #[must_use]
    pub fn code(self) -> &'static str {
        ["negated", "equal-arcs", "follow-through", "outside-range", "normalized", "read-back"][self as usize]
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

/// Checks the answers to an exercise, one text per part (missing ones are empty).
///
/// # Errors
/// [`ErrorCode::Parse`] (with the position) for the first answer that cannot be read: no
/// verdict is given then, and nothing should count as an attempt.
pub fn check(ex: &Exercise, answers: &[&str]) -> Result<Vec<PartCheck>> {
    let mut read = Vec::with_capacity(ex.parts.len());
    for (k, part) in ex.parts.iter().enumerate() {
        read.push(read_answer(part.answer, order_of(part), answers.get(k).copied().unwrap_or(""))?);
    }
    if let Problem::ToAxisAngle(q) = ex.problem {
        return Ok(check_axis_angle(ex, q, &read));
    }
    let mut out = Vec::with_capacity(ex.parts.len());
    for (k, (part, value)) in ex.parts.iter().zip(read).enumerate() {
        let value = if part.answer == AnswerKind::Matrix { upper3(&value) } else { value };
        out.push(verdict(ex, k, part, value, answers.get(k).copied().unwrap_or("")));
    }
    follow_through(ex, &mut out);
    Ok(out)
}

fn verdict(ex: &Exercise, k: usize, part: &Part, value: Vec<f64>, text: &str) -> PartCheck {
    let right = near(&value, &part.solution);
    let minus = !right && part.rotation && near(&value, &negated(&part.solution));
    let other = if right || minus { None } else { ex.alternatives(k).into_iter().find(|(s, _)| matches(&value, s, part.rotation)) };
    let mut c = PartCheck::new(part.id, right || minus || other.is_some(), value);
    if minus {
        c.remarks.push(Remark::new(RemarkCode::Negated));
    }
    for code in other.map(|(_, codes)| codes).unwrap_or_default() {
        c.remarks.push(Remark::new(code));
    }
    if c.correct && ex.equal_arcs() {
        c.remarks.push(Remark::new(RemarkCode::EqualArcs));
    }
    if !c.correct {
        c.diagnoses = diagnose(ex, k, part, &c.parsed, text);
        // No named mistake (or only the size fallback of a quaternion): say what it is.
        if c.diagnoses.iter().all(|d| d.code == Mistake::NotUnit) {
            if let Some(reading) = ex.read_back(part, &c.parsed) {
                c.remarks.push(Remark { reading: Some(reading), ..Remark::new(RemarkCode::ReadBack) });
            }
        }
    }
    c
}

/// A later part that is wrong, but right for the student's own wrong earlier answers: an
/// inverse from their own q* and ‖q‖; a rotated vector from their own q p, where (their q p)
/// q⁻¹ is a vector (real part 0), so that their q p could do the job.
fn follow_through(ex: &Exercise, out: &mut [PartCheck]) {
    let wrong: Vec<bool> = out.iter().map(|c| !c.correct).collect();
    let quaternion = |v: &[f64]| (v.len() == 4).then(|| DQuat::from_xyzw(v[1], v[2], v[3], v[0]));
    let (k, expected, from): (usize, Option<Vec<Vec<f64>>>, Vec<&'static str>) = match (ex.problem, &*out) {
        (Problem::Inverse(_), [conj, norm, _]) if wrong[2] && (wrong[0] || wrong[1]) => {
            let n2 = norm.parsed.first().map_or(0.0, |n| n * n);
            let own = quaternion(&conj.parsed).filter(|_| n2 != 0.0).map(|c| vec![wxyz(c / n2)]);
            let from = [(wrong[0], conj.part), (wrong[1], norm.part)].iter().filter(|(w, _)| *w).map(|(_, p)| *p).collect();
            (2, own, from)
        }
        (Problem::Rotate(r, _), [qp, _]) if wrong[0] && wrong[1] => {
            let q = r.q();
            // (their q p) q⁻¹; and where their q p is q* p (the opposite turn), (their q p)
            // times the inverse of their own q, q*: (q*)⁻¹ = q/‖q‖².
            let opposite = qp.diagnoses.iter().any(|d| d.code == Mistake::OppositeSense);
            let own = quaternion(&qp.parsed).map(|p| {
                let mut inverses = vec![q.conjugate() / q.length_squared()];
                if opposite {
                    inverses.push(q / q.length_squared());
                }
                let pure = |r: &DQuat| r.w.abs() <= TOLERANCE * size(&wxyz(*r));
                inverses.into_iter().map(|inverse| mul(p, inverse)).filter(pure).map(|r| xyz(r.xyz())).collect()
            });
            (1, own, vec![qp.part])
        }
        _ => return,
    };
    if let (Some(expected), Some(c)) = (expected, out.get_mut(k)) {
        if expected.iter().any(|e| near(&c.parsed, e)) {
            c.credit = 0.5;
            // Their own earlier answer explains this one: no read-back besides.
            c.remarks.retain(|r| r.code != RemarkCode::ReadBack);
            c.remarks.push(Remark { parts: from, ..Remark::new(RemarkCode::FollowThrough) });
        }
    }
}

/// The 3×3 part of a 4×4 homogeneous matrix (NaN where it is not one: never right), or a
/// 3×3 matrix as it is.
fn upper3(m: &[f64]) -> Vec<f64> {
    if m.len() != 16 {
        return m.to_vec();
    }
    let homogeneous = near(&[m[3], m[7], m[11], m[12], m[13], m[14], m[15]], &[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    (0..9).map(|k| if homogeneous { m[(k / 3) * 4 + k % 3] } else { f64::NAN }).collect()
}
