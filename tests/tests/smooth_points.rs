//! GL_POINT_SMOOTH and GL_POLYGON_SMOOTH, rendered by ffvk and real GL (llvmpipe).
//!
//! Measured on llvmpipe (Mesa 22.3) with these scenes: smooth points are Mesa's draw-module
//! squares of side max(size, 2) with the circle cut out and the inner disc's alpha scaled
//! (glsl/ff.frag has the formula); smooth polygons are rasterised exactly as aliased ones
//! (`llvmpipe_polygon_smooth_is_aliased`), which ffvk matches (docs/PORTING.md says why
//! that is GL).

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

fn setup(g: &mut dyn Gl) {
    g.clear_color(0.05, 0.05, 0.1, 0.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    ortho_window(g, W, H);
}

/// Rows of points at sub-pixel offsets (centres, corners, in between), one size per row.
fn point_rows(g: &mut dyn Gl, sizes: &[f32]) {
    for (row, &s) in sizes.iter().enumerate() {
        g.point_size(s);
        g.begin(gl::POINTS);
        for i in 0..8 {
            let f = i as f32 * 0.13;
            g.color4f(0.3 + 0.08 * i as f32, 1.0 - 0.1 * row as f32, 0.4, 0.6 + 0.05 * i as f32);
            g.vertex2f(10.0 + i as f32 * 19.0 + f, 10.0 + row as f32 * 17.0 + 0.5 * f);
        }
        g.end();
    }
}

/// The usual antialiasing blend (what GL programs pair POINT_SMOOTH with).
fn blend(g: &mut dyn Gl) {
    g.enable(gl::BLEND);
    g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
}

/// GL_POINT_SMOOTH at sizes 1 to 16, integer and not, with blending. Control: the same
/// points aliased (square).
#[test]
fn smooth_points_sizes() {
    let scene = |smooth: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            blend(g);
            if smooth {
                g.enable(gl::POINT_SMOOTH);
            }
            point_rows(g, &[1.0, 2.0, 3.5, 5.0, 8.0, 11.25]);
            g.point_size(16.0);
            g.begin(gl::POINTS);
            g.color4f(1.0, 0.8, 0.2, 1.0);
            g.vertex2f(140.3, 108.0);
            g.vertex2f(110.0, 108.5);
            g.end();
        }
    };
    judge("smooth_points_sizes", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// GL_POINT_SMOOTH without blending (the fragments' alpha is written). Control: aliased.
#[test]
fn smooth_points_unblended() {
    let scene = |smooth: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            if smooth {
                g.enable(gl::POINT_SMOOTH);
            }
            point_rows(g, &[4.0, 6.0, 7.0, 9.5, 13.0, 14.0]);
        }
    };
    judge("smooth_points_unblended", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// GL_POINT_SPRITE on overrides GL_POINT_SMOOTH: square textured sprites. Control: the
/// sprites smoothed (what ignoring the override would draw).
#[test]
fn point_sprite_overrides_smooth() {
    let scene = |sprite: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.enable(gl::POINT_SMOOTH);
            if sprite {
                g.enable(ffvk_gl::points::POINT_SPRITE);
            }
            point_rows(g, &[6.0, 9.0, 12.0, 16.0]);
        }
    };
    judge("point_sprite_overrides_smooth", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// Smooth points with distance attenuation and the size clamp in a perspective view.
/// Control: aliased points.
#[test]
fn smooth_points_attenuated() {
    let scene = |smooth: bool| {
        move |g: &mut dyn Gl| {
            g.clear_color(0.05, 0.05, 0.1, 0.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.viewport(0, 0, W as i32, H as i32);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.frustum(-0.8, 0.8, -0.6, 0.6, 1.0, 40.0);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            blend(g);
            if smooth {
                g.enable(gl::POINT_SMOOTH);
            }
            g.point_size(30.0);
            g.point_parameter_fv(ffvk_gl::points::POINT_DISTANCE_ATTENUATION, &[0.0, 0.5, 0.05]);
            g.point_parameter_f(ffvk_gl::points::POINT_SIZE_MIN, 2.0);
            g.point_parameter_f(ffvk_gl::points::POINT_SIZE_MAX, 18.0);
            g.begin(gl::POINTS);
            for j in 0..4 {
                for i in 0..8 {
                    let z = -1.5 - 2.3 * i as f32 - 0.7 * j as f32;
                    g.color4f(1.0, 0.25 * j as f32, 0.12 * i as f32, 0.9);
                    g.vertex3f((-0.55 + 0.16 * i as f32) * -z, (-0.4 + 0.27 * j as f32) * -z, z);
                }
            }
            g.end();
        }
    };
    judge("smooth_points_attenuated", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// GL_POINT_SMOOTH through a display list, glPushAttrib(POINT_BIT) and glIsEnabled.
#[test]
fn smooth_points_state_in_lists_and_attribs() {
    let scene = |g: &mut dyn Gl| {
        setup(g);
        let list = g.gen_lists(1);
        g.new_list(list, gl::COMPILE);
        g.enable(gl::POINT_SMOOTH);
        g.end_list();
        g.push_attrib(gl::POINT_BIT);
        g.call_list(list);
        assert!(g.is_enabled(gl::POINT_SMOOTH));
        point_rows(g, &[7.0, 10.0]);
        g.pop_attrib();
        assert!(!g.is_enabled(gl::POINT_SMOOTH));
        g.translate_f(0.0, 40.0, 0.0);
        point_rows(g, &[7.0, 10.0]);
    };
    let control = |g: &mut dyn Gl| {
        setup(g);
        point_rows(g, &[7.0, 10.0]);
        g.translate_f(0.0, 40.0, 0.0);
        point_rows(g, &[7.0, 10.0]);
    };
    judge("smooth_points_state", W, H, Tolerance::DEFAULT, &scene, &control);
}

/// Polygons of every kind with alpha below 1: triangles, a quad, a polygon, a strip.
fn polygons(g: &mut dyn Gl) {
    g.begin(gl::TRIANGLES);
    g.color4f(1.0, 0.3, 0.2, 0.8);
    g.vertex2f(5.2, 6.1);
    g.vertex2f(70.7, 19.3);
    g.color4f(0.2, 0.9, 0.3, 0.6);
    g.vertex2f(22.4, 63.6);
    g.vertex2f(150.3, 8.2);
    g.vertex2f(133.1, 70.9);
    g.color4f(0.3, 0.4, 1.0, 0.9);
    g.vertex2f(88.6, 41.5);
    g.end();
    g.begin(gl::QUADS);
    g.color4f(0.9, 0.9, 0.2, 0.7);
    g.vertex2f(12.3, 75.2);
    g.vertex2f(58.9, 71.4);
    g.vertex2f(63.2, 113.7);
    g.vertex2f(9.6, 108.1);
    g.end();
    g.begin(gl::POLYGON);
    g.color4f(0.2, 0.8, 0.9, 0.5);
    for i in 0..7 {
        let a = i as f32 * std::f32::consts::TAU / 7.0 + 0.3;
        g.vertex2f(100.0 + 22.5 * a.cos(), 92.0 + 21.3 * a.sin());
    }
    g.end();
    g.begin(gl::TRIANGLE_STRIP);
    g.color4f(1.0, 0.5, 0.9, 0.75);
    for i in 0..6 {
        g.vertex2f(128.0 + 5.7 * i as f32, 30.0 + 17.3 * (i % 2) as f32 + 0.37 * i as f32);
    }
    g.end();
}

/// The polygons' edges as smooth lines: what an implementation with fractional edge
/// coverage adds to the aliased polygons (the negative control).
fn edge_lines(g: &mut dyn Gl) {
    g.enable(gl::BLEND);
    g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
    g.enable(gl::LINE_SMOOTH);
    g.color4f(1.0, 1.0, 1.0, 0.5);
    let loops: [&[(f32, f32)]; 3] = [
        &[(5.2, 6.1), (70.7, 19.3), (22.4, 63.6)],
        &[(150.3, 8.2), (133.1, 70.9), (88.6, 41.5)],
        &[(12.3, 75.2), (58.9, 71.4), (63.2, 113.7), (9.6, 108.1)],
    ];
    for l in loops {
        g.begin(gl::LINE_LOOP);
        for &(x, y) in l {
            g.vertex2f(x, y);
        }
        g.end();
    }
    g.begin(gl::LINE_LOOP);
    for i in 0..7 {
        let a = i as f32 * std::f32::consts::TAU / 7.0 + 0.3;
        g.vertex2f(100.0 + 22.5 * a.cos(), 92.0 + 21.3 * a.sin());
    }
    g.end();
}

/// GL_POLYGON_SMOOTH with GL's polygon-antialiasing blend (SRC_ALPHA_SATURATE, ONE) and
/// with the usual one. Control: the same polygons with smoothed edges drawn over them.
#[test]
fn smooth_polygons() {
    let scene = |control: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.enable(gl::BLEND);
            g.blend_func(gl::SRC_ALPHA_SATURATE, gl::ONE);
            g.enable(gl::POLYGON_SMOOTH);
            polygons(g);
            g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
            g.translate_f(2.6, 3.3, 0.0);
            polygons(g);
            if control {
                edge_lines(g);
            }
        }
    };
    judge("smooth_polygons", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// GL_POLYGON_SMOOTH without blending, through a display list and glPushAttrib
/// (POLYGON_BIT). Control: the smoothed edges drawn over the polygons.
#[test]
fn smooth_polygons_unblended_in_lists() {
    let scene = |control: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            let list = g.gen_lists(1);
            g.new_list(list, gl::COMPILE);
            g.enable(gl::POLYGON_SMOOTH);
            polygons(g);
            g.end_list();
            g.push_attrib(gl::POLYGON_BIT);
            g.call_list(list);
            assert!(g.is_enabled(gl::POLYGON_SMOOTH));
            g.pop_attrib();
            assert!(!g.is_enabled(gl::POLYGON_SMOOTH));
            if control {
                edge_lines(g);
            }
        }
    };
    judge("smooth_polygons_unblended", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// The measurement behind ffvk's GL_POLYGON_SMOOTH: llvmpipe's smooth polygons are its
/// aliased polygons, bit for bit (no fractional coverage along the edges).
#[test]
fn llvmpipe_polygon_smooth_is_aliased() {
    let scene = |smooth: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.enable(gl::BLEND);
            g.blend_func(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
            if smooth {
                g.enable(gl::POLYGON_SMOOTH);
            }
            polygons(g);
        }
    };
    let smooth = render_ref(W, H, &scene(true));
    let aliased = render_ref(W, H, &scene(false));
    assert!(smooth == aliased, "llvmpipe's GL_POLYGON_SMOOTH changed pixels: revisit ffvk's (state.rs polygon_smooth)");
}
