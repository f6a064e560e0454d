//! End-to-end: compile the C programs in `tests/c`, trace them with
//! apitrace, replay each trace with `eglretrace -S frame` (Mesa llvmpipe,
//! under Xvfb) and with `ffvk-replay` (under the validation layer, which is
//! mandatory), and compare the snapshots. Corrupt copies of a real trace
//! must fail cleanly with exit status 2.
//!
//! When `cc`, `apitrace`, `eglretrace` or `Xvfb` are missing, or building
//! the traces fails, the tests FAIL when the environment has `CI` set (CI
//! installs them) and are skipped with a loud note on stderr otherwise.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::OnceLock;
use std::time::{Duration, Instant};

/// The programs traced; the first three are compared with eglretrace.
const PROGRAMS: [&str; 5] = ["cubemap", "textures", "arrays_lists", "unsupported", "queries"];
const COMPARED: usize = 3;
const REPLAY: &str = env!("CARGO_BIN_EXE_ffvk-replay");

fn note(msg: &str) {
    // Past the harness's capture, so skips show in CI logs.
    let _ = writeln!(std::io::stderr(), "note: {msg}");
}

/// Whether this is a CI run, where every tool must be present.
fn under_ci() -> bool {
    std::env::var_os("CI").is_some_and(|v| !v.is_empty() && v != "0" && v != "false")
}

/// A missing prerequisite: a failure under CI, a loud skip elsewhere.
fn skip(what: &str, why: &str) {
    assert!(!under_ci(), "CI is set, so {what} must run: {why}");
    note(&format!("SKIPPING {what} (not under CI): {why}"));
}

fn have(tool: &str) -> bool {
    Command::new("sh").args(["-c", &format!("command -v {tool}")]).output().is_ok_and(|o| o.status.success())
}

fn run(cmd: &mut Command) -> Result<Output, String> {
    let out = cmd.output().map_err(|e| format!("cannot run {cmd:?}: {e}"))?;
    if !out.status.success() {
        return Err(format!("{cmd:?} failed ({}): {}", out.status, String::from_utf8_lossy(&out.stderr)));
    }
    Ok(out)
}

