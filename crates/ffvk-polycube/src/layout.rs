//! Tile layout: every cell with surface gets its patch (1 or 2 tiles of S×S texels, each
//! with a gutter of G texels) in one 2D atlas; an index volume tells the look-up where.

use crate::config::Config;
use crate::error::PolycubeError;
use crate::polycube::Polycube;
use crate::project::{cell_centre, quarter_maps, PatchPoint};
use glam::{IVec3, UVec2, UVec3, Vec2, Vec3};
use std::collections::HashMap;

/// Tile size and gutter, in texels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LayoutOptions {
    /// Tile size S (texels per cell along a facelet).
    pub tile: u32,
    /// Gutter G around every tile, filled from the neighbouring facelets.
    pub gutter: u32,
}

impl Default for LayoutOptions {
    fn default() -> Self {
        LayoutOptions { tile: 16, gutter: 2 }
    }
}

/// One cell's patch in the atlas.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatchSlot {
    /// The cell.
    pub cell: IVec3,
    /// Slot (tile pitch units) of the patch's first tile; further tiles follow along x.
    pub slot: UVec2,
    /// The cell's configuration.
    pub config: Config,
}

/// Per-cell index for the look-up, laid out x-fastest; texel `i` belongs to cell
/// `origin + (x, y, z)`. The GPU reads it as a 2D image ([`IndexVolume::image_size`]).
#[derive(Clone, Debug, PartialEq)]
pub struct IndexVolume {
    /// Cell of texel (0, 0, 0).
    pub origin: IVec3,
    /// Size in cells.
    pub dims: UVec3,
    /// Per cell `[slot x, slot y, rotation code, class + 1]`; all 0 for cells without
    /// surface (for an `R16G16B16A16_UINT` image).
    pub texels: Vec<[u16; 4]>,
}

/// The atlas layout of a polycube's patches.
#[derive(Clone, Debug)]
pub struct TileLayout {
    /// Tile size and gutter.
    pub options: LayoutOptions,
    /// Atlas size in texels.
    pub size: UVec2,
    /// Patches in slot order.
    pub patches: Vec<PatchSlot>,
    /// The index volume.
    pub index: IndexVolume,
    by_cell: HashMap<IVec3, usize>,
    by_slot: HashMap<UVec2, (usize, u32)>,
}

impl TileLayout {
    /// Lays out the patches of every surface cell of a validated polycube, row by row in
    /// an atlas of about square shape (a 2-tile patch never straddles rows).
    pub fn new(pc: &Polycube, options: LayoutOptions) -> Result<TileLayout, PolycubeError> {
        let LayoutOptions { tile, gutter } = options;
        if tile == 0 || tile > 4096 || gutter > tile {
            return Err(PolycubeError::BadLayout { tile, gutter });
        }
        pc.validate()?;
        let cells: Vec<(IVec3, Config)> =
            pc.surface_vertices().into_iter().filter_map(|(v, _)| pc.vertex_config(v).map(|c| (v, c))).collect();
        let total: u32 = cells.iter().map(|(_, c)| c.class.patch_tiles()).sum();
        let per_row = ((total as f64).sqrt().ceil() as u32).max(2);
        let (mut x, mut y) = (0u32, 0u32);
        let mut patches = Vec::with_capacity(cells.len());
        for (cell, config) in cells {
            let n = config.class.patch_tiles();
            if x + n > per_row {
                x = 0;
                y += 1;
            }
            patches.push(PatchSlot { cell, slot: UVec2::new(x, y), config });
            x += n;
        }
        let rows = y + 1;
        let pitch = tile + 2 * gutter;
        let size = UVec2::new(per_row * pitch, rows * pitch);
        if size.max_element() > 16384 {
            return Err(PolycubeError::BadLayout { tile, gutter });
        }
        let (lo, hi) = pc.bounds().ok_or(PolycubeError::Empty)?;
        // Lattice vertices of cubes lo..=hi range over lo..=hi + 1.
        let dims = (hi - lo + IVec3::splat(2)).as_uvec3();
        let mut texels = vec![[0u16; 4]; (dims.x * dims.y * dims.z) as usize];
        let mut by_cell = HashMap::new();
        let mut by_slot = HashMap::new();
        for (i, p) in patches.iter().enumerate() {
            let c = (p.cell - lo).as_uvec3();
            texels[(c.x + dims.x * (c.y + dims.y * c.z)) as usize] =
                [p.slot.x as u16, p.slot.y as u16, u16::from(p.config.rotation.code()), p.config.class as u16 + 1];
            by_cell.insert(p.cell, i);
            for k in 0..p.config.class.patch_tiles() {
                by_slot.insert(p.slot + UVec2::new(k, 0), (i, k));
            }
        }
        Ok(TileLayout { options, size, patches, index: IndexVolume { origin: lo, dims, texels }, by_cell, by_slot })
    }

