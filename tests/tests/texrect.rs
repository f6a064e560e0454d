//! ARB_texture_rectangle against real GL (llvmpipe): a non-power-of-two rectangle sampled
//! at texel coordinates (NEAREST and LINEAR, CLAMP / CLAMP_TO_EDGE / CLAMP_TO_BORDER past
//! its edges), the target precedence on one unit (cube > 3D > rectangle > 2D),
//! glCopyTexImage2D/glCopyTexSubImage2D into a rectangle, and the target's state and errors
//! (bindings, proxies, level 0 only, the wraps and filters it allows, BASE_LEVEL) as
//! llvmpipe's, through glGet, glIsEnabled, glPushAttrib and display lists.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const RECT: GLenum = 0x84F5;
const BINDING_RECT: GLenum = 0x84F6;
const PROXY_RECT: GLenum = 0x84F7;
const MAX_RECT_SIZE: GLenum = 0x84F8;

const Q: u32 = 40;
const W: u32 = Q * 4;
const H: u32 = Q * 2;
/// The rectangle's size: neither dimension a power of two.
const TW: i32 = 5;
const TH: i32 = 3;

/// A TW×TH rectangle of distinct colours, bound on the active unit.
fn rect_texture(g: &mut dyn Gl) -> u32 {
    let mut data = Vec::new();
    for y in 0..TH as u8 {
        for x in 0..TW as u8 {
            data.extend_from_slice(&[30 + x * 50, 40 + y * 90, 220 - x * 30 - y * 20, 255]);
        }
    }
    let t = g.gen_textures(1)[0];
    g.bind_texture(RECT, t);
    g.tex_image_2d(RECT, 0, gl::RGBA as i32, TW, TH, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
    g.tex_parameter_fv(RECT, gl::TEXTURE_BORDER_COLOR, &[1.0, 0.0, 1.0, 1.0]);
    t
}

/// Quad `i` of the grid with texture coordinates `(s0..s1, t0..t1)`.
fn quad(g: &mut dyn Gl, i: u32, (s0, s1): (f32, f32), (t0, t1): (f32, f32)) {
    let (x0, y0) = ((i % 4 * Q) as f32, (i / 4 * Q) as f32);
    g.begin(gl::QUADS);
    for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(s0 + (s1 - s0) * u, t0 + (t1 - t0) * v);
        g.vertex2f(x0 + u * Q as f32, y0 + v * Q as f32);
    }
    g.end();
}

/// Row 0 NEAREST, row 1 LINEAR; columns CLAMP, CLAMP_TO_EDGE, CLAMP_TO_BORDER, and the
/// inside only. `scale` multiplies the texel coordinates (the control draws them divided
/// by the size, as a normalised target would want).
fn sampling(scale: (f32, f32)) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.1, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        rect_texture(g);
        g.enable(RECT);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        for i in 0..8u32 {
            let f = if i < 4 { gl::NEAREST } else { gl::LINEAR };
            g.tex_parameter_i(RECT, gl::TEXTURE_MIN_FILTER, f as i32);
            g.tex_parameter_i(RECT, gl::TEXTURE_MAG_FILTER, f as i32);
            let wrap = [gl::CLAMP, gl::CLAMP_TO_EDGE, gl::CLAMP_TO_BORDER, gl::CLAMP_TO_EDGE][(i % 4) as usize];
            g.tex_parameter_i(RECT, gl::TEXTURE_WRAP_S, wrap as i32);
            g.tex_parameter_i(RECT, gl::TEXTURE_WRAP_T, wrap as i32);
            let (s, t) = if i % 4 == 3 { ((0.0, TW as f32), (0.0, TH as f32)) } else { ((-1.5, 6.5), (-1.2, 4.3)) };
            quad(g, i, (s.0 * scale.0, s.1 * scale.0), (t.0 * scale.1, t.1 * scale.1));
        }
    }
}

#[test]
fn rectangle_samples_texel_coordinates_as_llvmpipe() {
    let control = sampling((1.0 / TW as f32, 1.0 / TH as f32));
    judge("texrect_sampling", W, H, Tolerance::DEFAULT, &sampling((1.0, 1.0)), &control);
}

