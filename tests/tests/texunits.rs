//! GL 2.0's texture units beyond the fixed-function ones, against real GL (llvmpipe):
//! GL_MAX_TEXTURE_UNITS (8) fixed-function units with environments, texgen and matrices,
//! GL_MAX_TEXTURE_COORDS (8) coordinate sets, and GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS
//! image units that hold texture bindings only. Each unit's calls, errors and queries
//! are compared call by call (piglit's texunits and gl-2.0-texture-units found them), and
//! a texture bound on an image unit beyond the eighth leaves fixed-function drawing alone.

use ffvk::{gl, Gl};
use ffvk_tests::*;

/// The units probed: the fixed-function ones' edge, image units and the combined limit's edge.
const UNITS: [u32; 9] = [0, 7, 8, 9, 31, 32, 100, 191, 192];

/// Records glGetError after `what`.
fn err(g: &mut dyn Gl, out: &mut Vec<String>, what: &str) {
    let e = g.get_error();
    note(out, format!("{what}: error {e:#06x}"));
}

/// Appends to the transcript (and prints it at once with TEXUNITS_PRINT set).
fn note(out: &mut Vec<String>, s: String) {
    if std::env::var_os("TEXUNITS_PRINT").is_some() {
        eprintln!("{s}");
    }
    out.push(s);
}

/// A query's value and error (a failing query's output is not compared: GL leaves it alone).
fn q(g: &mut dyn Gl, out: &mut Vec<String>, what: &str, v: impl std::fmt::Debug) {
    let e = g.get_error();
    if e == gl::NO_ERROR {
        note(out, format!("{what} = {v:?}"));
    } else {
        note(out, format!("{what}: error {e:#06x}"));
    }
}

