//! Environment-map tools written against [`Gl`], so they run on ffvk and on real GL alike:
//! sphere maps and dual-paraboloid maps generated *from a cube map* on the GPU (the slides
//! call sphere maps "hard to generate by computer"), the fixed-function dual-paraboloid
//! look-up (two units, REFLECTION_MAP, texture matrix, projective q), and the sampling
//! uniformity of cube, sphere and paraboloid maps.
//!
//! Generation draws a finely tessellated square whose vertices carry, as cube-map texture
//! coordinates, the direction each map texel stands for; the cube look-up happens per
//! fragment, so only the direction is interpolated. Copy the result into a texture with
//! glCopyTexImage2D.

use glam::{Mat4, Vec3};

use crate::consts as gl;
use crate::Gl;

/// Direction stored at sphere-map coordinates (s, t) ∈ [0,1]² (GL 2.1 §2.11.4 inverted);
/// outside the unit disc the rim direction (0, 0, −1) is returned.
pub fn sphere_map_direction(s: f32, t: f32) -> Vec3 {
    let (x, y) = (2.0 * s - 1.0, 2.0 * t - 1.0);
    let rho2 = (x * x + y * y).min(1.0);
    let k = 2.0 * (1.0 - rho2).max(0.0).sqrt();
    let scale = if x * x + y * y > 1.0 { 1.0 / (x * x + y * y).sqrt() } else { 1.0 };
    Vec3::new(k * x * scale, k * y * scale, 1.0 - 2.0 * rho2)
}

/// Direction stored at paraboloid coordinates (s, t), in the convention of the
/// fixed-function construction ([`dual_paraboloid_matrix`]): the *front* map holds the
/// hemisphere Rz ≤ 0 (the view direction in eye space), the *back* map Rz ≥ 0 with t
/// mirrored. `None` outside the unit disc.
pub fn paraboloid_direction(s: f32, t: f32, front: bool) -> Option<Vec3> {
    let (x, y) = (2.0 * s - 1.0, 2.0 * t - 1.0);
    let r2 = x * x + y * y;
    if r2 > 1.0 {
        return None;
    }
    let k = 1.0 / (1.0 + r2);
    Some(if front { Vec3::new(2.0 * x, 2.0 * y, -(1.0 - r2)) * k } else { Vec3::new(2.0 * x, -2.0 * y, 1.0 - r2) * k })
}

/// The paraboloid look-up coordinates of direction `r` (inverse of [`paraboloid_direction`]).
pub fn paraboloid_coords(r: Vec3, front: bool) -> (f32, f32) {
    if front {
        (r.x / (2.0 * (1.0 - r.z)) + 0.5, r.y / (2.0 * (1.0 - r.z)) + 0.5)
    } else {
        (r.x / (2.0 * (1.0 + r.z)) + 0.5, -r.y / (2.0 * (1.0 + r.z)) + 0.5)
    }
}

fn ortho_unit(g: &mut dyn Gl) {
    g.matrix_mode(gl::PROJECTION);
    g.push_matrix();
    g.load_identity();
    g.ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    g.matrix_mode(gl::MODELVIEW);
    g.push_matrix();
    g.load_identity();
}

fn restore(g: &mut dyn Gl) {
    g.matrix_mode(gl::PROJECTION);
    g.pop_matrix();
    g.matrix_mode(gl::MODELVIEW);
    g.pop_matrix();
}

/// Draws a `grid`×`grid` map over the current viewport, each vertex looking up `dir(s,t)`
/// (alpha 0 where `dir` is None) in `cube` with REPLACE-like MODULATE by white.
fn draw_from_cube(g: &mut dyn Gl, cube: u32, grid: u32, dir: &dyn Fn(f32, f32) -> (Vec3, f32)) {
    ortho_unit(g);
    g.bind_texture(gl::TEXTURE_CUBE_MAP, cube);
    g.enable(gl::TEXTURE_CUBE_MAP);
    g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
    let n = grid.max(1);
    for j in 0..n {
        g.begin(gl::QUAD_STRIP);
        for i in 0..=n {
            for jj in [j, j + 1] {
                let (s, t) = (i as f32 / n as f32, jj as f32 / n as f32);
                let (d, a) = dir(s, t);
                g.color4f(1.0, 1.0, 1.0, a);
                g.tex_coord3f(d.x, d.y, d.z);
                g.vertex2f(s, t);
            }
        }
        g.end();
    }
    g.disable(gl::TEXTURE_CUBE_MAP);
    restore(g);
}

/// Renders the sphere map of the (eye-space, view along −z) environment in `cube` into
/// the current viewport.
pub fn draw_sphere_map_from_cube(g: &mut dyn Gl, cube: u32, grid: u32) {
    draw_from_cube(g, cube, grid, &|s, t| (sphere_map_direction(s, t), 1.0));
}

