//! Texture objects: per-face, per-level image metadata, parameters and GL 2.1's
//! completeness rules (§3.8.10). Texel data lives with the backend; this is the GL state.

#[cfg(test)]
use crate::consts as gl;
use crate::enums::{ImageTarget, MagFilter, MinFilter, StrCoord, Wrap};
use crate::pixels::BaseFormat;
use crate::GLenum;

/// Number of mip levels ffvk tracks (GL_MAX_TEXTURE_SIZE = 2^(MAX_LEVELS-1)).
pub const MAX_LEVELS: usize = 15;
/// GL_MAX_TEXTURE_SIZE.
pub const MAX_TEXTURE_SIZE: i32 = 1 << (MAX_LEVELS - 1);
/// GL_MAX_CUBE_MAP_TEXTURE_SIZE.
pub const MAX_CUBE_SIZE: i32 = MAX_TEXTURE_SIZE;
/// Mip levels of a 3D texture: llvmpipe's (LP_MAX_TEXTURE_3D_LEVELS).
pub const MAX_3D_LEVELS: usize = 12;
/// GL_MAX_3D_TEXTURE_SIZE as llvmpipe reports it (lavapipe's maxImageDimension3D is the
/// same 2048; a device with less fails the allocation, reported as GL_OUT_OF_MEMORY).
pub const MAX_3D_TEXTURE_SIZE: i32 = 1 << (MAX_3D_LEVELS - 1);

/// The kind of a texture object (fixed by its first bind): the GL enum itself.
pub use crate::enums::TextureTarget as TexTarget;

impl TexTarget {
    /// From a bind target; None = INVALID_ENUM.
    pub fn from_gl(target: GLenum) -> Option<Self> {
        Self::try_from(target).ok()
    }
    /// Number of faces.
    pub fn faces(self) -> usize {
        match self {
            Self::Tex1D | Self::Tex2D | Self::Tex3D | Self::Rect => 1,
            Self::CubeMap => 6,
        }
    }
}

/// An image target of glTexImage2D: the object kind plus the face.
pub fn image_target(target: GLenum) -> Option<(TexTarget, usize)> {
    match ImageTarget::try_from(target).ok()? {
        ImageTarget::Tex2D => Some((TexTarget::Tex2D, 0)),
        ImageTarget::Rect => Some((TexTarget::Rect, 0)),
        ImageTarget::CubeFace(f) => Some((TexTarget::CubeMap, f.index())),
    }
}

/// The image target of a glTexImage1D-family call (`one_d`: GL_TEXTURE_1D only) or of a
/// glTexImage2D-family call (`one_d` false: [`image_target`]'s).
pub fn image_target_of(target: GLenum, one_d: bool) -> Option<(TexTarget, usize)> {
    match (one_d, target) {
        (true, crate::consts::TEXTURE_1D) => Some((TexTarget::Tex1D, 0)),
        (true, _) => None,
        (false, t) => image_target(t),
    }
}

/// Any image target of either family.
pub fn image_target_any(target: GLenum) -> Option<(TexTarget, usize)> {
    image_target_of(target, true).or_else(|| image_target(target))
}

/// One level image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Level {
    /// Width.
    pub width: u32,
    /// Height.
    pub height: u32,
    /// Depth (1 unless a 3D texture's level).
    pub depth: u32,
    /// Base internal format.
    pub base: BaseFormat,
    /// The internal format as given (for queries).
    pub internal: i32,
}

/// A texture object's sampler state (GL 2.1 table 6.16, defaults per p.181): what the
/// context stores, what a draw carries to the renderer, and what
/// [`crate::typed::TypedGl::apply_sampler_params`] applies (its builder methods name only
/// what differs from GL's initial state).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexParams {
    /// GL_TEXTURE_MIN_FILTER.
    pub min_filter: MinFilter,
    /// GL_TEXTURE_MAG_FILTER.
    pub mag_filter: MagFilter,
    /// GL_TEXTURE_WRAP_S, _T, _R.
    pub wrap: [Wrap; 3],
    /// GL_TEXTURE_BORDER_COLOR (clamped to [0,1] as GL 2.1 stores it).
    pub border: [f32; 4],
    /// GL_TEXTURE_MIN_LOD.
    pub min_lod: f32,
    /// GL_TEXTURE_MAX_LOD.
    pub max_lod: f32,
    /// GL_TEXTURE_BASE_LEVEL.
    pub base_level: i32,
    /// GL_TEXTURE_MAX_LEVEL.
    pub max_level: i32,
    /// GL_TEXTURE_LOD_BIAS (object part).
    pub lod_bias: f32,
    /// GL_GENERATE_MIPMAP.
    pub generate_mipmap: bool,
    /// GL_TEXTURE_SWIZZLE_R, _G, _B, _A (EXT/ARB_texture_swizzle).
    pub swizzle: [crate::enums::Swizzle; 4],
    /// DEPTH_TEXTURE_MODE, TEXTURE_COMPARE_MODE and _FUNC (ARB_depth_texture, ARB_shadow).
    pub depth: crate::shadow::DepthParams,
}

impl Default for TexParams {
    fn default() -> Self {
        Self::new()
    }
}

