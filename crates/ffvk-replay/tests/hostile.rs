//! Robustness regressions through the real binary, on traces written by the
//! test itself (no C compiler or apitrace needed): legal GL that used to stop
//! the replay (items 7 and 9), snapshots that used to change the program's
//! GL error state (item 8), `FFVK_VALIDATION` and live validation messages
//! (item 5).

mod synth;

use std::path::PathBuf;
use std::process::{Command, Output};

use synth::{int, Trace, V};

const REPLAY: &str = env!("CARGO_BIN_EXE_ffvk-replay");

// GL tokens used below.
const TEXTURE_2D: i64 = 0x0DE1;
const RGBA: i64 = 0x1908;
const RED: i64 = 0x1903;
const UNSIGNED_BYTE: i64 = 0x1401;
const UNSIGNED_BYTE_3_3_2: i64 = 0x8032;
const FLOAT: i64 = 0x1406;
const TRIANGLES: i64 = 0x0004;
const FRAMEBUFFER: i64 = 0x8D40;
const COLOR_BUFFER_BIT: i64 = 0x4000;
const NO_ERROR: u32 = 0;
const INVALID_ENUM: u32 = 0x500;
const INVALID_VALUE: u32 = 0x501;
const INVALID_OPERATION: u32 = 0x502;

fn work_dir(name: &str) -> PathBuf {
    let dir =
        PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("ffvk-replay-hostile-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("work dir");
    dir
}

fn replay(args: &[&str], env: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(REPLAY);
    cmd.args(args).env_remove("FFVK_VALIDATION").env_remove("FFVK_VALIDATION_ECHO");
    for (k, v) in env {
        cmd.env(k, v);
    }
    cmd.output().expect("run ffvk-replay")
}

fn report(path: &std::path::Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(path).expect("report written")).expect("report JSON")
}

