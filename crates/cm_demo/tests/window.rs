//! Windowed mode under Xvfb: a scripted run exits cleanly, and its screenshot (the
//! framebuffer that was presented) equals the headless image of the same state. Both runs
//! pass `--validation`, so a missing layer fails them.
//!
//! Without Xvfb the test skips with a note, except under CI (`CI` set), where it fails.
#![cfg(feature = "window")]

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// Kills the Xvfb it started when dropped.
struct Xvfb(Child);

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

/// How long Xvfb may take to accept clients (it needs well under a second when idle).
const XVFB_READY: Duration = Duration::from_secs(20);

/// Starts Xvfb on a free display and waits until its socket exists; `Err` says why not.
fn start_xvfb() -> Result<(Xvfb, String), String> {
    // Display numbers unlikely to clash with other test runs; the next one when taken.
    let first = 90 + std::process::id() % 800;
    for n in first..first + 8 {
        if Path::new(&format!("/tmp/.X11-unix/X{n}")).exists() || Path::new(&format!("/tmp/.X{n}-lock")).exists() {
            continue;
        }
        let display = format!(":{n}");
        let child = Command::new("Xvfb")
            .args([display.as_str(), "-screen", "0", "640x480x24", "-nolisten", "tcp"])
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .map_err(|e| format!("cannot run Xvfb: {e}"))?;
        let mut xvfb = Xvfb(child);
        let socket = format!("/tmp/.X11-unix/X{n}");
        let start = Instant::now();
        while start.elapsed() < XVFB_READY {
            if let Ok(Some(status)) = xvfb.0.try_wait() {
                // Lost a race for this display: try the next one.
                eprintln!("Xvfb {display} exited ({status}), trying the next display");
                break;
            }
            if Path::new(&socket).exists() {
                println!("Xvfb {display} ready after {} ms", start.elapsed().as_millis());
                return Ok((xvfb, display));
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        if xvfb.0.try_wait().ok().flatten().is_none() {
            return Err(format!("Xvfb {display} did not create {socket} within {XVFB_READY:?}"));
        }
    }
    Err("no free X display for Xvfb".into())
}

#[test]
fn scripted_window_run_exits_cleanly_and_matches_headless() {
    let (_xvfb, display) = match start_xvfb() {
        Ok(x) => x,
        Err(e) if std::env::var_os("CI").is_some() => panic!("{e} (CI is set: Xvfb is required)"),
        Err(e) => {
            eprintln!("SKIPPED (not under CI): {e}");
            return;
        }
    };
    let dir = std::env::temp_dir().join(format!("cm_demo_window_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (win, head) = (dir.join("window.png"), dir.join("headless.png"));
    let common = ["--validation", "--size", "128x96", "--cube-size", "64", "--frames", "8", "--keys", "s space c m a"];
    let out = Command::new(env!("CARGO_BIN_EXE_cm_demo"))
        .args(common)
        .arg("--screenshot")
        .arg(&win)
        .env("DISPLAY", &display)
        .env_remove("WAYLAND_DISPLAY")
        .current_dir(&dir)
        .output()
        .expect("run cm_demo");
    assert!(out.status.success(), "windowed run failed: {}", String::from_utf8_lossy(&out.stderr));
    let out = Command::new(env!("CARGO_BIN_EXE_cm_demo"))
        .args(common)
        .args(["--headless", "--screenshot"])
        .arg(&head)
        .current_dir(&dir)
        .output()
        .expect("run cm_demo");
    assert!(out.status.success(), "headless run failed: {}", String::from_utf8_lossy(&out.stderr));
    let a = image::open(&win).unwrap().to_rgba8();
    let b = image::open(&head).unwrap().to_rgba8();
    assert_eq!(a.dimensions(), b.dimensions());
    assert!(a == b, "the presented framebuffer differs from the headless frame");
    std::fs::remove_dir_all(dir).ok();
}
