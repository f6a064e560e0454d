//! How much of GL 1.0–2.1's fixed-function API the replayer covers, checked
//! against the entry-point list in `tests/gl_fixed_function.txt`.
//!
//! Each entry point is dispatched with no arguments on a context whose
//! backend executes nothing: a dispatch table that recognises the name
//! either replays it or fails reading its first argument; an unknown name
//! comes back [`Outcome::Unsupported`].

use std::sync::Arc;

use ffvk_gl::{GlContext, NullBackend};
use ffvk_trace::{Call, CallFlags, FunctionSig};

use crate::args::Args;
use crate::dispatch::{base_name, gl_call, GlState, Outcome};

/// How the replayer treats one entry point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Class {
    Replayed,
    Accepted,
    Unsupported,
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
        // Recognised: replayed, or stopped at the first (missing) argument.
        Ok(_) | Err(_) => Class::Replayed,
    }
}

#[test]
fn gl_1x_2x_fixed_function_coverage() {
    let list = include_str!("../tests/gl_fixed_function.txt");
    let names: Vec<&str> = list.lines().filter(|l| l.starts_with("gl")).collect();
    let mut by_class = std::collections::BTreeMap::<&str, Vec<&str>>::new();
    for &n in &names {
        let class = match classify(n) {
            Class::Replayed => "replayed",
            Class::Accepted => "accepted",
            Class::Unsupported => "unsupported",
        };
        by_class.entry(class).or_default().push(n);
    }
    let count = |c: &str| by_class.get(c).map_or(0, Vec::len);
    println!(
        "{} entry points: {} replayed, {} accepted (queries), {} unsupported",
        names.len(),
        count("replayed"),
        count("accepted"),
        count("unsupported")
    );
    println!("unsupported: {}", by_class.get("unsupported").map(|v| v.join(" ")).unwrap_or_default());
    // The common legacy paths must stay covered.
    for n in ["glTexImage2D", "glColor4ubv", "glVertex2i", "glCallLists", "glRectf", "glTexGendv", "glWindowPos2f"] {
        assert_eq!(classify(n), Class::Replayed, "{n}");
    }
    assert_eq!(classify("glBindBuffer"), Class::Unsupported);
    assert!(count("replayed") >= 230, "coverage regressed: {by_class:?}");
}
