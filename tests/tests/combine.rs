//! GL_COMBINE (ARB/EXT_texture_env_combine, ARB_texture_env_crossbar, ARB/EXT_texture_env_dot3,
//! ATI_texture_env_combine3) against real GL (llvmpipe): a grid of quads, each with its own
//! functions, sources, operands and scales set between consecutive draws; a chain of units
//! reading each other's texels (a disabled and an incomplete unit among them); the combiner
//! state in a display list and on the attribute stack; and every glGetTexEnv value and error
//! as llvmpipe's.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const CELL: u32 = 10;
const COLS: u32 = 16;
const ROWS: u32 = 13;
const W: u32 = CELL * COLS;
const H: u32 = CELL * ROWS;

const RGB_FUNCS: [GLenum; 13] = [
    gl::REPLACE,
    gl::MODULATE,
    gl::ADD,
    gl::ADD_SIGNED,
    gl::INTERPOLATE,
    gl::SUBTRACT,
    gl::DOT3_RGB,
    gl::DOT3_RGBA,
    gl::DOT3_RGB_EXT,
    gl::DOT3_RGBA_EXT,
    gl::MODULATE_ADD_ATI,
    gl::MODULATE_SIGNED_ADD_ATI,
    gl::MODULATE_SUBTRACT_ATI,
];
const ALPHA_FUNCS: [GLenum; 9] = [
    gl::REPLACE,
    gl::MODULATE,
    gl::ADD,
    gl::ADD_SIGNED,
    gl::INTERPOLATE,
    gl::SUBTRACT,
    gl::MODULATE_ADD_ATI,
    gl::MODULATE_SIGNED_ADD_ATI,
    gl::MODULATE_SUBTRACT_ATI,
];
/// Crossbar sources of units 0–2 (all enabled: GL leaves a disabled unit's texel undefined,
/// and llvmpipe's compiler fills the undefined channels with whatever folds best).
const SOURCES: [GLenum; 9] = [
    gl::TEXTURE,
    gl::CONSTANT,
    gl::PRIMARY_COLOR,
    gl::PREVIOUS,
    gl::TEXTURE1,
    gl::TEXTURE0,
    gl::TEXTURE2,
    gl::ZERO,
    gl::ONE,
];
const RGB_OPERANDS: [GLenum; 4] = [gl::SRC_COLOR, gl::ONE_MINUS_SRC_COLOR, gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA];
const ALPHA_OPERANDS: [GLenum; 2] = [gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA];
const SCALES: [f32; 3] = [1.0, 2.0, 4.0];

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

/// A cell quad, each of units 0–2 with its own orientation of the coordinates.
fn cell(g: &mut dyn Gl, i: u32) {
    let (x0, y0) = ((i % COLS * CELL) as f32, (i / COLS * CELL) as f32);
    g.begin(gl::QUADS);
    for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        g.multi_tex_coord4f(gl::TEXTURE0, s, t, 0.0, 1.0);
        g.multi_tex_coord4f(gl::TEXTURE1, 1.0 - t, s, 0.0, 1.0);
        g.multi_tex_coord4f(gl::TEXTURE2, 1.0 - s, 1.0 - t, 0.0, 1.0);
        g.vertex2f(x0 + s * CELL as f32, y0 + t * CELL as f32);
    }
    g.end();
}

fn env_i(g: &mut dyn Gl, pname: GLenum, v: GLenum) {
    g.tex_env_i(gl::TEXTURE_ENV, pname, v as i32);
}

/// Unit 0's combiner for cell `i`: every function, source, operand and scale appears, in
/// changing combinations.
fn sweep_cell(g: &mut dyn Gl, i: u32) {
    let k = i as usize;
    env_i(g, gl::COMBINE_RGB, RGB_FUNCS[k % 13]);
    env_i(g, gl::COMBINE_ALPHA, ALPHA_FUNCS[(k + k / 13) % 9]);
    for j in 0..3usize {
        env_i(g, gl::SOURCE0_RGB + j as u32, SOURCES[(k * (j + 2) + j * 3 + k / 13) % 9]);
        env_i(g, gl::OPERAND0_RGB + j as u32, RGB_OPERANDS[(k + j + k / 9) % 4]);
        env_i(g, gl::SOURCE0_ALPHA + j as u32, SOURCES[(k * (j + 1) + 5 + j + k / 11) % 9]);
        env_i(g, gl::OPERAND0_ALPHA + j as u32, ALPHA_OPERANDS[(k / 2 + j) % 2]);
    }
    g.tex_env_f(gl::TEXTURE_ENV, gl::RGB_SCALE, SCALES[(k / 3) % 3]);
    g.tex_env_f(gl::TEXTURE_ENV, gl::ALPHA_SCALE, SCALES[(k / 7) % 3]);
    let f = |n: u32| (n % 11) as f32 / 10.0;
    g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[f(i * 3), f(i * 7 + 2), f(i + 5), f(i * 5 + 1)]);
    g.color4f(f(i * 2 + 1), f(i * 9), f(i * 4 + 3), f(i * 3 + 7));
}

