//! Edge flags (GL 2.1 §2.6.2, §3.5.4) against real GL (llvmpipe): in polygon mode LINE
//! and POINT, an edge (a vertex) whose starting vertex has GL_FALSE is not drawn for
//! independent triangles, quads and polygons, from glEdgeFlag, from edge-flag arrays in
//! client memory and buffer objects, and from display lists; llvmpipe applies the
//! flags on quad strips too. Negative control: every flag true.

use ffvk::{gl, Gl};
use ffvk_gl::ArrayData;
use ffvk_tests::*;

const W: u32 = 120;
const H: u32 = 80;

/// A triangulated square (the diagonal hidden as real programs do), a quad, a polygon
/// and a quad strip, with the flags of `hide` (vertex index → GL_FALSE).
fn shapes(g: &mut dyn Gl, hide: bool) {
    shapes_with(g, hide, false)
}

/// [`shapes`] where each vertex gets its own normal (for the lit scenes) and, with
/// `material`, its own specular material set between glBegin and glEnd.
fn shapes_with(g: &mut dyn Gl, hide: bool, material: bool) {
    let count = std::cell::Cell::new(0u32);
    let flag = |g: &mut dyn Gl, off: bool| {
        let k = count.replace(count.get() + 1) as f32;
        let a = k * 0.9;
        g.normal3f(0.6 * a.cos(), 0.6 * a.sin(), 1.0);
        if material {
            let s = (k * 0.37).fract();
            g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[s, 0.8 * s, 0.2, 1.0]);
        }
        g.edge_flag(!(hide && off))
    };
    g.color3f(1.0, 0.9, 0.3);
    g.begin(gl::TRIANGLES);
    for (i, (x, y)) in
        [(6.0, 6.0), (36.0, 6.0), (36.0, 36.0), (6.0, 6.0), (36.0, 36.0), (6.0, 36.0)].into_iter().enumerate()
    {
        // Edges 2→0 of the first and 0→1 of the second are the shared diagonal.
        flag(g, i == 2 || i == 3);
        g.vertex2f(x, y);
    }
    g.end();
    g.color3f(0.3, 0.9, 1.0);
    g.begin(gl::QUADS);
    for (i, (x, y)) in [(46.0, 6.0), (76.0, 8.0), (74.0, 36.0), (48.0, 34.0)].into_iter().enumerate() {
        flag(g, i == 1);
        g.vertex2f(x, y);
    }
    g.end();
    g.color3f(1.0, 0.4, 0.8);
    g.begin(gl::POLYGON);
    for i in 0..6 {
        let a = i as f32 * std::f32::consts::TAU / 6.0;
        flag(g, i % 2 == 0);
        g.vertex2f(98.0 + 16.0 * a.cos(), 22.0 + 16.0 * a.sin());
    }
    g.end();
    g.color3f(0.6, 1.0, 0.4);
    g.begin(gl::QUAD_STRIP);
    for i in 0..6 {
        flag(g, true);
        g.vertex2f(10.0 + 20.0 * (i / 2) as f32, 48.0 + 24.0 * (i % 2) as f32);
    }
    g.end();
    g.edge_flag(true);
}

/// A scene drawn with every flag of `shapes` set, or with some GL_FALSE.
type Scene = Box<dyn Fn(&mut dyn Gl)>;

