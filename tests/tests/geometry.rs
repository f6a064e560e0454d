//! The geometry path (primitives, matrices, raster state, lighting, vertex
//! arrays, display lists, attribute stacks, DrawPixels, GL errors), each scene rendered by
//! ffvk and by real GL (llvmpipe), and each error sequence run on both.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

/// A distinct, saturated colour for vertex `i`.
fn pal(i: usize) -> [f32; 3] {
    const P: [[f32; 3]; 8] = [
        [1.0, 0.1, 0.1],
        [0.1, 1.0, 0.2],
        [0.2, 0.3, 1.0],
        [1.0, 1.0, 0.1],
        [0.1, 1.0, 1.0],
        [1.0, 0.2, 1.0],
        [1.0, 0.6, 0.2],
        [0.9, 0.9, 0.9],
    ];
    P[i % P.len()]
}

/// Clears colour and depth to a dark blue and 1.
fn clear(g: &mut dyn Gl) {
    g.clear_color(0.1, 0.12, 0.2, 1.0);
    g.clear_depth(1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
}

/// Window-coordinate projection over the whole `w`×`h` framebuffer, identity modelview.
fn pixel_ortho(g: &mut dyn Gl, w: u32, h: u32) {
    g.viewport(0, 0, w as i32, h as i32);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// Draws `pts` (2-D) with `mode`, vertex `i` coloured `pal(i + shift)`.
fn prim(g: &mut dyn Gl, mode: GLenum, pts: &[[f32; 2]], shift: usize) {
    g.begin(mode);
    for (i, p) in pts.iter().enumerate() {
        let [r, gg, b] = pal(i + shift);
        g.color3f(r, gg, b);
        g.vertex2f(p[0], p[1]);
    }
    g.end();
}

/// The fill primitives, each in a 40×60 cell (offsets are off the pixel grid so no edge
/// runs through sample points, where the two fill conventions could legitimately differ).
fn fill_primitives(g: &mut dyn Gl) {
    let cells: [(GLenum, Vec<[f32; 2]>); 8] = [
        (gl::TRIANGLES, vec![[3.1, 4.2], [36.3, 8.1], [20.2, 30.7], [5.3, 34.1], [34.7, 38.2], [12.1, 56.3]]),
        (
            gl::TRIANGLE_STRIP,
            vec![[4.1, 3.3], [35.2, 6.7], [6.3, 20.1], [33.9, 24.6], [5.2, 40.3], [36.4, 44.1], [8.7, 57.2]],
        ),
        (
            gl::TRIANGLE_FAN,
            vec![[20.3, 30.1], [36.2, 30.4], [31.1, 52.2], [9.3, 53.7], [3.4, 29.2], [12.2, 6.1], [33.1, 8.2]],
        ),
        (
            gl::QUADS,
            vec![
                [3.2, 3.1],
                [36.1, 4.3],
                [33.3, 26.2],
                [6.4, 24.1],
                [8.1, 32.2],
                [35.3, 31.1],
                [30.2, 57.3],
                [2.2, 50.1],
            ],
        ),
        (
            gl::QUAD_STRIP,
            vec![
                [4.3, 4.1],
                [35.1, 3.2],
                [7.2, 22.3],
                [31.2, 20.1],
                [3.1, 40.2],
                [36.3, 38.3],
                [9.2, 56.4],
                [30.1, 57.1],
            ],
        ),
        (gl::POLYGON, vec![[20.2, 3.3], [36.1, 16.2], [35.3, 42.1], [20.4, 57.2], [4.3, 43.3], [3.2, 15.1]]),
        // Clockwise: with culling off both windings draw.
        (gl::TRIANGLES, vec![[3.3, 56.2], [36.2, 50.1], [10.1, 4.3]]),
        // Degenerate leftovers are dropped: 5 vertices = one quad.
        (gl::QUADS, vec![[4.2, 10.1], [34.3, 12.2], [30.1, 50.3], [6.2, 47.1], [20.1, 55.2]]),
    ];
    for (i, (mode, pts)) in cells.iter().enumerate() {
        g.push_matrix();
        g.translate_f((i % 4) as f32 * 40.0, (i / 4) as f32 * 60.0, 0.0);
        prim(g, *mode, pts, i);
        g.pop_matrix();
    }
}

#[test]
fn fill_primitives_smooth_and_flat() {
    let scene = |shade: GLenum| {
        move |g: &mut dyn Gl| {
            clear(g);
            pixel_ortho(g, W, H);
            g.shade_model(shade);
            fill_primitives(g);
        }
    };
    // Control: the other shade model.
    for (shade, other, name) in [(gl::SMOOTH, gl::FLAT, "smooth"), (gl::FLAT, gl::SMOOTH, "flat")] {
        judge(&format!("prims_fill_{name}"), W, H, Tolerance::DEFAULT, &scene(shade), &scene(other));
    }
}

/// LINES, LINE_STRIP and LINE_LOOP with axis-aligned and diagonal segments.
fn line_primitives(g: &mut dyn Gl) {
    let fan: Vec<[f32; 2]> = (0..12)
        .flat_map(|i| {
            let a = i as f32 * std::f32::consts::PI / 6.0 + 0.1;
            [[26.5, 30.5], [26.5 + 22.0 * a.cos(), 30.5 + 22.0 * a.sin()]]
        })
        .collect();
    prim(g, gl::LINES, &fan, 0);
    g.push_matrix();
    g.translate_f(54.0, 0.0, 0.0);
    let zig: Vec<[f32; 2]> = (0..8).map(|i| [4.5 + i as f32 * 6.0, if i % 2 == 0 { 6.5 } else { 54.5 }]).collect();
    prim(g, gl::LINE_STRIP, &zig, 2);
    g.translate_f(54.0, 0.0, 0.0);
    let loop_pts = [[4.5, 4.5], [46.5, 8.5], [40.5, 56.5], [10.5, 50.5], [24.5, 30.5]];
    prim(g, gl::LINE_LOOP, &loop_pts, 4);
    g.pop_matrix();
    // Horizontal and vertical runs along pixel centres: the cases GL and Vulkan agree on.
    g.push_matrix();
    g.translate_f(0.0, 64.0, 0.0);
    let grid: Vec<[f32; 2]> = (0..10)
        .flat_map(|i| {
            let o = 4.5 + i as f32 * 5.0;
            [[o, 2.5], [o, 50.5], [2.5, o], [150.5, o]]
        })
        .collect();
    prim(g, gl::LINES, &grid, 1);
    g.pop_matrix();
}

/// Lines: Vulkan's default parallelogram lines missed GL's pixels on diagonals (0.48 % of
/// pixels off); with VK_EXT_line_rasterization's BRESENHAM mode, which ffvk enables when
/// the device has it, the image equals llvmpipe's exactly. The tolerance stays the
/// default one, so a device without the extension still has to come close.
#[test]
fn line_primitives_smooth_and_flat() {
    let scene = |shade: GLenum| {
        move |g: &mut dyn Gl| {
            clear(g);
            pixel_ortho(g, W, H);
            g.shade_model(shade);
            line_primitives(g);
        }
    };
    // Control: the other shade model.
    for (shade, other, name) in [(gl::SMOOTH, gl::FLAT, "smooth"), (gl::FLAT, gl::SMOOTH, "flat")] {
        judge(&format!("prims_lines_{name}"), W, H, Tolerance::DEFAULT, &scene(shade), &scene(other));
    }
}

/// 19×14 = 266 points 8 px apart: at size 1 they are 1.4 % of the frame, so a missing or
/// misplaced point set is well outside the bar (70 points, 0.36 %, were not).
fn points_scene(size: f32, shade: GLenum) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        clear(g);
        pixel_ortho(g, W, H);
        g.shade_model(shade);
        g.point_size(size);
        // Odd sizes centre on pixel centres, even sizes on pixel corners: then the
        // square covers whole pixels and no sample sits on its edge.
        let off = if size as i32 % 2 == 1 { 0.5 } else { 0.0 };
        let pts: Vec<[f32; 2]> =
            (0..266).map(|i| [6.0 + (i % 19) as f32 * 8.0 + off, 6.0 + (i / 19) as f32 * 8.0 + off]).collect();
        prim(g, gl::POINTS, &pts, 0);
    }
}

#[test]
fn points_size_1_and_4() {
    // Control: the wrong size (1 → 2, 4 → 3).
    for (size, wrong) in [(1.0f32, 2.0f32), (4.0, 3.0)] {
        for (shade, name) in [(gl::SMOOTH, "smooth"), (gl::FLAT, "flat")] {
            let (scene, control) = (points_scene(size, shade), points_scene(wrong, shade));
            let (ours, _) = judge(&format!("prims_points_{size}_{name}"), W, H, Tolerance::DEFAULT, &scene, &control);
            if size == 1.0 {
                // Each one-pixel point is where it should be, and only one pixel wide.
                for i in [0usize, 18, 133, 265] {
                    let (x, y) = (6 + (i % 19) as u32 * 8, 6 + (i / 19) as u32 * 8);
                    assert_ne!(probe(&ours, x, y), probe(&ours, x + 1, y), "point {i} at ({x}, {y})");
                }
            }
        }
    }
}

/// A unit quad in z = 0 with corner colours.
fn colour_quad(g: &mut dyn Gl) {
    prim(g, gl::QUADS, &[[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]], 0);
}

/// `m` (column-major 4×4) transposed when `t`: the control reads every loaded or
/// multiplied matrix in row-major order, the classic mistake.
fn maybe_transposed<T: Copy>(m: &[T; 16], t: bool) -> [T; 16] {
    let mut out = *m;
    if t {
        for (i, v) in out.iter_mut().enumerate() {
            *v = m[(i % 4) * 4 + i / 4];
        }
    }
    out
}

