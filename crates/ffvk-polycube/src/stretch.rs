//! Stretch-aware relaxation of the per-vertex 3D texture coordinates: lowers the Sander L2
//! stretch of the *true* map — each triangle split into 4, every corner sent through the
//! look-up, as `examples/polycube_compare.rs` scores it — by per-vertex moves with a line
//! search that rejects any move adding a flipped sub-triangle or a triangle out of band.
//!
//! Why this objective: per sub-triangle the map from the mesh triangle to its image on the
//! polycube has singular values σ₁, σ₂; the scored L2² is `D / A` with the Dirichlet energy
//! `D = Σ a₃ (σ₁² + σ₂²) / 2` and the mapped area `A = Σ a_map` (a uniform scale scores 1).
//! A move lowers `D / A` to first order exactly when it lowers `D − r·A` with `r` the
//! current `D / A`, so each vertex minimizes that over its incident triangles. The move's
//! direction is the cotangent-weighted mean of the neighbours' coordinates (the minimizer
//! of the Dirichlet energy of the linear map before projection), re-projected onto the
//! surface; the true energy then decides (steps 1, ½, ¼ of the way).

use crate::build::{check_indices, BAND};
use crate::error::PolycubeError;
use crate::polycube::Polycube;
use glam::Vec3;

/// What [`relax_stretch`] did. L2 values are the normalized true-map L2 over all
/// sub-triangles that hit the surface.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StretchReport {
    /// Accepted moves over all iterations.
    pub moves: usize,
    /// True-map L2 before and after.
    pub l2_before: f64,
    /// See `l2_before`.
    pub l2_after: f64,
    /// Sub-triangles facing against their mesh triangle, before and after.
    pub flips_before: usize,
    /// See `flips_before`.
    pub flips_after: usize,
    /// Triangles out of band before and after.
    pub outside_before: usize,
    /// See `outside_before`.
    pub outside_after: usize,
}

/// The true map of one triangle: 4 sub-triangles scored through the look-up.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct TriangleMap {
    /// Σ a₃ (σ₁² + σ₂²) / 2 over the sub-triangles.
    dirichlet: f64,
    /// Σ mapped area.
    area: f64,
    /// Sub-triangles facing against the mesh triangle (or missing the surface).
    flips: usize,
    /// Whether the interpolated coordinate leaves the band (centroid or an edge midpoint
    /// farther than [`BAND`], as `build::triangle_band_distance`).
    outside: bool,
}

impl TriangleMap {
    fn eval(pc: &Polycube, p: [Vec3; 3], tc: [Vec3; 3]) -> TriangleMap {
        let mid = |i: usize, j: usize| (tc[i] + tc[j]) * 0.5;
        let pts = [tc[0], tc[1], tc[2], mid(0, 1), mid(1, 2), mid(2, 0), (tc[0] + tc[1] + tc[2]) / 3.0];
        let hits = pts.map(|c| pc.project(c));
        let outside = hits[3..].iter().any(|h| h.is_none_or(|h| h.distance > BAND));
        let pm = |i: usize, j: usize| (p[i] + p[j]) * 0.5;
        let mp = [p[0], p[1], p[2], pm(0, 1), pm(1, 2), pm(2, 0)];
        let normal = (p[1] - p[0]).cross(p[2] - p[0]);
        let mut m = TriangleMap { outside, ..TriangleMap::default() };
        for s in [[0, 3, 5], [3, 1, 4], [5, 4, 2], [3, 4, 5]] {
            let q = s.map(|i| hits[i].map(|h| h.surface));
            let [Some(q0), Some(q1), Some(q2)] = q else {
                m.flips += 1;
                continue;
            };
            let sp = s.map(|i| mp[i]);
            let (d, a, flipped) = sub_triangle(sp, [q0, q1, q2], normal);
            m.dirichlet += d;
            m.area += a;
            m.flips += usize::from(flipped);
        }
        m
    }

    /// `D − r·A`, the local objective (see the module comment).
    fn objective(&self, r: f64) -> f64 {
        self.dirichlet - r * self.area
    }
}

/// (a₃ (σ₁² + σ₂²) / 2, mapped area, flipped) of the linear map from mesh triangle `p` to
/// `q`; flipped when `q` faces against `normal`.
fn sub_triangle(p: [Vec3; 3], q: [Vec3; 3], normal: Vec3) -> (f64, f64, bool) {
    let (e1, e2) = (p[1] - p[0], p[2] - p[0]);
    let cross = e1.cross(e2);
    let a3 = 0.5 * cross.length() as f64;
    let cq = (q[1] - q[0]).cross(q[2] - q[0]);
    let am = 0.5 * cq.length() as f64;
    if a3 < 1e-12 {
        return (0.0, am, cq.dot(normal) <= 0.0);
    }
    // Local frame of the mesh triangle; the columns d q / d u, d q / d v of the Jacobian.
    let x = e1.normalize();
    let y = cross.cross(x).normalize();
    let (u1, u2, v2) = (e1.dot(x), e2.dot(x), e2.dot(y));
    let du = (q[1] - q[0]) / u1;
    let dv = ((q[2] - q[0]) - du * u2) / v2;
    // σ₁² + σ₂² = trace(Jᵀ J).
    let trace = (du.length_squared() + dv.length_squared()) as f64;
    (a3 * trace / 2.0, am, cq.dot(normal) <= 0.0)
}

