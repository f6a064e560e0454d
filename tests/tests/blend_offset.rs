//! Polygon offset (fill / line / point), blend equations, the blend constant and separate
//! blend factors, each rendered by ffvk and real GL (llvmpipe) with a negative control,
//! and their glGet / glIsEnabled / PushAttrib / display-list state and errors compared
//! with real GL's.

use ffvk::{gl, Gl};
use ffvk_gl::blend::{BLEND_DST_ALPHA, BLEND_DST_RGB, BLEND_EQUATION_ALPHA, BLEND_SRC_ALPHA, BLEND_SRC_RGB};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

fn clear(g: &mut dyn Gl) {
    g.clear_color(0.1, 0.12, 0.2, 1.0);
    g.clear_depth(1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
}

/// A perspective camera looking at a box turned so that every face is sloped in depth.
fn camera(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.frustum(-0.8, 0.8, -0.6, 0.6, 1.0, 10.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.translate_f(0.0, 0.0, -3.2);
    g.rotate_f(33.0, 1.0, 0.0, 0.0);
    g.rotate_f(41.0, 0.0, 1.0, 0.0);
}

/// A unit box of 6 faces, each 4×4 triangle pairs, faces coloured unless `color` is given.
fn grid_box(g: &mut dyn Gl, color: Option<[f32; 3]>) {
    const N: usize = 4;
    // (origin, edge u, edge v, colour) per face.
    type V = [f32; 3];
    let faces: [(V, V, V, V); 6] = [
        ([-1.0, -1.0, 1.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [1.0, 0.3, 0.2]),
        ([1.0, -1.0, -1.0], [-2.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.2, 0.9, 0.3]),
        ([-1.0, -1.0, -1.0], [0.0, 0.0, 2.0], [0.0, 2.0, 0.0], [0.3, 0.4, 1.0]),
        ([1.0, -1.0, 1.0], [0.0, 0.0, -2.0], [0.0, 2.0, 0.0], [1.0, 0.9, 0.2]),
        ([-1.0, 1.0, 1.0], [2.0, 0.0, 0.0], [0.0, 0.0, -2.0], [0.2, 0.9, 0.9]),
        ([-1.0, -1.0, -1.0], [2.0, 0.0, 0.0], [0.0, 0.0, 2.0], [0.9, 0.3, 0.9]),
    ];
    g.begin(gl::TRIANGLES);
    for (o, u, v, c) in faces {
        let [r, gg, b] = color.unwrap_or(c);
        g.color3f(r, gg, b);
        let p = |i: usize, j: usize| {
            let (s, t) = (i as f32 / N as f32, j as f32 / N as f32);
            [0, 1, 2].map(|k| (o[k] + s * u[k] + t * v[k]) * 0.8)
        };
        for i in 0..N {
            for j in 0..N {
                for (a, bb) in [(0, 0), (1, 0), (1, 1), (0, 0), (1, 1), (0, 1)] {
                    let [x, y, z] = p(i + a, j + bb);
                    g.vertex3f(x, y, z);
                }
            }
        }
    }
    g.end();
}

/// The classic hidden-line outline: a filled pass pushed back with POLYGON_OFFSET_FILL,
/// then a GL_LINE pass over it in black. Control: no offset (the lines stitch).
#[test]
fn offset_fill_outline() {
    let scene = |offset: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            camera(g);
            g.enable(gl::DEPTH_TEST);
            g.polygon_offset(1.0, 1.0);
            if offset {
                g.enable(gl::POLYGON_OFFSET_FILL);
            }
            grid_box(g, None);
            g.disable(gl::POLYGON_OFFSET_FILL);
            g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
            grid_box(g, Some([0.0, 0.0, 0.0]));
        }
    };
    judge("offset_fill_outline", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// The same outline with the lines pulled forward instead (POLYGON_OFFSET_LINE on the
/// GL_LINE pass, negative offset). Control: POLYGON_OFFSET_FILL enabled instead, which
/// does not apply to the GL_LINE pass.
#[test]
fn offset_line_outline() {
    let scene = |cap: GLenum| {
        move |g: &mut dyn Gl| {
            clear(g);
            camera(g);
            g.enable(gl::DEPTH_TEST);
            grid_box(g, None);
            g.polygon_offset(-1.0, -1.0);
            g.enable(cap);
            g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
            grid_box(g, Some([0.0, 0.0, 0.0]));
        }
    };
    judge(
        "offset_line_outline",
        W,
        H,
        Tolerance::DEFAULT,
        &scene(gl::POLYGON_OFFSET_LINE),
        &scene(gl::POLYGON_OFFSET_FILL),
    );
}

/// A coplanar decal on a sloped plane, drawn after it with a negative offset; a GL_LINES
/// primitive drawn on the plane with POLYGON_OFFSET_LINE on (lines are never offset, so
/// it z-fights / hides the same way in both). Control: the decal without offset.
#[test]
fn offset_coplanar_decal() {
    let scene = |offset: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            camera(g);
            g.enable(gl::DEPTH_TEST);
            let quad = |g: &mut dyn Gl, c: [f32; 3], s: f32| {
                g.color3f(c[0], c[1], c[2]);
                g.begin(gl::QUADS);
                for (x, z) in [(-s, -s), (s, -s), (s, s), (-s, s)] {
                    g.vertex3f(x, 0.1 + 0.3 * x, z);
                }
                g.end();
            };
            quad(g, [0.3, 0.7, 0.3], 1.3);
            g.polygon_offset(-2.0, -2.0);
            if offset {
                g.enable(gl::POLYGON_OFFSET_FILL);
            }
            quad(g, [0.9, 0.2, 0.4], 0.7);
            g.disable(gl::POLYGON_OFFSET_FILL);
            g.enable(gl::POLYGON_OFFSET_POINT);
            g.polygon_mode(gl::FRONT_AND_BACK, gl::POINT);
            g.point_size(3.0);
            quad(g, [1.0, 1.0, 1.0], 1.0);
        }
    };
    judge("offset_coplanar_decal", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Units only, on flat quads: strip `i` draws a quad 10 "r" (2^-24) behind a reference
/// quad at window depth `depth`, with offset units `-4i·scale`; where the strips start to
/// show it measures how many depth steps one unit is (Mesa: two).
fn units_scene(depth: f64, scale: f32) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        clear(g);
        ortho_window(g, W, H);
        g.enable(gl::DEPTH_TEST);
        // glOrtho(near -1, far 1): window z = 0.5 - z / 2.
        let z_of = |d: f64| ((0.5 - d) * 2.0) as f32;
        let r = 2.0f64.powi(-24);
        g.color3f(0.2, 0.3, 0.9);
        g.begin(gl::QUADS);
        for (x, y) in [(0.0, 0.0), (W as f32, 0.0), (W as f32, H as f32), (0.0, H as f32)] {
            g.vertex3f(x, y, z_of(depth));
        }
        g.end();
        g.enable(gl::POLYGON_OFFSET_FILL);
        g.color3f(1.0, 0.8, 0.1);
        for i in 0..16 {
            g.polygon_offset(0.0, -4.0 * i as f32 * scale);
            let x0 = i as f32 * 10.0;
            g.begin(gl::QUADS);
            for (x, y) in [(x0, 10.0), (x0 + 10.0, 10.0), (x0 + 10.0, 110.0), (x0, 110.0)] {
                g.vertex3f(x, y, z_of(depth + 10.0 * r));
            }
            g.end();
        }
    }
}

/// GL's units map onto Vulkan's constant factor as llvmpipe scales them, at a depth
/// where a 32-bit float depth buffer and llvmpipe's 24-bit one resolve the same steps.
/// Control: half the units (the threshold moves by a strip).
#[test]
fn offset_units_scale() {
    judge("offset_units_scale", W, H, Tolerance::DEFAULT, &units_scene(0.75, 1.0), &units_scene(0.75, 0.5));
}

/// Factor only: strip `i` draws, behind a quad sloped in x (depth 0.2 → 0.9 across the
/// window), the same quad 3.25 slopes further back with factor `-0.5i`.
/// Control: the factor doubled.
fn factor_scene(scale: f32) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        clear(g);
        ortho_window(g, W, H);
        g.enable(gl::DEPTH_TEST);
        let slope = 0.7 / W as f64;
        let z_at = |x: f32, back: f64| ((0.5 - (0.2 + slope * x as f64 + back * slope)) * 2.0) as f32;
        let quad = |g: &mut dyn Gl, x0: f32, x1: f32, y0: f32, y1: f32, back: f64| {
            g.begin(gl::QUADS);
            for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
                g.vertex3f(x, y, z_at(x, back));
            }
            g.end();
        };
        g.color3f(0.2, 0.3, 0.9);
        quad(g, 0.0, W as f32, 0.0, H as f32, 0.0);
        g.enable(gl::POLYGON_OFFSET_FILL);
        g.color3f(1.0, 0.8, 0.1);
        for i in 0..16 {
            g.polygon_offset(-0.5 * i as f32 * scale, 0.0);
            let x0 = i as f32 * 10.0;
            quad(g, x0, x0 + 10.0, 10.0, 110.0, 3.25);
        }
    }
}

