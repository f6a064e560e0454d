//! Eight fixed-function texture units (GL_MAX_TEXTURE_UNITS as llvmpipe),
//! each unit with its own small texture and environment, coordinates given per unit by
//! glMultiTexCoord and by client arrays, rendered by ffvk and real GL (llvmpipe).

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 128;
const H: u32 = 64;
const UNITS: u32 = 8;

/// A 4×4 texture for unit `u`: a checker of `cell`-texel cells in two colours.
fn unit_texture(u: u32) -> Vec<u8> {
    // MODULATE units (even) tint slightly, ADD units (odd) add a little of one channel, so
    // that no combination saturates and every unit shows in the result.
    let (a, b): ([u8; 4], [u8; 4]) = match u {
        0 => ([255, 255, 255, 255], [200, 230, 255, 255]),
        1 => ([0, 0, 0, 255], [40, 0, 0, 255]),
        2 => ([255, 255, 255, 255], [255, 210, 230, 255]),
        3 => ([0, 0, 0, 255], [0, 40, 0, 255]),
        4 => ([255, 255, 255, 255], [230, 255, 200, 255]),
        5 => ([0, 0, 0, 255], [0, 0, 40, 255]),
        6 => ([255, 255, 255, 255], [210, 210, 210, 255]),
        _ => ([0, 0, 0, 255], [110, 0, 110, 255]),
    };
    let cell = 1 + u % 2;
    let mut v = Vec::with_capacity(64);
    for y in 0..4 {
        for x in 0..4 {
            v.extend_from_slice(if ((x / cell) + (y / cell)).is_multiple_of(2) { &a } else { &b });
        }
    }
    v
}

/// Unit `u`'s coordinates at quad corner (x, y): each unit repeats its texture a
/// different number of times, so every unit's pattern is distinct.
fn coord(u: u32, x: f32, y: f32) -> [f32; 2] {
    let k = 1.0 + u as f32 * 0.25;
    [x * k, y * (2.0 - u as f32 * 0.125)]
}

/// Textures on all eight units; `last_on` false leaves unit 7 disabled (the control).
fn setup(g: &mut dyn Gl, last_on: bool) {
    g.clear_color(0.1, 0.1, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    g.matrix_mode(gl::PROJECTION);
    g.load_identity();
    g.ortho(0.0, 2.0, 0.0, 1.0, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.load_identity();
    for u in 0..UNITS {
        g.active_texture(gl::TEXTURE0 + u);
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        let data = unit_texture(u);
        g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&data));
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        let env = if u % 2 == 0 { gl::MODULATE } else { gl::ADD };
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, env as i32);
        if last_on || u + 1 < UNITS {
            g.enable(gl::TEXTURE_2D);
        }
    }
    g.active_texture(gl::TEXTURE0);
    g.color4f(0.6, 0.6, 0.6, 1.0);
}

const CORNERS: [(f32, f32); 4] = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];

/// Left quad: immediate mode with glMultiTexCoord per unit; right quad: one client
/// texture-coordinate array per unit.
fn scene(last_on: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g, last_on);
        g.begin(gl::QUADS);
        for (x, y) in CORNERS {
            for u in 0..UNITS {
                let [s, t] = coord(u, x, y);
                g.multi_tex_coord4f(gl::TEXTURE0 + u, s, t, 0.0, 1.0);
            }
            g.vertex2f(x, y);
        }
        g.end();

        let pos: Vec<f32> = CORNERS.iter().flat_map(|&(x, y)| [x + 1.0, y]).collect();
        let tcs: Vec<Vec<f32>> =
            (0..UNITS).map(|u| CORNERS.iter().flat_map(|&(x, y)| coord(u, x, y)).collect()).collect();
        g.enable_client_state(gl::VERTEX_ARRAY);
        g.vertex_pointer(2, 0, &pos);
        for (u, tc) in tcs.iter().enumerate() {
            g.client_active_texture(gl::TEXTURE0 + u as u32);
            g.enable_client_state(gl::TEXTURE_COORD_ARRAY);
            g.tex_coord_pointer(2, 0, tc);
        }
        g.draw_arrays(gl::QUADS, 0, 4);
        for u in 0..UNITS {
            g.client_active_texture(gl::TEXTURE0 + u);
            g.disable_client_state(gl::TEXTURE_COORD_ARRAY);
        }
        g.client_active_texture(gl::TEXTURE0);
        g.disable_client_state(gl::VERTEX_ARRAY);
    }
}

