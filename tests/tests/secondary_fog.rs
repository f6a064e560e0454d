//! Secondary colour and fog coordinates (GL 1.4: EXT_secondary_color, EXT_fog_coord)
//! against real GL (llvmpipe): the unlit colour sum (GL 2.1 §3.9) from glSecondaryColor,
//! from client arrays and from buffer objects; lit drawing ignoring the secondary colour;
//! fog from per-vertex fog coordinates (§3.10) in immediate mode, arrays, buffer objects
//! and display lists, in every fog mode; all of it changing between consecutive draws;
//! and the state (glGet, glIsEnabled, glPushAttrib, lists) and errors as llvmpipe's.
//! Each image test has a negative control that differs.

use ffvk::{gl, Gl};
use ffvk_gl::{ArrayData, GLenum};
use ffvk_tests::*;

const W: u32 = 96;
const H: u32 = 64;

fn setup(g: &mut dyn Gl) {
    g.viewport(0, 0, W as i32, H as i32);
    g.clear_color(0.1, 0.1, 0.15, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(0.0, W as f64, 0.0, H as f64, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
}

/// Corners of a quad at (x, y) of size 40×28, counter-clockwise.
fn corners(x: f32, y: f32) -> [[f32; 2]; 4] {
    [[x, y], [x + 40.0, y], [x + 40.0, y + 28.0], [x, y + 28.0]]
}

/// Per-corner primary and secondary colours and fog coordinates.
const PRIMARY: [[f32; 3]; 4] = [[0.5, 0.1, 0.1], [0.1, 0.4, 0.1], [0.2, 0.2, 0.6], [0.4, 0.4, 0.1]];
const SECONDARY: [[f32; 3]; 4] = [[0.1, 0.5, 0.6], [0.6, 0.1, 0.3], [0.5, 0.7, 0.0], [0.0, 0.3, 0.9]];
/// One negative coordinate: GL's fog distance is its absolute value (as Mesa computes it).
const FOG_COORDS: [f32; 4] = [0.0, 3.0, 9.0, -5.0];

/// A quad at (x, y) in immediate mode with per-vertex primary and secondary colours and
/// fog coordinates.
fn quad(g: &mut dyn Gl, x: f32, y: f32) {
    g.begin(gl::QUADS);
    for (i, [px, py]) in corners(x, y).into_iter().enumerate() {
        let (p, s) = (PRIMARY[i], SECONDARY[i]);
        g.color3f(p[0], p[1], p[2]);
        g.secondary_color3f(s[0], s[1], s[2]);
        g.fog_coord_f(FOG_COORDS[i]);
        g.vertex2f(px, py);
    }
    g.end();
}

/// Fog with `mode`: LINEAR from 1 to 10, density 0.2, in a light grey.
fn fog(g: &mut dyn Gl, mode: GLenum, coord: bool) {
    g.enable(gl::FOG);
    g.fog_i(gl::FOG_MODE, mode as i32);
    g.fog_fv(gl::FOG_COLOR, &[0.8, 0.8, 0.75, 1.0]);
    g.fog_f(gl::FOG_DENSITY, 0.2);
    g.fog_f(gl::FOG_START, 1.0);
    g.fog_f(gl::FOG_END, 10.0);
    let src = if coord { gl::FOG_COORDINATE } else { gl::FRAGMENT_DEPTH };
    g.fog_i(gl::FOG_COORDINATE_SOURCE, src as i32);
}

#[test]
fn color_sum_unlit_adds_the_secondary_colour() {
    let s = |on: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            if on {
                g.enable(gl::COLOR_SUM);
            }
            quad(g, 4.0, 4.0);
            g.shade_model(gl::FLAT);
            quad(g, 50.0, 32.0);
        }
    };
    judge("seccolor_sum_unlit", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// Lit, the sum adds the lit specular colour (separate specular) and never the current
/// secondary colour, COLOR_SUM on or off.
#[test]
fn lit_colour_sum_ignores_the_secondary_colour() {
    let s = |lit: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.enable(gl::COLOR_SUM);
            if lit {
                g.enable(gl::LIGHTING);
                g.enable(gl::LIGHT0);
                g.enable(gl::COLOR_MATERIAL);
                g.light_fv(gl::LIGHT0, gl::POSITION, &[0.2, 0.3, 1.0, 0.0]);
                g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32);
                g.material_fv(gl::FRONT_AND_BACK, gl::SPECULAR, &[0.6, 0.6, 0.6, 1.0]);
                g.material_f(gl::FRONT_AND_BACK, gl::SHININESS, 2.0);
            }
            g.normal3f(0.0, 0.0, 1.0);
            quad(g, 4.0, 4.0);
            g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SINGLE_COLOR as i32);
            quad(g, 50.0, 32.0);
        }
    };
    judge("seccolor_lit", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// Positions, primary colours (FLOAT), secondary colours (UNSIGNED_BYTE, normalised) and
/// fog coordinates of two quads as arrays.
fn array_bytes() -> (Vec<u8>, Vec<u8>, Vec<u8>, Vec<u8>) {
    let f = |v: &[f32]| v.iter().flat_map(|x| x.to_ne_bytes()).collect::<Vec<u8>>();
    let pos: Vec<f32> = [corners(4.0, 4.0), corners(50.0, 32.0)].iter().flatten().flatten().copied().collect();
    let prim: Vec<f32> = PRIMARY.iter().chain(PRIMARY.iter().rev()).flatten().copied().collect();
    let sec: Vec<u8> =
        SECONDARY.iter().chain(SECONDARY.iter().rev()).flatten().map(|&c| (c * 255.0).round() as u8).collect();
    let fog: Vec<f64> = FOG_COORDS.iter().chain(FOG_COORDS.iter().rev()).map(|&c| f64::from(c) * 1.3).collect();
    (f(&pos), f(&prim), sec, fog.iter().flat_map(|x| x.to_ne_bytes()).collect())
}

/// Draws the two array quads; `vbo`: every array from one buffer object.
fn array_quads(g: &mut dyn Gl, vbo: bool, sum: bool, fog_coord: bool) {
    let (pos, prim, sec, fogc) = array_bytes();
    let buf = vbo.then(|| {
        let b = g.gen_buffers(1)[0];
        g.bind_buffer(gl::ARRAY_BUFFER, b);
        let all: Vec<u8> = [&pos, &prim, &sec, &fogc].into_iter().flatten().copied().collect();
        g.buffer_data(gl::ARRAY_BUFFER, all.len() as isize, Some(&all), gl::STATIC_DRAW);
        b
    });
    let (o1, o2, o3) = (pos.len(), pos.len() + prim.len(), pos.len() + prim.len() + sec.len());
    fn data(vbo: bool, b: &[u8], o: usize) -> ArrayData<'_> {
        if vbo {
            ArrayData::Offset(o)
        } else {
            ArrayData::Client(b)
        }
    }
    g.vertex_pointer_data(2, gl::FLOAT, 0, data(vbo, &pos, 0));
    g.color_pointer_data(3, gl::FLOAT, 0, data(vbo, &prim, o1));
    g.secondary_color_pointer_data(3, gl::UNSIGNED_BYTE, 0, data(vbo, &sec, o2));
    g.fog_coord_pointer_data(gl::DOUBLE, 0, data(vbo, &fogc, o3));
    g.enable_client_state(gl::VERTEX_ARRAY);
    g.enable_client_state(gl::COLOR_ARRAY);
    if sum {
        g.enable_client_state(gl::SECONDARY_COLOR_ARRAY);
    }
    if fog_coord {
        g.enable_client_state(gl::FOG_COORDINATE_ARRAY);
    }
    g.draw_arrays(gl::QUADS, 0, 8);
    g.disable_client_state(gl::SECONDARY_COLOR_ARRAY);
    g.disable_client_state(gl::FOG_COORDINATE_ARRAY);
    if let Some(b) = buf {
        g.bind_buffer(gl::ARRAY_BUFFER, 0);
        g.delete_buffers(&[b]);
    }
}

