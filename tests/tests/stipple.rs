//! Polygon stipple: the 32×32 window-aligned pattern on filled polygons (not on their
//! outlines or points), read under the unpack pixel store, in display lists and the
//! attribute stack, compared with real GL (llvmpipe).

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

/// A pattern with distinct rows and columns (no symmetry hides a flip or a shift).
fn pattern(seed: u32) -> Vec<u8> {
    (0..128u32).map(|i| ((i * 73 + seed * 29) ^ ((i >> 2) * 5)) as u8).collect()
}

fn scene(stipple: bool, seed: u32) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        g.clear_color(0.1, 0.1, 0.2, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(g, W, H);
        g.polygon_stipple(&pattern(seed));
        if stipple {
            g.enable(gl::POLYGON_STIPPLE);
        }
        g.color3f(1.0, 0.6, 0.2);
        g.begin(gl::QUADS);
        for (x, y) in [(5.0, 5.0), (150.0, 12.0), (140.0, 110.0), (12.0, 100.0)] {
            g.vertex2f(x, y);
        }
        g.end();
        // Lines and points are never stippled by the polygon pattern.
        g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
        g.color3f(0.2, 1.0, 0.4);
        g.begin(gl::TRIANGLES);
        g.vertex2f(20.0, 20.0);
        g.vertex2f(80.0, 30.0);
        g.vertex2f(40.0, 90.0);
        g.end();
        g.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        g.color3f(0.3, 0.5, 1.0);
        g.begin(gl::TRIANGLES);
        g.vertex2f(90.0, 40.0);
        g.vertex2f(155.0, 60.0);
        g.vertex2f(100.0, 115.0);
        g.end();
    }
}

/// The pattern on quads and triangles; outlines unstippled. Control: no stipple.
#[test]
fn polygon_stipple_pattern() {
    judge("polygon_stipple", W, H, Tolerance::DEFAULT, &scene(true, 1), &scene(false, 1));
}

/// Unpack state (alignment 8, row length 40, skipped rows and bits), a list that keeps
/// the pattern as unpacked at compile time, and POLYGON_STIPPLE_BIT restoring it.
/// Control: the pattern read with the default unpack state.
#[test]
fn polygon_stipple_unpack_lists_attrib() {
    let s = |store: bool| {
        move |g: &mut dyn Gl| {
            g.clear_color(0.1, 0.1, 0.2, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            ortho_window(g, W, H);
            let bytes: Vec<u8> = (0..1024u32).map(|i| ((i * 151 + 7) ^ (i >> 3)) as u8).collect();
            if store {
                g.pixel_store_i(gl::UNPACK_ALIGNMENT, 8);
                g.pixel_store_i(gl::UNPACK_ROW_LENGTH, 40);
                g.pixel_store_i(gl::UNPACK_SKIP_ROWS, 3);
                g.pixel_store_i(gl::UNPACK_SKIP_PIXELS, 5);
            }
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.polygon_stipple(&bytes);
            g.end_list();
            for p in [gl::UNPACK_ROW_LENGTH, gl::UNPACK_SKIP_ROWS, gl::UNPACK_SKIP_PIXELS] {
                g.pixel_store_i(p, 0);
            }
            g.pixel_store_i(gl::UNPACK_ALIGNMENT, 4);
            g.call_list(l);
            g.push_attrib(gl::POLYGON_STIPPLE_BIT);
            g.polygon_stipple(&[0u8; 128]);
            g.pop_attrib();
            g.enable(gl::POLYGON_STIPPLE);
            g.color3f(1.0, 1.0, 0.3);
            g.begin(gl::QUADS);
            for (x, y) in [(4.0, 4.0), (156.0, 4.0), (156.0, 116.0), (4.0, 116.0)] {
                g.vertex2f(x, y);
            }
            g.end();
        }
    };
    judge("polygon_stipple_unpack", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// glGetPolygonStipple under a pack state, glIsEnabled and errors equal real GL's.
#[test]
fn polygon_stipple_state_equals_llvmpipe() {
    let run = |g: &mut dyn Gl| {
        let mut seen = Vec::new();
        g.polygon_stipple(&pattern(3));
        let mut out = vec![0xAAu8; 200];
        g.get_polygon_stipple(&mut out);
        seen.push((g.get_error(), g.is_enabled(gl::POLYGON_STIPPLE), out.clone()));
        g.pixel_store_i(gl::PACK_ALIGNMENT, 2);
        g.pixel_store_i(gl::PACK_ROW_LENGTH, 35);
        g.pixel_store_i(gl::PACK_SKIP_ROWS, 1);
        g.pixel_store_i(gl::PACK_SKIP_PIXELS, 2);
        let mut out = vec![0x55u8; 200];
        g.get_polygon_stipple(&mut out);
        g.enable(gl::POLYGON_STIPPLE);
        seen.push((g.get_error(), g.is_enabled(gl::POLYGON_STIPPLE), out));
        g.push_attrib(gl::ENABLE_BIT);
        g.disable(gl::POLYGON_STIPPLE);
        g.pop_attrib();
        g.begin(gl::TRIANGLES);
        g.polygon_stipple(&pattern(4));
        g.end();
        seen.push((g.get_error(), g.is_enabled(gl::POLYGON_STIPPLE), vec![]));
        seen
    };
    let (mut ctx, log) = validated_context(32, 32);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let mut r = ref_gl(32, 32);
    let theirs = run(&mut r);
    assert_eq!(ours, theirs);
}
