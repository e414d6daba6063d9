//! Issue 18's reproducers (sections 2 and 3): feedback that is true of the answer, blamed on
//! the part where the mistake is, and the mistakes the review built named.

use quatlab::exercise::{self, check, Exercise, Kind, Mistake, PartCheck, Reading, RemarkCode};

fn codes(v: &PartCheck) -> Vec<&'static str> {
    v.diagnoses.iter().map(|d| d.code.code()).collect()
}

fn remarks(v: &PartCheck) -> Vec<RemarkCode> {
    v.remarks.iter().map(|r| r.code).collect()
}

fn quat_text(v: &[f64]) -> String {
    format!("{} + {}i + {}j + {}k", v[0], v[1], v[2], v[3])
}

#[test]
fn compose_reversed_order_and_both_turns_reversed_say_which_form_matched() {
    // compose seed 2 level 2: q₂q₁ = 0.7071j + 0.7071k is a half turn, so its conjugate is
    // its negative: q₂q₁ is also q₁*q₂* (both turns the other way), not (q₁q₂)*.
    let ex = exercise::generate("compose", 2, 2, "").unwrap();
    let v = check(&ex, &["0.7071j + 0.7071k"]).unwrap();
    assert_eq!(codes(&v[0]), ["reversed-order", "opposite-sense"]);
    assert_eq!(v[0].diagnoses[1].form, "both", "{:?}", v[0].diagnoses);
    assert!(v[0].parsed[0].abs() < 1e-9, "a half turn");
}

#[test]
fn compose_names_one_factor_with_the_full_or_the_opposite_angle() {
    let mut seen = [false; 4];
    for seed in 0..200 {
        let ex = Exercise::new(Kind::Compose, seed, 2, false);
        let (q1, q2) = (given(&ex, "1"), given(&ex, "2"));
        let full = |(axis, deg): ([f64; 3], f64)| glam::DQuat::from_axis_angle(glam::DVec3::from(axis).normalize(), (2.0 * deg).to_radians());
        let turn = |(axis, deg): ([f64; 3], f64)| glam::DQuat::from_axis_angle(glam::DVec3::from(axis).normalize(), deg.to_radians());
        let right = turn(q1) * turn(q2);
        let cases = [
            (full(q1) * turn(q2), Mistake::FullAngle, "q1"),
            (turn(q1) * full(q2), Mistake::FullAngle, "q2"),
            (turn(q1).conjugate() * turn(q2), Mistake::OppositeSense, "q1"),
            (turn(q1) * turn(q2).conjugate(), Mistake::OppositeSense, "q2"),
        ];
        for (k, (q, mistake, form)) in cases.into_iter().enumerate() {
            if (q.dot(right).abs() - 1.0).abs() < 1e-6 {
                continue; // the same rotation here (a half turn's sign does not matter)
            }
            let v = check(&ex, &[&quat_text(&[q.w, q.x, q.y, q.z])]).unwrap();
            assert!(!v[0].correct);
            let d = v[0].diagnoses.iter().find(|d| d.code == mistake).unwrap_or_else(|| panic!("seed {seed}: {} in {form}: {:?}", mistake.code(), v[0].diagnoses));
            // Where both factors taken wrong give the same rotation (the other factor a
            // half turn), the first form is said: true as well.
            let both = if mistake == Mistake::FullAngle { full(q1) * full(q2) } else { turn(q1).conjugate() * turn(q2).conjugate() };
            if (both.dot(q).abs() - 1.0).abs() > 1e-6 {
                assert_eq!((d.form, d.step), (form, form), "seed {seed}: the form and step of the factor");
                seen[k] = true;
            } else {
                assert_eq!(d.form, "both");
            }
        }
    }
    assert_eq!(seen, [true; 4]);
}

fn given(ex: &Exercise, n: &str) -> ([f64; 3], f64) {
    let axis = &ex.given.iter().find(|g| g.name == format!("axis{n}")).unwrap().values;
    let angle = ex.given.iter().find(|g| g.name == format!("angle{n}")).unwrap().values[1];
    ([axis[0], axis[1], axis[2]], angle)
}

