//! Query parity through the real binary: glGet*/glIs* calls are executed on
//! ffvk and compared with the answers the trace recorded; a differing answer
//! is reported once per (call, pname) and fails `--strict` (exit 3), while
//! driver values (limits) are skipped and the queries' GL errors reach the
//! trace's glGetError as GL records them.

mod synth;

use std::path::{Path, PathBuf};
use std::process::Output;

use synth::{int, Trace, V};

const REPLAY: &str = env!("CARGO_BIN_EXE_ffvk-replay");

const LIGHTING: i64 = 0x0B50;
const FOG: i64 = 0x0B60;
const VIEWPORT: i64 = 0x0BA2;
const CURRENT_COLOR: i64 = 0x0B00;
const COLOR_CLEAR_VALUE: i64 = 0x0C22;
const MAX_TEXTURE_SIZE: i64 = 0x0D33;
const LIGHT0: i64 = 0x4000;
const DIFFUSE: i64 = 0x1201;
const INVALID_ENUM: u32 = 0x500;

fn work_dir(name: &str) -> PathBuf {
    let dir =
        PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("ffvk-replay-queries-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("work dir");
    dir
}

fn replay(trace: &Path, report: &Path, strict: bool) -> Output {
    let mut cmd = std::process::Command::new(REPLAY);
    cmd.arg(trace).args(["--size", "32x32", "--no-validation", "--report"]).arg(report);
    if strict {
        cmd.arg("--strict");
    }
    cmd.env_remove("FFVK_VALIDATION").output().expect("run ffvk-replay")
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(path).expect("report written")).expect("report JSON")
}

fn floats(v: &[f32]) -> V {
    V::Array(v.iter().map(|&f| V::Float(f)).collect())
}

fn ints(v: &[i64]) -> V {
    V::Array(v.iter().map(|&i| int(i)).collect())
}

/// Answers that match what GL gives pass `--strict`; a limit (the driver's own)
/// is skipped whatever the trace says; a query GL rejects raises the error the
/// trace's glGetError recorded.
#[test]
fn matching_queries_pass_strict() {
    let dir = work_dir("match");
    let mut t = Trace::default();
    t.call("glEnable", &[int(LIGHTING)], None);
    t.call("glIsEnabled", &[int(LIGHTING)], Some(V::Bool(true)));
    t.call("glIsEnabled", &[int(FOG)], Some(V::Bool(false)));
    t.call("glGetIntegerv", &[int(VIEWPORT), ints(&[0, 0, 32, 32])], None);
    t.call("glGetFloatv", &[int(CURRENT_COLOR), floats(&[1.0, 1.0, 1.0, 1.0])], None);
    t.call("glGetLightfv", &[int(LIGHT0), int(DIFFUSE), floats(&[1.0, 1.0, 1.0, 1.0])], None);
    t.call("glGetIntegerv", &[int(MAX_TEXTURE_SIZE), ints(&[123_456])], None);
    t.call("glGetBooleanv", &[int(LIGHTING), V::Array(vec![V::Bool(true)])], None);
    t.get_error(0);
    // An unknown pname: INVALID_ENUM, output untouched (not recorded, or recorded as it was:
    // GL's glGetError says the query was rejected, so the value is not compared).
    t.call("glGetIntegerv", &[int(0xFFFF), V::Null], None);
    t.get_error(INVALID_ENUM);
    t.call("glGetIntegerv", &[int(0xFFFF), ints(&[7])], None);
    t.get_error(INVALID_ENUM);
    t.get_error(0);
    let trace = dir.join("match.trace");
    t.write(&trace);
    let rep = dir.join("match.json");
    let out = replay(&trace, &rep, true);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let j = json(&rep);
    assert_eq!(j["query_mismatches"], serde_json::json!([]), "{stderr}");
    assert_eq!(j["query_checks"], 9, "{stderr}");
    assert_eq!(j["error_mismatches"], serde_json::json!([]), "{stderr}");
    assert!(stderr.contains("query parity: 9 queries compared, 0 mismatch(es)"), "{stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A traced answer ffvk does not reproduce is reported with the call, pname
/// and both values, once per (call, pname) though counted each time; the
/// replay goes on (exit 0) unless `--strict` (exit 3). A rejected query's
/// GL error it raises reaches the trace's glGetError as GL would record it.
#[test]
fn mismatching_query_is_reported_and_fails_strict() {
    let dir = work_dir("mismatch");
    let mut t = Trace::default();
    t.call("glClearColor", &[V::Float(0.25), V::Float(0.5), V::Float(0.75), V::Float(1.0)], None);
    let first = t.call("glGetFloatv", &[int(COLOR_CLEAR_VALUE), floats(&[0.5, 0.5, 0.75, 1.0])], None);
    t.call("glGetFloatv", &[int(COLOR_CLEAR_VALUE), floats(&[0.5, 0.5, 0.75, 1.0])], None);
    t.call("glGetFloatv", &[int(COLOR_CLEAR_VALUE), floats(&[0.25, 0.5, 0.75, 1.0])], None);
    t.get_error(0);
    // ffvk rejects it (INVALID_ENUM) where the trace's glGetError says GL took it.
    let rejected = t.call("glGetIntegerv", &[int(0xFFFF), ints(&[7])], None);
    let check = t.get_error(0);
    let trace = dir.join("mismatch.trace");
    t.write(&trace);
    let rep = dir.join("mismatch.json");
    let out = replay(&trace, &rep, false);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let j = json(&rep);
    assert_eq!(
        j["query_mismatches"],
        serde_json::json!([{
            "call_no": first,
            "call": "glGetFloatv",
            "pname": "GL_COLOR_CLEAR_VALUE (0x0C22)",
            "trace": "[0.5, 0.5, 0.75, 1]",
            "ffvk": "[0.25, 0.5, 0.75, 1]",
        }, {
            "call_no": rejected,
            "call": "glGetIntegerv",
            "pname": "0xFFFF",
            "trace": "[7]",
            "ffvk": "[]",
        }]),
        "{stderr}"
    );
    assert_eq!(j["query_mismatch_count"], 3);
    assert_eq!(j["query_checks"], 4);
    // The rejection's error reaches the trace's glGetError (which says GL raised none).
    let error = serde_json::json!([{"call": check, "traced": "0x0000", "ffvk": "0x0500"}]);
    assert_eq!(j["error_mismatches"], error, "{stderr}");
    assert!(stderr.contains("query parity: 4 queries compared, 3 mismatch(es)"), "{stderr}");
    assert!(stderr.contains(&format!("query parity: call {first} glGetFloatv GL_COLOR_CLEAR_VALUE")), "{stderr}");
    let strict = replay(&trace, &rep, true);
    assert_eq!(strict.status.code(), Some(3), "{}", String::from_utf8_lossy(&strict.stderr));
    let _ = std::fs::remove_dir_all(&dir);
}
