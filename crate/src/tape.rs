//! A compact byte encoding of serde data, for values that cross to JavaScript as plain
//! objects (web/src/core/tape.ts decodes it): the traces of the text module and the
//! exercises and verdicts of the exercise module. It replaced serde-wasm-bindgen, which
//! builds each object with one JS call per field through a cache of field names (a hash
//! map): ~2 KB gzipped more in each of the two modules.
//!
//! The decoded value is what serde-wasm-bindgen gives for the same data: structs are
//! objects (fields in order), sequences and tuples arrays, `None` and `()` `undefined`,
//! unit variants their name, other enum variants `{ variant: value }`; numbers are f64
//! (integers beyond ±(2⁵³ − 1) are refused, as serde-wasm-bindgen does by default). Maps
//! and byte strings are refused: nothing that crosses has them.
//!
//! Layout, little-endian: a value is a tag byte, then for a number its 8 bytes, for a
//! string its UTF-8 length (u32) and bytes, for an array its length (u32) and items, for
//! an object its number of fields (u32) and, per field, the key (length and bytes, no tag)
//! and the value.

use serde::ser::{self, Serialize};
use std::fmt;

pub const UNDEFINED: u8 = 0;
pub const FALSE: u8 = 1;
pub const TRUE: u8 = 2;
pub const NUMBER: u8 = 3;
pub const STRING: u8 = 4;
pub const ARRAY: u8 = 5;
pub const OBJECT: u8 = 6;

/// The largest integer a JS number holds exactly, and every one below it.
const MAX_SAFE_INTEGER: u64 = (1 << 53) - 1;

/// Why a value cannot be encoded.
#[derive(Debug, PartialEq, Eq)]
pub struct Unsupported(pub &'static str);

impl fmt::Display for Unsupported {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.0)
    }
}

impl std::error::Error for Unsupported {}

impl ser::Error for Unsupported {
    // The message would need formatting machinery in the wasm; nothing that crosses makes one.
    fn custom<T: fmt::Display>(_msg: T) -> Self {
        Unsupported("a value refused to be encoded")
    }
}

/// The encoding of `value`: never empty (so that JavaScript can take no bytes for an error).
///
/// # Errors
/// [`Unsupported`] for a map, bytes, or an integer beyond ±(2⁵³ − 1).
pub fn encode<T: Serialize + ?Sized>(value: &T) -> Result<Vec<u8>, Unsupported> {
    let mut tape = Tape(Vec::with_capacity(256));
    value.serialize(&mut tape)?;
    Ok(tape.0)
}

/// The bytes written so far.
pub struct Tape(Vec<u8>);

// The writing is out of line (#[inline(never)]): else each serialized type gets its own copy
// of every Vec push, which made the module larger than serde-wasm-bindgen's.
impl Tape {
    #[inline(never)]
    fn tag(&mut self, tag: u8) {
        self.0.push(tag);
    }

    #[inline(never)]
    fn len(&mut self, n: usize) -> Result<(), Unsupported> {
        let n = u32::try_from(n).map_err(|_| Unsupported("too long to encode"))?;
        self.0.extend_from_slice(&n.to_le_bytes());
        Ok(())
    }

    #[inline(never)]
    fn text(&mut self, s: &str) -> Result<(), Unsupported> {
        self.len(s.len())?;
        self.0.extend_from_slice(s.as_bytes());
        Ok(())
    }

    #[inline(never)]
    fn number(&mut self, v: f64) {
        self.0.push(NUMBER);
        self.0.extend_from_slice(&v.to_le_bytes());
    }

    /// Starts an array or object whose length is filled in by [`Compound::end`].
    #[inline(never)]
    fn open(&mut self, tag: u8) -> Compound<'_> {
        self.0.push(tag);
        let at = self.0.len();
        self.0.extend_from_slice(&[0; 4]);
        Compound { tape: self, at, count: 0 }
    }

    /// `{ variant: … }`, the variant's value opened with `tag`.
    #[inline(never)]
    fn variant(&mut self, variant: &'static str, tag: u8) -> Result<Compound<'_>, Unsupported> {
        self.0.push(OBJECT);
        self.len(1)?;
        self.text(variant)?;
        Ok(self.open(tag))
    }
}

/// An array or object being written.
pub struct Compound<'a> {
    tape: &'a mut Tape,
    at: usize,
    count: u32,
}

impl Compound<'_> {
    fn item<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Unsupported> {
        self.count += 1;
        value.serialize(&mut *self.tape)
    }

    fn field<T: Serialize + ?Sized>(&mut self, key: &str, value: &T) -> Result<(), Unsupported> {
        self.tape.text(key)?;
        self.item(value)
    }

    #[inline(never)]
    fn end(self) -> Result<(), Unsupported> {
        self.tape.0[self.at..self.at + 4].copy_from_slice(&self.count.to_le_bytes());
        Ok(())
    }
}

