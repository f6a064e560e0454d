//! Values on the polycube surface taken from the mesh, for baking the tiles with what the
//! mesh shows: a 3D signal at the mesh point (not at the polycube point, which lies up to
//! half a cell away) or an existing texture of the same mesh (its atlas UVs, resampled).
//!
//! The look-up maps a mesh point to the polycube surface (central projection of its
//! interpolated 3D texture coordinate); the inverse is not closed-form across creases and
//! saddles, so it is taken by sampling: every mesh triangle is sampled on a barycentric
//! grid dense enough for several samples per tile texel, each sample is sent through the
//! look-up, and the level-0 atlas texel it lands in keeps the sample nearest its centre.
//! [`SurfaceValues::at`] then answers for any surface point (as
//! [`crate::TileLayout::bake_levels`] asks, gutters and coarse levels included) with the
//! texel its look-up lands in.

use crate::layout::TileLayout;
use crate::polycube::Polycube;
use glam::{IVec2, UVec2, Vec3};

/// Samples per tile texel along a triangle edge: the kept sample is at most about
/// `0.7 / SAMPLES_PER_TEXEL` texels from the texel centre.
pub const SAMPLES_PER_TEXEL: f32 = 4.0;

/// Level-0 texel values gathered from a mesh through the look-up.
#[derive(Clone, Debug)]
pub struct SurfaceValues {
    size: UVec2,
    pitch: u32,
    /// Per level-0 texel: squared distance (texels) of the kept sample to the texel
    /// centre and its value.
    texels: Vec<Option<(f32, [f32; 4])>>,
}

impl SurfaceValues {
    /// Samples every triangle of a mesh with 3D texture coordinates `texcoords` (per
    /// vertex) through the look-up; `value(triangle, barycentrics)` gives the mesh's value
    /// at that point. Every sample goes through the look-up as a fragment would, also
    /// where the interpolated coordinate leaves the continuity band: the texel it lands in
    /// is the one the renderer samples there.
    pub fn from_mesh(
        pc: &Polycube,
        layout: &TileLayout,
        texcoords: &[Vec3],
        triangles: &[[u32; 3]],
        value: impl Fn(usize, Vec3) -> [f32; 4],
    ) -> SurfaceValues {
        let size = layout.size;
        let mut texels = vec![None::<(f32, [f32; 4])>; (size.x * size.y) as usize];
        let tile = layout.options.tile as f32;
        for (ti, t) in triangles.iter().enumerate() {
            let Some(c) = t.iter().map(|&v| texcoords.get(v as usize).copied()).collect::<Option<Vec<_>>>() else {
                continue;
            };
            let longest = c[0].distance(c[1]).max(c[1].distance(c[2])).max(c[2].distance(c[0]));
            if !longest.is_finite() {
                continue;
            }
            let n = ((longest * tile * SAMPLES_PER_TEXEL).ceil() as u32).clamp(1, 512);
            for i in 0..=n {
                for j in 0..=n - i {
                    let b = Vec3::new(i as f32, j as f32, (n - i - j) as f32) / n as f32;
                    let tc = c[0] * b.x + c[1] * b.y + c[2] * b.z;
                    let Some(hit) = pc.project(tc) else { continue };
                    let Some(at) = layout.texel_of(hit.patch) else { continue };
                    let texel = at.floor().as_ivec2();
                    if texel.cmplt(IVec2::ZERO).any() || texel.as_uvec2().cmpge(size).any() {
                        continue;
                    }
                    let d2 = (at - texel.as_vec2() - 0.5).length_squared();
                    let slot = &mut texels[(texel.y as u32 * size.x + texel.x as u32) as usize];
                    if slot.is_none_or(|(best, _)| d2 < best) {
                        *slot = Some((d2, value(ti, b)));
                    }
                }
            }
        }
        SurfaceValues { size, pitch: layout.pitch(), texels }
    }

