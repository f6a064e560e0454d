//! EXT_stencil_two_side (GL_STENCIL_TEST_TWO_SIDE_EXT, glActiveStencilFaceEXT) and
//! ATI_separate_stencil (glStencilFuncSeparateATI) against real GL (llvmpipe): two-sided
//! stencil counting with the EXT's back face, the EXT back face being a third face apart
//! from GL 2.0's, the ATI call's two functions, and the state (glGet of the active face's
//! values, glIsEnabled, errors, display lists, glPushAttrib) as llvmpipe's.

use ffvk::{gl, Gl};
use ffvk_gl::stencil::{STENCIL_BACK_FUNC, STENCIL_BACK_PASS_DEPTH_PASS, STENCIL_BACK_REF};
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

fn ortho(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// A counter-clockwise (front-facing) quad.
fn quad(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32) {
    g.begin(gl::QUADS);
    for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
        g.vertex2f(x, y);
    }
    g.end();
}

/// A clockwise (back-facing) quad.
fn back_quad(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32) {
    g.begin(gl::QUADS);
    for (x, y) in [(x0, y0), (x0, y1), (x1, y1), (x1, y0)] {
        g.vertex2f(x, y);
    }
    g.end();
}

fn clear_all(g: &mut dyn Gl) {
    g.clear_color(0.1, 0.12, 0.2, 1.0);
    g.clear_stencil(2);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
}

/// One colour per stencil value 0..=5 (EQUAL tests over the window, front faces, with
/// two-sided stencil off and the front face active).
fn show_stencil(g: &mut dyn Gl) {
    g.disable(gl::STENCIL_TEST_TWO_SIDE_EXT);
    g.active_stencil_face(gl::FRONT);
    g.enable(gl::STENCIL_TEST);
    g.stencil_op(gl::KEEP, gl::KEEP, gl::KEEP);
    g.stencil_mask(0xFF);
    let colours =
        [[0.0, 0.0, 0.0], [1.0, 0.2, 0.2], [0.2, 1.0, 0.2], [0.2, 0.2, 1.0], [1.0, 1.0, 0.2], [0.2, 1.0, 1.0]];
    for (v, [r, gg, b]) in colours.into_iter().enumerate() {
        g.stencil_func(gl::EQUAL, v as i32, 0xFF);
        g.color3f(r, gg, b);
        quad(g, 0.0, 0.0, W as f32, H as f32);
    }
    g.disable(gl::STENCIL_TEST);
}

