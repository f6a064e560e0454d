//! IBM_multimode_draw_arrays (glMultiModeDrawArraysIBM / glMultiModeDrawElementsIBM)
//! against real GL (llvmpipe, which runs its own entry point for the arrays form): one
//! primitive per mode, zero and negative counts skipped without an error, and the draws
//! compiled into a display list with the arrays' contents at compile time.

use ffvk::{gl, Gl};
use ffvk_gl::ArrayData;
use ffvk_tests::*;

const W: u32 = 96;
const H: u32 = 64;

/// Twelve vertices: a triangle (0..3), a line strip (3..6), three points (6..9) and a
/// quad as a triangle fan (9..13), each vertex with its own colour.
fn arrays(g: &mut dyn Gl, shift: f32) {
    let pos: Vec<f32> = [
        [4.0, 4.0],
        [40.0, 6.0],
        [20.0, 40.0],
        [50.0, 10.0],
        [90.0, 20.0],
        [60.0, 50.0],
        [10.0, 55.0],
        [30.0, 58.0],
        [80.0, 60.0],
        [60.0, 30.0],
        [92.0, 30.0],
        [92.0, 45.0],
        [60.0, 45.0],
    ]
    .iter()
    .flat_map(|p| [p[0] + shift, p[1], 0.0])
    .collect();
    let col: Vec<f32> = (0..13)
        .flat_map(|i| [(i % 3) as f32 * 0.45 + 0.1, ((i * 7) % 5) as f32 * 0.2 + 0.1, 0.9 - 0.06 * i as f32])
        .collect();
    g.vertex_pointer(3, 0, &pos);
    g.color_pointer(3, 0, &col);
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.enable_client_state(gl::COLOR_ARRAY);
}

fn setup(g: &mut dyn Gl) {
    ortho_window(g, W, H);
    g.clear_color(0.05, 0.05, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.point_size(3.0);
}

const MODES: [u32; 5] = [gl::TRIANGLES, gl::LINE_STRIP, gl::POINTS, gl::LINES, gl::TRIANGLE_FAN];
const FIRST: [i32; 5] = [0, 3, 6, 0, 9];
/// The fourth primitive's negative count is skipped (Mesa draws only positive counts).
const COUNT: [i32; 5] = [3, 3, 3, -2, 4];

#[test]
fn multimode_draw_arrays() {
    let s = |multi: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            arrays(g, 0.0);
            if multi {
                g.multi_mode_draw_arrays(&MODES, &FIRST, &COUNT);
            } else {
                g.multi_draw_arrays(gl::TRIANGLES, &FIRST, &[3, 0, 0, 0, 3]);
            }
        }
    };
    judge("multimode_arrays", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

#[test]
fn multimode_draw_elements() {
    let s = |multi: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            arrays(g, 0.0);
            let lists: [&[u8]; 4] = [&[2, 1, 0], &[3, 4, 5, 3], &[6, 7, 8], &[9, 10, 11, 12]];
            let data: Vec<ArrayData<'_>> = lists.iter().map(|l| ArrayData::Client(l)).collect();
            let modes = [gl::TRIANGLES, gl::LINE_LOOP, gl::POINTS, gl::QUADS];
            let count = if multi { [3, 4, 3, 4] } else { [3, 0, 3, 0] };
            g.multi_mode_draw_elements(&modes, &count, gl::UNSIGNED_BYTE, &data);
        }
    };
    judge("multimode_elements", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// Compiled into a list, the draws keep the vertices of compile time: the arrays moved
/// afterwards do not move the list's primitives.
#[test]
fn multimode_draw_arrays_in_a_display_list() {
    let s = |list: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            arrays(g, 0.0);
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.multi_mode_draw_arrays(&MODES, &FIRST, &COUNT);
            g.end_list();
            arrays(g, -30.0);
            if list {
                g.call_list(l);
            } else {
                g.multi_mode_draw_arrays(&MODES, &FIRST, &COUNT);
            }
        }
    };
    judge("multimode_list", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}