#[test]
fn inverse_tolerance_is_relative_to_the_size_of_the_answer() {
    // inverse seed 13 level 3: q = −1 + 3i + 3j + 3k, ‖q‖² = 28.
    let ex = exercise::generate("inverse", 13, 3, "").unwrap();
    assert_eq!(ex.given[0].values, [-1.0, 3.0, 3.0, 3.0]);
    let check3 = |inverse: &str| check(&ex, &["-1 - 3i - 3j - 3k", "√28", inverse]).unwrap().remove(2);
    assert!(!check3("(-1-3i-3j-3k)/27").correct, "/27 is not /28");
    assert!(!check3("(-1-3i-3j-3k)/29").correct);
    assert!(check3("(-1-3i-3j-3k)/28").correct);
    assert!(check3("-0.0357 - 0.107i - 0.107j - 0.107k").correct, "three significant figures");
    let v = check3("-0.04 - 0.11i - 0.11j - 0.11k");
    assert!(!v.correct, "two decimals of 0.107 are too few");
    assert_eq!(codes(&v), ["rounded-too-far"]);
}

#[test]
fn inverse_sign_mistakes_are_named_in_the_inverse_step() {
    // q = 1 + i + j: the conjugate right, the inverse q/‖q‖² (not conjugated).
    let ex = (0..100).map(|s| exercise::generate("inverse", s, 2, "").unwrap()).find(|e| e.given[0].values == [1.0, 1.0, 1.0, 0.0]).unwrap();
    for (answer, form) in [("(1 + i + j)/3", "unconjugated"), ("(-1 - i - j)/3", "all-negated"), ("(-1 + i + j)/3", "scalar-negated")] {
        let v = check(&ex, &["1 - i - j", "√3", answer]).unwrap();
        assert!(v[0].correct && v[1].correct);
        assert_eq!(codes(&v[2]), ["sign-of-conjugate"], "{answer}");
        assert_eq!((v[2].diagnoses[0].step, v[2].diagnoses[0].form), ("inverse", form), "{answer}");
    }
}

#[test]
fn to_matrix_with_the_full_angle_is_named() {
    let mut named = 0;
    for seed in 0..100 {
        let ex = Exercise::new(Kind::ToMatrix, seed, 1, false);
        let q = &ex.given[0].values;
        let q = glam::DQuat::from_xyzw(q[1], q[2], q[3], q[0]);
        let m = glam::DMat3::from_quat(q * q).transpose().to_cols_array(); // row-major
        let rows: Vec<String> = m.chunks(3).map(|r| format!("{} {} {}", r[0], r[1], r[2])).collect();
        let v = check(&ex, &[&rows.join("; ")]).unwrap();
        assert!(!v[0].correct);
        assert!(codes(&v[0]).contains(&"full-angle"), "seed {seed}: {:?}", v[0].diagnoses);
        named += 1;
    }
    assert_eq!(named, 100);
}

#[test]
fn slerp_equal_arcs_remark_only_on_right_answers() {
    let ex = exercise::generate("slerp", 0, 2, "").unwrap();
    assert!(ex.equal_arcs());
    let v = check(&ex, &["1"]).unwrap();
    assert!(!v[0].correct);
    assert!(!remarks(&v[0]).contains(&RemarkCode::EqualArcs), "{:?}", v[0].remarks);
    let right = check(&ex, &[&quat_text(&ex.parts[0].solution)]).unwrap();
    assert_eq!(remarks(&right[0]), [RemarkCode::EqualArcs]);
}

#[test]
fn axis_angle_blames_the_axis_for_the_angle_about_minus_n() {
    let mut seen = 0;
    for seed in 0..100 {
        let ex = Exercise::new(Kind::QuaternionToAxisAngle, seed, 1, false);
        let (deg, n) = (ex.parts[0].solution[1], &ex.parts[1].solution);
        if (deg - 180.0).abs() < 1e-9 {
            continue;
        }
        let minus = format!("({}, {}, {})", -n[0], -n[1], -n[2]);
        let v = check(&ex, &[&format!("{deg}°"), &minus]).unwrap();
        assert!(v[0].correct && v[0].diagnoses.is_empty(), "seed {seed}: the angle is the one asked: {:?}", v[0]);
        assert!(!v[1].correct && codes(&v[1]) == ["opposite-sense"], "seed {seed}: the axis must change: {:?}", v[1]);
        // −θ about n: the angle must change.
        let plus = format!("({}, {}, {})", n[0], n[1], n[2]);
        let v = check(&ex, &[&format!("{}°", -deg), &plus]).unwrap();
        assert!(!v[0].correct && codes(&v[0]) == ["opposite-sense"] && v[1].correct, "seed {seed}: {v:?}");
        seen += 1;
    }
    assert!(seen > 50);
}

