//! Checking: reading typed answers, comparing them with the solution, naming every mistake
//! that reproduces a wrong one, and the remarks (−q, equal arcs, follow-through).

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
fn order_of(part: &Part) -> ComponentOrder {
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
}

/// A note on an answer that is not a mistake of its own.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RemarkCode {
    /// −q accepted for q: the same rotation.
    Negated,
    /// q₁·q₂ = 0 in slerp: both arcs are equally short, and both are accepted.
    EqualArcs,
    /// Wrong, but right for the student's own wrong earlier answer(s): half credit.
    FollowThrough,
    /// quaternion-to-axis-angle: the same rotation, with an angle outside 0°–180° (300°
    /// about −n for 60° about n): right, but not in the range asked.
    OutsideRange,
}

impl RemarkCode {
    /// The stable code: `negated`, `equal-arcs`, `follow-through`, `outside-range`.
    #[must_use]
    pub fn code(self) -> &'static str {
        ["negated", "equal-arcs", "follow-through", "outside-range"][self as usize]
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
}

impl Remark {
    fn new(code: RemarkCode) -> Remark {
        Remark { code, parts: Vec::new() }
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
    fn new(part: &'static str, correct: bool, parsed: Vec<f64>) -> PartCheck {
        PartCheck { part, correct, credit: if correct { 1.0 } else { 0.0 }, diagnoses: Vec::new(), remarks: Vec::new(), parsed }
    }

    /// The most specific mistake, if any.
    #[must_use]
    pub fn diagnosis(&self) -> Option<&Diagnosis> {
        self.diagnoses.first()
    }
}

#[inline(never)]
fn near(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= TOLERANCE * y.abs().max(1.0))
}

fn negated(v: &[f64]) -> Vec<f64> {
    v.iter().map(|x| -x).collect()
}

/// `a` matches `b`, or −b where the sign does not matter.
#[inline(never)]
fn matches(a: &[f64], b: &[f64], either_sign: bool) -> bool {
    near(a, b) || (either_sign && near(a, &negated(b)))
}

/// Whether two angles (radians) are the same turn, within the tolerance.
#[inline(never)]
fn same_angle(a: f64, b: f64) -> bool {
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
    let other = ex.other_solutions(k).iter().any(|s| matches(&value, s, part.rotation));
    let mut c = PartCheck::new(part.id, right || minus || other, value);
    if minus {
        c.remarks.push(Remark::new(RemarkCode::Negated));
    }
    if ex.equal_arcs() {
        c.remarks.push(Remark::new(RemarkCode::EqualArcs));
    }
    if !c.correct {
        c.diagnoses = diagnose(ex, k, part, &c.parsed, text);
    }
    c
}

