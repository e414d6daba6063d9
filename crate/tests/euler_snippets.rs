//! The glam snippets that `<quatlab-euler>` offers to copy (web/src/elements/euler/snippets.ts),
//! run: each must build quatlab's `from_euler` quaternion, up to sign, to 1e-6, for all 12
//! orders × 2 frames and the angles of tests/node/euler-snippets.test.ts (which checks that the
//! fixture holds exactly the snippets the element writes now).

#[path = "fixtures/euler_glam_snippets.rs"]
mod fixture;

use quatlab::euler::{from_euler, EulerOrder, Frame};

#[test]
fn every_glam_snippet_builds_quatlabs_quaternion() {
    let snippets = fixture::glam_snippets();
    assert_eq!(snippets.len(), 12 * 2 * 5, "the fixture holds 5 angle sets for each of 12 orders × 2 frames");
    for (order, frame, angles, q) in snippets {
        let expected = from_euler(angles, EulerOrder::parse(order).unwrap(), Frame::parse(frame).unwrap()).unwrap();
        let sign = if expected.dot(q) < 0.0 { -1.0 } else { 1.0 };
        let gap = (expected - q * sign).to_array().iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        assert!(gap < 1e-6, "glam snippet {order} {frame} {angles:?} gives {q:?}, quatlab {expected:?} (gap {gap:e})");
    }
}
