//! Cross-check against the real thing: compile `tests/c/legacy_gl.c`, trace
//! it with `apitrace trace --api egl`, and compare the decoded calls with
//! `apitrace dump` of the same file.
//!
//! When `cc`, `apitrace`, the EGL/GL development files or a working
//! surfaceless EGL driver are missing, or building the traces fails, the
//! tests FAIL when the environment has `CI` set (CI installs them) and are
//! skipped with a loud note on stderr otherwise; on Debian: `apt-get install
//! apitrace libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri`.

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use common::{read_all, snappy, unsnappy, Rng};
use ffvk_trace::{Call, Compression, DumpOptions, Error, TraceReader, Value};

/// Traces of the test program, made once per test binary.
struct Traces {
    /// Normal run.
    normal: PathBuf,
    /// Run that crashes inside its last GL call.
    crash: PathBuf,
}

/// Whether this is a CI run, where every tool must be present.
fn under_ci() -> bool {
    std::env::var_os("CI").is_some_and(|v| !v.is_empty() && v != "0" && v != "false")
}

/// The traces; `None` (after a loud note) when the tools are unavailable
/// outside CI. Under CI that is a test failure.
fn traces() -> Option<&'static Traces> {
    static TRACES: OnceLock<Result<Traces, String>> = OnceLock::new();
    match TRACES.get_or_init(make_traces) {
        Ok(t) => Some(t),
        Err(why) => {
            assert!(!under_ci(), "CI is set, so the apitrace cross-checks must run: {why}");
            // Straight to stderr, past the test harness's capture, so the
            // skip shows up in logs.
            let _ = writeln!(std::io::stderr(), "note: SKIPPING apitrace cross-checks (not under CI): {why}");
            None
        }
    }
}

fn trace() -> Option<&'static Path> {
    traces().map(|t| t.normal.as_path())
}

fn run(cmd: &mut Command) -> Result<std::process::Output, String> {
    let out = cmd.output().map_err(|e| format!("cannot run {cmd:?}: {e}"))?;
    if !out.status.success() {
        return Err(format!("{cmd:?} failed ({}): {}", out.status, String::from_utf8_lossy(&out.stderr)));
    }
    Ok(out)
}

fn make_traces() -> Result<Traces, String> {
    let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    remove_stale_dirs(&tmp);
    let dir = tmp.join(format!("ffvk-trace-{}", std::process::id()));
    let runtime = dir.join("xdg-runtime");
    std::fs::create_dir_all(&runtime).map_err(|e| e.to_string())?;
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c/legacy_gl.c");
    let prog = dir.join("legacy_gl");
    run(Command::new("cc").arg("-O1").arg("-o").arg(&prog).arg(&src).args(["-pthread", "-lEGL", "-lGL"]))?;
    let apitrace = |out: &Path, args: &[&str]| {
        let mut cmd = Command::new("apitrace");
        cmd.args(["trace", "--api", "egl", "-o"])
            .arg(out)
            .arg(&prog)
            .args(args)
            .current_dir(&dir)
            .env("XDG_RUNTIME_DIR", &runtime)
            // Record stack backtraces for a few calls, to cover that part of the format.
            .env("APITRACE_BACKTRACE", "glClear glVertex3f");
        cmd
    };
    let normal = dir.join("legacy_gl.trace");
    run(&mut apitrace(&normal, &[]))?;
    // The crashing run fails (SIGSEGV) by design; apitrace's signal handler
    // still flushes the trace.
    let crash = dir.join("legacy_gl-crash.trace");
    let _ = apitrace(&crash, &["crash"]).output();
    if !crash.exists() {
        return Err("apitrace wrote no trace for the crashing run".into());
    }
    Ok(Traces { normal, crash })
}

/// Remove work directories of earlier runs (older than an hour, so a
/// concurrent run's directory is left alone).
fn remove_stale_dirs(tmp: &Path) {
    let Ok(entries) = std::fs::read_dir(tmp) else { return };
    for entry in entries.flatten() {
        let stale = entry.file_name().to_string_lossy().starts_with("ffvk-trace-")
            && entry
                .metadata()
                .and_then(|m| m.modified())
                .ok()
                .and_then(|t| t.elapsed().ok())
                .is_some_and(|age| age.as_secs() > 3600);
        if stale {
            let _ = std::fs::remove_dir_all(entry.path());
        }
    }
}

fn apitrace_dump(trace: &Path, extra: &[&str]) -> String {
    let out = run(Command::new("apitrace").args(["dump", "--verbose", "--color=never"]).args(extra).arg(trace))
        .expect("apitrace dump");
    String::from_utf8(out.stdout).expect("utf-8 dump")
}

