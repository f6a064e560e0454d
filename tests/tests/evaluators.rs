//! Evaluators (GL 2.1 §5.1) against real GL (llvmpipe): a Bézier curve drawn as a LINE
//! mesh with a colour map, a lit, textured Bézier patch with AUTO_NORMAL and
//! MAP2_TEXTURE_COORD_2 as a FILL mesh, a rational (VERTEX_4) patch with a colour map,
//! glEvalPoint/glEvalCoord between glBegin and glEnd (also compiled into a list), which
//! map wins when several are enabled, evaluators compiled into display lists and restored
//! by glPopAttrib(EVAL_BIT), each with a negative control; and the maps' state, glGetMap,
//! the grid values and every error as llvmpipe's.

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 128;
const H: u32 = 96;

/// An orthographic window of [-1, 1]² and a dark clear.
fn setup(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.clear_color(0.05, 0.05, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(-1.0, 1.0, -1.0, 1.0, -4.0, 4.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// A cubic curve's control points (x, y, z), spaced by `stride` floats (padding = 9).
fn curve_points(stride: usize, lift: f32) -> Vec<f32> {
    let p = [[-0.9, -0.7, 0.0], [-0.4, 0.9 + lift, 0.0], [0.4, -0.9, 0.0], [0.9, 0.7, 0.0]];
    let mut out = Vec::new();
    for q in p {
        out.extend_from_slice(&q);
        out.resize(out.len() + stride - 3, 9.0);
    }
    out
}

/// A cubic curve with a colour map from red to cyan, as thick line strips and points.
fn curve(lift: f32, two_colours: [[f32; 4]; 2]) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        g.line_width(3.0);
        g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 5, 4, &curve_points(5, lift));
        let [a, b] = two_colours;
        let cols: Vec<f32> = a.iter().chain(b.iter()).copied().collect();
        g.map1_d(gl::MAP1_COLOR_4, 0.0, 1.0, 4, 2, &cols.iter().map(|&c| f64::from(c)).collect::<Vec<_>>());
        g.enable(gl::MAP1_VERTEX_3);
        g.enable(gl::MAP1_COLOR_4);
        g.map_grid1_f(24, 0.0, 1.0);
        g.eval_mesh1(gl::LINE, 0, 24);
        // The same curve shifted down, as points, over a sub-range of the grid.
        g.translate_f(0.0, -0.15, 0.0);
        g.point_size(4.0);
        g.eval_mesh1(gl::POINT, 3, 20);
    }
}

#[test]
fn bezier_curve_line_mesh_with_a_colour_map() {
    let red_cyan = [[1.0, 0.1, 0.1, 1.0], [0.1, 0.9, 0.9, 1.0]];
    let yellow = [[1.0, 1.0, 0.1, 1.0], [1.0, 1.0, 0.1, 1.0]];
    judge("eval_curve", W, H, Tolerance::DEFAULT, &curve(0.0, red_cyan), &curve(0.0, yellow));
}

#[test]
fn curve_shape_follows_its_control_points() {
    let c = [[1.0, 0.6, 0.1, 1.0], [0.3, 1.0, 0.3, 1.0]];
    judge("eval_curve_shape", W, H, Tolerance::DEFAULT, &curve(0.0, c), &curve(0.6, c));
}

/// A bumpy 4×4 bicubic patch over [-0.8, 0.8]², tilted so the light shows its shape.
fn patch_points() -> Vec<f32> {
    let mut p = Vec::new();
    for i in 0..4 {
        for j in 0..4 {
            let (x, y) = (-0.8 + 0.533 * i as f32, -0.8 + 0.533 * j as f32);
            let z = if (i == 1 || i == 2) && (j == 1 || j == 2) { 0.9 } else { -0.3 * ((i + j) % 2) as f32 };
            p.extend_from_slice(&[x, y, z]);
        }
    }
    p
}

/// A 2×2 checker texture, NEAREST, MODULATE.
fn checker(g: &mut dyn Gl) {
    let px: Vec<u8> = [[255, 255, 255, 255], [90, 140, 255, 255], [90, 140, 255, 255], [255, 255, 255, 255]]
        .into_iter()
        .flatten()
        .collect();
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    g.enable(gl::TEXTURE_2D);
}