/// Runs `cmd`, killing it after `limit` (a hang is a failure, not a stuck test).
fn run_with_timeout(cmd: &mut Command, limit: Duration) -> (Option<i32>, String) {
    let mut child = cmd.stdout(Stdio::null()).stderr(Stdio::piped()).spawn().expect("spawn ffvk-replay");
    let start = Instant::now();
    loop {
        if let Ok(Some(_)) = child.try_wait() {
            break;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{cmd:?} hung for more than {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().expect("collect output");
    (out.status.code(), String::from_utf8_lossy(&out.stderr).into_owned())
}

/// The work directory and each program's trace.
type Traces = (PathBuf, Vec<(String, PathBuf)>);

/// The traces, built once per test binary; `None` after [`skip`].
fn traces() -> Option<&'static Traces> {
    static TRACES: OnceLock<Result<Traces, String>> = OnceLock::new();
    let built = TRACES.get_or_init(|| {
        for tool in ["cc", "apitrace"] {
            if !have(tool) {
                return Err(format!("`{tool}` not found"));
            }
        }
        make_traces()
    });
    match built {
        Ok(t) => Some(t),
        Err(why) => {
            skip("the ffvk-replay end-to-end tests", why);
            None
        }
    }
}

fn make_traces() -> Result<Traces, String> {
    let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    remove_stale_dirs(&tmp);
    let dir = tmp.join(format!("ffvk-replay-{}", std::process::id()));
    let runtime = dir.join("xdg-runtime");
    std::fs::create_dir_all(&runtime).map_err(|e| e.to_string())?;
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/c");
    let mut out = Vec::new();
    for p in PROGRAMS {
        let exe = dir.join(p);
        run(Command::new("cc")
            .arg("-O1")
            .arg("-o")
            .arg(&exe)
            .arg(src.join(format!("{p}.c")))
            .args(["-lEGL", "-lGL", "-lm"]))?;
        let trace = dir.join(format!("{p}.trace"));
        let _ = std::fs::remove_file(&trace);
        run(Command::new("apitrace")
            .args(["trace", "--api", "egl", "-o"])
            .arg(&trace)
            .arg(&exe)
            .current_dir(&dir)
            .env("XDG_RUNTIME_DIR", &runtime))?;
        out.push((p.to_string(), trace));
    }
    Ok((dir, out))
}

/// Removes work directories of earlier runs (older than an hour, so a
/// concurrent run's directory is left alone).
fn remove_stale_dirs(tmp: &Path) {
    let Ok(entries) = std::fs::read_dir(tmp) else { return };
    for entry in entries.flatten() {
        let stale = entry.file_name().to_string_lossy().starts_with("ffvk-replay-")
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

/// An Xvfb server for eglretrace, once the tools it needs are known to be there.
fn start_xvfb() -> Result<ffvk_xvfb::Xvfb, String> {
    for tool in ["Xvfb", "eglretrace"] {
        if !have(tool) {
            return Err(format!("`{tool}` not found"));
        }
    }
    ffvk_xvfb::Xvfb::start(256, 256).map_err(|e| e.to_string())
}

/// PNG snapshots written with `prefix`, by call number.
fn snapshots(dir: &Path, stem: &str) -> Vec<(u32, PathBuf)> {
    let mut v: Vec<(u32, PathBuf)> = std::fs::read_dir(dir)
        .expect("read dir")
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            let no = name.strip_prefix(stem)?.strip_suffix(".png")?;
            (no.len() == 10).then(|| (no.parse().ok(), e.path())).and_then(|(n, p)| Some((n?, p)))
        })
        .collect();
    v.sort();
    v
}

/// Compares two snapshots at the project bar; on failure writes `diff`
/// (|a-b| × 4) and says why. Both replayers write RGB PNGs (glretrace's
/// snapshot format, which ffvk-replay follows), so there is no alpha to
/// compare: the files are checked to have none rather than it being dropped.
fn compare(a: &Path, b: &Path, diff: &Path) -> Result<(), String> {
    let (ia, ib) = (image::open(a).map_err(|e| e.to_string())?, image::open(b).map_err(|e| e.to_string())?);
    for (path, img) in [(a, &ia), (b, &ib)] {
        if img.color().has_alpha() {
            return Err(format!("{} has an alpha channel; compare it too", path.display()));
        }
    }
    let (ia, ib) = (ia.into_rgb8(), ib.into_rgb8());
    if ia.dimensions() != ib.dimensions() {
        return Err(format!("sizes differ: {:?} vs {:?}", ia.dimensions(), ib.dimensions()));
    }
    let (mut bad, mut sum) = (0usize, 0u64);
    let mut d = image::RgbImage::new(ia.width(), ia.height());
    for ((pa, pb), pd) in ia.pixels().zip(ib.pixels()).zip(d.pixels_mut()) {
        let mut worst = 0u8;
        for c in 0..3 {
            let delta = pa[c].abs_diff(pb[c]);
            worst = worst.max(delta);
            sum += u64::from(delta);
            pd[c] = delta.saturating_mul(4);
        }
        if worst > 8 {
            bad += 1;
        }
    }
    let n = (ia.width() * ia.height()) as f64;
    let (bad_frac, mean) = (bad as f64 / n, sum as f64 / (n * 3.0));
    if bad_frac > 0.005 || mean > 1.0 {
        let _ = d.save(diff);
        return Err(format!(
            "{} vs {}: {:.2}% pixels off by > 8, mean {mean:.3}; diff in {}",
            a.display(),
            b.display(),
            100.0 * bad_frac,
            diff.display()
        ));
    }
    Ok(())
}

#[test]
fn snapshots_match_eglretrace_on_llvmpipe() {
    let Some((dir, traces)) = traces() else { return };
    let x = match start_xvfb() {
        Ok(x) => x,
        Err(why) => return skip("the eglretrace comparison", &why),
    };
    let mut failures = Vec::new();
    for (name, trace) in &traces[..COMPARED] {
        let out = dir.join(format!("snap-{name}"));
        let _ = std::fs::remove_dir_all(&out);
        std::fs::create_dir_all(&out).unwrap();
        run(Command::new("eglretrace")
            .args(["-S", "frame", "-s"])
            .arg(out.join("ref_"))
            .arg(trace)
            .env("DISPLAY", x.display())
            .env("XDG_RUNTIME_DIR", dir.join("xdg-runtime")))
        .expect("eglretrace");
        let report = out.join("report.json");
        // Always validated: a missing layer is a failure (exit 1), never a
        // reason to replay without it.
        let res = Command::new(REPLAY)
            .arg(trace)
            .args(["-S", "frame", "--strict", "--validation", "-s"])
            .arg(out.join("ffvk_"))
            .arg("--report")
            .arg(&report)
            .output()
            .expect("run ffvk-replay");
        let stderr = String::from_utf8_lossy(&res.stderr);
        assert!(res.status.success(), "ffvk-replay {name} failed ({}): {stderr}", res.status);
        let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&report).unwrap()).unwrap();
        assert_eq!(json["unsupported"], serde_json::json!([]), "{name}: {stderr}");
        assert_eq!(json["error_mismatches"], serde_json::json!([]), "{name}");
        assert_eq!(json["validation_messages"], serde_json::json!([]), "{name}");
        assert_eq!(json["validation"], true, "{name}");
        assert!(json["error_checks"].as_u64().unwrap() >= 1, "{name}: the programs check glGetError");
        let (theirs, mine) = (snapshots(&out, "ref_"), snapshots(&out, "ffvk_"));
        let nos = |v: &[(u32, PathBuf)]| v.iter().map(|(n, _)| *n).collect::<Vec<_>>();
        assert!(!theirs.is_empty(), "{name}: eglretrace wrote no snapshots");
        assert_eq!(nos(&theirs), nos(&mine), "{name}: snapshot call numbers differ");
        for ((no, a), (_, b)) in theirs.iter().zip(&mine) {
            if let Err(e) = compare(a, b, &out.join(format!("diff_{no:010}.png"))) {
                failures.push(format!("{name}: {e}"));
            }
        }
    }
    assert!(failures.is_empty(), "snapshot mismatches:\n{}", failures.join("\n"));
}

