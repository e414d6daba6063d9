//! Exercises: seeded problems with "nice" numbers, the checking of typed answers, and the
//! diagnosis of the classic mistakes.
//!
//! ## Reproducibility
//! A problem is a pure function of (type, seed, level, mode). Every choice is an integer
//! drawn from [`Rng`] (SplitMix64, integer arithmetic only) and every "draw again" test is
//! on integers (parallel axes, a zero dot product), so a seed picks the same problem on
//! every machine and browser. The numbers shown are then computed from those integers
//! (sin and cos of multiples of 15°), which can differ between platforms in the last bit
//! at most: far below the checking tolerance.
//!
//! ## Nice numbers
//! Angles are multiples of 30°, 45°, 60° or 90°; axes are coordinate axes or small integer
//! directions such as (1, 1, 0), (1, 1, 1) and (1, 2, 2), so that exact answers involve ½,
//! √2/2, √3/2, ⅓. Every type has at least 60 distinct problems at level 1 and 200 at levels
//! 2 and 3 (tested), with the coincidences where a mistake would give the right answer
//! ruled out. Slerp problems have u ≠ ½ and ends about different axes, so that nlerp and
//! swapped weights are wrong.
//!
//! ## Checking
//! An answer is read with [`crate::parse`] in the notation of its part ([`AnswerKind`]);
//! text that cannot be read is an [`ErrorCode::Parse`] error with its position, not a wrong
//! answer. Values are compared within [`TOLERANCE`], relative to the size of the answer ([`size`]). Where a
//! part is about a rotation, q and −q are both right; where it is about a product, only q.
//!
//! ## Diagnosis
//! Each part knows the answers the classic mistakes give ([`Exercise::mistakes`], most
//! specific first): the checker recomputes them and names every one the answer matches
//! ([`Mistake`]), each with the id of the solution step where it happens. The right answer
//! is always tested first, so where a mistake happens to give the right answer, the answer
//! is right. The generator avoids problems where a mistake marked essential would give the
//! right answer (rotations about an axis parallel to v, 180° turns where the order does not
//! matter, …). When no mistake fits a part that is a rotation, the size is checked last: a
//! quaternion that is not unit (`not-unit`) or a rotated vector of another length than v
//! (`length-changed`), beyond [`NORM_TOLERANCE`].
//!
//! ## Remarks and follow-through
//! A part can carry [`Remark`]s: −q accepted for q, two equally short slerp arcs, an angle
//! that is right but outside the 0°–180° asked (300° about −n for 60° about n), or a later
//! part that is right for the student's own wrong earlier answer (it stays wrong and earns
//! half its credit, as in STACK's potential-response trees).
//!
//! The module is split at its two halves: [`generate`](self::generate()) (the problems and
//! the mistakes of each) and [`check`] (reading and checking answers). What is one type's
//! own (how its problems are drawn, its parts, its mistakes, its other right answers) is in
//! `types/`, one file per type; `nice` holds the tables and building blocks they share.

mod check;
mod diagnose;
mod generate;
mod nice;
mod readback;
mod types;
mod verdict;

pub use check::{check, check_parts, check_read, read_part, ReadAnswer};
pub use verdict::{read_answer, Diagnosis, PartCheck, Remark, RemarkCode};
pub use readback::Reading;
pub use generate::generate;

use crate::error::{Error, ErrorCode, Result};
use crate::parse::{read, AngleUnit, ComponentOrder, Count, Form};
use crate::quat;
use glam::{DQuat, DVec3};
use serde::{Serialize, Serializer};
use std::f64::consts::PI;

/// How far the norm of a rotation quaternion (or the length of a rotated vector, relative to
/// max(1, ‖v‖)) may be from the right one before `not-unit` (`length-changed`) is named:
/// looser than [`TOLERANCE`], so that an answer rounded too far (0.7 for √2/2) is not
/// called a wrong norm.
pub const NORM_TOLERANCE: f64 = 0.02;

/// How far each typed component may be from the exact one, relative to the size of the
/// answer ([`size`]): 0.006 × ‖exact‖, so that a unit quaternion rounded to two decimals
/// (0.71, 0.87) is right, and so is an inverse of norm 0.19 rounded to three significant
/// figures (0.107), but not to two (0.11: `rounded-too-far`).
pub const TOLERANCE: f64 = 0.006;