/// One directional light from the upper left, a warm diffuse material.
fn light(g: &mut dyn Gl) {
    g.enable(gl::LIGHTING);
    g.enable(gl::LIGHT0);
    g.light_fv(gl::LIGHT0, gl::POSITION, &[-0.6, 0.5, 0.8, 0.0]);
    g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[1.0, 0.9, 0.8, 1.0]);
    g.material_fv(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, &[0.9, 0.7, 0.4, 1.0]);
    g.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &[0.15, 0.15, 0.15, 1.0]);
}

/// The lit, textured patch: MAP2_VERTEX_3 (ustride 3, vstride 12 through the u-major
/// array read as v-major: the strides pick the layout), MAP2_TEXTURE_COORD_2 (2×2, the
/// checker repeated twice), AUTO_NORMAL when `auto`.
fn patch(auto: bool, grid: i32) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        g.enable(gl::DEPTH_TEST);
        g.rotate_f(-35.0, 1.0, 0.3, 0.0);
        light(g);
        checker(g);
        g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 12, 4, 0.0, 1.0, 3, 4, &patch_points());
        let tex = [0.0, 0.0, 0.0, 2.0, 2.0, 0.0, 2.0, 2.0];
        g.map2_f(gl::MAP2_TEXTURE_COORD_2, 0.0, 1.0, 4, 2, 0.0, 1.0, 2, 2, &tex);
        g.enable(gl::MAP2_VERTEX_3);
        g.enable(gl::MAP2_TEXTURE_COORD_2);
        if auto {
            g.enable(gl::AUTO_NORMAL);
        }
        g.normal3f(0.0, 0.0, 1.0);
        g.map_grid2_f(grid, 0.0, 1.0, grid, 0.0, 1.0);
        g.eval_mesh2(gl::FILL, 0, grid, 0, grid);
    }
}

#[test]
fn lit_textured_patch_with_auto_normal() {
    judge("eval_patch", W, H, Tolerance::DEFAULT, &patch(true, 14), &patch(false, 14));
}

/// A rational patch (MAP2_VERTEX_4, weights above 1 at the middle) with a colour map, as
/// a FILL mesh and its LINE mesh on top.
fn rational(weight: f32) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        let mut p = Vec::new();
        for i in 0..3 {
            for j in 0..3 {
                let w = if i == 1 && j == 1 { weight } else { 1.0 };
                let (x, y) = (-0.9 + 0.9 * i as f32, -0.9 + 0.9 * j as f32);
                p.extend_from_slice(&[x * w, y * w * 0.8, 0.0, w]);
            }
        }
        g.map2_d(
            gl::MAP2_VERTEX_4,
            0.0,
            2.0,
            12,
            3,
            -1.0,
            1.0,
            4,
            3,
            &p.iter().map(|&v| f64::from(v)).collect::<Vec<_>>(),
        );
        let c = [1.0, 0.2, 0.2, 1.0, 0.2, 1.0, 0.2, 1.0, 0.2, 0.2, 1.0, 1.0, 1.0, 1.0, 0.2, 1.0];
        g.map2_f(gl::MAP2_COLOR_4, 0.0, 2.0, 8, 2, -1.0, 1.0, 4, 2, &c);
        g.enable(gl::MAP2_VERTEX_4);
        g.enable(gl::MAP2_COLOR_4);
        g.map_grid2_f(10, 0.0, 2.0, 10, -1.0, 1.0);
        g.eval_mesh2(gl::FILL, 0, 10, 0, 10);
        g.disable(gl::MAP2_COLOR_4);
        g.color3f(0.0, 0.0, 0.0);
        g.eval_mesh2(gl::LINE, 2, 8, 2, 8);
    }
}

#[test]
fn rational_patch_with_a_colour_map() {
    judge("eval_rational", W, H, Tolerance::DEFAULT, &rational(3.0), &rational(1.0));
}

