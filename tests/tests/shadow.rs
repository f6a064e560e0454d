//! Sampled depth textures (ARB_depth_texture) against real GL (llvmpipe): a DEPTH_COMPONENT
//! ramp uploaded with glTexImage2D and shown in each DEPTH_TEXTURE_MODE (LUMINANCE,
//! INTENSITY, ALPHA) under MODULATE and blending, so every channel of the expansion shows;
//! the depth parameters' state and errors as llvmpipe's.

use ffvk::{gl, Gl};
use ffvk_gl::shadow::{COMPARE_R_TO_TEXTURE, DEPTH_TEXTURE_MODE, TEXTURE_COMPARE_FUNC, TEXTURE_COMPARE_MODE};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const Q: u32 = 48;
const W: u32 = Q * 3;
const H: u32 = Q * 2;

/// An 8×2 depth ramp (FLOAT row 0 rising, row 1 falling) in DEPTH_COMPONENT`internal`.
fn depth_texture(g: &mut dyn Gl, internal: GLenum) {
    let mut data = Vec::new();
    for y in 0..2 {
        for x in 0..8 {
            let d = if y == 0 { x as f32 / 7.0 } else { 1.0 - x as f32 / 9.0 };
            data.extend_from_slice(&d.to_ne_bytes());
        }
    }
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.tex_image_2d(gl::TEXTURE_2D, 0, internal as i32, 8, 2, 0, gl::DEPTH_COMPONENT, gl::FLOAT, Some(&data));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.enable(gl::TEXTURE_2D);
}

fn quad(g: &mut dyn Gl, i: u32) {
    let (x0, y0) = ((i % 3 * Q) as f32, (i / 3 * Q) as f32);
    g.begin(gl::QUADS);
    for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.tex_coord2f(u, v);
        g.vertex2f(x0 + u * Q as f32, y0 + v * Q as f32);
    }
    g.end();
}

/// Columns: LUMINANCE, INTENSITY, ALPHA; row 0 DEPTH_COMPONENT24, row 1 DEPTH_COMPONENT16.
/// `modes` None keeps the initial mode (the control).
fn scene(modes: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.2, 0.6, 0.9, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::BLEND);
        g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.color4f(1.0, 0.5, 0.25, 0.9);
        for (row, internal) in [gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT16].into_iter().enumerate() {
            depth_texture(g, internal);
            for (c, mode) in [gl::LUMINANCE, gl::INTENSITY, gl::ALPHA].into_iter().enumerate() {
                if modes {
                    g.tex_parameter_i(gl::TEXTURE_2D, DEPTH_TEXTURE_MODE, mode as i32);
                }
                quad(g, row as u32 * 3 + c as u32);
            }
        }
    }
}

#[test]
fn depth_texture_modes_match_llvmpipe() {
    judge("depth_texture_modes", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

const CQ: u32 = 32;

/// Compare scene: columns NEVER … ALWAYS; row 0 NEAREST in LUMINANCE, row 1 LINEAR
/// (percentage-closer) in ALPHA over a blended background. R runs 0.05 … 0.95 up each
/// quad (projected: q = 2 with every coordinate doubled). `compare` false: the control.
fn compare_scene(compare: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, CQ * 8, CQ * 2);
        g.clear_color(0.2, 0.6, 0.9, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.enable(gl::BLEND);
        g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.color4f(1.0, 0.7, 0.4, 1.0);
        depth_texture(g, gl::DEPTH_COMPONENT24);
        if compare {
            g.tex_parameter_i(gl::TEXTURE_2D, TEXTURE_COMPARE_MODE, COMPARE_R_TO_TEXTURE as i32);
        }
        for row in 0..2u32 {
            let (f, mode) = if row == 0 { (gl::NEAREST, gl::LUMINANCE) } else { (gl::LINEAR, gl::ALPHA) };
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, f as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, f as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, DEPTH_TEXTURE_MODE, mode as i32);
            for c in 0..8u32 {
                g.tex_parameter_i(gl::TEXTURE_2D, TEXTURE_COMPARE_FUNC, (gl::NEVER + c) as i32);
                let (x0, y0) = ((c * CQ) as f32, (row * CQ) as f32);
                g.begin(gl::QUADS);
                for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                    g.tex_coord4f(2.0 * u, 2.0 * v, 2.0 * (0.05 + 0.9 * v), 2.0);
                    g.vertex2f(x0 + u * CQ as f32, y0 + v * CQ as f32);
                }
                g.end();
            }
        }
    }
}