/// The size of an answer, which its tolerance is relative to: the Euclidean length of a
/// quaternion or vector, |x| of a number, the root-mean-square row length of a matrix (1
/// for a rotation). Never below 10⁻⁹ (a zero answer is compared absolutely, nearly).
#[must_use]
pub fn size(exact: &[f64]) -> f64 {
    let squares: f64 = exact.iter().map(|x| x * x).sum();
    let rows = if exact.len() == 9 { 3.0 } else { 1.0 };
    (squares / rows).sqrt().max(1e-9)
}

/// SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
/// 2014; the generator that seeds xoshiro). Integer arithmetic only: the same seed gives
/// the same sequence everywhere.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator whose sequence is fixed by `seed`.
    #[must_use]
    pub fn new(seed: u64) -> Self {
        Rng(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// An integer in 0..n (0 for n = 0), by multiply-shift of the top 32 bits.
    #[inline(never)]
    pub fn below(&mut self, n: usize) -> usize {
        (((self.next_u64() >> 32) * n as u64) >> 32) as usize
    }

    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        let k = self.below(items.len());
        items[k.min(items.len() - 1)] // every table here is a non-empty constant
    }

    #[inline(never)]
    fn int(&mut self, lo: i32, hi: i32) -> i32 {
        lo + self.below((hi - lo + 1) as usize) as i32
    }
}

/// The exercise types (the element's `type` attribute).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    AxisAngleToQuaternion,
    Multiply,
    Inverse,
    RotateVector,
    Compose,
    ToMatrix,
    Slerp,
    QuaternionToAxisAngle,
    EulerToQuaternion,
    QuaternionToEuler,
}

impl Kind {
    /// Every type, in the order of the docs.
    pub const ALL: [Kind; 10] = [
        Kind::AxisAngleToQuaternion,
        Kind::Multiply,
        Kind::Inverse,
        Kind::RotateVector,
        Kind::Compose,
        Kind::ToMatrix,
        Kind::Slerp,
        Kind::QuaternionToAxisAngle,
        Kind::EulerToQuaternion,
        Kind::QuaternionToEuler,
    ];

    /// The stable name: `axis-angle-to-quaternion`, `multiply`, …
    #[must_use]
    pub fn name(self) -> &'static str {
        KIND_NAMES[self as usize]
    }

    /// The type of a name.
    ///
    /// # Errors
    /// [`ErrorCode::InvalidArgument`] naming the accepted names.
    pub fn parse(name: &str) -> Result<Kind> {
        named(&Kind::ALL, &KIND_NAMES, name).ok_or_else(|| {
            Error::new(ErrorCode::InvalidArgument, format!("unknown exercise type \"{name}\": expected one of {}", KIND_NAMES.join(", ")))
        })
    }
}

/// The item of `all` whose name (at the same index of `names`) is `name`.
fn named<T: Copy>(all: &[T], names: &[&str], name: &str) -> Option<T> {
    names.iter().position(|n| *n == name).and_then(|k| all.get(k).copied())
}

/// The names of [`Kind::ALL`], in its order (one table: smaller wasm than a match).
const KIND_NAMES: [&str; 10] = [
    "axis-angle-to-quaternion",
    "multiply",
    "inverse",
    "rotate-vector",
    "compose",
    "to-matrix",
    "slerp",
    "quaternion-to-axis-angle",
    "euler-to-quaternion",
    "quaternion-to-euler",
];

/// What a part's answer is, which decides how it is read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AnswerKind {
    /// `w + xi + yj + zk`, `(s, [x, y, z])`, or a list of 4 in the part's order.
    Quaternion,
    /// `(x, y, z)`.
    Vector,
    /// A unit axis `(x, y, z)`.
    Axis,
    /// One number.
    Number,
    /// A number with an optional unit (`120°`, `2π/3`): no unit means radians.
    Angle,
    /// A 3×3 rotation matrix as rows (a 4×4 homogeneous one is accepted too).
    Matrix,
}

impl AnswerKind {
    /// Every kind, in declaration order (the order of its name table).
    pub const ALL: [AnswerKind; 6] =
        [AnswerKind::Quaternion, AnswerKind::Vector, AnswerKind::Axis, AnswerKind::Number, AnswerKind::Angle, AnswerKind::Matrix];

