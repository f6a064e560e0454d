//! Soak. The slides' dynamic cube-map scene (six face captures plus the
//! mirror sphere, cube map 64, framebuffer 128×128) renders frame after frame with a
//! `glFinish` each, as an interactive program would; after warm-up neither the process'
//! resident memory (a trend over several samples) nor the device allocator may grow, the
//! log stays clean, the device dies with the context, and the last frame matches real GL
//! (llvmpipe) at the project bar.
//!
//! The default 300 frames keep the suite short. The long run:
//!
//! ```text
//! FFVK_SOAK_FRAMES=10000 cargo test --release -p ffvk-tests --test soak -- --nocapture
//! ```
//!
//! Validation is always on ([`validated_context`]), in debug and in `--release` builds alike
//! (`FFVK_VALIDATION` cannot turn it off), so the long run is validated too; its frame times
//! include the layer's cost. There is no unvalidated mode in this test: measure ffvk alone
//! with the benchmarks (tools/bench).

use std::time::Instant;

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 128;
const H: u32 = 128;
const CM: i32 = 64;
/// Frames before the baseline sample: caches, rings and pools reach their steady size.
const WARM_UP: u32 = 50;
/// RSS is a process-wide measure (lavapipe's worker threads, the validation layer's
/// tracking, malloc arenas, all glibc/Mesa-version dependent), so one step after warm-up is
/// not a leak. The check is a trend over [`RSS_SAMPLES`] evenly spaced samples after
/// warm-up: (1) the last sample may exceed the highest sample of the first half by at most
/// [`MAX_RSS_GROWTH`], and (2) fewer than half of the intervals may grow by more than
/// [`RSS_STEP`] (a steady leak grows in every interval: at the default 300 frames, 25 frames
/// per interval, that catches about 2.6 KiB per frame). The device-memory asserts are exact.
const MAX_RSS_GROWTH: u64 = 2 << 20;
/// RSS samples after the warm-up sample.
const RSS_SAMPLES: u32 = 10;
/// Growth of one sample interval that counts as "grew" for the trend check.
const RSS_STEP: u64 = 64 << 10;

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

/// The scene of frame `spin` on its own, as real GL renders it: captures hold only the
/// cubes, so a frame does not depend on the ones before.
fn single_frame(g: &mut dyn Gl, spin: f32) {
    let tex = g.gen_textures(1)[0];
    frame(g, tex, spin);
}

fn spin_of(i: u32) -> f32 {
    (i % 360) as f32
}

#[test]
fn dynamic_cube_map_soak_has_no_growth_after_warm_up() {
    let frames: u32 = std::env::var("FFVK_SOAK_FRAMES").ok().and_then(|v| v.parse().ok()).unwrap_or(300);
    assert!(
        frames >= WARM_UP + 2 * RSS_SAMPLES,
        "FFVK_SOAK_FRAMES must exceed the {WARM_UP}-frame warm-up by {}",
        2 * RSS_SAMPLES
    );
    let (mut ctx, log) = validated_context(W, H);
    assert!(ctx.backend().device().instance().validation(), "the soak runs under validation");
    let tex = ctx.gen_textures(1)[0];
    let start = Instant::now();
    let every = (frames - WARM_UP) / RSS_SAMPLES;
    let mut samples: Vec<Sample> = Vec::new();
    let mut warm_at = start;
    for i in 0..frames {
        frame(&mut ctx, tex, spin_of(i));
        ctx.finish();
        let after = i + 1;
        if after == WARM_UP {
            warm_at = Instant::now();
        }
        // The warm-up sample, RSS_SAMPLES - 1 evenly spaced ones, and the last frame's.
        if after == frames
            || (after >= WARM_UP && (after - WARM_UP).is_multiple_of(every) && samples.len() < RSS_SAMPLES as usize)
        {
            samples.push(sample(&ctx));
        }
        if i % 1000 == 999 {
            let s = sample(&ctx);
            println!(
                "soak: frame {after}: RSS {:.2} MiB, device {} B in {} blocks",
                mib(s.rss),
                s.device_bytes,
                s.device_blocks
            );
        }
    }
    let elapsed = warm_at.elapsed().as_secs_f64();
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    assert_eq!(ctx.get_error(), gl::NO_ERROR, "{:?}", ctx.last_backend_error());
    assert!(ctx.last_backend_error().is_none(), "backend error: {:?}", ctx.last_backend_error());
    let stats = ctx.backend().stats();
    teardown(ctx, &log);

    // The last frame must still be the scene: real GL's rendering of the same spin.
    let last_spin = spin_of(frames - 1);
    let theirs = render_ref(W, H, &|g| single_frame(g, last_spin));
    let tol = Tolerance::DEFAULT;
    let (c, diff) = compare(&img, &theirs, &tol);
    let ok = c.bad_fraction <= tol.max_bad_fraction && c.mean <= tol.max_mean;
    let dir = out_dir("soak_last_frame");
    let _ = img.save(dir.join("ffvk.png"));
    let _ = theirs.save(dir.join("llvmpipe.png"));
    if !ok {
        let _ = diff.save(dir.join("diff.png"));
    }
    println!("soak: last frame (spin {last_spin}) vs llvmpipe: {c:?}");
    assert!(ok, "the last frame differs from real GL beyond {tol:?}: {c:?}; see {}", dir.display());

    let (warm, end) = (samples[0], *samples.last().expect("samples"));
    let rss: Vec<u64> = samples.iter().map(|s| s.rss).collect();
    let first_half_max = rss[..=rss.len() / 2].iter().copied().max().unwrap_or(0);
    let late_growth = end.rss as i64 - first_half_max as i64;
    let growing = rss.windows(2).filter(|w| w[1] > w[0] + RSS_STEP).count();
    let dev_growth = end.device_bytes as i64 - warm.device_bytes as i64;
    println!(
        "soak: {frames} frames ({} {}, validation on); after frame {WARM_UP}: RSS {:.2} MiB, device {} B in {} \
         blocks, {} textures; at the end: RSS {:.2} MiB, device {} B in {} blocks, {} textures; RSS samples (MiB) \
         {:.2?}; growth: RSS {:+} B overall, {late_growth:+} B since the first half's peak, {growing} of {} \
         intervals > {} KiB; device {dev_growth:+} B; {:.2} ms/frame after warm-up; {} pipelines",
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
        rss.iter().map(|&b| mib(b)).collect::<Vec<_>>(),
        end.rss as i64 - warm.rss as i64,
        rss.len() - 1,
        RSS_STEP >> 10,
        elapsed * 1000.0 / (frames - WARM_UP) as f64,
        stats.pipelines,
    );
    assert!(
        late_growth <= MAX_RSS_GROWTH as i64,
        "RSS grew by {late_growth} B from the first half's peak to the end (limit {MAX_RSS_GROWTH})"
    );
    assert!(growing * 2 < rss.len() - 1, "RSS grew in {growing} of {} intervals: a steady leak", rss.len() - 1);
    assert_eq!(dev_growth, 0, "device allocator bytes changed after warm-up");
    assert_eq!(end.device_blocks, warm.device_blocks, "device memory blocks changed after warm-up");
    assert_eq!(end.live_textures, warm.live_textures, "texture images changed after warm-up");
}