/// glEvalPoint2 / glEvalCoord2 inside glBegin(QUAD_STRIP) mixed with glColor and glVertex,
/// then a glColor-less primitive that must use the colour set before the evaluations
/// (they do not change the current colour).
fn in_begin(use_eval: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        // Colour only: llvmpipe's current alpha after several evaluations in one primitive
        // is not the one glColor3f set (see `current_values_survive_evaluation`).
        g.color_mask(true, true, true, false);
        let p = [-0.9, -0.9, 0.0, 0.9, -0.9, 0.0, -0.9, 0.1, 0.0, 0.9, 0.1, 0.0];
        g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &p);
        g.map2_f(
            gl::MAP2_COLOR_4,
            0.0,
            1.0,
            4,
            2,
            0.0,
            1.0,
            8,
            2,
            &[1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0],
        );
        g.enable(gl::MAP2_VERTEX_3);
        g.enable(gl::MAP2_COLOR_4);
        g.map_grid2_f(4, 0.0, 1.0, 1, 0.0, 1.0);
        g.color3f(1.0, 0.8, 0.0);
        g.begin(gl::QUAD_STRIP);
        for i in 0..=4 {
            if use_eval {
                g.eval_point2(i, 0);
                g.eval_coord2_f(i as f32 / 4.0, 1.0);
            } else {
                let x = -0.9 + 0.45 * i as f32;
                g.vertex3f(x, -0.9, 0.0);
                g.vertex3f(x, 0.1, 0.0);
            }
        }
        g.end();
        // No colour call: the current colour (yellow) applies.
        g.begin(gl::TRIANGLES);
        g.vertex2f(-0.5, 0.3);
        g.vertex2f(0.5, 0.3);
        g.vertex2f(0.0, 0.95);
        g.end();
        // Outside glBegin/glEnd an evaluation issues nothing (the vertex is dropped).
        g.eval_coord2_f(0.5, 0.5);
    }
}

#[test]
fn eval_point_and_coord_inside_begin_end() {
    judge("eval_in_begin", W, H, Tolerance::DEFAULT, &in_begin(true), &in_begin(false));
}

/// The curve and patch compiled into lists (COMPILE; the maps copied at compile time and
/// changed before the call), and PushAttrib(EVAL_BIT) around changed grids and enables.
fn listed(compile: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        let l = g.gen_lists(2);
        let mut pts = curve_points(3, 0.0);
        if compile {
            g.new_list(l, gl::COMPILE);
        }
        g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &pts);
        g.enable(gl::MAP1_VERTEX_3);
        g.map_grid1_f(16, 0.0, 1.0);
        g.color3f(0.2, 1.0, 0.4);
        g.eval_mesh1(gl::LINE, 0, 16);
        if compile {
            g.end_list();
            // Changing the client array after compilation does not change the list.
            pts.iter_mut().for_each(|v| *v *= 0.3);
            g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &pts);
            g.disable(gl::MAP1_VERTEX_3);
            g.call_list(l);
        }
        g.push_attrib(gl::EVAL_BIT);
        g.map_grid1_f(2, 0.0, 1.0);
        g.disable(gl::MAP1_VERTEX_3);
        g.pop_attrib();
        // Restored: 16 segments, the map enabled.
        g.color3f(1.0, 0.3, 0.3);
        g.translate_f(0.0, 0.2, 0.0);
        g.eval_mesh1(gl::LINE, 0, 16);
        // A list called between glBegin and glEnd supplies evaluated vertices.
        if compile {
            g.new_list(l + 1, gl::COMPILE);
        }
        for i in 0..=8 {
            g.eval_point1(i * 2);
        }
        if compile {
            g.end_list();
        }
        g.translate_f(0.0, -0.5, 0.0);
        g.color3f(0.5, 0.5, 1.0);
        g.begin(gl::LINE_STRIP);
        if compile {
            g.call_list(l + 1);
        } else {
            for i in 0..=8 {
                g.eval_point1(i * 2);
            }
        }
        g.end();
    }
}

#[test]
fn evaluators_in_lists_and_the_attrib_stack() {
    // The immediate scene is the reference's own unlisted form; the control keeps the
    // grid at 2 segments (a PopAttrib that did nothing).
    let control = |g: &mut dyn Gl| {
        listed(false)(g);
        g.map_grid1_f(2, 0.0, 1.0);
        g.color3f(1.0, 1.0, 1.0);
        g.line_width(5.0);
        g.eval_mesh1(gl::LINE, 0, 2);
    };
    let (ours, theirs) = judge("eval_lists", W, H, Tolerance::DEFAULT, &listed(true), &control);
    // And the listed form draws what the immediate form draws.
    let immediate = render_ref(W, H, &listed(false));
    let (c, _) = compare(&theirs, &immediate, &Tolerance::DEFAULT);
    assert!(within(&c, &Tolerance::DEFAULT), "llvmpipe's listed and immediate forms differ: {c:?}");
    let _ = ours;
}