/// A later part that is wrong, but right for the student's own wrong earlier answers: an
/// inverse from their own q* and ‖q‖, a rotated vector from their own q p.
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
                let mut fits = vec![xyz(mul(p, q.conjugate() / q.length_squared()).xyz())];
                if opposite {
                    fits.push(xyz(mul(p, q / q.length_squared()).xyz()));
                }
                fits
            });
            (1, own, vec![qp.part])
        }
        _ => return,
    };
    if let (Some(expected), Some(c)) = (expected, out.get_mut(k)) {
        if expected.iter().any(|e| near(&c.parsed, e)) {
            c.credit = 0.5;
            c.remarks.push(Remark { code: RemarkCode::FollowThrough, parts: from });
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

/// Every mistake that reproduces `value`, once each, in the order of [`Exercise::mistakes`].
fn diagnose(ex: &Exercise, k: usize, part: &Part, value: &[f64], text: &str) -> Vec<Diagnosis> {
    let mut out: Vec<Diagnosis> = Vec::new();
    for c in ex.mistakes(k) {
        if matches(value, &c.value, part.rotation) && !out.iter().any(|d| d.code == c.mistake) {
            out.push(Diagnosis { code: c.mistake, step: c.step });
        }
    }
    if part.answer == AnswerKind::Quaternion {
        // A list of four read in the other order: the text reads differently then.
        let other = if order_of(part) == ComponentOrder::Wxyz { ComponentOrder::Xyzw } else { ComponentOrder::Wxyz };
        if let Ok(v) = read(text, Form::Quaternion(other)) {
            if v != value && matches(&v, &part.solution, part.rotation) {
                let step = match ex.kind {
                    Kind::Multiply => "product",
                    Kind::RotateVector => "qp",
                    Kind::Compose => "product",
                    _ => part.id,
                };
                out.push(Diagnosis { code: Mistake::ComponentOrder, step });
            }
        }
    }
    if out.is_empty() {
        if let Some(d) = size_changed(ex, part, value) {
            out.push(d);
        }
    }
    out
}

/// The fallback when no mistake fits: a rotation quaternion that is not unit, or a rotated
/// vector that is not as long as v (beyond [`NORM_TOLERANCE`]).
fn size_changed(ex: &Exercise, part: &Part, value: &[f64]) -> Option<Diagnosis> {
    let length = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    match (ex.problem, part.answer) {
        (_, AnswerKind::Quaternion) if part.rotation && value.len() == 4 => {
            let step = match ex.kind {
                Kind::Compose => "product",
                Kind::Slerp => "result",
                _ => "q",
            };
            ((length(value) - 1.0).abs() > NORM_TOLERANCE).then_some(Diagnosis { code: Mistake::NotUnit, step })
        }
        (Problem::Rotate(_, v), AnswerKind::Vector) if value.len() == 3 => {
            let want = v3(v).length();
            ((length(value) - want).abs() > NORM_TOLERANCE * want.max(1.0)).then_some(Diagnosis { code: Mistake::LengthChanged, step: "result" })
        }
        _ => None,
    }
}

/// Angle and axis are checked together: θ about n and −θ (or 360° − θ) about −n are the
/// same rotation.
fn check_axis_angle(ex: &Exercise, q: DQuat, read: &[Vec<f64>]) -> Vec<PartCheck> {
    let get = |k: usize| ex.parts.get(k).map_or(&[][..], |p| &p.solution[..]);
    let (theta, n) = (get(0).first().copied().unwrap_or(0.0), get(1));
    let n = DVec3::new(n.first().copied().unwrap_or(1.0), n.get(1).copied().unwrap_or(0.0), n.get(2).copied().unwrap_or(0.0));
    let angle = read.first().cloned().unwrap_or_default();
    let axis = read.get(1).cloned().unwrap_or_default();
    let a = DVec3::new(axis.first().copied().unwrap_or(0.0), axis.get(1).copied().unwrap_or(0.0), axis.get(2).copied().unwrap_or(0.0));
    let (na, nn) = (n.to_array(), (-n).to_array());
    // +1 along n, −1 along −n, 0 otherwise; then whether it is a unit vector.
    let along = a.cross(n).length() <= TOLERANCE * a.length().max(1.0) && a.length() > TOLERANCE;
    let sign = if along { a.dot(n).signum() } else { 0.0 };
    let unit = near(&axis, &na) || near(&axis, &nn);
    let mut axis_check = PartCheck::new("axis", unit, axis);
    if !unit && along {
        axis_check.diagnoses.push(Diagnosis { code: Mistake::UnnormalizedAxis, step: "axis" });
    }
    let (rad, written, unit_flag) = (angle.first().copied().unwrap_or(0.0), angle.get(1).copied().unwrap_or(0.0), angle.get(2).copied().unwrap_or(0.0));
    // The angles that go with the axis given (either, when it is not along n).
    let targets: Vec<f64> = if sign == 0.0 { vec![theta, -theta] } else { vec![sign * theta] };
    let any = |f: &dyn Fn(f64) -> bool| targets.iter().any(|t| f(*t));
    let mut angle_check = PartCheck::new("angle", any(&|t| same_angle(rad, t)), angle);
    if angle_check.correct && !(-TOLERANCE..=PI + TOLERANCE).contains(&rad) {
        // The same rotation, but the angle is outside the 0°–180° asked (300° about −n).
        angle_check.remarks.push(Remark::new(RemarkCode::OutsideRange));
    }
    if !angle_check.correct {
        // 2 arccos w of q as given, when q is not unit (and arccos w exists).
        let raw = ((q.length() - 1.0).abs() > 1e-9 && q.w.abs() <= 1.0).then(|| 2.0 * q.w.acos());
        let fits = [
            (Mistake::OppositeSense, "axis", sign != 0.0 && same_angle(rad, -sign * theta)),
            (Mistake::DegreesAsRadians, "angle", unit_flag == 2.0 && any(&|t| same_angle(radians(written), t))),
            (Mistake::HalfAngle, "angle", any(&|t| same_angle(rad, t / 2.0) || same_angle(rad, -t / 2.0))),
            (Mistake::UnnormalizedQuaternion, "normalize", raw.is_some_and(|r| same_angle(rad, r) || same_angle(rad, -r))),
        ];
        angle_check.diagnoses = fits.iter().filter(|f| f.2).map(|&(code, step, _)| Diagnosis { code, step }).collect();
    }
    vec![angle_check, axis_check]
}