fn scene(mode: u32, list: bool) -> impl Fn(bool) -> Scene {
    move |hide: bool| {
        Box::new(move |g: &mut dyn Gl| {
            ortho_window(g, W, H);
            g.clear_color(0.05, 0.05, 0.1, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.polygon_mode(gl::FRONT_AND_BACK, mode);
            g.point_size(3.0);
            if list {
                let l = g.gen_lists(1);
                g.new_list(l, gl::COMPILE);
                shapes(g, hide);
                g.end_list();
                g.call_list(l);
                g.delete_lists(l, 1);
            } else {
                shapes(g, hide);
            }
        })
    }
}

#[test]
fn edge_flags_hide_lines_in_immediate_mode_and_lists() {
    for list in [false, true] {
        let s = scene(gl::LINE, list);
        let name = if list { "edge_flags_line_list" } else { "edge_flags_line" };
        judge(name, W, H, Tolerance::DEFAULT, &*s(true), &*s(false));
    }
}

#[test]
fn edge_flags_hide_points() {
    let s = scene(gl::POINT, false);
    judge("edge_flags_point", W, H, Tolerance::DEFAULT, &*s(true), &*s(false));
}

/// Lighting the rasteriser would finish (two-sided: colours by facing; flat: the
/// provoking vertex's) on outlined polygons, with a glMaterial between glBegin and glEnd
/// (`per_vertex`) or not: `shapes` drawn as they are (front-facing) and mirrored in y
/// (back-facing) in polygon mode `mode`, from a list or not. The back material differs.
fn lit_scene(mode: u32, two_side: bool, per_vertex: bool, list: bool) -> impl Fn(bool) -> Scene {
    move |hide: bool| {
        Box::new(move |g: &mut dyn Gl| {
            ortho_window(g, W, 2 * H);
            g.clear_color(0.05, 0.05, 0.1, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.polygon_mode(gl::FRONT_AND_BACK, mode);
            g.point_size(3.0);
            g.enable(gl::LIGHTING);
            g.enable(gl::LIGHT0);
            g.enable(gl::NORMALIZE);
            g.light_fv(gl::LIGHT0, gl::POSITION, &[0.3, 0.4, 1.0, 0.0]);
            g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, i32::from(two_side));
            if !two_side {
                g.shade_model(gl::FLAT);
            }
            g.material_fv(gl::FRONT, gl::DIFFUSE, &[1.0, 0.5, 0.2, 1.0]);
            g.material_fv(gl::BACK, gl::DIFFUSE, &[0.2, 0.5, 1.0, 1.0]);
            g.material_fv(gl::BACK, gl::EMISSION, &[0.1, 0.6, 0.2, 1.0]);
            let draw = |g: &mut dyn Gl| {
                shapes_with(g, hide, per_vertex);
                g.push_matrix();
                g.translate_f(0.0, (2 * H) as f32, 0.0);
                g.scale_f(1.0, -1.0, 1.0);
                shapes_with(g, hide, per_vertex);
                g.pop_matrix();
            };
            g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 8.0);
            if list {
                let l = g.gen_lists(1);
                g.new_list(l, gl::COMPILE);
                draw(g);
                g.end_list();
                g.call_list(l);
                g.delete_lists(l, 1);
            } else {
                draw(g);
            }
        })
    }
}

#[test]
fn edge_flags_with_two_sided_and_flat_lighting() {
    for (mode, two_side, list) in [(gl::LINE, true, false), (gl::POINT, true, true), (gl::LINE, false, true)] {
        let s = lit_scene(mode, two_side, false, list);
        let name = format!("edge_flags_lit_{mode:x}_{two_side}_{list}");
        judge(&name, W, 2 * H, Tolerance::DEFAULT, &*s(true), &*s(false));
    }
}

#[test]
fn edge_flags_with_materials_between_begin_and_end() {
    for (mode, two_side, list) in [(gl::LINE, true, false), (gl::LINE, true, true), (gl::POINT, false, false)] {
        let s = lit_scene(mode, two_side, true, list);
        let name = format!("edge_flags_material_{mode:x}_{two_side}_{list}");
        judge(&name, W, 2 * H, Tolerance::DEFAULT, &*s(true), &*s(false));
    }
}

