//! Decoded argument and return values, and the signatures they refer to.

use std::sync::Arc;

/// Signature of a traced function: its name and argument names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FunctionSig {
    /// Id the trace uses for this signature.
    pub id: u64,
    /// Function name, e.g. `glTexImage2D`.
    pub name: Arc<str>,
    /// Argument names, in argument order.
    pub arg_names: Vec<Arc<str>>,
}

/// An enumeration type: the full set of symbolic names it can take.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct EnumSig {
    /// Id the trace uses for this signature.
    pub id: u64,
    /// `(name, value)` pairs, in trace order.  Several names may share a value.
    pub values: Vec<(Arc<str>, i64)>,
}

impl EnumSig {
    /// First name with the given value (what `apitrace dump` prints).
    pub fn name_of(&self, value: i64) -> Option<&str> {
        self.values.iter().find(|(_, v)| *v == value).map(|(n, _)| &**n)
    }
}

/// A bitmask type: named flags.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BitmaskSig {
    /// Id the trace uses for this signature.
    pub id: u64,
    /// `(name, flag bits)` pairs, in trace order; a zero flag names the empty mask.
    pub flags: Vec<(Arc<str>, u64)>,
}

impl BitmaskSig {
    /// Split `value` into flag names the way `apitrace dump` does; bits no
    /// flag covers are returned as the remainder.
    pub fn decompose(&self, value: u64) -> (Vec<&str>, u64) {
        let mut names = Vec::new();
        let mut rest = value;
        for (name, bits) in &self.flags {
            if (*bits != 0 && rest & bits == *bits) || (*bits == 0 && value == 0) {
                names.push(&**name);
                rest &= !bits;
            }
            if rest == 0 {
                break;
            }
        }
        (names, rest)
    }
}

/// A structure type: its name and member names.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StructSig {
    /// Id the trace uses for this signature.
    pub id: u64,
    /// Structure name (may be empty).
    pub name: Arc<str>,
    /// Member names, in member order (empty for anonymous members).
    pub member_names: Vec<Arc<str>>,
}

/// One frame of a call's stack backtrace (recorded when tracing with
/// `APITRACE_BACKTRACE`).  Every part is optional.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct StackFrame {
    /// Module (executable or shared library) path.
    pub module: Option<Arc<str>>,
    /// Function name.
    pub function: Option<Arc<str>>,
    /// Source file name.
    pub filename: Option<Arc<str>>,
    /// Source line number.
    pub line: Option<u64>,
    /// Byte offset from the start of the module.
    pub offset: Option<u64>,
}

/// One value as recorded by apitrace.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// Null pointer.
    Null,
    /// Boolean.
    Bool(bool),
    /// Negative integer (apitrace only uses this tag for values below zero).
    SInt(i64),
    /// Non-negative integer.
    UInt(u64),
    /// Single-precision float.
    Float(f32),
    /// Double-precision float.
    Double(f64),
    /// Character string without the implied zero terminator; usually, but
    /// not necessarily, UTF-8.
    String(Vec<u8>),
    /// Wide string (`wchar_t` code units).
    WString(Vec<u32>),
    /// Binary blob, e.g. pixel data passed to `glTexImage2D`.
    Blob(Vec<u8>),
    /// Enumerant with its type.
    Enum {
        /// The enumeration type.
        sig: Arc<EnumSig>,
        /// The value.
        value: i64,
    },
    /// Bitmask with its flag names.
    Bitmask {
        /// The bitmask type.
        sig: Arc<BitmaskSig>,
        /// The bits.
        value: u64,
    },
    /// Array; apitrace also records output pointers as one-element arrays.
    Array(Vec<Value>),
    /// Structure.
    Struct {
        /// The structure type.
        sig: Arc<StructSig>,
        /// Member values, in member order.
        members: Vec<Value>,
    },
    /// Opaque pointer (address in the traced process).
    Pointer(u64),
    /// A value with both a human-readable and a machine-readable form.
    Repr {
        /// Human-readable form (what `apitrace dump` prints).
        human: Box<Value>,
        /// Machine-readable form.
        machine: Box<Value>,
    },
}