#[test]
fn matrix_operations_and_stacks() {
    let scene = |t: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.frustum(-1.0, 1.0, -0.75, 0.75, 1.5, 20.0);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            g.translate_f(0.0, 0.0, -6.0);
            g.push_matrix();
            g.translate_f(-2.0, 1.0, 0.0);
            g.rotate_f(30.0, 0.0, 0.0, 1.0);
            g.scale_f(0.6, 0.4, 1.0);
            colour_quad(g);
            g.pop_matrix();
            g.push_matrix();
            g.translate_f(0.0, 1.0, 0.0);
            g.rotate_f(50.0, 1.0, 1.0, 0.0);
            g.scale_f(0.7, 0.7, 0.7);
            colour_quad(g);
            g.pop_matrix();
            // LoadMatrixf / MultMatrixd: a shear in column-major order.
            g.push_matrix();
            let shear: [f64; 16] = [1.0, 0.0, 0.0, 0.0, 0.5, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 2.0, 1.0, 0.0, 1.0];
            g.mult_matrix_d(&maybe_transposed(&shear, t));
            g.scale_f(0.5, 0.5, 0.5);
            colour_quad(g);
            g.pop_matrix();
            let m: [f32; 16] = [0.5, 0.2, 0.0, 0.0, -0.2, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, -2.0, -1.2, -6.0, 1.0];
            g.push_matrix();
            g.load_matrix_f(&maybe_transposed(&m, t));
            colour_quad(g);
            let md: [f64; 16] = [0.4, 0.0, 0.0, 0.0, 0.0, 0.4, 0.0, 0.0, 0.0, 0.0, 0.4, 0.0, 0.0, -1.3, -5.0, 1.0];
            g.load_matrix_d(&maybe_transposed(&md, t));
            let rot: [f32; 16] = [0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
            g.mult_matrix_f(&maybe_transposed(&rot, t));
            colour_quad(g);
            g.pop_matrix();
            // Ortho in a sub-viewport, projection pushed and popped.
            g.matrix_mode(gl::PROJECTION);
            g.push_matrix();
            g.load_identity();
            g.ortho(-2.0, 2.0, -2.0, 2.0, -1.0, 1.0);
            g.matrix_mode(gl::MODELVIEW);
            g.push_matrix();
            g.load_identity();
            g.translate_f(1.4, -1.4, 0.0);
            g.rotate_f(-20.0, 0.0, 0.0, 1.0);
            g.scale_f(0.4, 0.4, 1.0);
            colour_quad(g);
            g.pop_matrix();
            g.matrix_mode(gl::PROJECTION);
            g.pop_matrix();
            g.matrix_mode(gl::MODELVIEW);
            // After the pops the frustum and translate(0,0,-6) are current again.
            g.translate_f(2.0, 1.2, 0.0);
            g.scale_f(0.4, 0.4, 0.4);
            colour_quad(g);
        }
    };
    // Control: the loaded and multiplied matrices read row-major.
    judge("matrix_ops", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// Runs `calls` on a fresh ffvk context (validation on) and on real GL; returns what each
/// returned (typically the `get_error` values), after checking ffvk's validation log.
fn on_both<T>(w: u32, h: u32, calls: &dyn Fn(&mut dyn Gl) -> T) -> (T, T) {
    let (mut ctx, log) = validated_context(w, h);
    let ours = calls(&mut ctx);
    ctx.finish();
    teardown(ctx, &log);
    let mut r = ref_gl(w, h);
    let theirs = calls(&mut r);
    (ours, theirs)
}

/// Reads every pending error (GL keeps one; the loop also catches a second flag).
fn drain(g: &mut dyn Gl) -> Vec<GLenum> {
    let mut v = Vec::new();
    for _ in 0..4 {
        match g.get_error() {
            gl::NO_ERROR => break,
            e => v.push(e),
        }
    }
    v
}

/// Asserts two float vectors agree within `eps`.
fn assert_close(what: &str, a: &[f32], b: &[f32], eps: f32) {
    assert!(
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= eps),
        "{what}: ffvk {a:?} vs real GL {b:?}"
    );
}

#[test]
fn matrix_stack_errors_and_queries_match_real_gl() {
    let seq = |g: &mut dyn Gl| {
        let mut out: Vec<Vec<f32>> = Vec::new();
        let mut errs = Vec::new();
        for (mode, depth_q, max_q) in [
            (gl::MODELVIEW, gl::MODELVIEW_STACK_DEPTH, gl::MAX_MODELVIEW_STACK_DEPTH),
            (gl::PROJECTION, gl::PROJECTION_STACK_DEPTH, gl::MAX_PROJECTION_STACK_DEPTH),
            (gl::TEXTURE, gl::TEXTURE_STACK_DEPTH, gl::MAX_TEXTURE_STACK_DEPTH),
        ] {
            g.matrix_mode(mode);
            let max = g.get_integer_v(max_q)[0];
            out.push(vec![max as f32]);
            g.translate_f(1.0, 2.0, 3.0);
            // One push past the maximum overflows and leaves the stack unchanged.
            for _ in 0..max {
                g.push_matrix();
                errs.push(g.get_error());
            }
            g.rotate_f(10.0, 0.0, 0.0, 1.0);
            out.push(g.get_float_v(depth_q));
            for _ in 0..max + 1 {
                g.pop_matrix();
                errs.push(g.get_error());
            }
            out.push(g.get_float_v(depth_q));
            out.push(g.get_float_v(match mode {
                gl::MODELVIEW => gl::MODELVIEW_MATRIX,
                gl::PROJECTION => gl::PROJECTION_MATRIX,
                _ => gl::TEXTURE_MATRIX,
            }));
        }
        g.matrix_mode(gl::MODELVIEW);
        g.load_identity();
        g.frustum(-1.0, 2.0, -1.5, 1.0, 0.5, 30.0);
        g.ortho(-3.0, 1.0, -1.0, 4.0, -2.0, 9.0);
        g.rotate_f(33.0, 1.0, -2.0, 0.5);
        g.scale_f(1.5, -0.5, 2.0);
        g.glu_perspective(50.0, 1.3, 0.1, 50.0);
        g.glu_look_at(1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        out.push(g.get_float_v(gl::MODELVIEW_MATRIX));
        out.push(g.get_float_v(gl::MATRIX_MODE));
        (errs, out)
    };
    let ((e1, o1), (e2, o2)) = on_both(32, 32, &seq);
    assert_eq!(e1, e2, "stack error sequence");
    assert_eq!(o1.len(), o2.len());
    for (i, (a, b)) in o1.iter().zip(&o2).enumerate() {
        let scale = b.iter().fold(1.0f32, |m, v| m.max(v.abs()));
        assert_close(&format!("matrix query {i}"), a, b, 1e-5 * scale);
    }
}

/// Sets up `cell` of a `cols`×`rows` grid over the framebuffer as the viewport.
fn cell_viewport(g: &mut dyn Gl, cell: usize, cols: usize, rows: usize, w: u32, h: u32) {
    let (cw, ch) = (w as usize / cols, h as usize / rows);
    g.viewport(((cell % cols) * cw) as i32, ((cell / cols) * ch) as i32, cw as i32, ch as i32);
}

/// A quad in NDC from (x0,y0) to (x1,y1), depth z0 on the left to z1 on the right.
fn depth_quad(g: &mut dyn Gl, (x0, y0, x1, y1): (f32, f32, f32, f32), z0: f32, z1: f32, c: [f32; 4]) {
    g.color4f(c[0], c[1], c[2], c[3]);
    g.begin(gl::QUADS);
    g.vertex3f(x0, y0, z0);
    g.vertex3f(x1, y0, z1);
    g.vertex3f(x1, y1, z1);
    g.vertex3f(x0, y1, z0);
    g.end();
}

/// Identity matrices: NDC drawing.
fn identity(g: &mut dyn Gl) {
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

#[test]
fn depth_funcs_and_depth_mask() {
    // `inv`: each comparison replaced by its opposite (LESS ↔ GEQUAL, …) and the mask
    // cells swapped: the control.
    let scene = |inv: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            identity(g);
            g.enable(gl::DEPTH_TEST);
            let funcs = [gl::NEVER, gl::LESS, gl::EQUAL, gl::LEQUAL, gl::GREATER, gl::NOTEQUAL, gl::GEQUAL, gl::ALWAYS];
            for (i, &f) in funcs.iter().enumerate() {
                let f = if inv { funcs[7 - i] } else { f };
                cell_viewport(g, i, 4, 3, W, H);
                g.depth_func(gl::LESS);
                // A flat reference quad at z = 0, then a sloped one crossing it and a flat one at
                // the same depth (EQUAL / LEQUAL / GEQUAL / NOTEQUAL see the difference).
                depth_quad(g, (-0.9, -0.9, 0.9, 0.9), 0.0, 0.0, [0.3, 0.3, 0.9, 1.0]);
                g.depth_func(f);
                depth_quad(g, (-0.7, -0.2, 0.7, 0.8), -0.8, 0.8, [1.0, 0.5, 0.1, 1.0]);
                depth_quad(g, (-0.6, -0.8, 0.6, -0.4), 0.0, 0.0, [0.1, 1.0, 0.4, 1.0]);
            }
            // Depth mask off: a near quad that does not write depth, then a far one drawn over it.
            for (cell, mask) in [(8, inv), (9, !inv)] {
                cell_viewport(g, cell, 4, 3, W, H);
                g.depth_func(gl::LESS);
                g.depth_mask(mask);
                depth_quad(g, (-0.8, -0.8, 0.4, 0.4), -0.5, -0.5, [1.0, 1.0, 0.2, 1.0]);
                g.depth_mask(true);
                depth_quad(g, (-0.4, -0.4, 0.8, 0.8), 0.5, 0.5, [0.8, 0.2, 0.8, 1.0]);
            }
            // Depth test off ignores depth, but GL still does not write depth then.
            cell_viewport(g, 10, 4, 3, W, H);
            g.disable(gl::DEPTH_TEST);
            depth_quad(g, (-0.8, -0.8, 0.4, 0.4), 0.9, 0.9, [0.2, 0.9, 0.9, 1.0]);
            depth_quad(g, (-0.4, -0.4, 0.8, 0.8), -0.9, -0.9, [0.9, 0.3, 0.3, 1.0]);
            g.enable(gl::DEPTH_TEST);
            depth_quad(g, (-0.9, -0.1, 0.9, 0.1), 0.95, 0.95, [1.0, 1.0, 1.0, 1.0]);
        }
    };
    judge("depth_funcs_mask", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

#[test]
fn cull_faces_with_both_windings() {
    // `flip`: every glFrontFace reversed (the control).
    let scene = |flip: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            identity(g);
            g.enable(gl::CULL_FACE);
            let combos = [
                (gl::CCW, gl::BACK),
                (gl::CCW, gl::FRONT),
                (gl::CW, gl::BACK),
                (gl::CW, gl::FRONT),
                (gl::CCW, gl::FRONT_AND_BACK),
                (gl::CW, 0),
            ];
            for (i, &(ff, cull)) in combos.iter().enumerate() {
                cell_viewport(g, i, 3, 2, W, H);
                g.front_face(if flip { gl::CCW + gl::CW - ff } else { ff });
                if cull == 0 {
                    g.disable(gl::CULL_FACE);
                } else {
                    g.cull_face(cull);
                }
                // Left: counter-clockwise; right: clockwise.
                prim(g, gl::TRIANGLES, &[[-0.9, -0.8], [-0.1, -0.8], [-0.5, 0.8]], 0);
                prim(g, gl::TRIANGLES, &[[0.1, -0.8], [0.5, 0.8], [0.9, -0.8]], 3);
            }
        }
    };
    judge("cull_faces", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// Consecutive draws of one frame alternating glFrontFace, glCullFace and GL_CULL_FACE, as
/// glknots does: front face and cull mode are dynamic state in ffvk (one pipeline for both
/// windings), so each draw must see its own values, not the previous draw's. The last row
/// draws with two-sided lighting and culling off, the winding alternating per quad: the
/// colour is `gl_FrontFacing`'s (front red, back blue), which follows the dynamic front face.
/// A line loop between the triangles checks that lines are never culled.
fn alternating_facing_scene(flip: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        clear(g);
        identity(g);
        let ff = |g: &mut dyn Gl, f: GLenum| g.front_face(if flip { gl::CCW + gl::CW - f } else { f });
        let culls = [gl::BACK, gl::FRONT, 0, gl::BACK, gl::FRONT_AND_BACK, gl::FRONT, gl::BACK, 0];
        for (i, &cull) in culls.iter().enumerate() {
            cell_viewport(g, i, 4, 3, W, H);
            ff(g, if i % 2 == 0 { gl::CCW } else { gl::CW });
            if cull == 0 {
                g.disable(gl::CULL_FACE);
            } else {
                g.enable(gl::CULL_FACE);
                g.cull_face(cull);
            }
            // Left: counter-clockwise; right: clockwise.
            prim(g, gl::TRIANGLES, &[[-0.9, -0.8], [-0.1, -0.8], [-0.5, 0.8]], 0);
            prim(g, gl::LINE_LOOP, &[[-0.95, -0.95], [0.95, -0.95], [0.95, 0.95]], 5);
            prim(g, gl::TRIANGLES, &[[0.1, -0.8], [0.5, 0.8], [0.9, -0.8]], 3);
        }
        g.disable(gl::CULL_FACE);
        g.enable(gl::LIGHTING);
        g.enable(gl::LIGHT0);
        g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1);
        g.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &[1.0, 1.0, 1.0, 1.0]);
        g.material_fv(gl::FRONT, gl::AMBIENT, &[0.7, 0.1, 0.1, 1.0]);
        g.material_fv(gl::BACK, gl::AMBIENT, &[0.1, 0.2, 0.8, 1.0]);
        g.material_fv(gl::FRONT_AND_BACK, gl::DIFFUSE, &[0.3, 0.3, 0.3, 1.0]);
        for i in 0..4 {
            cell_viewport(g, 8 + i, 4, 3, W, H);
            ff(g, if i % 2 == 0 { gl::CW } else { gl::CCW });
            g.normal3f(0.0, 0.0, 1.0);
            g.begin(gl::TRIANGLES);
            g.vertex2f(-0.8, -0.7);
            g.vertex2f(0.8, -0.7);
            g.vertex2f(0.0, 0.7);
            g.end();
        }
        g.disable(gl::LIGHTING);
    }
}

