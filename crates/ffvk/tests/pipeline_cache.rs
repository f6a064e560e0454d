//! The opt-in pipeline cache is written on drop and read back by the next context.
//! (Own test binary: it sets a process-wide environment variable.)

use ffvk::{gl, Gl};

fn draw_once() {
    let mut opts = ffvk::Options::new(32, 32);
    opts.validation = true;
    let mut ctx = ffvk::create(&opts).expect("ffvk");
    let log = ffvk::ContextExt::messages(&ctx);
    ctx.begin(gl::TRIANGLES);
    ctx.vertex2f(-1.0, -1.0);
    ctx.vertex2f(1.0, -1.0);
    ctx.vertex2f(0.0, 1.0);
    ctx.end();
    ctx.finish();
    drop(ctx);
    let problems = log.problems();
    assert!(problems.is_empty(), "{problems:?}");
}

#[test]
fn pipeline_cache_round_trips_through_the_directory() {
    let dir = std::env::temp_dir().join(format!("ffvk-pcache-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir());
    }
    std::env::set_var("FFVK_PIPELINE_CACHE_DIR", &dir);
    draw_once();
    let files: Vec<_> = std::fs::read_dir(&dir).expect("cache dir").flatten().collect();
    assert_eq!(files.len(), 1, "one cache file per device");
    let size = files[0].metadata().unwrap().len();
    assert!(size > 16, "the cache holds data ({size} bytes)");
    // A second context starts from the saved data (and corrupt data is tolerated).
    draw_once();
    std::fs::write(files[0].path(), b"garbage").unwrap();
    draw_once();
}
