//! What the exercise tests share: every variant, answers written as students write them,
//! checking a list of answers, distances as the checker measures them, finding a seed.
//! Each test file uses a part of it.
#![allow(dead_code)]

use quatlab::exercise::{self, check, AnswerKind, Exercise, Kind, Part};

pub const SEEDS: u32 = 1000;

/// Every (type, level, mode) combination.
pub fn variants() -> Vec<(Kind, u8, bool)> {
    let mut out = Vec::new();
    for kind in Kind::ALL {
        for level in 1..=3 {
            out.push((kind, level, false));
            if kind == Kind::RotateVector {
                out.push((kind, level, true));
            }
        }
    }
    out
}

/// A value written as a student might: notation `style` picks among the accepted ones.
pub fn text(part: &Part, v: &[f64], style: usize) -> String {
    let n = |x: f64| format!("{x}");
    match part.answer {
        AnswerKind::Quaternion => match style % 3 {
            0 => format!("{} + {}i + {}j + {}k", n(v[0]), n(v[1]), n(v[2]), n(v[3])),
            1 => format!("({}, [{}, {}, {}])", n(v[0]), n(v[1]), n(v[2]), n(v[3])),
            _ if part.order == "xyzw" => format!("[{}, {}, {}, {}]", n(v[1]), n(v[2]), n(v[3]), n(v[0])),
            _ => format!("[{}, {}, {}, {}]", n(v[0]), n(v[1]), n(v[2]), n(v[3])),
        },
        AnswerKind::Vector | AnswerKind::Axis => format!("({}, {}, {})", n(v[0]), n(v[1]), n(v[2])),
        AnswerKind::Number => n(v[0]),
        AnswerKind::Angle => match style % 2 {
            0 => format!("{} rad", n(v[0])),
            _ => format!("{}°", n(v[1])),
        },
        AnswerKind::Matrix => match style % 2 {
            0 => v.chunks(3).map(|r| format!("{} {} {}", n(r[0]), n(r[1]), n(r[2]))).collect::<Vec<_>>().join("; "),
            _ => format!(
                "[{}]",
                v.chunks(3).map(|r| format!("[{}, {}, {}]", n(r[0]), n(r[1]), n(r[2]))).collect::<Vec<_>>().join(", ")
            ),
        },
    }
}

pub fn solution_texts(ex: &Exercise, style: usize) -> Vec<String> {
    ex.parts.iter().map(|p| text(p, &p.solution, style)).collect()
}

pub fn run(ex: &Exercise, answers: &[String]) -> Vec<exercise::PartCheck> {
    let refs: Vec<&str> = answers.iter().map(String::as_str).collect();
    check(ex, &refs).unwrap_or_else(|e| panic!("{} seed {}: {answers:?} did not read: {e}", ex.kind.name(), ex.seed))
}

/// The largest component difference, relative as the checker measures it.
pub fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs() / y.abs().max(1.0)).fold(0.0, f64::max)
}

pub fn apart(a: &[f64], b: &[f64], either_sign: bool) -> f64 {
    let d = distance(a, b);
    if either_sign {
        d.min(distance(a, &b.iter().map(|x| -x).collect::<Vec<_>>()))
    } else {
        d
    }
}

pub fn close(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && distance(a, b) < 1e-12
}

/// Finds the first seed whose problem `wanted` accepts.
pub fn find(kind: &str, level: u32, mode: &str, wanted: impl Fn(&Exercise) -> bool) -> Exercise {
    (0..10_000).map(|s| exercise::generate(kind, s, level, mode).unwrap()).find(|e| wanted(e)).expect("a seed with that problem")
}

pub fn verdict(ex: &Exercise, answer: &str) -> (bool, Option<&'static str>) {
    let v = check(ex, &[answer]).unwrap_or_else(|e| panic!("{answer:?}: {e}"));
    (v[0].correct, v[0].diagnosis().map(|d| d.code.code()))
}

pub fn given_q(ex: &Exercise, name: &str) -> glam::DQuat {
    let v = &ex.given.iter().find(|g| g.name == name).unwrap().values;
    glam::DQuat::from_xyzw(v[1], v[2], v[3], v[0])
}

pub fn codes(v: &exercise::PartCheck) -> Vec<&'static str> {
    v.diagnoses.iter().map(|d| d.code.code()).collect()
}

pub fn given_q_or_axis(ex: &Exercise) -> glam::DQuat {
    let (a, t) = (&ex.given[0].values, ex.given[1].values[0]);
    glam::DQuat::from_axis_angle(glam::DVec3::new(a[0], a[1], a[2]).normalize(), t)
}

pub fn quat_text(q: glam::DQuat) -> String {
    format!("{} + {}i + {}j + {}k", q.w, q.x, q.y, q.z).replace("+ -", "- ")
}
