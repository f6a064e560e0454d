//! Evaluators and materials in one primitive, against real GL (llvmpipe): glMaterial
//! between the glEvalCoord calls of a glBegin/glEnd changes the material of the vertices
//! evaluated after it (GL 2.1 §2.14.2), immediate and compiled into a display list (where
//! the evaluations happen when the list executes, GL 2.1 §5.4, with the maps of that
//! moment); and glEvalMesh with COLOR_MATERIAL, whose evaluated colours are each vertex's
//! material colour while the current colour and the material stay as they were.

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 128;
const H: u32 = 96;

/// An orthographic window of [-1, 1]², a dark clear, one directional light.
fn setup(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.clear_color(0.05, 0.05, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(-1.0, 1.0, -1.0, 1.0, -4.0, 4.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[-0.4, 0.5, 0.8, 0.0]);
    g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[1.0, 1.0, 1.0, 1.0]);
    g.light_fv(gl::LIGHT0, gl::SPECULAR, &[1.0, 1.0, 1.0, 1.0]);
    g.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &[0.2, 0.2, 0.2, 1.0]);
    g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &[0.8, 0.8, 0.8, 1.0]);
}

/// A bilinear patch over [-0.9, 0.9]² bent in z by `bend` (MAP2_VERTEX_3) with
/// AUTO_NORMAL, and a colour map (MAP2_COLOR_4) at the corners.
fn maps(g: &mut dyn Gl, bend: f32) {
    let p = [-0.9, -0.9, 0.0, 0.9, -0.9, bend, -0.9, 0.9, bend, 0.9, 0.9, 0.0];
    g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &p);
    let c = [1.0, 0.2, 0.2, 1.0, 0.2, 1.0, 0.2, 1.0, 0.2, 0.2, 1.0, 1.0, 1.0, 1.0, 0.2, 1.0];
    g.map2_f(gl::MAP2_COLOR_4, 0.0, 1.0, 4, 2, 0.0, 1.0, 8, 2, &c);
    g.enable(gl::MAP2_VERTEX_3);
    g.enable(gl::AUTO_NORMAL);
}

/// Quad strips of evaluated vertices, one glBegin/glEnd per row; with `materials` the
/// diffuse and emission materials change every two columns between the glEvalCoord2
/// calls. Each row's first change comes before its glBegin: Mesa (llvmpipe) loses a
/// glMaterial compiled between a list's glBegin and its first glEvalCoord (its vertex
/// store falls back to compiling calls at the evaluation and drops the pending material;
/// measured: each row's first two columns keep the previous material), which GL does not.
fn strips(g: &mut dyn Gl, materials: bool) {
    let diffuse = [[1.0, 0.3, 0.1, 1.0], [0.2, 0.9, 0.3, 1.0], [0.3, 0.4, 1.0, 1.0]];
    let change = |g: &mut dyn Gl, m: [f32; 4]| {
        g.material_fv(gl::FRONT, gl::DIFFUSE, &m);
        g.material_fv(gl::FRONT, gl::EMISSION, &[m[0] * 0.3, m[1] * 0.3, m[2] * 0.3, 1.0]);
    };
    for j in 0..6 {
        if materials {
            change(g, diffuse[j % 3]);
        }
        g.begin(gl::QUAD_STRIP);
        for i in 0..=6 {
            if materials && i % 2 == 0 && i > 0 {
                change(g, diffuse[(i / 2 + j) % 3]);
            }
            g.eval_coord2_f(i as f32 / 6.0, j as f32 / 6.0);
            g.eval_coord2_f(i as f32 / 6.0, (j + 1) as f32 / 6.0);
        }
        g.end();
    }
}

/// The strips drawn immediately (`listed`: compiled into a list first, executed after the
/// patch's bend and the colour map's enable changed, so that its evaluations must happen
/// at execution); `color_material`: COLOR_MATERIAL(FRONT, AMBIENT) with the colour map on,
/// so each evaluated colour is its vertex's ambient material while glMaterial sets the
/// diffuse and emission ones.
fn scene(materials: bool, listed: bool, color_material: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        if color_material {
            g.color_material(gl::FRONT, gl::AMBIENT);
            g.enable(gl::COLOR_MATERIAL);
        }
        maps(g, if listed { -0.8 } else { 0.6 });
        if !listed {
            if color_material {
                g.enable(gl::MAP2_COLOR_4);
            }
            return strips(g, materials);
        }
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        strips(g, materials);
        g.end_list();
        maps(g, 0.6);
        if color_material {
            g.enable(gl::MAP2_COLOR_4);
        }
        g.call_list(l);
        // After the list: the material is the last glMaterial's (drawn with a plain quad).
        // The ambient one is set by a glColor first: GL keeps the current colour through
        // the evaluations, llvmpipe loses it (see `mesh`).
        g.color4f(0.5, 0.5, 0.5, 1.0);
        g.disable(gl::MAP2_COLOR_4);
        g.disable(gl::COLOR_MATERIAL);
        g.normal3f(0.0, 0.0, 1.0);
        g.begin(gl::QUADS);
        for (x, y) in [(0.7, 0.7), (0.95, 0.7), (0.95, 0.95), (0.7, 0.95)] {
            g.vertex3f(x, y, 1.0);
        }
        g.end();
    }
}