/// Renders the front or back paraboloid map of `cube` into the current viewport; alpha is
/// 1 inside the disc and 0 outside (the mask the two-unit look-up relies on).
pub fn draw_paraboloid_from_cube(g: &mut dyn Gl, cube: u32, front: bool, grid: u32) {
    draw_from_cube(g, cube, grid, &|s, t| match paraboloid_direction(s, t, front) {
        Some(d) => (d, 1.0),
        None => {
            // Beyond the rim: the rim direction, masked out.
            let (x, y) = (2.0 * s - 1.0, 2.0 * t - 1.0);
            let l = (x * x + y * y).sqrt();
            (Vec3::new(x / l, if front { y / l } else { -y / l }, 0.0), 0.0)
        }
    });
}

/// The texture matrix A·P·S of the dual-paraboloid look-up (SIGGRAPH '99/'00 advanced
/// OpenGL course notes): S = diff(d) gives d − R, P copies z into q, A maps [−1,1] to
/// [0,1]. Multiply by the inverse of the modelview's linear part for world-fixed maps.
pub fn dual_paraboloid_matrix(front: bool) -> Mat4 {
    let map = Mat4::from_cols_array(&[0.5, 0.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.5, 0.5, 0.0, 1.0]);
    let project =
        Mat4::from_cols_array(&[1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    let diff = if front {
        Mat4::from_cols_array(&[-1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0, 1.0])
    } else {
        Mat4::from_cols_array(&[1.0, 0.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0])
    };
    // Each map's q reaches 0 at the other hemisphere's pole, where the projected
    // coordinates blow up (GL leaves q ≤ 0 undefined; llvmpipe and lavapipe return
    // garbage that survives the DECAL blend). Offsetting q by δ keeps the far side finite
    // — it lands on the border, alpha 0 — and moves a look-up by at most δ/2 in s, t
    // (a quarter texel at 128²).
    let mut pd = project * diff;
    pd.w_axis.w += if front { -DP_Q_OFFSET } else { DP_Q_OFFSET };
    map * pd
}

/// The q offset δ of [`dual_paraboloid_matrix`].
pub const DP_Q_OFFSET: f32 = 1.0 / 256.0;

/// Sets texture units 0 (front) and 1 (back) up for the one-pass dual-paraboloid look-up:
/// REFLECTION_MAP on s, t, r, q = 1, the texture matrix of each map, unit 0 REPLACE and
/// unit 1 DECAL so the back map covers exactly where its disc mask (alpha) is 1.
/// `eye_to_world` is the inverse of the modelview's linear part (identity: eye-space maps).
pub fn setup_dual_paraboloid(g: &mut dyn Gl, front: u32, back: u32, eye_to_world: Mat4) {
    for (unit, (tex, is_front)) in [(front, true), (back, false)].into_iter().enumerate() {
        g.active_texture(gl::TEXTURE0 + unit as u32);
        g.bind_texture(gl::TEXTURE_2D, tex);
        g.enable(gl::TEXTURE_2D);
        for c in [gl::S, gl::T, gl::R] {
            g.tex_gen_i(c, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
            g.enable(gl::TEXTURE_GEN_S + (c - gl::S));
        }
        // q passes through as 1 (the current texture coordinate's q).
        g.disable(gl::TEXTURE_GEN_Q);
        let env = if unit == 0 { gl::REPLACE } else { gl::DECAL };
        g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, env as i32);
        g.matrix_mode(gl::TEXTURE);
        g.load_matrix_f(&(dual_paraboloid_matrix(is_front) * eye_to_world).to_cols_array());
        g.matrix_mode(gl::MODELVIEW);
    }
    g.active_texture(gl::TEXTURE0);
}

/// Undoes [`setup_dual_paraboloid`].
pub fn teardown_dual_paraboloid(g: &mut dyn Gl) {
    for unit in [1u32, 0] {
        g.active_texture(gl::TEXTURE0 + unit);
        g.disable(gl::TEXTURE_2D);
        for c in 0..3 {
            g.disable(gl::TEXTURE_GEN_S + c);
        }
        g.matrix_mode(gl::TEXTURE);
        g.load_identity();
        g.matrix_mode(gl::MODELVIEW);
    }
}

/// Which parametrisation a uniformity measurement is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MapKind {
    /// Six faces of n×n.
    Cube,
    /// One n×n sphere map (disc only).
    Sphere,
    /// Two n×n paraboloid maps (discs only).
    DualParaboloid,
}

/// How a map samples the sphere of directions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplingStats {
    /// Fewest texels per steradian over the texels the map uses.
    pub min_texels_per_sr: f64,
    /// Most texels per steradian.
    pub max_texels_per_sr: f64,
    /// Largest ratio of a texel's two side lengths on the sphere (shape distortion).
    pub max_anisotropy: f64,
}