#[test]
fn wrong_rotations_no_mistake_explains_are_read_back() {
    // axis-angle-to-quaternion: a unit quaternion of another rotation, 120° about −z.
    let ex = Exercise::new(Kind::AxisAngleToQuaternion, 0, 1, false);
    let v = check(&ex, &["0.5 - 0.8660254k"]).unwrap();
    assert!(!v[0].correct && v[0].diagnoses.is_empty(), "{:?}", v[0]);
    let reading = v[0].remarks.iter().find(|r| r.code == RemarkCode::ReadBack).and_then(|r| r.reading.clone());
    match reading {
        Some(Reading::Rotation { angle, axis, norm }) => {
            assert!((angle - 120.0).abs() < 1e-6 && (axis[2] + 1.0).abs() < 1e-9 && (norm - 1.0).abs() < 1e-6, "{angle} {axis:?} {norm}");
        }
        other => panic!("{other:?}"),
    }
    // to-matrix: columns not unit.
    let ex = Exercise::new(Kind::ToMatrix, 0, 1, false);
    let v = check(&ex, &["2 0 0; 0 1 0; 0 0 1"]).unwrap();
    assert_eq!(v[0].remarks[0].reading, Some(Reading::NotRotation { reason: "columns-not-unit" }));
    let v = check(&ex, &["-1 0 0; 0 1 0; 0 0 1"]).unwrap();
    assert_eq!(v[0].remarks[0].reading, Some(Reading::NotRotation { reason: "reflection" }));
    // rotate-vector: v turned about the axis by another angle, or moved along it.
    let ex = exercise::generate("rotate-vector", 7, 1, "").unwrap();
    let v0 = &ex.given.iter().find(|g| g.name == "v").unwrap().values;
    let v = check(&ex, &[&format!("({}, {}, {})", v0[0], v0[1], v0[2])]).unwrap();
    assert_eq!(codes(&v[0]), ["unchanged"], "a named mistake: no read-back");
    assert!(v[0].remarks.is_empty());
    // A right answer never gets one.
    let right = &ex.parts[0].solution;
    let v = check(&ex, &[&format!("({}, {}, {})", right[0], right[1], right[2])]).unwrap();
    assert!(v[0].correct && v[0].remarks.is_empty());
}

#[test]
fn read_back_of_a_vector_turned_by_another_angle() {
    for seed in 0..50 {
        let ex = Exercise::new(Kind::RotateVector, seed, 1, false);
        let axis = &ex.given[0].values;
        let n = glam::DVec3::new(axis[0], axis[1], axis[2]).normalize();
        let v0 = &ex.given.iter().find(|g| g.name == "v").unwrap().values;
        // v turned by 45° about the axis: no mistake gives that at level 1 (90°, −90°, 270°).
        let turned = glam::DQuat::from_axis_angle(n, 45f64.to_radians()) * glam::DVec3::new(v0[0], v0[1], v0[2]);
        let v = check(&ex, &[&format!("({}, {}, {})", turned.x, turned.y, turned.z)]).unwrap();
        assert!(!v[0].correct && v[0].diagnoses.is_empty(), "seed {seed}: {:?}", v[0]);
        match &v[0].remarks[0].reading {
            Some(Reading::Turned { angle, .. }) => assert!((angle - 45.0).abs() < 1e-6, "seed {seed}: {angle}"),
            other => panic!("seed {seed}: {other:?}"),
        }
    }
}

#[test]
fn an_angle_and_axis_no_mistake_explains_are_read_back_as_a_quaternion() {
    let ex = Exercise::new(Kind::QuaternionToAxisAngle, 0, 1, false);
    let v = check(&ex, &["45°", "(0, 0, 1)"]).unwrap();
    let wrong: Vec<&PartCheck> = v.iter().filter(|p| !p.correct).collect();
    assert!(!wrong.is_empty() && wrong.iter().all(|p| p.diagnoses.is_empty()), "{v:?}");
    let readings: Vec<_> = v.iter().flat_map(|p| p.remarks.iter().filter_map(|r| r.reading.clone())).collect();
    let s = (22.5f64).to_radians().sin_cos();
    match readings.as_slice() {
        [Reading::AxisAngle { quaternion }] => assert!((quaternion[0] - s.1).abs() < 1e-12 && (quaternion[3] - s.0).abs() < 1e-12, "{quaternion:?}"),
        other => panic!("{other:?}"),
    }
    // A named mistake, or a right answer: no read-back.
    let (deg, n) = (ex.parts[0].solution[1], ex.parts[1].solution.clone());
    let right = check(&ex, &[&format!("{deg}°"), &format!("({}, {}, {})", n[0], n[1], n[2])]).unwrap();
    assert!(right.iter().all(|p| p.correct && p.remarks.is_empty()));
}