#[test]
fn unsupported_calls_are_reported_and_fail_strict() {
    let Some((dir, traces)) = traces() else { return };
    let trace = &traces.iter().find(|(n, _)| n == "unsupported").unwrap().1;
    let report = dir.join("unsupported.json");
    let lenient = Command::new(REPLAY).arg(trace).arg("--report").arg(&report).output().unwrap();
    let stderr = String::from_utf8_lossy(&lenient.stderr);
    assert_eq!(lenient.status.code(), Some(0), "{stderr}");
    // Listed once each, with counts, on stderr and in the report.
    assert!(stderr.contains("2  glUseProgram") && stderr.contains("1  glCreateShader"), "{stderr}");
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&report).unwrap()).unwrap();
    assert_eq!(
        json["unsupported"],
        serde_json::json!([{"call": "glCreateShader", "count": 1}, {"call": "glUseProgram", "count": 2}])
    );
    let strict = Command::new(REPLAY).arg(trace).arg("--strict").output().unwrap();
    assert_eq!(strict.status.code(), Some(3), "{}", String::from_utf8_lossy(&strict.stderr));
}

/// State queries traced from llvmpipe are executed on ffvk and answer the same
/// (`--strict` fails on any query mismatch).
#[test]
fn queries_answer_as_llvmpipe() {
    let Some((dir, traces)) = traces() else { return };
    let trace = &traces.iter().find(|(n, _)| n == "queries").unwrap().1;
    let report = dir.join("queries.json");
    let out = Command::new(REPLAY).arg(trace).arg("--strict").arg("--report").arg(&report).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&report).unwrap()).unwrap();
    assert_eq!(json["query_mismatches"], serde_json::json!([]), "{stderr}");
    assert_eq!(json["error_mismatches"], serde_json::json!([]), "{stderr}");
    assert!(json["query_checks"].as_u64().unwrap() >= 500, "{stderr}");
}

#[test]
fn benchmark_and_loop_count_frames() {
    let Some((_, traces)) = traces() else { return };
    let trace = &traces.iter().find(|(n, _)| n == "arrays_lists").unwrap().1;
    let out = run(Command::new(REPLAY).arg(trace).args(["-b", "--loop", "2"])).expect("ffvk-replay -b");
    let stdout = String::from_utf8_lossy(&out.stdout);
    // 2 frames, replayed 3 times.
    assert!(stdout.starts_with("Rendered 6 frames in "), "{stdout}");
    assert!(stdout.contains(" fps"), "{stdout}");
    // Explicit call numbers: a snapshot after each call of the range that has
    // a context current (calls 0-6 come before eglMakeCurrent).
    let dir = trace.parent().unwrap().join("callset");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    run(Command::new(REPLAY).arg(trace).args(["-S", "0-40/10,1000000"]).arg("-s").arg(dir.join("s_")))
        .expect("ffvk-replay -S");
    let nos: Vec<u32> = snapshots(&dir, "s_").into_iter().map(|(n, _)| n).collect();
    assert_eq!(nos, [10, 20, 30, 40]);
}

