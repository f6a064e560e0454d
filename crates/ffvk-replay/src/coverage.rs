//! How much of GL 1.0–2.1's fixed-function API the replayer covers, checked
//! against the entry-point list in `tests/gl_fixed_function.txt`.
//!
//! Each entry point is dispatched with no arguments on a context whose
//! backend executes nothing: a dispatch table that recognises the name
//! either replays it or fails reading an argument (the "missing from the
//! trace" error of [`Args`]); an unknown name comes back
//! [`Outcome::Unsupported`]. Any other error is a failure of the test, not
//! coverage.

use std::sync::Arc;

use ffvk_gl::{GlContext, NullBackend};
use ffvk_trace::{Call, CallFlags, FunctionSig};

use crate::args::Args;
use crate::dispatch::{base_name, gl_call, GlState, Outcome};

/// How the replayer treats one entry point.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Class {
    Replayed,
    Accepted,
    Unsupported,
    /// Stopped with an error other than a missing argument.
    Failed(String),
}

fn classify(name: &str) -> Class {
    let sig = Arc::new(FunctionSig { id: 0, name: name.into(), arg_names: Vec::new() });
    let call = Call {
        no: 0,
        thread: 0,
        name: sig.name.clone(),
        sig,
        args: Vec::new(),
        ret: None,
        flags: CallFlags::NONE,
        backtrace: None,
    };
    let mut ctx = GlContext::new(NullBackend);
    let mut st = GlState::default();
    match gl_call(base_name(name), &Args::new(&call), &mut ctx, &mut st) {
        Ok(Outcome::Unsupported(_)) => Class::Unsupported,
        Ok(Outcome::Harmless) => Class::Accepted,
        Ok(_) => Class::Replayed,
        // Recognised: the table went for an argument the empty call lacks.
        Err(e) if is_missing_argument(&e.what) => Class::Replayed,
        Err(e) => Class::Failed(e.to_string()),
    }
}

/// Whether `what` is [`Args`]' error for an argument the trace lacks.
fn is_missing_argument(what: &str) -> bool {
    what.split_once(": argument `#").is_some_and(|(_, rest)| {
        rest.split_once("` missing from the trace")
            .is_some_and(|(index, tail)| tail.is_empty() && index.parse::<usize>().is_ok())
    })
}

#[test]
fn gl_1x_2x_fixed_function_coverage() {
    let list = include_str!("../tests/gl_fixed_function.txt");
    let names: Vec<&str> = list.lines().filter(|l| l.starts_with("gl")).collect();
    let mut by_class = std::collections::BTreeMap::<&str, Vec<&str>>::new();
    let mut failed = Vec::new();
    for &n in &names {
        let class = match classify(n) {
            Class::Replayed => "replayed",
            Class::Accepted => "accepted",
            Class::Unsupported => "unsupported",
            Class::Failed(why) => {
                failed.push(why);
                "failed"
            }
        };
        by_class.entry(class).or_default().push(n);
    }
    let count = |c: &str| by_class.get(c).map_or(0, Vec::len);
    println!(
        "{} entry points: {} replayed, {} accepted (queries not compared), {} unsupported",
        names.len(),
        count("replayed"),
        count("accepted"),
        count("unsupported")
    );
    println!("unsupported: {}", by_class.get("unsupported").map(|v| v.join(" ")).unwrap_or_default());
    println!("accepted: {}", by_class.get("accepted").map(|v| v.join(" ")).unwrap_or_default());
    assert!(failed.is_empty(), "dispatch errors that are not a missing argument: {failed:#?}");
    assert!(is_missing_argument("glFoo: argument `#3` missing from the trace"));
    assert!(!is_missing_argument("glFoo: list name type 0x1 not supported"));
    assert!(!is_missing_argument("glFoo: return value missing from the trace"));
    // The common legacy paths must stay covered.
    for n in ["glTexImage2D", "glColor4ubv", "glVertex2i", "glCallLists", "glRectf", "glTexGendv", "glWindowPos2f"] {
        assert_eq!(classify(n), Class::Replayed, "{n}");
    }
    for n in ["glBindBuffer", "glBufferData", "glMapBuffer", "glDrawRangeElements", "glInterleavedArrays"] {
        assert_eq!(classify(n), Class::Replayed, "{n}");
    }
    for n in ["glIndexi", "glClearIndex", "glRasterPos4f", "glWindowPos3fv", "glDrawBuffers", "glPushClientAttrib"] {
        assert_eq!(classify(n), Class::Replayed, "{n}");
    }
    // Queries are executed and compared with the trace's answers (dispatch/query.rs).
    for n in ["glGetIntegerv", "glIsEnabled", "glGetLightfv", "glGetTexLevelParameteriv", "glIsTexture", "glGetString"]
    {
        assert_eq!(classify(n), Class::Replayed, "{n}");
    }
    // GL_ARB_imaging (tables, histogram, minmax, convolution) is replayed with its arguments.
    for n in ["glColorTable", "glGetColorTableParameteriv", "glHistogram", "glGetMinmax", "glResetHistogram"] {
        assert_eq!(classify(n), Class::Replayed, "{n}");
    }
    // ARB_imaging's convolution is implemented: replayed with its arguments.
    for n in
        ["glConvolutionFilter2D", "glSeparableFilter2D", "glCopyConvolutionFilter1D", "glGetConvolutionParameteriv"]
    {
        assert_eq!(classify(n), Class::Replayed, "{n}");
    }
    assert!(count("replayed") >= 230, "coverage regressed: {by_class:?}");
}
