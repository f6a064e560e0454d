//! Baking the polycube tiles from an existing atlas texture of the same mesh
//! (`ffvk_polycube::SurfaceValues` with the atlas bilinearly sampled at the mesh point's
//! chart UV) against baking the 3D signal at the mesh point directly.
use ffvk_atlas::{bake, generate, io::RawMesh, mesh::Mesh, Options};
use ffvk_polycube::{
    bake_levels_from_mesh, build, relax, stripes, BuildOptions, LayoutOptions, SurfaceValues, TileLayout,
};
use glam::{UVec2, Vec3};

const GREY: [f32; 4] = [0.5, 0.5, 0.5, 1.0];

#[test]
fn tiles_baked_from_an_atlas_match_tiles_baked_from_the_signal() {
    let m = ffvk_polycube::shapes::sphere(1.0, 16, 32);
    // The atlas of the mesh, the signal baked into it.
    let raw = RawMesh {
        positions: m.positions.iter().map(|p| p.to_array().map(f64::from)).collect(),
        triangles: m.triangles.clone(),
        uvs: Vec::new(),
        uv_triangles: vec![None; m.triangles.len()],
    };
    let am = Mesh::new(&raw).expect("mesh");
    let (res, pad) = (512, 4);
    let atlas = generate(&am, &Options { resolution: res, padding: pad, ..Default::default() }).expect("atlas");
    let v3 = |p: [f64; 3]| Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
    let tex = bake::bake(&atlas, &raw.positions, &raw.triangles, res, pad, |p| stripes(v3(p)), GREY);
    // The polycube of the same triangles (relaxed, not split: the atlas UVs are per
    // triangle of this mesh).
    let mut fit = build(&m.positions, &m.triangles, &BuildOptions { cells: 6 }).expect("polycube");
    relax::relax(&fit.polycube, &m.positions, &m.triangles, &mut fit.texcoords, 5, 0.5).expect("relax");
    let pc = &fit.polycube;
    let layout = TileLayout::new(pc, LayoutOptions { tile: 16, gutter: 2 }).expect("layout");
    let corner = |t: usize, k: usize| m.positions[m.triangles[t][k] as usize];
    let direct = SurfaceValues::from_mesh(pc, &layout, &fit.texcoords, &m.triangles, |t, b| {
        stripes(corner(t, 0) * b.x + corner(t, 1) * b.y + corner(t, 2) * b.z)
    });
    let resampled = SurfaceValues::from_mesh(pc, &layout, &fit.texcoords, &m.triangles, |t, b| {
        let uv = atlas.corner_uv[t];
        let w = [b.x, b.y, b.z].map(f64::from);
        tex.bilinear(std::array::from_fn(|d| uv[0][d] * w[0] + uv[1][d] * w[1] + uv[2][d] * w[2]))
    });
    let to_object = |p: Vec3| fit.origin + (p - Vec3::splat(0.5)) * fit.cell_size;
    let a = bake_levels_from_mesh(pc, &layout, &direct, |p| stripes(to_object(p)), GREY);
    let b = bake_levels_from_mesh(pc, &layout, &resampled, |p| stripes(to_object(p)), GREY);
    assert_eq!(a.len(), b.len());
    // Level 0, texels a look-up on the surface samples; and the whole of levels 1–3.
    let diff = |x: &[f32; 4], y: &[f32; 4]| (0..3).map(|k| (x[k] - y[k]).abs()).fold(0.0f32, f32::max);
    let (mut n, mut sum, mut worst) = (0usize, 0.0f64, 0.0f32);
    for y in 0..layout.size.y {
        for x in 0..layout.size.x {
            if !layout.texel_on_surface(pc, UVec2::new(x, y)) {
                continue;
            }
            let i = (y * layout.size.x + x) as usize;
            let d = diff(&a[0].1[i], &b[0].1[i]);
            (n, sum, worst) = (n + 1, sum + f64::from(d), worst.max(d));
        }
    }
    let mean = sum / n as f64;
    let coarse: Vec<f64> = (1..4)
        .map(|l| a[l].1.iter().zip(&b[l].1).map(|(x, y)| f64::from(diff(x, y))).sum::<f64>() / a[l].1.len() as f64)
        .collect();
    eprintln!(
        "{n} surface texels: mean |atlas-baked − signal-baked| {mean:.5}, max {worst:.4}; levels 1–3 mean {coarse:.5?}; atlas texel use {:.3}",
        tex.texel_use()
    );
    // Measured (sphere 16×32, 6 cells, atlas 512² padding 4): mean 0.00044, max 0.0295,
    // levels 1–3 mean ≤ 0.0004. Inside a chart the atlas's bilinear interpolation of the
    // stripes errs by curvature × texel² / 8 ≈ 0.001; at chart borders the footprint
    // reads gutter texels that repeat a nearby chart texel: gradient (≤ 6.5 per unit) ×
    // one atlas texel (0.009 units) ≈ 0.06, the bound on the largest difference.
    assert!(n > 1000, "{n} texels compared");
    assert!(mean < 0.003, "mean difference {mean}");
    assert!(worst < 0.06, "largest difference {worst}");
    assert!(coarse.iter().all(|&c| c < 0.003), "coarse levels differ: {coarse:?}");
}