#[test]
fn eight_units_modulate_and_add() {
    judge("multitex_8", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

/// A display list whose vertices set units 0-6 but not unit 7: unit 7 takes the current
/// coordinates at glCallList time (the list's per-vertex attribute mask covers all eight
/// units). The control calls the list with unit 7 on another texel.
#[test]
fn eight_units_in_a_display_list() {
    let scene = |t7: f32| {
        move |g: &mut dyn Gl| {
            setup(g, true);
            let list = g.gen_lists(1);
            g.new_list(list, gl::COMPILE);
            g.begin(gl::QUADS);
            for (x, y) in CORNERS {
                for u in 0..UNITS - 1 {
                    let [s, t] = coord(u, x, y);
                    g.multi_tex_coord4f(gl::TEXTURE0 + u, s, t, 0.0, 1.0);
                }
                g.vertex2f(x * 2.0, y);
            }
            g.end();
            g.end_list();
            g.multi_tex_coord4f(gl::TEXTURE7, t7, 0.125, 0.0, 1.0);
            g.call_list(list);
        }
    };
    // Unit 7: s = 0.125 lands on a black cell (adds nothing), s = 0.625 on a magenta one.
    judge("multitex_8_list", W, H, Tolerance::DEFAULT, &scene(0.625), &scene(0.125));
}

/// The unit limits and the errors at the first unit past them, on both implementations.
#[test]
fn unit_limits_and_errors_match_llvmpipe() {
    let (mut ctx, log) = validated_context(16, 16);
    let mut real = ref_gl(16, 16);
    let mut answers = Vec::new();
    for g in [&mut ctx as &mut dyn Gl, &mut real] {
        let mut a = Vec::new();
        a.push(g.get_integer_v(gl::MAX_TEXTURE_UNITS));
        a.push(g.get_integer_v(gl::MAX_TEXTURE_COORDS));
        g.active_texture(gl::TEXTURE7);
        a.push(vec![g.get_error() as i32, g.get_integer_v(gl::ACTIVE_TEXTURE)[0]]);
        g.client_active_texture(gl::TEXTURE7);
        a.push(vec![g.get_error() as i32, g.get_integer_v(gl::CLIENT_ACTIVE_TEXTURE)[0]]);
        // Past MAX_TEXTURE_COORDS: INVALID_ENUM and the client unit stays.
        g.client_active_texture(gl::TEXTURE0 + 8);
        a.push(vec![g.get_error() as i32, g.get_integer_v(gl::CLIENT_ACTIVE_TEXTURE)[0]]);
        // Unit 7's current coordinates are its own.
        g.multi_tex_coord4f(gl::TEXTURE7, 0.25, 0.5, 0.75, 1.0);
        a.push(g.get_float_v(gl::CURRENT_TEXTURE_COORDS).iter().map(|v| (v * 4.0) as i32).collect());
        a.push(vec![g.get_error() as i32]);
        answers.push(a);
    }
    println!("ffvk {:?}\nllvmpipe {:?}", answers[0], answers[1]);
    assert_eq!(answers[0], answers[1], "ffvk vs llvmpipe");
    assert_eq!(answers[0][0], [8]);

    // glActiveTexture past the eighth unit: an image unit without fixed-function state on
    // both (GL 2.0; tests/tests/texunits.rs compares those units call by call).
    for g in [&mut ctx as &mut dyn Gl, &mut real] {
        g.active_texture(gl::TEXTURE0 + 8);
        assert_eq!(g.get_error(), gl::NO_ERROR);
        assert_eq!(g.get_integer_v(gl::ACTIVE_TEXTURE), [gl::TEXTURE0 as i32 + 8]);
    }
    ctx.finish();
    teardown(ctx, &log);
}

/// glPushAttrib(TEXTURE_BIT) saves and glPopAttrib restores every unit, unit 7 included.
#[test]
fn push_attrib_texture_bit_covers_unit_7() {
    let (mut ctx, log) = validated_context(16, 16);
    let mut real = ref_gl(16, 16);
    let mut answers = Vec::new();
    for g in [&mut ctx as &mut dyn Gl, &mut real] {
        let t = g.gen_textures(2);
        g.active_texture(gl::TEXTURE7);
        g.bind_texture(gl::TEXTURE_2D, t[0]);
        g.enable(gl::TEXTURE_2D);
        g.push_attrib(gl::TEXTURE_BIT);
        g.bind_texture(gl::TEXTURE_2D, t[1]);
        g.disable(gl::TEXTURE_2D);
        g.active_texture(gl::TEXTURE0);
        g.pop_attrib();
        g.active_texture(gl::TEXTURE7);
        let binding = g.get_integer_v(gl::TEXTURE_BINDING_2D)[0] as u32;
        answers.push((binding == t[0], g.is_enabled(gl::TEXTURE_2D), g.get_error()));
    }
    assert_eq!(answers[0], answers[1], "ffvk vs llvmpipe");
    assert_eq!(answers[0], (true, true, gl::NO_ERROR));
    ctx.finish();
    teardown(ctx, &log);
}
