//! Checking: reading typed answers, comparing them with the solution, naming every mistake
//! that reproduces a wrong one, and the remarks (−q, equal arcs, follow-through).

use super::types::{quaternion_to_axis_angle, quaternion_to_euler};
use super::diagnose::diagnose;
use super::verdict::{matches, near, negated, order_of};
use super::*;

/// Checks the answers to an exercise, one text per part (missing ones are empty).
///
/// # Errors
/// [`ErrorCode::Parse`] (with the position) for the first answer that cannot be read: no
/// verdict is given then, and nothing should count as an attempt.
pub fn check(ex: &Exercise, answers: &[&str]) -> Result<Vec<PartCheck>> {
    check_parts(ex, answers).map_err(|(_, e)| e)
}

/// [`check`], saying which answer could not be read: the index of its part, and why.
///
/// # Errors
/// The index of the first answer that cannot be read and its [`ErrorCode::Parse`] error.
pub fn check_parts(ex: &Exercise, answers: &[&str]) -> std::result::Result<Vec<PartCheck>, (usize, Error)> {
    let mut read = Vec::with_capacity(ex.parts.len());
    for (k, part) in ex.parts.iter().enumerate() {
        read.push(read_part(part, answers.get(k).copied().unwrap_or("")).map_err(|e| (k, e))?);
    }
    Ok(check_read(ex, read))
}

/// An answer as the checker needs it: its values as read, and for a quaternion part the
/// values of the same text read in the other component order (`None` when it does not read
/// so), which tells a list of four written in the wrong order.
#[derive(Clone, Debug, PartialEq)]
pub struct ReadAnswer {
    pub value: Vec<f64>,
    pub other_order: Option<Vec<f64>>,
}

/// Reads the answer to a part as [`check_parts`] does.
///
/// # Errors
/// [`ErrorCode::Parse`] (with the position) when the text cannot be read.
pub fn read_part(part: &Part, text: &str) -> Result<ReadAnswer> {
    let order = order_of(part);
    let value = read_answer(part.answer, order, text)?;
    let other_order = (part.answer == AnswerKind::Quaternion).then(|| read(text, Form::Quaternion(other_order(order))).ok()).flatten();
    Ok(ReadAnswer { value, other_order })
}

/// The other order of a list of four.
fn other_order(order: ComponentOrder) -> ComponentOrder {
    if order == ComponentOrder::Wxyz {
        ComponentOrder::Xyzw
    } else {
        ComponentOrder::Wxyz
    }
}

/// Checks answers already read ([`read_part`], one per part; missing ones are empty): no
/// text is read here, so that the checker can run where the parser is not.
#[must_use]
pub fn check_read(ex: &Exercise, read: Vec<ReadAnswer>) -> Vec<PartCheck> {
    let mut read = read;
    read.resize(ex.parts.len(), ReadAnswer { value: Vec::new(), other_order: None });
    if let Problem::ToAxisAngle(q) = ex.problem {
        let values: Vec<Vec<f64>> = read.into_iter().map(|r| r.value).collect();
        return quaternion_to_axis_angle::check(ex, q, &values);
    }
    if let Problem::QuaternionToEuler(e) = ex.problem {
        let values: Vec<Vec<f64>> = read.into_iter().map(|r| r.value).collect();
        return quaternion_to_euler::check(ex, e, &values);
    }
    let mut out = Vec::with_capacity(ex.parts.len());
    for (k, (part, answer)) in ex.parts.iter().zip(read).enumerate() {
        let value = if part.answer == AnswerKind::Matrix { upper3(&answer.value) } else { answer.value };
        out.push(verdict(ex, k, part, value, answer.other_order.as_deref()));
    }
    follow_through(ex, &mut out);
    out
}

fn verdict(ex: &Exercise, k: usize, part: &Part, value: Vec<f64>, other_order: Option<&[f64]>) -> PartCheck {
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
        c.diagnoses = diagnose(ex, k, part, &c.parsed, other_order);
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
