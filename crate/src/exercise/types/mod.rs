//! One record per exercise type: how its problems are drawn, its given values and parts,
//! the wrong answers its classic mistakes give, its other right answers, and (where the
//! parts are checked together) its check. `generate` and `check` dispatch to them.

use super::nice::*;
use super::*;

pub(super) mod axis_angle_to_quaternion;
pub(super) mod compose;
pub(super) mod euler_to_quaternion;
pub(super) mod inverse;
pub(super) mod multiply;
pub(super) mod quaternion_to_axis_angle;
pub(super) mod quaternion_to_euler;
pub(super) mod rotate_vector;
pub(super) mod slerp;
pub(super) mod to_matrix;