/// Items 7, 8, 9: every call below is legal GL (some with GL errors, as
/// llvmpipe records them); with `--strict --validation` the replay must end
/// cleanly with every glGetError equal to the traced one, snapshots inside
/// glBegin/glEnd and on an incomplete FBO skipped with a note.
#[test]
fn legal_gl_replays_with_gls_errors() {
    let dir = work_dir("legal");
    let mut t = Trace::default();
    t.call("glClearColor", &[V::Float(0.2), V::Float(0.4), V::Float(0.6), V::Float(1.0)], None);
    t.call("glClear", &[int(COLOR_BUFFER_BIT)], None);
    // Item 7: a read far larger than the framebuffer; NULL pixels with a negative size.
    t.call("glReadPixels", &[int(0), int(0), int(100_000), int(100_000), int(RGBA), int(UNSIGNED_BYTE), V::Null], None);
    t.get_error(NO_ERROR);
    let sub = [int(TEXTURE_2D), int(0), int(0), int(0), int(-4), int(-4), int(RGBA), int(UNSIGNED_BYTE), V::Null];
    t.call("glTexSubImage2D", &sub, None);
    t.get_error(INVALID_VALUE);
    // Item 9.
    t.call("glDeleteTextures", &[int(-1), V::Null], None);
    t.get_error(INVALID_VALUE);
    let float_indices = V::Blob([0f32, 1.0, 2.0].iter().flat_map(|f| f.to_ne_bytes()).collect());
    t.call("glDrawElements", &[int(TRIANGLES), int(3), int(FLOAT), float_indices], None);
    t.get_error(INVALID_ENUM);
    t.call("glDrawPixels", &[int(2), int(2), int(RED), int(UNSIGNED_BYTE_3_3_2), V::Null], None);
    t.get_error(INVALID_OPERATION);
    // Item 8: a snapshot between Begin and End, and one of an incomplete FBO.
    t.call("glBegin", &[int(TRIANGLES)], None);
    let in_begin = t.call("glVertex2f", &[V::Float(0.0), V::Float(0.0)], None);
    t.call("glEnd", &[], None);
    t.get_error(NO_ERROR);
    let incomplete = t.call("glBindFramebuffer", &[int(FRAMEBUFFER), int(1)], None);
    t.call("glViewport", &[int(0), int(0), int(8), int(8)], None);
    t.get_error(NO_ERROR);
    t.call("glBindFramebuffer", &[int(FRAMEBUFFER), int(0)], None);
    let last = t.get_error(NO_ERROR);
    let trace = dir.join("legal.trace");
    t.write(&trace);

    let rep = dir.join("report.json");
    let calls = format!("{in_begin},{},{last}", incomplete + 1);
    let prefix = dir.join("snap_");
    let out = replay(
        &[
            trace.to_str().unwrap(),
            "--size",
            "32x32",
            "--strict",
            "--validation",
            "-S",
            &calls,
            "-s",
            prefix.to_str().unwrap(),
            "--report",
            rep.to_str().unwrap(),
        ],
        &[],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let json = report(&rep);
    assert_eq!(json["error_mismatches"], serde_json::json!([]), "{stderr}");
    assert_eq!(json["error_checks"], 8, "{stderr}");
    assert_eq!(json["validation"], true);
    assert_eq!(json["validation_messages"], serde_json::json!([]));
    assert!(stderr.contains(&format!("call {in_begin}: no snapshot: inside glBegin/glEnd")), "{stderr}");
    assert!(stderr.contains("no snapshot: the bound framebuffer is incomplete"), "{stderr}");
    // The one snapshot GL can take is taken, of the cleared framebuffer.
    let img = image::open(dir.join(format!("snap_{last:010}.png"))).expect("snapshot").into_rgb8();
    assert_eq!(img.get_pixel(5, 5).0, [51, 102, 153]);
}

/// Item 5: the flag wins; without it, `FFVK_VALIDATION` decides (the README's
/// rule), and the report says which.
#[test]
fn ffvk_validation_decides_without_a_flag() {
    let dir = work_dir("env");
    let mut t = Trace::default();
    t.call("glClear", &[int(COLOR_BUFFER_BIT)], None);
    t.get_error(NO_ERROR);
    let trace = dir.join("clear.trace");
    t.write(&trace);
    let rep = dir.join("report.json");
    let (trace, rep_s) = (trace.to_str().unwrap(), rep.to_str().unwrap());
    for (args, env, want) in [
        (vec![trace, "--report", rep_s], "1", true),
        (vec![trace, "--report", rep_s], "0", false),
        (vec![trace, "--report", rep_s, "--validation"], "0", true),
        (vec![trace, "--report", rep_s, "--no-validation"], "1", false),
    ] {
        let out = replay(&args, &[("FFVK_VALIDATION", env)]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "FFVK_VALIDATION={env} {args:?}: {stderr}");
        assert_eq!(report(&rep)["validation"], want, "FFVK_VALIDATION={env} {args:?}: {stderr}");
        assert_eq!(stderr.contains("running under the Vulkan validation layer"), want, "{stderr}");
    }
}

/// Item 5: a validation message is printed when it happens, not only in the
/// summary at exit. The layer's best-practices checks (switched on for this
/// run only) report on instance and device creation, which come before the
/// snapshot's "Wrote" line.
#[test]
fn validation_messages_are_printed_as_they_happen() {
    let dir = work_dir("live");
    let mut t = Trace::default();
    // The first GL call creates the context; snapshots need one current.
    t.call("glClearColor", &[V::Float(0.0), V::Float(0.0), V::Float(0.0), V::Float(1.0)], None);
    let clear = t.call("glClear", &[int(COLOR_BUFFER_BIT)], None);
    let trace = dir.join("clear.trace");
    t.write(&trace);
    let settings = dir.join("vk_layer_settings.txt");
    std::fs::write(
        &settings,
        "khronos_validation.enables = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT,\
         VK_VALIDATION_FEATURE_ENABLE_BEST_PRACTICES_EXT\n\
         khronos_validation.enable_message_limit = false\n\
         khronos_validation.report_flags = error,warn,perf\n",
    )
    .unwrap();
    let prefix = dir.join("snap_");
    let out = replay(
        &[trace.to_str().unwrap(), "--size", "16x16", "-S", &clear.to_string(), "-s", prefix.to_str().unwrap()],
        &[("FFVK_VALIDATION", "1"), ("VK_LAYER_SETTINGS_PATH", settings.to_str().unwrap())],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "the messages fail the run: {stderr}");
    let live = stderr.find("vulkan validation ").unwrap_or_else(|| panic!("no live message: {stderr}"));
    let wrote = stderr.find("Wrote ").unwrap_or_else(|| panic!("no snapshot: {stderr}"));
    let summary = stderr.find("\nvalidation: ").unwrap_or_else(|| panic!("no summary: {stderr}"));
    assert!(live < wrote && wrote < summary, "printed as it happened, before the replay went on: {stderr}");
}

/// Item 3: small traces that used to take gigabytes: calls that never
/// leave are replayed as they come (incomplete, with a note) instead of
/// piling up, and an argument index past the signature stops the replay
/// with an error naming the call and offset.
#[test]
fn crafted_traces_stay_small_and_fail_cleanly() {
    let dir = work_dir("crafted");
    let mut t = Trace::default();
    t.call("glClear", &[int(COLOR_BUFFER_BIT)], None);
    for _ in 0..20_000 {
        t.enter("glVertex2f", &[(0, V::Float(1.0)), (1, V::Float(2.0))]);
    }
    let trace = dir.join("open.trace");
    t.write(&trace);
    let out = replay(&[trace.to_str().unwrap(), "--size", "16x16", "--no-validation"], &[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(stderr.contains("has no leave event") && stderr.contains("20000 calls in all"), "{stderr}");

    let mut t = Trace::default();
    t.call("glClear", &[int(COLOR_BUFFER_BIT)], None);
    t.enter("glVertex2f", &[(0, V::Float(1.0)), (1, V::Float(1.0))]);
    let bad = t.enter("glColor3f", &[(0, V::Float(1.0)), (65535, V::Float(1.0))]);
    let trace = dir.join("index.trace");
    t.write(&trace);
    let out = replay(&[trace.to_str().unwrap(), "--size", "16x16", "--no-validation"], &[]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains(&format!("call {bad}, stream offset")) && stderr.contains("argument index 65535 out of range"),
        "{stderr}"
    );
}