    /// The stable name, as the exercise data shows it.
    #[must_use]
    pub fn name(self) -> &'static str {
        ANSWER_NAMES[self as usize]
    }

    /// The kind of a name.
    ///
    /// # Errors
    /// [`ErrorCode::InvalidArgument`] for an unknown name.
    pub fn parse(name: &str) -> Result<AnswerKind> {
        named(&AnswerKind::ALL, &ANSWER_NAMES, name)
            .ok_or_else(|| Error::new(ErrorCode::InvalidArgument, format!("unknown answer kind \"{name}\"")))
    }
}

const ANSWER_NAMES: [&str; 6] = ["quaternion", "vector", "axis", "number", "angle", "matrix"];

/// A classic mistake the checker recognizes; the name is a stable code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Mistake {
    /// θ instead of θ/2 in q = (cos θ/2, sin θ/2 n) (or ω doubled in slerp).
    FullAngle,
    /// θ/2 (from w = cos θ/2) given as the angle: the doubling was left out.
    HalfAngle,
    /// The number of degrees put into sin/cos as if it were radians, or an angle answered
    /// in degrees without a unit (a bare number is radians).
    DegreesAsRadians,
    /// The axis used (or given) without dividing by its length.
    UnnormalizedAxis,
    /// The rotations or factors taken in the other order: q⁻¹ p q, q₂q₁ for q₁q₂ ("q₂ first").
    ReversedOrder,
    /// q p q* with a non-unit q (scales by ‖q‖²), or q* given as q⁻¹.
    ConjugateForInverse,
    /// A list of four read in the other component order (w first vs w last).
    ComponentOrder,
    /// v′ × v instead of v × v′ in the Hamilton product, which gives the reversed product:
    /// p q for rotate-vector's q p (in multiply the same answer is named `reversed-order`).
    CrossSign,
    /// cos and sin exchanged: (sin θ/2, cos θ/2 n).
    SinCosSwapped,
    /// The cross product left out of the Hamilton product, as if it commuted.
    MissingCross,
    /// s s′ + v·v′ instead of s s′ − v·v′ (i² = −1 forgotten).
    DotSign,
    /// The wrong components negated for the conjugate (the real part too, or instead).
    SignOfConjugate,
    /// ‖q‖² given where ‖q‖ was asked (the square root left out).
    NormSquaredForNorm,
    /// q*/‖q‖ instead of q*/‖q‖² (the source document's slip).
    NormForNormSquared,
    /// The matrix transposed (that of q*, or rows and columns exchanged).
    Transpose,
    /// A straight line between q₁ and q₂ (normalized or not) instead of the arc.
    LerpForSlerp,
    /// q₂ not negated when q₁·q₂ < 0: the long way round.
    LongWay,
    /// The weights of q₁ and q₂ exchanged: the value at 1 − u.
    SwappedWeights,
    /// θ about −n (or −θ about n): the inverse rotation.
    OppositeSense,
    /// The given value handed back: v for its rotation, q for its conjugate or inverse.
    Unchanged,
    /// q p q instead of q p q⁻¹.
    MissingInverse,
    /// (w₁w₂, x₁x₂, y₁y₂, z₁z₂) for a product.
    ComponentwiseProduct,
    /// ω in degrees put into sin in the slerp weights.
    DegreesInWeights,
    /// θ = 2 arccos w taken from a quaternion that is not unit.
    UnnormalizedQuaternion,
    /// A composition computed as q₁ + q₂ (or by adding axis–angle vectors).
    AddedInsteadOfMultiplied,
    /// ‖q‖² without s²: x² + y² + z² only.
    NormWithoutScalar,
    /// q⁻¹ as the reciprocals of the components.
    ComponentwiseReciprocal,
    /// A rotation quaternion answered with ‖q‖ ≠ 1 (beyond rounding), when no other mistake
    /// fits: the fallback of the parts that are rotations.
    NotUnit,
    /// A rotated vector whose length is not ‖v‖ (beyond rounding), when no other mistake fits.
    LengthChanged,
    /// Right but for the rounding: every component is the exact one, or it written to 1–3
    /// decimals, rounded or cut (0.7 for √2/2), and at least one is beyond [`TOLERANCE`].
    RoundedTooFar,
    /// Euler angles read in the other frame: intrinsic (about the turning axes) for
    /// extrinsic (about the fixed ones), or the other way.
    IntrinsicForExtrinsic,
    /// The Euler sequence read backwards: ZYX for XYZ, with the angles where they were.
    ReversedAxisOrder,
    /// The Euler angles taken in x, y, z order (as three.js's `Euler(x, y, z, order)`)
    /// instead of the order of the sequence.
    AngleOrder,
}

