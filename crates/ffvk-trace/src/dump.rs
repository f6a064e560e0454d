//! Text rendering in the style of `apitrace dump --color=never`, so output
//! can be diffed against apitrace's own (handy for debugging the decoder and
//! replay).  The `Display` impls of [`Value`] and [`Call`] use it.

use std::fmt::{self, Write};

use crate::call::Call;
use crate::value::{StackFrame, Value};

/// Options of [`Call::dump`], mirroring `apitrace dump`'s switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DumpOptions {
    /// Prefix the call number (`--call-nos`, default on).
    pub call_nos: bool,
    /// Prefix `@thread` in hex (`--thread-ids`, default off).
    pub thread_ids: bool,
    /// Print `name = ` before each argument (`--arg-names`, default on).
    pub arg_names: bool,
}

impl Default for DumpOptions {
    fn default() -> Self {
        DumpOptions { call_nos: true, thread_ids: false, arg_names: true }
    }
}

/// Format like C++ `ostream << v` with `precision(prec)` in the default
/// float field: `%g` without the trailing zeros.
fn write_g(f: &mut dyn Write, v: f64, prec: usize) -> fmt::Result {
    if v.is_nan() {
        return f.write_str(if v.is_sign_negative() { "-nan" } else { "nan" });
    }
    if v.is_infinite() {
        return f.write_str(if v < 0.0 { "-inf" } else { "inf" });
    }
    if v == 0.0 {
        return f.write_str(if v.is_sign_negative() { "-0" } else { "0" });
    }
    // The exponent after rounding to `prec` significant digits decides
    // between fixed and scientific notation, exactly as %g does.
    let sci = format!("{:.*e}", prec - 1, v);
    let (mantissa, exp) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let strip = |s: &str| -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s.to_string()
        }
    };
    if exp < -4 || exp >= prec as i32 {
        let sign = if exp < 0 { '-' } else { '+' };
        write!(f, "{}e{sign}{:02}", strip(mantissa), exp.abs())
    } else {
        let decimals = (prec as i32 - 1 - exp).max(0) as usize;
        f.write_str(&strip(&format!("{v:.decimals$}")))
    }
}

/// apitrace's string escaping, quirks included (its octal escape repeats
/// the middle digit, and bytes are sign-extended C `char`s).
fn write_string(f: &mut dyn Write, units: impl Iterator<Item = u32>) -> fmt::Result {
    f.write_char('"')?;
    for c in units {
        match c {
            0x22 => f.write_str("\\\"")?,
            0x5c => f.write_str("\\\\")?,
            0x20..=0x7e => f.write_char(char::from(c as u8))?,
            0x09 => f.write_char('\t')?,
            0x0d => {}
            0x0a => f.write_char('\n')?,
            _ => {
                let o0 = c & 7;
                let o1 = (c >> 3) & 7;
                f.write_char('\\')?;
                if o1 != 0 {
                    write!(f, "{o1}{o1}")?;
                }
                write!(f, "{o0}")?;
            }
        }
    }
    f.write_char('"')
}

fn write_value(f: &mut dyn Write, v: &Value) -> fmt::Result {
    match v {
        Value::Null => f.write_str("NULL"),
        Value::Bool(b) => f.write_str(if *b { "true" } else { "false" }),
        Value::SInt(i) => write!(f, "{i}"),
        Value::UInt(u) => write!(f, "{u}"),
        Value::Float(x) => write_g(f, f64::from(*x), 7),
        Value::Double(x) => write_g(f, *x, 16),
        // C `char` is signed on the platforms apitrace dumps on.
        Value::String(s) => write_string(f, s.iter().map(|b| *b as i8 as i32 as u32)),
        Value::WString(s) => {
            f.write_char('L')?;
            write_string(f, s.iter().copied())
        }
        Value::Blob(b) => write!(f, "blob({})", b.len()),
        Value::Enum { sig, value } => match sig.name_of(*value) {
            Some(name) => f.write_str(name),
            None => write!(f, "{value}"),
        },
        Value::Bitmask { sig, value } => {
            let (names, rest) = sig.decompose(*value);
            f.write_str(&names.join(" | "))?;
            if rest != 0 || names.is_empty() {
                if !names.is_empty() {
                    f.write_str(" | ")?;
                }
                write!(f, "0x{rest:x}")?;
            }
            Ok(())
        }
        Value::Array(items) if items.len() == 1 => {
            f.write_char('&')?;
            write_value(f, &items[0])
        }
        Value::Array(items) => {
            f.write_char('{')?;
            for (i, item) in items.iter().enumerate() {
                if i > 0 {
                    f.write_str(", ")?;
                }
                write_value(f, item)?;
            }
            f.write_char('}')
        }
        Value::Struct { .. } => {
            f.write_char('{')?;
            write_members(f, v, &mut "")?;
            f.write_char('}')
        }
        Value::Pointer(p) => write!(f, "0x{p:x}"),
        Value::Repr { human, .. } => write_value(f, human),
    }
}