/// The same program on either implementation, as a transcript.
fn transcript(g: &mut dyn Gl) -> Vec<String> {
    let mut out = Vec::new();
    for p in [
        gl::MAX_TEXTURE_UNITS,
        gl::MAX_TEXTURE_COORDS,
        gl::MAX_TEXTURE_IMAGE_UNITS,
        gl::MAX_COMBINED_TEXTURE_IMAGE_UNITS,
        gl::MAX_VERTEX_TEXTURE_IMAGE_UNITS,
    ] {
        let v = g.get_integer_v(p);
        q(g, &mut out, &format!("limit {p:#x}"), v);
    }
    let names = g.gen_textures(UNITS.len() as i32 * 3);
    for (i, &u) in UNITS.iter().enumerate() {
        let unit = gl::TEXTURE0 + u;
        note(&mut out, format!("--- unit {u}"));
        g.active_texture(unit);
        err(g, &mut out, "ActiveTexture");
        let v = g.get_integer_v(gl::ACTIVE_TEXTURE);
        q(g, &mut out, "ACTIVE_TEXTURE", v);
        g.bind_texture(gl::TEXTURE_2D, names[3 * i]);
        err(g, &mut out, "BindTexture 2D");
        g.bind_texture(gl::TEXTURE_CUBE_MAP, names[3 * i + 1]);
        err(g, &mut out, "BindTexture CUBE");
        g.bind_texture(gl::TEXTURE_1D, names[3 * i + 2]);
        err(g, &mut out, "BindTexture 1D");
        for (n, p) in [
            ("BINDING_2D", gl::TEXTURE_BINDING_2D),
            ("BINDING_CUBE", gl::TEXTURE_BINDING_CUBE_MAP),
            ("BINDING_1D", gl::TEXTURE_BINDING_1D),
            ("BINDING_3D", gl::TEXTURE_BINDING_3D),
            ("BINDING_RECT", gl::TEXTURE_BINDING_RECTANGLE),
        ] {
            let v = g.get_integer_v(p);
            q(g, &mut out, n, v);
        }
        // Parameters belong to the bound object, on every image unit.
        g.tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &[0.25, 0.5, u as f32 / 256.0, 1.0]);
        err(g, &mut out, "TexParameter BORDER_COLOR");
        let v = g.get_tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR);
        q(g, &mut out, "GetTexParameter BORDER_COLOR", v);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[200; 16]));
        err(g, &mut out, "TexImage2D");
        let v = g.get_tex_level_parameter_i(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH);
        q(g, &mut out, "TEXTURE_WIDTH", v);
        // Fixed-function state of the unit.
        g.enable(gl::TEXTURE_2D);
        err(g, &mut out, "Enable TEXTURE_2D");
        let v = g.is_enabled(gl::TEXTURE_2D);
        q(g, &mut out, "IsEnabled TEXTURE_2D", v);
        g.disable(gl::TEXTURE_2D);
        err(g, &mut out, "Disable TEXTURE_2D");
        g.enable(gl::TEXTURE_GEN_S);
        err(g, &mut out, "Enable TEXTURE_GEN_S");
        let v = g.is_enabled(gl::TEXTURE_GEN_S);
        q(g, &mut out, "IsEnabled TEXTURE_GEN_S", v);
        g.disable(gl::TEXTURE_GEN_S);
        err(g, &mut out, "Disable TEXTURE_GEN_S");
        g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        err(g, &mut out, "TexGen MODE");
        let v = g.get_tex_gen_iv(gl::S, gl::TEXTURE_GEN_MODE);
        q(g, &mut out, "GetTexGen MODE", v);
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::ADD as i32);
        err(g, &mut out, "TexEnv MODE");
        let v = g.get_tex_env_iv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE);
        q(g, &mut out, "GetTexEnv MODE", v);
        g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.5, 0.25, 0.125, 1.0]);
        err(g, &mut out, "TexEnv COLOR");
        let v = g.get_tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR);
        q(g, &mut out, "GetTexEnv COLOR", v);
        g.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, 1.5);
        err(g, &mut out, "TexEnv LOD_BIAS");
        let v = g.get_tex_env_fv(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS);
        q(g, &mut out, "GetTexEnv LOD_BIAS", v);
        g.tex_env_i(gl::POINT_SPRITE, gl::COORD_REPLACE, 1);
        err(g, &mut out, "TexEnv COORD_REPLACE");
        let v = g.get_tex_env_iv(gl::POINT_SPRITE, gl::COORD_REPLACE);
        q(g, &mut out, "GetTexEnv COORD_REPLACE", v);
        g.tex_env_i(gl::POINT_SPRITE, gl::COORD_REPLACE, 0);
        err(g, &mut out, "TexEnv COORD_REPLACE off");
        // Matrices and coordinates. Mesa takes glMatrixMode(TEXTURE) on every unit, and its
        // matrix calls there write a stack array of 32 (crashing past it): the matrix
        // calls on units without coordinates are ffvk's own test below.
        g.matrix_mode(gl::TEXTURE);
        err(g, &mut out, "MatrixMode TEXTURE");
        if (u as usize) < 8 {
            g.load_matrix_f(&[2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 2.0, 0.0, u as f32, 0.0, 0.0, 1.0]);
            err(g, &mut out, "LoadMatrix");
            g.push_matrix();
            err(g, &mut out, "PushMatrix");
        }
        let v = g.get_float_v(gl::TEXTURE_MATRIX);
        q(g, &mut out, "TEXTURE_MATRIX", v);
        let v = g.get_integer_v(gl::TEXTURE_STACK_DEPTH);
        q(g, &mut out, "TEXTURE_STACK_DEPTH", v);
        if (u as usize) < 8 {
            g.pop_matrix();
            err(g, &mut out, "PopMatrix");
            g.load_identity();
        }
        g.matrix_mode(gl::MODELVIEW);
        err(g, &mut out, "MatrixMode MODELVIEW");
        g.multi_tex_coord4f(unit, 0.5, 0.25, u as f32, 1.0);
        err(g, &mut out, "MultiTexCoord4f");
        let v = g.get_float_v(gl::CURRENT_TEXTURE_COORDS);
        q(g, &mut out, "CURRENT_TEXTURE_COORDS", v);
        g.raster_pos3f(0.0, 0.0, 0.0);
        let v = g.get_float_v(gl::CURRENT_RASTER_TEXTURE_COORDS);
        q(g, &mut out, "CURRENT_RASTER_TEXTURE_COORDS", v);
        g.client_active_texture(unit);
        err(g, &mut out, "ClientActiveTexture");
        let v = g.get_integer_v(gl::CLIENT_ACTIVE_TEXTURE);
        q(g, &mut out, "CLIENT_ACTIVE_TEXTURE", v);
        g.client_active_texture(gl::TEXTURE0);
    }
    // glPushAttrib(TEXTURE_BIT) saves every image unit's bindings and the active unit.
    g.active_texture(gl::TEXTURE0 + 100);
    g.push_attrib(gl::TEXTURE_BIT);
    g.bind_texture(gl::TEXTURE_2D, 0);
    g.active_texture(gl::TEXTURE0 + 31);
    g.bind_texture(gl::TEXTURE_2D, 0);
    g.pop_attrib();
    err(g, &mut out, "Push/PopAttrib");
    let v = g.get_integer_v(gl::ACTIVE_TEXTURE);
    q(g, &mut out, "ACTIVE_TEXTURE after PopAttrib", v);
    for u in [31, 100] {
        g.active_texture(gl::TEXTURE0 + u);
        let v = g.get_integer_v(gl::TEXTURE_BINDING_2D);
        q(g, &mut out, &format!("unit {u} BINDING_2D after PopAttrib"), v);
    }
    // Deleting a texture unbinds it from every unit that has it bound.
    g.delete_textures(&names[3 * 6..3 * 6 + 1]);
    err(g, &mut out, "DeleteTextures");
    g.active_texture(gl::TEXTURE0 + 100);
    let v = g.get_integer_v(gl::TEXTURE_BINDING_2D);
    q(g, &mut out, "unit 100 BINDING_2D after delete", v);
    g.active_texture(gl::TEXTURE0);
    out
}

