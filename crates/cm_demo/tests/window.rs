//! Windowed mode under Xvfb: a scripted run exits cleanly, and its screenshot (the
//! framebuffer that was presented) equals the headless image of the same state. Both runs
//! pass `--validation`, so a missing layer fails them.
//!
//! Without Xvfb the test skips with a note, except under CI (`CI` set), where it fails.
#![cfg(feature = "window")]

use std::process::Command;

#[test]
fn scripted_window_run_exits_cleanly_and_matches_headless() {
    let xvfb = match ffvk_xvfb::Xvfb::start(640, 480) {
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
        .env("DISPLAY", xvfb.display())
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
