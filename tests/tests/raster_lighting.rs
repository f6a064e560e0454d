//! glRasterPos processes the raster position as a vertex (GL 2.1 §2.13): lighting gives the
//! raster colour (the front colour, also with two-sided lighting), texgen and the texture
//! matrix give every unit's raster texture coordinates. glWindowPos does neither (§2.13.1:
//! the current colour and texture coordinates as they are). Compared with real GL
//! (llvmpipe): CURRENT_RASTER_COLOR and every unit's CURRENT_RASTER_TEXTURE_COORDS within
//! 1e-4 (relative above 1), and a glBitmap scene after lit raster positions at the project
//! bar.
//!
//! The lit cases keep the modelview at the identity: Mesa lights the raster position with
//! the object-space position against eye-space positional lights (`shade_rastpos` is given
//! `vObj`), which equals GL only there.

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 64;
const H: u32 = 48;

/// The texture units probed (four with texgen, one with only a texture matrix).
const PROBED: u32 = 5;

/// Name, values: the raster colour and each probed unit's raster coordinates, the
/// validity and the error after the queries.
type Seen = Vec<(String, Vec<f32>)>;

fn observe(g: &mut dyn Gl, what: &str, out: &mut Seen) {
    out.push((format!("{what} error"), vec![g.get_error() as f32]));
    out.push((format!("{what} COLOR"), g.get_float_v(gl::CURRENT_RASTER_COLOR)));
    out.push((format!("{what} VALID"), g.get_float_v(gl::CURRENT_RASTER_POSITION_VALID)));
    for u in 0..PROBED {
        g.active_texture(gl::TEXTURE0 + u);
        out.push((format!("{what} TEX{u}"), g.get_float_v(gl::CURRENT_RASTER_TEXTURE_COORDS)));
    }
    g.active_texture(gl::TEXTURE0);
    out.push((format!("{what} query error"), vec![g.get_error() as f32]));
}

/// Runs `program` on ffvk (under validation) and on llvmpipe and compares what it saw.
fn same_values(program: &dyn Fn(&mut dyn Gl, &mut Seen)) {
    let (mut ctx, log) = validated_context(W, H);
    let mut real = ref_gl(W, H);
    let mut theirs = Seen::new();
    program(&mut real, &mut theirs);
    let mut ours = Seen::new();
    program(&mut ctx, &mut ours);
    ctx.finish();
    teardown(ctx, &log);
    assert_eq!(ours.len(), theirs.len());
    let mut bad = Vec::new();
    for ((name, a), (_, b)) in ours.iter().zip(&theirs) {
        let close = a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-4 * y.abs().max(1.0));
        if !close {
            bad.push(format!("{name}: ffvk {a:?}, llvmpipe {b:?}"));
        }
    }
    assert!(bad.is_empty(), "{} differences:\n{}", bad.len(), bad.join("\n"));
}

/// A perspective view, identity modelview, light 0 directional and light 1 a positional
/// attenuated spot aimed near the raster positions; a material with specular and emission.
fn lights(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.frustum(-0.5, 0.5, -0.375, 0.375, 1.0, 10.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 0.5, 1.0, 0.0]);
    g.light_fv(gl::LIGHT0, gl::AMBIENT, &[0.1, 0.05, 0.02, 1.0]);
    g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[0.6, 0.5, 0.4, 1.0]);
    g.light_fv(gl::LIGHT0, gl::SPECULAR, &[0.5, 0.5, 0.6, 1.0]);
    g.enable(gl::LIGHT1);
    g.light_fv(gl::LIGHT1, gl::POSITION, &[0.5, 0.2, 1.0, 1.0]);
    g.light_fv(gl::LIGHT1, gl::SPOT_DIRECTION, &[-0.4, -0.3, -4.0]);
    g.light_f(gl::LIGHT1, gl::SPOT_CUTOFF, 30.0);
    g.light_f(gl::LIGHT1, gl::SPOT_EXPONENT, 4.0);
    g.light_f(gl::LIGHT1, gl::LINEAR_ATTENUATION, 0.1);
    g.light_f(gl::LIGHT1, gl::QUADRATIC_ATTENUATION, 0.02);
    g.light_fv(gl::LIGHT1, gl::AMBIENT, &[0.05, 0.1, 0.05, 1.0]);
    g.light_fv(gl::LIGHT1, gl::DIFFUSE, &[0.2, 0.7, 0.9, 1.0]);
    g.light_fv(gl::LIGHT1, gl::SPECULAR, &[0.8, 0.6, 0.3, 1.0]);
    g.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &[0.15, 0.1, 0.2, 1.0]);
    g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.7, 0.6, 0.5, 1.0]);
    g.material_fv(gl::FRONT_AND_BACK, gl::EMISSION, &[0.05, 0.0, 0.1, 1.0]);
    g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 12.0);
    g.material_fv(gl::BACK, gl::DIFFUSE, &[0.9, 0.1, 0.1, 0.5]);
}

