//! How glClear reaches Vulkan: whole-framebuffer clears (no scissor, or a scissor box that
//! contains the framebuffer) at the start of a rendering are its load operations, consecutive
//! ones included; clears after a draw, and partial ones, are vkCmdClearAttachments inside the
//! rendering. Each scene rendered by ffvk (under validation with sync validation) and by real
//! GL (llvmpipe).

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 96;
const H: u32 = 80;

/// Identity matrices over the whole framebuffer.
fn identity(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// A quad from (x0, y0) to (x1, y1) in clip space at depth `z`, coloured `c`.
fn quad(g: &mut dyn Gl, [x0, y0, x1, y1]: [f32; 4], z: f32, c: [f32; 3]) {
    g.color3f(c[0], c[1], c[2]);
    g.begin(gl::QUADS);
    for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
        g.vertex3f(x, y, z);
    }
    g.end();
}

/// ffvk's image of `scene` and the renderer's counters after it.
fn ffvk_run(scene: &dyn Fn(&mut dyn Gl)) -> (image::RgbaImage, ffvk::Stats) {
    let (mut ctx, log) = validated_context(W, H);
    scene(&mut ctx);
    let img = ffvk::snapshot(&mut ctx, W, H).expect("snapshot");
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    let stats = ctx.backend().stats();
    teardown(ctx, &log);
    (img, stats)
}

/// Separate colour and depth clears, then a colour clear under a scissor box larger than the
/// framebuffer: all three clear every pixel. `depth`: the depth clear value (the control's
/// 1.0 lets the yellow quad through).
fn leading_clears(g: &mut dyn Gl, depth: f64) {
    identity(g);
    g.enable(gl::DEPTH_TEST);
    g.clear_color(0.8, 0.1, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.clear_depth(depth);
    g.clear(gl::DEPTH_BUFFER_BIT);
    g.enable(gl::SCISSOR_TEST);
    g.scissor(-4, -4, W as i32 + 8, H as i32 + 8);
    g.clear_color(0.1, 0.2, 0.7, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.disable(gl::SCISSOR_TEST);
    // Window depth 0.25 passes a 0.5 clear, 0.75 does not.
    quad(g, [-0.8, -0.8, 0.2, 0.2], -0.5, [0.1, 0.9, 0.2]);
    quad(g, [-0.2, -0.2, 0.8, 0.8], 0.5, [0.9, 0.9, 0.1]);
    g.disable(gl::DEPTH_TEST);
}

#[test]
fn leading_whole_clears_are_the_load_operations() {
    let (_, reference) =
        judge("clears_leading", W, H, Tolerance::DEFAULT, &|g| leading_clears(g, 0.5), &|g| leading_clears(g, 1.0));
    let (img, stats) = ffvk_run(&|g| leading_clears(g, 0.5));
    assert_eq!(stats.attachment_clears, 0, "all three clears are load operations: {stats:?}");
    assert_eq!(stats.renderings, 1, "{stats:?}");
    let (c, _) = compare(&img, &reference, &Tolerance::DEFAULT);
    assert!(within(&c, &Tolerance::DEFAULT), "{c:?}");
}

/// Clears between draws: a depth clear (the second quad then passes where the first one is
/// nearer) and a scissored colour clear (partial), then a last quad. `mid_depth`: whether the depth clear happens (the control's
/// second quad stays hidden).
fn mid_frame_clears(g: &mut dyn Gl, mid_depth: bool) {
    identity(g);
    g.enable(gl::DEPTH_TEST);
    g.clear_color(0.05, 0.05, 0.1, 1.0);
    g.clear_depth(1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    quad(g, [-0.9, -0.9, 0.3, 0.3], -0.2, [0.9, 0.2, 0.2]);
    if mid_depth {
        g.clear(gl::DEPTH_BUFFER_BIT);
    }
    quad(g, [-0.3, -0.3, 0.9, 0.9], 0.2, [0.2, 0.9, 0.3]);
    g.enable(gl::SCISSOR_TEST);
    g.scissor(4, 50, 20, 20);
    g.clear_color(1.0, 1.0, 1.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.disable(gl::SCISSOR_TEST);
    // Behind the green quad's depth (0.6), in front of the cleared 1.0 elsewhere.
    quad(g, [-0.6, 0.0, 0.6, 0.95], 0.4, [0.2, 0.3, 1.0]);
    g.disable(gl::DEPTH_TEST);
}

#[test]
fn clears_between_draws_stay_inside_the_rendering() {
    let (_, reference) = judge("clears_mid_frame", W, H, Tolerance::DEFAULT, &|g| mid_frame_clears(g, true), &|g| {
        mid_frame_clears(g, false)
    });
    let (img, stats) = ffvk_run(&|g| mid_frame_clears(g, true));
    // One rendering: the first clear its load operation, the depth clear and the scissored
    // colour clear vkCmdClearAttachments (ending the rendering for a whole clear measured no
    // cheaper on lavapipe, docs/PERFORMANCE.md, and costs a tiler its attachments' stores).
    assert_eq!(stats.attachment_clears, 2, "{stats:?}");
    assert_eq!(stats.renderings, 1, "{stats:?}");
    let (c, _) = compare(&img, &reference, &Tolerance::DEFAULT);
    assert!(within(&c, &Tolerance::DEFAULT), "{c:?}");
}

/// The copy elision after separate colour and depth clears: the draws between them and the
/// copy render straight into the texture, both clears its load operations. `depth`: the
/// depth clear value (the control's 1.0 lets the blue quad through).
fn copy_after_separate_clears(g: &mut dyn Gl, depth: f64) {
    let tex = g.gen_textures(1)[0];
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.enable(gl::DEPTH_TEST);
    g.clear_color(0.9, 0.6, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.clear_depth(depth);
    g.clear(gl::DEPTH_BUFFER_BIT);
    g.viewport(0, 0, 32, 32);
    quad(g, [-1.0, -1.0, 0.0, 0.0], -0.8, [0.0, 1.0, 0.0]);
    quad(g, [0.0, 0.0, 1.0, 1.0], 0.0, [0.0, 0.0, 1.0]);
    g.bind_texture(gl::TEXTURE_2D, tex);
    g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGB, 0, 0, 32, 32, 0);
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear_depth(1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    identity(g);
    g.disable(gl::DEPTH_TEST);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.enable(gl::TEXTURE_2D);
    g.color3f(1.0, 1.0, 1.0);
    g.begin(gl::QUADS);
    for (x, y) in [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        g.tex_coord2f((x + 1.0) / 2.0, (y + 1.0) / 2.0);
        g.vertex3f(x * 0.9, y * 0.9, 0.0);
    }
    g.end();
    g.disable(gl::TEXTURE_2D);
}

#[test]
fn a_copy_after_separate_colour_and_depth_clears_is_elided() {
    let (_, reference) =
        judge("clears_copy_elided", W, H, Tolerance::DEFAULT, &|g| copy_after_separate_clears(g, 0.3), &|g| {
            copy_after_separate_clears(g, 1.0)
        });
    let (img, stats) = ffvk_run(&|g| copy_after_separate_clears(g, 0.3));
    assert_eq!(stats.elided_copies, 1, "{stats:?}");
    assert_eq!(stats.attachment_clears, 0, "{stats:?}");
    let (c, _) = compare(&img, &reference, &Tolerance::DEFAULT);
    assert!(within(&c, &Tolerance::DEFAULT), "{c:?}");
}
