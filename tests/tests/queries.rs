//! Occlusion queries (GL 1.5): sample counts of several scenes (depth-tested occluders,
//! alpha and stencil tests, queries spanning clears, flushes and readbacks, display lists)
//! equal to llvmpipe's, and the query objects' state and errors compared with llvmpipe's.

use ffvk::{gl, Gl};
use ffvk_gl::queries::{CURRENT_QUERY, QUERY_COUNTER_BITS, QUERY_RESULT, QUERY_RESULT_AVAILABLE, SAMPLES_PASSED};
use ffvk_tests::*;

const W: u32 = 80;
const H: u32 = 60;

fn quad(g: &mut dyn Gl, x0: f32, y0: f32, x1: f32, y1: f32, z: f32) {
    g.begin(gl::QUADS);
    for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
        g.vertex3f(x, y, z);
    }
    g.end();
}

/// Window coordinates, depth z in [-1, 1] → window depth (-z + 1) / 2 (ortho's near = -1).
fn setup(g: &mut dyn Gl) {
    ortho_window(g, W, H);
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
}

/// Runs the scene and returns every query's result as text (names from glGenQueries).
fn counts(g: &mut dyn Gl) -> String {
    let mut out = Vec::new();
    let q = g.gen_queries(8);
    setup(g);
    // 1. A plain quad: its pixel count.
    g.begin_query(SAMPLES_PASSED, q[0]);
    quad(g, 10.0, 10.0, 30.0, 25.0, 0.0);
    g.end_query(SAMPLES_PASSED);
    // 2. Depth-tested: a near occluder, then a far quad half behind it.
    g.enable(gl::DEPTH_TEST);
    quad(g, 35.0, 5.0, 60.0, 50.0, 0.5);
    g.begin_query(SAMPLES_PASSED, q[1]);
    quad(g, 45.0, 20.0, 75.0, 40.0, -0.5);
    g.end_query(SAMPLES_PASSED);
    // 3. Fully occluded: zero.
    g.begin_query(SAMPLES_PASSED, q[2]);
    quad(g, 40.0, 10.0, 55.0, 45.0, -0.8);
    g.end_query(SAMPLES_PASSED);
    // 4. With colour and depth writes off (the classic visibility test), triangles.
    g.color_mask(false, false, false, false);
    g.depth_mask(false);
    g.begin_query(SAMPLES_PASSED, q[3]);
    g.begin(gl::TRIANGLES);
    for (x, y) in [(20.0, 5.0), (70.0, 30.0), (30.0, 55.0)] {
        g.vertex3f(x, y, -0.2);
    }
    g.end();
    g.end_query(SAMPLES_PASSED);
    g.color_mask(true, true, true, true);
    g.depth_mask(true);
    g.disable(gl::DEPTH_TEST);
    // 5. A query spanning clears (a colour- and a stencil-masked one too), a flush, a
    // readback and two draws: the draws' sum (clears generate no fragments).
    g.begin_query(SAMPLES_PASSED, q[4]);
    quad(g, 0.0, 0.0, 12.0, 12.0, 0.0);
    g.clear(gl::DEPTH_BUFFER_BIT);
    g.color_mask(true, false, true, true);
    g.stencil_mask(0x0F);
    g.clear(gl::COLOR_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
    g.stencil_mask(0xFF);
    g.color_mask(true, true, true, true);
    g.flush();
    let _ = g.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE);
    quad(g, 60.0, 45.0, 80.0, 60.0, 0.0);
    g.end_query(SAMPLES_PASSED);
    // 6. Alpha test discards half of a gradient quad; stencil keeps a stripe of another.
    g.enable(gl::ALPHA_TEST);
    g.alpha_func(gl::GREATER, 0.5);
    g.begin_query(SAMPLES_PASSED, q[5]);
    g.begin(gl::QUADS);
    for (x, y, a) in [(0.0, 30.0, 0.0), (40.0, 30.0, 1.0), (40.0, 60.0, 1.0), (0.0, 60.0, 0.0)] {
        g.color4f(1.0, 1.0, 1.0, a);
        g.vertex3f(x, y, 0.0);
    }
    g.end();
    g.disable(gl::ALPHA_TEST);
    g.enable(gl::STENCIL_TEST);
    g.stencil_func(gl::ALWAYS, 1, 0xFF);
    g.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE);
    quad(g, 0.0, 0.0, 80.0, 8.0, 0.0);
    g.stencil_func(gl::EQUAL, 1, 0xFF);
    quad(g, 5.0, 0.0, 25.0, 30.0, 0.0);
    g.disable(gl::STENCIL_TEST);
    g.end_query(SAMPLES_PASSED);
    // 7. Begun and ended in a display list; nothing drawn in 8.
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    g.begin_query(SAMPLES_PASSED, q[6]);
    quad(g, 50.0, 0.0, 70.0, 10.0, 0.0);
    g.end_query(SAMPLES_PASSED);
    g.end_list();
    g.call_list(l);
    g.begin_query(SAMPLES_PASSED, q[7]);
    g.end_query(SAMPLES_PASSED);
    // Results out of order; AVAILABLE polled until true (GL: it becomes true eventually).
    for i in [3, 0, 7, 1, 2, 4, 6, 5] {
        let mut polls = 0;
        while g.get_query_object_uiv(q[i], QUERY_RESULT_AVAILABLE) == 0 {
            polls += 1;
            assert!(polls < 100_000, "query {i} never became available");
        }
        let r = g.get_query_object_uiv(q[i], QUERY_RESULT);
        let ri = g.get_query_object_iv(q[i], QUERY_RESULT);
        out.push(format!("query {i}: {r} {ri}"));
    }
    // Begun again: the new count replaces the old.
    g.begin_query(SAMPLES_PASSED, q[0]);
    quad(g, 0.0, 0.0, 5.0, 5.0, 0.0);
    g.end_query(SAMPLES_PASSED);
    out.push(format!("query 0 again: {}", g.get_query_object_uiv(q[0], QUERY_RESULT)));
    out.push(format!("error {:#x}", g.get_error()));
    out.join("\n")
}

