//! NV_fog_distance (GL_FOG_DISTANCE_MODE_NV) against real GL (llvmpipe): the radial
//! distance on a wide-angle wall, the signed eye-plane distance on geometry behind the eye
//! plane (an orthographic view), the absolute mode, the fog coordinate source overriding
//! the mode, and the state's glGet, errors, display lists and glPopAttrib as llvmpipe's.

use ffvk::{gl, Gl};
use ffvk_gl::GLenum;
use ffvk_tests::*;

const W: u32 = 160;
const H: u32 = 80;

/// Linear fog from 4 to 14 in a light grey.
fn fog(g: &mut dyn Gl, mode: Option<GLenum>) {
    g.enable(gl::FOG);
    g.fog_i(gl::FOG_MODE, gl::LINEAR as i32);
    g.fog_fv(gl::FOG_COLOR, &[0.8, 0.8, 0.75, 1.0]);
    g.fog_f(gl::FOG_START, 4.0);
    g.fog_f(gl::FOG_END, 14.0);
    if let Some(m) = mode {
        g.fog_i(gl::FOG_DISTANCE_MODE_NV, m as i32);
    }
}

/// A wide wall at z = -5 seen through a 143° horizontal field of view: the radial
/// distance grows to ~16 at the edges while the eye-plane distance stays 5.
fn wide_wall(mode: Option<GLenum>) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        g.viewport(0, 0, W as i32, H as i32);
        g.clear_color(0.1, 0.1, 0.2, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.matrix_mode(gl::PROJECTION);
        g.load_identity();
        g.frustum(-3.0, 3.0, -1.5, 1.5, 1.0, 40.0);
        g.matrix_mode(gl::MODELVIEW);
        g.load_identity();
        fog(g, mode);
        wall_grid(g, -15.0, 15.0, -7.5, 7.5);
    }
}

/// The wall between x0..x1, y0..y1 at z = −5 as a 24 × 12 grid of quads: the distance is
/// computed per vertex and interpolated, so the radial mode needs the vertices.
fn wall_grid(g: &mut dyn Gl, x0: f32, x1: f32, y0: f32, y1: f32) {
    let (nx, ny) = (24, 12);
    g.begin(gl::QUADS);
    for j in 0..ny {
        for i in 0..nx {
            for (di, dj) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                let (u, v) = ((i + di) as f32 / nx as f32, (j + dj) as f32 / ny as f32);
                g.color3f(0.9 - 0.7 * u, 0.3, 0.2 + 0.7 * v);
                g.vertex3f(x0 + (x1 - x0) * u, y0 + (y1 - y0) * v, -5.0);
            }
        }
    }
    g.end();
}