#[test]
fn cull_and_front_face_alternate_between_draws() {
    // `flip`: every glFrontFace reversed (the control).
    let (scene, control) = (alternating_facing_scene(false), alternating_facing_scene(true));
    judge("cull_front_face_alternating", W, H, Tolerance::DEFAULT, &scene, &control);
}

/// glFrontFace and glCullFace are dynamic state: alternating them between draws (and
/// between frames) creates no pipeline after the first frame has made the two it needs
/// (triangles and lines).
#[test]
fn alternating_windings_share_one_pipeline() {
    let (mut ctx, log) = validated_context(W, H);
    let frame = |g: &mut ffvk::Context| {
        alternating_facing_scene(false)(g);
        g.finish();
    };
    frame(&mut ctx);
    let before = ctx.backend().stats();
    for _ in 0..3 {
        frame(&mut ctx);
        alternating_facing_scene(true)(&mut ctx);
        ctx.finish();
    }
    let after = ctx.backend().stats();
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
    assert_eq!(after.pipelines, before.pipelines, "windings and cull modes compile no pipelines");
    // One frame: unlit triangles, lines and lit triangles (no pipeline per winding).
    assert!(before.pipelines <= 3, "{} pipelines for one frame", before.pipelines);
}

#[test]
fn viewports_depth_range_and_scissor() {
    // `plain`: the control, with the default depth range throughout and no scissor test.
    let scene = |plain: bool| {
        move |g: &mut dyn Gl| {
            let depth_range = |g: &mut dyn Gl, n: f64, f: f64| {
                g.depth_range(if plain { 0.0 } else { n }, if plain { 1.0 } else { f })
            };
            clear(g);
            identity(g);
            g.enable(gl::DEPTH_TEST);
            // Two overlapping viewports; the second's depth range puts its (nearer in NDC) quad
            // behind the first's.
            g.viewport(10, 10, 90, 70);
            depth_range(g, 0.0, 0.5);
            depth_quad(g, (-0.9, -0.9, 0.9, 0.9), 0.5, 0.5, [0.9, 0.4, 0.1, 1.0]);
            g.viewport(50, 30, 100, 80);
            depth_range(g, 0.6, 1.0);
            depth_quad(g, (-0.9, -0.9, 0.9, 0.9), -0.9, -0.9, [0.2, 0.6, 1.0, 1.0]);
            // A reversed range: far maps to 0.
            depth_range(g, 1.0, 0.0);
            g.viewport(0, 60, 60, 60);
            depth_quad(g, (-0.9, -0.9, 0.9, 0.9), 0.0, 0.0, [0.5, 1.0, 0.5, 1.0]);
            g.depth_range(0.0, 1.0);
            // Scissored clear and draw.
            g.viewport(0, 0, W as i32, H as i32);
            if !plain {
                g.enable(gl::SCISSOR_TEST);
            }
            g.scissor(100, 5, 50, 30);
            g.clear_color(0.8, 0.8, 0.2, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.scissor(120, 0, 30, 100);
            g.disable(gl::DEPTH_TEST);
            prim(g, gl::TRIANGLES, &[[-0.2, -0.9], [0.95, -0.6], [0.7, 0.9]], 2);
            g.disable(gl::SCISSOR_TEST);
        }
    };
    judge("viewport_depth_range_scissor", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// A quad whose alpha runs 0 → 1 left to right and colour by corner.
fn alpha_ramp_quad(g: &mut dyn Gl) {
    g.begin(gl::QUADS);
    g.color4f(1.0, 0.2, 0.2, 0.0);
    g.vertex2f(-0.9, -0.9);
    g.color4f(0.2, 1.0, 0.2, 1.0);
    g.vertex2f(0.9, -0.9);
    g.color4f(0.2, 0.2, 1.0, 1.0);
    g.vertex2f(0.9, 0.9);
    g.color4f(1.0, 1.0, 0.2, 0.0);
    g.vertex2f(-0.9, 0.9);
    g.end();
}

/// Five flat vertical strips with alpha 0, 64, 128, 192 and 255 (exactly representable:
/// glColor4ub, flat shading), coloured by strip.
fn alpha_steps(g: &mut dyn Gl) {
    g.shade_model(gl::FLAT);
    for (i, a) in [0u8, 64, 128, 192, 255].into_iter().enumerate() {
        let [r, gg, b] = pal(i);
        let (x0, x1) = (-0.9 + i as f32 * 0.36, -0.9 + (i + 1) as f32 * 0.36);
        g.color4ub((r * 255.0) as u8, (gg * 255.0) as u8, (b * 255.0) as u8, a);
        g.begin(gl::QUADS);
        g.vertex2f(x0, -0.9);
        g.vertex2f(x1, -0.9);
        g.vertex2f(x1, 0.9);
        g.vertex2f(x0, 0.9);
        g.end();
    }
    g.shade_model(gl::SMOOTH);
}

#[test]
fn alpha_test_funcs() {
    // Every function against ref 128/255, which one strip's alpha equals exactly: EQUAL
    // keeps that strip and NOTEQUAL drops only it. The control replaces EQUAL by NEVER and
    // NOTEQUAL by ALWAYS (what a test that never hits equality cannot tell apart).
    let scene = |control: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            identity(g);
            g.enable(gl::ALPHA_TEST);
            let funcs = [gl::NEVER, gl::LESS, gl::EQUAL, gl::LEQUAL, gl::GREATER, gl::NOTEQUAL, gl::GEQUAL, gl::ALWAYS];
            for (i, &f) in funcs.iter().enumerate() {
                cell_viewport(g, i, 4, 2, W, H);
                let f = match f {
                    gl::EQUAL if control => gl::NEVER,
                    gl::NOTEQUAL if control => gl::ALWAYS,
                    f => f,
                };
                g.alpha_func(f, 128.0 / 255.0);
                alpha_steps(g);
            }
        }
    };
    let (ours, _) = judge("alpha_test", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
    // EQUAL (cell 2) keeps the middle strip only; NOTEQUAL (cell 5) drops only it.
    let centre = |cell: u32, strip: u32| probe(&ours, (cell % 4) * 40 + 8 + strip * 6, (cell / 4) * 60 + 30);
    let bg = probe(&ours, 1, 1);
    assert_ne!(centre(2, 2), bg, "EQUAL keeps alpha 128");
    assert_eq!(centre(2, 1), bg, "EQUAL drops alpha 64");
    assert_eq!(centre(5, 2), bg, "NOTEQUAL drops alpha 128");
    assert_ne!(centre(5, 3), bg, "NOTEQUAL keeps alpha 192");
}

#[test]
fn blend_funcs() {
    // `shift`: each cell gets the next cell's factor pair (the control).
    let scene = |shift: usize| {
        move |g: &mut dyn Gl| {
            clear(g);
            identity(g);
            let pairs = [
                (gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA),
                (gl::ONE, gl::ONE),
                (gl::DST_COLOR, gl::ZERO),
                (gl::ONE_MINUS_DST_COLOR, gl::ONE),
                (gl::SRC_ALPHA, gl::ONE),
                (gl::ZERO, gl::SRC_COLOR),
                (gl::SRC_ALPHA_SATURATE, gl::ONE),
                (gl::ONE_MINUS_SRC_ALPHA, gl::SRC_ALPHA),
            ];
            for i in 0..pairs.len() {
                let (s, d) = pairs[(i + shift) % pairs.len()];
                cell_viewport(g, i, 4, 2, W, H);
                g.disable(gl::BLEND);
                // Background: two opaque stripes, alpha 0.6 / 1.
                depth_quad(g, (-1.0, -1.0, 0.0, 1.0), 0.0, 0.0, [0.9, 0.6, 0.1, 0.6]);
                depth_quad(g, (0.0, -1.0, 1.0, 1.0), 0.0, 0.0, [0.1, 0.4, 0.8, 1.0]);
                g.enable(gl::BLEND);
                g.blend_func(s, d);
                alpha_ramp_quad(g);
            }
            g.disable(gl::BLEND);
        }
    };
    judge("blend_funcs", W, H, Tolerance::DEFAULT, &scene(0), &scene(1));
}

#[test]
fn colour_mask_on_draws() {
    // `ignore`: the control, drawing with every channel enabled.
    let scene = |ignore: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            identity(g);
            let masks = [
                [true, false, false, true],
                [false, true, false, true],
                [false, false, true, true],
                [true, true, false, false],
                [false, false, false, false],
                [true, true, true, true],
            ];
            for (i, m) in masks.iter().enumerate() {
                cell_viewport(g, i, 3, 2, W, H);
                if !ignore {
                    g.color_mask(m[0], m[1], m[2], m[3]);
                }
                colour_quad(g);
            }
            g.color_mask(true, true, true, true);
        }
    };
    judge("colour_mask_draw", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

#[test]
fn colour_mask_on_clear() {
    // `ignore`: the control, whose clears ignore the masks.
    let scene = |ignore: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            identity(g);
            colour_quad(g);
            // A masked clear leaves the other channels: red only over the whole frame, then
            // green and blue only inside a scissor.
            let mask = |g: &mut dyn Gl, r: bool, gg: bool, b: bool, a: bool| {
                if !ignore {
                    g.color_mask(r, gg, b, a);
                }
            };
            mask(g, true, false, false, false);
            g.clear_color(0.9, 0.9, 0.9, 0.9);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.enable(gl::SCISSOR_TEST);
            g.scissor(40, 30, 60, 50);
            mask(g, false, true, true, false);
            g.clear_color(0.0, 0.0, 0.0, 0.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.disable(gl::SCISSOR_TEST);
            g.color_mask(true, true, true, true);
        }
    };
    judge("colour_mask_clear", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// Emits a UV sphere of radius `r` as triangle strips with normals and texcoords
/// (`slices` around, `stacks` pole to pole; `stacks_drawn` < `stacks` leaves it open).
fn sphere(g: &mut dyn Gl, r: f32, slices: usize, stacks: usize, stacks_drawn: usize) {
    use std::f32::consts::PI;
    let p = |i: usize, j: usize| {
        let (th, ph) = (i as f32 / slices as f32 * 2.0 * PI, j as f32 / stacks as f32 * PI);
        let n = [ph.sin() * th.cos(), ph.cos(), -ph.sin() * th.sin()];
        (n, [i as f32 / slices as f32, j as f32 / stacks as f32])
    };
    for j in 0..stacks_drawn {
        g.begin(gl::TRIANGLE_STRIP);
        for i in 0..=slices {
            for jj in [j, j + 1] {
                let (n, t) = p(i, jj);
                g.normal3f(n[0], n[1], n[2]);
                g.tex_coord2f(t[0], t[1]);
                g.vertex3f(n[0] * r, n[1] * r, n[2] * r);
            }
        }
        g.end();
    }
}

/// Perspective for a viewport of aspect `aspect`, camera 5 units back.
fn camera(g: &mut dyn Gl, aspect: f64) {
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.glu_perspective(40.0, aspect, 1.0, 20.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.translate_f(0.0, 0.0, -5.0);
}

/// One directional light (LIGHT0) and one attenuated positional spot light (LIGHT1),
/// specified in the camera's frame; a blue, shiny material.
fn lights(g: &mut dyn Gl) {
    g.enable(gl::LIGHTING);
    g.enable(gl::DEPTH_TEST);
    g.enable(gl::LIGHT0);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[1.0, 1.0, 1.0, 0.0]);
    g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[0.6, 0.6, 0.55, 1.0]);
    g.light_fv(gl::LIGHT0, gl::SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    g.light_fv(gl::LIGHT0, gl::AMBIENT, &[0.05, 0.05, 0.05, 1.0]);
    g.enable(gl::LIGHT1);
    g.light_fv(gl::LIGHT1, gl::POSITION, &[-2.0, 0.5, 2.5, 1.0]);
    g.light_fv(gl::LIGHT1, gl::SPOT_DIRECTION, &[2.0, -0.5, -2.5]);
    g.light_f(gl::LIGHT1, gl::SPOT_CUTOFF, 25.0);
    g.light_f(gl::LIGHT1, gl::SPOT_EXPONENT, 6.0);
    g.light_f(gl::LIGHT1, gl::CONSTANT_ATTENUATION, 0.5);
    g.light_f(gl::LIGHT1, gl::LINEAR_ATTENUATION, 0.1);
    g.light_f(gl::LIGHT1, gl::QUADRATIC_ATTENUATION, 0.05);
    g.light_fv(gl::LIGHT1, gl::DIFFUSE, &[1.0, 0.4, 0.2, 1.0]);
    g.light_fv(gl::LIGHT1, gl::SPECULAR, &[1.0, 0.6, 0.3, 1.0]);
    g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT, &[0.2, 0.2, 0.3, 1.0]);
    g.material_fv(gl::FRONT_AND_BACK, gl::DIFFUSE, &[0.3, 0.5, 0.9, 1.0]);
    g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.8, 0.8, 0.8, 1.0]);
    g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 40.0);
}

