//! The default framebuffer size a trace records.
//!
//! apitrace writes a *fake* glViewport (and glScissor) with the drawable's
//! size right after each eglMakeCurrent/glXMakeCurrent; pbuffers carry their
//! size in the attribute list; programs that ask (eglQuerySurface,
//! glXQueryDrawable) have the answer recorded. The first of these wins; a
//! trace with none falls back to its first real glViewport.

use std::path::Path;

use ffvk_trace::{Call, TraceReader, Value};

/// Calls scanned before giving up on finding a size (keeps start-up fast on huge traces).
const SCAN_LIMIT: usize = 200_000;

const EGL_HEIGHT: i64 = 0x3056;
const EGL_WIDTH: i64 = 0x3057;
const GLX_WIDTH: i64 = 0x801D;
const GLX_HEIGHT: i64 = 0x801E;

/// Scans the start of the trace for the drawable size. Read errors end the
/// scan quietly: the replay itself reports them, at the right call.
pub fn scan(path: &Path) -> Option<(u32, u32)> {
    let reader = TraceReader::open(path).ok()?;
    let mut first_viewport = None;
    let (mut qw, mut qh) = (None, None);
    for call in reader.take(SCAN_LIMIT) {
        let Ok(call) = call else { break };
        if let Some(size) = recorded(&call, &mut qw, &mut qh) {
            return Some(size);
        }
        if first_viewport.is_none() && &*call.name == "glViewport" {
            first_viewport = viewport(&call);
        }
    }
    first_viewport
}

fn positive(w: i64, h: i64) -> Option<(u32, u32)> {
    (w > 0 && h > 0 && w <= 16384 && h <= 16384).then_some((w as u32, h as u32))
}

fn viewport(call: &Call) -> Option<(u32, u32)> {
    positive(call.arg(2)?.as_i64()?, call.arg(3)?.as_i64()?)
}

/// A size the call records for the drawable; width and height queries are
/// separate calls, collected in `qw`/`qh`.
fn recorded(call: &Call, qw: &mut Option<i64>, qh: &mut Option<i64>) -> Option<(u32, u32)> {
    match &*call.name {
        "glViewport" if call.flags.is_fake() => viewport(call),
        "eglCreatePbufferSurface" => {
            let attribs: Vec<i64> = call.arg(2)?.as_array()?.iter().filter_map(Value::as_i64).collect();
            let (mut w, mut h) = (None, None);
            for pair in attribs.chunks_exact(2) {
                match pair[0] {
                    EGL_WIDTH => w = Some(pair[1]),
                    EGL_HEIGHT => h = Some(pair[1]),
                    _ => {}
                }
            }
            positive(w?, h?)
        }
        "eglQuerySurface" | "glXQueryDrawable" => {
            let attr = call.arg(2)?.as_i64()?;
            let v = call.arg(3)?;
            let v = v.as_array().and_then(|a| a.first()).unwrap_or(v).as_i64()?;
            match attr {
                EGL_WIDTH | GLX_WIDTH => *qw = Some(v),
                EGL_HEIGHT | GLX_HEIGHT => *qh = Some(v),
                _ => {}
            }
            positive((*qw)?, (*qh)?)
        }
        _ => None,
    }
}
