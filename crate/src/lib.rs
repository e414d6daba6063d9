//! # quatlab
//!
//! Quaternion math for teaching and for the web. Plain Rust on [`glam`]; the module
//! [`bindings`] is the only place that knows about wasm-bindgen.
//!
//! ## Conventions
//! - Hamilton convention: i² = j² = k² = ijk = −1, right-handed, active rotation of vectors.
//! - A quaternion is shown w + xi + yj + zk, or (s, v) with s = w and v = (x, y, z). It is
//!   stored as [`glam::DQuat`] (x, y, z, w), the order of glam, three.js and GPU buffers.
//! - The rotation of a vector v by q is q p q⁻¹ with p = (0, v); it never scales, for any
//!   non-zero q. The product q₁ q₂ applies q₂ first, then q₁.
//! - Angles are radians. Matrices are column-major (three.js `Matrix4.elements` order).
//! - Scalar math is f64 (what students read must match JavaScript numbers); the bulk buffer
//!   kernels in [`bulk`] are f32 (what GPUs and three.js buffers hold).
//! - Nothing panics: every failure is an [`error::Error`] with a stable [`error::ErrorCode`].

pub mod bindings;
pub mod buffers;
pub mod bulk;
pub mod error;
pub mod euler;
pub mod exercise;
pub mod interp;
pub mod ops;
pub mod parse;
pub mod quat;
pub mod size_classes;
pub mod slerp;
pub mod stereo;
pub mod tape;
pub mod trace;
pub mod trig;
pub mod trs;

pub use error::{Error, ErrorCode, Result};