/// Two viewports side by side, `each(g, side)` drawing into each.
fn halves(g: &mut dyn Gl, each: &dyn Fn(&mut dyn Gl, usize)) {
    for side in 0..2 {
        g.viewport(side as i32 * W as i32 / 2, 0, W as i32 / 2, H as i32);
        camera(g, (W / 2) as f64 / H as f64);
        each(g, side);
    }
}

#[test]
fn lit_sphere_spot_and_local_viewer() {
    // The spot axis points at the sphere centre, and the sphere subtends 21.7° from the
    // light: a 12° cutoff puts the cone's hard edge across the lit hemisphere (25° would
    // light the whole visible sphere, like 90°). The control has cutoff 90 (no cone).
    let scene = |cutoff: f32| {
        move |g: &mut dyn Gl| {
            clear(g);
            halves(g, &|g, side| {
                lights(g);
                g.light_f(gl::LIGHT1, gl::SPOT_CUTOFF, cutoff);
                g.light_model_i(gl::LIGHT_MODEL_LOCAL_VIEWER, side as i32);
                g.material_f(gl::FRONT, gl::SHININESS, if side == 0 { 40.0 } else { 10.0 });
                sphere(g, 1.2, 32, 24, 24);
            });
        }
    };
    judge("lit_sphere_spot_local_viewer", W, H, Tolerance::DEFAULT, &scene(12.0), &scene(90.0));
}