#[test]
fn offset_factor_scale() {
    judge("offset_factor_scale", W, H, Tolerance::DEFAULT, &factor_scene(1.0), &factor_scene(2.0));
}

/// Base quads, then overlapping quads drawn with `eq` as glBlendEquation (columns: five
/// source colours and alphas) and factors SRC_ALPHA / ONE.
fn equation_scene(eq: GLenum) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        clear(g);
        ortho_window(g, W, H);
        let rect = |g: &mut dyn Gl, c: [f32; 4], x0: f32, y0: f32, x1: f32, y1: f32| {
            g.color4f(c[0], c[1], c[2], c[3]);
            g.begin(gl::QUADS);
            for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
                g.vertex2f(x, y);
            }
            g.end();
        };
        rect(g, [0.6, 0.5, 0.3, 0.7], 10.0, 10.0, 150.0, 70.0);
        g.enable(gl::BLEND);
        g.blend_func(gl::SRC_ALPHA, gl::ONE);
        g.blend_equation(eq);
        let srcs = [
            [0.9, 0.2, 0.1, 1.0],
            [0.1, 0.8, 0.3, 0.6],
            [0.3, 0.3, 0.9, 0.8],
            [1.0, 1.0, 0.2, 0.4],
            [0.5, 0.1, 0.7, 0.9],
        ];
        for (i, c) in srcs.into_iter().enumerate() {
            let x = 14.0 + 28.0 * i as f32;
            rect(g, c, x, 40.0, x + 24.0, 110.0);
        }
    }
}