#[test]
fn secondary_colour_arrays_in_client_memory_and_buffers() {
    for vbo in [false, true] {
        let s = |on: bool| {
            move |g: &mut dyn Gl| {
                setup(g);
                g.enable(gl::COLOR_SUM);
                // Disabled arrays take the current secondary colour.
                g.secondary_color3f(0.0, 0.0, 0.3);
                array_quads(g, vbo, on, false);
            }
        };
        let name = if vbo { "seccolor_array_vbo" } else { "seccolor_array_client" };
        judge(name, W, H, Tolerance::DEFAULT, &s(true), &s(false));
    }
}

#[test]
fn fog_coordinates_in_immediate_mode_every_mode() {
    for mode in [gl::LINEAR, gl::EXP, gl::EXP2] {
        let s = |coord: bool| {
            move |g: &mut dyn Gl| {
                setup(g);
                fog(g, mode, coord);
                quad(g, 4.0, 4.0);
                g.shade_model(gl::FLAT);
                quad(g, 50.0, 32.0);
            }
        };
        judge(&format!("fogcoord_immediate_{mode:x}"), W, H, Tolerance::DEFAULT, &s(true), &s(false));
    }
}

#[test]
fn fog_coordinate_arrays_in_client_memory_and_buffers() {
    for vbo in [false, true] {
        let s = |on: bool| {
            move |g: &mut dyn Gl| {
                setup(g);
                fog(g, gl::LINEAR, true);
                g.fog_coord_f(2.0);
                array_quads(g, vbo, false, on);
            }
        };
        let name = if vbo { "fogcoord_array_vbo" } else { "fogcoord_array_client" };
        judge(name, W, H, Tolerance::DEFAULT, &s(true), &s(false));
    }
}

