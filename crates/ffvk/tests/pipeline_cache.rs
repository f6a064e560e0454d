//! The on-disk shader and pipeline cache (crates/ffvk-render/src/disk_cache.rs): a warm
//! start takes its SPIR-V from the cache (no shaderc) and draws the same pixels, a corrupted
//! entry is ignored (counted and reported) and rewritten, concurrent writers leave only
//! sound entries, and `FFVK_CACHE=0` turns it off.
//! (Own test binary, one test: it sets process-wide environment variables.)

use ffvk::{gl, Gl};

/// Size of the pipeline cache header every driver writes first.
const HEADER: usize = 32;

/// Draws a lit, textured-free triangle in a fresh validated context; returns its pixels
/// and the renderer's cache counters and loaded pipeline-cache bytes.
fn draw_once() -> (Vec<u8>, ffvk_render::DiskCacheStats, u64) {
    let opts = ffvk::Options::validated(32, 32);
    let mut ctx = ffvk::create(&opts).expect("ffvk");
    let log = ffvk::ContextExt::messages(&ctx);
    let loaded = ctx.backend().pipeline_cache_loaded_bytes();
    ctx.clear_color(0.1, 0.2, 0.3, 1.0);
    ctx.clear(gl::COLOR_BUFFER_BIT);
    ctx.enable(gl::LIGHTING);
    ctx.enable(gl::LIGHT0);
    ctx.begin(gl::TRIANGLES);
    ctx.normal3f(0.0, 0.0, 1.0);
    ctx.vertex2f(-1.0, -1.0);
    ctx.vertex2f(1.0, -1.0);
    ctx.vertex2f(0.0, 1.0);
    ctx.end();
    let pixels = ctx.read_pixels(0, 0, 32, 32, gl::RGBA, gl::UNSIGNED_BYTE);
    let stats = ctx.backend().disk_cache_stats();
    drop(ctx);
    let problems = log.problems();
    assert!(problems.is_empty(), "{problems:?}");
    (pixels, stats, loaded)
}

fn spv_files(dir: &std::path::Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    for device in std::fs::read_dir(dir).expect("cache dir").flatten() {
        if let Ok(files) = std::fs::read_dir(device.path().join("spv")) {
            out.extend(files.flatten().map(|f| f.path()));
        }
    }
    out.sort();
    out
}

#[test]
fn disk_cache_warm_start_corruption_and_concurrent_writers() {
    let dir = std::env::temp_dir().join(format!("ffvk-cache-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir());
    }
    std::env::remove_var("FFVK_CACHE");
    std::env::set_var("FFVK_CACHE_DIR", &dir);

    // Cold: everything compiled and written.
    let (cold, stats, loaded) = draw_once();
    assert_eq!(loaded, 0, "nothing to load on the first run");
    assert_eq!(stats.spirv_hits, 0);
    assert!(stats.spirv_writes >= 2, "{stats:?}");
    let files = spv_files(&dir);
    assert_eq!(files.len() as u64, stats.spirv_writes, "one file per written module");

    // The pipeline cache file: ffvk's header, then the driver's (version-one header).
    let device_dir = files[0].parent().and_then(|p| p.parent()).expect("device directory").to_path_buf();
    let bytes = std::fs::read(device_dir.join("pipelines.bin")).expect("pipelines.bin saved at drop");
    let payload = &bytes[bytes.len().min(8 + 4 + "pipelines".len() + 16)..];
    assert!(payload.len() >= HEADER, "the saved pipeline cache holds at least the driver's header");
    let word = |i: usize| u32::from_le_bytes(payload[i * 4..i * 4 + 4].try_into().unwrap());
    assert_eq!((word(0), word(1)), (HEADER as u32, 1), "a version-one pipeline cache header");

    // Warm: no compilation, the same pixels.
    let (warm, stats, _) = draw_once();
    assert_eq!((stats.spirv_hits, stats.spirv_writes, stats.corrupt), (files.len() as u64, 0, 0), "{stats:?}");
    assert_eq!(warm, cold, "pixels from cached SPIR-V differ");

    // A corrupted entry (one flipped byte) and a truncated one are ignored and rewritten.
    let mut data = std::fs::read(&files[0]).unwrap();
    let mid = data.len() - 5;
    data[mid] ^= 0x40;
    std::fs::write(&files[0], &data).unwrap();
    std::fs::write(&files[1], &data[..20]).unwrap();
    std::fs::write(device_dir.join("pipelines.bin"), b"garbage").unwrap();
    let (again, stats, loaded) = draw_once();
    assert_eq!(stats.corrupt, 3, "{stats:?}");
    assert_eq!(stats.spirv_writes, 2, "{stats:?}");
    assert_eq!(loaded, 0, "a corrupt pipeline cache file was loaded");
    assert_eq!(again, cold);
    let (_, stats, _) = draw_once();
    assert_eq!((stats.spirv_writes, stats.corrupt), (0, 0), "rewritten entries are sound: {stats:?}");

    // Concurrent writers on an empty cache: every thread compiles and writes the same
    // entries; afterwards every entry is sound and a fresh context only reads.
    let _ = std::fs::remove_dir_all(&dir);
    let threads: Vec<_> = (0..4).map(|_| std::thread::spawn(draw_once)).collect();
    for t in threads {
        let (pixels, _, _) = t.join().expect("writer thread");
        assert_eq!(pixels, cold);
    }
    let left: Vec<_> = spv_files(&dir).into_iter().filter(|p| p.extension().is_some_and(|e| e != "spv")).collect();
    assert!(left.is_empty(), "temporary files left behind: {left:?}");
    let (_, stats, _) = draw_once();
    assert_eq!((stats.spirv_writes, stats.corrupt), (0, 0), "{stats:?}");
    assert!(stats.spirv_hits >= 2);

    // Off switch: nothing read or written.
    std::env::set_var("FFVK_CACHE", "0");
    let _ = std::fs::remove_dir_all(&dir);
    let (off, stats, _) = draw_once();
    assert_eq!(stats, ffvk_render::DiskCacheStats::default());
    assert!(!dir.exists(), "FFVK_CACHE=0 still created the cache directory");
    assert_eq!(off, cold);
    let _ = std::fs::remove_dir_all(&dir);
}
