//! Polycube mode (`y`): the shape textured through ffvk's PolyCube-Maps texture
//! (`ffvk-polycube`, docs/POLYCUBE.md) — no seams, one 3D texture coordinate per vertex —
//! with the polycube drawn around it as a wireframe of cubes.
//!
//! The polycube is a coarse voxelization of the welded shape; the tiles hold a 3D
//! procedural signal (`ffvk_polycube::stripes`, object space) taken at the mesh point each
//! texel shows (`SurfaceValues`), baked per mip level with gutters from the neighbouring
//! facelets, sampled trilinearly with the gradients of the 3D coordinate. The same signal
//! goes into a cube map by central projection from the centroid (`ffvk_polycube::central`)
//! for the representations sheet's cube-map cell. Not GL: the real-GL reference (`--reference`) ignores the index
//! (`Gl::polycube_image` is an ffvk extension), so this mode is ffvk-only.

use ffvk_polycube::central::{bake_cube, surface_centroid};
use ffvk_polycube::{
    bake_levels_from_mesh, build, relax, split_out_of_band, stretch, stripes, BuildOptions, IndexVolume, LayoutOptions,
    SurfaceValues, TileLayout,
};
use glam::Vec3;

use crate::error::DemoError;
use crate::shapes::Mesh;

/// Tile size S and gutter G of the tile atlas.
pub const TILE: u32 = 16;
/// Gutter around each tile (protects bilinear filtering up to level 1).
pub const GUTTER: u32 = 2;
/// Face edge of the centrally projected cube map.
pub const CUBE_SIZE: u32 = 64;
/// Cubes along the longest side tried in turn until one keeps the shape's genus.
const CELLS: [u32; 5] = [8, 7, 9, 10, 6];

/// A shape with its polycube, ready to draw.
#[derive(Clone, Debug)]
pub struct PolycubeMesh {
    /// x, y, z per corner (un-indexed triangles).
    pub positions: Vec<f32>,
    /// s, t, r per corner: the 3D texture coordinate on the polycube.
    pub coords: Vec<f32>,
    /// The polycube's surface as triangles (x, y, z per corner, object space).
    pub wire: Vec<f32>,
    /// Mip levels of the tile atlas: width, height, RGBA8.
    pub levels: Vec<(u32, u32, Vec<u8>)>,
    /// The index volume for `Gl::polycube_image`.
    pub index: IndexVolume,
    /// Cubes of the polycube.
    pub cubes: usize,
    /// s, t, r per corner for the central cube map: the position minus the centroid.
    pub central: Vec<f32>,
    /// The signal baked into a cube map by central projection: RGBA8 faces of
    /// [`CUBE_SIZE`]², GL order.
    pub cube: [Vec<u8>; 6],
}

fn rgba8(img: &[[f32; 4]]) -> Vec<u8> {
    img.iter().flatten().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect()
}

/// Welds the shape, builds its polycube and bakes the tiles.
pub fn build_mesh(mesh: &Mesh) -> Result<PolycubeMesh, DemoError> {
    // Shapes carry seam duplicates (for their normals), whose positions differ by rounding
    // (cos τ ≠ 1); the polycube needs a closed mesh: weld on a 1e-4 grid.
    let mut ids = std::collections::HashMap::new();
    let mut positions: Vec<Vec3> = Vec::new();
    let remap: Vec<u32> = mesh
        .positions
        .chunks_exact(3)
        .map(|p| {
            let key = [p[0], p[1], p[2]].map(|c| (c * 1e4).round() as i64);
            *ids.entry(key).or_insert_with(|| {
                positions.push(Vec3::new(p[0], p[1], p[2]));
                positions.len() as u32 - 1
            })
        })
        .collect();
    let triangles: Vec<[u32; 3]> = mesh
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]].map(|v| remap[v as usize]))
        .filter(|t| t[0] != t[1] && t[1] != t[2] && t[2] != t[0])
        .collect();
    let mut last = None;
    for cells in CELLS {
        let made = build(&positions, &triangles, &BuildOptions { cells }).and_then(|mut fit| {
            // The CLI's pipeline: Laplacian and stretch-aware relaxation, split, stretch again.
            relax::relax(&fit.polycube, &positions, &triangles, &mut fit.texcoords, 5, 0.5)?;
            stretch::relax_stretch(&fit.polycube, &positions, &triangles, &mut fit.texcoords, 10)?;
            let (mut fm, _) = split_out_of_band(&fit, &positions, &triangles, 6)?;
            stretch::relax_stretch(&fit.polycube, &fm.positions, &fm.triangles, &mut fm.texcoords, 10)?;
            let layout = TileLayout::new(&fit.polycube, LayoutOptions { tile: TILE, gutter: GUTTER })?;
            Ok((fit, fm, layout))
        });
        let (fit, fm, layout) = match made {
            Ok(m) => m,
            Err(e) => {
                last = Some(e);
                continue;
            }
        };
        let to_object = |p: Vec3| fit.origin + (p - Vec3::splat(0.5)) * fit.cell_size;
        let at = |t: &[u32; 3], b: Vec3, v: &[Vec3]| {
            v[t[0] as usize] * b.x + v[t[1] as usize] * b.y + v[t[2] as usize] * b.z
        };
        let values = SurfaceValues::from_mesh(&fit.polycube, &layout, &fm.texcoords, &fm.triangles, |t, b| {
            stripes(at(&fm.triangles[t], b, &fm.positions))
        });
        let grey = [0.5, 0.5, 0.5, 1.0];
        // Surface no mesh sample reached (none on these shapes) shows the signal at the
        // polycube point.
        let levels = bake_levels_from_mesh(&fit.polycube, &layout, &values, |p| stripes(to_object(p)), grey)
            .into_iter()
            .map(|(size, img)| (size.x, size.y, rgba8(&img)))
            .collect();
        let centre = surface_centroid(&positions, &triangles);
        let cube = bake_cube(
            &positions,
            &triangles,
            centre,
            CUBE_SIZE,
            |t, b| stripes(at(&triangles[t], b, &positions)),
            grey,
        );
        let corners = |v: &[Vec3]| -> Vec<f32> {
            fm.triangles.iter().flatten().flat_map(|&i| v[i as usize].to_array()).collect()
        };
        let surface = fit.polycube.surface_mesh();
        let wire = surface
            .triangles
            .iter()
            .flatten()
            .flat_map(|&v| (fit.origin + surface.positions[v as usize] * fit.cell_size).to_array())
            .collect();
        return Ok(PolycubeMesh {
            positions: corners(&fm.positions),
            coords: corners(&fm.texcoords),
            wire,
            levels,
            index: layout.index,
            cubes: fit.polycube.len(),
            central: corners(&fm.positions.iter().map(|&p| p - centre).collect::<Vec<_>>()),
            cube: cube.faces.map(|f| rgba8(&f)),
        });
    }
    Err(DemoError::new(format!("polycube: {}", last.map_or("no cell count tried".into(), |e| e.to_string()))))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn torus_gets_a_polycube() {
        let m = crate::shapes::torus(0.75, 0.32, 32, 12);
        let p = build_mesh(&m).expect("polycube");
        assert!(p.cubes >= 8, "{} cubes", p.cubes);
        assert_eq!(p.positions.len(), p.coords.len());
        assert!(!p.wire.is_empty() && p.levels.len() > 1);
    }
}