#[test]
fn two_sided_lighting() {
    // `swap`: LIGHT_MODEL_TWO_SIDE on the other half (the control).
    let scene = |swap: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            halves(g, &|g, side| {
                lights(g);
                g.material_fv(gl::BACK, gl::DIFFUSE, &[0.9, 0.7, 0.1, 1.0]);
                g.material_fv(gl::BACK, gl::AMBIENT, &[0.3, 0.1, 0.1, 1.0]);
                g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, (side == 1) as i32 ^ swap as i32);
                // An open bowl (open at -y) tilted so the opening faces the camera, which then
                // sees its inside (back faces). (+50° turned the opening away: two-sided
                // lighting on and off gave identical images.)
                g.rotate_f(-50.0, 1.0, 0.0, 0.0);
                sphere(g, 1.2, 32, 24, 15);
            });
        }
    };
    judge("two_sided_lighting", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

#[test]
fn colour_material_modes() {
    // `swap`: the two halves' COLOR_MATERIAL modes exchanged (the control).
    let scene = |swap: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            halves(g, &|g, side| {
                lights(g);
                g.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &[0.4, 0.4, 0.4, 1.0]);
                let first = (side == 0) != swap;
                g.color_material(gl::FRONT_AND_BACK, if first { gl::AMBIENT_AND_DIFFUSE } else { gl::DIFFUSE });
                g.enable(gl::COLOR_MATERIAL);
                // A colour *after* the enable, different per side: Mesa (unlike GL 2.1 §2.14.3)
                // neither copies the current colour at glEnable(COLOR_MATERIAL) nor on a glColor
                // that repeats the current value, so only a changing colour is comparable.
                if side == 0 {
                    g.color3f(0.9, 0.3, 0.2);
                } else {
                    g.color3f(0.2, 0.8, 0.3);
                }
                sphere(g, 1.2, 32, 24, 24);
                g.disable(gl::COLOR_MATERIAL);
            });
        }
    };
    judge("colour_material", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

#[test]
fn normalize_vs_rescale_normal() {
    // `off`: the control, with neither NORMALIZE nor RESCALE_NORMAL in any cell.
    let scene = |off: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            for cell in 0..4 {
                cell_viewport(g, cell, 2, 2, W, H);
                camera(g, 4.0 / 3.0);
                lights(g);
                // The sphere is drawn with radius 2.4 scaled by 0.5: its normals shrink too.
                if cell == 3 {
                    g.scale_f(0.5, 0.8, 0.5);
                } else {
                    g.scale_f(0.5, 0.5, 0.5);
                }
                match cell {
                    _ if off => {}
                    1 | 3 => g.enable(gl::NORMALIZE),
                    2 => g.enable(gl::RESCALE_NORMAL),
                    _ => {}
                }
                sphere(g, 2.4, 24, 16, 16);
                g.disable(gl::NORMALIZE);
                g.disable(gl::RESCALE_NORMAL);
            }
        }
    };
    judge("normalize_rescale", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// A 2×2 RGBA texture of two greys and two colours, nearest-filtered, bound to the active
/// unit.
fn small_texture(g: &mut dyn Gl, texels: [[u8; 4]; 4]) -> u32 {
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    let data: Vec<u8> = texels.iter().flatten().copied().collect();
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    t
}

#[test]
fn separate_specular_colour() {
    // `swap`: the halves' LIGHT_MODEL_COLOR_CONTROL exchanged (the control).
    let scene = |swap: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            small_texture(g, [[120, 120, 120, 255], [200, 60, 60, 255], [60, 200, 60, 255], [90, 90, 90, 255]]);
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
            halves(g, &|g, side| {
                lights(g);
                let ctl = if (side == 0) != swap { gl::SINGLE_COLOR } else { gl::SEPARATE_SPECULAR_COLOR };
                g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, ctl as i32);
                sphere(g, 1.2, 32, 24, 24);
            });
        }
    };
    judge("separate_specular", W, H, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// A 7×5 grid mesh: positions (xyz), colours (rgba) and TRIANGLES indices.
fn grid_mesh() -> (Vec<f32>, Vec<f32>, Vec<u32>) {
    let (nx, ny) = (7usize, 5usize);
    let (mut pos, mut col, mut idx) = (Vec::new(), Vec::new(), Vec::new());
    for y in 0..ny {
        for x in 0..nx {
            let (fx, fy) = (x as f32 / (nx - 1) as f32, y as f32 / (ny - 1) as f32);
            pos.extend_from_slice(&[fx * 1.8 - 0.9 + 0.05 * fy, fy * 1.8 - 0.9 + 0.03 * fx, 0.2 * fx - 0.1]);
            let c = pal(x + y * 3);
            col.extend_from_slice(&[c[0], c[1], c[2], 1.0]);
        }
    }
    for y in 0..ny - 1 {
        for x in 0..nx - 1 {
            let i = (y * nx + x) as u32;
            let n = nx as u32;
            idx.extend_from_slice(&[i, i + 1, i + n + 1, i, i + n + 1, i + n]);
        }
    }
    (pos, col, idx)
}

/// How `array_scene` submits the mesh.
#[derive(Clone, Copy, Debug)]
enum Submit {
    Immediate,
    DrawArrays,
    ElementsU16,
    ElementsU32,
}

/// The grid mesh, tilted, drawn through `how`; with `off_by_one` every vertex gets the
/// next vertex's colour (an attribute offset bug: the control).
fn array_scene(g: &mut dyn Gl, how: Submit, off_by_one: bool) {
    clear(g);
    identity(g);
    g.rotate_f(20.0, 0.0, 0.0, 1.0);
    g.enable(gl::DEPTH_TEST);
    let (pos, mut col, idx) = grid_mesh();
    if off_by_one {
        col.rotate_left(4);
    }
    match how {
        Submit::Immediate => {
            g.begin(gl::TRIANGLES);
            for &i in &idx {
                let i = i as usize;
                g.color4f(col[i * 4], col[i * 4 + 1], col[i * 4 + 2], col[i * 4 + 3]);
                g.vertex3f(pos[i * 3], pos[i * 3 + 1], pos[i * 3 + 2]);
            }
            g.end();
        }
        Submit::DrawArrays => {
            // De-indexed copies, with an interleaved stride for the colours.
            let p: Vec<f32> = idx.iter().flat_map(|&i| pos[i as usize * 3..i as usize * 3 + 3].to_vec()).collect();
            let c: Vec<f32> = idx
                .iter()
                .flat_map(|&i| {
                    let mut v = col[i as usize * 4..i as usize * 4 + 4].to_vec();
                    v.extend_from_slice(&[9.0, 9.0]);
                    v
                })
                .collect();
            g.vertex_pointer(3, 0, &p);
            g.color_pointer(4, 24, &c);
            g.enable_client_state(gl::VERTEX_ARRAY);
            g.enable_client_state(gl::COLOR_ARRAY);
            g.draw_arrays(gl::TRIANGLES, 0, idx.len() as i32);
        }
        Submit::ElementsU16 | Submit::ElementsU32 => {
            g.vertex_pointer(3, 0, &pos);
            g.color_pointer(4, 0, &col);
            g.enable_client_state(gl::VERTEX_ARRAY);
            g.enable_client_state(gl::COLOR_ARRAY);
            if let Submit::ElementsU16 = how {
                let i16: Vec<u16> = idx.iter().map(|&i| i as u16).collect();
                g.draw_elements_u16(gl::TRIANGLES, &i16);
            } else {
                g.draw_elements_u32(gl::TRIANGLES, &idx);
            }
        }
    }
    g.disable_client_state(gl::VERTEX_ARRAY);
    g.disable_client_state(gl::COLOR_ARRAY);
}

#[test]
fn vertex_arrays_match_immediate_mode() {
    let (immediate, _) =
        judge("arrays_immediate", 96, 72, Tolerance::DEFAULT, &|g| array_scene(g, Submit::Immediate, false), &|g| {
            array_scene(g, Submit::Immediate, true)
        });
    for how in [Submit::DrawArrays, Submit::ElementsU16, Submit::ElementsU32] {
        let (ours, _) = judge(
            &format!("arrays_{how:?}"),
            96,
            72,
            Tolerance::DEFAULT,
            &move |g| array_scene(g, how, false),
            &move |g| array_scene(g, how, true),
        );
        let (c, _) = compare(&ours, &immediate, &Tolerance::DEFAULT);
        assert_eq!(c.max_diff, 0, "{how:?} differs from immediate mode in ffvk: {c:?}");
    }
}

#[test]
fn texcoord_arrays_on_two_units() {
    // `swap`: the two units' coordinate arrays exchanged (the control).
    let scene = |swap: bool| {
        move |g: &mut dyn Gl| {
            clear(g);
            identity(g);
            let (pos, col, idx) = grid_mesh();
            let n = pos.len() / 3;
            let t0: Vec<f32> = (0..n).flat_map(|i| [pos[i * 3] + 1.0, pos[i * 3 + 1] + 1.0]).collect();
            let t1: Vec<f32> = (0..n).flat_map(|i| [pos[i * 3 + 1] * 2.0, pos[i * 3] * 3.0, 0.0]).collect();
            g.active_texture(gl::TEXTURE0);
            small_texture(g, [[255, 255, 255, 255], [255, 80, 80, 255], [80, 255, 80, 255], [80, 80, 255, 255]]);
            g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, gl::REPEAT as i32);
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
            g.active_texture(gl::TEXTURE1);
            small_texture(g, [[255, 255, 255, 255], [128, 128, 128, 255], [200, 200, 200, 255], [60, 60, 60, 255]]);
            g.enable(gl::TEXTURE_2D);
            g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
            g.vertex_pointer(3, 0, &pos);
            g.color_pointer(4, 0, &col);
            let (u0, u1) = if swap { (gl::TEXTURE1, gl::TEXTURE0) } else { (gl::TEXTURE0, gl::TEXTURE1) };
            g.client_active_texture(u0);
            g.tex_coord_pointer(2, 0, &t0);
            g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
            g.client_active_texture(u1);
            g.tex_coord_pointer(3, 0, &t1);
            g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
            g.enable_client_state(gl::VERTEX_ARRAY);
            g.enable_client_state(gl::COLOR_ARRAY);
            g.draw_elements_u32(gl::TRIANGLES, &idx);
        }
    };
    judge("texcoord_arrays_2_units", 96, 72, Tolerance::DEFAULT, &scene(false), &scene(true));
}

