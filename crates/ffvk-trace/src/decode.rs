//! Value decoding.

use crate::parser::{capped_capacity, Parser};
use crate::value::Value;
use crate::Result;

// Value type tags.
const TYPE_NULL: u8 = 0x00;
const TYPE_FALSE: u8 = 0x01;
const TYPE_TRUE: u8 = 0x02;
const TYPE_SINT: u8 = 0x03;
const TYPE_UINT: u8 = 0x04;
const TYPE_FLOAT: u8 = 0x05;
const TYPE_DOUBLE: u8 = 0x06;
const TYPE_STRING: u8 = 0x07;
const TYPE_BLOB: u8 = 0x08;
const TYPE_ENUM: u8 = 0x09;
const TYPE_BITMASK: u8 = 0x0a;
const TYPE_ARRAY: u8 = 0x0b;
const TYPE_STRUCT: u8 = 0x0c;
const TYPE_OPAQUE: u8 = 0x0d;
const TYPE_REPR: u8 = 0x0e;
const TYPE_WSTRING: u8 = 0x0f;

impl Parser {
    /// An integer written as a tagged value (`0x03 uint` or `0x04 uint`), as
    /// used inside enum signatures and for enum values.
    pub(crate) fn typed_sint(&mut self, what: &'static str) -> Result<i64> {
        let at = self.stream.loc();
        match self.stream.byte(what)? {
            // Two's-complement reinterpretation: the writer negated an i64 into
            // a u64, so wrapping back restores it (including i64::MIN).
            TYPE_SINT => Ok((self.stream.uint(what)? as i64).wrapping_neg()),
            TYPE_UINT => Ok(self.stream.uint(what)? as i64),
            other => Err(crate::Error::Corrupt {
                at,
                what: format!("expected an integer for {what}, found type tag 0x{other:02x}"),
            }),
        }
    }

    /// A call argument: [`value`](Self::value), with the float that makes up most
    /// immediate-mode arguments (glVertex, glTexCoord, glNormal) read inline.
    #[inline]
    pub(crate) fn arg_value(&mut self) -> Result<Value> {
        if self.stream.peek() == Some(TYPE_FLOAT) {
            if let Some(f) = self.stream.tagged_f32() {
                self.charge_call(std::mem::size_of::<Value>() as u64)?;
                return Ok(Value::Float(f));
            }
        }
        self.value(0)
    }

    /// [`arg_value`](Self::arg_value) stored into `slot` (left as it was on an error).
    /// A float is written into the slot itself: built in a temporary and copied, the value
    /// was read back wider than it was written, a store-forwarding stall per argument that
    /// made up most of the decoding time of an immediate-mode trace.
    #[inline]
    pub(crate) fn arg_into(&mut self, slot: &mut Option<Value>) -> Result<()> {
        if self.stream.peek() == Some(TYPE_FLOAT) {
            if let Some(f) = self.stream.tagged_f32() {
                self.charge_call(std::mem::size_of::<Value>() as u64)?;
                *slot = Some(Value::Float(f));
                return Ok(());
            }
        }
        *slot = Some(self.value(0)?);
        Ok(())
    }

    /// One value; `depth` counts enclosing arrays/structs/reprs so that a
    /// forged deeply nested value cannot overflow the stack.
    pub(crate) fn value(&mut self, depth: u32) -> Result<Value> {
        if depth > self.limits.max_depth {
            return Err(self.stream.corrupt(format!("values nested deeper than {} levels", self.limits.max_depth)));
        }
        let tag_at = self.stream.loc();
        let tag = self.stream.byte("value type")?;
        // Every value costs its slot, even a one-byte NULL: without this an
        // array of a billion NULLs (a few KB compressed) would be accepted.
        self.charge_call(std::mem::size_of::<Value>() as u64)?;
        Ok(match tag {
            TYPE_NULL => Value::Null,
            TYPE_FALSE => Value::Bool(false),
            TYPE_TRUE => Value::Bool(true),
            TYPE_SINT => Value::SInt((self.stream.uint("signed integer")? as i64).wrapping_neg()),
            TYPE_UINT => Value::UInt(self.stream.uint("unsigned integer")?),
            TYPE_FLOAT => Value::Float(self.stream.f32("float")?),
            TYPE_DOUBLE => Value::Double(self.stream.f64("double")?),
            TYPE_STRING => Value::String(self.call_bytes("string")?),
            TYPE_BLOB => Value::Blob(self.call_bytes("blob")?),
            TYPE_ENUM => {
                if self.version >= 3 {
                    let sig = self.enum_sig()?;
                    let value = self.typed_sint("enum value")?;
                    Value::Enum { sig, value }
                } else {
                    let sig = self.old_enum_sig()?;
                    let value = sig.values.first().map_or(0, |(_, v)| *v);
                    Value::Enum { sig, value }
                }
            }
            TYPE_BITMASK => {
                let sig = self.bitmask_sig()?;
                let value = self.stream.uint("bitmask value")?;
                Value::Bitmask { sig, value }
            }
            TYPE_ARRAY => {
                let len = self.stream.uint("array length")?;
                // Every element takes at least one byte, so the loop ends at
                // the end of the stream even for a forged length.
                let mut values = Vec::with_capacity(capped_capacity(len));
                for _ in 0..len {
                    values.push(self.value(depth + 1)?);
                }
                Value::Array(values)
            }
            TYPE_STRUCT => {
                let sig = self.struct_sig()?;
                let mut members = Vec::with_capacity(sig.member_names.len());
                for _ in 0..sig.member_names.len() {
                    members.push(self.value(depth + 1)?);
                }
                Value::Struct { sig, members }
            }
            TYPE_OPAQUE => Value::Pointer(self.stream.uint("pointer")?),
            TYPE_REPR => {
                // The writer emits the human-readable form first.
                let human = Box::new(self.value(depth + 1)?);
                let machine = Box::new(self.value(depth + 1)?);
                Value::Repr { human, machine }
            }
            TYPE_WSTRING => {
                let len = self.stream.uint("wide string length")?;
                let limit = self.limits.max_blob_size;
                if len > limit {
                    return Err(self.stream.too_large("wide string", len, limit));
                }
                self.charge_call(len * 4)?;
                let mut units = Vec::with_capacity(capped_capacity(len));
                for _ in 0..len {
                    // wchar_t is 32 bits on the platforms apitrace traces with
                    // wide strings; wider values are truncated like the C++ reader.
                    units.push(self.stream.uint("wide string character")? as u32);
                }
                Value::WString(units)
            }
            other => {
                return Err(crate::Error::Corrupt { at: tag_at, what: format!("unknown value type tag 0x{other:02x}") })
            }
        })
    }
}
