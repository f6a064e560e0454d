//! Issue 8 item 4: soak. The slides' dynamic cube-map scene (six face captures plus the
//! mirror sphere, cube map 64, framebuffer 128×128) renders frame after frame with a
//! `glFinish` each, as an interactive program would; after warm-up neither the process'
//! resident memory nor the device allocator may grow.
//!
//! The default 300 frames keep the suite short. The long run:
//!
//! ```text
//! FFVK_SOAK_FRAMES=10000 cargo test --release -p ffvk-tests --test soak -- --nocapture
//! ```
//!
//! Validation follows `ffvk::Options::new` (on in debug builds, off in release unless
//! `FFVK_VALIDATION=1`), so the release run measures ffvk itself rather than the layer.

use std::time::Instant;

use ffvk::{gl, ContextExt, Gl};
use ffvk_tests::*;

const W: u32 = 128;
const H: u32 = 128;
const CM: i32 = 64;
/// Frames before the baseline sample: caches, rings and pools reach their steady size.
const WARM_UP: u32 = 50;
/// Largest tolerated RSS growth after warm-up.
const MAX_RSS_GROWTH: u64 = 2 << 20;

/// One frame of the slides' 7-pass dynamic cube map into the cube texture `tex`, which
/// lives across frames as in the slides' program (each glCopyTexImage2D re-specifies a
/// face); `spin` turns the environment so every frame's captures differ.
fn frame(g: &mut dyn Gl, tex: u32, spin: f32) {
    g.bind_texture(gl::TEXTURE_CUBE_MAP, tex);
    copy_passes(g, CM, spin);
    mirror_pass(g, W, H, spin);
}

/// Resident set size in bytes, from /proc/self/statm (pages; 4 KiB on the x86-64 and
/// aarch64 Linux this suite runs on).
fn rss() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = statm.split_whitespace().nth(1).and_then(|s| s.parse().ok()).expect("statm resident field");
    pages * 4096
}

#[derive(Clone, Copy, Debug)]
struct Sample {
    rss: u64,
    device_bytes: u64,
    device_blocks: usize,
    live_textures: usize,
}

fn sample(ctx: &ffvk::Context) -> Sample {
    let (device_bytes, device_blocks) = ctx.backend().device().memory_stats();
    Sample { rss: rss(), device_bytes, device_blocks, live_textures: ctx.backend().live_textures() }
}

fn mib(b: u64) -> f64 {
    b as f64 / (1 << 20) as f64
}

#[test]
fn dynamic_cube_map_soak_has_no_growth_after_warm_up() {
    let frames: u32 = std::env::var("FFVK_SOAK_FRAMES").ok().and_then(|v| v.parse().ok()).unwrap_or(300);
    assert!(frames > WARM_UP + 10, "FFVK_SOAK_FRAMES must exceed the {WARM_UP}-frame warm-up");
    init_env();
    let mut ctx = ffvk::Context::headless(W, H).unwrap_or_else(|e| panic!("ffvk context: {e}"));
    let log = ctx.messages();
    let validation = ctx.backend().device().instance().validation();
    let tex = ctx.gen_textures(1)[0];
    let start = Instant::now();
    let mut warm = None;
    let mut warm_at = start;
    for i in 0..frames {
        frame(&mut ctx, tex, (i % 360) as f32);
        ctx.finish();
        if i + 1 == WARM_UP {
            warm = Some(sample(&ctx));
            warm_at = Instant::now();
        }
        if i % 1000 == 999 {
            let s = sample(&ctx);
            println!(
                "soak: frame {}: RSS {:.2} MiB, device {} B in {} blocks",
                i + 1,
                mib(s.rss),
                s.device_bytes,
                s.device_blocks
            );
        }
    }
    let end = sample(&ctx);
    let warm = warm.expect("warm-up sample");
    let elapsed = warm_at.elapsed().as_secs_f64();
    // The last frame must still be the scene: a mirror sphere on black.
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    let centre = probe(&img, W / 2, H / 2);
    let corner = probe(&img, 0, H - 1);
    assert_eq!(ctx.get_error(), gl::NO_ERROR, "{:?}", ctx.last_backend_error());
    let stats = ctx.backend().stats();
    drop(ctx);
    assert_clean(&log);

    let rss_growth = end.rss as i64 - warm.rss as i64;
    let dev_growth = end.device_bytes as i64 - warm.device_bytes as i64;
    println!(
        "soak: {frames} frames ({} {}, validation {validation}); after frame {WARM_UP}: RSS {:.2} MiB, device {} B \
         in {} blocks, {} textures; at the end: RSS {:.2} MiB, device {} B in {} blocks, {} textures; growth: RSS \
         {rss_growth:+} B, device {dev_growth:+} B; {:.2} ms/frame after warm-up; {} pipelines",
        if cfg!(debug_assertions) { "debug" } else { "release" },
        std::env::consts::ARCH,
        mib(warm.rss),
        warm.device_bytes,
        warm.device_blocks,
        warm.live_textures,
        mib(end.rss),
        end.device_bytes,
        end.device_blocks,
        end.live_textures,
        elapsed * 1000.0 / (frames - WARM_UP) as f64,
        stats.pipelines,
    );
    assert_ne!(centre, corner, "the last frame shows the sphere");
    assert!(rss_growth <= MAX_RSS_GROWTH as i64, "RSS grew by {rss_growth} B after warm-up (limit {MAX_RSS_GROWTH})");
    assert_eq!(dev_growth, 0, "device allocator bytes changed after warm-up");
    assert_eq!(end.device_blocks, warm.device_blocks, "device memory blocks changed after warm-up");
    assert_eq!(end.live_textures, warm.live_textures, "texture images changed after warm-up");
}
