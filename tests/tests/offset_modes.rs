//! Polygon offset follows the mode each polygon is rasterised in (GL 2.1 §3.5.5–3.5.6:
//! POLYGON_OFFSET_FILL for FILL, _LINE for LINE, _POINT for POINT, the mode chosen by the
//! face the polygon shows): an outline (LINE or POINT) and a filled quad at the same depth,
//! one of them offset, must leave the outline visible over the fill, whichever is drawn
//! first and whichever face carries which mode.
//!
//! Checked analytically: llvmpipe gets two of these configurations wrong (front LINE and
//! back FILL, either offset: piglit's polygon-mode-offset fails configs 3 and 4 on Mesa
//! 22.3 llvmpipe itself, with the same pixels), so the reference is compared only where it
//! follows GL.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const S: u32 = 64;

/// One polygon of a configuration: front and back modes, outline (white, inset by one
/// pixel) or fill (blue, the whole window), wound counter-clockwise (front) or not.
#[derive(Clone, Copy)]
struct Prim {
    front: GLenum,
    back: GLenum,
    outline: bool,
    ccw: bool,
}

/// The offset enable and units (factor 1: the quads are flat, so units alone move them),
/// the two polygons in drawing order, and whether llvmpipe draws it as GL says.
struct Config {
    enable: GLenum,
    units: f32,
    prims: [Prim; 2],
    llvmpipe_right: bool,
}

const fn prim(front: GLenum, back: GLenum, outline: bool, ccw: bool) -> Prim {
    Prim { front, back, outline, ccw }
}

const FILL: GLenum = gl::FILL;
const LINE: GLenum = gl::LINE;
const POINT: GLenum = gl::POINT;

const CONFIGS: [Config; 8] = [
    // The fill pushed back, outline first or second.
    Config {
        enable: gl::POLYGON_OFFSET_FILL,
        units: 1.0,
        prims: [prim(LINE, LINE, true, true), prim(FILL, FILL, false, true)],
        llvmpipe_right: true,
    },
    Config {
        enable: gl::POLYGON_OFFSET_FILL,
        units: 1.0,
        prims: [prim(FILL, FILL, false, true), prim(LINE, LINE, true, true)],
        llvmpipe_right: true,
    },
    // Per-face modes: the fill is the front face, the outline the back one.
    Config {
        enable: gl::POLYGON_OFFSET_FILL,
        units: 1.0,
        prims: [prim(FILL, LINE, false, true), prim(FILL, LINE, true, false)],
        llvmpipe_right: true,
    },
    // The outline is the front face, the fill the back one.
    Config {
        enable: gl::POLYGON_OFFSET_FILL,
        units: 1.0,
        prims: [prim(LINE, FILL, true, true), prim(LINE, FILL, false, false)],
        llvmpipe_right: false,
    },
    // The outline pulled forward instead.
    Config {
        enable: gl::POLYGON_OFFSET_LINE,
        units: -1.0,
        prims: [prim(LINE, FILL, true, true), prim(LINE, FILL, false, false)],
        llvmpipe_right: false,
    },
    Config {
        enable: gl::POLYGON_OFFSET_LINE,
        units: -1.0,
        prims: [prim(LINE, FILL, false, false), prim(LINE, FILL, true, true)],
        llvmpipe_right: true,
    },
    Config {
        enable: gl::POLYGON_OFFSET_LINE,
        units: -1.0,
        prims: [prim(FILL, LINE, false, true), prim(FILL, LINE, true, false)],
        llvmpipe_right: true,
    },
    // The outline's vertices as points, pulled forward.
    Config {
        enable: gl::POLYGON_OFFSET_POINT,
        units: -1.0,
        prims: [prim(FILL, POINT, true, false), prim(FILL, POINT, false, true)],
        llvmpipe_right: true,
    },
];

fn quad(g: &mut dyn Gl, (lo, hi): (f32, f32), ccw: bool) {
    let pts = [(lo, lo), (hi, lo), (hi, hi), (lo, hi)];
    g.begin(gl::POLYGON);
    for i in 0..4 {
        let (x, y) = pts[if ccw { i } else { (4 - i) % 4 }];
        g.vertex2f(x, y);
    }
    g.end();
}

fn scene(c: &'static Config) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        ortho_window(g, S, S);
        // The lines and points land on whole pixels.
        g.translate_f(0.375, 0.375, 0.0);
        g.enable(gl::DEPTH_TEST);
        g.depth_func(gl::LEQUAL);
        g.clear_color(1.0, 0.0, 0.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        g.enable(c.enable);
        g.polygon_offset(1.0, c.units);
        for p in c.prims {
            g.polygon_mode(gl::FRONT, p.front);
            g.polygon_mode(gl::BACK, p.back);
            if p.outline {
                g.color3f(1.0, 1.0, 1.0);
                quad(g, (1.0, (S - 2) as f32), p.ccw);
            } else {
                g.color3f(0.0, 0.0, 1.0);
                quad(g, (0.0, S as f32), p.ccw);
            }
        }
    }
}

/// Where the outline must show (white) and where only the fill (blue).
fn expected(c: &Config) -> Vec<((u32, u32), [u8; 4])> {
    const WHITE: [u8; 4] = [255, 255, 255, 255];
    const BLUE: [u8; 4] = [0, 0, 255, 255];
    let (m, e) = (S / 2, S - 2);
    let outline_mode = c.prims.iter().find(|p| p.outline).map(|p| if p.ccw { p.front } else { p.back });
    let mut v = vec![((m, m), BLUE)];
    if outline_mode == Some(POINT) {
        v.extend([(1, 1), (e, 1), (e, e), (1, e)].map(|p| (p, WHITE)));
        v.extend([(m, 1), (1, m)].map(|p| (p, BLUE)));
    } else {
        v.extend([(m, 1), (m, e), (1, m), (e, m)].map(|p| (p, WHITE)));
    }
    v
}

#[test]
fn polygon_offset_follows_each_polygons_mode() {
    for (i, c) in CONFIGS.iter().enumerate() {
        let ours = render_ffvk(S, S, &scene(c));
        let theirs = c.llvmpipe_right.then(|| render_ref(S, S, &scene(c)));
        for ((x, y), want) in expected(c) {
            assert_color(&format!("config {i} at ({x}, {y})"), probe(&ours, x, y), want, 0);
            if let Some(t) = &theirs {
                assert_color(&format!("llvmpipe, config {i} at ({x}, {y})"), probe(t, x, y), want, 0);
            }
        }
    }
}
