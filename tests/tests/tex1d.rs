//! GL_TEXTURE_1D against real GL (llvmpipe): glTexImage1D with mip-maps, every filter and
//! wrap mode (a T wrap and texcoord that GL ignores for 1D), glTexSubImage1D,
//! glCopyTexImage1D / glCopyTexSubImage1D from the framebuffer, in a display list, the
//! target precedence with TEXTURE_2D (2D wins when complete), and state/errors.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

/// An 8-texel RGBA row of level `level` (each level its own hues, so mip selection shows).
fn row(width: usize, level: u8) -> Vec<u8> {
    (0..width as u8).flat_map(|i| [30 + i * 28, 220 - i * 25 + level * 10, 60 + level * 60, 255 - i * 9]).collect()
}

fn texture_1d(g: &mut dyn Gl) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_1D, t);
    for level in 0..4u8 {
        let w = 8 >> level;
        let data = row(w as usize, level);
        g.tex_image_1d(
            gl::TEXTURE_1D,
            i32::from(level),
            gl::RGBA as i32,
            w,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&data),
        );
    }
    g.tex_parameter_fv(gl::TEXTURE_1D, gl::TEXTURE_BORDER_COLOR, &[1.0, 0.0, 1.0, 1.0]);
    // GL ignores T for a 1D texture: a border in T must not show.
    g.tex_parameter_i(gl::TEXTURE_1D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_BORDER as i32);
    t
}

/// A quad at (x, y) of size (w, h) with s from s0 to s1 and a wild t.
fn quad(g: &mut dyn Gl, (x, y, w, h): (f32, f32, f32, f32), (s0, s1): (f32, f32)) {
    g.begin(gl::QUADS);
    for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(s0 + (s1 - s0) * u, -3.0 + 6.0 * v);
        g.vertex2f(x + u * w, y + v * h);
    }
    g.end();
}

fn params(g: &mut dyn Gl, min: GLenum, mag: GLenum, wrap: GLenum) {
    g.tex_parameter_i(gl::TEXTURE_1D, gl::TEXTURE_MIN_FILTER, min as i32);
    g.tex_parameter_i(gl::TEXTURE_1D, gl::TEXTURE_MAG_FILTER, mag as i32);
    g.tex_parameter_i(gl::TEXTURE_1D, gl::TEXTURE_WRAP_S, wrap as i32);
}

fn scene(enable_1d: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.15, 0.2, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        texture_1d(g);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        if enable_1d {
            g.enable(gl::TEXTURE_1D);
        }
        // Row 0: magnified, s −1.5…2.5, each wrap with NEAREST and LINEAR.
        let wraps = [gl::REPEAT, gl::CLAMP, gl::CLAMP_TO_EDGE, gl::CLAMP_TO_BORDER, gl::MIRRORED_REPEAT];
        for (i, &wrap) in wraps.iter().enumerate() {
            for (j, f) in [gl::NEAREST, gl::LINEAR].into_iter().enumerate() {
                params(g, f, f, wrap);
                quad(g, ((i * 32) as f32, (j * 16) as f32, 32.0, 16.0), (-1.5, 2.5));
            }
        }
        // Row 1: minified (the texture repeats 8–40 times): the mip-map filters.
        let mins = [
            gl::NEAREST_MIPMAP_NEAREST,
            gl::LINEAR_MIPMAP_NEAREST,
            gl::NEAREST_MIPMAP_LINEAR,
            gl::LINEAR_MIPMAP_LINEAR,
            gl::LINEAR,
        ];
        for (i, &min) in mins.iter().enumerate() {
            params(g, min, gl::LINEAR, gl::REPEAT);
            quad(g, ((i * 32) as f32, 32.0, 32.0, 16.0), (0.0, 6.0 + 6.0 * i as f32));
        }
        // Row 2: glTexSubImage1D of 3 texels, then glCopyTexImage1D / glCopyTexSubImage1D
        // from a row of the framebuffer drawn above.
        params(g, gl::NEAREST, gl::NEAREST, gl::REPEAT);
        g.tex_sub_image_1d(gl::TEXTURE_1D, 0, 2, 3, gl::RGBA, gl::UNSIGNED_BYTE, &[255; 12]);
        quad(g, (0.0, 48.0, 80.0, 16.0), (0.0, 1.0));
        let copy = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_1D, copy);
        g.copy_tex_image_1d(gl::TEXTURE_1D, 0, gl::RGB, 3, 20, 64, 0);
        g.copy_tex_sub_image_1d(gl::TEXTURE_1D, 0, 40, 70, 40, 16);
        params(g, gl::LINEAR, gl::LINEAR, gl::CLAMP_TO_EDGE);
        quad(g, (80.0, 48.0, 80.0, 16.0), (0.0, 1.0));
        // Row 3: compiled into a display list and called.
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        let data = row(4, 3);
        g.tex_image_1d(gl::TEXTURE_1D, 0, gl::RGBA as i32, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
        params(g, gl::NEAREST, gl::NEAREST, gl::MIRRORED_REPEAT);
        quad(g, (0.0, 64.0, 80.0, 16.0), (-1.0, 1.0));
        g.end_list();
        g.call_list(l);
        // Row 4: precedence. TEXTURE_2D complete beside TEXTURE_1D: 2D is drawn; an
        // incomplete 2D object leaves the unit to 1D.
        let t2 = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t2);
        g.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::RGB as i32,
            2,
            2,
            0,
            gl::RGB,
            gl::UNSIGNED_BYTE,
            Some(&[200, 50, 50, 50, 200, 50, 0, 0, 50, 50, 200, 200, 200, 50, 0, 0]),
        );
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.enable(gl::TEXTURE_2D);
        quad(g, (0.0, 96.0, 80.0, 24.0), (0.0, 1.0));
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32);
        quad(g, (80.0, 96.0, 80.0, 24.0), (0.0, 1.0));
        g.disable(gl::TEXTURE_2D);
    }
}