impl Mistake {
    /// Every mistake, in the order of the docs.
    pub const ALL: [Mistake; 33] = [
        Mistake::FullAngle,
        Mistake::HalfAngle,
        Mistake::DegreesAsRadians,
        Mistake::UnnormalizedAxis,
        Mistake::ReversedOrder,
        Mistake::ConjugateForInverse,
        Mistake::ComponentOrder,
        Mistake::CrossSign,
        Mistake::SinCosSwapped,
        Mistake::MissingCross,
        Mistake::DotSign,
        Mistake::SignOfConjugate,
        Mistake::NormSquaredForNorm,
        Mistake::NormForNormSquared,
        Mistake::Transpose,
        Mistake::LerpForSlerp,
        Mistake::LongWay,
        Mistake::SwappedWeights,
        Mistake::OppositeSense,
        Mistake::Unchanged,
        Mistake::MissingInverse,
        Mistake::ComponentwiseProduct,
        Mistake::DegreesInWeights,
        Mistake::UnnormalizedQuaternion,
        Mistake::AddedInsteadOfMultiplied,
        Mistake::NormWithoutScalar,
        Mistake::ComponentwiseReciprocal,
        Mistake::NotUnit,
        Mistake::LengthChanged,
        Mistake::RoundedTooFar,
        Mistake::IntrinsicForExtrinsic,
        Mistake::ReversedAxisOrder,
        Mistake::AngleOrder,
    ];

    /// The stable code: `full-angle`, `degrees-as-radians`, …
    #[must_use]
    pub fn code(self) -> &'static str {
        MISTAKE_CODES[self as usize]
    }
}

/// The codes of [`Mistake::ALL`], in its order.
const MISTAKE_CODES: [&str; 33] = [
    "full-angle",
    "half-angle",
    "degrees-as-radians",
    "unnormalized-axis",
    "reversed-order",
    "conjugate-for-inverse",
    "component-order",
    "cross-sign",
    "sin-cos-swapped",
    "missing-cross",
    "dot-sign",
    "sign-of-conjugate",
    "norm-squared-for-norm",
    "norm-for-norm-squared",
    "transpose",
    "lerp-for-slerp",
    "long-way",
    "swapped-weights",
    "opposite-sense",
    "unchanged",
    "missing-inverse",
    "componentwise-product",
    "degrees-in-weights",
    "unnormalized-quaternion",
    "added-instead-of-multiplied",
    "norm-without-scalar",
    "componentwise-reciprocal",
    "not-unit",
    "length-changed",
    "rounded-too-far",
    "intrinsic-for-extrinsic",
    "reversed-axis-order",
    "angle-order",
];

macro_rules! serialize_as_name {
    ($t:ty, $f:ident) => {
        impl Serialize for $t {
            fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
                s.serialize_str(self.$f())
            }
        }
    };
}
serialize_as_name!(Kind, name);
serialize_as_name!(AnswerKind, name);
serialize_as_name!(Mistake, code);

/// One given value of the problem, for the prompt.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Given {
    /// `axis`, `angle`, `v`, `q`, `q1`, `q2`, `axis1`, `angle1`, `axis2`, `angle2`, `u`.
    pub name: &'static str,
    /// `axis` and `vector` (x, y, z); `angle` (radians, degrees, 1 if shown in radians
    /// else 0); `quaternion` (w, x, y, z), `quaternion-xyzw` (the same values, shown as a
    /// list in x, y, z, w order); `number`.
    pub kind: &'static str,
    pub values: Vec<f64>,
}

/// One answer the student gives.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Part {
    /// The stable id: `q`, `product`, `conjugate`, `norm`, `inverse`, `qp`, `result`,
    /// `matrix`, `angle`, `axis`.
    pub id: &'static str,
    pub answer: AnswerKind,
    /// For quaternion answers: the order of a plain list of four, `wxyz` or `xyzw`
    /// (empty for other answers).
    pub order: &'static str,
    /// Whether q and −q are both right (the part is about a rotation, not a product).
    pub rotation: bool,
    /// The right answer: (w, x, y, z); (x, y, z); the number; (radians, degrees); the
    /// 3×3 matrix row-major.
    pub solution: Vec<f64>,
}

