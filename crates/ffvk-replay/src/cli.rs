//! Command line, modelled on glretrace's (`-S`, `-s`, `-b`, `--loop`).

use std::path::PathBuf;

use crate::callset::CallSet;

/// Usage text.
pub const USAGE: &str = "\
usage: ffvk-replay TRACE [options]

Replays an apitrace trace of a legacy OpenGL program through ffvk.

options:
  --size WxH        default framebuffer size (else the drawable size the trace records)
  -S CALLSET        snapshot after these calls (e.g. 12,40-50,frame; default: every frame)
  -s PREFIX         write snapshots as PREFIX<call number, 10 digits>.png
  -b, --benchmark   no snapshots, no error checks; print the frame rate
  --loop N          replay the trace N more times (frames repeat; snapshots only on the first pass)
  --report FILE     write the coverage / error-parity report as JSON
  --strict          exit 3 on any unsupported call, glGetError or query mismatch, or validation message
  --validation      run under the Vulkan validation layer with synchronization validation;
                    each message is printed to stderr as it happens and fails with exit 3
  --no-validation   run without it
                    (neither flag: FFVK_VALIDATION=1 or 0 decides, else on in debug builds)
  -h, --help        this text

exit status: 0 success, 1 usage or set-up error, 2 unreadable or corrupt trace, 3 checks failed";

/// Parsed options.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// The trace.
    pub trace: PathBuf,
    /// `--size`.
    pub size: Option<(u32, u32)>,
    /// `-S`.
    pub callset: Option<CallSet>,
    /// `-s`.
    pub prefix: Option<String>,
    /// `-b`.
    pub benchmark: bool,
    /// `--loop`.
    pub loops: u32,
    /// `--report`.
    pub report: Option<PathBuf>,
    /// `--strict`.
    pub strict: bool,
    /// `--validation` (`Some(true)`) or `--no-validation` (`Some(false)`);
    /// `None` leaves it to `FFVK_VALIDATION` and the build's default.
    pub validation: Option<bool>,
}

/// Why parsing stopped.
#[derive(Debug, PartialEq, Eq)]
pub enum CliError {
    /// `--help`.
    Help,
    /// A usage error, with its message.
    Usage(String),
}

fn parse_size(s: &str) -> Result<(u32, u32), CliError> {
    let bad = || CliError::Usage(format!("bad --size `{s}` (want WxH, e.g. 640x480)"));
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    if w == 0 || h == 0 || w > 16384 || h > 16384 {
        return Err(bad());
    }
    Ok((w, h))
}

/// Parses `args` (without the program name). `-S12` and `--size=WxH` forms are accepted too.
pub fn parse(args: impl IntoIterator<Item = String>) -> Result<Options, CliError> {
    let mut o = Options::default();
    let mut trace = None;
    let mut it = args.into_iter();
    while let Some(arg) = it.next() {
        // Split `--opt=value` and `-Svalue`.
        let (flag, inline) = if let Some((f, v)) = arg.split_once('=').filter(|_| arg.starts_with("--")) {
            (f.to_string(), Some(v.to_string()))
        } else if arg.len() > 2 && (arg.starts_with("-S") || arg.starts_with("-s")) && !arg.starts_with("--") {
            (arg[..2].to_string(), Some(arg[2..].to_string()))
        } else {
            (arg.clone(), None)
        };
        let mut value = |what: &str| {
            inline.clone().or_else(|| it.next()).ok_or_else(|| CliError::Usage(format!("{what} needs a value")))
        };
        match flag.as_str() {
            "-h" | "--help" => return Err(CliError::Help),
            "--size" => o.size = Some(parse_size(&value("--size")?)?),
            "-S" | "--snapshot" => o.callset = Some(CallSet::parse(&value("-S")?).map_err(CliError::Usage)?),
            "-s" | "--snapshot-prefix" => o.prefix = Some(value("-s")?),
            "-b" | "--benchmark" => o.benchmark = true,
            "--loop" => {
                let v = value("--loop")?;
                o.loops = v.parse().map_err(|_| CliError::Usage(format!("bad --loop count `{v}`")))?;
            }
            "--report" => o.report = Some(PathBuf::from(value("--report")?)),
            "--strict" => o.strict = true,
            "--validation" => o.validation = Some(true),
            "--no-validation" => o.validation = Some(false),
            f if f.starts_with('-') && f != "-" => return Err(CliError::Usage(format!("unknown option `{f}`"))),
            _ if trace.is_none() => trace = Some(PathBuf::from(arg)),
            _ => return Err(CliError::Usage(format!("unexpected argument `{arg}` (one trace at a time)"))),
        }
    }
    o.trace = trace.ok_or_else(|| CliError::Usage("no trace given".into()))?;
    Ok(o)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Result<Options, CliError> {
        parse(s.split_whitespace().map(String::from))
    }

    #[test]
    fn glretrace_style_options() {
        let o = p("t.trace -S 3,frame -s out/snap_ --size 64x32 --loop 2 -b --strict").unwrap();
        assert_eq!(o.trace, PathBuf::from("t.trace"));
        assert_eq!(o.size, Some((64, 32)));
        assert_eq!(o.prefix.as_deref(), Some("out/snap_"));
        assert!(o.callset.is_some() && o.benchmark && o.strict && o.loops == 2);
        assert!(p("-Sframe t.trace --size=8x8").unwrap().callset.is_some());
        assert!(matches!(p("t.trace --size 0x3"), Err(CliError::Usage(_))));
        assert!(matches!(p("--bogus t.trace"), Err(CliError::Usage(_))));
        assert!(matches!(p(""), Err(CliError::Usage(_))));
        assert_eq!(p("--help").unwrap_err(), CliError::Help);
        assert_eq!(p("t.trace").unwrap().validation, None, "the environment decides");
        assert_eq!(p("t.trace --validation").unwrap().validation, Some(true));
        assert_eq!(p("t.trace --no-validation").unwrap().validation, Some(false));
    }
}