/// A 2×2 2D texture of one colour.
fn solid_2d(g: &mut dyn Gl, target: GLenum, rgba: [u8; 4]) {
    let t = g.gen_textures(1)[0];
    g.bind_texture(target, t);
    let data: Vec<u8> = rgba.repeat(4);
    g.tex_image_2d(target, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
    g.tex_parameter_i(target, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
}

/// Per quad a different set of enabled targets on unit 0: 2D alone, 2D + rectangle,
/// rectangle + 3D, rectangle + cube map. `rect_on` false is the control (rectangle never
/// enabled).
fn precedence(rect_on: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.1, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        rect_texture(g);
        g.tex_parameter_i(RECT, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(RECT, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        solid_2d(g, gl::TEXTURE_2D, [250, 250, 0, 255]);
        let t3 = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_3D, t3);
        g.tex_image_3d(
            gl::TEXTURE_3D,
            0,
            gl::RGBA as i32,
            1,
            1,
            1,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&[0, 250, 250, 255]),
        );
        g.tex_parameter_i(gl::TEXTURE_3D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        let cube = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_CUBE_MAP, cube);
        for f in 0..6 {
            let face = gl::TEXTURE_CUBE_MAP_POSITIVE_X + f;
            g.tex_image_2d(face, 0, gl::RGBA as i32, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[250, 0, 250, 255]));
        }
        g.tex_parameter_i(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        let sets: [&[GLenum]; 4] =
            [&[gl::TEXTURE_2D], &[gl::TEXTURE_2D, RECT], &[RECT, gl::TEXTURE_3D], &[RECT, gl::TEXTURE_CUBE_MAP]];
        for (i, set) in sets.iter().enumerate() {
            for &cap in *set {
                if cap != RECT || rect_on {
                    g.enable(cap);
                }
            }
            quad(g, i as u32, (0.0, TW as f32), (0.0, TH as f32));
            for &cap in *set {
                g.disable(cap);
            }
        }
    }
}

#[test]
fn rectangle_precedence_among_targets_as_llvmpipe() {
    judge("texrect_precedence", W, H, Tolerance::DEFAULT, &precedence(true), &precedence(false));
}

/// Draws a colour pattern, copies two parts of it into a rectangle texture (a whole
/// image, then a sub-image over it) and draws the rectangle over the right half.
/// `src_x` moves the copied region (the control copies another one).
fn copy_scene(src_x: i32) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.1, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        for i in 0..6 {
            g.color3f(0.15 * i as f32, 1.0 - 0.15 * i as f32, 0.5);
            let x = (i * 12) as f32;
            g.rect_f(x, 0.0, x + 12.0, H as f32);
        }
        g.color3f(1.0, 1.0, 1.0);
        let t = g.gen_textures(1)[0];
        g.bind_texture(RECT, t);
        g.copy_tex_image_2d(RECT, 0, gl::RGB, src_x, 10, 37, 23, 0);
        g.copy_tex_sub_image_2d(RECT, 0, 3, 4, src_x + 20, 40, 9, 7);
        g.tex_parameter_i(RECT, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(RECT, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        g.enable(RECT);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.begin(gl::QUADS);
        for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            g.tex_coord2f(u * 37.0, v * 23.0);
            g.vertex2f(80.0 + u * 74.0, 10.0 + v * 46.0);
        }
        g.end();
    }
}

#[test]
fn copy_tex_image_into_a_rectangle_as_llvmpipe() {
    judge("texrect_copy", W, H, Tolerance::DEFAULT, &copy_scene(2), &copy_scene(30));
}