#[test]
fn sample_counts_match_llvmpipe() {
    let mut r = ref_gl(W, H);
    let theirs = counts(&mut r);
    let (mut ctx, log) = validated_context(W, H);
    let ours = counts(&mut ctx);
    teardown(ctx, &log);
    println!("{ours}");
    assert_eq!(ours, theirs);
    // The scene is not trivially zero.
    assert!(theirs.contains("query 0: 300 300"), "{theirs}");
}

/// Query objects' state and errors, in Mesa's order.
fn states(g: &mut dyn Gl) -> String {
    let mut out = Vec::new();
    let mut e = |g: &mut dyn Gl, what: &str| out.push(format!("{what}: {:#x}", g.get_error()));
    let q = g.gen_queries(2);
    e(g, "gen");
    let _ = g.gen_queries(-1);
    e(g, "gen -1");
    let shown = format!("{} {}", g.is_query(q[0]), g.is_query(0));
    e(g, &format!("is before begin {shown}"));
    let bits = g.get_query_iv(SAMPLES_PASSED, QUERY_COUNTER_BITS);
    let cur = g.get_query_iv(SAMPLES_PASSED, CURRENT_QUERY);
    e(g, &format!("bits {bits} current {cur}"));
    let _ = g.get_query_iv(gl::TEXTURE_2D, CURRENT_QUERY);
    e(g, "getiv bad target");
    let _ = g.get_query_iv(SAMPLES_PASSED, QUERY_RESULT);
    e(g, "getiv bad pname");
    g.begin_query(SAMPLES_PASSED, 0);
    e(g, "begin 0");
    g.begin_query(gl::TEXTURE_2D, q[0]);
    e(g, "begin bad target");
    g.end_query(SAMPLES_PASSED);
    e(g, "end without begin");
    let _ = g.get_query_object_uiv(q[0], QUERY_RESULT);
    e(g, "result before begin");
    g.begin_query(SAMPLES_PASSED, q[0]);
    e(g, "begin");
    let cur = g.get_query_iv(SAMPLES_PASSED, CURRENT_QUERY);
    let shown = g.is_query(q[0]);
    e(g, &format!("current {cur} is {shown}"));
    g.begin_query(SAMPLES_PASSED, q[1]);
    e(g, "begin while active");
    let _ = g.get_query_object_uiv(q[0], QUERY_RESULT_AVAILABLE);
    e(g, "available while active");
    g.begin(gl::TRIANGLES);
    g.end_query(SAMPLES_PASSED);
    g.end();
    e(g, "end inside Begin");
    g.end_query(SAMPLES_PASSED);
    e(g, "end");
    let _ = g.get_query_object_uiv(q[0], gl::TEXTURE_2D);
    e(g, "object bad pname");
    let _ = g.get_query_object_iv(777, QUERY_RESULT);
    e(g, "object unknown name");
    // An unused name in a compatibility context: begun, it becomes a query.
    g.begin_query(SAMPLES_PASSED, 555);
    g.end_query(SAMPLES_PASSED);
    let shown = g.is_query(555);
    e(g, &format!("begin unused name: is {shown}"));
    g.delete_queries(&[q[0], 0, 9999]);
    let shown = g.is_query(q[0]);
    e(g, &format!("deleted: is {shown}"));
    // Deleting the active query ends it.
    g.begin_query(SAMPLES_PASSED, q[1]);
    g.delete_queries(&[q[1]]);
    let cur = g.get_query_iv(SAMPLES_PASSED, CURRENT_QUERY);
    e(g, &format!("delete active: current {cur}"));
    g.begin(gl::TRIANGLES);
    let _ = g.gen_queries(1);
    g.end();
    e(g, "gen inside Begin");
    out.join("\n")
}

#[test]
fn state_and_errors_match_llvmpipe() {
    let mut r = ref_gl(W, H);
    let theirs = states(&mut r);
    let (mut ctx, log) = validated_context(W, H);
    let ours = states(&mut ctx);
    teardown(ctx, &log);
    assert_eq!(ours, theirs);
}
