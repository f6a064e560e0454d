//! Per-face polygon modes (glPolygonMode FRONT ≠ BACK: each polygon rasterised in the
//! mode of the face it shows, decided from its window-space area) and polygon offset of
//! LINE / POINT polygons, on every polygon primitive, as real GL (llvmpipe) draws them.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

fn colour(g: &mut dyn Gl, i: usize) {
    g.color3f(0.3 + 0.7 * (i % 2) as f32, 0.4 + 0.2 * (i % 3) as f32, 1.0 - 0.3 * (i % 4) as f32)
}

/// Every polygon primitive, with front- and back-facing polygons in each: quads (one
/// wound clockwise), a quad strip and a triangle strip that fold over (their later
/// polygons face the other way), a fan, independent triangles and two polygons.
fn shapes(g: &mut dyn Gl) {
    let emit = |g: &mut dyn Gl, pts: &[(f32, f32)]| {
        for (i, p) in pts.iter().enumerate() {
            colour(g, i);
            g.vertex2f(p.0, p.1);
        }
    };
    g.begin(gl::QUADS);
    emit(g, &[(6.0, 6.0), (36.0, 9.0), (40.0, 34.0), (9.0, 30.0)]);
    emit(g, &[(46.0, 8.0), (48.0, 36.0), (78.0, 32.0), (74.0, 5.0)]);
    g.end();
    // Folding strips: x goes right, then back left.
    let xs = [84.0, 100.0, 116.0, 104.0, 92.0];
    g.begin(gl::QUAD_STRIP);
    for (i, &x) in xs.iter().enumerate() {
        colour(g, i);
        g.vertex2f(x, 6.0 + 2.0 * i as f32);
        g.vertex2f(x + 3.0, 34.0 - 2.0 * i as f32);
    }
    g.end();
    g.begin(gl::TRIANGLE_STRIP);
    for (i, &x) in xs.iter().enumerate() {
        colour(g, i + 1);
        g.vertex2f(x + 40.0, 8.0 + 3.0 * i as f32);
        g.vertex2f(x + 36.0, 36.0 - i as f32);
    }
    g.end();
    g.begin(gl::TRIANGLE_FAN);
    emit(g, &[(30.0, 60.0), (8.0, 44.0), (52.0, 46.0), (50.0, 76.0), (12.0, 74.0), (2.0, 52.0)]);
    g.end();
    g.begin(gl::TRIANGLES);
    emit(g, &[(60.0, 44.0), (90.0, 46.0), (70.0, 72.0), (96.0, 44.0), (100.0, 74.0), (124.0, 50.0)]);
    g.end();
    for (cx, dir) in [(40.0f32, 1.0f32), (118.0, -1.0)] {
        g.begin(gl::POLYGON);
        let pts: Vec<(f32, f32)> = (0..7)
            .map(|i| {
                let a = dir * i as f32 * std::f32::consts::TAU / 7.0 + 0.3;
                (cx + 24.0 * a.cos(), 96.0 + 20.0 * a.sin())
            })
            .collect();
        emit(g, &pts);
        g.end();
    }
}

fn scene(front: GLenum, back: GLenum, cull: Option<GLenum>, flat: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        g.clear_color(0.0, 0.0, 0.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(g, W, H);
        g.point_size(3.0);
        if let Some(c) = cull {
            g.enable(gl::CULL_FACE);
            g.cull_face(c);
        }
        if flat {
            g.shade_model(gl::FLAT);
        }
        g.polygon_mode(gl::FRONT, front);
        g.polygon_mode(gl::BACK, back);
        shapes(g);
    }
}

/// FRONT LINE, BACK FILL (and the reverse); control: both LINE.
#[test]
fn per_face_line_and_fill() {
    judge(
        "per_face_line_fill",
        W,
        H,
        Tolerance::DEFAULT,
        &scene(gl::LINE, gl::FILL, None, false),
        &scene(gl::LINE, gl::LINE, None, false),
    );
    judge(
        "per_face_fill_line",
        W,
        H,
        Tolerance::DEFAULT,
        &scene(gl::FILL, gl::LINE, None, true),
        &scene(gl::FILL, gl::FILL, None, true),
    );
}

/// FRONT POINT, BACK LINE, flat shaded, and with back faces culled (control: the modes
/// swapped).
#[test]
fn per_face_point_and_line_culled() {
    judge(
        "per_face_point_line",
        W,
        H,
        Tolerance::DEFAULT,
        &scene(gl::POINT, gl::LINE, None, true),
        &scene(gl::LINE, gl::POINT, None, true),
    );
    judge(
        "per_face_point_fill_culled",
        W,
        H,
        Tolerance::DEFAULT,
        &scene(gl::POINT, gl::FILL, Some(gl::FRONT), false),
        &scene(gl::FILL, gl::POINT, Some(gl::FRONT), false),
    );
}

/// The hidden-line outline of quads and polygons: a filled pass, then the same polygons
/// in LINE mode pulled forward with POLYGON_OFFSET_LINE (and per-face LINE/POINT with
/// both offsets) over a sloped depth; control: the offset disabled (the lines z-fight).
#[test]
fn line_and_point_offset_on_quads() {
    let scene = |offset: bool| {
        move |g: &mut dyn Gl| {
            g.clear_color(0.0, 0.0, 0.0, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            g.viewport(0, 0, W as i32, H as i32);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.frustum(-0.8, 0.8, -0.6, 0.6, 1.0, 10.0);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            g.translate_f(0.0, 0.0, -3.0);
            g.rotate_f(50.0, 1.0, 0.0, 0.0);
            g.rotate_f(20.0, 0.0, 1.0, 0.0);
            g.enable(gl::DEPTH_TEST);
            let grid = |g: &mut dyn Gl, c: Option<[f32; 3]>| {
                g.begin(gl::QUADS);
                for i in 0..6 {
                    for j in 0..6 {
                        let [r, gg, b] = c.unwrap_or([0.2 + 0.1 * i as f32, 0.3 + 0.1 * j as f32, 0.6]);
                        g.color3f(r, gg, b);
                        for (a, bb) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                            let (x, y) = ((i + a) as f32 / 3.0 - 1.0, (j + bb) as f32 / 3.0 - 1.0);
                            // Folded: the right half turns its back.
                            let (x, z) = if x > 0.0 { (x * 0.3, x) } else { (x, 0.0) };
                            g.vertex3f(x, y, z);
                        }
                    }
                }
                g.end();
            };
            grid(g, None);
            g.polygon_offset(-1.0, -2.0);
            if offset {
                g.enable(gl::POLYGON_OFFSET_LINE);
                g.enable(gl::POLYGON_OFFSET_POINT);
            }
            g.polygon_mode(gl::FRONT, gl::LINE);
            g.polygon_mode(gl::BACK, gl::LINE);
            grid(g, Some([1.0, 1.0, 1.0]));
            g.polygon_mode(gl::BACK, gl::POINT);
            g.point_size(2.0);
            g.translate_f(0.0, 0.0, 0.0);
            grid(g, Some([1.0, 0.2, 0.2]));
        }
    };
    judge("line_point_offset_quads", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}
