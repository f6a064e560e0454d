//! Typed access to a traced call's arguments, with errors that name the call.

use std::fmt;

use ffvk_trace::{Call, Value};

/// A failure to replay one call (or to read the trace), naming the call when known.
#[derive(Debug)]
pub struct ReplayError {
    /// Call number, if the failure belongs to one call.
    pub call: Option<u32>,
    /// What went wrong.
    pub what: String,
}

impl ReplayError {
    /// An error attributed to `call`.
    pub fn at(call: &Call, what: impl Into<String>) -> Self {
        ReplayError { call: Some(call.no), what: format!("{}: {}", call.name, what.into()) }
    }
}

impl fmt::Display for ReplayError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.call {
            Some(no) => write!(f, "call {no} {}", self.what),
            None => f.write_str(&self.what),
        }
    }
}

/// Result alias for replay steps.
pub type Result<T, E = ReplayError> = std::result::Result<T, E>;

/// Typed view of a call's arguments. Every accessor fails (rather than
/// guessing) when the trace lacks the argument or it has the wrong type, so
/// a corrupt trace stops with a message instead of replaying garbage.
pub struct Args<'a> {
    /// The call.
    pub call: &'a Call,
}

impl<'a> Args<'a> {
    /// Wraps `call`.
    pub fn new(call: &'a Call) -> Self {
        Args { call }
    }

    /// The raw value of argument `i`.
    pub fn value(&self, i: usize) -> Result<&'a Value> {
        self.call.arg(i).ok_or_else(|| {
            let name = self.call.args.get(i).map_or_else(|| format!("#{i}"), |a| a.name.to_string());
            ReplayError::at(self.call, format!("argument `{name}` missing from the trace"))
        })
    }

    fn bad(&self, i: usize, want: &str) -> ReplayError {
        let name = self.call.args.get(i).map_or_else(|| format!("#{i}"), |a| a.name.to_string());
        ReplayError::at(self.call, format!("argument `{name}` is not {want}"))
    }

    /// Signed integer (also enums, booleans).
    pub fn i64(&self, i: usize) -> Result<i64> {
        self.value(i)?.as_i64().ok_or_else(|| self.bad(i, "an integer"))
    }

    /// GLint / GLsizei.
    pub fn i(&self, i: usize) -> Result<i32> {
        // Wider values are clamped, not wrapped: GL would reject them anyway.
        Ok(self.i64(i)?.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32)
    }

    /// GLuint / GLenum / GLbitfield.
    pub fn u(&self, i: usize) -> Result<u32> {
        let v = self.i64(i)?;
        // GLenum arguments are sometimes traced as signed (GLint internalformat).
        Ok(if v < 0 { v as i32 as u32 } else { v.min(i64::from(u32::MAX)) as u32 })
    }

    /// GLboolean.
    pub fn b(&self, i: usize) -> Result<bool> {
        self.value(i)?.as_bool().ok_or_else(|| self.bad(i, "a boolean"))
    }

    /// GLdouble (also floats and integers).
    pub fn d(&self, i: usize) -> Result<f64> {
        let v = self.value(i)?;
        // Enum-typed parameters (glTexParameterf(.., GL_LINEAR)) are numbers too.
        v.as_f64().or_else(|| v.as_i64().map(|x| x as f64)).ok_or_else(|| self.bad(i, "a number"))
    }

    /// GLfloat.
    pub fn f(&self, i: usize) -> Result<f32> {
        Ok(self.d(i)? as f32)
    }

    /// An array of numbers (the `v` forms of GL calls).
    pub fn doubles(&self, i: usize) -> Result<Vec<f64>> {
        let v = self.value(i)?;
        match v {
            Value::Array(items) => {
                items.iter().map(|x| number(x).ok_or_else(|| self.bad(i, "an array of numbers"))).collect()
            }
            // A one-element parameter is sometimes traced as a scalar.
            other => number(other).map(|x| vec![x]).ok_or_else(|| self.bad(i, "an array of numbers")),
        }
    }

    /// The first `out.len()` numbers of array argument `i` (the `v` forms),
    /// without allocating; returns how many the trace holds (which may be
    /// fewer than `out.len()`: the rest of `out` is left as it was).
    pub fn doubles_into(&self, i: usize, out: &mut [f64]) -> Result<usize> {
        let v = self.value(i)?;
        let items = match v {
            Value::Array(items) => items.as_slice(),
            // A one-element parameter is sometimes traced as a scalar.
            other => std::slice::from_ref(other),
        };
        for (o, x) in out.iter_mut().zip(items) {
            *o = number(x).ok_or_else(|| self.bad(i, "an array of numbers"))?;
        }
        Ok(items.len().min(out.len()))
    }

    /// An array of floats, padded with zeros to at least `min` entries.
    pub fn floats(&self, i: usize, min: usize) -> Result<Vec<f32>> {
        let mut v: Vec<f32> = self.doubles(i)?.into_iter().map(|x| x as f32).collect();
        if v.len() < min {
            v.resize(min, 0.0);
        }
        Ok(v)
    }

    /// An array of unsigned integers (names passed to glDeleteTextures, ...).
    pub fn uints(&self, i: usize) -> Result<Vec<u32>> {
        let v = self.value(i)?;
        match v {
            Value::Array(items) => items
                .iter()
                .map(|x| x.as_u64().map(|n| n as u32).ok_or_else(|| self.bad(i, "an array of integers")))
                .collect(),
            Value::Null => Ok(Vec::new()),
            other => other.as_u64().map(|n| vec![n as u32]).ok_or_else(|| self.bad(i, "an array of integers")),
        }
    }

    /// Client memory recorded as a blob: `Ok(None)` for a null pointer.
    /// Any other pointer (an offset into a bound buffer object, or memory the
    /// tracer did not capture) is an error the caller may turn into
    /// "unsupported".
    pub fn blob(&self, i: usize) -> Result<Option<&'a [u8]>> {
        match self.value(i)? {
            Value::Null => Ok(None),
            Value::Blob(b) => Ok(Some(b)),
            Value::String(b) => Ok(Some(b)),
            Value::Pointer(0) | Value::UInt(0) => Ok(None),
            _ => Err(self.bad(i, "client memory recorded as a blob (a buffer-object offset?)")),
        }
    }

    /// The return value as an integer.
    pub fn ret_i64(&self) -> Result<i64> {
        self.call
            .ret
            .as_ref()
            .and_then(Value::as_i64)
            .ok_or_else(|| ReplayError::at(self.call, "return value missing from the trace"))
    }

    /// The return value as an opaque handle.
    pub fn ret_handle(&self) -> Option<u64> {
        self.call.ret.as_ref().and_then(Value::as_pointer)
    }

    /// Argument `i` as an opaque handle (contexts, surfaces).
    pub fn handle(&self, i: usize) -> Result<u64> {
        self.value(i)?.as_pointer().ok_or_else(|| self.bad(i, "a handle"))
    }
}

