//! glProvokingVertex (GL 3.2 / EXT_provoking_vertex): flat-shaded primitives of every
//! mode under both conventions, rendered by ffvk and real GL (llvmpipe) with the other
//! convention as the negative control, lit flat shading, lines clipped by the view volume
//! (piglit `line-flat-clip-color`), display lists, and the state/error sequence
//! (glGet, QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION, lists; Mesa's glPopAttrib restores
//! it in no group).

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 200;
const H: u32 = 120;

/// A colour per vertex index, all different.
fn color(g: &mut dyn Gl, i: usize) {
    const P: [[f32; 3]; 8] = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 1.0],
        [1.0, 0.0, 1.0],
        [1.0, 0.5, 0.2],
        [0.4, 0.3, 1.0],
    ];
    let [r, gg, b] = P[i % P.len()];
    g.color3f(r, gg, b);
}

/// One primitive draw of `mode` in the column starting at `x`, vertices coloured by index.
fn column(g: &mut dyn Gl, mode: GLenum, x: f32) {
    // (x, y) per vertex, in 24-pixel-wide columns.
    let pts: Vec<[f32; 2]> = match mode {
        gl::TRIANGLES => vec![[0., 5.], [22., 10.], [4., 50.], [2., 60.], [22., 62.], [10., 110.]],
        gl::TRIANGLE_STRIP | gl::QUAD_STRIP => {
            (0..6).map(|i| [if i % 2 == 0 { 2.0 } else { 22.0 }, 5.0 + 20.0 * i as f32]).collect()
        }
        gl::TRIANGLE_FAN | gl::POLYGON => vec![[12., 5.], [22., 30.], [20., 70.], [12., 110.], [2., 70.], [3., 30.]],
        gl::QUADS => vec![[2., 5.], [22., 8.], [20., 50.], [3., 48.], [2., 60.], [22., 62.], [21., 110.], [4., 105.]],
        _ => (0..6).map(|i| [if i % 2 == 0 { 3.0 } else { 21.0 }, 8.0 + 19.0 * i as f32]).collect(),
    };
    g.begin(mode);
    for (i, [px, py]) in pts.into_iter().enumerate() {
        color(g, i);
        g.vertex2f(x + px, py);
    }
    g.end();
}

const MODES: [GLenum; 8] = [
    gl::TRIANGLES,
    gl::TRIANGLE_STRIP,
    gl::TRIANGLE_FAN,
    gl::QUADS,
    gl::QUAD_STRIP,
    gl::POLYGON,
    gl::LINE_STRIP,
    gl::LINE_LOOP,
];

fn all_modes(convention: GLenum, listed: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        g.clear_color(0.1, 0.1, 0.1, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(g, W, H);
        g.shade_model(gl::FLAT);
        let draw = |g: &mut dyn Gl| {
            g.provoking_vertex(convention);
            for (i, &m) in MODES.iter().enumerate() {
                column(g, m, 1.0 + 24.0 * i as f32);
            }
        };
        if listed {
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            draw(g);
            g.end_list();
            g.provoking_vertex(gl::LAST_VERTEX_CONVENTION);
            // Called twice: the second call may take a list path compiled at the first.
            g.call_list(l);
            g.call_list(l);
        } else {
            draw(g);
        }
        g.shade_model(gl::SMOOTH);
    }
}

#[test]
fn first_vertex_convention_every_mode() {
    let scene = all_modes(gl::FIRST_VERTEX_CONVENTION, false);
    judge("provoking_first", W, H, Tolerance::DEFAULT, &scene, &all_modes(gl::LAST_VERTEX_CONVENTION, false));
}

#[test]
fn last_vertex_convention_every_mode() {
    let scene = all_modes(gl::LAST_VERTEX_CONVENTION, false);
    judge("provoking_last", W, H, Tolerance::DEFAULT, &scene, &all_modes(gl::FIRST_VERTEX_CONVENTION, false));
}

/// glProvokingVertex compiled into a list with the geometry it applies to.
#[test]
fn convention_in_display_list() {
    let scene = all_modes(gl::FIRST_VERTEX_CONVENTION, true);
    judge("provoking_list", W, H, Tolerance::DEFAULT, &scene, &all_modes(gl::LAST_VERTEX_CONVENTION, true));
}

/// Per-face polygon modes (front FILL, back LINE) take the CPU polygon path; its filled
/// triangles follow the convention too.
#[test]
fn first_vertex_convention_with_per_face_modes() {
    let scene = |c: GLenum| {
        move |g: &mut dyn Gl| {
            g.polygon_mode(gl::BACK, gl::LINE);
            all_modes(c, false)(g);
            g.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        }
    };
    let s = scene(gl::FIRST_VERTEX_CONVENTION);
    judge("provoking_per_face", W, H, Tolerance::DEFAULT, &s, &scene(gl::LAST_VERTEX_CONVENTION));
}

