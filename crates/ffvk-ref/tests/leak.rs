//! RefGl create/drop leak check. Its own test binary: the RSS it measures is process-wide,
//! so no other test may create contexts in this process meanwhile.

mod common;

use ffvk_gl::{consts as c, Gl};
use ffvk_ref::RefGl;

fn new(w: u32, h: u32) -> RefGl {
    common::setup();
    RefGl::new(w, h).unwrap_or_else(|e| panic!("RefGl::new failed: {e}"))
}

/// Creating and dropping contexts must not leak. About 2–4 s (70 cycles of a 256×256
/// context), so it runs in CI. Measured: a clean run grows by under 100 KiB; leaking each
/// context (`mem::forget`) grows by about 200 MiB over the 60 cycles, far past the bound.
#[test]
fn create_drop_does_not_leak() {
    fn rss_kib() -> u64 {
        let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
        statm.split_whitespace().nth(1).and_then(|p| p.parse::<u64>().ok()).expect("statm resident field") * 4
    }
    let cycle = || {
        let mut gl = new(256, 256);
        gl.clear(c::COLOR_BUFFER_BIT);
        gl.vertex_pointer(2, 0, &[0.0; 8]);
        let _ = gl.snapshot_rgba();
    };
    for _ in 0..10 {
        cycle();
    }
    let before = rss_kib();
    for _ in 0..60 {
        cycle();
    }
    let grown = rss_kib().saturating_sub(before);
    println!("RefGl: RSS {before} KiB after warm-up, grew by {grown} KiB over 60 create/drop cycles");
    assert!(grown < 8 * 1024, "RSS grew by {grown} KiB over 60 create/drop cycles");
}