/// A 64-bit integer as a number, if a JS number holds it exactly.
fn integer(tape: &mut Tape, v: i64) -> Result<(), Unsupported> {
    if v.unsigned_abs() > MAX_SAFE_INTEGER {
        return Err(too_big());
    }
    #[allow(clippy::cast_precision_loss)] // within ±(2⁵³ − 1): exact
    tape.number(v as f64);
    Ok(())
}

fn too_big() -> Unsupported {
    Unsupported("an integer beyond 2^53 - 1 has no exact JS number")
}

impl<'a> ser::Serializer for &'a mut Tape {
    type Ok = ();
    type Error = Unsupported;
    type SerializeSeq = Compound<'a>;
    type SerializeTuple = Compound<'a>;
    type SerializeTupleStruct = Compound<'a>;
    type SerializeTupleVariant = Compound<'a>;
    type SerializeMap = ser::Impossible<(), Unsupported>;
    type SerializeStruct = Compound<'a>;
    type SerializeStructVariant = Compound<'a>;

    fn serialize_bool(self, v: bool) -> Result<(), Unsupported> {
        self.tag(if v { TRUE } else { FALSE });
        Ok(())
    }
    fn serialize_i8(self, v: i8) -> Result<(), Unsupported> {
        self.number(v.into());
        Ok(())
    }
    fn serialize_i16(self, v: i16) -> Result<(), Unsupported> {
        self.number(v.into());
        Ok(())
    }
    fn serialize_i32(self, v: i32) -> Result<(), Unsupported> {
        self.number(v.into());
        Ok(())
    }
    fn serialize_i64(self, v: i64) -> Result<(), Unsupported> {
        integer(self, v)
    }
    fn serialize_i128(self, v: i128) -> Result<(), Unsupported> {
        integer(self, i64::try_from(v).map_err(|_| too_big())?)
    }
    fn serialize_u8(self, v: u8) -> Result<(), Unsupported> {
        self.number(v.into());
        Ok(())
    }
    fn serialize_u16(self, v: u16) -> Result<(), Unsupported> {
        self.number(v.into());
        Ok(())
    }
    fn serialize_u32(self, v: u32) -> Result<(), Unsupported> {
        self.number(v.into());
        Ok(())
    }
    fn serialize_u64(self, v: u64) -> Result<(), Unsupported> {
        integer(self, i64::try_from(v).map_err(|_| too_big())?)
    }
    fn serialize_u128(self, v: u128) -> Result<(), Unsupported> {
        integer(self, i64::try_from(v).map_err(|_| too_big())?)
    }
    fn serialize_f32(self, v: f32) -> Result<(), Unsupported> {
        self.number(v.into());
        Ok(())
    }
    fn serialize_f64(self, v: f64) -> Result<(), Unsupported> {
        self.number(v);
        Ok(())
    }
    fn serialize_char(self, v: char) -> Result<(), Unsupported> {
        self.serialize_str(v.encode_utf8(&mut [0; 4]))
    }
    fn serialize_str(self, v: &str) -> Result<(), Unsupported> {
        self.tag(STRING);
        self.text(v)
    }
    fn serialize_bytes(self, _v: &[u8]) -> Result<(), Unsupported> {
        Err(Unsupported("bytes are not encoded"))
    }
    fn serialize_none(self) -> Result<(), Unsupported> {
        self.tag(UNDEFINED);
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, value: &T) -> Result<(), Unsupported> {
        value.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Unsupported> {
        self.serialize_none()
    }
    fn serialize_unit_struct(self, _name: &'static str) -> Result<(), Unsupported> {
        self.serialize_none()
    }
    fn serialize_unit_variant(self, _name: &'static str, _index: u32, variant: &'static str) -> Result<(), Unsupported> {
        self.serialize_str(variant)
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _name: &'static str, value: &T) -> Result<(), Unsupported> {
        value.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(self, _name: &'static str, _index: u32, variant: &'static str, value: &T) -> Result<(), Unsupported> {
        self.tag(OBJECT);
        self.len(1)?;
        self.text(variant)?;
        value.serialize(self)
    }
    fn serialize_seq(self, _len: Option<usize>) -> Result<Compound<'a>, Unsupported> {
        Ok(self.open(ARRAY))
    }
    fn serialize_tuple(self, _len: usize) -> Result<Compound<'a>, Unsupported> {
        Ok(self.open(ARRAY))
    }
    fn serialize_tuple_struct(self, _name: &'static str, _len: usize) -> Result<Compound<'a>, Unsupported> {
        Ok(self.open(ARRAY))
    }
    fn serialize_tuple_variant(self, _name: &'static str, _index: u32, variant: &'static str, _len: usize) -> Result<Compound<'a>, Unsupported> {
        self.variant(variant, ARRAY)
    }
    fn serialize_map(self, _len: Option<usize>) -> Result<Self::SerializeMap, Unsupported> {
        Err(Unsupported("maps are not encoded"))
    }
    fn serialize_struct(self, _name: &'static str, _len: usize) -> Result<Compound<'a>, Unsupported> {
        Ok(self.open(OBJECT))
    }
    fn serialize_struct_variant(self, _name: &'static str, _index: u32, variant: &'static str, _len: usize) -> Result<Compound<'a>, Unsupported> {
        self.variant(variant, OBJECT)
    }
}