fn our_dump(trace: &Path, opts: &DumpOptions) -> String {
    let reader = TraceReader::open(trace).expect("open");
    let mut s = String::new();
    for (n, v) in reader.properties() {
        s += &format!("// {n} = \"{v}\"\n");
    }
    for call in reader {
        s += &call.expect("call").dump(opts);
        s.push('\n');
    }
    s
}

fn calls(trace: &Path) -> Vec<Call> {
    TraceReader::open(trace).expect("open").collect::<Result<_, _>>().expect("decode")
}

/// apitrace prints an extra blank line after frame-ending calls; we don't
/// know which those are, so blank lines are ignored.
fn lines(s: &str) -> Vec<&str> {
    s.lines().filter(|l| !l.is_empty()).collect()
}

#[test]
fn dump_text_matches_apitrace() {
    let Some(trace) = trace() else { return };
    let theirs = apitrace_dump(trace, &[]);
    let ours = our_dump(trace, &DumpOptions::default());
    assert_eq!(lines(&ours), lines(&theirs));
    // Also with thread ids, without call numbers and argument names.
    let theirs = apitrace_dump(trace, &["--thread-ids", "--call-nos=no", "--arg-names=no"]);
    let opts = DumpOptions { call_nos: false, thread_ids: true, arg_names: false };
    assert_eq!(lines(&our_dump(trace, &opts)), lines(&theirs));
}

#[test]
fn header_and_typed_values() {
    let Some(trace) = trace() else { return };
    let reader = TraceReader::open(trace).unwrap();
    assert_eq!(reader.version(), 6, "apitrace 11 writes version 6");
    assert_eq!(reader.semantic_version(), 6);
    assert_eq!(reader.compression(), Compression::Snappy);
    assert!(reader.property("process.name").unwrap().ends_with("legacy_gl"));

    let calls = calls(trace);
    for (i, c) in calls.iter().enumerate() {
        assert_eq!(c.no as usize, i, "calls do not overlap: leave order is call order");
        assert!(!c.flags.is_incomplete(), "{c}");
        assert_eq!(c.flags.is_fake(), &*c.name == "memcpy", "{c}");
        assert_eq!(c.thread, u32::from(&*c.name == "eglGetCurrentContext"), "{c}");
        let want_backtrace = matches!(&*c.name, "glClear" | "glVertex3f");
        assert_eq!(c.backtrace.is_some(), want_backtrace, "{c}");
    }
    let find = |name: &str| -> Vec<&Call> { calls.iter().filter(|c| &*c.name == name).collect() };
    let one = |name: &str| -> &Call {
        let v = find(name);
        assert_eq!(v.len(), 1, "{name}");
        v[0]
    };

    assert_eq!(&*calls[0].name, "eglGetProcAddress");
    assert_eq!(calls[0].arg_named("procname").and_then(Value::as_str), Some("eglGetPlatformDisplayEXT"));
    let c = one("eglGetPlatformDisplayEXT");
    assert_eq!(c.arg_named("platform").and_then(Value::as_u64), Some(0x31dd));
    assert!(c.ret.as_ref().and_then(Value::as_pointer).is_some_and(|p| p != 0));
    let c = one("eglBindAPI");
    assert_eq!(c.arg_named("api").and_then(Value::as_enum_name), Some("EGL_OPENGL_API"));
    assert_eq!(c.arg_named("api").and_then(Value::as_u64), Some(0x30a2));
    assert_eq!(c.ret.as_ref().and_then(Value::as_enum_name), Some("EGL_TRUE"));
    let c = find("eglMakeCurrent")[0];
    assert!(c.arg_named("draw").is_some_and(Value::is_null));
    assert!(c.arg_named("ctx").and_then(Value::as_pointer).is_some_and(|p| p != 0));

    let c = one("glClearColor");
    let rgba: Vec<f64> = c.args.iter().filter_map(|a| a.value.as_ref()?.as_f64()).collect();
    assert_eq!(rgba, [0.25, 0.5, 0.75, 1.0]);
    assert!(matches!(c.arg(0), Some(Value::Float(_))));
    let c = one("glClear");
    assert_eq!(c.arg_named("mask").and_then(Value::as_u64), Some(0x4100));
    let c = one("glOrtho");
    assert!(matches!(c.arg_named("zNear"), Some(Value::Double(v)) if *v == -1.0));
    let c = one("glVertex2i");
    assert_eq!(c.arg_named("y").and_then(Value::as_i64), Some(1));
    let c = one("glGenTextures");
    let tex: Vec<u64> =
        c.arg_named("textures").and_then(Value::as_array).unwrap().iter().filter_map(Value::as_u64).collect();
    assert_eq!(tex, [1, 2]);
    let c = one("glGetString");
    assert!(c.ret.as_ref().and_then(Value::as_str).is_some());
    let c = one("glGetError");
    assert_eq!(c.ret.as_ref().and_then(Value::as_enum_name), Some("GL_NO_ERROR"));

    let c = one("glClear");
    let frames = c.backtrace.as_ref().unwrap();
    assert!(frames.iter().any(|f| f.module.as_deref().is_some_and(|m| m.ends_with("legacy_gl"))), "{c}");

    // The mapped buffer's contents come back as a fake memcpy.
    let c = one("memcpy");
    assert_eq!(c.arg_named("src").and_then(Value::as_blob), Some(&[0x5a; 32][..]));
    assert_eq!(c.arg_named("n").and_then(Value::as_u64), Some(32));
    let c = one("glShaderSource");
    let strings = c.arg_named("string").and_then(Value::as_array).unwrap();
    assert_eq!(strings[0].as_str(), Some("void main() {\n\tgl_Position = vec4(0.0);\n}\n"));

    // glTexImage2D: NULL pixels for the render target, then the 4x4 checkerboard.
    let tex = find("glTexImage2D");
    assert_eq!(tex.len(), 2);
    assert!(tex[0].arg_named("pixels").is_some_and(Value::is_null));
    assert_eq!(tex[0].arg_named("internalformat").and_then(Value::as_enum_name), Some("GL_RGBA8"));
    let blob = tex[1].arg_named("pixels").and_then(Value::as_blob).expect("pixel blob");
    let mut expected = Vec::new();
    for i in 0..16u32 {
        let c = if (i / 4 + i % 4) & 1 == 1 { 255 } else { 0 };
        expected.extend_from_slice(&[c, (i * 16) as u8, 255 - c, 255]);
    }
    assert_eq!(blob, &expected[..]);
}

