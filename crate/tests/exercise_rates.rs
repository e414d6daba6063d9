//! The acceptance and diagnosis rates, measured over every type, level and mode (issue 18's
//! "done when"): every right answer in every notation is accepted (−q, equivalent
//! axis–angle forms, both list notations, the other arc at equal arcs, rotate-vector's
//! (−q) p and (q/‖q‖) p, three significant figures), no wrong answer is accepted, every
//! named mistake is produced by its mistake and never by a right answer.
//!
//! `QUATLAB_RATE_SEEDS` sets the seeds per type and level (default 250, a few seconds);
//! the figures reported in the closing note are for 1000:
//! `QUATLAB_RATE_SEEDS=1000 cargo test -p quatlab --release --test exercise_rates -- --nocapture`.

use quatlab::exercise::{check, AnswerKind, Exercise, Kind, Mistake, Part, PartCheck, RemarkCode};
use std::collections::BTreeMap;

fn seeds() -> u32 {
    std::env::var("QUATLAB_RATE_SEEDS").ok().and_then(|s| s.parse().ok()).unwrap_or(250)
}

/// A number in full, or to `decimals`.
fn num(x: f64, decimals: Option<usize>) -> String {
    match decimals {
        Some(d) => format!("{x:.d$}"),
        None => format!("{x}"),
    }
}

/// Every notation of a value a student may write for a part (full precision or rounded).
fn notations(part: &Part, v: &[f64], decimals: Option<usize>) -> Vec<String> {
    let n = |x: f64| num(x, decimals);
    match part.answer {
        AnswerKind::Quaternion => {
            let list = if part.order == "xyzw" { [v[1], v[2], v[3], v[0]] } else { [v[0], v[1], v[2], v[3]] };
            vec![
                format!("{} + {}i + {}j + {}k", n(v[0]), n(v[1]), n(v[2]), n(v[3])),
                format!("{}i + {}j + {}k + {}", n(v[1]), n(v[2]), n(v[3]), n(v[0])),
                format!("({}, [{}, {}, {}])", n(v[0]), n(v[1]), n(v[2]), n(v[3])),
                format!("[{}, {}, {}, {}]", n(list[0]), n(list[1]), n(list[2]), n(list[3])),
            ]
        }
        AnswerKind::Vector | AnswerKind::Axis => vec![format!("({}, {}, {})", n(v[0]), n(v[1]), n(v[2])), format!("[{}, {}, {}]", n(v[0]), n(v[1]), n(v[2]))],
        AnswerKind::Number => vec![n(v[0])],
        AnswerKind::Angle => vec![format!("{} rad", n(v[0])), format!("{}°", n(v[1]))],
        AnswerKind::Matrix => vec![
            v.chunks(3).map(|r| format!("{} {} {}", n(r[0]), n(r[1]), n(r[2]))).collect::<Vec<_>>().join("; "),
            format!("[{}]", v.chunks(3).map(|r| format!("[{}, {}, {}]", n(r[0]), n(r[1]), n(r[2]))).collect::<Vec<_>>().join(", ")),
        ],
    }
}

/// Decimals for three significant figures of an answer of this size.
fn three_figures(v: &[f64]) -> usize {
    let size = v.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-9);
    (3 - size.log10().ceil() as i32).max(0) as usize
}

fn run(ex: &Exercise, answers: &[String]) -> Vec<PartCheck> {
    let refs: Vec<&str> = answers.iter().map(String::as_str).collect();
    check(ex, &refs).unwrap_or_else(|e| panic!("{} level {} seed {}: {answers:?} did not read: {e}", ex.kind.name(), ex.level, ex.seed))
}

fn negated(v: &[f64]) -> Vec<f64> {
    v.iter().map(|x| -x).collect()
}

#[derive(Default)]
struct Tally {
    right: usize,
    right_accepted: usize,
    right_diagnosed: usize,
    wrong: usize,
    wrong_accepted: usize,
    mistakes: usize,
    mistakes_named: usize,
}

impl Tally {
    /// Counts a wrong answer made by the mistake `code`, and whether the check named it (in all and by code).
    fn mistake(&mut self, by_code: &mut BTreeMap<&'static str, (usize, usize)>, code: &'static str, named: bool) {
        self.mistakes += 1;
        self.mistakes_named += usize::from(named);
        let e = by_code.entry(code).or_default();
        e.0 += 1;
        e.1 += usize::from(named);
    }
}

