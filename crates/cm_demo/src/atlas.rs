//! Atlas mode (`t`): the shape textured through a texture atlas made by `ffvk-atlas`
//! (charts, LSCM, packing), next to the environment maps the rest of the demo is about.
//!
//! The atlas gives every triangle corner its own UV, so the mesh is drawn un-indexed. Two
//! textures are baked on the CPU (`b` switches): a checkerboard in UV space, whose uneven
//! squares show the parametrisation's stretch, and the object-space normal as RGB, whose
//! colour jumps show the chart seams. Both are dilated into the packer's gutter, and
//! everything beyond it is a dark background, so the coarse mip levels that
//! LINEAR_MIPMAP_LINEAR reads pull that background in along chart borders (mip bleeding).

use ffvk_atlas::io::RawMesh;

use crate::error::DemoError;
use crate::shapes::Mesh;

/// Edge of the atlas textures (square).
pub const RESOLUTION: u32 = 256;
/// Gutter between charts, texels: protects mip levels 0..=1
/// (`ffvk_atlas::protected_mip_levels`), so levels 2+ visibly bleed.
pub const PADDING: u32 = 2;
/// Checkerboard squares along each atlas axis.
const CHECKS: u32 = 16;
/// Texels no chart covers: dark, so bleeding shows as dark seams.
const BACKGROUND: [u8; 4] = [40, 16, 48, 255];

/// A mesh with its atlas, expanded to one vertex per triangle corner.
#[derive(Clone, Debug)]
pub struct AtlasMesh {
    /// x, y, z per corner.
    pub positions: Vec<f32>,
    /// s, t per corner, in [0, 1]² (t = atlas v, row 0 of the textures).
    pub uvs: Vec<f32>,
    /// The checkerboard texture, RGBA8, [`RESOLUTION`]².
    pub checker: Vec<u8>,
    /// The baked normals texture, RGBA8, [`RESOLUTION`]².
    pub normals: Vec<u8>,
    /// The 3D signal (`ffvk_polycube::stripes`) baked at each texel's mesh point, RGBA8,
    /// [`RESOLUTION`]² (`ffvk_atlas::bake`; the representations sheet's atlas cell).
    pub signal: Vec<u8>,
    /// Charts the atlas has.
    pub charts: usize,
}

impl AtlasMesh {
    /// Number of corners (vertices to draw).
    pub fn corner_count(&self) -> usize {
        self.positions.len() / 3
    }
}

