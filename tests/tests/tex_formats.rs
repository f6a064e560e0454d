//! Texture formats against real GL (llvmpipe): ARB_texture_rg's RED/RG internal formats
//! (glTexImage2D and glCopyTexImage2D, under REPLACE, MODULATE and BLEND), and
//! EXT/ARB_texture_swizzle combined with the LUMINANCE/LUMINANCE_ALPHA/INTENSITY/ALPHA
//! expansions and a custom border colour; their state and errors as llvmpipe's.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const RG: GLenum = 0x8227;
const R8: GLenum = 0x8229;
const RG8: GLenum = 0x822B;
const SWIZZLE_R: GLenum = 0x8E42;
const SWIZZLE_G: GLenum = 0x8E43;
const SWIZZLE_B: GLenum = 0x8E44;
const SWIZZLE_A: GLenum = 0x8E45;
const SWIZZLE_RGBA: GLenum = 0x8E46;

const Q: u32 = 32;
const W: u32 = Q * 6;
const H: u32 = Q * 3;

/// A 4×4 RGBA image of distinct colours with varying alpha.
fn pattern() -> Vec<u8> {
    let mut data = Vec::new();
    for y in 0..4u8 {
        for x in 0..4u8 {
            data.extend_from_slice(&[40 + x * 60, 30 + y * 70, 200 - x * 20 - y * 30, 60 + x * 30 + y * 20]);
        }
    }
    data
}

fn quad(g: &mut dyn Gl, i: u32) {
    let (x0, y0) = ((i % 6 * Q) as f32, (i / 6 * Q) as f32);
    window_quad(g, x0, y0, x0 + Q as f32, y0 + Q as f32);
}

/// One row per environment (REPLACE, MODULATE, BLEND); columns: RED, RG, R8, RG8 from
/// glTexImage2D, RED and RG copied from the framebuffer. `formats` replaces the internal
/// formats (the control draws them as RGB).
fn rg_scene(formats: [GLenum; 4]) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.3, 0.2, 0.6, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        // The copies' source: the pattern drawn at the lower left, before any quad.
        g.raster_pos3f(0.0, 0.0, 0.0);
        g.draw_pixels(4, 4, gl::RGBA, gl::UNSIGNED_BYTE, &pattern());
        let t = g.gen_textures(6);
        for (i, &f) in formats.iter().enumerate() {
            g.bind_texture(gl::TEXTURE_2D, t[i]);
            g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&pattern()));
        }
        for i in 0..2 {
            g.bind_texture(gl::TEXTURE_2D, t[4 + i]);
            g.copy_tex_image_2d(gl::TEXTURE_2D, 0, formats[i], 0, 0, 4, 4, 0);
        }
        g.enable(gl::TEXTURE_2D);
        g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.9, 0.1, 0.5, 0.7]);
        g.color4f(0.8, 0.6, 0.4, 0.5);
        for (row, env) in [gl::REPLACE, gl::MODULATE, gl::BLEND].into_iter().enumerate() {
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, env as i32);
            for (col, &name) in t.iter().enumerate() {
                g.bind_texture(gl::TEXTURE_2D, name);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
                g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
                quad(g, row as u32 * 6 + col as u32);
            }
        }
    }
}

#[test]
fn red_and_rg_formats_match_llvmpipe() {
    let control = rg_scene([gl::RGB; 4]);
    judge("tex_formats_rg", W, H, Tolerance::DEFAULT, &rg_scene([gl::RED, RG, R8, RG8]), &control);
}

/// Swizzles per column, on six textures of different base formats (rows), sampled with
/// CLAMP_TO_BORDER past the edges and a custom border colour. `identity` is the control.
fn swizzle_scene(identity: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.1, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::TEXTURE_2D);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        let swizzles: [[GLenum; 4]; 6] = [
            [gl::BLUE, gl::RED, gl::GREEN, gl::ALPHA],
            [gl::ALPHA, gl::ALPHA, gl::RED, gl::ONE],
            [gl::ZERO, gl::GREEN, gl::ONE, gl::RED],
            [gl::GREEN, gl::GREEN, gl::GREEN, gl::ONE],
            [gl::ONE, gl::ZERO, gl::BLUE, gl::ALPHA],
            [gl::RED, gl::ALPHA, gl::ZERO, gl::ONE],
        ];
        let formats = [gl::RGBA, gl::LUMINANCE_ALPHA, gl::INTENSITY];
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_BORDER as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, gl::CLAMP_TO_BORDER as i32);
        g.tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &[0.9, 0.3, 0.6, 0.2]);
        for (row, &f) in formats.iter().enumerate() {
            g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&pattern()));
            for (col, s) in swizzles.iter().enumerate() {
                let s = if identity { [gl::RED, gl::GREEN, gl::BLUE, gl::ALPHA] } else { *s };
                if col % 2 == 0 {
                    let v: Vec<f32> = s.iter().map(|&c| c as f32).collect();
                    g.tex_parameter_fv(gl::TEXTURE_2D, SWIZZLE_RGBA, &v);
                } else {
                    for (pname, c) in [SWIZZLE_R, SWIZZLE_G, SWIZZLE_B, SWIZZLE_A].into_iter().zip(s) {
                        g.tex_parameter_i(gl::TEXTURE_2D, pname, c as i32);
                    }
                }
                let (x0, y0) = ((col as u32 * Q) as f32, (row as u32 * Q) as f32);
                g.begin(gl::QUADS);
                for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                    g.tex_coord2f(-0.4 + 1.8 * u, -0.3 + 1.6 * v);
                    g.vertex2f(x0 + u * Q as f32, y0 + v * Q as f32);
                }
                g.end();
            }
        }
    }
}