    /// Tile pitch in texels, `S + 2G`.
    pub fn pitch(&self) -> u32 {
        self.options.tile + 2 * self.options.gutter
    }

    /// Atlas texel coordinates (continuous, texel centres at +0.5) of a patch point.
    pub fn texel_of(&self, p: PatchPoint) -> Option<Vec2> {
        let slot = &self.patches[*self.by_cell.get(&p.cell)?];
        let tiles = slot.config.class.patch_tiles();
        let k = (p.uv.x.floor().max(0.0) as u32).min(tiles - 1);
        let local = p.uv - Vec2::new(k as f32, 0.0);
        let (s, g) = (self.options.tile as f32, self.options.gutter as f32);
        let origin = ((slot.slot + UVec2::new(k, 0)) * self.pitch()).as_vec2() + Vec2::splat(g);
        Some(origin + local * s)
    }

    /// Normalized atlas coordinates of a patch point.
    pub fn atlas_uv(&self, p: PatchPoint) -> Option<Vec2> {
        self.texel_of(p).map(|t| t / self.size.as_vec2())
    }

    /// The surface point (texture space) each atlas texel shows, row-major; gutters and
    /// unused quadrants show the continuation of the nearest quarter facelet across its
    /// edge, found by extending the quarter's plane and projecting with the look-up (so
    /// they hold the neighbouring facelet). `None` for texels of no tile.
    pub fn texel_points(&self, pc: &Polycube) -> Vec<Option<Vec3>> {
        let mut out = Vec::with_capacity((self.size.x * self.size.y) as usize);
        for ty in 0..self.size.y {
            for tx in 0..self.size.x {
                out.push(self.texel_point(pc, UVec2::new(tx, ty)));
            }
        }
        out
    }

    /// The patch (index into [`TileLayout::patches`]), its tile and the patch point of
    /// atlas texel `t`'s centre; patch coordinates leave the tile's `[k, k + 1] × [0, 1]`
    /// in its gutter.
    pub fn texel_patch(&self, t: UVec2) -> Option<(usize, u32, PatchPoint)> {
        let pitch = self.pitch();
        self.tile_patch(t / pitch, (t % pitch).as_vec2() + Vec2::splat(0.5))
    }

    /// The patch, tile and patch point at `local` texels (continuous, from the pitch cell's
    /// corner; may lie outside it) of the tile in pitch cell `slot`.
    fn tile_patch(&self, slot: UVec2, local: Vec2) -> Option<(usize, u32, PatchPoint)> {
        let &(i, k) = self.by_slot.get(&slot)?;
        let (s, g) = (self.options.tile as f32, self.options.gutter as f32);
        let uv = (local - Vec2::splat(g)) / s + Vec2::new(k as f32, 0.0);
        Some((i, k, PatchPoint { cell: self.patches[i].cell, uv }))
    }

    /// The surface point (texture space) of atlas texel `t` (see [`TileLayout::texel_points`]).
    pub fn texel_point(&self, pc: &Polycube, t: UVec2) -> Option<Vec3> {
        let pitch = self.pitch();
        self.tile_point(pc, t / pitch, (t % pitch).as_vec2() + Vec2::splat(0.5))
    }

    /// The surface point at `local` texels of the tile in pitch cell `slot`, its facelets
    /// extended beyond the tile's edges (gutters, and beyond them for coarse mip levels).
    fn tile_point(&self, pc: &Polycube, slot: UVec2, local: Vec2) -> Option<Vec3> {
        let (i, k, patch) = self.tile_patch(slot, local)?;
        let slot = &self.patches[i];
        let uv = patch.uv;
        // Only the tile's own quarters: a gutter's patch coordinates can reach into the
        // neighbouring tile of the same patch, which shows other facelets.
        let own = uv.x >= k as f32 && uv.x <= (k + 1) as f32 && uv.y >= 0.0 && uv.y <= 1.0;
        if let Some(p) = own.then(|| pc.unproject(patch)).flatten() {
            return Some(p);
        }
        // Nearest quarter (in patch coordinates) of this tile, extended beyond its edge.
        let rot = slot.config.rotation;
        let centre = cell_centre(slot.cell);
        let maps = quarter_maps(slot.config.class);
        let (m, clamped) = maps
            .iter()
            .filter(|m| m.centre_uv().x.floor() as u32 == k)
            .map(|m| {
                let c = m.centre_uv();
                (m, uv.clamp(c - Vec2::splat(0.25), c + Vec2::splat(0.25)))
            })
            .min_by(|a, b| a.1.distance(uv).total_cmp(&b.1.distance(uv)))?;
        let extended = rot.apply(m.roll(uv)) + centre;
        let on_edge = rot.apply(m.roll(clamped)) + centre;
        Some(pc.project(extended).filter(|h| h.distance < 0.75).map_or(on_edge, |h| h.surface))
    }