/// Levels are `u32` in the builder but `GLint` in the state; past `i32::MAX` (never a real
/// level) saturating keeps the meaning "no limit" instead of wrapping negative.
const fn level_param(level: u32) -> i32 {
    if level > i32::MAX as u32 {
        i32::MAX
    } else {
        level as i32
    }
}

impl TexParams {
    /// GL's initial sampler state.
    pub const fn new() -> Self {
        Self {
            min_filter: MinFilter::NearestMipmapLinear,
            mag_filter: MagFilter::Linear,
            wrap: [Wrap::Repeat; 3],
            border: [0.0; 4],
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            generate_mipmap: false,
            swizzle: crate::enums::Swizzle::IDENTITY,
            depth: crate::shadow::DepthParams::new(),
        }
    }

    /// Whether the MIN filter uses mip-maps.
    pub const fn mipmapped(&self) -> bool {
        self.min_filter.uses_mipmaps()
    }

    /// Sets the minification filter.
    pub const fn min(mut self, min: MinFilter) -> Self {
        self.min_filter = min;
        self
    }

    /// Sets the magnification filter.
    pub const fn mag(mut self, mag: MagFilter) -> Self {
        self.mag_filter = mag;
        self
    }

    /// Sets both filters.
    pub const fn filters(self, min: MinFilter, mag: MagFilter) -> Self {
        self.min(min).mag(mag)
    }

    /// Sets the wrap mode of S, T and R alike.
    pub const fn wrap(mut self, wrap: Wrap) -> Self {
        self.wrap = [wrap; 3];
        self
    }

    /// Sets the wrap mode of one coordinate.
    pub const fn wrap_coord(mut self, coord: StrCoord, wrap: Wrap) -> Self {
        self.wrap[coord.index()] = wrap;
        self
    }

    /// Sets the border colour (GL clamps it to [0, 1] when applied).
    pub const fn border(mut self, rgba: [f32; 4]) -> Self {
        self.border = rgba;
        self
    }

    /// Sets GL_TEXTURE_MIN_LOD and GL_TEXTURE_MAX_LOD.
    pub const fn lod_range(mut self, min: f32, max: f32) -> Self {
        self.min_lod = min;
        self.max_lod = max;
        self
    }

    /// Sets GL_TEXTURE_BASE_LEVEL and GL_TEXTURE_MAX_LEVEL.
    pub const fn levels(mut self, base: u32, max: u32) -> Self {
        self.base_level = level_param(base);
        self.max_level = level_param(max);
        self
    }

    /// Sets the object's GL_TEXTURE_LOD_BIAS (the unit's is
    /// [`crate::typed::TypedGl::set_unit_lod_bias`]).
    pub const fn lod_bias(mut self, bias: f32) -> Self {
        self.lod_bias = bias;
        self
    }
}

/// A texture object.
#[derive(Clone, Debug)]
pub struct TextureObject {
    /// Backend identity: never reused, unlike GL names.
    pub id: u64,
    /// Kind, once bound.
    pub target: Option<TexTarget>,
    /// `faces[face][level]`.
    pub faces: Vec<Vec<Option<Level>>>,
    /// Parameters.
    pub params: TexParams,
    /// ffvk's polycube index attached to a 2D texture (`Gl::polycube_image`; not GL).
    pub polycube: Option<crate::polycube::PolycubeParams>,
    /// GL_TEXTURE_PRIORITY (state only: every texture stays resident; `residency.rs`).
    pub priority: f32,
    /// GL_TEXTURE_IMMUTABLE_LEVELS: the level count glTexStorage gave (0 = mutable;
    /// TEXTURE_IMMUTABLE_FORMAT is whether it is set). `texstorage.rs`.
    pub immutable_levels: u32,
}

/// The level range a complete texture samples.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Completeness {
    /// levelbase.
    pub base: u32,
    /// q: the last level sampled (= base when not mip-mapped).
    pub last: u32,
    /// Base format of the levelbase image.
    pub format: BaseFormat,
    /// levelbase size.
    pub size: (u32, u32),
    /// levelbase depth (1 unless 3D).
    pub depth: u32,
}

impl TextureObject {
    /// A fresh object without a kind.
    pub fn new(id: u64) -> Self {
        Self {
            id,
            target: None,
            faces: Vec::new(),
            params: TexParams::default(),
            polycube: None,
            priority: 1.0,
            immutable_levels: 0,
        }
    }

    /// Fixes the kind at first bind.
    pub fn set_target(&mut self, t: TexTarget) {
        if self.target.is_none() {
            self.target = Some(t);
            self.faces = vec![vec![None; MAX_LEVELS]; t.faces()];
            if t == TexTarget::Rect {
                self.params = crate::texrect::initial_params();
            }
        }
    }

    /// The level image, if specified.
    pub fn level(&self, face: usize, level: usize) -> Option<&Level> {
        self.faces.get(face)?.get(level)?.as_ref()
    }

    /// GL 2.1 §3.8.10 completeness (cube completeness for cube maps) for the current
    /// parameters; None = incomplete (fixed function: the unit is disabled).
    pub fn completeness(&self) -> Option<Completeness> {
        self.completeness_with(&self.params)
    }