/// Units 1 and 2 pass the previous colour on: what is drawn is unit 0's combiner.
fn pass_through(g: &mut dyn Gl) {
    env_i(g, gl::TEXTURE_ENV_MODE, gl::COMBINE);
    env_i(g, gl::COMBINE_RGB, gl::REPLACE);
    env_i(g, gl::COMBINE_ALPHA, gl::REPLACE);
    env_i(g, gl::SOURCE0_RGB, gl::PREVIOUS);
    env_i(g, gl::SOURCE0_ALPHA, gl::PREVIOUS);
}

/// Blending off, alpha written: the framebuffer shows alpha too (read back as RGBA).
fn units(g: &mut dyn Gl) {
    ortho_window(g, W, H);
    g.clear_color(0.2, 0.3, 0.4, 0.5);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.active_texture(gl::TEXTURE1);
    texture(g, [[250, 10, 130, 40], [30, 180, 60, 230], [90, 90, 200, 128], [200, 220, 20, 0]]);
    pass_through(g);
    g.active_texture(gl::TEXTURE2);
    texture(g, [[0, 255, 128, 255], [255, 128, 0, 100], [50, 50, 50, 10], [240, 240, 240, 170]]);
    pass_through(g);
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

/// Every function × sources × operands × scales, one cell each (the control is what ffvk
/// drew before: MODULATE).
#[test]
fn combine_sweep_matches_llvmpipe() {
    judge("combine_sweep", W, H, Tolerance::DEFAULT, &sweep(gl::COMBINE), &sweep(gl::MODULATE));
}

/// Units 0–2 combine, each reading the others' texels; unit 3 is disabled and unit 4 is
/// enabled with an incomplete texture, and both are read through the crossbar.
fn chain(crossbar: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, W, H);
        g.clear_color(0.1, 0.1, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        let texels = [
            [[250, 10, 130, 40], [30, 180, 60, 230], [90, 90, 200, 128], [200, 220, 20, 0]],
            [[10, 250, 130, 140], [180, 30, 60, 30], [200, 90, 90, 255], [20, 20, 220, 100]],
            [[120, 120, 120, 200], [255, 255, 255, 0], [0, 128, 255, 64], [64, 0, 32, 255]],
        ];
        for (u, t) in texels.into_iter().enumerate() {
            g.active_texture(gl::TEXTURE0 + u as u32);
            texture(g, t);
            env_i(g, gl::TEXTURE_ENV_MODE, gl::COMBINE);
        }
        g.active_texture(gl::TEXTURE4);
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        g.enable(gl::TEXTURE_2D);
        let other = |n: u32| if crossbar { gl::TEXTURE0 + n } else { gl::TEXTURE };
        // Unit 0: INTERPOLATE(unit 1's texel, primary, unit 2's alpha).
        g.active_texture(gl::TEXTURE0);
        env_i(g, gl::COMBINE_RGB, gl::INTERPOLATE);
        env_i(g, gl::SOURCE0_RGB, other(1));
        env_i(g, gl::SOURCE1_RGB, gl::PRIMARY_COLOR);
        env_i(g, gl::SOURCE2_RGB, other(2));
        env_i(g, gl::OPERAND2_RGB, gl::SRC_ALPHA);
        env_i(g, gl::COMBINE_ALPHA, gl::ADD);
        env_i(g, gl::SOURCE1_ALPHA, other(3));
        // Unit 1: SUBTRACT(previous, unit 0's texel) scaled by 2; alpha from the incomplete unit 4.
        g.active_texture(gl::TEXTURE1);
        env_i(g, gl::COMBINE_RGB, gl::SUBTRACT);
        env_i(g, gl::SOURCE0_RGB, gl::PREVIOUS);
        env_i(g, gl::SOURCE1_RGB, other(0));
        g.tex_env_f(gl::TEXTURE_ENV, gl::RGB_SCALE, 2.0);
        env_i(g, gl::COMBINE_ALPHA, gl::ADD_SIGNED);
        env_i(g, gl::SOURCE0_ALPHA, gl::PREVIOUS);
        env_i(g, gl::SOURCE1_ALPHA, other(4));
        // Unit 2: DOT3_RGBA of previous and its own texel, or MODULATE_ADD with the constant.
        g.active_texture(gl::TEXTURE2);
        env_i(g, gl::COMBINE_RGB, gl::MODULATE_ADD_ATI);
        env_i(g, gl::SOURCE0_RGB, gl::PREVIOUS);
        env_i(g, gl::SOURCE1_RGB, other(0));
        env_i(g, gl::SOURCE2_RGB, gl::CONSTANT);
        g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.5, 0.25, 0.75, 0.5]);
        env_i(g, gl::OPERAND1_RGB, gl::ONE_MINUS_SRC_COLOR);
        for i in 0..COLS * ROWS {
            let f = |n: u32| (n % 11) as f32 / 10.0;
            g.color4f(f(i * 2 + 1), f(i * 9), f(i * 4 + 3), f(i * 3 + 7));
            g.begin(gl::QUADS);
            let (x0, y0) = ((i % COLS * CELL) as f32, (i / COLS * CELL) as f32);
            for (s, t) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                for u in 0..3 {
                    let k = (i + u) as f32 * 0.25;
                    g.multi_tex_coord4f(gl::TEXTURE0 + u, s + k, t * (1.0 + k), 0.0, 1.0);
                }
                g.vertex2f(x0 + s * CELL as f32, y0 + t * CELL as f32);
            }
            g.end();
        }
    }
}