    /// Whether atlas texel `t` shows its own tile's facelets (not gutter, not an unused
    /// quadrant): the texels a look-up on the surface samples at level 0.
    pub fn texel_on_surface(&self, pc: &Polycube, t: UVec2) -> bool {
        self.texel_patch(t).is_some_and(|(_, k, p)| {
            let own = p.uv.x >= k as f32 && p.uv.x <= (k + 1) as f32 && p.uv.y >= 0.0 && p.uv.y <= 1.0;
            own && pc.unproject(p).is_some()
        })
    }

    /// Sampled ÷ allocated texels: the fraction of the atlas that shows the surface.
    pub fn texel_use(&self, pc: &Polycube) -> f64 {
        let n = (0..self.size.y)
            .flat_map(|y| (0..self.size.x).map(move |x| UVec2::new(x, y)))
            .filter(|&t| self.texel_on_surface(pc, t))
            .count();
        n as f64 / (self.size.x as f64 * self.size.y as f64)
    }

    /// The layout as an image (row-major RGBA): texels on the surface in their cell class's
    /// colour, gutters and unused quadrants of a tile at a third of it, the rest black.
    pub fn class_image(&self, pc: &Polycube) -> Vec<[f32; 4]> {
        const COLOURS: [[f32; 3]; 7] = [
            [0.55, 0.55, 0.55],
            [0.2, 0.5, 1.0],
            [1.0, 0.75, 0.2],
            [0.9, 0.25, 0.25],
            [0.3, 0.85, 0.35],
            [0.75, 0.35, 0.95],
            [0.2, 0.9, 0.9],
        ];
        let mut out = Vec::with_capacity((self.size.x * self.size.y) as usize);
        for y in 0..self.size.y {
            for x in 0..self.size.x {
                let t = UVec2::new(x, y);
                let c = match self.texel_patch(t) {
                    None => [0.0; 3],
                    Some((i, _, _)) => {
                        let c = COLOURS[self.patches[i].config.class as usize];
                        if self.texel_on_surface(pc, t) {
                            c
                        } else {
                            c.map(|v| v / 3.0)
                        }
                    }
                };
                out.push([c[0], c[1], c[2], 1.0]);
            }
        }
        out
    }

    /// The mip chain baked level by level: level 0 as [`TileLayout::bake`]; a texel of a
    /// coarser level averages `f` over (up to 4×4 of) the level-0 texel centres it covers,
    /// all taken from the tile that holds the texel's centre, its facelets extended past
    /// the tile's edge. So every level's gutters hold the neighbouring facelets at that
    /// level's resolution, also past [`TileLayout::gutter_protects_up_to_level`], where a
    /// box filter ([`TileLayout::mip_chain`]) mixes unrelated tiles. Levels down to 1×1.
    pub fn bake_levels(
        &self,
        pc: &Polycube,
        f: impl Fn(Vec3) -> [f32; 4],
        background: [f32; 4],
    ) -> Vec<(UVec2, Vec<[f32; 4]>)> {
        let mut levels = vec![(self.size, self.bake(pc, &f, background))];
        let pitch = self.pitch() as f32;
        let mut size = self.size;
        while size.x > 1 || size.y > 1 {
            size = (size / 2).max(UVec2::ONE);
            let scale = self.size.as_vec2() / size.as_vec2();
            let n = (scale.x.max(scale.y).ceil() as u32).clamp(1, 4);
            let mut img = Vec::with_capacity((size.x * size.y) as usize);
            for y in 0..size.y {
                for x in 0..size.x {
                    let corner = UVec2::new(x, y).as_vec2() * scale;
                    let centre = corner + scale * 0.5;
                    let slot = (centre / pitch).floor().as_uvec2();
                    let origin = slot.as_vec2() * pitch;
                    let mut acc = [0.0f32; 4];
                    let mut hits = 0;
                    for j in 0..n {
                        for i in 0..n {
                            let at = corner + scale * (Vec2::new(i as f32, j as f32) + 0.5) / n as f32;
                            if let Some(p) = self.tile_point(pc, slot, at - origin) {
                                for (a, v) in acc.iter_mut().zip(f(p)) {
                                    *a += v;
                                }
                                hits += 1;
                            }
                        }
                    }
                    img.push(if hits == 0 { background } else { acc.map(|a| a / hits as f32) });
                }
            }
            levels.push((size, img));
        }
        levels
    }
}