#[test]
fn material_changes_between_evaluations_in_one_primitive() {
    judge("eval_material_immediate", W, H, Tolerance::DEFAULT, &scene(true, false, false), &scene(false, false, false));
}

#[test]
fn material_changes_between_evaluations_with_color_material() {
    judge("eval_material_colormat", W, H, Tolerance::DEFAULT, &scene(true, false, true), &scene(false, false, true));
}

#[test]
fn listed_evaluations_with_material_changes_are_evaluated_at_execution() {
    judge("eval_material_listed", W, H, Tolerance::DEFAULT, &scene(true, true, false), &scene(false, true, false));
    judge("eval_material_listed_cm", W, H, Tolerance::DEFAULT, &scene(true, true, true), &scene(false, true, true));
}

/// A glEvalMesh2 FILL of the lit patch with the colour map: with COLOR_MATERIAL (`mode`)
/// the evaluated colours are the material's `mode` colours vertex by vertex. Compiled into
/// a list too (`listed`: the mesh runs at execution). The quad after it takes a glColor of
/// its own: llvmpipe draws a vertex after an evaluated primitive without the current
/// colour (measured: the quad lit as if COLOR_MATERIAL were off), where GL keeps it
/// (`eval_mesh_keeps_the_current_colour_and_material` checks ffvk's values).
fn mesh(mode: Option<u32>, listed: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        g.material_fv(gl::FRONT, gl::SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
        g.material_f(gl::FRONT, gl::SHININESS, 20.0);
        maps(g, 0.6);
        g.enable(gl::MAP2_COLOR_4);
        g.color4f(0.9, 0.6, 0.2, 1.0);
        if let Some(m) = mode {
            g.color_material(gl::FRONT, m);
            g.enable(gl::COLOR_MATERIAL);
        }
        g.map_grid2_f(10, 0.0, 1.0, 10, 0.0, 1.0);
        let l = g.gen_lists(1);
        if listed {
            g.new_list(l, gl::COMPILE);
        }
        g.eval_mesh2(gl::FILL, 0, 10, 0, 10);
        if listed {
            g.end_list();
            g.call_list(l);
        }
        g.normal3f(0.0, 0.0, 1.0);
        g.color4f(0.3, 0.6, 0.9, 1.0);
        g.begin(gl::QUADS);
        for (x, y) in [(0.7, 0.7), (0.95, 0.7), (0.95, 0.95), (0.7, 0.95)] {
            g.vertex3f(x, y, 1.0);
        }
        g.end();
    }
}

/// GL 2.1 §5.1: evaluated colours are not stored as current values, so with
/// COLOR_MATERIAL neither the current colour nor the material it tracks changes.
#[test]
fn eval_mesh_keeps_the_current_colour_and_material() {
    let (mut ctx, log) = validated_context(W, H);
    let g: &mut dyn Gl = &mut ctx;
    maps(g, 0.6);
    g.enable(gl::MAP2_COLOR_4);
    g.color4f(0.9, 0.6, 0.2, 1.0);
    g.color_material(gl::FRONT, gl::AMBIENT_AND_DIFFUSE);
    g.enable(gl::COLOR_MATERIAL);
    g.map_grid2_f(4, 0.0, 1.0, 4, 0.0, 1.0);
    g.eval_mesh2(gl::FILL, 0, 4, 0, 4);
    assert_eq!(g.get_error(), gl::NO_ERROR);
    assert_eq!(g.get_float_v(gl::CURRENT_COLOR), vec![0.9, 0.6, 0.2, 1.0]);
    assert_eq!(g.get_material_fv(gl::FRONT, gl::DIFFUSE), vec![0.9, 0.6, 0.2, 1.0]);
    assert_eq!(g.get_material_fv(gl::FRONT, gl::AMBIENT), vec![0.9, 0.6, 0.2, 1.0]);
    teardown(ctx, &log);
}

#[test]
fn eval_mesh_with_color_material() {
    let control = mesh(None, false);
    judge("eval_mesh_cm_ad", W, H, Tolerance::DEFAULT, &mesh(Some(gl::AMBIENT_AND_DIFFUSE), false), &control);
    judge("eval_mesh_cm_spec", W, H, Tolerance::DEFAULT, &mesh(Some(gl::SPECULAR), false), &control);
    judge("eval_mesh_cm_listed", W, H, Tolerance::DEFAULT, &mesh(Some(gl::EMISSION), true), &control);
}