/// Whether `value` is (within a hair) one of the right answers of part `k`: a mistake that
/// coincides with one is right there, and is not counted.
fn is_right(ex: &Exercise, k: usize, value: &[f64]) -> bool {
    let part = &ex.parts[k];
    let scale = value.iter().chain(&part.solution).fold(0.0f64, |a, x| a.max(x.abs())).max(1e-9);
    let same = |s: &[f64]| s.len() == value.len() && s.iter().zip(value).all(|(a, b)| (a - b).abs() <= 1e-9 * scale);
    std::iter::once(part.solution.clone()).chain(ex.other_solutions(k)).any(|s| same(&s) || (part.rotation && same(&negated(&s))))
}

/// The right answers of part `k` as values: the solution, −q for rotations, the others.
fn right_values(ex: &Exercise, k: usize) -> Vec<Vec<f64>> {
    let part = &ex.parts[k];
    let mut out = vec![part.solution.clone()];
    if part.rotation {
        out.push(negated(&part.solution));
    }
    out.extend(ex.other_solutions(k));
    out
}

fn measure(ex: &Exercise, t: &mut Tally, by_code: &mut BTreeMap<&'static str, (usize, usize)>, failures: &mut Vec<String>) {
    let what = format!("{} level {} seed {} {}", ex.kind.name(), ex.level, ex.seed, ex.mode);
    let base: Vec<String> = ex.parts.iter().map(|p| notations(p, &p.solution, None)[0].clone()).collect();
    if ex.kind == Kind::QuaternionToAxisAngle {
        return axis_angle(ex, t, by_code, failures);
    }
    if ex.kind == Kind::QuaternionToEuler {
        return euler_angles(ex, t, by_code, failures);
    }
    for (k, part) in ex.parts.iter().enumerate() {
        // Right answers: every notation, full and to three significant figures.
        for value in right_values(ex, k) {
            for decimals in [None, Some(three_figures(&value))] {
                for text in notations(part, &value, decimals) {
                    let mut answers = base.clone();
                    answers[k] = text.clone();
                    let v = &run(ex, &answers)[k];
                    t.right += 1;
                    t.right_accepted += usize::from(v.correct);
                    t.right_diagnosed += usize::from(!v.diagnoses.is_empty());
                    if !v.correct || !v.diagnoses.is_empty() {
                        failures.push(format!("{what}: right answer {text} refused: {v:?}"));
                    }
                }
            }
        }
        // Wrong answers: every mistake (where it is not a right answer here), each named.
        let mut wrongs: Vec<(Option<Mistake>, Vec<f64>)> = ex.mistakes(k).into_iter().map(|c| (Some(c.mistake), c.value)).collect();
        if part.id == "inverse" {
            // The review's near misses: q*/(‖q‖² ± 1), q* /(‖q‖² − s²).
            let c = &ex.parts[0].solution;
            let n2: f64 = c.iter().map(|x| x * x).sum();
            for d in [n2 + 1.0, n2 - 1.0, n2 - c[0] * c[0]] {
                wrongs.push((None, c.iter().map(|x| x / d).collect()));
            }
        }
        // The solution to one decimal, where that is not right: rounded too far.
        let one_decimal: Vec<f64> = part.solution.iter().map(|x| (x * 10.0).round() / 10.0).collect();
        let rounded_wrong = !run(ex, &{
            let mut a = base.clone();
            a[k] = notations(part, &one_decimal, None)[0].clone();
            a
        })[k]
            .correct;
        if rounded_wrong && !ex.mistakes(k).iter().any(|c| c.value == one_decimal) {
            wrongs.push((Some(Mistake::RoundedTooFar), one_decimal));
        }
        for (mistake, value) in wrongs {
            if is_right(ex, k, &value) {
                continue;
            }
            let mut answers = base.clone();
            answers[k] = notations(part, &value, None)[0].clone();
            let v = &run(ex, &answers)[k];
            t.wrong += 1;
            if v.correct {
                t.wrong_accepted += 1;
                failures.push(format!("{what}: wrong answer {} ({mistake:?}) accepted", answers[k]));
                continue;
            }
            if let Some(m) = mistake {
                let named = v.diagnoses.iter().any(|d| d.code == m);
                t.mistake(by_code, m.code(), named);
                if !named {
                    failures.push(format!("{what}: {} ({}) not named: {:?}", answers[k], m.code(), v.diagnoses));
                }
            }
        }
    }
}