/// glBegin / glEvalCoord2 / glEnd compiled into a list with a colour map (and AUTO_NORMAL
/// under lighting), then called after the current colour and normal changed: the
/// evaluated colours and normals are the list's, the current ones do not replace them.
fn listed_in_begin(colour_map: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        let p = [-0.9, -0.9, 0.0, 0.9, -0.9, 0.3, -0.9, 0.9, 0.3, 0.9, 0.9, 0.0];
        g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &p);
        let c = [1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0, 0.0, 1.0];
        g.map2_f(gl::MAP2_COLOR_4, 0.0, 1.0, 4, 2, 0.0, 1.0, 8, 2, &c);
        g.enable(gl::MAP2_VERTEX_3);
        if colour_map {
            g.enable(gl::MAP2_COLOR_4);
        }
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        for j in 0..4 {
            g.begin(gl::QUAD_STRIP);
            for i in 0..=4 {
                g.eval_coord2_f(i as f32 / 4.0, j as f32 / 4.0);
                g.eval_coord2_f(i as f32 / 4.0, (j + 1) as f32 / 4.0);
            }
            g.end();
        }
        g.end_list();
        g.color3f(0.3, 0.3, 0.3);
        g.call_list(l);
    }
}

#[test]
fn eval_coord_compiled_between_begin_and_end() {
    judge("eval_listed_in_begin", W, H, Tolerance::DEFAULT, &listed_in_begin(true), &listed_in_begin(false));
}

/// glEvalCoord1 and glEvalPoint1 between glBegin and glEnd of a list, among glVertex and
/// glColor calls, are evaluated when the list executes (GL 2.1 §5.4: the commands are
/// compiled, not their results): called once, then (`change`) after the vertex map, the
/// grid and the colour map's enable changed, again. Where the colour map is off, the
/// evaluated vertices take the list's glColor after it and the current colour before.
/// The control keeps the maps of compile time (what evaluating at compile time draws).
fn listed_evaluations(change: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        g.line_width(3.0);
        g.point_size(5.0);
        g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &curve_points(3, 0.0));
        let cols = [1.0, 0.1, 0.1, 1.0, 0.1, 0.9, 0.9, 1.0];
        g.map1_f(gl::MAP1_COLOR_4, 0.0, 1.0, 4, 2, &cols);
        g.enable(gl::MAP1_VERTEX_3);
        g.enable(gl::MAP1_COLOR_4);
        g.map_grid1_f(16, 0.0, 1.0);
        let l = g.gen_lists(1);
        g.new_list(l, gl::COMPILE);
        for mode in [gl::LINE_STRIP, gl::POINTS] {
            g.begin(mode);
            g.vertex2f(-0.95, 0.95);
            for i in 0..=8 {
                g.eval_coord1_f(i as f32 / 16.0);
            }
            g.color3f(1.0, 1.0, 0.0);
            for i in 8..=16 {
                g.eval_point1(i);
            }
            g.vertex2f(0.95, 0.95);
            g.end();
        }
        g.end_list();
        g.color3f(0.2, 1.0, 0.2);
        g.call_list(l);
        g.translate_f(0.0, -0.2, 0.0);
        if change {
            g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &curve_points(3, -1.2));
            g.map_grid1_f(16, 0.2, 1.0);
            g.disable(gl::MAP1_COLOR_4);
        }
        g.color3f(0.9, 0.3, 1.0);
        g.call_list(l);
    }
}

#[test]
fn listed_evaluations_use_the_maps_of_execution() {
    judge("eval_listed_at_execution", W, H, Tolerance::DEFAULT, &listed_evaluations(true), &listed_evaluations(false));
}