impl Value {
    /// Integer view: integers, booleans, enums and bitmasks (and the machine
    /// side of a [`Value::Repr`]); `None` when out of range or not integral.
    pub fn as_i64(&self) -> Option<i64> {
        match self {
            Value::Bool(b) => Some(i64::from(*b)),
            Value::SInt(v) => Some(*v),
            Value::UInt(v) => i64::try_from(*v).ok(),
            Value::Enum { value, .. } => Some(*value),
            Value::Bitmask { value, .. } => i64::try_from(*value).ok(),
            Value::Repr { machine, .. } => machine.as_i64(),
            _ => None,
        }
    }

    /// Unsigned view of integral values (see [`Value::as_i64`]); negative
    /// values give `None`.
    pub fn as_u64(&self) -> Option<u64> {
        match self {
            Value::Bool(b) => Some(u64::from(*b)),
            Value::SInt(v) => u64::try_from(*v).ok(),
            Value::UInt(v) => Some(*v),
            Value::Enum { value, .. } => u64::try_from(*value).ok(),
            Value::Bitmask { value, .. } => Some(*value),
            Value::Repr { machine, .. } => machine.as_u64(),
            _ => None,
        }
    }

    /// Floating-point view of floats and integers.
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            Value::Float(v) => Some(f64::from(*v)),
            Value::Double(v) => Some(*v),
            // Precision loss above 2^53 is inherent to the conversion.
            Value::SInt(v) => Some(*v as f64),
            Value::UInt(v) => Some(*v as f64),
            Value::Repr { machine, .. } => machine.as_f64(),
            _ => None,
        }
    }

    /// Boolean view: booleans and integers (non-zero is true).
    pub fn as_bool(&self) -> Option<bool> {
        match self {
            Value::Bool(b) => Some(*b),
            _ => self.as_i64().map(|v| v != 0),
        }
    }

    /// Pointer view: the address of [`Value::Pointer`], 0 for [`Value::Null`],
    /// or an unsigned integer (handles are often traced as integers).
    pub fn as_pointer(&self) -> Option<u64> {
        match self {
            Value::Null => Some(0),
            Value::Pointer(p) => Some(*p),
            Value::UInt(v) => Some(*v),
            _ => None,
        }
    }

    /// Blob contents.
    pub fn as_blob(&self) -> Option<&[u8]> {
        match self {
            Value::Blob(b) => Some(b),
            _ => None,
        }
    }

    /// Raw bytes of a string or blob.
    pub fn as_bytes(&self) -> Option<&[u8]> {
        match self {
            Value::Blob(b) | Value::String(b) => Some(b),
            _ => None,
        }
    }

    /// String contents, when valid UTF-8 (the human side of a [`Value::Repr`]
    /// counts).
    pub fn as_str(&self) -> Option<&str> {
        match self {
            Value::String(b) => std::str::from_utf8(b).ok(),
            Value::Repr { human, .. } => human.as_str(),
            _ => None,
        }
    }

    /// Array elements.
    pub fn as_array(&self) -> Option<&[Value]> {
        match self {
            Value::Array(v) => Some(v),
            _ => None,
        }
    }

    /// Structure type and members.
    pub fn as_struct(&self) -> Option<(&StructSig, &[Value])> {
        match self {
            Value::Struct { sig, members } => Some((sig, members)),
            _ => None,
        }
    }

    /// Member of a structure by name.
    pub fn member(&self, name: &str) -> Option<&Value> {
        let (sig, members) = self.as_struct()?;
        let i = sig.member_names.iter().position(|n| &**n == name)?;
        members.get(i)
    }

    /// Symbolic name of an enum value (e.g. `"GL_TEXTURE_2D"`).
    pub fn as_enum_name(&self) -> Option<&str> {
        match self {
            Value::Enum { sig, value } => sig.name_of(*value),
            _ => None,
        }
    }

    /// Whether this is the null pointer.
    pub fn is_null(&self) -> bool {
        matches!(self, Value::Null)
    }
}
