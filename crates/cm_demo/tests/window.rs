//! Windowed mode under Xvfb (skipped when Xvfb is not installed): a scripted run exits
//! cleanly, and its screenshot (the framebuffer that was presented) equals the headless
//! image of the same state.
#![cfg(feature = "window")]

use std::process::{Child, Command, Stdio};
use std::time::Duration;

/// Kills the Xvfb it started when dropped.
struct Xvfb(Child);

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn start_xvfb() -> Option<(Xvfb, String)> {
    // A display number unlikely to clash with other test runs.
    let display = format!(":{}", 90 + std::process::id() % 800);
    let child = Command::new("Xvfb")
        .args([display.as_str(), "-screen", "0", "640x480x24", "-nolisten", "tcp"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .ok()?;
    std::thread::sleep(Duration::from_millis(1500));
    Some((Xvfb(child), display))
}

#[test]
fn scripted_window_run_exits_cleanly_and_matches_headless() {
    let Some((_xvfb, display)) = start_xvfb() else {
        eprintln!("skipping: Xvfb not found");
        return;
    };
    let dir = std::env::temp_dir().join(format!("cm_demo_window_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let (win, head) = (dir.join("window.png"), dir.join("headless.png"));
    let common = ["--size", "128x96", "--cube-size", "64", "--frames", "8", "--keys", "s space c m a"];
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