#[test]
fn combine_crossbar_chain_matches_llvmpipe() {
    judge("combine_crossbar_chain", W, H, Tolerance::DEFAULT, &chain(true), &chain(false));
}

/// The combiner compiled into a display list and restored by glPopAttrib(TEXTURE_BIT):
/// the left half draws with the listed combiner, the right half after the pop.
fn listed(use_list: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        units(g);
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        env_i(g, gl::TEXTURE_ENV_MODE, gl::COMBINE);
        env_i(g, gl::COMBINE_RGB, gl::ADD_SIGNED);
        env_i(g, gl::SOURCE1_RGB, gl::CONSTANT);
        env_i(g, gl::OPERAND0_RGB, gl::ONE_MINUS_SRC_COLOR);
        g.tex_env_f(gl::TEXTURE_ENV, gl::RGB_SCALE, 2.0);
        g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.2, 0.7, 0.4, 1.0]);
        g.end_list();
        g.push_attrib(gl::TEXTURE_BIT);
        if use_list {
            g.call_list(l);
        }
        g.color4f(0.3, 0.6, 0.9, 1.0);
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
fn combine_in_lists_and_the_attrib_stack_matches_llvmpipe() {
    judge("combine_lists", W, H, Tolerance::DEFAULT, &listed(true), &listed(false));
}

type Step<'a> = &'a dyn Fn(&mut dyn Gl);

/// After a step: glGetError and every glGetTexEnv value of unit 1 as floats and integers.
type Seen = (u32, Vec<f32>, Vec<i32>);

fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<Seen> {
    let mut pnames = vec![
        (gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE),
        (gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR),
        (gl::TEXTURE_ENV, gl::COMBINE_RGB),
        (gl::TEXTURE_ENV, gl::COMBINE_ALPHA),
        (gl::TEXTURE_ENV, gl::RGB_SCALE),
        (gl::TEXTURE_ENV, gl::ALPHA_SCALE),
        (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS),
    ];
    for j in 0..3 {
        for base in [gl::SOURCE0_RGB, gl::SOURCE0_ALPHA, gl::OPERAND0_RGB, gl::OPERAND0_ALPHA] {
            pnames.push((gl::TEXTURE_ENV, base + j));
        }
    }
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let e = g.get_error();
        g.active_texture(gl::TEXTURE1);
        let f: Vec<f32> = pnames.iter().flat_map(|&(t, p)| g.get_tex_env_fv(t, p)).collect();
        let i: Vec<i32> = pnames.iter().flat_map(|&(t, p)| g.get_tex_env_iv(t, p)).collect();
        // Invalid queries: their errors are compared too.
        let bad_f = g.get_tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_2D);
        let e1 = g.get_error();
        let bad_i = g.get_tex_env_iv(gl::TEXTURE_2D, gl::TEXTURE_ENV_MODE);
        let e2 = g.get_error();
        assert!(bad_f.is_empty() && bad_i.is_empty());
        out.push((e | e1 << 16, f, i.into_iter().chain([e2 as i32]).collect()));
    }
    out
}