/// quaternion-to-axis-angle: θ about n in radians and degrees, −θ and 360° − θ about −n are
/// right; the angle–axis mistakes are named on the part that must change.
fn axis_angle(ex: &Exercise, t: &mut Tally, by_code: &mut BTreeMap<&'static str, (usize, usize)>, failures: &mut Vec<String>) {
    let what = format!("{} level {} seed {}", ex.kind.name(), ex.level, ex.seed);
    let (theta, deg) = (ex.parts[0].solution[0], ex.parts[0].solution[1]);
    let n = &ex.parts[1].solution;
    let axis = |k: f64| format!("({}, {}, {})", k * n[0], k * n[1], k * n[2]);
    let half_turn = (deg - 180.0).abs() < 1e-9;
    let mut rights =
        vec![(format!("{theta}"), axis(1.0)), (format!("{deg}°"), axis(1.0)), (format!("{}°", -deg), axis(-1.0)), (format!("{}°", 360.0 - deg), axis(-1.0))];
    if half_turn {
        rights.push((format!("{deg}°"), axis(-1.0)));
    }
    for (angle, ax) in rights {
        let v = run(ex, &[angle.clone(), ax.clone()]);
        t.right += 1;
        let ok = v.iter().all(|p| p.correct && p.diagnoses.is_empty());
        t.right_accepted += usize::from(ok);
        t.right_diagnosed += usize::from(v.iter().any(|p| !p.diagnoses.is_empty()));
        if !ok {
            failures.push(format!("{what}: right answer ({angle}, {ax}) refused: {v:?}"));
        }
    }
    if half_turn {
        return; // the sense of a half turn does not matter: no opposite sense to name
    }
    let q = &ex.given[0].values;
    let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    let raw = 2.0 * q[0].acos();
    let mut cases = vec![
        (format!("{deg}"), axis(1.0), Mistake::DegreesAsRadians, 0),
        (format!("{}", theta / 2.0), axis(1.0), Mistake::HalfAngle, 0),
        (format!("{}°", -deg), axis(1.0), Mistake::OppositeSense, 0),
        (format!("{deg}°"), axis(-1.0), Mistake::OppositeSense, 1),
        (format!("{deg}°"), axis(2.0), Mistake::UnnormalizedAxis, 1),
    ];
    if (norm - 1.0).abs() > 1e-9 && (raw - theta).abs() > 0.05 && (raw - (2.0 * std::f64::consts::PI - theta)).abs() > 0.05 {
        cases.push((format!("{raw}"), axis(1.0), Mistake::UnnormalizedQuaternion, 0));
    }
    for (angle, ax, m, part) in cases {
        let v = run(ex, &[angle.clone(), ax.clone()]);
        t.wrong += 1;
        if v.iter().all(|p| p.correct) {
            t.wrong_accepted += 1;
            failures.push(format!("{what}: wrong ({angle}, {ax}) accepted"));
            continue;
        }
        // Named on the part that must change, and that part is the one marked wrong.
        let named = !v[part].correct && v[part].diagnoses.iter().any(|d| d.code == m) && v[1 - part].correct;
        t.mistake(by_code, m.code(), named);
        if !named {
            failures.push(format!("{what}: ({angle}, {ax}) {} not named on part {part}: {v:?}", m.code()));
        }
    }
}

