//! GL 2.0's texture units (GL 2.1 §2.7, §3.8.16): GL_MAX_TEXTURE_UNITS fixed-function units,
//! GL_MAX_TEXTURE_COORDS coordinate sets, GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS image units.
//! ffvk's units are llvmpipe's (8 fixed-function units with 8 coordinate sets, 192 image
//! units): glActiveTexture takes every image unit; the units from the eighth on hold texture
//! (and sampler) bindings and the LOD bias of TEXTURE_FILTER_CONTROL only — what a GLSL
//! sampler would read — and take no part in fixed-function texturing. Mesa's errors for
//! fixed-function state on such a unit (texture matrices, texgen, enables, current and
//! raster coordinates) are `fixed_unit`'s callers'. The extra units' state is stored
//! compactly: a vector that grows to the highest unit a program touched (empty for programs
//! that use eight units or fewer), so draws, which read the eight fixed-function units only,
//! pay nothing for it.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::texture::TexTarget;
use crate::GLenum;

/// GL_MAX_TEXTURE_UNITS and GL_MAX_TEXTURE_COORDS: the fixed-function units.
pub const FIXED_UNITS: usize = crate::state::UNITS;
/// GL_MAX_TEXTURE_IMAGE_UNITS and GL_MAX_VERTEX_TEXTURE_IMAGE_UNITS (llvmpipe's).
pub const IMAGE_UNITS: usize = 32;
/// GL_MAX_COMBINED_TEXTURE_IMAGE_UNITS (llvmpipe's): the range glActiveTexture takes.
pub const COMBINED_UNITS: usize = 192;

/// What an image unit beyond the fixed-function ones holds.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ImageUnit {
    /// Names bound to TEXTURE_1D, 2D, CUBE_MAP, 3D and RECTANGLE ([`slot`] order).
    pub bound: [u32; 5],
    /// The sampler object bound with glBindSampler.
    pub sampler: u32,
    /// GL_TEXTURE_LOD_BIAS of TEXTURE_FILTER_CONTROL (a per-unit state of every image unit).
    pub lod_bias: f32,
}

/// The image units from [`FIXED_UNITS`] on; unit `FIXED_UNITS + i` is `units[i]` (units
/// past the end hold GL's initial state).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ExtraUnits {
    units: Vec<ImageUnit>,
}

impl ExtraUnits {
    /// Image unit `unit` (>= FIXED_UNITS).
    pub fn get(&self, unit: usize) -> ImageUnit {
        self.units.get(unit - FIXED_UNITS).copied().unwrap_or_default()
    }

    /// Image unit `unit` (>= FIXED_UNITS) for writing; the store grows to hold it.
    pub fn get_mut(&mut self, unit: usize) -> &mut ImageUnit {
        let i = unit - FIXED_UNITS;
        if self.units.len() <= i {
            self.units.resize(i + 1, ImageUnit::default());
        }
        &mut self.units[i]
    }

    /// glDeleteTextures: bindings of `name` revert to the default object.
    pub fn unbind_texture(&mut self, name: u32) {
        for b in self.units.iter_mut().flat_map(|u| u.bound.iter_mut()) {
            if *b == name {
                *b = 0;
            }
        }
    }

    /// glDeleteSamplers: bindings of `name` revert to none.
    pub fn unbind_sampler(&mut self, name: u32) {
        for u in self.units.iter_mut().filter(|u| u.sampler == name) {
            u.sampler = 0;
        }
    }

    /// The texture bindings (glPopAttrib(TEXTURE_BIT) restores them; samplers and LOD bias
    /// stay as they are: samplers are in no group, and Mesa saves only the fixed-function
    /// units' environments).
    pub(crate) fn restore_bindings(&mut self, saved: &ExtraUnits) {
        let n = self.units.len().max(saved.units.len());
        for unit in FIXED_UNITS..FIXED_UNITS + n {
            let b = saved.get(unit).bound;
            if self.get(unit).bound != b {
                self.get_mut(unit).bound = b;
            }
        }
    }
}

/// [`ImageUnit::bound`]'s index of `t`.
pub const fn slot(t: TexTarget) -> usize {
    match t {
        TexTarget::Tex1D => 0,
        TexTarget::Tex2D => 1,
        TexTarget::CubeMap => 2,
        TexTarget::Tex3D => 3,
        TexTarget::Rect => 4,
    }
}

/// The name bound to `t` on image unit `unit` (0: the default object).
pub(crate) fn binding(tex: &crate::state::Textures, unit: usize, t: TexTarget) -> u32 {
    let Some(u) = tex.units.get(unit) else { return tex.extra.get(unit).bound[slot(t)] };
    match t {
        TexTarget::Tex1D => u.bound_1d,
        TexTarget::Tex2D => u.bound_2d,
        TexTarget::CubeMap => u.bound_cube,
        TexTarget::Tex3D => u.bound_3d,
        TexTarget::Rect => u.bound_rect,
    }
}

