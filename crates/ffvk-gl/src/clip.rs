//! User clip planes (GL 2.1 §2.12): glClipPlane, glGetClipPlane and CLIP_PLANE0..7. A plane
//! is transformed by the inverse modelview when it is specified and kept in eye space; the
//! vertex stage writes `gl_ClipDistance` = plane · eye position for each enabled plane.

use glam::{DVec4, Vec4};

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::GLenum;

/// GL_MAX_CLIP_PLANES (llvmpipe's value).
pub const MAX_CLIP_PLANES: usize = crate::state::CLIP_PLANES;

/// The clip-plane part of the transform group (GL_TRANSFORM_BIT, enables in ENABLE_BIT).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ClipPlanes {
    /// GL_CLIP_PLANEi enables.
    pub enabled: [bool; MAX_CLIP_PLANES],
    /// Planes in eye space (initially all zero).
    pub planes: [Vec4; MAX_CLIP_PLANES],
}

impl ClipPlanes {
    /// Enabled planes as a bit mask (bit i = plane i).
    pub fn mask(&self) -> u8 {
        self.enabled.iter().enumerate().fold(0, |m, (i, &e)| if e { m | 1 << i } else { m })
    }

    /// The uniform values.
    pub fn uniforms(&self) -> [[f32; 4]; MAX_CLIP_PLANES] {
        self.planes.map(|p| p.to_array())
    }
}

/// A user clip plane, GL_CLIP_PLANE0..7 (the typed form of the token).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ClipPlaneId(u8);

impl ClipPlaneId {
    /// GL_CLIP_PLANE`index`; None unless `index < 8`.
    pub const fn new(index: u8) -> Option<Self> {
        if (index as usize) < MAX_CLIP_PLANES {
            Some(Self(index))
        } else {
            None
        }
    }

    /// The GL enum value.
    pub const fn gl(self) -> GLenum {
        gl::CLIP_PLANE0 + self.0 as GLenum
    }
}

/// The plane index a CLIP_PLANEi token names.
pub(crate) fn index(cap: GLenum) -> Option<usize> {
    cap.checked_sub(gl::CLIP_PLANE0).map(|i| i as usize).filter(|&i| i < MAX_CLIP_PLANES)
}

/// glClipPlane.
pub(crate) fn clip_plane<B: Backend>(ctx: &mut GlContext<B>, plane: GLenum, eq: [f64; 4]) {
    if ctx.record(|| crate::lists::ListOp::ClipPlane(plane, eq)) || ctx.in_begin() {
        return;
    }
    let Some(i) = index(plane) else { return ctx.set_error(gl::INVALID_ENUM) };
    // Eye-space plane = plane · M⁻¹ (a row vector). In double: Mesa's float inverse of
    // rotations differs in the last bits, so the values match it to about 1e-7.
    let inv = ctx.transform.modelview.top().as_dmat4().inverse();
    let p = (inv.transpose() * DVec4::from_array(eq)).as_vec4();
    if ctx.raster.clip.planes[i] != p {
        ctx.raster.clip.planes[i] = p;
        ctx.dirty();
    }
}

/// glGetClipPlane (not compiled into lists: a query).
pub(crate) fn get_clip_plane<B: Backend>(ctx: &mut GlContext<B>, plane: GLenum) -> Vec<f64> {
    if ctx.in_begin() {
        return Vec::new();
    }
    let Some(i) = index(plane) else {
        ctx.set_error(gl::INVALID_ENUM);
        return Vec::new();
    };
    ctx.raster.clip.planes[i].to_array().map(f64::from).to_vec()
}

/// Whether a raster position in eye space survives every enabled plane (GL clips the
/// raster position like a point: a clipped one is invalid).
pub fn keeps(c: &ClipPlanes, eye: Vec4) -> bool {
    c.enabled.iter().zip(&c.planes).all(|(&on, p)| !on || p.dot(eye) >= 0.0)
}
