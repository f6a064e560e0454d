//! The conformance harness: a scene is a function over [`ffvk_gl::Gl`], rendered once by
//! ffvk (under the Khronos validation layer with synchronization validation) and once by
//! real OpenGL on Mesa llvmpipe ([`ffvk_ref::RefGl`]); the images are compared with a
//! stated [`Tolerance`], and on failure both images and a diff PNG are written to
//! `target/ffvk-tests/<scene>/`.
//!
//! Metric: per pixel, the largest channel difference. A scene passes when the share of
//! pixels whose difference exceeds `max_channel` is at most `max_bad_fraction`, and the
//! mean channel difference over all pixels is at most `max_mean`.

use std::path::PathBuf;
use std::sync::Once;

use ffvk::{ContextExt, Gl, Severity};
use image::RgbaImage;

/// Image comparison tolerance.
#[derive(Clone, Copy, Debug)]
pub struct Tolerance {
    /// A pixel is "off" when some channel differs by more than this (0–255).
    pub max_channel: u8,
    /// Largest allowed fraction of off pixels.
    pub max_bad_fraction: f64,
    /// Largest allowed mean channel difference.
    pub max_mean: f64,
}

impl Tolerance {
    /// The project's bar: ≥ 99.5 % of pixels within 8/255 and mean difference ≤ 1.0.
    pub const DEFAULT: Tolerance = Tolerance { max_channel: 8, max_bad_fraction: 0.005, max_mean: 1.0 };
}

/// The result of a comparison.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// Largest channel difference seen.
    pub max_diff: u8,
    /// Fraction of pixels off by more than the tolerance.
    pub bad_fraction: f64,
    /// Mean channel difference.
    pub mean: f64,
}

/// Sets up the process environment once (loader noise, layer settings).
pub fn init_env() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
            let dir = std::env::temp_dir().join(format!("ffvk-xdg-{}", std::process::id()));
            let _ = std::fs::create_dir_all(&dir);
            // SAFETY of set_var: called once, before any test spawns threads that read the
            // environment through the loader (Once blocks concurrent callers).
            std::env::set_var("XDG_RUNTIME_DIR", dir);
        }
        if std::env::var_os("VK_LAYER_SETTINGS_PATH").is_none() {
            let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tools/vk_layer_settings.txt");
            std::env::set_var("VK_LAYER_SETTINGS_PATH", p);
        }
    });
}

/// Output folder of a scene.
pub fn out_dir(scene: &str) -> PathBuf {
    let base = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../target"));
    let d = base.join("ffvk-tests").join(scene);
    let _ = std::fs::create_dir_all(&d);
    d
}

/// A `w`×`h` ffvk context under validation (with synchronization validation), and its
/// message log; end it with [`teardown`].
pub fn validated_context(w: u32, h: u32) -> (ffvk::Context, ffvk::MessageLog) {
    init_env();
    let mut opts = ffvk::Options::new(w, h);
    opts.validation = true;
    let ctx = ffvk::create(&opts).unwrap_or_else(|e| panic!("ffvk context: {e}"));
    let log = ctx.messages();
    (ctx, log)
}

/// Drops the context, checks that its device really was destroyed (only then does the
/// layer report leaked objects; a leaked `Arc<Device>` would hide them), then that the log
/// has no warning or error.
pub fn teardown(ctx: ffvk::Context, log: &ffvk::MessageLog) {
    let device = std::sync::Arc::downgrade(ctx.backend().device());
    drop(ctx);
    assert!(device.upgrade().is_none(), "the Vulkan device outlived its context (a leaked reference)");
    assert_clean(log);
}

/// Renders `scene` with ffvk under validation; panics on any validation warning or error
/// (checked after the device and instance are destroyed, so leaks count too).
pub fn render_ffvk(w: u32, h: u32, scene: &dyn Fn(&mut dyn Gl)) -> RgbaImage {
    let (mut ctx, log) = validated_context(w, h);
    scene(&mut ctx);
    let img = ffvk::snapshot(&mut ctx, w, h).expect("snapshot");
    if let Some(e) = ctx.last_backend_error() {
        panic!("ffvk backend error: {e}");
    }
    teardown(ctx, &log);
    img
}