#[test]
fn combine_state_and_errors_equal_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.active_texture(gl::TEXTURE1),
        &|g| env_i(g, gl::TEXTURE_ENV_MODE, gl::COMBINE),
        &|g| env_i(g, gl::COMBINE_RGB, gl::DOT3_RGBA),
        &|g| env_i(g, gl::COMBINE_RGB, gl::DOT3_RGB_EXT),
        &|g| env_i(g, gl::COMBINE_ALPHA, gl::DOT3_RGB),
        &|g| env_i(g, gl::COMBINE_ALPHA, gl::SUBTRACT),
        &|g| env_i(g, gl::COMBINE_ALPHA, gl::MODULATE_SIGNED_ADD_ATI),
        &|g| env_i(g, gl::COMBINE_RGB, gl::DECAL),
        &|g| g.tex_env_f(gl::TEXTURE_ENV, gl::COMBINE_RGB, gl::INTERPOLATE as f32),
        &|g| env_i(g, gl::SOURCE2_RGB, gl::TEXTURE7),
        &|g| env_i(g, gl::SOURCE1_RGB, gl::TEXTURE8),
        &|g| env_i(g, gl::SOURCE0_ALPHA, gl::ONE),
        &|g| env_i(g, gl::SOURCE1_ALPHA, gl::SRC_COLOR),
        &|g| env_i(g, gl::OPERAND2_RGB, gl::ONE_MINUS_SRC_ALPHA),
        &|g| env_i(g, gl::OPERAND1_ALPHA, gl::SRC_COLOR),
        &|g| env_i(g, gl::OPERAND0_ALPHA, gl::ONE_MINUS_SRC_ALPHA),
        &|g| env_i(g, gl::OPERAND1_RGB, gl::PREVIOUS),
        &|g| g.tex_env_f(gl::TEXTURE_ENV, gl::RGB_SCALE, 4.0),
        &|g| g.tex_env_f(gl::TEXTURE_ENV, gl::RGB_SCALE, 3.0),
        &|g| g.tex_env_i(gl::TEXTURE_ENV, gl::ALPHA_SCALE, 2),
        &|g| g.tex_env_f(gl::TEXTURE_ENV, gl::ALPHA_SCALE, 0.5),
        &|g| g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.25, 1.5, -0.5, 0.75]),
        &|g| g.push_attrib(gl::TEXTURE_BIT),
        &|g| {
            env_i(g, gl::COMBINE_RGB, gl::REPLACE);
            env_i(g, gl::SOURCE2_ALPHA, gl::PRIMARY_COLOR);
            g.tex_env_f(gl::TEXTURE_ENV, gl::RGB_SCALE, 1.0);
        },
        &|g| g.pop_attrib(),
        // After the pop: llvmpipe's glPopAttrib(TEXTURE_BIT) resets the unit LOD bias to 0
        // instead of restoring it (ffvk restores it, as GL 2.1 table 6.21 says).
        &|g| g.tex_env_f(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, 1.75),
        &|g| {
            // Compiled, not executed: errors come when the list runs.
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            env_i(g, gl::COMBINE_RGB, gl::ADD);
            g.tex_env_f(gl::TEXTURE_ENV, gl::ALPHA_SCALE, 5.0);
            env_i(g, gl::SOURCE0_RGB, gl::CONSTANT);
            g.end_list();
        },
        &|g| g.call_list(1),
        &|g| {
            g.begin(gl::TRIANGLES);
            env_i(g, gl::COMBINE_RGB, gl::MODULATE);
            g.end();
        },
        &|g| {
            g.begin(gl::TRIANGLES);
            let _ = g.get_tex_env_fv(gl::TEXTURE_ENV, gl::COMBINE_RGB);
            g.end();
        },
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
