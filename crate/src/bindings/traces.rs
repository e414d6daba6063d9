//! The derivations the elements show, exported by the text module (issue 22: each .wasm
//! ≤ 40 KB gzipped; the traces and their serialization are ~8 KB of the core's gzipped
//! bytes, and every page that shows a derivation loads the text module anyway). Each trace
//! crosses as bytes of [`crate::tape`] (none on error), decoded into a plain JS object.

use super::taped;
use crate::{slerp, trace};
use glam::{DQuat, DVec3};
use wasm_bindgen::prelude::*;

fn q(w: f64, x: f64, y: f64, z: f64) -> DQuat {
    DQuat::from_xyzw(x, y, z, w)
}

/// The slerp trace (no bytes on error).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn trace_slerp(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64, u: f64, shortest: bool) -> Vec<u8> {
    taped(|| slerp::trace_slerp(q(aw, ax, ay, az), q(bw, bx, by, bz), u, shortest))
}

/// The derivation of r = q p q⁻¹ from a quaternion, with the half-angle steps if asked
/// (no bytes on error).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn derive_rotation_quaternion(w: f64, x: f64, y: f64, z: f64, vx: f64, vy: f64, vz: f64, half_angle: bool) -> Vec<u8> {
    let input = trace::RotationInput::Quaternion(q(w, x, y, z));
    taped(|| trace::derive_rotation(input, DVec3::new(vx, vy, vz), half_angle))
}

/// The derivation of r = q p q⁻¹ from an axis and an angle in radians, with the half-angle
/// steps if asked (no bytes on error).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn derive_rotation_axis_angle(ax: f64, ay: f64, az: f64, angle: f64, vx: f64, vy: f64, vz: f64, half_angle: bool) -> Vec<u8> {
    let input = trace::RotationInput::AxisAngle { axis: DVec3::new(ax, ay, az), angle };
    taped(|| trace::derive_rotation(input, DVec3::new(vx, vy, vz), half_angle))
}

/// The Hamilton product a b with its terms (s s′, v·v′, v×v′, s v′, s′ v), for the compose
/// view (no bytes on error).
#[wasm_bindgen]
#[allow(clippy::too_many_arguments)]
pub fn derive_product(aw: f64, ax: f64, ay: f64, az: f64, bw: f64, bx: f64, by: f64, bz: f64) -> Vec<u8> {
    taped(|| trace::trace_product(q(aw, ax, ay, az), q(bw, bx, by, bz)))
}