/// Viewport and an orthographic projection in window coordinates of a `w`×`h` target.
pub fn ortho_window(g: &mut dyn Gl, w: u32, h: u32) {
    use ffvk::gl;
    g.viewport(0, 0, w as i32, h as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// An axis-aligned textured quad (texcoords 0..1) in window coordinates.
pub fn window_quad(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32) {
    use ffvk::gl;
    g.begin(gl::QUADS);
    for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(s, t);
        g.vertex2f(x0 + s * (x1 - x0), y0 + t * (y1 - y0));
    }
    g.end();
}

/// Panics if the log has warnings or errors.
pub fn assert_clean(log: &ffvk::MessageLog) {
    let problems: Vec<_> = log.take().into_iter().filter(|m| m.severity >= Severity::Warning).collect();
    if !problems.is_empty() {
        let text: Vec<String> = problems.iter().map(|m| format!("[{}] {}", m.id_name, m.text)).collect();
        panic!("{} validation message(s):\n{}", problems.len(), text.join("\n"));
    }
}

/// Renders `scene` with real GL (llvmpipe).
pub fn render_ref(w: u32, h: u32, scene: &dyn Fn(&mut dyn Gl)) -> RgbaImage {
    init_env();
    let mut r = ffvk_ref::RefGl::new(w, h).unwrap_or_else(|e| panic!("real GL: {e}"));
    assert!(r.renderer().starts_with("llvmpipe"), "reference must be llvmpipe, got {}", r.renderer());
    scene(&mut r);
    r.snapshot_rgba()
}

/// Compares two images.
pub fn compare(a: &RgbaImage, b: &RgbaImage, tol: &Tolerance) -> (Comparison, RgbaImage) {
    let (w, h) = a.dimensions();
    let mut diff = RgbaImage::new(w, h);
    let (mut bad, mut sum, mut max) = (0u64, 0u64, 0u8);
    for (x, y, pa) in a.enumerate_pixels() {
        let pb = b.get_pixel(x, y);
        let d = (0..4).map(|c| pa.0[c].abs_diff(pb.0[c])).max().unwrap_or(0);
        sum += (0..4).map(|c| pa.0[c].abs_diff(pb.0[c]) as u64).sum::<u64>();
        max = max.max(d);
        if d > tol.max_channel {
            bad += 1;
            diff.put_pixel(x, y, image::Rgba([255, 0, 255, 255]));
        } else {
            let g = (d as u32 * 255 / tol.max_channel.max(1) as u32).min(255) as u8 / 2;
            diff.put_pixel(x, y, image::Rgba([g, g, g, 255]));
        }
    }
    let n = (w as u64 * h as u64).max(1);
    (Comparison { max_diff: max, bad_fraction: bad as f64 / n as f64, mean: sum as f64 / (n * 4) as f64 }, diff)
}

/// Renders `scene` through ffvk and real GL, compares, writes images; returns both.
pub fn judge(name: &str, w: u32, h: u32, tol: Tolerance, scene: &dyn Fn(&mut dyn Gl)) -> (RgbaImage, RgbaImage) {
    let ours = render_ffvk(w, h, scene);
    let theirs = render_ref(w, h, scene);
    let (c, diff) = compare(&ours, &theirs, &tol);
    let dir = out_dir(name);
    let ok = c.bad_fraction <= tol.max_bad_fraction && c.mean <= tol.max_mean;
    let _ = ours.save(dir.join("ffvk.png"));
    let _ = theirs.save(dir.join("llvmpipe.png"));
    if !ok {
        let _ = diff.save(dir.join("diff.png"));
    }
    println!(
        "{name}: max channel diff {}, {:.4}% pixels > {}, mean {:.4} (images in {})",
        c.max_diff,
        c.bad_fraction * 100.0,
        tol.max_channel,
        c.mean,
        dir.display()
    );
    assert!(ok, "{name} differs from real GL beyond {tol:?}: {c:?}; see {}", dir.display());
    (ours, theirs)
}

/// The pixel at GL window coordinates (origin bottom-left) of an upright image.
pub fn probe(img: &RgbaImage, x: u32, y: u32) -> [u8; 4] {
    img.get_pixel(x, img.height() - 1 - y).0
}

/// Asserts two colours agree within `tol` per channel.
pub fn assert_color(what: &str, got: [u8; 4], want: [u8; 4], tol: u8) {
    let ok = (0..4).all(|c| got[c].abs_diff(want[c]) <= tol);
    assert!(ok, "{what}: got {got:?}, want {want:?} (±{tol})");
}

/// The lecture's dynamic cube-map scene, shared with the soak run and the benchmarks.
pub use ffvk_scenes::{
    copy_passes, empty_cube_texture, face_camera, mirror_pass, reflection_texgen, six_cubes, sphere, SLIDE_FACES,
};