/// The triangulated square and the quad from arrays: positions and GLboolean flags, in
/// client memory or one buffer object, drawn with glDrawArrays and glDrawElements.
#[test]
fn edge_flag_arrays_in_client_memory_and_buffers() {
    for vbo in [false, true] {
        let s = |hide: bool| {
            move |g: &mut dyn Gl| {
                ortho_window(g, W, H);
                g.clear_color(0.05, 0.05, 0.1, 1.0);
                g.clear(gl::COLOR_BUFFER_BIT);
                g.polygon_mode(gl::FRONT_AND_BACK, gl::LINE);
                let pos: [f32; 12] = [6.0, 6.0, 36.0, 6.0, 36.0, 36.0, 6.0, 36.0, 50.0, 10.0, 110.0, 40.0];
                let flags: [u8; 6] = if hide { [1, 1, 0, 1, 0, 1] } else { [1; 6] };
                let pos: Vec<u8> = pos.iter().flat_map(|f| f.to_ne_bytes()).collect();
                let buf = vbo.then(|| {
                    let b = g.gen_buffers(1)[0];
                    g.bind_buffer(gl::ARRAY_BUFFER, b);
                    let all: Vec<u8> = pos.iter().chain(&flags).copied().collect();
                    g.buffer_data(gl::ARRAY_BUFFER, all.len() as isize, Some(&all), gl::STATIC_DRAW);
                    b
                });
                if vbo {
                    g.vertex_pointer_data(2, gl::FLOAT, 0, ArrayData::Offset(0));
                    g.edge_flag_pointer_data(0, ArrayData::Offset(pos.len()));
                } else {
                    g.vertex_pointer_data(2, gl::FLOAT, 0, ArrayData::Client(&pos));
                    g.edge_flag_pointer_data(0, ArrayData::Client(&flags));
                }
                g.enable_client_state(gl::VERTEX_ARRAY);
                g.enable_client_state(gl::EDGE_FLAG_ARRAY);
                g.color3f(1.0, 0.9, 0.3);
                g.draw_elements_data(gl::TRIANGLES, 6, gl::UNSIGNED_BYTE, ArrayData::Client(&[0, 1, 2, 2, 3, 0]));
                g.color3f(0.3, 0.9, 1.0);
                g.push_matrix();
                g.translate_f(0.0, 40.0, 0.0);
                g.draw_arrays(gl::QUADS, 0, 4);
                g.pop_matrix();
                g.disable_client_state(gl::EDGE_FLAG_ARRAY);
                if let Some(b) = buf {
                    g.bind_buffer(gl::ARRAY_BUFFER, 0);
                    g.delete_buffers(&[b]);
                }
            }
        };
        let name = if vbo { "edge_flag_array_vbo" } else { "edge_flag_array_client" };
        judge(name, W, H, Tolerance::DEFAULT, &s(true), &s(false));
    }
}

/// EDGE_FLAG_ARRAY state: glIsEnabled, stride, buffer binding, errors, as llvmpipe.
#[test]
fn edge_flag_array_state_equals_llvmpipe() {
    type Step<'a> = &'a dyn Fn(&mut dyn Gl);
    let bytes = [1u8; 8];
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.enable_client_state(gl::EDGE_FLAG_ARRAY),
        &|g| g.edge_flag_pointer_data(3, ArrayData::Client(&bytes)),
        &|g| {
            let b = g.gen_buffers(1)[0];
            g.bind_buffer(gl::ARRAY_BUFFER, b);
            g.buffer_data(gl::ARRAY_BUFFER, 16, None, gl::STATIC_DRAW);
            g.edge_flag_pointer_data(0, ArrayData::Offset(4));
            g.bind_buffer(gl::ARRAY_BUFFER, 0);
        },
        &|g| g.edge_flag(false),
        &|g| g.disable(gl::EDGE_FLAG_ARRAY),
    ];
    let observe = |g: &mut dyn Gl| -> Vec<(u32, bool, Vec<i32>)> {
        steps
            .iter()
            .map(|s| {
                s(g);
                let e = g.get_error();
                let on = g.is_enabled(gl::EDGE_FLAG_ARRAY);
                let v = [gl::EDGE_FLAG_ARRAY_STRIDE, gl::EDGE_FLAG_ARRAY_BUFFER_BINDING, gl::EDGE_FLAG]
                    .iter()
                    .flat_map(|&p| g.get_integer_v(p))
                    .collect();
                (e, on, v)
            })
            .collect()
    };
    let (mut ctx, log) = validated_context(16, 16);
    let ours = observe(&mut ctx);
    teardown(ctx, &log);
    let theirs = observe(&mut ref_gl(16, 16));
    assert_eq!(ours, theirs);
}