/// A list holding geometry without attribute calls draws with the secondary colour and
/// fog coordinate current at glCallList; one holding them replays its own; glArrayElement
/// compiles the arrays' values.
#[test]
fn lists_take_call_time_attributes_and_compile_their_own() {
    let s = |change: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            g.enable(gl::COLOR_SUM);
            fog(g, gl::EXP, true);
            let l = g.gen_lists(2);
            g.new_list(l, gl::COMPILE);
            g.begin(gl::QUADS);
            for [x, y] in corners(4.0, 4.0) {
                g.vertex2f(x, y);
            }
            g.end();
            g.end_list();
            g.new_list(l + 1, gl::COMPILE);
            quad(g, 50.0, 32.0);
            g.end_list();
            g.color3f(0.3, 0.3, 0.3);
            let (c, f) = if change { ([0.6, 0.0, 0.4], 6.0) } else { ([0.0, 0.5, 0.0], 0.5) };
            g.secondary_color3f(c[0], c[1], c[2]);
            g.fog_coord_f(f);
            g.call_list(l);
            g.call_list(l + 1);
            // After the list: its last attributes are current.
            g.begin(gl::TRIANGLES);
            for [x, y] in [[50.0, 4.0], [90.0, 4.0], [70.0, 28.0]] {
                g.vertex2f(x, y);
            }
            g.end();
            g.delete_lists(l, 2);
        }
    };
    judge("seccolor_lists", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// Colour sum, fog source and mode change between consecutive draws of one frame: no
/// draw may be merged into another's state.
#[test]
fn state_changes_between_consecutive_draws() {
    let s = |vary: bool| {
        move |g: &mut dyn Gl| {
            setup(g);
            let steps: [(bool, Option<(GLenum, bool)>); 6] = [
                (true, None),
                (false, None),
                (true, Some((gl::LINEAR, true))),
                (true, Some((gl::LINEAR, false))),
                (false, Some((gl::EXP2, true))),
                (true, Some((gl::EXP, true))),
            ];
            for (i, (sum, f)) in steps.into_iter().enumerate() {
                let (sum, f) = if vary { (sum, f) } else { (true, None) };
                if sum {
                    g.enable(gl::COLOR_SUM);
                } else {
                    g.disable(gl::COLOR_SUM);
                }
                match f {
                    Some((m, c)) => fog(g, m, c),
                    None => g.disable(gl::FOG),
                }
                g.push_matrix();
                g.translate_f((i % 3) as f32 * 30.0 - 2.0, (i / 3) as f32 * 30.0 - 2.0, 0.0);
                g.scale_f(0.7, 0.95, 1.0);
                quad(g, 4.0, 4.0);
                g.pop_matrix();
            }
        }
    };
    judge("seccolor_consecutive", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

/// One step of a state sequence.
type Step<'a> = &'a dyn Fn(&mut dyn Gl);

/// After a step: glGetError, glIsEnabled of COLOR_SUM and both arrays, every value as
/// floats and as integers.
type Seen = (u32, [bool; 3], Vec<f32>, Vec<i32>);

fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<Seen> {
    let pnames = [
        gl::CURRENT_SECONDARY_COLOR,
        gl::CURRENT_FOG_COORDINATE,
        gl::SECONDARY_COLOR_ARRAY_SIZE,
        gl::SECONDARY_COLOR_ARRAY_TYPE,
        gl::SECONDARY_COLOR_ARRAY_STRIDE,
        gl::SECONDARY_COLOR_ARRAY_BUFFER_BINDING,
        gl::FOG_COORDINATE_ARRAY_TYPE,
        gl::FOG_COORDINATE_ARRAY_STRIDE,
        gl::FOG_COORDINATE_ARRAY_BUFFER_BINDING,
        gl::COLOR_SUM,
        gl::SECONDARY_COLOR_ARRAY,
        gl::FOG_COORDINATE_ARRAY,
    ];
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let e = g.get_error();
        let on = [gl::COLOR_SUM, gl::SECONDARY_COLOR_ARRAY, gl::FOG_COORDINATE_ARRAY].map(|c| g.is_enabled(c));
        let f: Vec<f32> = pnames.iter().flat_map(|&p| g.get_float_v(p)).collect();
        let i: Vec<i32> = pnames.iter().flat_map(|&p| g.get_integer_v(p)).collect();
        out.push((e, on, f, i));
    }
    out
}

/// Negative strides are left out: llvmpipe records INVALID_VALUE for them and still
/// stores the array's layout (measured), where GL says a failing call has no effect. So
/// is glPopAttrib of COLOR_SUM: see [`pop_attrib_restores_color_sum_as_gl_specifies`].
#[test]
fn state_and_errors_equal_llvmpipe() {
    let bytes = [0u8; 64];
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.secondary_color3f(0.25, 0.75, -0.5),
        &|g| g.fog_coord_f(-7.5),
        &|g| g.enable(gl::COLOR_SUM),
        &|g| g.enable_client_state(gl::SECONDARY_COLOR_ARRAY),
        &|g| g.enable(gl::FOG_COORDINATE_ARRAY),
        &|g| g.secondary_color_pointer_data(4, gl::SHORT, 16, ArrayData::Client(&bytes)),
        &|g| g.secondary_color_pointer_data(2, gl::FLOAT, 0, ArrayData::Client(&bytes)),
        &|g| g.secondary_color_pointer_data(3, gl::LINEAR, 0, ArrayData::Client(&bytes)),
        &|g| g.fog_coord_pointer_data(gl::DOUBLE, 8, ArrayData::Client(&bytes)),
        &|g| g.fog_coord_pointer_data(gl::INT, 0, ArrayData::Client(&bytes)),
        &|g| {
            let b = g.gen_buffers(1)[0];
            g.bind_buffer(gl::ARRAY_BUFFER, b);
            g.buffer_data(gl::ARRAY_BUFFER, 64, None, gl::STATIC_DRAW);
            g.secondary_color_pointer_data(3, gl::UNSIGNED_BYTE, 4, ArrayData::Offset(8));
            g.fog_coord_pointer_data(gl::FLOAT, 0, ArrayData::Offset(4));
            g.bind_buffer(gl::ARRAY_BUFFER, 0);
        },
        &|g| g.push_attrib(gl::CURRENT_BIT),
        &|g| {
            g.secondary_color3f(1.0, 0.0, 1.0);
            g.fog_coord_f(3.0);
        },
        &|g| g.pop_attrib(),
        &|g| {
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.secondary_color3f(0.5, 0.5, 0.5);
            g.fog_coord_f(11.0);
            g.disable(gl::COLOR_SUM);
            g.end_list();
        },
        &|g| g.call_list(1),
        &|g| {
            g.begin(gl::POINTS);
            g.secondary_color3f(0.125, 0.25, 0.375);
            g.fog_coord_f(1.25);
            g.end();
        },
        &|g| g.disable_client_state(gl::FOG_COORDINATE_ARRAY),
        &|g| g.interleaved_arrays(gl::C3F_V3F, 0, ArrayData::Client(&bytes)),
    ];
    let (mut ctx, log) = validated_context(32, 32);
    let ours = observe(&mut ctx, steps);
    teardown(ctx, &log);
    let mut r = ref_gl(32, 32);
    let theirs = observe(&mut r, steps);
    for (i, (a, b)) in ours.iter().zip(&theirs).enumerate() {
        let close = a.2.len() == b.2.len() && a.2.iter().zip(&b.2).all(|(x, y)| (x - y).abs() <= 1e-6);
        assert!(
            a.0 == b.0 && a.1 == b.1 && close && a.3 == b.3,
            "step {i}: ffvk (error, enabled, floats, ints) {a:?}\n  llvmpipe {b:?}"
        );
    }
}

/// GL 2.1's state tables put COLOR_SUM in the fog and enable groups; Mesa's glPopAttrib
/// of either leaves it as it is (measured: `tests/caps.rs` says so for ENABLE_BIT), ffvk
/// restores it as GL specifies.
#[test]
fn pop_attrib_restores_color_sum_as_gl_specifies() {
    let (mut ctx, log) = validated_context(8, 8);
    for group in [gl::FOG_BIT, gl::ENABLE_BIT] {
        ctx.enable(gl::COLOR_SUM);
        ctx.push_attrib(group);
        ctx.disable(gl::COLOR_SUM);
        ctx.pop_attrib();
        assert!(ctx.is_enabled(gl::COLOR_SUM), "group {group:#x}");
        ctx.push_attrib(gl::CURRENT_BIT);
        ctx.disable(gl::COLOR_SUM);
        ctx.pop_attrib();
        assert!(!ctx.is_enabled(gl::COLOR_SUM), "CURRENT_BIT holds no capability");
    }
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
}