/// Runs ffvk-atlas on `mesh` and bakes both textures.
pub fn build(mesh: &Mesh) -> Result<AtlasMesh, DemoError> {
    let tris: Vec<[u32; 3]> = mesh.indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
    let raw = RawMesh {
        positions: mesh.positions.chunks_exact(3).map(|p| [p[0] as f64, p[1] as f64, p[2] as f64]).collect(),
        uv_triangles: vec![None; tris.len()],
        triangles: tris,
        uvs: Vec::new(),
    };
    let am = ffvk_atlas::mesh::Mesh::new(&raw).map_err(|e| DemoError::new(format!("atlas: {e}")))?;
    let opt = ffvk_atlas::Options { resolution: RESOLUTION, padding: PADDING, ..Default::default() };
    let atlas = ffvk_atlas::generate(&am, &opt).map_err(|e| DemoError::new(format!("atlas: {e}")))?;

    let mut positions = Vec::with_capacity(raw.triangles.len() * 9);
    let mut uvs = Vec::with_capacity(raw.triangles.len() * 6);
    for (t, uv) in raw.triangles.iter().zip(&atlas.corner_uv) {
        for k in 0..3 {
            let v = t[k] as usize;
            positions.extend_from_slice(&mesh.positions[3 * v..3 * v + 3]);
            uvs.extend_from_slice(&[uv[k][0] as f32, uv[k][1] as f32]);
        }
    }

    let v3 = |p: [f64; 3]| glam::Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
    let grey = [0.5, 0.5, 0.5, 1.0];
    let baked = ffvk_atlas::bake::bake(
        &atlas,
        &raw.positions,
        &raw.triangles,
        RESOLUTION,
        PADDING,
        |p| ffvk_polycube::stripes(v3(p)),
        grey,
    );
    let signal = baked.texels.iter().flatten().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect();

    let n = RESOLUTION as usize;
    let normal_rgb = |v: u32, w: f64| -> [f64; 3] {
        let i = 3 * v as usize;
        [0, 1, 2].map(|d| w * (0.5 + 0.5 * f64::from(mesh.normals[i + d])))
    };
    let pack = |c: [f64; 3]| -> u32 {
        let b = c.map(|x| (x.clamp(0.0, 1.0) * 255.0).round() as u32);
        // The top byte keeps every covered texel's label nonzero for `dilate`.
        0xFF00_0000 | (b[0] << 16) | (b[1] << 8) | b[2]
    };
    let mut label = vec![0u32; n * n];
    for ((t, uv), &chart) in raw.triangles.iter().zip(&atlas.corner_uv).zip(&atlas.face_chart) {
        if chart == u32::MAX {
            continue; // degenerate: collapsed onto a point, covers nothing
        }
        let p = uv.map(|q| [q[0] * n as f64, q[1] * n as f64]);
        // Conservative coverage first (the face's mean normal), so slivers whose footprint
        // holds no texel centre still leave no holes; then exact values at texel centres.
        let mean = [0, 1, 2].map(|d| t.iter().map(|&v| normal_rgb(v, 1.0 / 3.0)[d]).sum::<f64>());
        let flat = pack(mean);
        ffvk_atlas::raster::conservative_rows(p, n as i64, n as i64, |y, a, b| {
            for x in a..=b {
                label[y as usize * n + x as usize] = flat;
            }
        });
        let e = |a: [f64; 2], b: [f64; 2], q: [f64; 2]| (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
        let area = e(p[0], p[1], p[2]);
        if area == 0.0 {
            continue;
        }
        ffvk_atlas::raster::centres(p, n as i64, n as i64, |x, y| {
            let q = [x as f64 + 0.5, y as f64 + 0.5];
            let w = [e(p[1], p[2], q) / area, e(p[2], p[0], q) / area, e(p[0], p[1], q) / area];
            let c = [0, 1, 2].map(|d| (0..3).map(|k| normal_rgb(t[k], w[k])[d]).sum::<f64>());
            label[y as usize * n + x as usize] = pack(c);
        });
    }
    // Fill the gutter with the nearest chart's colour, as a baker should: bilinear and
    // the protected mip levels then never read the background.
    ffvk_atlas::raster::dilate(&mut label, n, n, PADDING);

    let mut checker = vec![0u8; n * n * 4];
    let mut normals = vec![0u8; n * n * 4];
    let cell = (RESOLUTION / CHECKS) as usize;
    for (i, &l) in label.iter().enumerate() {
        let (c, m) = if l == 0 {
            (BACKGROUND, BACKGROUND)
        } else {
            let (x, y) = (i % n, i / n);
            let light = (x / cell + y / cell).is_multiple_of(2);
            let c = if light { [235, 235, 225, 255] } else { [50, 90, 170, 255] };
            (c, [(l >> 16) as u8, (l >> 8) as u8, l as u8, 255])
        };
        checker[4 * i..4 * i + 4].copy_from_slice(&c);
        normals[4 * i..4 * i + 4].copy_from_slice(&m);
    }
    Ok(AtlasMesh { positions, uvs, checker, normals, signal, charts: atlas.charts })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn torus_atlas_covers_the_mesh() {
        let m = crate::shapes::torus(0.75, 0.32, 32, 12);
        let a = build(&m).expect("atlas");
        assert_eq!(a.corner_count(), m.indices.len());
        assert!(a.charts >= 1);
        assert!(a.uvs.iter().all(|&u| (0.0..=1.0).contains(&u)));
        let covered = a.normals.chunks_exact(4).filter(|p| p != &BACKGROUND).count();
        assert!(covered > (RESOLUTION * RESOLUTION / 10) as usize, "only {covered} texels baked");
    }
}
