//! The default framebuffer's front and back buffers (GL 2.1 §4.2.1, §4.3.2): glDrawBuffer
//! and glReadBuffer of FRONT, BACK, FRONT_AND_BACK and LEFT, with clears, draws,
//! glDrawPixels, glCopyPixels, glCopyTexImage2D and glAccum.
//!
//! The reference: the surfaceless EGL contexts real GL runs in here have no default
//! framebuffer (and Mesa's pbuffers are single-buffered), so these are analytic checks of
//! what GL specifies; the same operations are compared with llvmpipe on a double-buffered
//! GLX window in `crates/ffvk-libgl/tests/x11_offscreen.rs` (`glx_frontback`), with the
//! window at glFlush and what a swap leaves in each buffer.

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 32;
const H: u32 = 24;

/// The pixel at (x, y) of `buf`, read with glReadPixels.
fn pixel(g: &mut dyn Gl, buf: u32, x: i32, y: i32) -> [u8; 4] {
    g.read_buffer(buf);
    let p = g.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
    [p[0], p[1], p[2], p[3]]
}

fn ortho(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// Back cleared red, front green with a blue rectangle: each reads back its own pixels.
fn two_buffers(g: &mut dyn Gl) {
    ortho(g);
    g.clear_color(1.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.draw_buffer(gl::FRONT);
    g.clear_color(0.0, 1.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.color3f(0.0, 0.0, 1.0);
    g.rect_f(4.0, 4.0, 12.0, 12.0);
    g.draw_buffer(gl::BACK);
}

const RED: [u8; 4] = [255, 0, 0, 255];
const GREEN: [u8; 4] = [0, 255, 0, 255];
const BLUE: [u8; 4] = [0, 0, 255, 255];

/// Draws into the front leave the back alone; each buffer reads back what was drawn into it.
#[test]
fn front_and_back_hold_different_pixels() {
    let (mut ctx, log) = validated_context(W, H);
    let g: &mut dyn Gl = &mut ctx;
    two_buffers(g);
    assert_eq!(pixel(g, gl::BACK, 6, 6), RED, "back under the front's rectangle");
    assert_eq!(pixel(g, gl::FRONT, 6, 6), BLUE, "front rectangle");
    assert_eq!(pixel(g, gl::FRONT, 20, 20), GREEN, "front clear");
    // FRONT_LEFT and LEFT read the front; BACK_LEFT the back.
    assert_eq!(pixel(g, gl::FRONT_LEFT, 6, 6), BLUE);
    assert_eq!(pixel(g, gl::LEFT, 6, 6), BLUE);
    assert_eq!(pixel(g, gl::BACK_LEFT, 6, 6), RED);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
}

/// glReadBuffer(FRONT) + glDrawBuffer(BACK) + glCopyPixels moves the front's pixels into
/// the back (and the other way round); glDrawPixels writes the selected buffer.
#[test]
fn copies_between_front_and_back() {
    let (mut ctx, log) = validated_context(W, H);
    let g: &mut dyn Gl = &mut ctx;
    two_buffers(g);
    g.read_buffer(gl::FRONT);
    g.draw_buffer(gl::BACK);
    g.window_pos2i(16, 0);
    g.copy_pixels(0, 0, 16, 16, gl::COLOR);
    assert_eq!(pixel(g, gl::BACK, 22, 6), BLUE, "front's rectangle copied into the back");
    assert_eq!(pixel(g, gl::BACK, 17, 1), GREEN, "front's clear copied into the back");
    assert_eq!(pixel(g, gl::BACK, 6, 6), RED, "the back outside the copy");
    assert_eq!(pixel(g, gl::FRONT, 22, 6), GREEN, "the front is unchanged");
    // Back → front.
    g.read_buffer(gl::BACK);
    g.draw_buffer(gl::FRONT);
    g.window_pos2i(0, 16);
    g.copy_pixels(0, 0, 4, 4, gl::COLOR);
    assert_eq!(pixel(g, gl::FRONT, 1, 17), RED, "back copied into the front");
    // glDrawPixels into the front.
    g.window_pos2i(28, 20);
    g.draw_pixels(1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[10, 20, 30, 40]);
    assert_eq!(pixel(g, gl::FRONT, 28, 20), [10, 20, 30, 40]);
    assert_eq!(pixel(g, gl::BACK, 28, 20), RED);
    // glCopyTexImage2D reads the read buffer.
    let tex = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, tex);
    for (buf, want) in [(gl::FRONT, BLUE), (gl::BACK, RED)] {
        g.read_buffer(buf);
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA8, 4, 4, 4, 4, 0);
        let texels = g.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0);
        assert_eq!(&texels[..4], &want, "glCopyTexImage2D from {buf:#x}");
    }
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
}