#[test]
fn texture_swizzle_matches_llvmpipe() {
    judge("tex_formats_swizzle", W, H, Tolerance::DEFAULT, &swizzle_scene(false), &swizzle_scene(true));
}

/// Swizzle and RED/RG state and errors, as values to compare with llvmpipe's.
fn state_run(g: &mut dyn Gl) -> Vec<i64> {
    let mut out: Vec<i64> = Vec::new();
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let get = |g: &mut dyn Gl, out: &mut Vec<i64>, pname: GLenum| {
        out.extend(g.get_tex_parameter_iv(gl::TEXTURE_2D, pname).into_iter().map(i64::from));
        out.push(g.get_error() as i64);
    };
    for pname in [SWIZZLE_R, SWIZZLE_G, SWIZZLE_B, SWIZZLE_A, SWIZZLE_RGBA] {
        get(g, &mut out, pname);
    }
    g.tex_parameter_i(gl::TEXTURE_2D, SWIZZLE_G, gl::ONE as i32);
    out.push(g.get_error() as i64);
    get(g, &mut out, SWIZZLE_RGBA);
    // Not a swizzle source: INVALID_ENUM.
    g.tex_parameter_i(gl::TEXTURE_2D, SWIZZLE_B, gl::LUMINANCE as i32);
    out.push(g.get_error() as i64);
    // glTexParameteri cannot set the four at once.
    g.tex_parameter_i(gl::TEXTURE_2D, SWIZZLE_RGBA, gl::RED as i32);
    out.push(g.get_error() as i64);
    g.tex_parameter_fv(
        gl::TEXTURE_2D,
        SWIZZLE_RGBA,
        &[gl::ALPHA as f32, gl::ZERO as f32, gl::RED as f32, gl::BLUE as f32],
    );
    out.push(g.get_error() as i64);
    get(g, &mut out, SWIZZLE_RGBA);
    get(g, &mut out, SWIZZLE_A);
    // Compiled into display lists.
    let list = g.gen_lists(1);
    g.new_list(list, gl::COMPILE);
    g.tex_parameter_i(gl::TEXTURE_2D, SWIZZLE_R, gl::GREEN as i32);
    g.end_list();
    get(g, &mut out, SWIZZLE_R);
    g.call_list(list);
    get(g, &mut out, SWIZZLE_R);
    // RED/RG images: accepted, with their component sizes.
    for f in [gl::RED, RG, R8, RG8] {
        g.tex_image_2d(gl::TEXTURE_2D, 0, f as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        out.push(g.get_error() as i64);
        for pname in [
            gl::TEXTURE_INTERNAL_FORMAT,
            gl::TEXTURE_RED_SIZE,
            gl::TEXTURE_GREEN_SIZE,
            gl::TEXTURE_BLUE_SIZE,
            gl::TEXTURE_ALPHA_SIZE,
        ] {
            out.push(i64::from(g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, pname)));
        }
    }
    out
}

#[test]
fn swizzle_and_rg_state_equal_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = state_run(&mut ctx);
    teardown(ctx, &log);
    let theirs = state_run(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "ffvk vs llvmpipe");
}

/// GL 1.2's packed types with the formats they go with: (type, its _REV twin, format).
const PACKED: [(GLenum, GLenum, GLenum); 8] = [
    (0x8032, 0x8362, gl::RGB),  // UNSIGNED_BYTE_3_3_2 / 2_3_3_REV
    (0x8363, 0x8364, gl::RGB),  // UNSIGNED_SHORT_5_6_5 / _REV
    (0x8033, 0x8365, gl::RGBA), // UNSIGNED_SHORT_4_4_4_4 / _REV
    (0x8034, 0x8366, gl::BGRA), // UNSIGNED_SHORT_5_5_5_1 / 1_5_5_5_REV
    (0x8035, 0x8367, gl::RGBA), // UNSIGNED_INT_8_8_8_8 / _REV
    (0x8036, 0x8368, gl::BGRA), // UNSIGNED_INT_10_10_10_2 / 2_10_10_10_REV
    (0x8367, 0x8035, gl::BGRA),
    (0x8365, 0x8033, gl::BGRA),
];

/// Bytes per pixel of a packed type.
fn packed_bytes(ty: GLenum) -> usize {
    match ty {
        0x8032 | 0x8362 => 1,
        0x8035..=0x8036 | 0x8367..=0x8368 => 4,
        _ => 2,
    }
}