    /// [`Self::completeness`] sampled with `p` (a bound sampler object's merged state).
    pub fn completeness_with(&self, p: &TexParams) -> Option<Completeness> {
        if p.base_level < 0 || p.base_level as usize >= MAX_LEVELS || p.base_level > p.max_level {
            return None;
        }
        let base = p.base_level as usize;
        let b = *self.level(0, base)?;
        if b.width == 0 || b.height == 0 || b.depth == 0 {
            return None;
        }
        let nfaces = self.faces.len();
        for f in 1..nfaces {
            let l = self.level(f, base)?;
            if l.width != b.width || l.height != b.height || l.base != b.base || l.width != l.height {
                return None;
            }
        }
        if nfaces == 6 && b.width != b.height {
            return None;
        }
        let mut last = base;
        if p.mipmapped() {
            // A 3D chain halves the depth too: it ends when all three sizes reach 1.
            let p_max = base + (b.width.max(b.height).max(b.depth) as f32).log2().floor() as usize;
            let q = p_max.min(p.max_level.max(0) as usize).min(MAX_LEVELS - 1);
            for level in base..=q {
                let shift = level - base;
                let (w, h, d) = ((b.width >> shift).max(1), (b.height >> shift).max(1), (b.depth >> shift).max(1));
                for f in 0..nfaces {
                    let l = self.level(f, level)?;
                    if l.width != w || l.height != h || l.depth != d || l.base != b.base {
                        return None;
                    }
                }
            }
            last = q;
        }
        Some(Completeness {
            base: base as u32,
            last: last as u32,
            format: b.base,
            size: (b.width, b.height),
            depth: b.depth,
        })
    }

    /// Size (width, height, depth) of level 0 of the backing image chain implied by a level
    /// image: the backend allocates a full chain anchored there.
    pub fn chain_anchor(&self) -> Option<(u32, u32, u32)> {
        for face in &self.faces {
            for (level, l) in face.iter().enumerate() {
                if let Some(l) = l {
                    // Only a 3D chain halves its depth.
                    let depth = if self.target == Some(TexTarget::Tex3D) { l.depth << level } else { 1 };
                    return Some((l.width << level, l.height << level, depth));
                }
            }
        }
        None
    }

    /// Whether the chain is a depth texture's: the level that anchors it has a depth (or
    /// depth-stencil) internal format, so the backend stores it in the depth-stencil format.
    pub fn chain_is_depth(&self) -> bool {
        let first = self.faces.iter().flat_map(|f| f.iter()).flatten().next();
        first.is_some_and(|l| crate::depthtex::is_depth_internal(l.internal))
    }

    /// How the chain is stored, by its first level's internal format (as
    /// [`Self::chain_is_depth`] decides the depth chain): 16 bits a component for
    /// `wide.rs`'s formats, the depth-stencil format for depth formats.
    pub fn chain_storage(&self) -> crate::cmd::ChainStorage {
        use crate::cmd::ChainStorage;
        let first = self.faces.iter().flat_map(|f| f.iter()).flatten().next();
        match first.map(|l| l.internal) {
            Some(i) if crate::depthtex::is_depth32(i) => ChainStorage::Depth32,
            Some(i) if i as crate::GLenum == crate::depthtex::DEPTH32F_STENCIL8 => ChainStorage::Depth32Stencil,
            Some(i) if crate::depthtex::is_depth_internal(i) => ChainStorage::DepthStencil,
            Some(i) if crate::wide::is_wide(i) => ChainStorage::Rgba16,
            Some(i) if crate::srgb::is_srgb(i) => ChainStorage::Srgb8,
            _ => ChainStorage::Rgba8,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lvl(w: u32, h: u32) -> Option<Level> {
        Some(Level { width: w, height: h, depth: 1, base: BaseFormat::Rgba, internal: gl::RGBA as i32 })
    }

    #[test]
    fn default_min_filter_needs_full_chain() {
        let mut t = TextureObject::new(1);
        t.set_target(TexTarget::Tex2D);
        t.faces[0][0] = lvl(4, 4);
        assert!(t.completeness().is_none(), "only level 0 with NEAREST_MIPMAP_LINEAR is incomplete");
        t.faces[0][1] = lvl(2, 2);
        t.faces[0][2] = lvl(1, 1);
        assert_eq!(t.completeness().map(|c| c.last), Some(2));
        t.params.max_level = 1;
        assert_eq!(t.completeness().map(|c| c.last), Some(1));
        t.params.min_filter = MinFilter::Linear;
        t.faces[0][1] = lvl(3, 3);
        assert_eq!(t.completeness().map(|c| c.last), Some(0));
    }

    #[test]
    fn cube_needs_square_equal_faces() {
        let mut t = TextureObject::new(1);
        t.set_target(TexTarget::CubeMap);
        t.params.min_filter = MinFilter::Nearest;
        for f in 0..6 {
            t.faces[f][0] = lvl(8, 8);
        }
        assert!(t.completeness().is_some());
        t.faces[3][0] = lvl(4, 4);
        assert!(t.completeness().is_none());
    }
}