#[test]
fn compare_functions_match_llvmpipe() {
    judge("shadow_compare", CQ * 8, CQ * 2, Tolerance::DEFAULT, &compare_scene(true), &compare_scene(false));
}

const SM: u32 = 64;

/// Shadow mapping as GL 1.4 programs do it: an occluder's depth rendered, copied with
/// glCopyTexImage2D(DEPTH_COMPONENT24), then a receiver drawn with texgen EYE_LINEAR on
/// s, t, r, q and the comparison on (left half NEAREST, right half LINEAR). `compare`
/// false: the control (the depth shown as luminance).
fn shadow_map_scene(compare: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, SM, SM);
        g.clear_color(0.0, 0.0, 0.0, 1.0);
        g.clear_depth(1.0);
        g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        g.enable(gl::DEPTH_TEST);
        g.begin(gl::TRIANGLES);
        for (x, y, z) in [(6.0f32, 8.0f32, 0.6f32), (58.0, 14.0, -0.2), (30.0, 60.0, 0.1)] {
            g.vertex3f(x, y, z);
        }
        g.end();
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.copy_tex_image_2d(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT24, 0, 0, SM as i32, SM as i32, 0);
        g.disable(gl::DEPTH_TEST);
        g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        if compare {
            g.tex_parameter_i(gl::TEXTURE_2D, TEXTURE_COMPARE_MODE, COMPARE_R_TO_TEXTURE as i32);
        }
        let inv = 1.0 / SM as f32;
        for (c, plane) in [
            (gl::S, [inv, 0.0, 0.0, 0.0]),
            (gl::T, [0.0, inv, 0.0, 0.0]),
            (gl::R, [0.3 * inv, 0.3 * inv, 0.0, 0.25]),
            (gl::Q, [0.0, 0.0, 0.0, 1.0]),
        ] {
            g.tex_gen_i(c, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
            g.tex_gen_fv(c, gl::EYE_PLANE, &plane);
        }
        for c in [gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::TEXTURE_GEN_R, gl::TEXTURE_GEN_Q] {
            g.enable(c);
        }
        g.enable(gl::TEXTURE_2D);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.color4f(0.9, 0.8, 0.3, 1.0);
        let half = (SM / 2) as f32;
        for (i, f) in [gl::NEAREST, gl::LINEAR].into_iter().enumerate() {
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, f as i32);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, f as i32);
            let x0 = i as f32 * half;
            g.rect_f(x0, 0.0, x0 + half, SM as f32);
        }
    }
}

#[test]
fn shadow_map_from_copied_depth_matches_llvmpipe() {
    judge("shadow_map", SM, SM, Tolerance::DEFAULT, &shadow_map_scene(true), &shadow_map_scene(false));
}

