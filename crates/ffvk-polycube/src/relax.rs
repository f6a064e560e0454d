//! Relaxation of the per-vertex 3D texture coordinates: each coordinate moves towards the
//! mean of its neighbours' and is projected back onto the polycube surface, accepted only
//! when no incident triangle flips and none leaves the continuity band that was in it.

use crate::build::{check_indices, triangle_band_distance, BAND};
use crate::error::PolycubeError;
use crate::polycube::Polycube;
use glam::Vec3;

/// What [`relax`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RelaxReport {
    /// Accepted moves over all iterations.
    pub moves: usize,
    /// Triangles out of band before and after.
    pub outside_before: usize,
    /// See `outside_before`.
    pub outside_after: usize,
    /// Triangles whose coordinate triangle faces against the mesh triangle, before / after.
    pub flipped_before: usize,
    /// See `flipped_before`.
    pub flipped_after: usize,
}

/// Whether the coordinate triangle of `t` faces like the mesh triangle (positive dot
/// product of their normals; degenerate counts as flipped).
fn faces_right(positions: &[Vec3], texcoords: &[Vec3], t: [u32; 3]) -> bool {
    let [a, b, c] = t.map(|i| positions[i as usize]);
    let [p, q, r] = t.map(|i| texcoords[i as usize]);
    (b - a).cross(c - a).dot((q - p).cross(r - p)) > 0.0
}

/// `iterations` rounds of damped Laplacian relaxation (step `weight` in 0..=1) of
/// `texcoords` on the polycube surface.
pub fn relax(
    pc: &Polycube,
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    texcoords: &mut [Vec3],
    iterations: usize,
    weight: f32,
) -> Result<RelaxReport, PolycubeError> {
    let n = texcoords.len();
    check_indices(n.min(positions.len()), triangles)?;
    let mut neighbours: Vec<Vec<u32>> = vec![Vec::new(); n];
    let mut incident: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (ti, t) in triangles.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            if !neighbours[a as usize].contains(&b) {
                neighbours[a as usize].push(b);
                neighbours[b as usize].push(a);
            }
            incident[t[k] as usize].push(ti);
        }
    }
    let count = |tcs: &[Vec3]| {
        let outside =
            triangles.iter().filter(|t| triangle_band_distance(pc, t.map(|i| tcs[i as usize])) > BAND).count();
        let flipped = triangles.iter().filter(|t| !faces_right(positions, tcs, **t)).count();
        (outside, flipped)
    };
    let (outside_before, flipped_before) = count(texcoords);
    let mut moves = 0;
    for _ in 0..iterations {
        for v in 0..n {
            if neighbours[v].is_empty() {
                continue;
            }
            let mean = neighbours[v].iter().map(|&u| texcoords[u as usize]).sum::<Vec3>() / neighbours[v].len() as f32;
            let old = texcoords[v];
            let Some(h) = pc.project(old.lerp(mean, weight)) else { continue };
            if h.distance > BAND || h.surface.distance(old) < 1e-7 {
                continue;
            }
            let local = |tcs: &[Vec3]| {
                incident[v].iter().fold((0usize, 0usize), |(o, f), &ti| {
                    let t = triangles[ti];
                    let out = triangle_band_distance(pc, t.map(|i| tcs[i as usize])) > BAND;
                    (o + usize::from(out), f + usize::from(!faces_right(positions, tcs, t)))
                })
            };
            let before = local(texcoords);
            texcoords[v] = h.surface;
            let after = local(texcoords);
            if after.0 > before.0 || after.1 > before.1 {
                texcoords[v] = old;
            } else {
                moves += 1;
            }
        }
    }
    let (outside_after, flipped_after) = count(texcoords);
    Ok(RelaxReport { moves, outside_before, outside_after, flipped_before, flipped_after })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::build::{build, BuildOptions};
    use crate::shapes::{sphere, torus};

    #[test]
    fn relaxation_lowers_flips_and_out_of_band_and_stays_on_the_surface() {
        for (m, cells) in [(sphere(1.0, 24, 32), 8), (torus(1.0, 0.4, 48, 24), 10)] {
            let fit = build(&m.positions, &m.triangles, &BuildOptions { cells }).unwrap();
            let mut tcs = fit.texcoords.clone();
            let r = relax(&fit.polycube, &m.positions, &m.triangles, &mut tcs, 3, 0.5).unwrap();
            assert!(r.moves > 0);
            assert!(r.outside_after <= r.outside_before, "{r:?}");
            assert!(r.flipped_after <= r.flipped_before, "{r:?}");
            for tc in tcs {
                let h = fit.polycube.project(tc).expect("on the surface");
                assert!(h.surface.distance(tc) < 1e-3);
            }
        }
    }
}