/// Binds `name` to `t` on image unit `unit`.
pub(crate) fn set_binding(tex: &mut crate::state::Textures, unit: usize, t: TexTarget, name: u32) {
    let Some(u) = tex.units.get_mut(unit) else { return tex.extra.get_mut(unit).bound[slot(t)] = name };
    match t {
        TexTarget::Tex1D => u.bound_1d = name,
        TexTarget::Tex2D => u.bound_2d = name,
        TexTarget::CubeMap => u.bound_cube = name,
        TexTarget::Tex3D => u.bound_3d = name,
        TexTarget::Rect => u.bound_rect = name,
    }
}

/// The sampler object bound to image unit `unit`.
pub(crate) fn sampler(tex: &crate::state::Textures, unit: usize) -> u32 {
    tex.units.get(unit).map_or_else(|| tex.extra.get(unit).sampler, |u| u.sampler)
}

/// Binds sampler `name` to image unit `unit`.
pub(crate) fn set_sampler(tex: &mut crate::state::Textures, unit: usize, name: u32) {
    match tex.units.get_mut(unit) {
        Some(u) => u.sampler = name,
        None => tex.extra.get_mut(unit).sampler = name,
    }
}

/// The active unit when it is a fixed-function one; otherwise records Mesa's
/// INVALID_OPERATION for `what` (texture matrices, texgen, per-unit enables and the
/// current/raster coordinate queries are fixed-function state, GL 2.1 §2.7).
#[track_caller]
pub(crate) fn fixed_unit<B: Backend>(ctx: &mut GlContext<B>, what: &str) -> Option<usize> {
    let unit = ctx.textures.active;
    if unit < FIXED_UNITS {
        return Some(unit);
    }
    ctx.set_error_why(
        gl::INVALID_OPERATION,
        format_args!("{what}: the active texture unit {unit} is not a fixed-function unit (GL_MAX_TEXTURE_COORDS is {FIXED_UNITS})"),
    );
    None
}

/// glTexEnv on an image unit beyond the fixed-function ones (the caller handled
/// GL_POINT_SPRITE): the LOD bias is stored; GL_TEXTURE_ENV has no state there and Mesa
/// ignores the call without an error (its comment: the spec's INVALID_OPERATION would break
/// glPopAttrib); other targets are INVALID_ENUM.
pub(crate) fn tex_env<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum, value: f32) {
    let unit = ctx.textures.active;
    match (target, pname) {
        (gl::TEXTURE_ENV, _) => {}
        (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS) => ctx.textures.extra.get_mut(unit).lod_bias = value,
        _ => ctx.set_error_why(
            gl::INVALID_ENUM,
            format_args!("target {} pname {}", crate::debug::enum_label(target), crate::debug::enum_label(pname)),
        ),
    }
}

/// glGetTexEnv on an image unit beyond the fixed-function ones (the caller handled
/// GL_POINT_SPRITE): the LOD bias; GL_TEXTURE_ENV writes nothing and records no error
/// (Mesa); other targets are INVALID_ENUM.
pub(crate) fn get_tex_env<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    pname: GLenum,
) -> Option<crate::combine::EnvValue> {
    match (target, pname) {
        (gl::TEXTURE_ENV, _) => None,
        (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS) => {
            Some(crate::combine::EnvValue::Float(ctx.textures.extra.get(ctx.textures.active).lod_bias))
        }
        _ => {
            ctx.set_error_why(
                gl::INVALID_ENUM,
                format_args!("target {} pname {}", crate::debug::enum_label(target), crate::debug::enum_label(pname)),
            );
            None
        }
    }
}

/// Whether glGet of `pname` reads a fixed-function unit's state through the active unit
/// (GL 2.1 tables 6.5, 6.6, 6.9: one per coordinate set); Mesa answers INVALID_OPERATION
/// on the image units beyond them.
pub(crate) fn is_coord_state(pname: GLenum) -> bool {
    matches!(
        pname,
        gl::TEXTURE_MATRIX | gl::TEXTURE_STACK_DEPTH | gl::CURRENT_TEXTURE_COORDS | gl::CURRENT_RASTER_TEXTURE_COORDS
    )
}

/// glGet of the texture-unit limits.
pub(crate) fn get_limit(pname: GLenum) -> Option<Vec<f32>> {
    let v = match pname {
        gl::MAX_TEXTURE_UNITS | gl::MAX_TEXTURE_COORDS => FIXED_UNITS,
        gl::MAX_TEXTURE_IMAGE_UNITS | gl::MAX_VERTEX_TEXTURE_IMAGE_UNITS => IMAGE_UNITS,
        gl::MAX_COMBINED_TEXTURE_IMAGE_UNITS => COMBINED_UNITS,
        _ => return None,
    };
    Some(vec![v as f32])
}