impl IndexVolume {
    /// Size of the index as a 2D image: the Z slices stacked in rows (cell `c` is texel
    /// `(c.x, c.y + dims.y * c.z)`), which is exactly the memory order of `texels`, so
    /// the look-up needs no 3D image.
    pub fn image_size(&self) -> UVec2 {
        UVec2::new(self.dims.x, self.dims.y * self.dims.z)
    }

    /// The look-up as the shader does it, from the index volume alone: decode the cell's
    /// texel, project in the canonical frame, unroll, and place in the atlas. Returns
    /// normalized atlas coordinates (`None` off the surface cells).
    pub fn lookup(&self, options: LayoutOptions, atlas_size: UVec2, tc: Vec3) -> Option<Vec2> {
        if !tc.is_finite() {
            return None;
        }
        let cell = tc.floor().as_ivec3();
        let c = cell - self.origin;
        if c.cmplt(IVec3::ZERO).any() || c.as_uvec3().cmpge(self.dims).any() {
            return None;
        }
        let c = c.as_uvec3();
        let [sx, sy, code, class] = self.texels[(c.x + self.dims.x * (c.y + self.dims.y * c.z)) as usize];
        let class = crate::config::Class::from_index(class.checked_sub(1)? as u8)?;
        let rot = crate::rotation::Rotation::from_code(code as u8)?;
        let s = rot.inverse().apply(tc - cell_centre(cell));
        let (i, q) = crate::project::canonical_project(class, s)?;
        let uv = quarter_maps(class)[i].unroll(q);
        let k = (uv.x.floor().max(0.0) as u32).min(class.patch_tiles() - 1);
        let pitch = options.tile + 2 * options.gutter;
        let origin = ((UVec2::new(sx as u32, sy as u32) + UVec2::new(k, 0)) * pitch).as_vec2()
            + Vec2::splat(options.gutter as f32);
        let texel = origin + (uv - Vec2::new(k as f32, 0.0)) * options.tile as f32;
        Some(texel / atlas_size.as_vec2())
    }
}

impl TileLayout {
    /// The deepest mip level at which every tile still has at least one gutter texel on
    /// every side, aligned to texel boundaries (`min(floor(log2 G), trailing zeros of S
    /// and G)`); `None` without a gutter. Bilinear filtering at levels up to this one never
    /// mixes a tile with an unrelated one; trilinear filtering up to one level less.
    pub fn gutter_protects_up_to_level(&self) -> Option<u32> {
        let LayoutOptions { tile, gutter } = self.options;
        (gutter > 0).then(|| gutter.ilog2().min(tile.trailing_zeros()).min(gutter.trailing_zeros()))
    }

    /// Bakes a signal on the surface into level 0 of the atlas (row-major RGBA): every
    /// texel, gutters and unused quadrants included, gets `f` at the surface point it
    /// shows ([`TileLayout::texel_points`]); texels of no tile get `background`.
    pub fn bake(&self, pc: &Polycube, f: impl Fn(Vec3) -> [f32; 4], background: [f32; 4]) -> Vec<[f32; 4]> {
        self.texel_points(pc).into_iter().map(|p| p.map_or(background, &f)).collect()
    }

    /// The mip chain of a baked level 0 by 2×2 box filtering, down to 1×1 (odd sizes
    /// round down, a missing row or column repeats the last one). While a level is
    /// protected ([`TileLayout::gutter_protects_up_to_level`]) its gutters average level-0
    /// gutter texels, i.e. the neighbouring facelets, so they are correct per level.
    pub fn mip_chain(&self, level0: &[[f32; 4]]) -> Vec<(UVec2, Vec<[f32; 4]>)> {
        let mut levels = vec![(self.size, level0.to_vec())];
        while let Some((size, img)) = levels.last() {
            if size.x <= 1 && size.y <= 1 {
                break;
            }
            let next = (*size / 2).max(UVec2::ONE);
            let mut out = Vec::with_capacity((next.x * next.y) as usize);
            for y in 0..next.y {
                for x in 0..next.x {
                    let mut acc = [0.0f32; 4];
                    for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                        let sx = (2 * x + dx).min(size.x - 1);
                        let sy = (2 * y + dy).min(size.y - 1);
                        // A short input reads as transparent black rather than panicking.
                        let t = img.get((sy * size.x + sx) as usize).copied().unwrap_or_default();
                        for (a, v) in acc.iter_mut().zip(t) {
                            *a += v * 0.25;
                        }
                    }
                    out.push(acc);
                }
            }
            levels.push((next, out));
        }
        levels
    }
}

#[cfg(test)]
mod tests;
