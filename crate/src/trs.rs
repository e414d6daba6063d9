//! Translation–rotation–scale matrices: three.js `Matrix4.compose` and `decompose`, checked.
//! Matrices are 16 numbers, column-major (three.js `Matrix4.elements` order).

use crate::error::{Error, ErrorCode, Num, Result};
use crate::quat::{finite_vec, from_matrix4, normalize, ROTATION_TOLERANCE};
use glam::{DQuat, DVec3};

/// The matrix of scale, then rotation, then translation: M = T R S (three.js `compose`).
/// The quaternion is normalized first; scales may be negative or zero.
///
/// # Errors
/// [`ErrorCode::ZeroQuaternion`] for a zero rotation; [`ErrorCode::NotFinite`] for NaN, ±∞ or
/// an overflowing product.
pub fn compose(translation: DVec3, rotation: DQuat, scale: DVec3) -> Result<[f64; 16]> {
    let t = finite_vec("translation", translation)?;
    let s = finite_vec("scale", scale)?;
    let q = normalize(rotation)?;
    let (x, y, z, w) = (q.x, q.y, q.z, q.w);
    let (x2, y2, z2) = (x + x, y + y, z + z);
    let (xx, xy, xz) = (x * x2, x * y2, x * z2);
    let (yy, yz, zz) = (y * y2, y * z2, z * z2);
    let (wx, wy, wz) = (w * x2, w * y2, w * z2);
    let m = [
        (1.0 - (yy + zz)) * s.x,
        (xy + wz) * s.x,
        (xz - wy) * s.x,
        0.0,
        (xy - wz) * s.y,
        (1.0 - (xx + zz)) * s.y,
        (yz + wx) * s.y,
        0.0,
        (xz + wy) * s.z,
        (yz - wx) * s.z,
        (1.0 - (xx + yy)) * s.z,
        0.0,
        t.x,
        t.y,
        t.z,
        1.0,
    ];
    if m.iter().all(|v| v.is_finite()) {
        Ok(m)
    } else {
        Err(Error::new(ErrorCode::NotFinite, "compose overflowed: the scale is too large"))
    }
}

/// The translation, rotation (unit, w ≥ 0) and scale of an affine matrix M = T R S, the
/// inverse of [`compose`] (three.js `decompose`). The scales are the lengths of the first
/// three columns; a matrix with a negative determinant (a reflection) gets a negative x
/// scale, as in three.js.
///
/// # Errors
/// [`ErrorCode::NotFinite`]; [`ErrorCode::NotARotation`] if the last row is not (0, 0, 0, 1),
/// a column is zero (a zero scale leaves no rotation to read), or the columns are not
/// perpendicular once divided by their lengths (a shear), each within [`ROTATION_TOLERANCE`].
pub fn decompose(m: &[f64; 16]) -> Result<(DVec3, DQuat, DVec3)> {
    if let Some(i) = m.iter().position(|v| !v.is_finite()) {
        return Err(Error::new(
            ErrorCode::NotFinite,
            format!("matrix element {i} (column {}, row {}) is {}", i / 4, i % 4, Num(m[i])),
        ));
    }
    let not = |why: String| Err(Error::new(ErrorCode::NotARotation, why));
    for (i, expected) in [(3, 0.0), (7, 0.0), (11, 0.0), (15, 1.0)] {
        if (m[i] - expected).abs() > ROTATION_TOLERANCE {
            return not(format!(
                "element {i} (column {}, row 3) is {} but an affine matrix has {} there (a projection)",
                i / 4,
                Num(m[i]),
                Num(expected)
            ));
        }
    }
    let cols = [DVec3::new(m[0], m[1], m[2]), DVec3::new(m[4], m[5], m[6]), DVec3::new(m[8], m[9], m[10])];
    let mut s = cols.map(|c| c.x.hypot(c.y).hypot(c.z));
    if let Some(k) = s.iter().position(|&l| l == 0.0) {
        return not(format!("column {k} is zero: a zero scale leaves no rotation to read"));
    }
    if cols[0].cross(cols[1]).dot(cols[2]) < 0.0 {
        s[0] = -s[0];
    }
    let r = [cols[0] / s[0], cols[1] / s[1], cols[2] / s[2]];
    let rotation = [
        r[0].x, r[0].y, r[0].z, 0.0, r[1].x, r[1].y, r[1].z, 0.0, r[2].x, r[2].y, r[2].z, 0.0, 0.0, 0.0, 0.0, 1.0,
    ];
    let q = from_matrix4(&rotation).map_err(|e| {
        if e.code == ErrorCode::NotARotation {
            Error::new(ErrorCode::NotARotation, "the 3×3 part shears: its columns are not perpendicular, so it is no rotation times a scale")
        } else {
            e
        }
    })?;
    Ok((DVec3::new(m[12], m[13], m[14]), q, DVec3::new(s[0], s[1], s[2])))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_shear_and_a_zero_scale_are_no_rotation() {
        let mut m = compose(DVec3::ONE, DQuat::IDENTITY, DVec3::ONE).unwrap();
        m[4] = 0.5; // column 1 leans towards x
        assert_eq!(decompose(&m).unwrap_err().code, ErrorCode::NotARotation);
        let m = compose(DVec3::ONE, DQuat::IDENTITY, DVec3::new(1.0, 0.0, 1.0)).unwrap();
        assert_eq!(decompose(&m).unwrap_err().code, ErrorCode::NotARotation);
    }
}
