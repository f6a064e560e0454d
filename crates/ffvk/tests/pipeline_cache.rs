//! The opt-in pipeline cache is written on drop and read back by the next context
//! (`Renderer::pipeline_cache_loaded_bytes` says how much of it the driver kept).
//! (Own test binary: it sets a process-wide environment variable.)

use ffvk::{gl, Gl};

/// Size of the pipeline cache header every driver writes first.
const HEADER: usize = 32;

/// Draws one triangle in a fresh validated context; returns the cache bytes it loaded.
fn draw_once() -> u64 {
    let opts = ffvk::Options::validated(32, 32);
    let mut ctx = ffvk::create(&opts).expect("ffvk");
    let log = ffvk::ContextExt::messages(&ctx);
    let loaded = ctx.backend().pipeline_cache_loaded_bytes();
    ctx.begin(gl::TRIANGLES);
    ctx.vertex2f(-1.0, -1.0);
    ctx.vertex2f(1.0, -1.0);
    ctx.vertex2f(0.0, 1.0);
    ctx.end();
    ctx.finish();
    drop(ctx);
    let problems = log.problems();
    assert!(problems.is_empty(), "{problems:?}");
    loaded
}

#[test]
fn pipeline_cache_round_trips_through_the_directory() {
    let dir = std::env::temp_dir().join(format!("ffvk-pcache-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir());
    }
    std::env::set_var("FFVK_PIPELINE_CACHE_DIR", &dir);
    assert_eq!(draw_once(), 0, "nothing to load on the first run");
    let files: Vec<_> = std::fs::read_dir(&dir).expect("cache dir").flatten().collect();
    assert_eq!(files.len(), 1, "one cache file per device");
    let bytes = std::fs::read(files[0].path()).expect("cache file");
    let size = bytes.len();
    // VkPipelineCacheHeaderVersionOne: headerSize 32, headerVersion 1, vendor, device, UUID.
    assert!(size >= HEADER, "the cache file holds at least the header ({size} bytes)");
    let word = |i: usize| u32::from_le_bytes(bytes[i * 4..i * 4 + 4].try_into().unwrap());
    assert_eq!((word(0), word(1)), (HEADER as u32, 1), "a version-one pipeline cache header");
    // A second context starts from the saved data: the driver keeps every entry it saved.
    let loaded = draw_once();
    println!(
        "pipeline cache: {size} bytes saved ({} of entries), {loaded} bytes loaded by the second context",
        size - HEADER
    );
    if size > HEADER {
        assert!(loaded > 0, "the second context loaded nothing from the {size}-byte cache file");
    } else {
        // Measured on lavapipe (Mesa 22.3): it saves the header only, its pipelines are not
        // cached, so there is nothing to load; the round trip is still exercised.
        assert_eq!(loaded, 0);
        println!("pipeline cache: this driver saves no entries (header only): nothing to load");
    }
    // Corrupt data is tolerated, and nothing of it is loaded.
    std::fs::write(files[0].path(), b"garbage").unwrap();
    assert_eq!(draw_once(), 0, "a corrupt cache file was loaded");
}