#[test]
fn depth_parameters_state_and_errors_equal_llvmpipe() {
    let run = |g: &mut dyn Gl| {
        let mut out = Vec::new();
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        let get = |g: &mut dyn Gl, out: &mut Vec<i64>| {
            for p in [DEPTH_TEXTURE_MODE, TEXTURE_COMPARE_MODE, TEXTURE_COMPARE_FUNC] {
                out.push(g.get_tex_parameter_iv(gl::TEXTURE_2D, p).first().copied().unwrap_or(-1) as i64);
            }
            out.push(g.get_error() as i64);
        };
        get(g, &mut out);
        for (pname, v) in [
            (DEPTH_TEXTURE_MODE, gl::INTENSITY),
            (DEPTH_TEXTURE_MODE, gl::ALPHA),
            (DEPTH_TEXTURE_MODE, gl::RGBA),
            (TEXTURE_COMPARE_MODE, COMPARE_R_TO_TEXTURE),
            (TEXTURE_COMPARE_MODE, gl::LEQUAL),
            (TEXTURE_COMPARE_FUNC, gl::GREATER),
            (TEXTURE_COMPARE_FUNC, gl::NEVER),
            (TEXTURE_COMPARE_FUNC, gl::LUMINANCE),
        ] {
            g.tex_parameter_i(gl::TEXTURE_2D, pname, v as i32);
            out.push(g.get_error() as i64);
            get(g, &mut out);
        }
        // TEXTURE_BIT saves and restores the bound object's depth parameters.
        g.push_attrib(gl::TEXTURE_BIT);
        g.tex_parameter_i(gl::TEXTURE_2D, DEPTH_TEXTURE_MODE, gl::LUMINANCE as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, TEXTURE_COMPARE_MODE, gl::NONE as i32);
        g.pop_attrib();
        get(g, &mut out);
        // Depth images: formats and types with data. (Depth cube maps are left out: GL 2.1
        // refuses them, llvmpipe's context, also GL 3.0, takes them.)
        let d = [0u8; 64];
        for (target, internal, format, ty) in [
            (gl::TEXTURE_2D, gl::DEPTH_COMPONENT, gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT),
            (gl::TEXTURE_2D, gl::DEPTH_COMPONENT32, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT),
            (gl::TEXTURE_2D, gl::DEPTH_COMPONENT16, gl::RGBA, gl::UNSIGNED_BYTE),
            (gl::TEXTURE_2D, gl::RGBA, gl::DEPTH_COMPONENT, gl::FLOAT),
        ] {
            g.tex_image_2d(target, 0, internal as i32, 2, 2, 0, format, ty, Some(&d));
            out.push(g.get_error() as i64);
        }
        g.tex_image_2d(
            gl::TEXTURE_2D,
            0,
            gl::DEPTH_COMPONENT24 as i32,
            2,
            2,
            0,
            gl::DEPTH_COMPONENT,
            gl::FLOAT,
            Some(&d),
        );
        out.push(g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_INTERNAL_FORMAT) as i64);
        out.push(g.get_error() as i64);
        // A depth proxy fits like a colour one.
        g.tex_image_2d(
            gl::PROXY_TEXTURE_2D,
            0,
            gl::DEPTH_COMPONENT24 as i32,
            64,
            32,
            0,
            gl::DEPTH_COMPONENT,
            gl::FLOAT,
            None,
        );
        out.push(g.get_error() as i64);
        for p in [gl::TEXTURE_WIDTH, gl::TEXTURE_HEIGHT, gl::TEXTURE_INTERNAL_FORMAT] {
            out.push(g.get_tex_level_parameter_i(gl::PROXY_TEXTURE_2D, 0, p) as i64);
        }
        // Compiled into a display list: the parameter applies when the list runs.
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        g.tex_parameter_i(gl::TEXTURE_2D, DEPTH_TEXTURE_MODE, gl::ALPHA as i32);
        g.end_list();
        g.tex_parameter_i(gl::TEXTURE_2D, DEPTH_TEXTURE_MODE, gl::LUMINANCE as i32);
        get(g, &mut out);
        g.call_list(l);
        get(g, &mut out);
        out
    };
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs, "ffvk vs llvmpipe");
}

/// The comparison set on a sampler object instead of the texture (GL 3.3 table 6.18: compare
/// mode and function are sampler state): the texture compares nothing, the bound sampler
/// compares with each function and filters LINEAR; the control binds no sampler.
fn sampler_compare_scene(sampler: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, CQ * 8, CQ);
        g.clear_color(0.2, 0.6, 0.9, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.color4f(1.0, 0.7, 0.4, 1.0);
        depth_texture(g, gl::DEPTH_COMPONENT24);
        let s = g.gen_samplers(1)[0];
        g.sampler_parameter_i(s, TEXTURE_COMPARE_MODE, COMPARE_R_TO_TEXTURE as i32);
        g.sampler_parameter_i(s, gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32);
        g.sampler_parameter_i(s, gl::TEXTURE_MAG_FILTER, gl::LINEAR as i32);
        if sampler {
            g.bind_sampler(0, s);
        }
        for c in 0..8u32 {
            g.sampler_parameter_i(s, TEXTURE_COMPARE_FUNC, (gl::NEVER + c) as i32);
            let x0 = (c * CQ) as f32;
            g.begin(gl::QUADS);
            for (u, v) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                g.tex_coord4f(u, v, 0.05 + 0.9 * v, 1.0);
                g.vertex2f(x0 + u * CQ as f32, v * CQ as f32);
            }
            g.end();
        }
        g.bind_sampler(0, 0);
    }
}

#[test]
fn sampler_object_comparison_matches_llvmpipe() {
    judge(
        "shadow_sampler_compare",
        CQ * 8,
        CQ,
        Tolerance::DEFAULT,
        &sampler_compare_scene(true),
        &sampler_compare_scene(false),
    );
}