/// A coloured star (a POLYGON fan around its centre, as TRIANGLE_FAN) plus an outline quad.
fn star_mesh(g: &mut dyn Gl) {
    g.begin(gl::TRIANGLE_FAN);
    g.color3f(1.0, 1.0, 1.0);
    g.vertex2f(0.0, 0.0);
    for i in 0..=10 {
        let a = i as f32 * std::f32::consts::PI / 5.0;
        let r = if i % 2 == 0 { 1.0 } else { 0.45 };
        let c = pal(i);
        g.color3f(c[0], c[1], c[2]);
        g.vertex2f(r * a.cos(), r * a.sin());
    }
    g.end();
}

#[test]
fn display_lists_under_different_matrices() {
    // `mode`: the second list's mode; the control compiles it with COMPILE, so the
    // COMPILE_AND_EXECUTE draw is missing.
    let scene = |mode: GLenum| {
        move |g: &mut dyn Gl| {
            clear(g);
            camera(g, W as f64 / H as f64);
            let base = g.gen_lists(2);
            g.new_list(base, gl::COMPILE);
            star_mesh(g);
            g.end_list();
            for (i, (x, y, a, s)) in
                [(-1.3, 0.6, 0.0, 0.6), (0.0, 0.6, 20.0, 0.4), (1.3, 0.6, 45.0, 0.8), (-1.3, -0.7, 90.0, 0.3)]
                    .iter()
                    .enumerate()
            {
                g.push_matrix();
                g.translate_f(*x, *y, 0.0);
                g.rotate_f(*a, 0.0, 0.0, 1.0);
                g.rotate_f(i as f32 * 25.0, 1.0, 0.0, 0.0);
                g.scale_f(*s, *s, *s);
                g.call_list(base);
                g.pop_matrix();
            }
            // COMPILE_AND_EXECUTE draws now (under this matrix) and again when called.
            g.push_matrix();
            g.translate_f(0.0, -0.7, 0.0);
            g.scale_f(0.5, 0.5, 0.5);
            g.new_list(base + 1, mode);
            g.shade_model(gl::FLAT);
            star_mesh(g);
            g.end_list();
            g.pop_matrix();
            g.push_matrix();
            g.translate_f(1.3, -0.7, 0.0);
            g.scale_f(0.5, 0.5, 0.5);
            g.shade_model(gl::SMOOTH);
            g.call_list(base + 1);
            g.pop_matrix();
            g.shade_model(gl::SMOOTH);
        }
    };
    judge("display_lists", W, H, Tolerance::DEFAULT, &scene(gl::COMPILE_AND_EXECUTE), &scene(gl::COMPILE));
}

#[test]
fn display_lists_record_state_calls() {
    // `mode`: the list's mode; the control uses COMPILE_AND_EXECUTE, as if compiling
    // applied the recorded transform, colour and draw.
    let scene = |mode: GLenum| {
        move |g: &mut dyn Gl| {
            clear(g);
            camera(g, W as f64 / H as f64);
            let l = g.gen_lists(1);
            // The list carries its own transform, colour and enables: compiling must not apply
            // them, calling must.
            g.new_list(l, mode);
            g.push_matrix();
            g.translate_f(0.6, 0.0, 0.0);
            g.rotate_f(30.0, 0.0, 0.0, 1.0);
            g.scale_f(0.5, 0.5, 0.5);
            g.color3f(1.0, 0.5, 0.0);
            g.begin(gl::QUADS);
            g.vertex2f(-1.0, -1.0);
            g.vertex2f(1.0, -1.0);
            g.color3f(0.0, 0.5, 1.0);
            g.vertex2f(1.0, 1.0);
            g.vertex2f(-1.0, 1.0);
            g.end();
            g.pop_matrix();
            g.translate_f(-0.3, 0.0, 0.0);
            g.end_list();
            // Nothing was drawn or moved yet; a quad here shows the matrix is untouched.
            g.color3f(0.3, 0.3, 0.3);
            colour_quad_at(g, 0.0, 1.0);
            for _ in 0..3 {
                g.call_list(l);
            }
            g.color3f(0.9, 0.9, 0.9);
            colour_quad_at(g, 0.0, -1.0);
        }
    };
    judge("display_lists_state", W, H, Tolerance::DEFAULT, &scene(gl::COMPILE), &scene(gl::COMPILE_AND_EXECUTE));
}

/// A small flat quad at (x, y) in the current colour.
fn colour_quad_at(g: &mut dyn Gl, x: f32, y: f32) {
    g.begin(gl::QUADS);
    g.vertex2f(x - 0.2, y - 0.2);
    g.vertex2f(x + 0.2, y - 0.2);
    g.vertex2f(x + 0.2, y + 0.2);
    g.vertex2f(x - 0.2, y + 0.2);
    g.end();
}

/// The queries of one attribute group: (label, glGetFloatv pname) pairs and caps.
struct Group {
    bit: u32,
    floats: &'static [GLenum],
    caps: &'static [GLenum],
}

const GROUPS: [Group; 8] = [
    Group {
        bit: gl::ENABLE_BIT,
        floats: &[],
        caps: &[
            gl::DEPTH_TEST,
            gl::BLEND,
            gl::CULL_FACE,
            // Not LIGHT0..7: llvmpipe's glPopAttrib(ENABLE_BIT) leaves per-light enables as
            // they were (GL 2.1 table 6.12 lists them in the enable group; ffvk restores
            // them), so they are compared under LIGHTING_BIT only.
            gl::LIGHTING,
            gl::TEXTURE_2D,
            gl::NORMALIZE,
            gl::ALPHA_TEST,
            gl::SCISSOR_TEST,
            gl::COLOR_MATERIAL,
        ],
    },
    Group {
        bit: gl::LIGHTING_BIT,
        floats: &[gl::LIGHT_MODEL_AMBIENT, gl::LIGHT_MODEL_TWO_SIDE, gl::LIGHT_MODEL_LOCAL_VIEWER, gl::SHADE_MODEL],
        caps: &[gl::LIGHTING, gl::LIGHT0, gl::COLOR_MATERIAL],
    },
    Group {
        bit: gl::CURRENT_BIT,
        floats: &[gl::CURRENT_COLOR, gl::CURRENT_NORMAL, gl::CURRENT_TEXTURE_COORDS],
        caps: &[],
    },
    Group { bit: gl::VIEWPORT_BIT, floats: &[gl::VIEWPORT, gl::DEPTH_RANGE], caps: &[] },
    Group {
        bit: gl::DEPTH_BUFFER_BIT,
        floats: &[gl::DEPTH_FUNC, gl::DEPTH_WRITEMASK, gl::DEPTH_CLEAR_VALUE],
        caps: &[gl::DEPTH_TEST],
    },
    Group {
        bit: gl::COLOR_BUFFER_BIT,
        floats: &[
            gl::COLOR_CLEAR_VALUE,
            gl::COLOR_WRITEMASK,
            gl::BLEND_SRC,
            gl::BLEND_DST,
            gl::ALPHA_TEST_FUNC,
            gl::ALPHA_TEST_REF,
        ],
        caps: &[gl::BLEND, gl::ALPHA_TEST],
    },
    Group {
        bit: gl::TRANSFORM_BIT,
        // The matrices themselves are not in the group: popping leaves them changed.
        floats: &[gl::MATRIX_MODE, gl::MODELVIEW_MATRIX],
        caps: &[gl::NORMALIZE, gl::RESCALE_NORMAL],
    },
    Group { bit: gl::TEXTURE_BIT, floats: &[gl::TEXTURE_BINDING_2D, gl::ACTIVE_TEXTURE], caps: &[gl::TEXTURE_2D] },
];

