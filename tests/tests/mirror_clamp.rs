//! EXT_texture_mirror_clamp against real GL (llvmpipe): MIRROR_CLAMP_EXT,
//! MIRROR_CLAMP_TO_EDGE_EXT and MIRROR_CLAMP_TO_BORDER_EXT on S and T, with NEAREST and
//! LINEAR filters and a border colour, on quads whose coordinates run from −1.6 to 1.6
//! (mirror, edge and clamp regions all show); the wrap state and its errors as llvmpipe's.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const Q: u32 = 40;
const W: u32 = Q * 4;
const H: u32 = Q * 2;

const MODES: [GLenum; 3] = [gl::MIRROR_CLAMP_EXT, gl::MIRROR_CLAMP_TO_EDGE_EXT, gl::MIRROR_CLAMP_TO_BORDER_EXT];

/// A 4×4 texture of distinct colours.
fn texture(g: &mut dyn Gl) {
    let mut data = Vec::new();
    for y in 0..4u8 {
        for x in 0..4u8 {
            data.extend_from_slice(&[40 + x * 60, 30 + y * 70, 200 - x * 20 - y * 30, 255]);
        }
    }
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
    g.tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &[1.0, 0.0, 1.0, 1.0]);
    g.enable(gl::TEXTURE_2D);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
}

/// Quad `i` of the grid with coordinates −1.6…1.6 (−0.7…2.3 in T, off-centre).
fn quad(g: &mut dyn Gl, i: u32) {
    let (x0, y0) = ((i % 4 * Q) as f32, (i / 4 * Q) as f32);
    g.begin(gl::QUADS);
    for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(-1.6 + 3.2 * u, -0.7 + 3.0 * v);
        g.vertex2f(x0 + u * Q as f32, y0 + v * Q as f32);
    }
    g.end();
}

/// Row 0 NEAREST, row 1 LINEAR; columns: each mode on both axes, then S and T mixed.
fn scene(replace: Option<GLenum>) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.1, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        texture(g);
        for i in 0..8u32 {
            let f = if i < 4 { gl::NEAREST } else { gl::LINEAR };
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, f as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, f as i32);
            let c = (i % 4) as usize;
            let (s, t) = if c < 3 { (MODES[c], MODES[c]) } else { (MODES[0], MODES[2]) };
            let (s, t) = replace.map_or((s, t), |r| (r, r));
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, s as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_T, t as i32);
            quad(g, i);
        }
    }
}

#[test]
fn mirror_clamp_modes_match_llvmpipe() {
    // The control: how ffvk drew these modes before (REPEAT).
    judge("mirror_clamp", W, H, Tolerance::DEFAULT, &scene(None), &scene(Some(gl::REPEAT)));
}

#[test]
fn mirror_clamp_is_not_mirrored_repeat() {
    judge("mirror_clamp_vs_mirrored", W, H, Tolerance::DEFAULT, &scene(None), &scene(Some(gl::MIRRORED_REPEAT)));
}

#[test]
fn mirror_clamp_state_and_errors_equal_llvmpipe() {
    let run = |g: &mut dyn Gl| {
        let mut out = Vec::new();
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        for (pname, v) in [
            (gl::TEXTURE_WRAP_S, gl::MIRROR_CLAMP_EXT),
            (gl::TEXTURE_WRAP_T, gl::MIRROR_CLAMP_TO_EDGE_EXT),
            (gl::TEXTURE_WRAP_R, gl::MIRROR_CLAMP_TO_BORDER_EXT),
            (gl::TEXTURE_WRAP_S, gl::MIRROR_CLAMP_EXT + 100),
            (gl::TEXTURE_MIN_FILTER, gl::MIRROR_CLAMP_EXT),
        ] {
            g.tex_parameter_i(gl::TEXTURE_2D, pname, v as i32);
            out.push(g.get_error());
        }
        let cube = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_CUBE_MAP, cube);
        g.tex_parameter_f(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_WRAP_S, gl::MIRROR_CLAMP_TO_BORDER_EXT as f32);
        out.push(g.get_error());
        out
    };
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "ffvk vs llvmpipe errors");
}