/// The rectangle's state and errors, call by call, as values to compare with llvmpipe's.
fn state_run(g: &mut dyn Gl) -> Vec<i64> {
    let mut out: Vec<i64> = Vec::new();
    let err = |g: &mut dyn Gl, out: &mut Vec<i64>| out.push(g.get_error() as i64);
    let ints = |g: &mut dyn Gl, pname: GLenum| g.get_integer_v(pname).into_iter().map(i64::from).collect::<Vec<_>>();
    out.extend(ints(g, MAX_RECT_SIZE));
    out.extend(ints(g, BINDING_RECT));
    out.push(i64::from(g.is_enabled(RECT)));
    g.enable(RECT);
    out.push(i64::from(g.is_enabled(RECT)));
    err(g, &mut out);
    let t = g.gen_textures(2);
    g.bind_texture(RECT, t[0]);
    out.extend(ints(g, BINDING_RECT));
    // A rectangle name cannot be bound as 2D.
    g.bind_texture(gl::TEXTURE_2D, t[0]);
    err(g, &mut out);
    // Initial parameters: CLAMP_TO_EDGE wraps, LINEAR minification.
    for pname in [gl::TEXTURE_WRAP_S, gl::TEXTURE_WRAP_T, gl::TEXTURE_WRAP_R, gl::TEXTURE_MIN_FILTER] {
        out.extend(g.get_tex_parameter_iv(RECT, pname).into_iter().map(i64::from));
    }
    // Images: level 0 only, no border.
    let px = [200u8; 4 * 6 * 4];
    g.tex_image_2d(RECT, 0, gl::RGBA as i32, 6, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    err(g, &mut out);
    g.tex_image_2d(RECT, 1, gl::RGBA as i32, 3, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    err(g, &mut out);
    g.tex_image_2d(RECT, 0, gl::RGBA as i32, 6, 4, 1, gl::RGBA, gl::UNSIGNED_BYTE, None);
    err(g, &mut out);
    for pname in [gl::TEXTURE_WIDTH, gl::TEXTURE_HEIGHT, gl::TEXTURE_INTERNAL_FORMAT] {
        out.push(i64::from(g.get_tex_level_parameter_i(RECT, 0, pname)));
    }
    g.tex_sub_image_2d(RECT, 0, 1, 1, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &px[..16]);
    err(g, &mut out);
    // Proxies: a fitting and a too-large request, and a level other than 0.
    g.tex_image_2d(PROXY_RECT, 0, gl::RGBA as i32, 300, 7, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    err(g, &mut out);
    out.push(i64::from(g.get_tex_level_parameter_i(PROXY_RECT, 0, gl::TEXTURE_WIDTH)));
    g.tex_image_2d(PROXY_RECT, 0, gl::RGBA as i32, 1 << 20, 7, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    err(g, &mut out);
    out.push(i64::from(g.get_tex_level_parameter_i(PROXY_RECT, 0, gl::TEXTURE_WIDTH)));
    g.tex_image_2d(PROXY_RECT, 2, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    err(g, &mut out);
    // Wraps: the clamping ones only.
    for wrap in [
        gl::CLAMP,
        gl::CLAMP_TO_EDGE,
        gl::CLAMP_TO_BORDER,
        gl::REPEAT,
        gl::MIRRORED_REPEAT,
        gl::MIRROR_CLAMP_EXT,
        gl::MIRROR_CLAMP_TO_EDGE_EXT,
    ] {
        g.tex_parameter_i(RECT, gl::TEXTURE_WRAP_S, wrap as i32);
        err(g, &mut out);
        out.extend(g.get_tex_parameter_iv(RECT, gl::TEXTURE_WRAP_S).into_iter().map(i64::from));
    }
    // Minification: no mipmap filters.
    for f in [gl::NEAREST, gl::LINEAR, gl::NEAREST_MIPMAP_NEAREST, gl::LINEAR_MIPMAP_LINEAR] {
        g.tex_parameter_i(RECT, gl::TEXTURE_MIN_FILTER, f as i32);
        err(g, &mut out);
    }
    // BASE_LEVEL: 0 only (even a negative level is INVALID_OPERATION on llvmpipe).
    for level in [0, 1, -1] {
        g.tex_parameter_i(RECT, gl::TEXTURE_BASE_LEVEL, level);
        err(g, &mut out);
    }
    g.generate_mipmap(RECT);
    err(g, &mut out);
    // Copies: level 0, no border.
    g.copy_tex_image_2d(RECT, 0, gl::RGBA, 0, 0, 7, 5, 0);
    err(g, &mut out);
    g.copy_tex_image_2d(RECT, 1, gl::RGBA, 0, 0, 7, 5, 0);
    err(g, &mut out);
    g.copy_tex_image_2d(RECT, 0, gl::RGBA, 0, 0, 7, 5, 1);
    err(g, &mut out);
    out.push(i64::from(g.get_tex_level_parameter_i(RECT, 0, gl::TEXTURE_WIDTH)));
    // glPushAttrib(TEXTURE_BIT | ENABLE_BIT) restores the binding and the enable.
    g.push_attrib(gl::TEXTURE_BIT | gl::ENABLE_BIT);
    g.bind_texture(RECT, t[1]);
    g.disable(RECT);
    g.pop_attrib();
    out.extend(ints(g, BINDING_RECT));
    out.push(i64::from(g.is_enabled(RECT)));
    // Display lists: glEnable and glBindTexture of the target are compiled.
    let list = g.gen_lists(1);
    g.new_list(list, gl::COMPILE);
    g.disable(RECT);
    g.bind_texture(RECT, 0);
    g.end_list();
    out.push(i64::from(g.is_enabled(RECT)));
    out.extend(ints(g, BINDING_RECT));
    g.call_list(list);
    out.push(i64::from(g.is_enabled(RECT)));
    out.extend(ints(g, BINDING_RECT));
    // Other units keep their own enable.
    g.active_texture(gl::TEXTURE0 + 1);
    out.push(i64::from(g.is_enabled(RECT)));
    err(g, &mut out);
    out
}

#[test]
fn rectangle_state_and_errors_equal_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = state_run(&mut ctx);
    teardown(ctx, &log);
    let theirs = state_run(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "ffvk vs llvmpipe");
}