#[test]
fn blend_equations() {
    let eqs = [gl::FUNC_ADD, gl::FUNC_SUBTRACT, gl::FUNC_REVERSE_SUBTRACT, gl::MIN, gl::MAX];
    for (i, &eq) in eqs.iter().enumerate() {
        let other = eqs[(i + 1) % eqs.len()];
        judge(&format!("blend_eq_{eq:04x}"), W, H, Tolerance::DEFAULT, &equation_scene(eq), &equation_scene(other));
    }
}

/// The constant-colour factors and separate functions / equations (alpha is read back
/// too). `variant` picks the scene's blend setup; the control uses another.
fn constant_scene(variant: usize) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        clear(g);
        ortho_window(g, W, H);
        let rect = |g: &mut dyn Gl, c: [f32; 4], x0: f32, y0: f32, x1: f32, y1: f32| {
            g.color4f(c[0], c[1], c[2], c[3]);
            g.begin(gl::QUADS);
            for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
                g.vertex2f(x, y);
            }
            g.end();
        };
        rect(g, [0.2, 0.6, 0.8, 0.5], 10.0, 10.0, 150.0, 70.0);
        g.enable(gl::BLEND);
        g.blend_color(0.9, 0.4, 0.1, 0.3);
        match variant {
            0 => g.blend_func(gl::CONSTANT_COLOR, gl::ONE_MINUS_CONSTANT_COLOR),
            1 => g.blend_func(gl::CONSTANT_ALPHA, gl::ONE_MINUS_CONSTANT_ALPHA),
            2 => {
                g.blend_func_separate(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA, gl::ONE, gl::ZERO);
                g.blend_equation_separate(gl::FUNC_ADD, gl::MAX);
            }
            _ => {
                g.blend_func_separate(gl::ONE_MINUS_CONSTANT_COLOR, gl::CONSTANT_ALPHA, gl::CONSTANT_COLOR, gl::ONE);
                g.blend_equation_separate(gl::FUNC_REVERSE_SUBTRACT, gl::FUNC_ADD);
            }
        }
        let srcs = [[0.9, 0.2, 0.1, 1.0], [0.1, 0.8, 0.3, 0.6], [0.3, 0.3, 0.9, 0.2], [1.0, 1.0, 0.2, 0.4]];
        for (i, c) in srcs.into_iter().enumerate() {
            let x = 14.0 + 34.0 * i as f32;
            rect(g, c, x, 40.0, x + 30.0, 110.0);
        }
    }
}