#[test]
fn crashed_program_ends_with_an_incomplete_call() {
    let Some(traces) = traces() else { return };
    let calls = calls(&traces.crash);
    let last = calls.last().unwrap();
    assert_eq!(&*last.name, "glReadPixels");
    assert!(last.flags.is_incomplete());
    assert_eq!(last.arg_named("width").and_then(Value::as_i64), Some(16));
    assert!(last.arg_named("pixels").is_none(), "output argument never written");
    assert!(calls[..calls.len() - 1].iter().all(|c| !c.flags.is_incomplete()));
    assert_eq!(lines(&our_dump(&traces.crash, &DumpOptions::default())), lines(&apitrace_dump(&traces.crash, &[])));
}

#[test]
fn gzip_repack_reads_the_same() {
    let Some(trace) = trace() else { return };
    let gz = trace.with_extension("gz.trace");
    run(Command::new("apitrace").args(["repack", "--zlib"]).arg(trace).arg(&gz)).expect("repack");
    let reader = TraceReader::open(&gz).unwrap();
    assert_eq!(reader.compression(), Compression::Gzip);
    assert_eq!(calls(&gz), calls(trace));
}

#[test]
fn damaged_real_trace_fails_cleanly() {
    let Some(trace) = trace() else { return };
    let file = std::fs::read(trace).unwrap();
    let reference = calls(trace);
    let consistent = |got: &[Call]| {
        for c in got.iter().filter(|c| !c.flags.is_incomplete()) {
            assert_eq!(Some(c), reference.get(c.no as usize));
        }
    };
    // File prefixes (strided: every prefix of a ~50 KiB file is too slow for
    // the test budget; the synthetic tests cover every prefix of a small one).
    let mut n = 0;
    while n < file.len() {
        let (got, err) = read_all(file[..n].to_vec());
        assert!(err.is_some(), "prefix {n} of {}", file.len());
        consistent(&got);
        n += if n < 64 { 1 } else { 97 };
    }
    // Prefixes of the logical stream.
    let stream = unsnappy(&file);
    let mut rng = Rng(0xfeed_0000_1111_2222);
    for _ in 0..300 {
        let n = rng.below(stream.len());
        let (got, err) = read_all(snappy(&stream[..n], 1 << 20));
        consistent(&got);
        if let Some(e) = err {
            assert!(matches!(e, Error::Truncated { .. }), "prefix {n}: {e}");
        }
    }
    // Bit flips in the logical stream.
    for _ in 0..300 {
        let mut s = stream.clone();
        for _ in 0..1 + rng.below(4) {
            let i = rng.below(s.len());
            s[i] ^= 1 << rng.below(8);
        }
        let _ = read_all(snappy(&s, 1 << 20));
    }
}