/// Members of a struct; anonymous struct members are flattened into their parent.
fn write_members(f: &mut dyn Write, v: &Value, sep: &mut &'static str) -> fmt::Result {
    let Some((sig, members)) = v.as_struct() else {
        return Ok(());
    };
    for (name, member) in sig.member_names.iter().zip(members) {
        if name.is_empty() {
            write_members(f, member, sep)?;
            continue;
        }
        write!(f, "{sep}{name} = ")?;
        write_value(f, member)?;
        *sep = ", ";
    }
    Ok(())
}

fn write_frame(f: &mut dyn Write, frame: &StackFrame) -> fmt::Result {
    f.write_str(frame.module.as_deref().unwrap_or("?"))?;
    if let Some(function) = &frame.function {
        write!(f, ": {function}")?;
    }
    if let Some(offset) = frame.offset {
        write!(f, "+0x{offset:x}")?;
    }
    if let Some(filename) = &frame.filename {
        write!(f, ": {filename}")?;
        if let Some(line) = frame.line {
            write!(f, ":{line}")?;
        }
    }
    Ok(())
}

impl fmt::Display for StackFrame {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_frame(f, self)
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_value(f, self)
    }
}

impl Call {
    /// One call as `apitrace dump --color=never` prints it: one line (more
    /// if strings contain newlines), then the backtrace lines if any; without
    /// the final newline, and without the blank line apitrace adds after
    /// frame-ending calls.
    pub fn dump(&self, opts: &DumpOptions) -> String {
        let mut s = String::new();
        // Writing to a String cannot fail.
        let _ = self.write_dump(&mut s, opts);
        s
    }

    fn write_dump(&self, f: &mut dyn Write, opts: &DumpOptions) -> fmt::Result {
        if opts.call_nos {
            write!(f, "{} ", self.no)?;
        }
        if opts.thread_ids {
            write!(f, "@{:x} ", self.thread)?;
        }
        write!(f, "{}(", self.name)?;
        for (i, arg) in self.args.iter().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            if opts.arg_names {
                write!(f, "{} = ", arg.name)?;
            }
            match &arg.value {
                Some(v) => write_value(f, v)?,
                None => f.write_char('?')?,
            }
        }
        f.write_char(')')?;
        if let Some(ret) = &self.ret {
            f.write_str(" = ")?;
            write_value(f, ret)?;
        }
        if self.flags.is_fake() || self.flags.is_incomplete() {
            f.write_str(" //")?;
            if self.flags.is_fake() {
                f.write_str(" fake")?;
            }
            if self.flags.is_incomplete() {
                f.write_str(" incomplete")?;
            }
        }
        if let Some(frames) = &self.backtrace {
            f.write_str("\nBacktrace:")?;
            for frame in frames {
                f.write_char('\n')?;
                write_frame(f, frame)?;
            }
        }
        Ok(())
    }
}

impl fmt::Display for Call {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.write_dump(f, &DumpOptions::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn g(v: f64, p: usize) -> String {
        let mut s = String::new();
        write_g(&mut s, v, p).unwrap();
        s
    }

    #[test]
    fn g_format_matches_cxx_ostream() {
        assert_eq!(g(1.0, 7), "1");
        assert_eq!(g(0.25, 7), "0.25");
        assert_eq!(g(-1.0, 16), "-1");
        assert_eq!(g(f64::from(0.1f32), 7), "0.1");
        assert_eq!(g(0.1, 16), "0.1");
        assert_eq!(g(1e-5, 7), "1e-05");
        assert_eq!(g(1234567.0, 7), "1234567");
        assert_eq!(g(12345678.0, 7), "1.234568e+07");
        assert_eq!(g(0.0001, 7), "0.0001");
        assert_eq!(g(-0.0, 7), "-0");
    }
}