/// A generated problem, as data: what the element shows and what the checker checks.
#[derive(Clone, Debug, Serialize)]
pub struct Exercise {
    #[serde(rename = "type")]
    pub kind: Kind,
    pub seed: u32,
    pub level: u8,
    /// `final`, or `steps` (rotate-vector: q p first, then the result).
    pub mode: &'static str,
    pub given: Vec<Given>,
    pub parts: Vec<Part>,
    #[serde(skip)]
    problem: Problem,
}

/// A wrong answer the checker recognizes.
#[derive(Clone, Debug, PartialEq)]
pub struct Candidate {
    pub mistake: Mistake,
    /// The id of the solution step where the mistake happens.
    pub step: &'static str,
    /// The answer the mistake gives, in the part's layout.
    pub value: Vec<f64>,
    /// Whether the generator guarantees that it differs from the right answer.
    pub essential: bool,
    /// Which wrong form gave it, where a mistake has several (empty otherwise): compose's
    /// `inverse` ((q₁q₂)*), `both` (both factors), `q1`, `q2` (one factor); inverse's
    /// `unconjugated` (q/‖q‖²), `all-negated` (−q/‖q‖²), `scalar-negated` ((−s, v)/‖q‖²).
    pub form: &'static str,
}

/// A rotation as the problem gives it.
#[derive(Clone, Copy, Debug)]
enum Rot {
    /// An integer axis (any length) and whole degrees; `shown_q`: shown as its quaternion.
    AxisAngle { axis: [i32; 3], deg: i32, shown_q: bool },
    /// A quaternion with integer components (w, x, y, z), not unit.
    Int([i32; 4]),
}

#[derive(Clone, Copy, Debug)]
enum Problem {
    ToQuaternion(Rot),
    Multiply(DQuat, DQuat),
    Inverse([i32; 4]),
    Rotate(Rot, [i32; 3]),
    /// q₁, q₂: q = q₁q₂, q₂ applied first
    Compose(Rot, Rot),
    /// q, shown as an x, y, z, w list
    ToMatrix(DQuat, bool),
    /// q₁, q₂, u
    Slerp(DQuat, DQuat, f64),
    ToAxisAngle(DQuat),
    EulerToQuaternion(types::euler_to_quaternion::EulerSet),
    QuaternionToEuler(types::euler_to_quaternion::EulerSet),
}

// ---------------------------------------------------------------------------------------
// Numbers shared by generation and checking

#[inline(never)]
fn v3(a: [i32; 3]) -> DVec3 {
    DVec3::new(f64::from(a[0]), f64::from(a[1]), f64::from(a[2]))
}

fn radians(deg: f64) -> f64 {
    deg * (PI / 180.0)
}

/// (cos θ/2, sin θ/2 · a) with a as given: the unit quaternion when |a| = 1.
#[inline(never)]
fn raw_rotation(a: DVec3, angle: f64) -> DQuat {
    let (s, c) = (angle * 0.5).sin_cos();
    DQuat::from_xyzw(a.x * s, a.y * s, a.z * s, c)
}

#[inline(never)]
fn rotation(axis: [i32; 3], angle: f64) -> DQuat {
    raw_rotation(v3(axis).normalize_or_zero(), angle)
}

#[inline(never)]
fn wxyz(q: DQuat) -> Vec<f64> {
    vec![q.w, q.x, q.y, q.z]
}

#[inline(never)]
fn from_ints(c: [i32; 4]) -> DQuat {
    DQuat::from_xyzw(f64::from(c[1]), f64::from(c[2]), f64::from(c[3]), f64::from(c[0]))
}

/// The Hamilton product, in one copy (glam's is inlined at every use).
#[inline(never)]
fn mul(a: DQuat, b: DQuat) -> DQuat {
    a * b
}

/// (x, y, z) as a list.
#[inline(never)]
fn xyz(v: DVec3) -> Vec<f64> {
    v.to_array().to_vec()
}

/// p = (0, v).
#[inline(never)]
fn pure(v: DVec3) -> DQuat {
    DQuat::from_xyzw(v.x, v.y, v.z, 0.0)
}

#[inline(never)]
fn rotate(q: DQuat, v: DVec3) -> DVec3 {
    quat::rotate(q, v).unwrap_or(v)
}

/// The 3×3 rotation matrix of q, row-major.
#[inline(never)]
fn matrix3(q: DQuat) -> Vec<f64> {
    let m = quat::to_matrix4(q).unwrap_or([0.0; 16]);
    (0..9).map(|k| m[(k % 3) * 4 + k / 3]).collect()
}