#[test]
fn corrupt_traces_fail_cleanly() {
    let Some((dir, traces)) = traces() else { return };
    let trace = &traces.iter().find(|(n, _)| n == "arrays_lists").unwrap().1;
    let bytes = std::fs::read(trace).unwrap();
    let limit = Duration::from_secs(30);
    let replay = |data: &[u8], tag: &str| {
        let path = dir.join(format!("corrupt-{tag}.trace"));
        std::fs::write(&path, data).unwrap();
        let (code, stderr) = run_with_timeout(Command::new(REPLAY).arg(&path).arg("-b"), limit);
        assert!(!stderr.contains("panicked"), "{tag}: {stderr}");
        (code, stderr)
    };
    // Truncation anywhere inside the data is an error naming where it happened.
    let len = bytes.len();
    for cut in [7, len / 5 + 3, len / 2 + 1, len * 4 / 5 + 5, len - 2] {
        let (code, stderr) = replay(&bytes[..cut], &format!("cut{cut}"));
        assert_eq!(code, Some(2), "truncated at {cut}/{len}: {stderr}");
        assert!(stderr.contains("error:") && (stderr.contains("call ") || stderr.contains("offset")), "{stderr}");
    }
    // The same trace in 4 KiB chunks (as a long trace is): truncation past
    // the first chunk replays what is complete, then names where it stopped.
    let chunked = rechunk(&bytes, 4096);
    let clen = chunked.len();
    for cut in [clen / 2 + 1, clen * 3 / 4 + 5, clen - 3] {
        let (code, stderr) = replay(&chunked[..cut], &format!("chunked-cut{cut}"));
        assert_eq!(code, Some(2), "truncated at {cut}/{clen}: {stderr}");
        assert!(stderr.contains("call "), "the error names a call: {stderr}");
    }
    // A broken magic number.
    let mut bad = bytes.clone();
    bad[0] ^= 0xff;
    let (code, stderr) = replay(&bad, "magic");
    assert_eq!(code, Some(2), "{stderr}");
    // Flipped bytes in compressed data: either a decode error (exit 2) or
    // values that still decode; never a crash or a hang.
    for (i, at) in [len / 3, len / 2, 2 * len / 3, len - 40].into_iter().enumerate() {
        let mut bad = bytes.clone();
        for k in 0..4 {
            bad[(at + k * 13) % len] ^= 0x5a;
        }
        let (code, stderr) = replay(&bad, &format!("flip{i}"));
        assert!(matches!(code, Some(0) | Some(2) | Some(3)), "flip at {at}: {code:?} {stderr}");
        if code == Some(2) {
            assert!(stderr.contains("error:"), "{stderr}");
        }
    }
    // An unknown format version: a one-chunk Snappy container whose stream
    // is the varint 99 (a literal-only Snappy block: length, tag, byte).
    let mut v = b"at".to_vec();
    let block = [0x01u8, 0x00, 99];
    v.extend_from_slice(&(block.len() as u32).to_le_bytes());
    v.extend_from_slice(&block);
    let (code, stderr) = replay(&v, "version");
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("version 99"), "{stderr}");
}

/// Re-packs an apitrace Snappy container (`at`, then little-endian u32
/// length + raw Snappy block, repeated) into blocks of `chunk` stream bytes.
fn rechunk(file: &[u8], chunk: usize) -> Vec<u8> {
    assert_eq!(&file[..2], b"at");
    let (mut pos, mut stream) = (2, Vec::new());
    while pos + 4 <= file.len() {
        let len = u32::from_le_bytes(file[pos..pos + 4].try_into().unwrap()) as usize;
        pos += 4;
        stream.extend(snap::raw::Decoder::new().decompress_vec(&file[pos..pos + len]).expect("snappy block"));
        pos += len;
    }
    let mut out = b"at".to_vec();
    for piece in stream.chunks(chunk) {
        let c = snap::raw::Encoder::new().compress_vec(piece).expect("snappy compress");
        out.extend_from_slice(&(c.len() as u32).to_le_bytes());
        out.extend_from_slice(&c);
    }
    out
}