/// Which map wins: VERTEX_4 over VERTEX_3, TEXTURE_COORD_3 over _1, AUTO_NORMAL over
/// MAP2_NORMAL (and MAP2_NORMAL over the current normal), MAP2_INDEX without effect;
/// `lower` enables only the losing maps (the control).
fn precedence(lower: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        g.enable(gl::DEPTH_TEST);
        light(g);
        checker(g);
        // A tilted square (VERTEX_3) and a bulging, smaller one (VERTEX_4, w = 1).
        let v3 = [-0.9, -0.9, 0.0, 0.9, -0.9, 0.4, -0.9, 0.9, 0.4, 0.9, 0.9, 0.8];
        let mut v4 = Vec::new();
        for i in 0..3 {
            for j in 0..3 {
                let z = if i == 1 && j == 1 { 1.5 } else { 0.0 };
                v4.extend_from_slice(&[-0.6 + 0.6 * j as f32, -0.6 + 0.6 * i as f32, z, 1.0]);
            }
        }
        g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &v3);
        g.map2_f(gl::MAP2_VERTEX_4, 0.0, 1.0, 4, 3, 0.0, 1.0, 12, 3, &v4);
        g.map2_f(gl::MAP2_TEXTURE_COORD_1, 0.0, 1.0, 1, 2, 0.0, 1.0, 2, 2, &[0.0, 0.5, 0.5, 1.0]);
        let t3 = [0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 3.0, 0.0, 3.0, 3.0, 0.0];
        g.map2_f(gl::MAP2_TEXTURE_COORD_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &t3);
        g.map2_f(
            gl::MAP2_NORMAL,
            0.0,
            1.0,
            3,
            2,
            0.0,
            1.0,
            6,
            2,
            &[0.0, 0.0, 1.0, 1.0, 0.0, 0.3, 0.0, 1.0, 0.3, -1.0, 0.0, 0.3],
        );
        g.map2_f(gl::MAP2_INDEX, 0.0, 1.0, 1, 2, 0.0, 1.0, 2, 2, &[3.0, 4.0, 5.0, 6.0]);
        for cap in [gl::MAP2_VERTEX_3, gl::MAP2_TEXTURE_COORD_1, gl::MAP2_NORMAL, gl::MAP2_INDEX] {
            g.enable(cap);
        }
        if !lower {
            for cap in [gl::MAP2_VERTEX_4, gl::MAP2_TEXTURE_COORD_3] {
                g.enable(cap);
            }
        }
        g.map_grid2_f(10, 0.0, 1.0, 10, 0.0, 1.0);
        g.eval_mesh2(gl::FILL, 0, 10, 0, 5);
        // The upper half with AUTO_NORMAL (over MAP2_NORMAL).
        g.enable(gl::AUTO_NORMAL);
        g.eval_mesh2(gl::FILL, 0, 10, 5, 10);
    }
}

#[test]
fn the_highest_vertex_and_texture_maps_win() {
    judge("eval_precedence", W, H, Tolerance::DEFAULT, &precedence(false), &precedence(true));
}

#[test]
fn the_lower_maps_alone() {
    // The control of the test above, itself against llvmpipe: VERTEX_3, TEXTURE_COORD_1,
    // the MAP2_NORMAL normals below and AUTO_NORMAL above; control: MAP2_NORMAL off.
    let off = |g: &mut dyn Gl| {
        precedence(true)(g);
        g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
        g.disable(gl::MAP2_NORMAL);
        g.disable(gl::AUTO_NORMAL);
        g.normal3f(0.0, -0.4, 1.0);
        g.eval_mesh2(gl::FILL, 0, 10, 0, 10);
    };
    judge("eval_lower_maps", W, H, Tolerance::DEFAULT, &precedence(true), &off);
}

type Step<'a> = &'a dyn Fn(&mut dyn Gl);

/// After a step: glGetError, the map enables and AUTO_NORMAL, the grid values (floats and
/// integers), glGetMap of a few maps (floats and integers), the current attributes.
type Seen = (u32, Vec<bool>, Vec<f32>, Vec<i32>, Vec<Vec<f32>>, Vec<Vec<i32>>, Vec<f32>);

fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<Seen> {
    let caps = [
        gl::MAP1_VERTEX_3,
        gl::MAP1_VERTEX_4,
        gl::MAP1_COLOR_4,
        gl::MAP1_TEXTURE_COORD_1,
        gl::MAP2_VERTEX_3,
        gl::MAP2_NORMAL,
        gl::MAP2_INDEX,
        gl::MAP2_TEXTURE_COORD_4,
        gl::AUTO_NORMAL,
    ];
    let pnames = [
        gl::MAP1_GRID_DOMAIN,
        gl::MAP1_GRID_SEGMENTS,
        gl::MAP2_GRID_DOMAIN,
        gl::MAP2_GRID_SEGMENTS,
        gl::MAX_EVAL_ORDER,
    ];
    let maps = [
        gl::MAP1_VERTEX_3,
        gl::MAP1_INDEX,
        gl::MAP1_COLOR_4,
        gl::MAP1_TEXTURE_COORD_2,
        gl::MAP2_VERTEX_4,
        gl::MAP2_NORMAL,
        gl::MAP2_TEXTURE_COORD_3,
    ];
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let e = g.get_error();
        let on = caps.iter().map(|&c| g.is_enabled(c)).collect();
        let f = pnames.iter().flat_map(|&p| g.get_float_v(p)).collect();
        let i = pnames.iter().flat_map(|&p| g.get_integer_v(p)).collect();
        let mut mf = Vec::new();
        let mut mi = Vec::new();
        for &m in &maps {
            for q in [gl::COEFF, gl::ORDER, gl::DOMAIN] {
                mf.push(g.get_map_fv(m, q));
                mi.push(g.get_map_iv(m, q));
            }
        }
        let cur = if CURRENT_UNCOMPARED.with(|c| c.get()) {
            Vec::new()
        } else {
            [gl::CURRENT_COLOR, gl::CURRENT_NORMAL, gl::CURRENT_TEXTURE_COORDS]
                .iter()
                .flat_map(|&p| g.get_float_v(p))
                .collect()
        };
        // Queries of errors leave no error behind on either side.
        let _ = g.get_error();
        out.push((e, on, f, i, mf, mi, cur));
    }
    out
}

