//! NV_texture_env_combine4 against real GL (llvmpipe): TEXTURE_ENV_MODE gl::COMBINE4_NV, whose
//! ADD and ADD_SIGNED are Arg0·Arg1+Arg2·Arg3 (−½) over four arguments (gl::SOURCE3_RGB_NV,
//! gl::OPERAND3_RGB_NV, ...), the other functions reading their arguments as under GL_COMBINE.
//! A grid of quads, each with its own functions, four sources (crossbar and ZERO among them),
//! operands and scales set between consecutive draws; the fourth argument in a display list
//! and on the attribute stack; and the glGetTexEnv values and errors of the new tokens.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const CELL: u32 = 10;
const COLS: u32 = 16;
const ROWS: u32 = 12;
const W: u32 = CELL * COLS;
const H: u32 = CELL * ROWS;

/// Mostly the two four-argument functions; the others once in a while (their arguments
/// are COMBINE's).
const FUNCS: [GLenum; 8] =
    [gl::ADD, gl::ADD_SIGNED, gl::ADD, gl::MODULATE, gl::ADD_SIGNED, gl::INTERPOLATE, gl::ADD, gl::SUBTRACT];
/// Crossbar sources of units 0 and 1 (both enabled: GL leaves a disabled unit's texel
/// undefined).
const SOURCES: [GLenum; 7] =
    [gl::TEXTURE, gl::CONSTANT, gl::PRIMARY_COLOR, gl::PREVIOUS, gl::ZERO, gl::TEXTURE1, gl::TEXTURE0];
const RGB_OPERANDS: [GLenum; 4] = [gl::SRC_COLOR, gl::ONE_MINUS_SRC_COLOR, gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA];
const ALPHA_OPERANDS: [GLenum; 2] = [gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA];
const SCALES: [f32; 3] = [1.0, 2.0, 1.0];

fn env_i(g: &mut dyn Gl, pname: GLenum, v: GLenum) {
    g.tex_env_i(gl::TEXTURE_ENV, pname, v as i32);
}

/// A 2×2 NEAREST texture on the active unit.
fn texture(g: &mut dyn Gl, texels: [[u8; 4]; 4]) {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let data: Vec<u8> = texels.concat();
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.enable(gl::TEXTURE_2D);
}

/// A cell quad, units 0 and 1 with their own orientation of the coordinates.
fn cell(g: &mut dyn Gl, i: u32) {
    let (x0, y0) = ((i % COLS * CELL) as f32, (i / COLS * CELL) as f32);
    g.begin(gl::QUADS);
    for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.multi_tex_coord4f(gl::TEXTURE0, s, t, 0.0, 1.0);
        g.multi_tex_coord4f(gl::TEXTURE1, 1.0 - t, s, 0.0, 1.0);
        g.vertex2f(x0 + s * CELL as f32, y0 + t * CELL as f32);
    }
    g.end();
}

/// Unit 0's combiner for cell `i`: all four arguments of RGB and alpha, in changing
/// combinations (SOURCEn and OPERANDn are consecutive tokens, the NV ones included).
fn sweep_cell(g: &mut dyn Gl, i: u32) {
    let k = i as usize;
    env_i(g, gl::COMBINE_RGB, FUNCS[k % 8]);
    env_i(g, gl::COMBINE_ALPHA, FUNCS[(k + 1 + k / 8) % 8]);
    for j in 0..4usize {
        env_i(g, gl::SOURCE0_RGB + j as u32, SOURCES[(k * (j + 2) + j * 3 + k / 7) % 7]);
        env_i(g, gl::OPERAND0_RGB + j as u32, RGB_OPERANDS[(k + j + k / 5) % 4]);
        env_i(g, gl::SOURCE0_ALPHA + j as u32, SOURCES[(k * (j + 1) + 4 + j + k / 11) % 7]);
        env_i(g, gl::OPERAND0_ALPHA + j as u32, ALPHA_OPERANDS[(k / 2 + j) % 2]);
    }
    g.tex_env_f(gl::TEXTURE_ENV, gl::RGB_SCALE, SCALES[(k / 3) % 3]);
    g.tex_env_f(gl::TEXTURE_ENV, gl::ALPHA_SCALE, SCALES[(k / 7) % 3]);
    let f = |n: u32| (n % 11) as f32 / 10.0;
    g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[f(i * 3), f(i * 7 + 2), f(i + 5), f(i * 5 + 1)]);
    g.color4f(f(i * 2 + 1), f(i * 9), f(i * 4 + 3), f(i * 3 + 7));
}

