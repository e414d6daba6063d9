//! The readers' tests, by subject: what each notation reads to ([`notation`]), the errors
//! and their positions and reasons ([`errors`]), and the properties over any text and the
//! exact rounding of decimals ([`properties`]); the helpers they share are here.

use super::*;
use proptest::prelude::*;
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, FRAC_PI_4};

mod errors;
mod notation;
mod properties;

pub(super) fn n(text: &str) -> f64 {
    number(text).unwrap_or_else(|e| panic!("{text:?}: {e}"))
}

pub(super) fn q(w: f64, x: f64, y: f64, z: f64) -> DQuat {
    DQuat::from_xyzw(x, y, z, w)
}

/// (text, position, a word of the message)
pub(super) fn expect_error(result: Result<impl std::fmt::Debug>, text: &str, position: usize, word: &str) {
    match result {
        Ok(v) => panic!("{text:?} read as {v:?}"),
        Err(e) => {
            assert_eq!(e.code, ErrorCode::Parse, "{text:?}");
            assert_eq!(e.position, Some(position), "{text:?}: {}", e.message());
            assert!(e.message().contains(word), "{text:?}: {:?} lacks {word:?}", e.message());
            assert!(e.message().contains(&format!("column {}", position + 1)), "{text:?}: {}", e.message());
        }
    }
}

/// (text, position, reason)
pub(super) fn expect_reason(result: Result<impl std::fmt::Debug>, text: &str, position: usize, reason: Reason) {
    match result {
        Ok(v) => panic!("{text:?} read as {v:?}"),
        Err(e) => {
            assert_eq!((e.code, e.position, e.reason()), (ErrorCode::Parse, Some(position), Some(reason)), "{text:?}: {}", e.message());
            assert!(e.message().contains(&format!("column {}", position + 1)), "{text:?}: {}", e.message());
        }
    }
}
