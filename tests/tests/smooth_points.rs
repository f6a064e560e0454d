//! GL_POINT_SMOOTH and GL_POLYGON_SMOOTH, rendered by ffvk and real GL (llvmpipe).

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

/// Probe: prints llvmpipe's alpha around smooth points of sizes 1..16.
#[test]
#[ignore]
fn probe_llvmpipe_profile() {
    let sizes: Vec<f32> = vec![1.0, 3.0, 7.0, 16.0];
    for (off, label) in [(0.5f32, "centre"), (0.3, "0.3")] {
        for &s in &sizes {
            let img = render_ref(32, 32, &|g: &mut dyn Gl| {
                g.clear_color(0.0, 0.0, 0.0, 0.0);
                g.clear(gl::COLOR_BUFFER_BIT);
                ortho_window(g, 32, 32);
                g.enable(gl::POINT_SMOOTH);
                g.point_size(s);
                g.begin(gl::POINTS);
                g.color4f(1.0, 1.0, 1.0, 0.25);
                g.vertex2f(16.0 + off, 16.0 + off);
                g.end();
            });
            println!("size {s} at {label}:");
            for y in (6..27).rev() {
                let row: Vec<String> = (6..27).map(|x| format!("{:3}", probe(&img, x, y)[3])).collect();
                println!("  y{y:2} {}", row.join(" "));
            }
        }
    }
}

/// Probe: prints llvmpipe's alpha along a smooth triangle's edges.
#[test]
#[ignore]
fn probe_llvmpipe_polygon() {
    let img = render_ref(32, 32, &|g: &mut dyn Gl| {
        g.clear_color(0.0, 0.0, 0.0, 0.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(g, 32, 32);
        g.enable(gl::POLYGON_SMOOTH);
        g.begin(gl::TRIANGLES);
        g.color4f(1.0, 1.0, 1.0, 1.0);
        g.vertex2f(3.2, 4.1);
        g.vertex2f(28.7, 9.3);
        g.vertex2f(12.4, 27.6);
        g.end();
    });
    for y in (0..32).rev() {
        let row: Vec<String> = (0..32).map(|x| format!("{:3}", probe(&img, x, y)[3])).collect();
        println!("  y{y:2} {}", row.join(" "));
    }
}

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