/// Shadow-volume style counting: front faces increment, back faces decrement through
/// the EXT's back face (set while glActiveStencilFaceEXT(GL_BACK) is active). Control:
/// two-sided stencil off, so back faces use GL 2.0's back face (incremented by the
/// glStencilOp made while the front face was active).
#[test]
fn stencil_two_side_ext_counts_faces() {
    let scene = |two_side: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            ortho(g);
            g.enable(gl::STENCIL_TEST);
            if two_side {
                g.enable(gl::STENCIL_TEST_TWO_SIDE_EXT);
            }
            g.color_mask(false, false, false, false);
            g.active_stencil_face(gl::BACK);
            g.stencil_op(gl::KEEP, gl::KEEP, gl::DECR);
            g.stencil_func(gl::ALWAYS, 0, 0xFF);
            g.active_stencil_face(gl::FRONT);
            g.stencil_op(gl::KEEP, gl::KEEP, gl::INCR);
            g.stencil_func(gl::ALWAYS, 0, 0xFF);
            quad(g, 10.0, 10.0, 100.0, 100.0);
            quad(g, 30.0, 50.0, 80.0, 115.0);
            back_quad(g, 60.0, 30.0, 150.0, 110.0);
            back_quad(g, 90.0, 5.0, 140.0, 60.0);
            g.color_mask(true, true, true, true);
            show_stencil(g);
        }
    };
    judge("stencil_two_side_ext", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// The EXT's back face is not GL 2.0's: glStencilOpSeparate(GL_BACK) does not reach it
/// while two-sided stencil is on, and GL 2.0's back face is used again once it is off.
/// Control: the same draws with the EXT's back face set like GL 2.0's.
#[test]
fn stencil_two_side_ext_back_face_is_a_third_face() {
    let scene = |distinct: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            ortho(g);
            g.enable(gl::STENCIL_TEST);
            g.color_mask(false, false, false, false);
            g.stencil_func(gl::ALWAYS, 0, 0xFF);
            g.stencil_op_separate(gl::BACK, gl::KEEP, gl::KEEP, gl::ZERO);
            g.active_stencil_face(gl::BACK);
            g.stencil_op(gl::KEEP, gl::KEEP, if distinct { gl::INCR } else { gl::ZERO });
            g.active_stencil_face(gl::FRONT);
            g.enable(gl::STENCIL_TEST_TWO_SIDE_EXT);
            back_quad(g, 10.0, 10.0, 90.0, 90.0);
            g.disable(gl::STENCIL_TEST_TWO_SIDE_EXT);
            back_quad(g, 70.0, 40.0, 150.0, 110.0);
            g.color_mask(true, true, true, true);
            show_stencil(g);
        }
    };
    judge("stencil_two_side_third_face", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// glStencilFuncSeparateATI: front faces pass ALWAYS, back faces only where the stencil
/// is below the reference (LESS: ref < stencil fails). Control: ALWAYS for both.
#[test]
fn stencil_func_separate_ati_faces() {
    let scene = |separate: bool| {
        move |g: &mut dyn Gl| {
            clear_all(g);
            ortho(g);
            g.enable(gl::STENCIL_TEST);
            g.color_mask(false, false, false, false);
            g.stencil_func(gl::ALWAYS, 4, 0xFF);
            g.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE);
            quad(g, 0.0, 0.0, 60.0, H as f32);
            g.stencil_func_separate_ati(gl::ALWAYS, if separate { gl::LESS } else { gl::ALWAYS }, 3, 0xFF);
            g.stencil_op(gl::KEEP, gl::KEEP, gl::INCR);
            quad(g, 100.0, 0.0, 150.0, 60.0);
            back_quad(g, 30.0, 20.0, 130.0, 100.0);
            g.color_mask(true, true, true, true);
            show_stencil(g);
        }
    };
    judge("stencil_separate_ati", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

type Step = &'static dyn Fn(&mut dyn Gl);

/// After each step: glGetError, glIsEnabled(two side) and the stencil values.
fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<(u32, bool, Vec<i32>)> {
    let pnames = [
        gl::ACTIVE_STENCIL_FACE_EXT,
        gl::STENCIL_FUNC,
        gl::STENCIL_REF,
        gl::STENCIL_VALUE_MASK,
        gl::STENCIL_PASS_DEPTH_PASS,
        gl::STENCIL_WRITEMASK,
        STENCIL_BACK_FUNC,
        STENCIL_BACK_REF,
        STENCIL_BACK_PASS_DEPTH_PASS,
        gl::STENCIL_TEST_TWO_SIDE_EXT,
    ];
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let e = g.get_error();
        let on = g.is_enabled(gl::STENCIL_TEST_TWO_SIDE_EXT);
        out.push((e, on, pnames.iter().flat_map(|&p| g.get_integer_v(p)).collect()));
    }
    out
}

#[test]
fn stencil_two_side_state_and_errors_equal_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.enable(gl::STENCIL_TEST_TWO_SIDE_EXT),
        &|g| g.active_stencil_face(gl::BACK),
        &|g| g.stencil_func(gl::LESS, 3, 0x0F),
        &|g| g.stencil_op(gl::KEEP, gl::KEEP, gl::INVERT),
        &|g| g.stencil_mask(0x33),
        &|g| g.stencil_func_separate(gl::BACK, gl::GEQUAL, 7, 0xFF),
        &|g| g.active_stencil_face(gl::FRONT_AND_BACK),
        &|g| g.active_stencil_face(gl::FRONT),
        &|g| g.stencil_func(gl::NOTEQUAL, 1, 0xF0),
        &|g| g.stencil_func_separate_ati(gl::EQUAL, gl::GREATER, 5, 0x7F),
        &|g| g.stencil_func_separate_ati(gl::EQUAL, gl::LINEAR, 6, 0x7F),
        &|g| g.stencil_func_separate_ati(gl::NEAREST, gl::LESS, 6, 0x7F),
        &|g| {
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.active_stencil_face(gl::BACK);
            g.stencil_func(gl::LEQUAL, 2, 0x3C);
            g.stencil_func_separate_ati(gl::NEVER, gl::ALWAYS, 1, 0xAA);
            g.end_list();
        },
        &|g| g.call_list(1),
        &|g| g.push_attrib(gl::STENCIL_BUFFER_BIT),
        &|g| {
            g.active_stencil_face(gl::FRONT);
            g.disable(gl::STENCIL_TEST_TWO_SIDE_EXT);
            g.stencil_func(gl::ALWAYS, 0, 0xFF);
        },
        &|g| g.pop_attrib(),
        &|g| g.push_attrib(gl::ENABLE_BIT),
        &|g| g.disable(gl::STENCIL_TEST_TWO_SIDE_EXT),
        &|g| g.pop_attrib(),
        &|g| {
            g.begin(gl::TRIANGLES);
            g.active_stencil_face(gl::BACK);
            g.end();
        },
    ];
    let (mut ctx, log) = validated_context(8, 8);
    let ours = observe(&mut ctx, steps);
    teardown(ctx, &log);
    let theirs = observe(&mut ref_gl(8, 8), steps);
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        assert_eq!(a, b, "step {i}: ffvk (error, two side, values) vs llvmpipe");
    }
}