/// FRONT_AND_BACK (and LEFT) clears and draws both buffers, each fragment tested once
/// against depth and stencil: a depth-tested rectangle reaches both buffers, a blended one
/// blends with each buffer's own colour, and stencil INCR counts each fragment once.
#[test]
fn front_and_back_draws_into_both() {
    for both in [gl::FRONT_AND_BACK, gl::LEFT] {
        let (mut ctx, log) = validated_context(W, H);
        let g: &mut dyn Gl = &mut ctx;
        two_buffers(g);
        g.draw_buffer(both);
        g.enable(gl::DEPTH_TEST);
        g.depth_func(gl::LESS);
        g.clear_depth(1.0);
        g.clear_stencil(0);
        g.clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        g.enable(gl::STENCIL_TEST);
        g.stencil_func(gl::ALWAYS, 0, 0xFF);
        g.stencil_op(gl::KEEP, gl::KEEP, gl::INCR);
        g.color3f(1.0, 1.0, 0.0);
        g.rect_f(20.0, 2.0, 28.0, 10.0);
        g.disable(gl::DEPTH_TEST);
        g.disable(gl::STENCIL_TEST);
        g.enable(gl::BLEND);
        g.blend_func(gl::ONE, gl::ONE);
        g.color3f(0.0, 0.0, 0.5);
        g.rect_f(0.0, 16.0, 8.0, 24.0);
        g.disable(gl::BLEND);
        for buf in [gl::FRONT, gl::BACK] {
            assert_eq!(pixel(g, buf, 24, 6), [255, 255, 0, 255], "depth-tested draw into {buf:#x}");
        }
        assert_eq!(pixel(g, gl::FRONT, 2, 20), [0, 255, 128, 255], "blended over the front's green");
        assert_eq!(pixel(g, gl::BACK, 2, 20), [255, 0, 128, 255], "blended over the back's red");
        let stencil = g.read_pixels(24, 6, 1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE);
        assert_eq!(stencil, [1], "stencil INCR once per fragment");
        // A clear of both.
        g.clear_color(0.0, 0.0, 0.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        assert_eq!(pixel(g, gl::FRONT, 6, 6), [0, 0, 0, 255]);
        assert_eq!(pixel(g, gl::BACK, 6, 6), [0, 0, 0, 255]);
        assert_eq!(g.get_error(), gl::NO_ERROR);
        teardown(ctx, &log);
    }
}

/// glAccum(LOAD) reads the read buffer (the front here); GL_RETURN writes the draw buffers.
#[test]
fn accumulation_from_the_front() {
    let (mut ctx, log) = validated_context(W, H);
    let g: &mut dyn Gl = &mut ctx;
    two_buffers(g);
    g.read_buffer(gl::FRONT);
    g.accum(gl::LOAD, 1.0);
    g.draw_buffer(gl::BACK);
    g.accum(gl::RETURN, 1.0);
    assert_eq!(pixel(g, gl::BACK, 6, 6), BLUE, "front's rectangle returned into the back");
    assert_eq!(pixel(g, gl::BACK, 20, 20), GREEN);
    // GL_RETURN into both: the back's red loaded, returned over the front too.
    g.read_buffer(gl::BACK);
    g.clear_color(1.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.accum(gl::LOAD, 0.5);
    g.draw_buffer(gl::FRONT_AND_BACK);
    g.accum(gl::RETURN, 2.0);
    assert_eq!(pixel(g, gl::FRONT, 6, 6), RED);
    assert_eq!(pixel(g, gl::BACK, 6, 6), RED);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
}

/// glDrawBuffer/glReadBuffer take every buffer a double-buffered mono framebuffer has and
/// answer it back (GL's values; llvmpipe's surfaceless context has no default framebuffer
/// to compare with); RIGHT is INVALID_OPERATION.
#[test]
fn buffer_queries() {
    let (mut ctx, log) = validated_context(W, H);
    let g: &mut dyn Gl = &mut ctx;
    for b in [gl::FRONT, gl::FRONT_LEFT, gl::LEFT, gl::FRONT_AND_BACK, gl::BACK, gl::BACK_LEFT] {
        g.draw_buffer(b);
        assert_eq!((g.get_integer_v(gl::DRAW_BUFFER), g.get_error()), (vec![b as i32], gl::NO_ERROR), "{b:#x}");
        g.read_buffer(b);
        assert_eq!((g.get_integer_v(gl::READ_BUFFER), g.get_error()), (vec![b as i32], gl::NO_ERROR), "{b:#x}");
    }
    g.draw_buffer(gl::RIGHT);
    assert_eq!(g.get_error(), gl::INVALID_OPERATION);
    teardown(ctx, &log);
}