/// State set A (before the push) or B (after it), touching every group.
fn attrib_state(g: &mut dyn Gl, b: bool, tex: u32) {
    let on = |g: &mut dyn Gl, cap: GLenum, v: bool| if v { g.enable(cap) } else { g.disable(cap) };
    for (i, cap) in GROUPS[0].caps.iter().enumerate() {
        on(g, *cap, (i % 2 == 0) ^ b);
    }
    on(g, gl::RESCALE_NORMAL, b);
    on(g, gl::LIGHT0, !b);
    let f = if b { 0.7 } else { 0.2 };
    g.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &[f, 0.1, 0.3, 1.0]);
    g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, b as i32);
    g.light_model_i(gl::LIGHT_MODEL_LOCAL_VIEWER, !b as i32);
    g.shade_model(if b { gl::FLAT } else { gl::SMOOTH });
    g.color4f(f, 0.5, 0.25, 0.75);
    g.normal3f(0.0, f, 1.0);
    g.tex_coord4f(f, 2.0, 3.0, 4.0);
    g.viewport(if b { 3 } else { 5 }, 7, 20, 30);
    g.depth_range(f as f64, 0.9);
    g.depth_func(if b { gl::GEQUAL } else { gl::LEQUAL });
    g.depth_mask(b);
    g.clear_depth(f as f64);
    g.clear_color(f, 0.25, 0.5, 1.0);
    g.color_mask(b, true, !b, false);
    g.blend_func(if b { gl::ONE } else { gl::SRC_ALPHA }, if b { gl::ZERO } else { gl::ONE_MINUS_SRC_ALPHA });
    g.alpha_func(if b { gl::GREATER } else { gl::LESS }, f);
    g.matrix_mode(if b { gl::PROJECTION } else { gl::TEXTURE });
    g.matrix_mode(gl::MODELVIEW);
    g.translate_f(f, 0.0, 0.0);
    g.matrix_mode(if b { gl::PROJECTION } else { gl::TEXTURE });
    g.active_texture(if b { gl::TEXTURE1 } else { gl::TEXTURE0 });
    g.bind_texture(gl::TEXTURE_2D, if b { tex } else { 0 });
    on(g, gl::TEXTURE_2D, b);
}

/// Every group's queries, as floats (caps as 0/1).
fn attrib_queries(g: &mut dyn Gl, pushed: u32) -> Vec<(GLenum, Vec<f32>)> {
    let mut v = Vec::new();
    for grp in &GROUPS {
        for &p in grp.floats {
            v.push((p, g.get_float_v(p)));
        }
        for &c in grp.caps {
            // See GROUPS: llvmpipe does not restore light enables for ENABLE_BIT.
            if pushed == gl::ENABLE_BIT && c == gl::LIGHT0 {
                continue;
            }
            v.push((c, vec![g.is_enabled(c) as u32 as f32]));
        }
    }
    // Integer queries of normalised values map [0, 1] onto [0, 2³¹ − 1].
    for p in [gl::CURRENT_COLOR, gl::COLOR_CLEAR_VALUE, gl::DEPTH_RANGE, gl::ALPHA_TEST_REF, gl::VIEWPORT] {
        v.push((p, g.get_integer_v(p).iter().map(|&i| i as f32).collect()));
    }
    v
}

#[test]
fn push_pop_attrib_groups_match_real_gl() {
    for grp in &GROUPS {
        let bit = grp.bit;
        let seq = move |g: &mut dyn Gl| {
            let tex = g.gen_textures(1)[0];
            attrib_state(g, false, tex);
            g.push_attrib(bit);
            attrib_state(g, true, tex);
            g.pop_attrib();
            let q = attrib_queries(g, bit);
            (q, drain(g))
        };
        let ((q1, e1), (q2, e2)) = on_both(32, 32, &seq);
        assert_eq!(e1, e2, "errors for group 0x{bit:X}");
        let bad: Vec<String> = q1
            .iter()
            .zip(&q2)
            .filter(|((_, a), (_, b))| {
                let scale = b.iter().fold(1.0f32, |m, v| m.max(v.abs()));
                a.len() != b.len() || a.iter().zip(b.iter()).any(|(x, y)| (x - y).abs() > 1e-5 * scale)
            })
            .map(|((p, a), (_, b))| format!("query 0x{p:04X}: ffvk {a:?} vs real GL {b:?}"))
            .collect();
        assert!(bad.is_empty(), "group 0x{bit:X}:\n{}", bad.join("\n"));
    }
    // Depth errors and ALL_ATTRIB_BITS.
    let seq = |g: &mut dyn Gl| {
        let mut e = Vec::new();
        for _ in 0..17 {
            g.push_attrib(gl::ALL_ATTRIB_BITS);
            e.push(g.get_error());
        }
        for _ in 0..17 {
            g.pop_attrib();
            e.push(g.get_error());
        }
        e
    };
    let (a, b) = on_both(32, 32, &seq);
    assert_eq!(a, b, "attrib stack overflow/underflow");
}

/// `w`×`h` test image in `format` (RGB, RGBA, LUMINANCE) as UNSIGNED_BYTE or FLOAT bytes,
/// rows packed to 4-byte alignment (GL's default unpack alignment).
fn pixel_image(w: usize, h: usize, format: GLenum, float: bool) -> Vec<u8> {
    let comps = match format {
        gl::RGB => 3,
        gl::RGBA => 4,
        _ => 1,
    };
    let mut out = Vec::new();
    for y in 0..h {
        let mut row = Vec::new();
        for x in 0..w {
            let v = [x as f32 / w as f32, y as f32 / h as f32, ((x + y) % 4) as f32 / 3.0, 0.5 + (x % 2) as f32 * 0.5];
            for c in v.iter().take(comps) {
                if float {
                    row.extend_from_slice(&c.to_ne_bytes());
                } else {
                    row.push((c * 255.0).round() as u8);
                }
            }
        }
        while row.len() % 4 != 0 {
            row.push(0);
        }
        out.extend_from_slice(&row);
    }
    out
}

#[test]
fn raster_pos_and_draw_pixels() {
    // `z`: depth of the last raster position. At z = 2 it is outside the view volume
    // (near/far ±1), so the raster position is invalid and that DrawPixels draws nothing,
    // although its image would land on screen at (8, 98); the control puts it at z = 0,
    // where it is valid and draws.
    let scene = |z: f32| {
        move |g: &mut dyn Gl| {
            clear(g);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.ortho(0.0, 4.0, 0.0, 3.0, -1.0, 1.0);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            let kinds = [
                (gl::RGB, false),
                (gl::RGBA, false),
                (gl::LUMINANCE, false),
                (gl::RGB, true),
                (gl::RGBA, true),
                (gl::LUMINANCE, true),
            ];
            for (i, &(format, float)) in kinds.iter().enumerate() {
                // Odd width: exercises row padding for the byte formats.
                let (w, h) = (33, 27);
                let data = pixel_image(w, h, format, float);
                let ty = if float { gl::FLOAT } else { gl::UNSIGNED_BYTE };
                if i % 2 == 0 {
                    g.raster_pos3f((i % 3) as f32 * 1.3 + 0.1, (i / 3) as f32 * 1.4 + 0.2, 0.0);
                } else {
                    g.window_pos2i((i % 3) as i32 * 52 + 4, (i / 3) as i32 * 56 + 8);
                }
                g.draw_pixels(w as i32, h as i32, format, ty, &data);
            }
            // A raster position outside the view volume is invalid: nothing is drawn.
            g.raster_pos3f(0.2, 2.45, z);
            let data = pixel_image(64, 16, gl::RGBA, false);
            g.draw_pixels(64, 16, gl::RGBA, gl::UNSIGNED_BYTE, &data);
        }
    };
    let (ours, _) = judge("draw_pixels", W, H, Tolerance::DEFAULT, &scene(2.0), &scene(0.0));
    let bg = probe(&ours, 159, 119);
    for (x, y) in [(9, 99), (40, 106), (70, 112)] {
        assert_eq!(probe(&ours, x, y), bg, "the invalid raster position drew at ({x}, {y})");
    }
}