/// The four sequence-like compounds of serde write their items alike (`item`), as one list.
macro_rules! items {
    ($($trait:ident :: $method:ident),*) => {$(
        impl ser::$trait for Compound<'_> {
            type Ok = ();
            type Error = Unsupported;
            fn $method<T: Serialize + ?Sized>(&mut self, value: &T) -> Result<(), Unsupported> {
                self.item(value)
            }
            fn end(self) -> Result<(), Unsupported> {
                Compound::end(self)
            }
        }
    )*};
}
items!(SerializeSeq::serialize_element, SerializeTuple::serialize_element, SerializeTupleStruct::serialize_field, SerializeTupleVariant::serialize_field);

impl ser::SerializeStruct for Compound<'_> {
    type Ok = ();
    type Error = Unsupported;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, value: &T) -> Result<(), Unsupported> {
        self.field(key, value)
    }
    fn end(self) -> Result<(), Unsupported> {
        Compound::end(self)
    }
}

impl ser::SerializeStructVariant for Compound<'_> {
    type Ok = ();
    type Error = Unsupported;
    fn serialize_field<T: Serialize + ?Sized>(&mut self, key: &'static str, value: &T) -> Result<(), Unsupported> {
        self.field(key, value)
    }
    fn end(self) -> Result<(), Unsupported> {
        Compound::end(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Serialize;

    fn text(s: &str) -> Vec<u8> {
        let mut out = (s.len() as u32).to_le_bytes().to_vec();
        out.extend_from_slice(s.as_bytes());
        out
    }

    fn number(v: f64) -> Vec<u8> {
        let mut out = vec![NUMBER];
        out.extend_from_slice(&v.to_le_bytes());
        out
    }

    #[derive(Serialize)]
    #[serde(tag = "kind", rename_all = "kebab-case")]
    enum Tagged {
        OffAxis { along: f64 },
    }

    #[derive(Serialize)]
    enum External {
        Unit,
        Wrapped(u8),
        Pair(bool, bool),
    }

    #[derive(Serialize)]
    struct Record {
        name: &'static str,
        values: Vec<f64>,
        #[serde(skip_serializing_if = "Option::is_none")]
        skipped: Option<u8>,
        missing: Option<u8>,
        tagged: Tagged,
    }

    #[test]
    fn a_struct_is_an_object_with_its_fields_in_order_and_skipped_ones_left_out() {
        let r = Record { name: "q", values: vec![-0.0, f64::NAN], skipped: None, missing: None, tagged: Tagged::OffAxis { along: 0.5 } };
        let mut want = vec![OBJECT, 4, 0, 0, 0];
        want.extend(text("name"));
        want.push(STRING);
        want.extend(text("q"));
        want.extend(text("values"));
        want.extend([ARRAY, 2, 0, 0, 0]);
        want.extend(number(-0.0));
        want.extend(number(f64::NAN));
        want.extend(text("missing"));
        want.push(UNDEFINED);
        want.extend(text("tagged"));
        want.extend([OBJECT, 2, 0, 0, 0]);
        want.extend(text("kind"));
        want.push(STRING);
        want.extend(text("off-axis"));
        want.extend(text("along"));
        want.extend(number(0.5));
        assert_eq!(encode(&r), Ok(want));
    }

    #[test]
    fn variants_and_scalars_encode_as_serde_wasm_bindgen_gives_them() {
        assert_eq!(encode(&External::Unit), Ok([vec![STRING], text("Unit")].concat()));
        assert_eq!(encode(&External::Wrapped(7)), Ok([vec![OBJECT, 1, 0, 0, 0], text("Wrapped"), number(7.0)].concat()));
        assert_eq!(encode(&External::Pair(true, false)), Ok([vec![OBJECT, 1, 0, 0, 0], text("Pair"), vec![ARRAY, 2, 0, 0, 0, TRUE, FALSE]].concat()));
        assert_eq!(encode(&[1.5f64; 3]), Ok([vec![ARRAY, 3, 0, 0, 0], number(1.5), number(1.5), number(1.5)].concat()));
        assert_eq!(encode(&'é'), Ok([vec![STRING], text("é")].concat()));
        assert_eq!(encode(&()), Ok(vec![UNDEFINED]));
        assert_eq!(encode(&u32::MAX), Ok(number(4_294_967_295.0)));
        assert_eq!(encode(&(1i64 - (1 << 53))), Ok(number(-9_007_199_254_740_991.0)));
    }

    #[test]
    fn integers_without_an_exact_js_number_and_maps_are_refused() {
        assert!(encode(&(1u64 << 53)).is_err());
        assert!(encode(&i64::MIN).is_err());
        assert!(encode(&u128::MAX).is_err());
        assert!(encode(&std::collections::BTreeMap::from([(1, 2)])).is_err());
    }
}