/// quaternion-to-euler: every triple that gives the rotation is right (the canonical one in
/// degrees and radians, the other set, at lock any split of the sum or difference, with
/// their remarks); the frame, order, x-y-z and unit mistakes are named. The wrong triples
/// are computed here with quatlab::euler, not by the checker's code.
fn euler_angles(ex: &Exercise, t: &mut Tally, by_code: &mut BTreeMap<&'static str, (usize, usize)>, failures: &mut Vec<String>) {
    use quatlab::euler::{from_euler, to_euler, EulerOrder, Frame};
    use std::f64::consts::PI;
    let what = format!("{} level {} seed {}", ex.kind.name(), ex.level, ex.seed);
    let order = EulerOrder::ALL[ex.given[0].values[0] as usize];
    let frame = Frame::ALL[ex.given[0].values[1] as usize];
    let w = &ex.given[1].values;
    let q = glam::DQuat::from_xyzw(w[1], w[2], w[3], w[0]);
    let same = |a: [f64; 3], o: EulerOrder, f: Frame| {
        let r = from_euler(a, o, f).unwrap();
        (r.dot(q).abs() - 1.0).abs() < 1e-9
    };
    let s: [f64; 3] = [0, 1, 2].map(|k| ex.parts[k].solution[0]);
    let deg = |a: [f64; 3]| a.map(|x| format!("{}°", x * 180.0 / PI)).to_vec();
    let rad = |a: [f64; 3]| a.map(|x| format!("{x} rad")).to_vec();
    let proper = order.is_proper();
    let locked = if proper { s[1].sin().abs() < 1e-9 } else { (s[1].abs() - PI / 2.0).abs() < 1e-9 };
    // (texts, the remark it must carry, if any)
    let mut rights: Vec<(Vec<String>, Option<RemarkCode>)> = vec![(deg(s), None), (rad(s), None)];
    if !locked {
        let other = [s[0] + PI, if proper { -s[1] } else { PI - s[1] }, s[2] + PI];
        assert!(same(other, order, frame), "{what}: the other set {other:?} is the same rotation");
        rights.push((deg(other), Some(RemarkCode::OtherAngles)));
    } else {
        let shift = 30f64.to_radians();
        let split = [[s[0] + shift, s[1], s[2] + shift], [s[0] + shift, s[1], s[2] - shift]].into_iter().find(|a| same(*a, order, frame));
        let split = split.unwrap_or_else(|| panic!("{what}: at lock a shift of the first and third angles keeps the rotation"));
        rights.push((deg(split), Some(RemarkCode::GimbalLock)));
    }
    for (texts, remark) in rights {
        let v = run(ex, &texts);
        t.right += 1;
        let ok = v.iter().all(|p| p.correct && p.diagnoses.is_empty() && remark.map_or(p.remarks.is_empty(), |r| p.remarks.iter().any(|m| m.code == r)));
        t.right_accepted += usize::from(ok);
        t.right_diagnosed += usize::from(v.iter().any(|p| !p.diagnoses.is_empty()));
        if !ok {
            failures.push(format!("{what}: right answer {texts:?} refused or without its remark {remark:?}: {v:?}"));
        }
    }
    let reversed = EulerOrder::parse(&order.name().chars().rev().collect::<String>()).unwrap();
    let other_frame = if frame == Frame::Intrinsic { Frame::Extrinsic } else { Frame::Intrinsic };
    let mut wrongs: Vec<(Mistake, Vec<String>)> = vec![
        (Mistake::IntrinsicForExtrinsic, deg(to_euler(q, order, other_frame).unwrap())),
        (Mistake::ReversedAxisOrder, deg(to_euler(q, reversed, frame).unwrap())),
        (Mistake::DegreesAsRadians, s.map(|x| format!("{}", x * 180.0 / PI)).to_vec()),
    ];
    if !proper && order != EulerOrder::XYZ {
        let mut xyz = [0.0; 3];
        for (k, c) in order.name().bytes().enumerate() {
            xyz[(c - b'X') as usize] = s[k];
        }
        wrongs.push((Mistake::AngleOrder, deg(xyz)));
    }
    for (m, texts) in wrongs {
        let read: Vec<f64> = texts.iter().map(|x| x.trim_end_matches('°').parse::<f64>().unwrap().to_radians()).collect();
        if m != Mistake::DegreesAsRadians && same([read[0], read[1], read[2]], order, frame) {
            continue; // the mistake gives the right rotation here
        }
        let v = run(ex, &texts);
        t.wrong += 1;
        if v.iter().all(|p| p.correct) {
            t.wrong_accepted += 1;
            failures.push(format!("{what}: wrong {texts:?} ({}) accepted", m.code()));
            continue;
        }
        let named = v.iter().filter(|p| !p.correct).all(|p| p.diagnoses.iter().any(|d| d.code == m));
        t.mistake(by_code, m.code(), named);
        if !named {
            failures.push(format!("{what}: {texts:?} {} not named: {v:?}", m.code()));
        }
    }
}