#[test]
fn image_units_beyond_the_fixed_function_ones_behave_as_on_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let mut real = ref_gl(16, 16);
    let theirs = transcript(&mut real);
    let ours = transcript(&mut ctx);
    let mut bad = Vec::new();
    for i in 0..ours.len().max(theirs.len()) {
        let (a, b) = (ours.get(i), theirs.get(i));
        if a != b {
            bad.push(format!("ffvk {a:?}\n   llvmpipe {b:?}"));
        }
    }
    ctx.finish();
    teardown(ctx, &log);
    assert!(bad.is_empty(), "{} differences:\n{}", bad.len(), bad.join("\n"));
}

/// The texture-matrix calls on an image unit without coordinates are INVALID_OPERATION
/// (GL 2.1 §2.11.2: the texture matrices are one per coordinate set) and change nothing;
/// not compared with llvmpipe, whose calls there write past its 32 matrix stacks.
#[test]
fn texture_matrix_calls_beyond_the_coordinate_sets_are_errors() {
    let (mut ctx, log) = validated_context(16, 16);
    ctx.matrix_mode(gl::TEXTURE);
    ctx.load_matrix_f(&[3.0, 0.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    ctx.active_texture(gl::TEXTURE0 + 8);
    assert_eq!(ctx.get_error(), gl::NO_ERROR, "glActiveTexture(TEXTURE8) with the texture matrix mode");
    for (name, call) in [
        ("glLoadIdentity", (|g: &mut dyn Gl| g.load_identity()) as fn(&mut dyn Gl)),
        ("glPushMatrix", |g| g.push_matrix()),
        ("glPopMatrix", |g| g.pop_matrix()),
        ("glTranslatef", |g| g.translate_f(1.0, 2.0, 3.0)),
        ("glMultMatrixf", |g| g.mult_matrix_f(&[1.0; 16])),
    ] {
        call(&mut ctx);
        assert_eq!(ctx.get_error(), gl::INVALID_OPERATION, "{name} on unit 8");
    }
    ctx.active_texture(gl::TEXTURE0);
    assert_eq!(ctx.get_float_v(gl::TEXTURE_MATRIX)[0], 3.0, "unit 0's texture matrix is untouched");
    assert_eq!(ctx.get_integer_v(gl::TEXTURE_STACK_DEPTH), [1]);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    ctx.finish();
    teardown(ctx, &log);
}

/// A texture bound and "enabled" on image units 8 and 100 takes no part in fixed-function
/// texturing; the eight fixed-function units still do (unit 7 modulates, unit 0 too).
#[test]
fn image_units_beyond_eight_do_not_texture_fixed_function_draws() {
    const W: u32 = 32;
    let tex = |g: &mut dyn Gl, unit: u32, rgba: [u8; 4], enable: bool| {
        g.active_texture(gl::TEXTURE0 + unit);
        let name = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, name);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        let px: Vec<u8> = rgba.iter().copied().cycle().take(16).collect();
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
        if enable {
            g.enable(gl::TEXTURE_2D);
        }
    };
    let scene = |g: &mut dyn Gl, extra: bool| {
        ortho_window(g, W, W);
        g.clear_color(0.0, 0.0, 0.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        tex(g, 0, [255, 128, 255, 255], true);
        tex(g, 7, [128, 255, 255, 255], true);
        if extra {
            tex(g, 8, [0, 0, 0, 255], true);
            tex(g, 100, [0, 0, 0, 255], true);
        }
        g.active_texture(gl::TEXTURE0);
        g.color4f(1.0, 1.0, 0.5, 1.0);
        window_quad(g, 4.0, 4.0, 28.0, 28.0);
    };
    // The control draws without unit 7's texture: the scene tells the units apart.
    let control = |g: &mut dyn Gl| {
        scene(g, false);
        g.active_texture(gl::TEXTURE0 + 7);
        g.disable(gl::TEXTURE_2D);
        g.active_texture(gl::TEXTURE0);
        window_quad(g, 4.0, 4.0, 28.0, 28.0);
    };
    let (ours, _) = judge("texunits_beyond_eight", W, W, Tolerance::DEFAULT, &|g| scene(g, true), &control);
    assert_color("centre", probe(&ours, 16, 16), [128, 128, 128, 255], 3);
}
