//! glGetTexParameter{f,i}v for every pname and glGetTexGen{f,i}v against real GL
//! (llvmpipe): initial values, after setting each, on 1D/2D/cube and the default objects,
//! and the errors of bad targets, coordinates and pnames.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const PNAMES: [GLenum; 14] = [
    gl::TEXTURE_MIN_FILTER,
    gl::TEXTURE_MAG_FILTER,
    gl::TEXTURE_WRAP_S,
    gl::TEXTURE_WRAP_T,
    gl::TEXTURE_WRAP_R,
    gl::TEXTURE_BORDER_COLOR,
    gl::TEXTURE_MIN_LOD,
    gl::TEXTURE_MAX_LOD,
    gl::TEXTURE_BASE_LEVEL,
    gl::TEXTURE_MAX_LEVEL,
    gl::TEXTURE_LOD_BIAS,
    gl::GENERATE_MIPMAP,
    gl::TEXTURE_PRIORITY,
    gl::TEXTURE_RESIDENT,
];

/// Every parameter of `target` as floats and integers, then glGetError.
fn params(g: &mut dyn Gl, target: GLenum) -> (Vec<f32>, Vec<i32>, u32) {
    let f = PNAMES.iter().flat_map(|&p| g.get_tex_parameter_fv(target, p)).collect();
    let i = PNAMES.iter().flat_map(|&p| g.get_tex_parameter_iv(target, p)).collect();
    (f, i, g.get_error())
}

fn texgen(g: &mut dyn Gl) -> (Vec<f32>, Vec<i32>, u32) {
    let mut f = Vec::new();
    let mut i = Vec::new();
    for c in [gl::S, gl::T, gl::R, gl::Q] {
        for p in [gl::TEXTURE_GEN_MODE, gl::OBJECT_PLANE, gl::EYE_PLANE] {
            f.extend(g.get_tex_gen_fv(c, p));
            i.extend(g.get_tex_gen_iv(c, p));
        }
    }
    (f, i, g.get_error())
}

type Seen = Vec<(Vec<f32>, Vec<i32>, u32)>;

fn run(g: &mut dyn Gl) -> Seen {
    let mut out = Vec::new();
    for t in [gl::TEXTURE_1D, gl::TEXTURE_2D, gl::TEXTURE_CUBE_MAP] {
        out.push(params(g, t));
    }
    out.push(texgen(g));
    let names = g.gen_textures(2);
    g.bind_texture(gl::TEXTURE_2D, names[0]);
    let i = |g: &mut dyn Gl, p: GLenum, v: GLenum| g.tex_parameter_i(gl::TEXTURE_2D, p, v as i32);
    i(g, gl::TEXTURE_MIN_FILTER, gl::LINEAR_MIPMAP_NEAREST);
    i(g, gl::TEXTURE_MAG_FILTER, gl::NEAREST);
    i(g, gl::TEXTURE_WRAP_S, gl::MIRROR_CLAMP_EXT);
    i(g, gl::TEXTURE_WRAP_T, gl::CLAMP);
    i(g, gl::TEXTURE_WRAP_R, gl::MIRRORED_REPEAT);
    g.tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, &[0.25, 1.5, -0.5, 0.75]);
    g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_MIN_LOD, -2.75);
    g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_MAX_LOD, 7.5);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_BASE_LEVEL, 2);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL, 5);
    g.tex_parameter_f(gl::TEXTURE_2D, gl::TEXTURE_LOD_BIAS, 1.75);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, 1);
    out.push(params(g, gl::TEXTURE_2D));
    g.bind_texture(gl::TEXTURE_1D, names[1]);
    g.tex_parameter_i(gl::TEXTURE_1D, gl::TEXTURE_WRAP_S, gl::CLAMP_TO_BORDER as i32);
    out.push(params(g, gl::TEXTURE_1D));
    g.active_texture(gl::TEXTURE2);
    out.push(params(g, gl::TEXTURE_2D));
    g.tex_gen_i(gl::S, gl::TEXTURE_GEN_MODE, gl::SPHERE_MAP as i32);
    g.tex_gen_i(gl::R, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as i32);
    g.tex_gen_fv(gl::T, gl::OBJECT_PLANE, &[1.5, -2.25, 3.0, 0.5]);
    g.matrix_mode(gl::MODELVIEW);
    g.translate_f(1.0, 2.0, 3.0);
    g.tex_gen_fv(gl::Q, gl::EYE_PLANE, &[0.0, 1.0, 2.0, 3.0]);
    out.push(texgen(g));
    // Errors: bad target, bad pname, bad coordinate, inside glBegin/glEnd.
    let mut errs = Vec::new();
    // (GL_TEXTURE_3D is a target llvmpipe has and ffvk does not yet.)
    let _ = g.get_tex_parameter_fv(gl::TEXTURE_ENV, gl::TEXTURE_MIN_FILTER);
    errs.push(g.get_error() as i32);
    let _ = g.get_tex_parameter_iv(gl::TEXTURE_2D, gl::TEXTURE_ENV_MODE);
    errs.push(g.get_error() as i32);
    let _ = g.get_tex_gen_fv(gl::TEXTURE_2D, gl::TEXTURE_GEN_MODE);
    errs.push(g.get_error() as i32);
    let _ = g.get_tex_gen_iv(gl::S, gl::TEXTURE_MIN_FILTER);
    errs.push(g.get_error() as i32);
    g.begin(gl::POINTS);
    let _ = g.get_tex_parameter_fv(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER);
    g.end();
    errs.push(g.get_error() as i32);
    out.push((Vec::new(), errs, 0));
    out
}

#[test]
fn tex_parameter_and_tex_gen_queries_equal_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let theirs = run(&mut ref_gl(16, 16));
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        assert_eq!(a, b, "step {i}: ffvk (floats, ints, error) vs llvmpipe");
    }
}