/// One quad per packed type (each type and then its _REV twin), texture images of 3×3
/// pixels (odd rows: UNPACK_ALIGNMENT pads them) uploaded with glTexImage2D, one row
/// replaced with glTexSubImage2D; `twin` reads every image with the other order (control).
fn packed_scene(twin: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.1, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::TEXTURE_2D);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        for (i, &(ty, rev, format)) in PACKED.iter().enumerate() {
            let n = packed_bytes(ty);
            let row = (3 * n).div_ceil(4) * 4;
            let data: Vec<u8> = (0..row * 3).map(|k| (k * 37 + i * 11) as u8 ^ 0x5a).collect();
            let read_as = if twin { rev } else { ty };
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 3, 3, 0, format, read_as, Some(&data));
            let sub: Vec<u8> = (0..row).map(|k| (k * 91 + 7) as u8).collect();
            g.tex_sub_image_2d(gl::TEXTURE_2D, 0, 0, 1, 3, 1, format, read_as, &sub);
            quad(g, i as u32);
        }
    }
}

#[test]
fn packed_pixel_types_match_llvmpipe() {
    judge("tex_formats_packed", W, H, Tolerance::DEFAULT, &packed_scene(false), &packed_scene(true));
}

/// Packed types' errors (forbidden pairings) and glReadPixels into every packed type, as
/// llvmpipe gives them.
fn packed_run(g: &mut dyn Gl) -> Vec<i64> {
    let mut out: Vec<i64> = Vec::new();
    ortho_window(g, 16, 16);
    g.clear_color(0.8, 0.35, 0.1, 0.6);
    g.clear(gl::COLOR_BUFFER_BIT);
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    for (ty, rev, format) in PACKED {
        for f in [format, gl::RGB, gl::RGBA, gl::BGRA, gl::LUMINANCE] {
            g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, f, ty, Some(&[0u8; 32]));
            out.push(g.get_error() as i64);
        }
        for ty in [ty, rev] {
            let px = g.read_pixels(2, 3, 2, 1, format, ty);
            out.push(g.get_error() as i64);
            // ffvk-ref's buffer may be longer (16 bytes a pixel for pairs it does not size).
            out.extend(px.iter().take(2 * packed_bytes(ty)).map(|&b| i64::from(b)));
        }
    }
    out
}

#[test]
fn packed_pixel_errors_and_reads_equal_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = packed_run(&mut ctx);
    teardown(ctx, &log);
    let theirs = packed_run(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "ffvk vs llvmpipe");
}

/// glTexSubImage2D of odd-sized rectangles under every UNPACK_ALIGNMENT, with row length
/// and skips, in client formats of one to four components (RG and ABGR_EXT included) onto RGB
/// and RGBA textures. `aligned` false is the control: the data read with alignment 1.
fn unpack_scene(aligned: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.1, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::TEXTURE_2D);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        // (client format, UNPACK_ALIGNMENT, UNPACK_ROW_LENGTH, offset, size).
        type Case = (GLenum, i32, i32, (i32, i32), (i32, i32));
        let cases: [Case; 7] = [
            (RG, 2, 0, (3, 1), (5, 3)),
            (gl::ALPHA, 8, 0, (1, 2), (7, 5)),
            (gl::LUMINANCE, 4, 9, (0, 0), (5, 7)),
            (gl::RGB, 8, 0, (2, 2), (5, 5)),
            (gl::LUMINANCE_ALPHA, 8, 7, (4, 1), (3, 6)),
            (gl::BGR, 2, 0, (1, 1), (3, 3)),
            (0x8000, 2, 0, (3, 2), (5, 5)), // GL_ABGR_EXT
        ];
        let base = pattern().repeat(4);
        for (i, &(format, align, row_len, (x, y), (w, h))) in cases.iter().enumerate() {
            let t = g.gen_textures(1)[0];
            g.bind_texture(gl::TEXTURE_2D, t);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
            let internal = if i % 2 == 0 { gl::RGB } else { gl::RGBA };
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 4);
            g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&base));
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, if aligned { align } else { 1 });
            g.pixel_store_i(gl::UNPACK_ROW_LENGTH, row_len);
            g.pixel_store_i(gl::UNPACK_SKIP_PIXELS, 1);
            g.pixel_store_i(gl::UNPACK_SKIP_ROWS, 1);
            let data: Vec<u8> = (0..1024).map(|k: usize| (k * 53 + i * 29) as u8).collect();
            g.tex_sub_image_2d(gl::TEXTURE_2D, 0, x, y, w, h, format, gl::UNSIGNED_BYTE, &data);
            g.pixel_store_i(gl::UNPACK_ROW_LENGTH, 0);
            g.pixel_store_i(gl::UNPACK_SKIP_PIXELS, 0);
            g.pixel_store_i(gl::UNPACK_SKIP_ROWS, 0);
            quad(g, i as u32);
        }
    }
}

#[test]
fn tex_sub_image_unpack_matches_llvmpipe() {
    judge("tex_formats_unpack", W, H, Tolerance::DEFAULT, &unpack_scene(true), &unpack_scene(false));
}
