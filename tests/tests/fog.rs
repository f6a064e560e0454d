//! Fog (GL 2.1 §3.10) against real GL (llvmpipe): LINEAR, EXP and EXP2 on a row of quads
//! receding in depth, fog over MODULATE texturing and over lighting, fog compiled into a
//! display list and restored by glPopAttrib, each with a negative control that differs
//! (fog off or another mode); and every fog state value and error as llvmpipe's.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 80;

/// Perspective projection, a grey-blue clear and depth test.
fn setup(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.clear_color(0.1, 0.1, 0.15, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.enable(gl::DEPTH_TEST);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.frustum(-1.0, 1.0, -0.5, 0.5, 1.0, 40.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// A floor receding from z = -1 to z = -30 and a row of upright quads at growing depth,
/// each with texcoords and a normal facing the viewer.
fn receding(g: &mut dyn Gl) {
    g.begin(gl::QUADS);
    g.normal3f(0.0, 1.0, 0.0);
    g.color3f(0.9, 0.8, 0.2);
    for (s, t, x, z) in [(0.0, 0.0, -3.0, -1.5), (1.0, 0.0, 3.0, -1.5), (1.0, 1.0, 3.0, -30.0), (0.0, 1.0, -3.0, -30.0)]
    {
        g.tex_coord2f(s, t);
        g.vertex3f(x, -0.8, z);
    }
    g.normal3f(0.0, 0.0, 1.0);
    for i in 0..6 {
        let z = -2.0 - 4.0 * i as f32;
        let x = -2.6 + 1.1 * i as f32 * (-z / 4.0).max(1.0) * 0.35;
        let c = [[1.0, 0.2, 0.2], [0.2, 1.0, 0.3], [0.3, 0.4, 1.0]][i % 3];
        g.color3f(c[0], c[1], c[2]);
        for (s, t, dx, dy) in
            [(0.0, 0.0, -0.4, -0.5), (1.0, 0.0, 0.4, -0.5), (1.0, 1.0, 0.4, 0.6), (0.0, 1.0, -0.4, 0.6)]
        {
            g.tex_coord2f(s, t);
            g.vertex3f(x + dx * (-z / 3.0).max(1.0), dy * (-z / 3.0).max(1.0), z);
        }
    }
    g.end();
}

/// Fog with `mode` (LINEAR from 2 to 24, density 0.09) in a light grey-green.
fn fog(g: &mut dyn Gl, mode: GLenum) {
    g.enable(gl::FOG);
    g.fog_i(gl::FOG_MODE, mode as i32);
    g.fog_fv(gl::FOG_COLOR, &[0.6, 0.7, 0.65, 1.0]);
    g.fog_f(gl::FOG_DENSITY, 0.09);
    g.fog_f(gl::FOG_START, 2.0);
    g.fog_f(gl::FOG_END, 24.0);
    g.hint(gl::FOG_HINT, gl::NICEST);
}

fn scene(mode: Option<GLenum>) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        if let Some(m) = mode {
            fog(g, m);
        }
        receding(g);
    }
}

#[test]
fn fog_linear() {
    judge("fog_linear", W, H, Tolerance::DEFAULT, &scene(Some(gl::LINEAR)), &scene(None));
}

#[test]
fn fog_exp() {
    judge("fog_exp", W, H, Tolerance::DEFAULT, &scene(Some(gl::EXP)), &scene(Some(gl::LINEAR)));
}

#[test]
fn fog_exp2() {
    judge("fog_exp2", W, H, Tolerance::DEFAULT, &scene(Some(gl::EXP2)), &scene(Some(gl::EXP)));
}

/// A 4×4 checker of two colours, MODULATE, on unit 0.
fn checker(g: &mut dyn Gl) {
    let mut px = Vec::new();
    for y in 0..4 {
        for x in 0..4 {
            px.extend_from_slice(if (x + y) % 2 == 0 { &[255, 255, 255, 255] } else { &[60, 90, 200, 255] });
        }
    }
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    g.enable(gl::TEXTURE_2D);
}

#[test]
fn fog_over_modulate_texturing() {
    let s = |on: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            checker(g);
            if on {
                fog(g, gl::LINEAR);
            }
            receding(g);
        }
    };
    judge("fog_texture", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

#[test]
fn fog_over_lighting() {
    let s = |on: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.enable(gl::LIGHTING);
            g.enable(gl::LIGHT0);
            g.enable(gl::COLOR_MATERIAL);
            g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 1.0, 1.0, 0.0]);
            if on {
                fog(g, gl::EXP2);
            }
            receding(g);
        }
    };
    judge("fog_lighting", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// Fog is applied after the colour sum (GL 2.1 §3.9, §3.10): a separate specular highlight
/// is fogged too.
#[test]
fn fog_after_separate_specular() {
    let s = |on: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.enable(gl::LIGHTING);
            g.enable(gl::LIGHT0);
            g.light_fv(gl::LIGHT0, gl::POSITION, &[0.0, 0.5, 1.0, 0.0]);
            g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32);
            g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
            g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 8.0);
            g.material_fv(gl::FRONT_AND_BACK, gl::DIFFUSE, &[0.2, 0.3, 0.8, 1.0]);
            if on {
                fog(g, gl::LINEAR);
            }
            receding(g);
        }
    };
    judge("fog_colour_sum", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// glFog compiled into a list, executed later; PushAttrib(FOG_BIT) and PopAttrib restore
/// the fog set before (LINEAR), so the second draw is fogged with it, not with EXP.
#[test]
fn fog_in_lists_and_attrib_stack() {
    let s = |pop: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            fog(g, gl::LINEAR);
            g.end_list();
            g.call_list(l);
            g.push_attrib(gl::FOG_BIT | gl::ENABLE_BIT);
            g.fog_i(gl::FOG_MODE, gl::EXP as i32);
            g.fog_f(gl::FOG_DENSITY, 0.5);
            g.fog_fv(gl::FOG_COLOR, &[1.0, 0.0, 1.0, 1.0]);
            if pop {
                g.pop_attrib();
            }
            receding(g);
            g.delete_lists(l, 1);
        }
    };
    judge("fog_lists_attrib", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// One step of a state sequence.
type Step<'a> = &'a dyn Fn(&mut dyn Gl);

/// After a step: glGetError, glIsEnabled(GL_FOG), every fog value as floats and as integers.
type Seen = (u32, bool, Vec<f32>, Vec<i32>);

/// What one implementation reports after each step.
fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<Seen> {
    let pnames = [
        gl::FOG_MODE,
        gl::FOG_DENSITY,
        gl::FOG_START,
        gl::FOG_END,
        gl::FOG_INDEX,
        gl::FOG_COLOR,
        gl::FOG_HINT,
        gl::FOG_COORDINATE_SOURCE,
    ];
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let e = g.get_error();
        let on = g.is_enabled(gl::FOG);
        let f: Vec<f32> = pnames.iter().flat_map(|&p| g.get_float_v(p)).collect();
        let i: Vec<i32> = pnames.iter().flat_map(|&p| g.get_integer_v(p)).collect();
        out.push((e, on, f, i));
    }
    out
}