/// Cotangent of the angle at `a` in triangle (a, b, c), clamped to ≥ 0 (obtuse angles
/// would give negative weights, and the weighted mean would leave the neighbours' hull).
fn cot(a: Vec3, b: Vec3, c: Vec3) -> f32 {
    let (u, v) = (b - a, c - a);
    let s = u.cross(v).length();
    if s < 1e-12 {
        return 0.0;
    }
    (u.dot(v) / s).max(0.0)
}

/// `iterations` sweeps of stretch-aware relaxation of `texcoords` (which should lie on the
/// surface, as `build` and `relax::relax` leave them) over the mesh `positions`/`triangles`.
pub fn relax_stretch(
    pc: &Polycube,
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    texcoords: &mut [Vec3],
    iterations: usize,
) -> Result<StretchReport, PolycubeError> {
    let n = texcoords.len();
    check_indices(n.min(positions.len()), triangles)?;
    let mut incident: Vec<Vec<usize>> = vec![Vec::new(); n];
    // Cotangent weights per directed vertex pair (vertex, neighbour, weight).
    let mut weights: Vec<Vec<(u32, f32)>> = vec![Vec::new(); n];
    for (ti, t) in triangles.iter().enumerate() {
        let p = t.map(|i| positions[i as usize]);
        for k in 0..3 {
            let (i, j, o) = (k, (k + 1) % 3, (k + 2) % 3);
            incident[t[k] as usize].push(ti);
            // The angle opposite edge (i, j) weighs that edge.
            let w = 0.5 * cot(p[o], p[i], p[j]);
            for (a, b) in [(t[i], t[j]), (t[j], t[i])] {
                let list = &mut weights[a as usize];
                match list.iter_mut().find(|(u, _)| *u == b) {
                    Some(e) => e.1 += w,
                    None => list.push((b, w)),
                }
            }
        }
    }
    let eval = |tcs: &[Vec3], ti: usize| {
        let t = triangles[ti];
        TriangleMap::eval(pc, t.map(|i| positions[i as usize]), t.map(|i| tcs[i as usize]))
    };
    let mut maps: Vec<TriangleMap> = (0..triangles.len()).map(|ti| eval(texcoords, ti)).collect();
    let totals = |maps: &[TriangleMap]| {
        let (d, a) = maps.iter().fold((0.0, 0.0), |(d, a), m| (d + m.dirichlet, a + m.area));
        // Normalized L2: sqrt(D / area₃) / sqrt(A / area₃) = sqrt(D / A).
        let l2 = if a > 0.0 { (d / a).sqrt() } else { 0.0 };
        let flips = maps.iter().map(|m| m.flips).sum::<usize>();
        let outside = maps.iter().filter(|m| m.outside).count();
        (l2, flips, outside)
    };
    let (l2_before, flips_before, outside_before) = totals(&maps);
    let mut moves = 0;
    let mut scratch: Vec<TriangleMap> = Vec::new();
    for _ in 0..iterations {
        let (l2, _, _) = totals(&maps);
        let r = l2 * l2;
        for v in 0..n {
            let wsum: f32 = weights[v].iter().map(|e| e.1).sum();
            if weights[v].is_empty() || wsum <= 1e-12 {
                continue;
            }
            let target = weights[v].iter().map(|&(u, w)| texcoords[u as usize] * w).sum::<Vec3>() / wsum;
            let old = texcoords[v];
            let before = incident[v].iter().fold((0.0, 0usize, 0usize), |(e, f, o), &ti| {
                let m = &maps[ti];
                (e + m.objective(r), f + m.flips, o + usize::from(m.outside))
            });
            for step in [1.0, 0.5, 0.25] {
                let Some(h) = pc.project(old.lerp(target, step)) else { continue };
                if h.distance > BAND || h.surface.distance(old) < 1e-7 {
                    continue;
                }
                texcoords[v] = h.surface;
                scratch.clear();
                scratch.extend(incident[v].iter().map(|&ti| eval(texcoords, ti)));
                let after = scratch.iter().fold((0.0, 0usize, 0usize), |(e, f, o), m| {
                    (e + m.objective(r), f + m.flips, o + usize::from(m.outside))
                });
                let better = after.1 < before.1 || after.0 < before.0 - 1e-12;
                if after.2 <= before.2 && after.1 <= before.1 && better {
                    for (&ti, m) in incident[v].iter().zip(&scratch) {
                        maps[ti] = *m;
                    }
                    moves += 1;
                    break;
                }
                texcoords[v] = old;
            }
        }
    }
    let (l2_after, flips_after, outside_after) = totals(&maps);
    Ok(StretchReport { moves, l2_before, l2_after, flips_before, flips_after, outside_before, outside_after })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::build::{build, BuildOptions};
    use crate::shapes::{sphere, torus};

    #[test]
    fn stretch_relaxation_lowers_l2_and_adds_no_flips() {
        for (m, cells) in [(sphere(1.0, 16, 24), 5), (torus(1.0, 0.4, 32, 16), 5)] {
            let fit = build(&m.positions, &m.triangles, &BuildOptions { cells }).unwrap();
            let mut tcs = fit.texcoords.clone();
            crate::relax::relax(&fit.polycube, &m.positions, &m.triangles, &mut tcs, 3, 0.5).unwrap();
            let r = relax_stretch(&fit.polycube, &m.positions, &m.triangles, &mut tcs, 3).unwrap();
            assert!(r.moves > 0, "{r:?}");
            assert!(r.l2_after < r.l2_before, "{r:?}");
            assert!(r.flips_after <= r.flips_before, "{r:?}");
            assert!(r.outside_after <= r.outside_before, "{r:?}");
            for tc in tcs {
                let h = fit.polycube.project(tc).expect("on the surface");
                assert!(h.surface.distance(tc) < 1e-3);
            }
        }
    }
}