thread_local! {
    /// Set by a step: the current values are no longer read (see the state test).
    static CURRENT_UNCOMPARED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

const P3: [f32; 12] = [0.0, 0.0, 0.0, 1.0, 2.0, 0.5, 2.0, -1.0, 0.25, 3.0, 0.5, 1.0];

#[test]
fn evaluator_state_and_errors_equal_llvmpipe() {
    let c4: Vec<f32> = (0..16).map(|i| i as f32 * 0.1 - 0.35).collect();
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &P3),
        &|g| g.map1_f(gl::MAP1_VERTEX_3, -1.5, 2.5, 6, 2, &P3),
        &|g| g.map1_f(gl::MAP1_COLOR_4, 0.0, 1.0, 4, 4, &c4),
        &|g| g.map1_d(gl::MAP1_INDEX, 2.0, 4.0, 1, 3, &[1.4, 2.5, -3.5]),
        &|g| g.map1_f(gl::MAP1_TEXTURE_COORD_2, 0.0, 1.0, 3, 3, &[0.5, 1.5, 9.0, 2.5, -0.5, 9.0, 1.0, 1.0]),
        &|g| g.map2_f(gl::MAP2_NORMAL, 0.0, 1.0, 3, 2, -2.0, 2.0, 6, 2, &P3),
        &|g| {
            g.map2_d(
                gl::MAP2_VERTEX_4,
                0.0,
                1.0,
                4,
                2,
                0.0,
                1.0,
                8,
                2,
                &c4.iter().map(|&v| f64::from(v)).collect::<Vec<_>>(),
            )
        },
        &|g| g.map2_f(gl::MAP2_TEXTURE_COORD_3, 0.0, 1.0, 9, 2, 0.0, 1.0, 3, 3, &[1.5; 18]),
        // Errors: domain, order (0, 31, the v order), target, strides, ACTIVE_TEXTURE.
        &|g| g.map1_f(gl::MAP1_VERTEX_3, 1.0, 1.0, 3, 4, &P3),
        &|g| g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 0, &P3),
        &|g| g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 31, &[0.0; 96]),
        &|g| g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 2, 4, &P3),
        &|g| g.map1_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 4, &P3),
        &|g| g.map1_f(gl::TEXTURE_2D, 0.0, 1.0, 3, 4, &P3),
        &|g| g.map1_f(gl::TEXTURE_2D, 0.0, 1.0, 3, 0, &P3),
        &|g| g.map1_f(gl::TEXTURE_2D, 0.0, 1.0, 0, 4, &P3),
        &|g| g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.5, 0.5, 6, 2, &P3),
        &|g| g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 31, &[0.0; 200]),
        &|g| g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 2, 2, &P3),
        &|g| g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 1, 2, 0.0, 1.0, 6, 2, &P3),
        &|g| g.map2_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &P3),
        &|g| g.map2_f(gl::MAP2_VERTEX_3, 1.0, 1.0, 1, 0, 0.0, 1.0, 6, 2, &P3),
        &|g| {
            g.active_texture(gl::TEXTURE1);
            g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &P3);
            g.active_texture(gl::TEXTURE0);
        },
        &|g| {
            g.active_texture(gl::TEXTURE1);
            g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 2, 4, &P3);
            g.active_texture(gl::TEXTURE0);
        },
        &|g| g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &[]),
        // Grids.
        &|g| g.map_grid1_f(7, 0.25, -3.5),
        &|g| g.map_grid1_f(0, 0.0, 1.0),
        &|g| g.map_grid2_f(3, 1.5, 2.5, 5, -0.25, 0.75),
        &|g| g.map_grid2_f(3, 0.0, 1.0, 0, 0.0, 1.0),
        &|g| g.map_grid2_f(-1, 0.0, 1.0, 2, 0.0, 1.0),
        // GetMap errors.
        &|g| {
            let _ = g.get_map_fv(gl::TEXTURE_2D, gl::ORDER);
        },
        &|g| {
            let _ = g.get_map_iv(gl::MAP1_VERTEX_3, gl::TEXTURE_2D);
        },
        // Enables, AUTO_NORMAL and the attribute stack.
        &|g| {
            g.enable(gl::MAP1_VERTEX_3);
            g.enable(gl::MAP2_NORMAL);
            g.enable(gl::AUTO_NORMAL);
        },
        &|g| g.push_attrib(gl::EVAL_BIT),
        &|g| {
            g.disable(gl::MAP1_VERTEX_3);
            g.enable(gl::MAP2_INDEX);
            g.disable(gl::AUTO_NORMAL);
            g.map_grid1_f(2, 0.0, 9.0);
            g.map_grid2_f(9, 0.0, 1.0, 8, 0.0, 1.0);
            g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, &P3);
        },
        &|g| g.pop_attrib(),
        &|g| g.push_attrib(gl::ENABLE_BIT),
        &|g| {
            g.disable(gl::MAP2_NORMAL);
            g.map_grid1_f(4, 0.0, 4.0);
        },
        &|g| g.pop_attrib(),
        // Evaluation between glBegin and glEnd keeps the current values.
        &|g| {
            g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &P3);
            g.enable(gl::MAP1_COLOR_4);
            g.color4f(0.1, 0.2, 0.3, 0.4);
            g.normal3f(0.0, 1.0, 0.0);
            g.tex_coord2f(0.7, 0.8);
            // One evaluation per primitive: see `current_values_survive_evaluation`.
            g.begin(gl::POINTS);
            g.eval_coord1_f(0.3);
            g.end();
            g.begin(gl::POINTS);
            g.eval_point1(1);
            g.end();
        },
        &|g| {
            g.enable(gl::MAP2_VERTEX_3);
            g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &P3);
            g.begin(gl::POINTS);
            g.eval_coord2_f(0.3, 0.6);
            g.end();
            g.begin(gl::POINTS);
            g.eval_point2(1, 2);
            g.end();
        },
        // Not allowed between glBegin and glEnd.
        &|g| {
            g.begin(gl::POINTS);
            g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, &P3);
            g.end();
        },
        &|g| {
            g.begin(gl::POINTS);
            g.map_grid1_f(3, 0.0, 1.0);
            g.end();
        },
        &|g| {
            g.begin(gl::POINTS);
            g.eval_mesh1(gl::POINT, 0, 1);
            g.end();
        },
        &|g| {
            g.begin(gl::POINTS);
            g.eval_mesh2(gl::POINT, 0, 1, 0, 1);
            g.end();
        },
        &|g| {
            g.begin(gl::POINTS);
            let _ = g.get_map_fv(gl::MAP1_VERTEX_3, gl::ORDER);
            g.end();
        },
        // Mesh modes. From here on the current values are not compared: after the meshes
        // llvmpipe reports a permuted set — colour (0.4, 0, 1, 0), normal (0.1, 0.2, 0.3)
        // for the (0.1, 0.2, 0.3, 0.4) and (0, 1, 0) set before — where GL leaves them.
        &|_| CURRENT_UNCOMPARED.with(|c| c.set(true)),
        &|g| g.eval_mesh1(gl::FILL, 0, 1),
        &|g| g.eval_mesh2(gl::TRIANGLES, 0, 1, 0, 1),
        &|g| g.eval_mesh1(gl::LINE, 0, 4),
        &|g| g.eval_mesh2(gl::FILL, 0, 4, 0, 2),
        &|g| {
            g.disable(gl::MAP1_VERTEX_3);
            g.eval_mesh1(gl::FILL, 0, 1);
        },
        // Lists: glMap copies at compile time; errors come when the list runs.
        &|g| {
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &P3);
            g.map1_f(gl::MAP1_COLOR_4, 1.0, 1.0, 4, 2, &c4);
            g.map_grid1_f(0, 0.0, 1.0);
            g.map_grid2_f(6, 0.0, 0.5, 7, 0.5, 1.0);
            g.eval_mesh1(gl::FILL, 0, 1);
            g.end_list();
        },
        &|g| g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 2, &[5.0; 6]),
        &|g| g.call_list(1),
        // A bad stride in a list: Mesa compiles the points densely (stride k at execution).
        &|g| {
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 1, 2, &P3);
            g.map1_f(gl::TEXTURE_2D, 0.0, 1.0, 3, 2, &P3);
            g.end_list();
            g.call_list(l);
        },
        &|g| {
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE_AND_EXECUTE);
            g.map2_f(gl::MAP2_NORMAL, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &P3);
            g.map_grid1_f(5, 1.0, 2.0);
            g.end_list();
        },
    ];
    let (mut ctx, log) = validated_context(32, 32);
    let ours = observe(&mut ctx, steps);
    teardown(ctx, &log);
    CURRENT_UNCOMPARED.with(|c| c.set(false));
    let mut r = ref_gl(32, 32);
    let theirs = observe(&mut r, steps);
    let close = |a: &[f32], b: &[f32]| a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-5);
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        let maps_close = a.4.len() == b.4.len() && a.4.iter().zip(&b.4).all(|(x, y)| close(x, y));
        assert!(
            a.0 == b.0
                && a.1 == b.1
                && close(&a.2, &b.2)
                && a.3 == b.3
                && maps_close
                && a.5 == b.5
                && close(&a.6, &b.6),
            "step {i}: ffvk {a:?}\n  llvmpipe {b:?}"
        );
    }
}