/// Units 0 and 1 textured; unit 1 passes the previous colour on, so what is drawn is
/// unit 0's combiner. Blending off, alpha written and read back.
fn units(g: &mut dyn Gl) {
    ortho_window(g, W, H);
    g.clear_color(0.2, 0.3, 0.4, 0.5);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.active_texture(gl::TEXTURE1);
    texture(g, [[250, 10, 130, 40], [30, 180, 60, 230], [90, 90, 200, 128], [200, 220, 20, 0]]);
    env_i(g, gl::TEXTURE_ENV_MODE, gl::COMBINE);
    env_i(g, gl::COMBINE_RGB, gl::REPLACE);
    env_i(g, gl::COMBINE_ALPHA, gl::REPLACE);
    env_i(g, gl::SOURCE0_RGB, gl::PREVIOUS);
    env_i(g, gl::SOURCE0_ALPHA, gl::PREVIOUS);
    g.active_texture(gl::TEXTURE0);
    texture(g, [[230, 40, 120, 200], [20, 200, 90, 60], [128, 128, 250, 255], [60, 90, 30, 0]]);
}

fn sweep(mode: GLenum) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        units(g);
        env_i(g, gl::TEXTURE_ENV_MODE, mode);
        for i in 0..COLS * ROWS {
            sweep_cell(g, i);
            cell(g, i);
        }
    }
}

/// Every four-argument combination of the sweep (the control is the same state under
/// GL_COMBINE, where ADD and ADD_SIGNED read two arguments).
#[test]
fn combine4_sweep_matches_llvmpipe() {
    judge("combine4_sweep", W, H, Tolerance::DEFAULT, &sweep(gl::COMBINE4_NV), &sweep(gl::COMBINE));
}

/// gl::COMBINE4_NV and its fourth argument compiled into a display list, and undone by
/// glPopAttrib(TEXTURE_BIT): the left half draws with the listed combiner, the right half
/// after the pop (the control leaves the mode at GL_COMBINE).
fn listed(mode: GLenum) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        units(g);
        env_i(g, gl::TEXTURE_ENV_MODE, gl::COMBINE);
        env_i(g, gl::COMBINE_RGB, gl::ADD);
        env_i(g, gl::COMBINE_ALPHA, gl::ADD_SIGNED);
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        env_i(g, gl::TEXTURE_ENV_MODE, mode);
        env_i(g, gl::SOURCE2_RGB, gl::PRIMARY_COLOR);
        env_i(g, gl::SOURCE3_RGB_NV, gl::CONSTANT);
        env_i(g, gl::OPERAND3_RGB_NV, gl::ONE_MINUS_SRC_COLOR);
        env_i(g, gl::SOURCE2_ALPHA, gl::TEXTURE);
        env_i(g, gl::SOURCE3_ALPHA_NV, gl::PRIMARY_COLOR);
        env_i(g, gl::OPERAND3_ALPHA_NV, gl::SRC_ALPHA);
        g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.2, 0.7, 0.4, 1.0]);
        g.end_list();
        g.push_attrib(gl::TEXTURE_BIT);
        g.call_list(l);
        g.color4f(0.3, 0.6, 0.9, 0.8);
        for i in 0..COLS * ROWS / 2 {
            cell(g, (i / (COLS / 2)) * COLS + i % (COLS / 2));
        }
        g.pop_attrib();
        for i in 0..COLS * ROWS / 2 {
            cell(g, (i / (COLS / 2)) * COLS + COLS / 2 + i % (COLS / 2));
        }
    }
}

