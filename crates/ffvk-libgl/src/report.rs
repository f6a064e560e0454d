//! `FFVK_REPORT=path.json`: the coverage report, in the replayer's JSON format
//! (crates/ffvk-replay/src/report.rs), written each time a context is destroyed.
//!
//! `replayed` counts GL calls that ran on a current context; `unsupported` lists the
//! stubbed and refused calls with counts; `validation_messages` the validation layer's
//! warnings and errors. A library has no trace, so `error_checks`, `error_mismatches` and
//! `snapshots` stay empty.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use serde_json::json;

static CALLS: AtomicU64 = AtomicU64::new(0);
static FRAMES: AtomicU64 = AtomicU64::new(0);

#[derive(Default)]
struct Data {
    unsupported: BTreeMap<String, u64>,
    validation: Vec<String>,
    size: (u32, u32),
}

static DATA: Mutex<Option<Data>> = Mutex::new(None);

fn with<R>(f: impl FnOnce(&mut Data) -> R) -> R {
    let mut d = DATA.lock().unwrap_or_else(|e| e.into_inner());
    f(d.get_or_insert_with(Data::default))
}

/// A GL call ran on a context.
pub fn call() {
    CALLS.fetch_add(1, Ordering::Relaxed);
}

/// A frame was presented (eglSwapBuffers, glXSwapBuffers).
pub fn frame() {
    FRAMES.fetch_add(1, Ordering::Relaxed);
}

/// An unsupported call, by label.
pub fn unsupported(label: &str) {
    with(|d| *d.unsupported.entry(label.to_string()).or_insert(0) += 1);
}

/// A context of this default framebuffer size was made.
pub fn size(w: u32, h: u32) {
    with(|d| d.size = (w, h));
}

/// Validation problems of a destroyed context; then writes the report.
pub fn context_destroyed(problems: Vec<String>) {
    with(|d| d.validation.extend(problems));
    write();
}

/// The JSON form.
pub fn to_json() -> serde_json::Value {
    let (calls, frames) = (CALLS.load(Ordering::Relaxed), FRAMES.load(Ordering::Relaxed));
    with(|d| {
        let missing: u64 = d.unsupported.values().sum();
        let share = if calls + missing == 0 { 1.0 } else { calls as f64 / (calls + missing) as f64 };
        json!({
            "size": [d.size.0, d.size.1],
            "calls": calls + missing,
            "replayed": calls,
            "harmless": 0,
            "frames": frames,
            "supported_share": share,
            "unsupported": d.unsupported.iter().map(|(k, v)| json!({"call": k, "count": v})).collect::<Vec<_>>(),
            "error_checks": 0,
            "error_mismatches": [],
            "snapshots": [],
            "validation_messages": d.validation,
        })
    })
}

fn write() {
    let Some(path) = std::env::var_os("FFVK_REPORT") else { return };
    let text = serde_json::to_string_pretty(&to_json()).unwrap_or_default();
    if let Err(e) = std::fs::write(&path, text) {
        eprintln!("ffvk-libgl: cannot write FFVK_REPORT {}: {e}", path.to_string_lossy());
    }
}
