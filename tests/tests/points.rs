//! Large points, point smoothing, point parameters and point sprites, rendered by ffvk
//! and real GL (llvmpipe) with a negative control, and their state and errors compared
//! with real GL's.

use ffvk::{gl, Gl};
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 120;

fn setup(g: &mut dyn Gl) {
    g.clear_color(0.05, 0.05, 0.1, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    ortho_window(g, W, H);
}

/// Rows of points at sub-pixel offsets (centres, corners, in between) at one size each.
fn point_rows(g: &mut dyn Gl, sizes: &[f32]) {
    for (row, &s) in sizes.iter().enumerate() {
        g.point_size(s);
        g.begin(gl::POINTS);
        for i in 0..10 {
            let f = i as f32 * 0.13;
            g.color3f(0.3 + 0.07 * i as f32, 1.0 - 0.1 * row as f32, 0.4);
            g.vertex2f(8.0 + i as f32 * 15.0 + f, 8.0 + row as f32 * 14.5 + 0.5 * f);
        }
        g.end();
    }
}

/// Aliased points of sizes 1 to 9, integer and not. Control: every point 1 pixel.
#[test]
fn large_points() {
    let sizes = [1.0, 2.0, 3.0, 4.0, 2.6, 5.5, 7.0, 9.0];
    judge(
        "large_points",
        W,
        H,
        Tolerance::DEFAULT,
        &|g: &mut dyn Gl| {
            setup(g);
            point_rows(g, &sizes);
        },
        &|g: &mut dyn Gl| {
            setup(g);
            point_rows(g, &[1.0; 8]);
        },
    );
}

/// A 4×4 checker texture of four colours on unit 0.
fn checker(g: &mut dyn Gl) {
    let mut px = Vec::new();
    for y in 0..4 {
        for x in 0..4 {
            let c: [u8; 4] = match (x / 2, y / 2) {
                (0, 0) => [255, 40, 40, 255],
                (1, 0) => [40, 255, 40, 255],
                (0, 1) => [40, 40, 255, 255],
                _ => [255, 255, 40, 255],
            };
            px.extend_from_slice(&c);
        }
    }
    let t = g.gen_textures(1)[0];
    g.bind_texture(gl::TEXTURE_2D, t);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
    g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
    g.tex_image_2d(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    g.enable(gl::TEXTURE_2D);
}

/// Distance attenuation and the size clamp in a perspective view: a grid of points
/// receding in depth. Control: no attenuation.
#[test]
fn point_attenuation_and_clamp() {
    let scene = |atten: bool| {
        move |g: &mut dyn Gl| {
            g.clear_color(0.05, 0.05, 0.1, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.viewport(0, 0, W as i32, H as i32);
            g.matrix_mode(gl::PROJECTION);
            g.load_identity();
            g.frustum(-0.8, 0.8, -0.6, 0.6, 1.0, 40.0);
            g.matrix_mode(gl::MODELVIEW);
            g.load_identity();
            g.point_size(24.0);
            if atten {
                g.point_parameter_fv(ffvk_gl::points::POINT_DISTANCE_ATTENUATION, &[0.0, 0.5, 0.05]);
            }
            g.point_parameter_f(ffvk_gl::points::POINT_SIZE_MIN, 2.0);
            g.point_parameter_f(ffvk_gl::points::POINT_SIZE_MAX, 14.0);
            g.begin(gl::POINTS);
            for j in 0..4 {
                for i in 0..8 {
                    let z = -1.5 - 2.3 * i as f32 - 0.7 * j as f32;
                    g.color3f(1.0, 0.25 * j as f32, 0.12 * i as f32);
                    g.vertex3f((-0.55 + 0.16 * i as f32) * -z, (-0.4 + 0.27 * j as f32) * -z, z);
                }
            }
            g.end();
        }
    };
    judge("point_attenuation", W, H, Tolerance::DEFAULT, &scene(true), &scene(false));
}

fn sprite_scene(origin: Option<u32>, replace: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        setup(g);
        checker(g);
        g.enable(ffvk_gl::points::POINT_SPRITE);
        g.tex_env_i(ffvk_gl::points::POINT_SPRITE, ffvk_gl::points::COORD_REPLACE, replace as i32);
        if let Some(o) = origin {
            g.point_parameter_i(ffvk_gl::points::POINT_SPRITE_COORD_ORIGIN, o as i32);
        }
        g.color3f(1.0, 1.0, 1.0);
        g.tex_coord2f(0.1, 0.1);
        point_rows(g, &[16.0, 9.5, 12.0, 3.0, 20.0, 7.25]);
    }
}

/// Point sprites with GL_COORD_REPLACE, GL's initial UPPER_LEFT origin. Control: the
/// LOWER_LEFT origin (the checker flips).
#[test]
fn point_sprites_upper_left() {
    judge(
        "point_sprites_upper_left",
        W,
        H,
        Tolerance::DEFAULT,
        &sprite_scene(None, true),
        &sprite_scene(Some(ffvk_gl::points::LOWER_LEFT), true),
    );
}

/// Point sprites with the LOWER_LEFT origin. Control: COORD_REPLACE off (one texel per
/// sprite, from the current texture coordinate).
#[test]
fn point_sprites_lower_left() {
    judge(
        "point_sprites_lower_left",
        W,
        H,
        Tolerance::DEFAULT,
        &sprite_scene(Some(ffvk_gl::points::LOWER_LEFT), true),
        &sprite_scene(Some(ffvk_gl::points::LOWER_LEFT), false),
    );
}

/// One step of a state sequence.
type Step<'a> = &'a dyn Fn(&mut dyn Gl);

/// After a step: glGetError, POINT_SPRITE and POINT_SMOOTH enables, point values as floats
/// and integers.
type Seen = (u32, [bool; 2], Vec<f32>, Vec<i32>);

fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<Seen> {
    use ffvk_gl::points::*;
    let pnames = [
        gl::POINT_SIZE,
        POINT_SIZE_MIN,
        POINT_SIZE_MAX,
        POINT_FADE_THRESHOLD_SIZE,
        POINT_DISTANCE_ATTENUATION,
        POINT_SPRITE_COORD_ORIGIN,
        gl::ALIASED_POINT_SIZE_RANGE,
        gl::SMOOTH_POINT_SIZE_RANGE,
        gl::POINT_SIZE_GRANULARITY,
    ];
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let e = g.get_error();
        let on = [g.is_enabled(POINT_SPRITE), g.is_enabled(gl::POINT_SMOOTH)];
        let f: Vec<f32> = pnames.iter().flat_map(|&p| g.get_float_v(p)).collect();
        let i: Vec<i32> = pnames.iter().flat_map(|&p| g.get_integer_v(p)).collect();
        out.push((e, on, f, i));
    }
    out
}

#[test]
fn point_state_and_errors_equal_llvmpipe() {
    use ffvk_gl::points::*;
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.point_size(4.5),
        &|g| g.point_size(0.0),
        &|g| g.point_parameter_f(POINT_SIZE_MIN, 2.5),
        &|g| g.point_parameter_f(POINT_SIZE_MIN, -1.0),
        &|g| g.point_parameter_f(POINT_SIZE_MAX, 30.0),
        &|g| g.point_parameter_i(POINT_SIZE_MAX, 17),
        &|g| g.point_parameter_f(POINT_FADE_THRESHOLD_SIZE, 3.0),
        &|g| g.point_parameter_f(POINT_FADE_THRESHOLD_SIZE, -3.0),
        &|g| g.point_parameter_fv(POINT_DISTANCE_ATTENUATION, &[0.5, 0.25, 0.125]),
        &|g| g.point_parameter_iv(POINT_DISTANCE_ATTENUATION, &[2, 1, 0]),
        &|g| g.point_parameter_i(POINT_SPRITE_COORD_ORIGIN, LOWER_LEFT as i32),
        &|g| g.point_parameter_i(POINT_SPRITE_COORD_ORIGIN, gl::LINEAR as i32),
        &|g| g.point_parameter_f(POINT_SPRITE_COORD_ORIGIN, UPPER_LEFT as f32),
        &|g| g.point_parameter_f(gl::POINT_SIZE, 1.0),
        &|g| g.point_parameter_f(POINT_DISTANCE_ATTENUATION, 1.0),
        &|g| g.enable(POINT_SPRITE),
        &|g| g.enable(gl::POINT_SMOOTH),
        &|g| g.tex_env_i(POINT_SPRITE, COORD_REPLACE, 1),
        &|g| g.tex_env_i(POINT_SPRITE, COORD_REPLACE, 7),
        &|g| g.tex_env_i(POINT_SPRITE, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32),
        &|g| g.push_attrib(gl::POINT_BIT),
        &|g| {
            g.point_size(9.0);
            g.point_parameter_f(POINT_SIZE_MIN, 5.0);
            g.point_parameter_i(POINT_SPRITE_COORD_ORIGIN, LOWER_LEFT as i32);
            g.disable(POINT_SPRITE);
            g.disable(gl::POINT_SMOOTH);
        },
        &|g| g.pop_attrib(),
        &|g| g.push_attrib(gl::ENABLE_BIT),
        &|g| {
            g.disable(POINT_SPRITE);
            g.point_parameter_f(POINT_SIZE_MAX, 8.0);
        },
        &|g| g.pop_attrib(),
        &|g| {
            // Compiled, not executed: errors come when the list runs.
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.point_parameter_f(POINT_SIZE_MIN, -2.0);
            g.point_parameter_f(POINT_FADE_THRESHOLD_SIZE, 6.0);
            g.end_list();
        },
        &|g| g.call_list(1),
        &|g| {
            g.begin(gl::POINTS);
            g.point_parameter_f(POINT_SIZE_MIN, 1.0);
            g.end();
        },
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
            "step {i}: ffvk (error, [SPRITE, SMOOTH], floats, ints) {a:?}\n  llvmpipe {b:?}"
        );
    }
}