#[test]
fn combine4_in_lists_and_the_attrib_stack_matches_llvmpipe() {
    judge("combine4_lists", W, H, Tolerance::DEFAULT, &listed(gl::COMBINE4_NV), &listed(gl::COMBINE));
}

type Step<'a> = &'a dyn Fn(&mut dyn Gl);

/// After a step: glGetError and the fourth argument's glGetTexEnv values (and the mode) of
/// unit 1 as floats and integers.
type Seen = (u32, Vec<f32>, Vec<i32>);

fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<Seen> {
    let pnames =
        [gl::TEXTURE_ENV_MODE, gl::SOURCE3_RGB_NV, gl::SOURCE3_ALPHA_NV, gl::OPERAND3_RGB_NV, gl::OPERAND3_ALPHA_NV];
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let e = g.get_error();
        g.active_texture(gl::TEXTURE1);
        let f: Vec<f32> = pnames.iter().flat_map(|&p| g.get_tex_env_fv(gl::TEXTURE_ENV, p)).collect();
        let i: Vec<i32> = pnames.iter().flat_map(|&p| g.get_tex_env_iv(gl::TEXTURE_ENV, p)).collect();
        out.push((e, f, i));
    }
    out
}

/// The initial values of the fourth argument, what each new token accepts and the error
/// of what it does not, as llvmpipe.
#[test]
fn combine4_state_and_errors_equal_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.active_texture(gl::TEXTURE1),
        &|g| env_i(g, gl::TEXTURE_ENV_MODE, gl::COMBINE4_NV),
        &|g| env_i(g, gl::SOURCE3_RGB_NV, gl::TEXTURE0),
        &|g| env_i(g, gl::SOURCE3_RGB_NV, gl::ONE),
        &|g| env_i(g, gl::SOURCE3_RGB_NV, gl::SRC_COLOR),
        &|g| env_i(g, gl::SOURCE3_ALPHA_NV, gl::CONSTANT),
        &|g| env_i(g, gl::SOURCE3_ALPHA_NV, gl::TEXTURE8),
        &|g| env_i(g, gl::OPERAND3_RGB_NV, gl::ONE_MINUS_SRC_ALPHA),
        &|g| env_i(g, gl::OPERAND3_RGB_NV, gl::ZERO),
        &|g| env_i(g, gl::OPERAND3_ALPHA_NV, gl::ONE_MINUS_SRC_ALPHA),
        &|g| env_i(g, gl::OPERAND3_ALPHA_NV, gl::SRC_COLOR),
        &|g| g.tex_env_f(gl::TEXTURE_ENV, gl::SOURCE3_RGB_NV, gl::PRIMARY_COLOR as f32),
        &|g| g.push_attrib(gl::TEXTURE_BIT),
        &|g| {
            env_i(g, gl::TEXTURE_ENV_MODE, gl::MODULATE);
            env_i(g, gl::SOURCE3_ALPHA_NV, gl::PREVIOUS);
            env_i(g, gl::OPERAND3_RGB_NV, gl::SRC_COLOR);
        },
        &|g| g.pop_attrib(),
        &|g| {
            // Compiled, not executed: the errors come when the list runs.
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            env_i(g, gl::SOURCE3_RGB_NV, gl::ZERO);
            env_i(g, gl::OPERAND3_ALPHA_NV, gl::SRC_COLOR);
            env_i(g, gl::TEXTURE_ENV_MODE, gl::COMBINE);
            g.end_list();
        },
        &|g| g.call_list(1),
    ];
    let (mut ctx, log) = validated_context(32, 32);
    let ours = observe(&mut ctx, steps);
    teardown(ctx, &log);
    let mut r = ref_gl(32, 32);
    let theirs = observe(&mut r, steps);
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        assert_eq!(a, b, "step {i}: ffvk (errors, floats, ints) vs llvmpipe");
    }
}