/// Lighting on: colour material off and on, two-sided off and on, local viewer, separate
/// specular, a back-facing normal; each at two raster positions.
#[test]
fn raster_pos_lighting_matches_llvmpipe() {
    same_values(&|g, out| {
        lights(g);
        g.color4f(0.8, 0.4, 0.3, 0.7);
        let n = [0.2f32, 0.3, 1.0];
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        g.normal3f(n[0] / l, n[1] / l, n[2] / l);
        let at = |g: &mut dyn Gl, out: &mut Seen, what: &str| {
            g.raster_pos3f(0.1, -0.1, -3.0);
            observe(g, &format!("{what} A"), out);
            g.raster_pos4f(-0.3, 0.2, -2.0, 1.0);
            observe(g, &format!("{what} B"), out);
        };
        at(g, out, "plain");
        g.enable(gl::COLOR_MATERIAL);
        g.color_material(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE);
        g.color4f(0.3, 0.9, 0.5, 0.6);
        at(g, out, "color material");
        g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1);
        at(g, out, "two-sided");
        g.normal3f(-n[0] / l, -n[1] / l, -n[2] / l);
        at(g, out, "two-sided back normal");
        g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 0);
        at(g, out, "back normal");
        g.normal3f(n[0] / l, n[1] / l, n[2] / l);
        g.light_model_i(gl::LIGHT_MODEL_LOCAL_VIEWER, 1);
        at(g, out, "local viewer");
        g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32);
        at(g, out, "separate specular");
        g.color_material(gl::FRONT, gl::SPECULAR);
        g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SINGLE_COLOR as i32);
        at(g, out, "specular colour material");
        g.disable(gl::LIGHTING);
        at(g, out, "lighting off");
    });
}

