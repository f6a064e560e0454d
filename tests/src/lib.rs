//! The conformance harness: a scene is a function over [`ffvk_gl::Gl`], rendered once by
//! ffvk (under the Khronos validation layer with synchronization validation) and once by
//! real OpenGL on Mesa llvmpipe ([`ffvk_ref::RefGl`]); the images are compared with a
//! stated [`Tolerance`], and on failure both images and a diff PNG are written to
//! `target/ffvk-tests/<scene>/`. Every [`judge`] call also names a negative control (the
//! scene with the feature under test switched or changed), rendered on real GL, which
//! must fall *outside* the tolerance: a scene too weak to tell the feature apart fails.
//!
//! Metric: per pixel, the largest channel difference. A scene passes when the share of
//! pixels whose difference exceeds `max_channel` is at most `max_bad_fraction`, and the
//! mean channel difference over all pixels is at most `max_mean`.

use std::path::PathBuf;
use std::sync::Once;

use ffvk::{gl, ContextExt, Gl, Severity};
use ffvk_gl::GLenum;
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
///
/// The validation layer always reads this repository's `tools/vk_layer_settings.txt`
/// (never a settings file a CI job or a shell left in `VK_LAYER_SETTINGS_PATH`), and every
/// `VK_*` variable that can disable layers or checks or filter messages
/// (`VK_LOADER_LAYERS_DISABLE`, `VK_KHRONOS_VALIDATION_DISABLES`,
/// `VK_KHRONOS_VALIDATION_MESSAGE_ID_FILTER`, …) is removed, so nothing outside the
/// repository can mute a check.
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
        std::env::set_var("VK_LAYER_SETTINGS_PATH", layer_settings_path());
        for (name, _) in std::env::vars_os() {
            let Some(n) = name.to_str() else { continue };
            if muting_variable(n) {
                eprintln!("ffvk-tests: removing {n} from the environment (it could mute validation)");
                std::env::remove_var(&name);
            }
        }
    });
}

/// The layer settings file every test runs under: `tools/vk_layer_settings.txt`.
pub fn layer_settings_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tools/vk_layer_settings.txt")
}