/// A number from a float, integer or enum value.
fn number(v: &Value) -> Option<f64> {
    v.as_f64().or_else(|| v.as_i64().map(|x| x as f64))
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use ffvk_trace::{Arg, CallFlags, FunctionSig};

    use super::*;

    fn call(values: Vec<Option<Value>>) -> Call {
        let names = ["target", "level", "pixels"];
        let sig = Arc::new(FunctionSig {
            id: 1,
            name: "glTexSubImage2D".into(),
            arg_names: names.iter().map(|n| Arc::from(*n)).collect(),
        });
        Call {
            no: 42,
            thread: 0,
            name: sig.name.clone(),
            args: names.iter().zip(values).map(|(n, value)| Arg { name: Arc::from(*n), value }).collect(),
            sig,
            ret: None,
            flags: CallFlags::NONE,
            backtrace: None,
        }
    }

    #[test]
    fn doubles_into_reads_arrays_and_scalars_without_allocating() {
        let arr = Value::Array(vec![Value::Float(1.0), Value::SInt(-2), Value::Double(3.5)]);
        let c = call(vec![Some(arr), Some(Value::Float(7.0)), Some(Value::Array(vec![Value::Null]))]);
        let a = Args::new(&c);
        let mut out = [9.0; 4];
        // Fewer entries in the trace than asked for: the count says so.
        assert_eq!(a.doubles_into(0, &mut out).unwrap(), 3);
        assert_eq!(out, [1.0, -2.0, 3.5, 9.0]);
        let mut two = [0.0; 2];
        assert_eq!(a.doubles_into(0, &mut two).unwrap(), 2);
        assert_eq!(two, [1.0, -2.0]);
        assert_eq!(a.doubles_into(1, &mut out[..1]).unwrap(), 1);
        assert_eq!(out[0], 7.0);
        assert!(a.doubles_into(2, &mut out).unwrap_err().to_string().contains("not an array of numbers"));
    }

    #[test]
    fn missing_or_mistyped_arguments_name_the_call() {
        let c = call(vec![Some(Value::UInt(0xDE1)), Some(Value::Float(1.5)), None]);
        let a = Args::new(&c);
        assert_eq!(a.u(0).unwrap(), 0xDE1);
        assert_eq!(a.d(1).unwrap(), 1.5);
        let e = a.blob(2).unwrap_err().to_string();
        assert!(e.starts_with("call 42 glTexSubImage2D") && e.contains("`pixels` missing"), "{e}");
        let e = a.uints(1).unwrap_err().to_string();
        assert!(e.contains("call 42") && e.contains("`level`"), "{e}");
        assert!(a.ret_i64().is_err());
        let c = call(vec![Some(Value::Pointer(0x1000)), Some(Value::Null), Some(Value::Blob(vec![1, 2]))]);
        let a = Args::new(&c);
        assert!(a.blob(0).is_err(), "an offset into a buffer object is not client memory");
        assert_eq!(a.blob(1).unwrap(), None);
        assert_eq!(a.blob(2).unwrap(), Some(&[1u8, 2][..]));
    }
}