/// Sampling of maps of n×n texels per image (per face for cubes, per disc for the others),
/// from each texel's corner directions: solid angle as two spherical triangles
/// (Van Oosterom–Strackee), anisotropy as the ratio of its side arcs.
pub fn sampling_stats(kind: MapKind, n: u32) -> SamplingStats {
    let dir = |s: f64, t: f64| -> Option<glam::DVec3> {
        let (x, y) = (2.0 * s - 1.0, 2.0 * t - 1.0);
        let r2 = x * x + y * y;
        match kind {
            MapKind::Cube => Some(glam::DVec3::new(x, y, 1.0).normalize()),
            MapKind::Sphere => (r2 <= 1.0).then(|| {
                let k = 2.0 * (1.0 - r2).sqrt();
                glam::DVec3::new(k * x, k * y, 1.0 - 2.0 * r2)
            }),
            MapKind::DualParaboloid => (r2 <= 1.0).then(|| glam::DVec3::new(2.0 * x, 2.0 * y, 1.0 - r2) / (1.0 + r2)),
        }
    };
    let tri = |p: glam::DVec3, q: glam::DVec3, r: glam::DVec3| {
        let num = p.dot(q.cross(r)).abs();
        let den = 1.0 + p.dot(q) + q.dot(r) + r.dot(p);
        2.0 * num.atan2(den)
    };
    let mut out = SamplingStats { min_texels_per_sr: f64::INFINITY, max_texels_per_sr: 0.0, max_anisotropy: 1.0 };
    let h = 1.0 / n as f64;
    for j in 0..n {
        for i in 0..n {
            let (s, t) = (i as f64 * h, j as f64 * h);
            let [Some(a), Some(b), Some(c), Some(d)] = [dir(s, t), dir(s + h, t), dir(s + h, t + h), dir(s, t + h)]
            else {
                continue;
            };
            let omega = tri(a, b, c) + tri(a, c, d);
            if omega <= 0.0 {
                continue;
            }
            out.min_texels_per_sr = out.min_texels_per_sr.min(1.0 / omega);
            out.max_texels_per_sr = out.max_texels_per_sr.max(1.0 / omega);
            let (u, v) = (a.angle_between(b).max(1e-12), a.angle_between(d).max(1e-12));
            out.max_anisotropy = out.max_anisotropy.max(u.max(v) / u.min(v));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sphere_map_inverse_round_trips() {
        for (s, t) in [(0.5, 0.5), (0.3, 0.6), (0.9, 0.5), (0.5, 0.1)] {
            let r = sphere_map_direction(s, t);
            let m = 2.0 * (r.x * r.x + r.y * r.y + (r.z + 1.0) * (r.z + 1.0)).sqrt();
            assert!((r.x / m + 0.5 - s).abs() < 1e-5 && (r.y / m + 0.5 - t).abs() < 1e-5, "{s},{t} -> {r}");
            assert!((r.length() - 1.0).abs() < 1e-5);
        }
    }

    #[test]
    fn paraboloid_inverse_round_trips_and_matches_the_texture_matrix() {
        for front in [true, false] {
            for (s, t) in [(0.5, 0.5), (0.2, 0.7), (0.8, 0.4)] {
                let r = paraboloid_direction(s, t, front).unwrap();
                let (s2, t2) = paraboloid_coords(r, front);
                assert!((s - s2).abs() < 1e-5 && (t - t2).abs() < 1e-5);
                // The fixed-function construction: texture matrix on (R, 1), then divide by q.
                let v = dual_paraboloid_matrix(front) * r.extend(1.0);
                let tol = DP_Q_OFFSET;
                assert!((v.x / v.w - s).abs() < tol && (v.y / v.w - t).abs() < tol, "front {front}: {v}");
            }
        }
    }

    #[test]
    fn uniformity_of_the_three_maps() {
        let ratio = |s: SamplingStats| s.max_texels_per_sr / s.min_texels_per_sr;
        // Cube: face centre vs corner differ by (1+1+1)^(3/2) = 5.196 in the limit.
        let c = sampling_stats(MapKind::Cube, 64);
        assert!((ratio(c) - 5.196).abs() < 0.3, "{c:?}");
        assert!(c.max_anisotropy < 1.6, "{c:?}");
        // Paraboloid: conformal, density varies by (1+1)^2 = 4 from centre to rim.
        let p = sampling_stats(MapKind::DualParaboloid, 64);
        assert!((ratio(p) - 4.0).abs() < 0.3, "{p:?}");
        assert!(p.max_anisotropy < 1.2, "{p:?}");
        // Sphere map: equal-area (dω = 4 dA), but texels at the rim are stretched thin.
        let s = sampling_stats(MapKind::Sphere, 64);
        assert!(ratio(s) < 1.5, "{s:?}");
        assert!(s.max_anisotropy > 5.0, "{s:?}");
    }
}