#[test]
fn texture_1d_matches_llvmpipe() {
    // The control: TEXTURE_1D not enabled (how ffvk drew it before).
    judge("texture_1d", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

#[test]
fn texture_1d_state_and_errors_equal_llvmpipe() {
    let run = |g: &mut dyn Gl| {
        let mut out: Vec<i64> = Vec::new();
        let px = [7u8; 64];
        let e = |g: &mut dyn Gl, out: &mut Vec<i64>| out.push(i64::from(g.get_error()));
        let t = g.gen_textures(2);
        g.bind_texture(gl::TEXTURE_1D, t[0]);
        e(g, &mut out);
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        e(g, &mut out);
        g.tex_image_1d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
        e(g, &mut out);
        g.tex_image_2d(gl::TEXTURE_1D, 0, gl::RGBA as i32, 4, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
        e(g, &mut out);
        g.tex_image_1d(gl::TEXTURE_1D, 0, gl::RGBA as i32, -1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
        e(g, &mut out);
        g.tex_image_1d(gl::TEXTURE_1D, 0, gl::RGBA as i32, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
        e(g, &mut out);
        g.tex_sub_image_1d(gl::TEXTURE_1D, 0, 3, 2, gl::RGBA, gl::UNSIGNED_BYTE, &px);
        e(g, &mut out);
        g.tex_sub_image_1d(gl::TEXTURE_1D, 1, 0, 1, gl::RGBA, gl::UNSIGNED_BYTE, &px);
        e(g, &mut out);
        g.copy_tex_sub_image_1d(gl::TEXTURE_2D, 0, 0, 0, 0, 1);
        e(g, &mut out);
        g.copy_tex_image_1d(gl::TEXTURE_1D, 0, gl::RGBA, 0, 0, 8, 0);
        e(g, &mut out);
        g.copy_tex_sub_image_1d(gl::TEXTURE_1D, 0, 6, 0, 0, 4);
        e(g, &mut out);
        out.push(i64::from(g.get_tex_level_parameter_i(gl::TEXTURE_1D, 0, gl::TEXTURE_WIDTH)));
        out.push(i64::from(g.get_tex_level_parameter_i(gl::TEXTURE_1D, 0, gl::TEXTURE_HEIGHT)));
        e(g, &mut out);
        g.enable(gl::TEXTURE_1D);
        out.push(i64::from(g.is_enabled(gl::TEXTURE_1D)));
        g.push_attrib(gl::ENABLE_BIT | gl::TEXTURE_BIT);
        g.disable(gl::TEXTURE_1D);
        g.bind_texture(gl::TEXTURE_1D, 0);
        out.extend(g.get_integer_v(gl::TEXTURE_BINDING_1D).into_iter().map(i64::from));
        g.pop_attrib();
        out.push(i64::from(g.is_enabled(gl::TEXTURE_1D)));
        out.extend(g.get_integer_v(gl::TEXTURE_BINDING_1D).into_iter().map(i64::from));
        g.active_texture(gl::TEXTURE3);
        out.push(i64::from(g.is_enabled(gl::TEXTURE_1D)));
        e(g, &mut out);
        g.delete_textures(&t);
        g.active_texture(gl::TEXTURE0);
        out.extend(g.get_integer_v(gl::TEXTURE_BINDING_1D).into_iter().map(i64::from));
        e(g, &mut out);
        out
    };
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "ffvk vs llvmpipe");
}