#[test]
fn fog_state_and_errors_equal_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.enable(gl::FOG),
        &|g| g.fog_i(gl::FOG_MODE, gl::LINEAR as i32),
        &|g| g.fog_f(gl::FOG_MODE, gl::EXP2 as f32),
        &|g| g.fog_i(gl::FOG_MODE, gl::NEAREST as i32),
        &|g| g.fog_f(gl::FOG_DENSITY, 0.25),
        &|g| g.fog_f(gl::FOG_DENSITY, -1.0),
        &|g| g.fog_f(gl::FOG_START, -3.5),
        &|g| g.fog_f(gl::FOG_END, 17.0),
        &|g| g.fog_f(gl::FOG_INDEX, 3.0),
        &|g| g.fog_fv(gl::FOG_COLOR, &[0.25, 1.5, -0.5, 0.75]),
        &|g| g.fog_iv(gl::FOG_COLOR, &[i32::MAX / 2, 0, i32::MAX, -5]),
        &|g| g.fog_iv(gl::FOG_START, &[7]),
        &|g| g.fog_i(gl::FOG_COORDINATE_SOURCE, gl::FRAGMENT_DEPTH as i32),
        &|g| g.fog_i(gl::FOG_COORDINATE_SOURCE, gl::LINEAR as i32),
        &|g| g.fog_f(gl::DEPTH_TEST, 1.0),
        &|g| g.fog_f(gl::FOG_MODE, gl::LINEAR as f32 + 0.5),
        &|g| g.fog_f(gl::FOG_COLOR, 0.5),
        &|g| g.fog_i(gl::FOG_COLOR, 1),
        &|g| g.fog_iv(gl::FOG_MODE, &[gl::EXP as i32]),
        &|g| {
            // Compiled, not executed: errors come when the list runs.
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.fog_i(gl::FOG_MODE, gl::NEAREST as i32);
            g.fog_f(gl::FOG_START, 4.0);
            g.end_list();
        },
        &|g| g.call_list(1),
        &|g| g.hint(gl::FOG_HINT, gl::FASTEST),
        &|g| g.push_attrib(gl::FOG_BIT),
        &|g| {
            g.fog_f(gl::FOG_END, 99.0);
            g.disable(gl::FOG);
            g.hint(gl::FOG_HINT, gl::NICEST);
        },
        &|g| g.pop_attrib(),
        &|g| g.push_attrib(gl::ENABLE_BIT),
        &|g| g.disable(gl::FOG),
        &|g| g.pop_attrib(),
        &|g| {
            g.begin(gl::TRIANGLES);
            g.fog_f(gl::FOG_START, 1.0);
            g.end();
        },
    ];
    let (mut ctx, log) = validated_context(32, 32);
    let ours = observe(&mut ctx, steps);
    teardown(ctx, &log);
    let mut r = ref_gl(32, 32);
    let theirs = observe(&mut r, steps);
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        let close = a.2.len() == b.2.len() && a.2.iter().zip(&b.2).all(|(x, y)| (x - y).abs() <= 1e-6);
        assert!(
            a.0 == b.0 && a.1 == b.1 && close && a.3 == b.3,
            "step {i}: ffvk (error, FOG, floats, ints) {a:?}\n  llvmpipe {b:?}"
        );
    }
}