#[test]
fn blend_constant_and_separate() {
    for v in 0..4 {
        judge(&format!("blend_const_{v}"), W, H, Tolerance::DEFAULT, &constant_scene(v), &constant_scene((v + 1) % 4));
    }
}

/// Blend colour, equation, separate factors and polygon offset compiled into a display
/// list and called: the list replays them. Control: the list without the equation.
fn list_scene(with_eq: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        g.blend_color(0.3, 0.6, 0.9, 0.5);
        if with_eq {
            g.blend_equation_separate(gl::FUNC_REVERSE_SUBTRACT, gl::FUNC_ADD);
        }
        g.blend_func_separate(gl::CONSTANT_COLOR, gl::ONE, gl::ONE, gl::ZERO);
        g.polygon_offset(-2.0, -2.0);
        g.end_list();
        constant_scene(0)(g);
        g.call_list(l);
        g.enable(gl::POLYGON_OFFSET_FILL);
        g.color4f(0.8, 0.5, 0.2, 1.0);
        window_quad(g, 20.0, 20.0, 140.0, 60.0);
    }
}

#[test]
fn blend_state_in_display_list() {
    judge("blend_list", W, H, Tolerance::DEFAULT, &list_scene(true), &list_scene(false));
}

/// The queried state after `f`, and glGetError after each step, on one implementation.
/// Records the state at a named step of a script.
type Snap<'a> = dyn FnMut(&mut dyn Gl, &str) + 'a;

