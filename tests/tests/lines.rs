//! Wide lines and line stipple, rendered by ffvk and real GL (llvmpipe) with a negative
//! control, and their glGet / glIsEnabled / PushAttrib / display-list state and errors
//! compared with real GL's.

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

fn setup(g: &mut dyn Gl) {
    g.clear_color(0.05, 0.05, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    ortho_window(g, W, H);
}

/// A fan of coloured segments at many angles (x- and y-major, both directions), their
/// ends off the pixel centres, so every rasterisation rule shows.
fn star(g: &mut dyn Gl, cx: f32, cy: f32, r: f32, mode: u32) {
    g.begin(mode);
    for i in 0..24 {
        let a = i as f32 * std::f32::consts::TAU / 24.0 + 0.05;
        g.color3f(0.3 + 0.7 * (i % 3) as f32 / 2.0, 0.3 + 0.7 * (i % 4) as f32 / 3.0, 1.0 - (i % 5) as f32 / 5.0);
        g.vertex2f(cx + 0.37, cy + 0.21);
        g.vertex2f(cx + r * a.cos(), cy + r * a.sin());
    }
    g.end();
}

/// A zig-zag strip across the window.
fn zigzag(g: &mut dyn Gl, y: f32, mode: u32) {
    g.begin(mode);
    for i in 0..9 {
        let x = 6.3 + i as f32 * 18.7;
        g.color3f(1.0, 0.4 + 0.07 * i as f32, 0.2);
        g.vertex2f(x, y + if i % 2 == 0 { 0.0 } else { 13.4 });
    }
    g.end();
}

fn wide_scene(width: f32) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        g.line_width(width);
        star(g, 40.0, 60.0, 36.0, gl::LINES);
        g.line_width(width * 0.5 + 0.75);
        star(g, 118.0, 80.0, 30.0, gl::LINES);
        zigzag(g, 8.0, gl::LINE_STRIP);
    }
}

/// GL's aliased wide lines: pixel columns (x-major) or rows (y-major) `width` pixels
/// high, at widths 5 and 3.25 (not rounded by llvmpipe). Control: 1-pixel lines.
#[test]
fn wide_lines() {
    judge("wide_lines", W, H, Tolerance::DEFAULT, &wide_scene(5.0), &wide_scene(1.0));
}

/// Wide lines from polygon mode LINE, in a display list (the width is compiled), with
/// the width changing between consecutive draws. Control: the last width kept.
#[test]
fn wide_polygon_outlines_in_lists() {
    let scene = |widths: [f32; 3]| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            for (i, w) in widths.iter().enumerate() {
                g.line_width(*w);
                let x = 10.0 + 50.0 * i as f32;
                g.color3f(1.0, 0.3 * i as f32, 1.0 - 0.4 * i as f32);
                g.begin(gl::TRIANGLES);
                g.vertex2f(x, 10.0);
                g.vertex2f(x + 40.3, 20.0);
                g.vertex2f(x + 10.0, 100.6);
                g.end();
            }
            g.end_list();
            g.line_width(1.0);
            g.call_list(l);
        }
    };
    judge("wide_polygon_outlines", W, H, Tolerance::DEFAULT, &scene([6.0, 2.0, 4.0]), &scene([4.0, 4.0, 4.0]));
}

fn stipple_scene(strip_mode: u32, factor: i32) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        g.enable(gl::LINE_STIPPLE);
        g.line_stipple(factor, 0x3F1B);
        star(g, 40.0, 64.0, 38.0, gl::LINES);
        g.line_stipple(factor + 1, 0x0F0F);
        zigzag(g, 8.0, strip_mode);
        g.line_width(3.0);
        g.line_stipple(2, 0x5555 ^ 0x0FF0);
        zigzag(g, 40.0, strip_mode);
        g.begin(gl::LINE_LOOP);
        for (x, y) in [(90.0, 70.0), (150.0, 75.0), (140.0, 112.0), (96.0, 104.0)] {
            g.color3f(0.2, 1.0, 0.5);
            g.vertex2f(x, y);
        }
        g.end();
    }
}

/// Stippled GL_LINES (pattern restarts per segment), strips (it runs on along the strip),
/// a wide stippled strip and a stippled loop. Control: the strips as GL_LINES pairs would
/// restart the pattern — here the zig-zags are drawn unstippled-equivalent by changing
/// the factor, and the strip continuation is checked by `stipple_continues_along_strips`.
#[test]
fn stippled_lines() {
    judge("stippled_lines", W, H, Tolerance::DEFAULT, &stipple_scene(gl::LINE_STRIP, 1), &|g: &mut dyn Gl| {
        let s = stipple_scene(gl::LINE_STRIP, 1);
        s(g);
        g.disable(gl::LINE_STIPPLE);
        star(g, 40.0, 64.0, 38.0, gl::LINES);
        zigzag(g, 8.0, gl::LINE_STRIP);
    });
}