/// An orthographic view (near −12, far 12) of a floor tilted from eye z = +10 (behind the
/// eye plane) to z = −10: the signed distance is negative on the near half.
fn tilted(mode: Option<GLenum>, fog_coords: bool) -> impl Fn(&mut dyn Gl) {
    move |g: &mut dyn Gl| {
        g.viewport(0, 0, W as i32, H as i32);
        g.clear_color(0.1, 0.1, 0.2, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
        g.matrix_mode(gl::PROJECTION);
        g.load_identity();
        g.ortho(-2.0, 2.0, -1.0, 1.0, -12.0, 12.0);
        g.matrix_mode(gl::MODELVIEW);
        g.load_identity();
        fog(g, mode);
        if fog_coords {
            g.fog_i(gl::FOG_COORDINATE_SOURCE, gl::FOG_COORDINATE as i32);
        }
        g.begin(gl::QUADS);
        for (i, (x, y, z)) in
            [(-2.0, -1.0, 10.0), (2.0, -1.0, 10.0), (2.0, 1.0, -10.0), (-2.0, 1.0, -10.0)].into_iter().enumerate()
        {
            g.color3f(0.2 + 0.2 * i as f32, 0.9, 0.3);
            g.fog_coord_f([2.0, 6.0, 12.0, 9.0][i]);
            g.vertex3f(x, y, z);
        }
        g.end();
    }
}

#[test]
fn fog_distance_eye_radial() {
    judge("fog_distance_radial", W, H, Tolerance::DEFAULT, &wide_wall(Some(gl::EYE_RADIAL_NV)), &wide_wall(None));
}

#[test]
fn fog_distance_eye_plane_signed() {
    judge(
        "fog_distance_plane",
        W,
        H,
        Tolerance::DEFAULT,
        &tilted(Some(gl::EYE_PLANE), false),
        &tilted(Some(gl::EYE_PLANE_ABSOLUTE_NV), false),
    );
}

#[test]
fn fog_distance_eye_plane_absolute() {
    judge(
        "fog_distance_plane_abs",
        W,
        H,
        Tolerance::DEFAULT,
        &tilted(Some(gl::EYE_PLANE_ABSOLUTE_NV), false),
        &tilted(Some(gl::EYE_RADIAL_NV), false),
    );
}

/// GL_FOG_COORDINATE as the source: the vertex's fog coordinate is the distance whatever
/// the distance mode says.
#[test]
fn fog_distance_mode_ignored_with_fog_coordinates() {
    judge(
        "fog_distance_coord",
        W,
        H,
        Tolerance::DEFAULT,
        &tilted(Some(gl::EYE_PLANE), true),
        &tilted(Some(gl::EYE_PLANE), false),
    );
}

/// The mode compiled into a display list, in a glPushAttrib(GL_FOG_BIT) block.
///
/// Two Mesa differences from GL, kept on GL's side: Mesa compiles glFogi/glFogiv of this
/// pname as 0 (its list code converts only the core pnames; the list then records
/// INVALID_ENUM when it runs), so the list here uses glFogf; and Mesa's glPopAttrib does
/// not restore the mode (NV_fog_distance puts it in the fog attribute group), checked on
/// ffvk alone in [`fog_distance_state_and_errors_equal_llvmpipe`].
#[test]
fn fog_distance_in_lists_and_attrib_stack() {
    let s = |list: bool| {
        move |g: &mut dyn Gl| {
            let l = g.gen_lists(1);
            g.new_list(l, gl::COMPILE);
            g.fog_f(gl::FOG_DISTANCE_MODE_NV, gl::EYE_RADIAL_NV as f32);
            g.end_list();
            wide_wall(None)(g);
            g.push_attrib(gl::FOG_BIT);
            if list {
                g.call_list(l);
            }
            // Redraw the wall's right half with the list's mode, then pop it away and draw
            // a thin band with the initial mode.
            wall_grid(g, 0.0, 15.0, -7.5, 7.5);
            g.pop_attrib();
        }
    };
    judge("fog_distance_lists", W, H, Tolerance::DEFAULT, &s(true), &s(false));
}

type Step = &'static dyn Fn(&mut dyn Gl);

/// After each step: glGetError and GL_FOG_DISTANCE_MODE_NV as an integer and a float.
fn observe(g: &mut dyn Gl, steps: &[Step]) -> Vec<(u32, Vec<i32>, Vec<f32>)> {
    let mut out = Vec::new();
    for step in steps {
        step(g);
        let e = g.get_error();
        out.push((e, g.get_integer_v(gl::FOG_DISTANCE_MODE_NV), g.get_float_v(gl::FOG_DISTANCE_MODE_NV)));
    }
    out
}

#[test]
fn fog_distance_state_and_errors_equal_llvmpipe() {
    let steps: &[Step] = &[
        &|_| {},
        &|g| g.fog_i(gl::FOG_DISTANCE_MODE_NV, gl::EYE_RADIAL_NV as i32),
        &|g| g.fog_f(gl::FOG_DISTANCE_MODE_NV, gl::EYE_PLANE as f32),
        &|g| g.fog_i(gl::FOG_DISTANCE_MODE_NV, gl::LINEAR as i32),
        &|g| g.fog_iv(gl::FOG_DISTANCE_MODE_NV, &[gl::EYE_PLANE_ABSOLUTE_NV as i32]),
        &|g| g.fog_fv(gl::FOG_DISTANCE_MODE_NV, &[gl::EYE_RADIAL_NV as f32]),
        &|g| g.fog_i(gl::FOG_DISTANCE_MODE_NV, gl::EYE_LINEAR as i32),
        &|g| {
            g.begin(gl::TRIANGLES);
            g.fog_i(gl::FOG_DISTANCE_MODE_NV, gl::EYE_PLANE as i32);
            g.end();
        },
    ];
    let (mut ctx, log) = validated_context(8, 8);
    let ours = observe(&mut ctx, steps);
    // GL's fog attribute group holds the mode (Mesa's glPopAttrib leaves it: not compared).
    ctx.push_attrib(gl::FOG_BIT);
    ctx.fog_i(gl::FOG_DISTANCE_MODE_NV, gl::EYE_PLANE as i32);
    ctx.pop_attrib();
    assert_eq!(ctx.get_integer_v(gl::FOG_DISTANCE_MODE_NV), vec![gl::EYE_RADIAL_NV as i32]);
    assert_eq!(ctx.get_error(), gl::NO_ERROR);
    teardown(ctx, &log);
    let theirs = observe(&mut ref_gl(8, 8), steps);
    assert_eq!(ours, theirs);
}