/// GL 2.1 §5.1: evaluated values are not stored as current values. llvmpipe agrees for one
/// evaluation per glBegin/glEnd with colour and normal maps (the state test compares
/// that), but not always: after several evaluations in one primitive it loses glColor3f's
/// alpha of 1 (measured: glColor4f(…, 0.4), glColor3f, glBegin, three glEvalCoord1f with
/// only MAP1_VERTEX_3 enabled, glEnd: CURRENT_COLOR's alpha is 0.4), and in the state
/// test's sequence an enabled MAP1_TEXTURE_COORD_2 left CURRENT_TEXTURE_COORDS at
/// (0, 1, 0, 1) instead of the (0.7, 0.8) set before — vbo attribute bookkeeping, not GL.
/// ffvk keeps GL's values, checked here.
#[test]
fn current_values_survive_evaluation() {
    let (mut ctx, log) = validated_context(16, 16);
    let g: &mut dyn Gl = &mut ctx;
    g.map1_f(gl::MAP1_VERTEX_3, 0.0, 1.0, 3, 4, &P3);
    g.map1_f(gl::MAP1_COLOR_4, 0.0, 1.0, 4, 2, &[0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2]);
    g.map1_f(gl::MAP1_TEXTURE_COORD_2, 0.0, 1.0, 2, 2, &[0.25, 0.5, 0.75, 1.0]);
    g.map2_f(gl::MAP2_VERTEX_3, 0.0, 1.0, 3, 2, 0.0, 1.0, 6, 2, &P3);
    let caps = [gl::MAP1_VERTEX_3, gl::MAP1_COLOR_4, gl::MAP1_TEXTURE_COORD_2, gl::MAP2_VERTEX_3, gl::AUTO_NORMAL];
    for cap in caps {
        g.enable(cap);
    }
    g.color4f(0.1, 0.2, 0.3, 0.4);
    g.color3f(0.1, 0.2, 0.3);
    g.normal3f(0.0, 1.0, 0.0);
    g.tex_coord2f(0.7, 0.8);
    g.begin(gl::POINTS);
    for i in 0..3 {
        g.eval_coord1_f(0.25 * i as f32);
        g.eval_coord2_f(0.5, 0.25 * i as f32);
    }
    g.end();
    assert_eq!(g.get_error(), gl::NO_ERROR);
    assert_eq!(g.get_float_v(gl::CURRENT_COLOR), vec![0.1, 0.2, 0.3, 1.0]);
    assert_eq!(g.get_float_v(gl::CURRENT_NORMAL), vec![0.0, 1.0, 0.0]);
    assert_eq!(g.get_float_v(gl::CURRENT_TEXTURE_COORDS), vec![0.7, 0.8, 0.0, 1.0]);
    teardown(ctx, &log);
}
