//! Polygon mode LINE / POINT on quads, quad strips and polygons: only the boundary edges
//! (or vertices) of each polygon, after culling, as real GL (llvmpipe) draws them.

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

/// Quads (one wound clockwise, so back-facing), a quad strip and a polygon, each with
/// per-vertex colours; `as_triangles` draws the same polygons split into triangles (the
/// control: its outlines show the diagonals).
fn shapes(g: &mut dyn Gl, as_triangles: bool) {
    let quads: [[(f32, f32); 4]; 3] = [
        [(6.0, 6.0), (46.0, 9.0), (50.0, 44.0), (9.0, 40.0)],
        [(60.0, 8.0), (62.0, 46.0), (98.0, 42.0), (94.0, 5.0)],
        [(108.0, 6.0), (152.0, 10.0), (148.0, 30.0), (110.0, 45.0)],
    ];
    let colour = |g: &mut dyn Gl, i: usize| {
        g.color3f(0.3 + 0.7 * (i % 2) as f32, 0.4 + 0.2 * (i % 3) as f32, 1.0 - 0.3 * (i % 4) as f32)
    };
    let emit = |g: &mut dyn Gl, pts: &[(f32, f32)], order: &[usize]| {
        for &i in order {
            colour(g, i);
            g.vertex2f(pts[i].0, pts[i].1);
        }
    };
    for q in &quads {
        if as_triangles {
            g.begin(gl::TRIANGLES);
            emit(g, q, &[0, 1, 2, 0, 2, 3]);
        } else {
            g.begin(gl::QUADS);
            emit(g, q, &[0, 1, 2, 3]);
        }
        g.end();
    }
    let strip: Vec<(f32, f32)> =
        (0..8).map(|i| (8.0 + 20.0 * (i / 2) as f32 + 3.0 * (i % 2) as f32, 56.0 + 22.0 * (i % 2) as f32)).collect();
    if as_triangles {
        g.begin(gl::TRIANGLES);
        for k in 0..3 {
            let b = 2 * k;
            emit(g, &strip, &[b, b + 1, b + 3, b, b + 3, b + 2]);
        }
    } else {
        g.begin(gl::QUAD_STRIP);
        emit(g, &strip, &(0..8).collect::<Vec<_>>());
    }
    g.end();
    let poly: Vec<(f32, f32)> = (0..7)
        .map(|i| {
            let a = i as f32 * std::f32::consts::TAU / 7.0 + 0.3;
            (118.0 + 30.0 * a.cos(), 82.0 + 30.0 * a.sin())
        })
        .collect();
    if as_triangles {
        g.begin(gl::TRIANGLES);
        for k in 1..6 {
            emit(g, &poly, &[0, k, k + 1]);
        }
    } else {
        g.begin(gl::POLYGON);
        emit(g, &poly, &(0..7).collect::<Vec<_>>());
    }
    g.end();
}

fn scene(mode: u32, cull: bool, flat: bool, as_triangles: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        g.clear_color(0.05, 0.05, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(g, W, H);
        g.polygon_mode(gl::FRONT_AND_BACK, mode);
        if cull {
            g.enable(gl::CULL_FACE);
            g.cull_face(gl::BACK);
        }
        if flat {
            g.shade_model(gl::FLAT);
        }
        g.line_width(2.0);
        g.point_size(3.0);
        shapes(g, as_triangles);
    }
}

/// Outlines without diagonals, smooth colours. Control: the triangulated outlines.
#[test]
fn line_mode_outlines_without_diagonals() {
    judge(
        "pm_line",
        W,
        H,
        Tolerance::DEFAULT,
        &scene(gl::LINE, false, false, false),
        &scene(gl::LINE, false, false, true),
    );
}

/// The same with back faces culled (the clockwise quad disappears) and flat shading
/// (each outline in its polygon's provoking-vertex colour). Control: no culling.
#[test]
fn line_mode_culled_and_flat() {
    judge(
        "pm_line_cull_flat",
        W,
        H,
        Tolerance::DEFAULT,
        &scene(gl::LINE, true, true, false),
        &scene(gl::LINE, false, true, false),
    );
}

/// Polygon mode POINT: each vertex once. Control: polygon mode LINE.
#[test]
fn point_mode_vertices() {
    judge(
        "pm_point",
        W,
        H,
        Tolerance::DEFAULT,
        &scene(gl::POINT, true, false, false),
        &scene(gl::LINE, true, false, false),
    );
}

/// glEdgeFlag's state: glGet(GL_EDGE_FLAG), inside glBegin/glEnd, CURRENT_BIT and lists,
/// as real GL.
#[test]
fn edge_flag_state_equals_llvmpipe() {
    let run = |g: &mut dyn Gl| {
        let mut seen = Vec::new();
        let look = |g: &mut dyn Gl| (g.get_error(), g.get_integer_v(gl::EDGE_FLAG));
        seen.push(look(g));
        g.edge_flag(false);
        seen.push(look(g));
        g.push_attrib(gl::CURRENT_BIT);
        g.edge_flag(true);
        g.pop_attrib();
        seen.push(look(g));
        g.begin(gl::POLYGON);
        g.edge_flag(true);
        g.vertex2f(0.0, 0.0);
        g.end();
        seen.push(look(g));
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        g.edge_flag(false);
        g.end_list();
        seen.push(look(g));
        g.call_list(l);
        seen.push(look(g));
        seen
    };
    let (mut ctx, log) = validated_context(32, 32);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let mut r = ref_gl(32, 32);
    assert_eq!(ours, run(&mut r));
}