/// Whether an environment variable could disable a layer or a check, or filter messages.
pub fn muting_variable(name: &str) -> bool {
    let n = name.to_ascii_uppercase();
    n.starts_with("VK_") && (n.contains("DISABLE") || n.contains("FILTER") || n.contains("DUPLICATE_MESSAGE"))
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
    opts.require_validation = true;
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
/// (checked after the device and instance are destroyed, so leaks count too), on a GL
/// error after the scene, and on a short readback.
pub fn render_ffvk(w: u32, h: u32, scene: &dyn Fn(&mut dyn Gl)) -> RgbaImage {
    render_ffvk_expecting(w, h, gl::NO_ERROR, scene)
}

/// [`render_ffvk`] for a scene whose last error flag must be `error` (GL's first error
/// sticks, so this is the first error the scene raised since its last `glGetError`).
pub fn render_ffvk_expecting(w: u32, h: u32, error: GLenum, scene: &dyn Fn(&mut dyn Gl)) -> RgbaImage {
    let (mut ctx, log) = validated_context(w, h);
    scene(&mut ctx);
    let img = snapshot_checked("ffvk", &mut ctx, w, h, error);
    if let Some(e) = ctx.last_backend_error() {
        panic!("ffvk backend error: {e}");
    }
    teardown(ctx, &log);
    img
}

/// Checks the scene's error flag, then reads the frame back (a short read is an error) and
/// checks that the readback itself raised no error.
fn snapshot_checked(who: &str, g: &mut dyn Gl, w: u32, h: u32, error: GLenum) -> RgbaImage {
    let e = g.get_error();
    assert_eq!(e, error, "{who}: glGetError after the scene is 0x{e:04X}, expected 0x{error:04X}");
    let img = ffvk::snapshot(g, w, h).unwrap_or_else(|e| panic!("{who}: readback: {e}"));
    let e = g.get_error();
    assert_eq!(e, gl::NO_ERROR, "{who}: the readback raised 0x{e:04X}");
    img
}

/// Viewport and an orthographic projection in window coordinates of a `w`×`h` target.
pub fn ortho_window(g: &mut dyn Gl, w: u32, h: u32) {
    g.viewport(0, 0, w as i32, h as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// An axis-aligned textured quad (texcoords 0..1) in window coordinates.
pub fn window_quad(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32) {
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

/// A real-GL context on Mesa llvmpipe (selected and checked through
/// [`ffvk_ref::Driver::Llvmpipe`]); panics when EGL, Mesa or llvmpipe is missing.
pub fn ref_gl(w: u32, h: u32) -> ffvk_ref::RefGl {
    init_env();
    let r = ffvk_ref::RefGl::new_with_driver(w, h, ffvk_ref::Driver::Llvmpipe)
        .unwrap_or_else(|e| panic!("real GL (llvmpipe): {e}"));
    assert!(r.renderer().starts_with("llvmpipe"), "reference must be llvmpipe, got {}", r.renderer());
    r
}

/// Renders `scene` with real GL (llvmpipe); panics on a GL error after the scene or a
/// short readback.
pub fn render_ref(w: u32, h: u32, scene: &dyn Fn(&mut dyn Gl)) -> RgbaImage {
    render_ref_expecting(w, h, gl::NO_ERROR, scene)
}

/// [`render_ref`] for a scene whose error flag must be `error` afterwards.
pub fn render_ref_expecting(w: u32, h: u32, error: GLenum, scene: &dyn Fn(&mut dyn Gl)) -> RgbaImage {
    let mut r = ref_gl(w, h);
    scene(&mut r);
    snapshot_checked("real GL", &mut r, w, h, error)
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

/// Whether a comparison is within `tol`.
pub fn within(c: &Comparison, tol: &Tolerance) -> bool {
    c.bad_fraction <= tol.max_bad_fraction && c.mean <= tol.max_mean
}

/// The image's most frequent colour, as a uniform image: what the frame would be if the
/// scene had only cleared (a clear-only frame is one colour, and that colour is the
/// most frequent one of any frame that is mostly background).
pub fn clear_only_frame(img: &RgbaImage) -> RgbaImage {
    let mut counts = std::collections::HashMap::<[u8; 4], u32>::new();
    for p in img.pixels() {
        *counts.entry(p.0).or_default() += 1;
    }
    let (bg, _) = counts.into_iter().max_by_key(|&(c, n)| (n, c)).unwrap_or(([0; 4], 0));
    RgbaImage::from_pixel(img.width(), img.height(), image::Rgba(bg))
}

/// Renders `scene` through ffvk (under validation) and real GL, and `control` (the same
/// scene with the feature under test switched or changed) through real GL, then checks:
///
/// 1. no GL error after the scene on either side, and full-size readbacks;
/// 2. the reference is not within `tol` of a clear-only frame (the scene draws something);
/// 3. the control is *not* within `tol` of the reference: the scene is strong enough
///    that getting the feature wrong would fail it;
/// 4. ffvk's image is within `tol` of the reference.
///
/// Images go to `target/ffvk-tests/<name>/` (ffvk.png, llvmpipe.png, control.png, and
/// diff.png on a failure). Returns (ffvk image, reference image).
pub fn judge(
    name: &str,
    w: u32,
    h: u32,
    tol: Tolerance,
    scene: &dyn Fn(&mut dyn Gl),
    control: &dyn Fn(&mut dyn Gl),
) -> (RgbaImage, RgbaImage) {
    judge_expecting(name, w, h, tol, gl::NO_ERROR, scene, control)
}

/// [`judge`] for a scene (and its control) that must leave `error` as its error flag.
pub fn judge_expecting(
    name: &str,
    w: u32,
    h: u32,
    tol: Tolerance,
    error: GLenum,
    scene: &dyn Fn(&mut dyn Gl),
    control: &dyn Fn(&mut dyn Gl),
) -> (RgbaImage, RgbaImage) {
    let dir = out_dir(name);
    let theirs = render_ref_expecting(w, h, error, scene);
    let _ = theirs.save(dir.join("llvmpipe.png"));
    let (blank, _) = compare(&theirs, &clear_only_frame(&theirs), &tol);
    assert!(
        !within(&blank, &tol),
        "{name}: the reference is within {tol:?} of a clear-only frame ({blank:?}): the scene draws (almost) nothing"
    );
    let ctrl = render_ref_expecting(w, h, error, control);
    let _ = ctrl.save(dir.join("control.png"));
    let (cc, _) = compare(&ctrl, &theirs, &tol);
    println!(
        "{name}: control vs reference: max {}, {:.4}% pixels > {}, mean {:.4}",
        cc.max_diff,
        cc.bad_fraction * 100.0,
        tol.max_channel,
        cc.mean
    );
    assert!(
        !within(&cc, &tol),
        "{name}: the negative control is within {tol:?} of the reference ({cc:?}): the scene cannot tell the feature apart; see {}",
        dir.display()
    );
    let ours = render_ffvk_expecting(w, h, error, scene);
    let (c, diff) = compare(&ours, &theirs, &tol);
    let ok = within(&c, &tol);
    let _ = ours.save(dir.join("ffvk.png"));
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