fn state_log(g: &mut dyn Gl, f: &dyn Fn(&mut dyn Gl, &mut Snap<'_>)) -> Vec<String> {
    let mut log = Vec::new();
    let mut snap = |g: &mut dyn Gl, what: &str| {
        let e = g.get_error();
        let mut s = format!("{what}: err {e:#x}");
        for p in [BLEND_SRC_RGB, BLEND_DST_RGB, BLEND_SRC_ALPHA, BLEND_DST_ALPHA, gl::BLEND_SRC, gl::BLEND_DST] {
            s += &format!(" {:?}", g.get_integer_v(p));
        }
        for p in [gl::BLEND_EQUATION, BLEND_EQUATION_ALPHA] {
            s += &format!(" {:?}", g.get_integer_v(p));
        }
        s += &format!(" color {:?}", g.get_float_v(gl::BLEND_COLOR));
        s += &format!(
            " off {:?} {:?}",
            g.get_float_v(gl::POLYGON_OFFSET_FACTOR),
            g.get_float_v(gl::POLYGON_OFFSET_UNITS)
        );
        for c in [gl::POLYGON_OFFSET_FILL, gl::POLYGON_OFFSET_LINE, gl::POLYGON_OFFSET_POINT, gl::BLEND] {
            s += &format!(" {}", g.is_enabled(c) as u8);
        }
        s += &format!(" err {:#x}", g.get_error());
        log.push(s);
    };
    f(g, &mut snap);
    log
}

fn state_script(g: &mut dyn Gl, snap: &mut Snap<'_>) {
    snap(g, "initial");
    g.blend_color(0.25, -0.5, 1.5, 0.75);
    snap(g, "blend color (clamped)");
    g.blend_equation(gl::MIN);
    snap(g, "equation MIN");
    g.blend_equation_separate(gl::FUNC_SUBTRACT, gl::MAX);
    snap(g, "equation separate");
    g.blend_equation(gl::BLEND_SRC);
    snap(g, "bad equation");
    g.blend_equation_separate(gl::FUNC_ADD, gl::ONE);
    snap(g, "bad alpha equation");
    g.blend_func_separate(gl::CONSTANT_COLOR, gl::ONE_MINUS_CONSTANT_ALPHA, gl::DST_ALPHA, gl::SRC_COLOR);
    snap(g, "func separate");
    g.blend_func_separate(gl::ONE, gl::ONE, gl::ONE, gl::FUNC_ADD);
    snap(g, "bad func separate");
    g.polygon_offset(1.5, -2.0);
    g.enable(gl::POLYGON_OFFSET_FILL);
    g.enable(gl::POLYGON_OFFSET_POINT);
    snap(g, "offset");
    g.push_attrib(gl::POLYGON_BIT | gl::COLOR_BUFFER_BIT);
    g.polygon_offset(3.0, 4.0);
    g.disable(gl::POLYGON_OFFSET_FILL);
    g.enable(gl::POLYGON_OFFSET_LINE);
    g.blend_func(gl::ZERO, gl::SRC_ALPHA);
    g.blend_equation(gl::FUNC_REVERSE_SUBTRACT);
    g.blend_color(0.1, 0.2, 0.3, 0.4);
    g.enable(gl::BLEND);
    snap(g, "pushed and changed");
    g.pop_attrib();
    snap(g, "popped");
    g.push_attrib(gl::ENABLE_BIT);
    g.disable(gl::POLYGON_OFFSET_POINT);
    g.enable(gl::POLYGON_OFFSET_LINE);
    g.polygon_offset(7.0, 8.0);
    g.pop_attrib();
    snap(g, "enable bit popped (values kept)");
    let list = g.gen_lists(1);
    g.new_list(list, gl::COMPILE);
    g.blend_color(0.5, 0.5, 0.5, 0.5);
    g.blend_equation(gl::MAX);
    g.blend_func_separate(gl::ONE, gl::ZERO, gl::ZERO, gl::ONE);
    g.polygon_offset(-1.0, -1.0);
    g.end_list();
    snap(g, "compiled (no effect)");
    g.call_list(list);
    snap(g, "called");
    g.begin(gl::TRIANGLES);
    g.polygon_offset(9.0, 9.0);
    g.end();
    snap(g, "inside begin");
}

#[test]
fn state_queries_and_errors_match_real_gl() {
    let theirs = state_log(&mut ref_gl(W, H), &state_script);
    let (mut ctx, log) = validated_context(W, H);
    let ours = state_log(&mut ctx, &state_script);
    teardown(ctx, &log);
    for (o, t) in ours.iter().zip(&theirs) {
        assert_eq!(o, t, "ffvk vs real GL");
    }
    assert_eq!(ours.len(), theirs.len());
}

/// The same below depth 0.5, where a 32-bit float buffer's step is half a 24-bit one's:
/// ffvk's default framebuffer is 24-bit unorm like llvmpipe's, so units agree here too.
#[test]
fn offset_units_low_depth() {
    judge("offset_units_low", W, H, Tolerance::DEFAULT, &units_scene(0.3, 1.0), &units_scene(0.3, 0.5));
}