#[test]
fn acceptance_and_diagnosis_rates() {
    let seeds = seeds();
    let mut failures = Vec::new();
    let mut by_code: BTreeMap<&'static str, (usize, usize)> = BTreeMap::new();
    let mut total = Tally::default();
    println!("{seeds} seeds per type, level and mode");
    println!("{:<42} {:>16} {:>14} {:>16}", "type level mode", "right accepted", "wrong accepted", "mistakes named");
    for kind in Kind::ALL {
        for level in 1..=3u8 {
            for steps in [false, true] {
                if steps && kind != Kind::RotateVector {
                    continue;
                }
                let mut t = Tally::default();
                for seed in 0..seeds {
                    measure(&Exercise::new(kind, seed, level, steps), &mut t, &mut by_code, &mut failures);
                }
                let pct = |a: usize, b: usize| {
                    if b == 0 {
                        "—".to_string()
                    } else {
                        format!("{:.2}%", 100.0 * a as f64 / b as f64)
                    }
                };
                println!(
                    "{:<42} {:>16} {:>14} {:>16}",
                    format!("{} {level} {}", kind.name(), if steps { "steps" } else { "final" }),
                    format!("{}/{} {}", t.right_accepted, t.right, pct(t.right_accepted, t.right)),
                    format!("{}/{}", t.wrong_accepted, t.wrong),
                    format!("{}/{} {}", t.mistakes_named, t.mistakes, pct(t.mistakes_named, t.mistakes)),
                );
                total.right += t.right;
                total.right_accepted += t.right_accepted;
                total.right_diagnosed += t.right_diagnosed;
                total.wrong += t.wrong;
                total.wrong_accepted += t.wrong_accepted;
                total.mistakes += t.mistakes;
                total.mistakes_named += t.mistakes_named;
            }
        }
    }
    println!(
        "all: right accepted {}/{}, right answers with a diagnosis {}, wrong accepted {}/{}, mistakes named {}/{}",
        total.right_accepted, total.right, total.right_diagnosed, total.wrong_accepted, total.wrong, total.mistakes_named, total.mistakes
    );
    for (code, (made, named)) in &by_code {
        println!("  {code:<28} named {named}/{made}");
    }
    for f in failures.iter().take(20) {
        println!("FAIL {f}");
    }
    assert!(failures.is_empty(), "{} failures, the first: {:?}", failures.len(), failures.first());
    assert_eq!(total.right_accepted, total.right);
    assert_eq!(total.wrong_accepted, 0);
    assert_eq!(total.mistakes_named, total.mistakes);
    // Every code but the ones only read from the text or the size fallbacks is measured here.
    for m in Mistake::ALL {
        if !matches!(m, Mistake::ComponentOrder | Mistake::NotUnit | Mistake::LengthChanged) {
            assert!(by_code.contains_key(m.code()), "{} never measured", m.code());
        }
    }
}

#[test]
fn rotate_vector_steps_accept_the_same_rotation_written_otherwise() {
    // Issue 18, 2.3: (−q) p (270° read as −90°) at level 1; (q/‖q‖) p at level 3.
    let ex = Exercise::new(Kind::RotateVector, 1, 1, true);
    let minus: Vec<f64> = negated(&ex.parts[0].solution);
    let v = run(&ex, &[notations(&ex.parts[0], &minus, None)[0].clone(), notations(&ex.parts[1], &ex.parts[1].solution, None)[0].clone()]);
    assert!(v[0].correct && v[1].correct, "{v:?}");
    assert_eq!(v[0].remarks.iter().map(|r| r.code).collect::<Vec<_>>(), [RemarkCode::Negated]);
    let ex = Exercise::new(Kind::RotateVector, 1, 3, true);
    let q = &ex.given[0].values;
    let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
    assert!((norm - 1.0).abs() > 0.1, "level 3 gives a q that is not unit");
    let unit: Vec<f64> = ex.parts[0].solution.iter().map(|x| x / norm).collect();
    let v = run(&ex, &[notations(&ex.parts[0], &unit, None)[0].clone(), notations(&ex.parts[1], &ex.parts[1].solution, None)[0].clone()]);
    assert!(v[0].correct, "{v:?}");
    assert_eq!(v[0].remarks.iter().map(|r| r.code).collect::<Vec<_>>(), [RemarkCode::Normalized]);
}