/// A long stippled strip of short segments: GL continues the pattern across vertices.
/// Control: the same segments as separate GL_LINES, where the pattern restarts.
#[test]
fn stipple_continues_along_strips() {
    let scene = |as_lines: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.enable(gl::LINE_STIPPLE);
            g.line_stipple(3, 0x00FF);
            g.color3f(1.0, 1.0, 0.3);
            for row in 0..10 {
                let y = 6.5 + row as f32 * 11.0;
                let pts: Vec<(f32, f32)> = (0..24).map(|i| (3.0 + i as f32 * 6.6, y + (i % 2) as f32 * 3.0)).collect();
                if as_lines {
                    g.begin(gl::LINES);
                    for p in pts.windows(2) {
                        g.vertex2f(p[0].0, p[0].1);
                        g.vertex2f(p[1].0, p[1].1);
                    }
                } else {
                    g.begin(gl::LINE_STRIP);
                    for p in &pts {
                        g.vertex2f(p.0, p.1);
                    }
                }
                g.end();
            }
        }
    };
    judge("stipple_strips", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// One step of a state sequence.
type Step<'a> = &'a dyn Fn(&mut dyn Gl);

/// After a step: glGetError, LINE_STIPPLE and LINE_SMOOTH enables, line values as floats
/// and integers.
type Seen = (u32, [bool; 2], Vec<f32>, Vec<i32>);

fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<Seen> {
    let pnames = [
        gl::LINE_WIDTH,
        gl::LINE_STIPPLE_PATTERN,
        gl::LINE_STIPPLE_REPEAT,
        gl::ALIASED_LINE_WIDTH_RANGE,
        gl::SMOOTH_LINE_WIDTH_RANGE,
        gl::LINE_WIDTH_GRANULARITY,
    ];
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let e = g.get_error();
        let on = [g.is_enabled(gl::LINE_STIPPLE), g.is_enabled(gl::LINE_SMOOTH)];
        let f: Vec<f32> = pnames.iter().flat_map(|&p| g.get_float_v(p)).collect();
        let i: Vec<i32> = pnames.iter().flat_map(|&p| g.get_integer_v(p)).collect();
        out.push((e, on, f, i));
    }
    out
}

#[test]
fn line_state_and_errors_equal_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.line_width(3.5),
        &|g| g.line_width(0.0),
        &|g| g.line_width(-2.0),
        &|g| g.line_width(1000.0),
        &|g| g.line_stipple(0, 0x1234),
        &|g| g.line_stipple(300, 0xABCD),
        &|g| g.line_stipple(-5, 0xFFFF),
        &|g| g.line_stipple(7, 0x00F0),
        &|g| g.enable(gl::LINE_STIPPLE),
        &|g| g.enable(gl::LINE_SMOOTH),
        &|g| g.push_attrib(gl::LINE_BIT),
        &|g| {
            g.line_width(2.0);
            g.line_stipple(2, 0x0101);
            g.disable(gl::LINE_STIPPLE);
            g.disable(gl::LINE_SMOOTH);
        },
        &|g| g.pop_attrib(),
        &|g| g.push_attrib(gl::ENABLE_BIT),
        &|g| {
            g.disable(gl::LINE_STIPPLE);
            g.line_stipple(9, 0x0909);
        },
        &|g| g.pop_attrib(),
        &|g| {
            // Compiled, not executed: errors come when the list runs.
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.line_width(0.0);
            g.line_stipple(4, 0x4444);
            g.line_width(6.0);
            g.end_list();
        },
        &|g| g.call_list(1),
        &|g| {
            g.begin(gl::LINES);
            g.line_stipple(5, 0x5555);
            g.end();
        },
        &|g| {
            g.begin(gl::LINES);
            g.line_width(2.0);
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
            "step {i}: ffvk (error, [STIPPLE, SMOOTH], floats, ints) {a:?}\n  llvmpipe {b:?}"
        );
    }
}

/// GL_LINE_SMOOTH with the usual blend: coverage in alpha, widths 1, 2.5 and 4.
/// Control: aliased lines.
#[test]
fn smooth_lines() {
    let scene = |smooth: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            if smooth {
                g.enable(gl::LINE_SMOOTH);
            }
            g.enable(gl::BLEND);
            g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
            star(g, 40.0, 60.0, 36.0, gl::LINES);
            g.line_width(2.5);
            star(g, 118.0, 80.0, 30.0, gl::LINES);
            g.line_width(4.0);
            zigzag(g, 8.0, gl::LINE_STRIP);
            g.enable(gl::LINE_STIPPLE);
            g.line_stipple(2, 0x33FF);
            g.line_width(2.0);
            zigzag(g, 40.0, gl::LINE_STRIP);
        }
    };
    judge("smooth_lines", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}