    /// The value at surface point `p` (texture space): the texel its look-up lands in, or
    /// the nearest sampled texel of the same tile within 2 texels; `None` where no mesh
    /// sample landed (the mesh does not cover that part of the surface).
    pub fn at(&self, pc: &Polycube, layout: &TileLayout, p: Vec3) -> Option<[f32; 4]> {
        let hit = pc.project(p)?;
        let at = layout.texel_of(hit.patch)?;
        let texel = at.floor().as_ivec2();
        let slot = texel.div_euclid(IVec2::splat(self.pitch as i32));
        let mut best: Option<(i32, [f32; 4])> = None;
        for dy in -2i32..=2 {
            for dx in -2i32..=2 {
                let q = texel + IVec2::new(dx, dy);
                let d2 = dx * dx + dy * dy;
                if q.cmplt(IVec2::ZERO).any()
                    || q.as_uvec2().cmpge(self.size).any()
                    || q.div_euclid(IVec2::splat(self.pitch as i32)) != slot
                    || best.is_some_and(|(b, _)| b <= d2)
                {
                    continue;
                }
                if let Some((_, v)) = self.texels[(q.y as u32 * self.size.x + q.x as u32) as usize] {
                    best = Some((d2, v));
                }
            }
        }
        best.map(|(_, v)| v)
    }

    /// Level-0 texels that received a mesh sample.
    pub fn sampled(&self) -> usize {
        self.texels.iter().filter(|t| t.is_some()).count()
    }
}

/// Bakes the tile atlas's mip chain ([`TileLayout::bake_levels`]) from values on the mesh
/// ([`SurfaceValues`]); surface points no mesh sample reached get `fallback(p)`.
pub fn bake_levels_from_mesh(
    pc: &Polycube,
    layout: &TileLayout,
    values: &SurfaceValues,
    fallback: impl Fn(Vec3) -> [f32; 4],
    background: [f32; 4],
) -> Vec<(UVec2, Vec<[f32; 4]>)> {
    layout.bake_levels(pc, |p| values.at(pc, layout, p).unwrap_or_else(|| fallback(p)), background)
}

/// The 3D procedural signal the comparisons bake into every representation (object space,
/// for shapes about 2 units across): smooth stripes in three directions, one per channel.
pub fn stripes(p: Vec3) -> [f32; 4] {
    let w = |d: Vec3| 0.5 + 0.5 * (d.dot(p) * std::f32::consts::TAU).sin();
    [w(Vec3::new(2.0, 0.5, 0.0)), w(Vec3::new(0.0, 2.0, 0.7)), w(Vec3::new(0.6, 0.0, 2.0)), 1.0]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::LayoutOptions;
    use crate::{build, split_out_of_band, BuildOptions};

    #[test]
    fn the_signal_at_the_mesh_point_reaches_every_tile_texel() {
        let m = crate::shapes::sphere(1.0, 12, 24);
        let fit = build(&m.positions, &m.triangles, &BuildOptions { cells: 5 }).expect("fit");
        let (fm, _) = split_out_of_band(&fit, &m.positions, &m.triangles, 6).expect("split");
        let layout = TileLayout::new(&fit.polycube, LayoutOptions { tile: 8, gutter: 1 }).expect("layout");
        let pos = |t: usize, b: Vec3| {
            let [a, c, d] = fm.triangles[t].map(|v| fm.positions[v as usize]);
            a * b.x + c * b.y + d * b.z
        };
        let values = SurfaceValues::from_mesh(&fit.polycube, &layout, &fm.texcoords, &fm.triangles, |t, b| {
            let p = pos(t, b);
            [p.x, p.y, p.z, 1.0]
        });
        // Every texel a look-up on the surface samples got a mesh point; the mesh point of
        // a surface point lies along its cell's projection, within a cell of it (this coarse
        // unrelaxed sphere leaves its polycube's corners by up to 0.8 cells).
        let (mut on, mut missing, mut far) = (0, 0, 0.0f32);
        for y in 0..layout.size.y {
            for x in 0..layout.size.x {
                let t = UVec2::new(x, y);
                if !layout.texel_on_surface(&fit.polycube, t) {
                    continue;
                }
                on += 1;
                let p = layout.texel_point(&fit.polycube, t).expect("point");
                match values.at(&fit.polycube, &layout, p) {
                    None => missing += 1,
                    Some(v) => {
                        let obj = fit.origin + (p - Vec3::splat(0.5)) * fit.cell_size;
                        far = far.max(Vec3::new(v[0], v[1], v[2]).distance(obj) / fit.cell_size);
                    }
                }
            }
        }
        assert!(on > 500 && missing == 0, "{missing} of {on} surface texels without a mesh sample");
        assert!(far < 1.0, "a mesh point {far} cells from its polycube point");
    }
}