/// An entry of the invalid-call table: a name and the calls.
type Case = (&'static str, fn(&mut dyn Gl));

/// ≥ 50 invalid call sequences; each is self-contained (every Begin has its End, every push
/// its pop) so the table can run on one context.
const CASES: &[Case] = &[
    ("enable bad cap", |g| g.enable(0x1234)),
    ("disable bad cap", |g| g.disable(0x1234)),
    ("is_enabled bad cap", |g| {
        g.is_enabled(0x1234);
    }),
    ("get_integer_v bad pname", |g| {
        g.get_integer_v(0x1234);
    }),
    ("get_float_v bad pname", |g| {
        g.get_float_v(0xFFFF);
    }),
    ("depth_func bad", |g| g.depth_func(gl::ZERO)),
    ("alpha_func bad", |g| g.alpha_func(gl::ONE, 0.5)),
    ("blend_func bad src", |g| g.blend_func(0x1234, gl::ONE)),
    ("blend_func bad dst", |g| g.blend_func(gl::ONE, 0x1234)),
    ("blend_func saturate dst", |g| g.blend_func(gl::ONE, gl::SRC_ALPHA_SATURATE)),
    ("cull_face bad", |g| g.cull_face(gl::CW)),
    ("front_face bad", |g| g.front_face(gl::FRONT)),
    ("shade_model bad", |g| g.shade_model(gl::LINE)),
    ("matrix_mode bad", |g| g.matrix_mode(gl::TEXTURE_2D)),
    ("polygon_mode bad face", |g| g.polygon_mode(gl::LEFT, gl::FILL)),
    ("polygon_mode bad mode", |g| g.polygon_mode(gl::FRONT, gl::TRIANGLES)),
    ("hint bad target", |g| g.hint(0x1234, gl::NICEST)),
    ("hint bad mode", |g| g.hint(gl::PERSPECTIVE_CORRECTION_HINT, 0x1234)),
    // Not POLYGON + 1: that is LINES_ADJACENCY, which Mesa's glBegin accepts.
    ("begin bad mode", |g| g.begin(0x1234)),
    ("end without begin", |g| g.end()),
    ("begin inside begin", |g| {
        g.begin(gl::TRIANGLES);
        g.begin(gl::LINES);
        g.end();
    }),
    ("enable inside begin", |g| {
        g.begin(gl::TRIANGLES);
        g.enable(gl::DEPTH_TEST);
        g.end();
    }),
    ("matrix_mode inside begin", |g| {
        g.begin(gl::POINTS);
        g.matrix_mode(gl::PROJECTION);
        g.end();
    }),
    ("push_matrix inside begin", |g| {
        g.begin(gl::POINTS);
        g.push_matrix();
        g.end();
    }),
    ("translate inside begin", |g| {
        g.begin(gl::POINTS);
        g.translate_f(1.0, 0.0, 0.0);
        g.end();
    }),
    ("rotate 0 inside begin", |g| {
        g.begin(gl::POINTS);
        g.rotate_f(0.0, 0.0, 0.0, 1.0);
        g.end();
    }),
    ("load_identity inside begin", |g| {
        g.begin(gl::POINTS);
        g.load_identity();
        g.end();
    }),
    ("get_error inside begin", |g| {
        g.begin(gl::POINTS);
        let e = g.get_error();
        g.end();
        assert_eq!(e, gl::NO_ERROR);
    }),
    ("viewport inside begin", |g| {
        g.begin(gl::LINES);
        g.viewport(0, 0, 4, 4);
        g.end();
    }),
    ("clear inside begin", |g| {
        g.begin(gl::LINES);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.end();
    }),
    ("gen_lists inside begin", |g| {
        g.begin(gl::LINES);
        g.gen_lists(1);
        g.end();
    }),
    ("push_attrib inside begin", |g| {
        g.begin(gl::LINES);
        g.push_attrib(gl::ENABLE_BIT);
        g.end();
    }),
    ("light inside begin", |g| {
        g.begin(gl::LINES);
        g.light_fv(gl::LIGHT0, gl::POSITION, &[0.0, 0.0, 1.0, 0.0]);
        g.end();
    }),
    ("depth_range inside begin", |g| {
        g.begin(gl::LINES);
        g.depth_range(0.0, 1.0);
        g.end();
    }),
    ("get_float_v inside begin", |g| {
        g.begin(gl::LINES);
        g.get_float_v(gl::VIEWPORT);
        g.end();
    }),
    ("is_enabled inside begin", |g| {
        g.begin(gl::LINES);
        g.is_enabled(gl::BLEND);
        g.end();
    }),
    ("draw_arrays inside begin", |g| {
        g.begin(gl::LINES);
        g.draw_arrays(gl::TRIANGLES, 0, 3);
        g.end();
    }),
    ("colour and material inside begin are fine", |g| {
        g.begin(gl::LINES);
        g.color3f(1.0, 0.0, 0.0);
        g.material_f(gl::FRONT, gl::SHININESS, 3.0);
        g.normal3f(0.0, 1.0, 0.0);
        g.end();
    }),
    ("viewport negative width", |g| g.viewport(0, 0, -1, 1)),
    ("scissor negative height", |g| g.scissor(0, 0, 1, -1)),
    ("point_size 0", |g| g.point_size(0.0)),
    ("point_size negative", |g| g.point_size(-2.0)),
    ("line_width 0", |g| g.line_width(0.0)),
    ("clear bad bit", |g| g.clear(0x1)),
    ("frustum left == right", |g| g.frustum(1.0, 1.0, -1.0, 1.0, 1.0, 2.0)),
    ("frustum near <= 0", |g| g.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 2.0)),
    ("frustum far == near", |g| g.frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 2.0)),
    ("ortho near == far", |g| g.ortho(-1.0, 1.0, -1.0, 1.0, 1.0, 1.0)),
    ("pop_matrix underflow", |g| g.pop_matrix()),
    ("projection overflow", |g| {
        g.matrix_mode(gl::PROJECTION);
        for _ in 0..40 {
            g.push_matrix();
        }
        for _ in 0..40 {
            g.pop_matrix();
        }
        g.matrix_mode(gl::MODELVIEW);
    }),
    ("texture stack underflow", |g| {
        g.matrix_mode(gl::TEXTURE);
        g.pop_matrix();
        g.matrix_mode(gl::MODELVIEW);
    }),
    ("pop_attrib underflow", |g| g.pop_attrib()),
    ("light bad light", |g| g.light_fv(gl::LIGHT0 + 8, gl::DIFFUSE, &[1.0; 4])),
    ("light bad pname", |g| g.light_fv(gl::LIGHT0, gl::SHININESS, &[1.0; 4])),
    ("light_f vector pname", |g| g.light_f(gl::LIGHT0, gl::DIFFUSE, 1.0)),
    ("spot exponent > 128", |g| g.light_f(gl::LIGHT1, gl::SPOT_EXPONENT, 129.0)),
    ("spot cutoff 91", |g| g.light_f(gl::LIGHT1, gl::SPOT_CUTOFF, 91.0)),
    ("spot cutoff negative", |g| g.light_f(gl::LIGHT1, gl::SPOT_CUTOFF, -1.0)),
    ("negative attenuation", |g| g.light_f(gl::LIGHT1, gl::CONSTANT_ATTENUATION, -1.0)),
    ("light model bad pname", |g| g.light_model_i(0x1234, 0)),
    ("light model bad colour control", |g| g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, gl::FLAT as i32)),
    ("shininess > 128", |g| g.material_f(gl::FRONT, gl::SHININESS, 129.0)),
    ("material bad face", |g| g.material_fv(gl::LEFT, gl::DIFFUSE, &[1.0; 4])),
    ("material bad pname", |g| g.material_fv(gl::FRONT, gl::POSITION, &[1.0; 4])),
    ("color_material bad mode", |g| g.color_material(gl::FRONT, gl::POSITION)),
    ("color_material bad face", |g| g.color_material(gl::LEFT, gl::DIFFUSE)),
    ("new_list 0", |g| g.new_list(0, gl::COMPILE)),
    ("new_list bad mode", |g| g.new_list(1, 0x1234)),
    ("end_list without new_list", |g| g.end_list()),
    ("new_list inside new_list", |g| {
        g.new_list(5, gl::COMPILE);
        g.new_list(6, gl::COMPILE);
        g.end_list();
    }),
    ("gen_lists negative", |g| {
        g.gen_lists(-1);
    }),
    ("delete_lists negative", |g| g.delete_lists(1, -1)),
    ("enable_client_state bad", |g| g.enable_client_state(gl::DEPTH_TEST)),
    ("vertex_pointer size 1", |g| g.vertex_pointer(1, 0, &[0.0; 4])),
    ("color_pointer size 2", |g| g.color_pointer(2, 0, &[0.0; 4])),
    ("vertex_pointer negative stride", |g| g.vertex_pointer(3, -4, &[0.0; 6])),
    ("draw_arrays bad mode", |g| g.draw_arrays(0x1234, 0, 3)),
    ("draw_arrays negative count", |g| g.draw_arrays(gl::TRIANGLES, 0, -1)),
    ("draw_elements bad mode", |g| g.draw_elements_u16(0x1234, &[0, 1, 2])),
    ("client_active_texture bad", |g| g.client_active_texture(gl::TEXTURE0 + 32)),
    // Past every implementation's limit: llvmpipe accepts units up to its combined image
    // unit count (far above ffvk's 4), see the report.
    ("active_texture bad", |g| g.active_texture(gl::TEXTURE0 + 1000)),
    ("material_f vector pname", |g| g.material_f(gl::FRONT, gl::DIFFUSE, 0.5)),
    ("draw_pixels negative width", |g| g.draw_pixels(-1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &[0; 4])),
    ("draw_pixels bad format", |g| g.draw_pixels(1, 1, 0x1234, gl::UNSIGNED_BYTE, &[0; 4])),
    ("draw_pixels bad type", |g| g.draw_pixels(1, 1, gl::RGBA, 0x1234, &[0; 4])),
    ("read_pixels bad format", |g| {
        g.read_pixels(0, 0, 1, 1, 0x1234, gl::UNSIGNED_BYTE);
    }),
    ("bind_texture bad target", |g| g.bind_texture(gl::TEXTURE_2D + 5, 1)),
    ("pixel_store alignment 3", |g| g.pixel_store_i(gl::UNPACK_ALIGNMENT, 3)),
    ("first error sticks", |g| {
        g.enable(0x1234);
        g.viewport(0, 0, -1, -1);
        g.pop_matrix();
    }),
    ("begin, bad call, end, then a good call", |g| {
        g.begin(gl::TRIANGLES);
        g.shade_model(gl::FLAT);
        g.end();
        g.shade_model(gl::SMOOTH);
    }),
];

#[test]
fn invalid_calls_record_real_gl_errors() {
    assert!(CASES.len() >= 50, "only {} cases", CASES.len());
    let run_all = |g: &mut dyn Gl| -> Vec<Vec<GLenum>> {
        drain(g);
        CASES
            .iter()
            .map(|(_, f)| {
                f(g);
                drain(g)
            })
            .collect()
    };
    let (ours, theirs) = on_both(32, 32, &run_all);
    let bad: Vec<String> = CASES
        .iter()
        .zip(ours.iter().zip(&theirs))
        .filter(|(_, (a, b))| a != b)
        .map(|((name, _), (a, b))| format!("{name}: ffvk {a:04X?} vs real GL {b:04X?}"))
        .collect();
    println!("{} invalid-call cases", CASES.len());
    assert!(bad.is_empty(), "{} of {} cases differ:\n{}", bad.len(), CASES.len(), bad.join("\n"));
}
