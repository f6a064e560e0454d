//! Coarse solid voxelization of a closed mesh.

use crate::error::PolycubeError;
use crate::polycube::{Polycube, AXES};
use glam::{DVec3, IVec3, Vec3};
use std::collections::HashMap;

/// A dense grid of the voxelization.
struct Grid {
    dims: IVec3,
    origin: DVec3,
    h: f64,
}

impl Grid {
    fn index(&self, c: IVec3) -> usize {
        (c.x + self.dims.x * (c.y + self.dims.y * c.z)) as usize
    }
    fn len(&self) -> usize {
        (self.dims.x * self.dims.y * self.dims.z) as usize
    }
    fn contains(&self, c: IVec3) -> bool {
        c.cmpge(IVec3::ZERO).all() && c.cmplt(self.dims).all()
    }
}

/// Ray-parity votes along one axis: for every column of cube centres parallel to `axis`,
/// counts the triangle crossings before each centre.
fn parity_votes(grid: &Grid, pos: &[DVec3], triangles: &[[u32; 3]], axis: usize, votes: &mut [u8]) {
    let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
    // A tiny irrational offset keeps rays off edges and vertices of axis-aligned meshes.
    let jitter = [grid.h * 1.234_567e-4, grid.h * 0.765_432_1e-4];
    let centre = |i: i32, a: usize| grid.origin[a] + (i as f64 + 0.5) * grid.h;
    let mut hits: HashMap<(i32, i32), Vec<f64>> = HashMap::new();
    for t in triangles {
        let p = t.map(|i| pos[i as usize]);
        let lo = p[0].min(p[1]).min(p[2]);
        let hi = p[0].max(p[1]).max(p[2]);
        let cell = |v: f64, a: usize| (v - grid.origin[a]) / grid.h - 0.5;
        let (j0, j1) = (cell(lo[b], b).floor() as i32, cell(hi[b], b).ceil() as i32);
        let (k0, k1) = (cell(lo[c], c).floor() as i32, cell(hi[c], c).ceil() as i32);
        for j in j0.max(0)..=j1.min(grid.dims[b] - 1) {
            for k in k0.max(0)..=k1.min(grid.dims[c] - 1) {
                let (y, z) = (centre(j, b) + jitter[0], centre(k, c) + jitter[1]);
                // 2D barycentrics of (y, z) in the triangle's projection.
                let e = |u: DVec3, v: DVec3| (v[b] - u[b]) * (z - u[c]) - (v[c] - u[c]) * (y - u[b]);
                let (w0, w1, w2) = (e(p[1], p[2]), e(p[2], p[0]), e(p[0], p[1]));
                let area = w0 + w1 + w2;
                if area.abs() < 1e-300 {
                    continue;
                }
                let inside = (w0 >= 0.0 && w1 >= 0.0 && w2 >= 0.0) || (w0 <= 0.0 && w1 <= 0.0 && w2 <= 0.0);
                if inside {
                    let x = (w0 * p[0][axis] + w1 * p[1][axis] + w2 * p[2][axis]) / area;
                    hits.entry((j, k)).or_default().push(x);
                }
            }
        }
    }
    for ((j, k), mut xs) in hits {
        xs.sort_by(f64::total_cmp);
        for i in 0..grid.dims[axis] {
            let x = centre(i, axis);
            let crossings = xs.partition_point(|&h| h < x);
            if crossings % 2 == 1 {
                let mut cell = IVec3::ZERO;
                cell[axis] = i;
                cell[b] = j;
                cell[c] = k;
                votes[grid.index(cell)] += 1;
            }
        }
    }
}

/// Solid voxelization: cube centres inside by ray parity (majority of the three axes),
/// cavities filled, largest 6-connected component kept. Returns the cubes, the object-space
/// origin of cube 0 and the cube size.
pub fn voxelize(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    cells: u32,
) -> Result<(Polycube, Vec3, f32), PolycubeError> {
    if !(1..=64).contains(&cells) {
        return Err(PolycubeError::BadResolution(cells));
    }
    if positions.is_empty() || positions.iter().any(|p| !p.is_finite()) {
        return Err(PolycubeError::BadMesh);
    }
    let pos: Vec<DVec3> = positions.iter().map(|p| p.as_dvec3()).collect();
    let lo = pos.iter().copied().fold(DVec3::splat(f64::MAX), DVec3::min);
    let hi = pos.iter().copied().fold(DVec3::splat(f64::MIN), DVec3::max);
    let ext = hi - lo;
    let h = ext.max_element() / cells as f64;
    if h.is_nan() || h <= 0.0 {
        return Err(PolycubeError::BadMesh);
    }
    let dims = (ext / h).ceil().as_ivec3().max(IVec3::ONE);
    // Centre the mesh in the grid.
    let origin = lo - (dims.as_dvec3() * h - ext) * 0.5;
    let grid = Grid { dims, origin, h };
    let mut votes = vec![0u8; grid.len()];
    for axis in 0..3 {
        parity_votes(&grid, &pos, triangles, axis, &mut votes);
    }
    // Flood the outside from the grid's border; unreached empty cubes are cavities.
    let mut outside = vec![false; grid.len()];
    let mut stack = Vec::new();
    for z in 0..dims.z {
        for y in 0..dims.y {
            for x in 0..dims.x {
                let c = IVec3::new(x, y, z);
                let border = c.cmpeq(IVec3::ZERO).any() || c.cmpeq(dims - IVec3::ONE).any();
                if border && votes[grid.index(c)] < 2 {
                    outside[grid.index(c)] = true;
                    stack.push(c);
                }
            }
        }
    }
    while let Some(c) = stack.pop() {
        for a in AXES {
            let n = c + a;
            if grid.contains(n) && !outside[grid.index(n)] && votes[grid.index(n)] < 2 {
                outside[grid.index(n)] = true;
                stack.push(n);
            }
        }
    }
    let mut cubes = Vec::new();
    for z in 0..dims.z {
        for y in 0..dims.y {
            for x in 0..dims.x {
                let c = IVec3::new(x, y, z);
                if !outside[grid.index(c)] {
                    cubes.push(c);
                }
            }
        }
    }
    let all = Polycube::new(cubes);
    let largest = all.components().into_iter().next().unwrap_or_default();
    Ok((Polycube::new(largest), origin.as_vec3(), h as f32))
}