/// Texgen on S, T and R of four units (OBJECT_LINEAR, EYE_LINEAR, SPHERE_MAP with
/// REFLECTION_MAP, NORMAL_MAP with REFLECTION_MAP) under a translated modelview, each unit
/// with its own texture matrix, and a fifth unit with only a matrix; then the linear modes
/// under a rotated one. (Mesa's glRasterPos feeds the object-space normal to SPHERE_MAP,
/// REFLECTION_MAP and NORMAL_MAP when lighting is off, measured: GL and Mesa's vertices use
/// the eye normal, so the normal modes are compared where the two are equal.)
#[test]
fn raster_pos_texgen_matches_llvmpipe() {
    same_values(&|g, out| {
        g.viewport(0, 0, W as i32, H as i32);
        g.matrix_mode(gl::PROJECTION);
        g.load_identity();
        g.frustum(-0.5, 0.5, -0.375, 0.375, 1.0, 10.0);
        g.matrix_mode(gl::MODELVIEW);
        g.load_identity();
        g.translate_f(0.1, 0.2, -4.0);
        let n = [0.3f32, -0.4, 0.8];
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        g.normal3f(n[0] / l, n[1] / l, n[2] / l);
        let modes: [[u32; 3]; 4] = [
            [gl::OBJECT_LINEAR; 3],
            [gl::EYE_LINEAR; 3],
            [gl::SPHERE_MAP, gl::SPHERE_MAP, gl::REFLECTION_MAP],
            [gl::NORMAL_MAP, gl::REFLECTION_MAP, gl::NORMAL_MAP],
        ];
        for u in 0..PROBED {
            g.active_texture(gl::TEXTURE0 + u);
            g.multi_tex_coord4f(gl::TEXTURE0 + u, 0.25 * u as f32, 0.5, -0.75, 1.0);
            g.matrix_mode(gl::TEXTURE);
            g.load_identity();
            g.translate_f(0.1 * u as f32, -0.2, 0.3);
            g.rotate_f(20.0 + 10.0 * u as f32, 0.0, 0.0, 1.0);
            g.scale_f(1.5, 0.5 + 0.25 * u as f32, 2.0);
            g.matrix_mode(gl::MODELVIEW);
            let Some(m) = modes.get(u as usize) else { continue };
            for (i, (coord, cap)) in
                [(gl::S, gl::TEXTURE_GEN_S), (gl::T, gl::TEXTURE_GEN_T), (gl::R, gl::TEXTURE_GEN_R)]
                    .into_iter()
                    .enumerate()
            {
                let f = i as f32 + u as f32;
                g.tex_gen_i(coord, gl::TEXTURE_GEN_MODE, m[i] as i32);
                g.tex_gen_fv(coord, gl::OBJECT_PLANE, &[0.5 + f, -0.25, 0.1 * f, 0.3]);
                g.tex_gen_fv(coord, gl::EYE_PLANE, &[-0.2, 0.4 + 0.1 * f, 0.25, 0.6 - f]);
                g.enable(cap);
            }
        }
        g.active_texture(gl::TEXTURE0);
        g.raster_pos3f(0.2, -0.1, 0.3);
        observe(g, "A", out);
        g.raster_pos4f(-0.4, 0.3, 0.1, 1.5);
        observe(g, "B", out);
        // Q too on unit 1 (EYE_LINEAR), then T off on unit 0: the current T is used.
        g.active_texture(gl::TEXTURE1);
        g.tex_gen_i(gl::Q, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
        g.tex_gen_fv(gl::Q, gl::EYE_PLANE, &[0.1, 0.2, 0.3, 1.5]);
        g.enable(gl::TEXTURE_GEN_Q);
        g.active_texture(gl::TEXTURE0);
        g.disable(gl::TEXTURE_GEN_T);
        g.raster_pos3f(0.2, -0.1, 0.3);
        observe(g, "C", out);
        // The linear modes under a rotation too (the eye planes keep their eye-space values).
        for u in 2..4 {
            g.active_texture(gl::TEXTURE0 + u);
            for coord in [gl::S, gl::T, gl::R] {
                g.tex_gen_i(
                    coord,
                    gl::TEXTURE_GEN_MODE,
                    if u == 2 { gl::OBJECT_LINEAR } else { gl::EYE_LINEAR } as i32,
                );
            }
        }
        g.active_texture(gl::TEXTURE0);
        g.rotate_f(30.0, 0.3, 1.0, 0.2);
        g.raster_pos3f(0.2, -0.1, 0.3);
        observe(g, "D rotated", out);
        g.raster_pos4f(-0.4, 0.3, 0.1, 1.5);
        observe(g, "E rotated", out);
    });
}

/// glWindowPos neither lights nor generates: the raster colour is the current colour
/// (clamped) and the coordinates are the current ones, without the texture matrix.
#[test]
fn window_pos_does_not_light_or_generate() {
    same_values(&|g, out| {
        lights(g);
        g.normal3f(0.0, 0.0, 1.0);
        g.color4f(1.5, 0.25, -0.5, 0.75);
        g.multi_tex_coord4f(gl::TEXTURE1, 0.3, 0.6, 0.9, 1.0);
        g.active_texture(gl::TEXTURE1);
        g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        g.enable(gl::TEXTURE_GEN_S);
        g.matrix_mode(gl::TEXTURE);
        g.scale_f(2.0, 3.0, 4.0);
        g.matrix_mode(gl::MODELVIEW);
        g.active_texture(gl::TEXTURE0);
        g.window_pos2i(10, 12);
        observe(g, "WindowPos2i", out);
        g.window_pos3f(5.5, 7.25, 0.5);
        observe(g, "WindowPos3f", out);
        g.raster_pos3f(0.0, 0.0, -3.0);
        observe(g, "RasterPos after", out);
    });
}

/// A glRasterPos compiled into a display list lights and generates with the state at
/// glCallList, not at compilation.
#[test]
fn listed_raster_pos_uses_the_state_at_execution() {
    same_values(&|g, out| {
        lights(g);
        g.normal3f(0.0, 0.0, 1.0);
        g.color4f(0.2, 0.2, 0.2, 1.0);
        let list = g.gen_lists(1);
        g.new_list(list, gl::COMPILE);
        g.raster_pos3f(0.1, -0.1, -3.0);
        g.end_list();
        g.enable(gl::COLOR_MATERIAL);
        g.color4f(0.9, 0.6, 0.1, 1.0);
        g.normal3f(0.0, 0.6, 0.8);
        g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[0.9, 0.9, 0.2, 1.0]);
        g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
        g.enable(gl::TEXTURE_GEN_S);
        g.call_list(list);
        observe(g, "CallList lit", out);
        g.disable(gl::LIGHTING);
        g.call_list(list);
        observe(g, "CallList unlit", out);
    });
}

/// glBitmap after lit raster positions draws in the lit raster colour. Control: the same
/// bitmaps with lighting off (the current colours).
#[test]
fn bitmap_after_lit_raster_pos() {
    let s = |lit: bool| {
        move |g: &mut dyn Gl| {
            g.clear_color(0.1, 0.15, 0.3, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            lights(g);
            if !lit {
                g.disable(gl::LIGHTING);
            }
            g.enable(gl::COLOR_MATERIAL);
            let bits = [0xF0u8, 0x3C, 0xFF, 0x81].repeat(16);
            for (i, (x, y)) in
                [(-0.9f32, -0.6f32), (-0.2, -0.5), (0.5, -0.6), (-0.6, 0.3), (0.3, 0.4)].into_iter().enumerate()
            {
                let f = i as f32 / 4.0;
                g.color4f(0.9 - 0.5 * f, 0.3 + 0.6 * f, 0.5, 1.0);
                g.normal3f(0.6 * (f - 0.5), 0.8 * (0.5 - f), 0.8);
                g.raster_pos3f(x * 3.0, y * 2.0, -3.0);
                g.bitmap(16, 16, 0.0, 0.0, 0.0, 0.0, Some(&bits));
            }
        }
    };
    judge("bitmap_after_lit_raster_pos", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}