/// Flat triangles in polygon mode LINE with a hidden edge (glEdgeFlag) are outlined on
/// the CPU; each outline takes the provoking vertex's colour.
#[test]
fn outlined_triangles_with_edge_flags() {
    let scene = |c: GLenum| {
        move |g: &mut dyn Gl| {
            g.clear_color(0.0, 0.0, 0.0, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            ortho_window(g, W, H);
            g.shade_model(gl::FLAT);
            g.provoking_vertex(c);
            g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
            g.begin(gl::TRIANGLES);
            for t in 0..6 {
                let x = 5.0 + 32.0 * t as f32;
                for (i, [px, py]) in [[0.0f32, 10.0], [28.0, 20.0], [8.0, 100.0]].into_iter().enumerate() {
                    g.edge_flag(i != 1);
                    color(g, t + i);
                    g.vertex2f(x + px, py);
                }
            }
            g.end();
            g.polygon_mode(gl::FRONT_AND_BACK, gl::FILL);
        }
    };
    let s = scene(gl::FIRST_VERTEX_CONVENTION);
    judge("provoking_edge_flags", W, H, Tolerance::DEFAULT, &s, &scene(gl::LAST_VERTEX_CONVENTION));
}

/// Lit flat shading: the provoking vertex's normal lights the primitive.
fn lit(convention: GLenum) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        g.clear_color(0.0, 0.0, 0.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(g, W, H);
        g.shade_model(gl::FLAT);
        g.provoking_vertex(convention);
        g.enable(gl::LIGHTING);
        g.enable(gl::LIGHT0);
        g.light_fv(gl::LIGHT0, gl::POSITION, &[0.0, 0.0, 1.0, 0.0]);
        g.begin(gl::TRIANGLE_STRIP);
        for i in 0..10 {
            let a = i as f32 * 0.15;
            g.normal3f(a.sin(), 0.0, a.cos());
            g.vertex2f(10.0 + 18.0 * i as f32, if i % 2 == 0 { 10.0 } else { 100.0 });
        }
        g.end();
        g.begin(gl::LINES);
        for i in 0..10 {
            g.normal3f((i as f32 * 0.15).sin(), 0.0, (i as f32 * 0.15).cos());
            g.vertex2f(10.0 + 18.0 * i as f32, if i % 2 == 0 { 105.0 } else { 115.0 });
        }
        g.end();
    }
}

#[test]
fn lit_flat_first_vertex() {
    let scene = lit(gl::FIRST_VERTEX_CONVENTION);
    judge("provoking_lit", W, H, Tolerance::DEFAULT, &scene, &lit(gl::LAST_VERTEX_CONVENTION));
}

/// piglit `line-flat-clip-color`: flat lines partly outside the view volume keep their
/// provoking vertex's colour after clipping, under both conventions.
fn clipped_lines(convention: GLenum) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        g.clear_color(0.0, 0.0, 0.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        ortho_window(g, W, H);
        g.shade_model(gl::FLAT);
        g.provoking_vertex(convention);
        g.begin(gl::LINES);
        for i in 0..8 {
            let y = 8.0 + 14.0 * i as f32;
            let (a, b) = if i % 2 == 0 { (-50.0, 120.0) } else { (80.0, 260.0) };
            color(g, 2 * i);
            g.vertex2f(a, y);
            color(g, 2 * i + 1);
            g.vertex2f(b, y + 3.0);
        }
        g.end();
    }
}

#[test]
fn clipped_flat_lines_keep_the_provoking_colour() {
    for (name, c, other) in [
        ("provoking_clip_first", gl::FIRST_VERTEX_CONVENTION, gl::LAST_VERTEX_CONVENTION),
        ("provoking_clip_last", gl::LAST_VERTEX_CONVENTION, gl::FIRST_VERTEX_CONVENTION),
    ] {
        judge(name, W, H, Tolerance::DEFAULT, &clipped_lines(c), &clipped_lines(other));
    }
}

fn state_log(g: &mut dyn Gl) -> Vec<String> {
    let mut log = Vec::new();
    let mut snap = |g: &mut dyn Gl, what: &str| {
        let e = g.get_error();
        let v = g.get_integer_v(gl::PROVOKING_VERTEX);
        let q = g.get_integer_v(gl::QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION);
        log.push(format!("{what}: err {e:#x} provoking {v:?} quads follow {q:?} err {:#x}", g.get_error()));
    };
    snap(g, "initial");
    g.provoking_vertex(gl::FIRST_VERTEX_CONVENTION);
    snap(g, "first");
    g.provoking_vertex(gl::FLAT);
    snap(g, "bad mode");
    g.push_attrib(gl::LIGHTING_BIT);
    g.provoking_vertex(gl::LAST_VERTEX_CONVENTION);
    snap(g, "pushed, last");
    g.pop_attrib();
    snap(g, "popped");
    g.provoking_vertex(gl::FIRST_VERTEX_CONVENTION);
    g.push_attrib(gl::ALL_ATTRIB_BITS);
    g.provoking_vertex(gl::LAST_VERTEX_CONVENTION);
    g.pop_attrib();
    snap(g, "every group popped (Mesa keeps the value)");
    let l = g.gen_lists(1);
    g.new_list(l, gl::COMPILE);
    g.provoking_vertex(gl::FIRST_VERTEX_CONVENTION);
    g.end_list();
    snap(g, "compiled (no effect)");
    g.call_list(l);
    snap(g, "called");
    g.begin(gl::TRIANGLES);
    g.provoking_vertex(gl::LAST_VERTEX_CONVENTION);
    g.end();
    snap(g, "inside begin");
    log
}

#[test]
fn state_queries_and_errors_match_real_gl() {
    let theirs = state_log(&mut ref_gl(W, H));
    let (mut ctx, log) = validated_context(W, H);
    let ours = state_log(&mut ctx);
    teardown(ctx, &log);
    for (o, t) in ours.iter().zip(&theirs) {
        assert_eq!(o, t, "ffvk vs real GL");
    }
    assert_eq!(ours.len(), theirs.len());
}
