//! The per-vertex attributes of GL 1.4 (EXT_secondary_color, EXT_fog_coord): the current
//! secondary colour and fog coordinate, their arrays and glGet values.
//!
//! Both travel in every vertex ([`crate::cmd::Vertex::secondary`], `fog_coord`). The
//! secondary colour is added to the primary one when GL_COLOR_SUM is on and lighting off
//! (GL 2.1 §3.9; lit, the sum adds the separate specular colour as before); the fog
//! coordinate is the fog distance when GL_FOG_COORDINATE_SOURCE is GL_FOG_COORDINATE
//! (§3.10). Which of them a draw reads is in the vertex key (`color_sum`, `fog_coord`).
//! The edge-flag array lives here too (the flag itself is `edges.rs`'s).

use crate::arrays::Which;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::state::ClientArray;
use crate::{ArrayData, GLenum};

/// GL_SECONDARY_COLOR_ARRAY and GL_FOG_COORDINATE_ARRAY, with GL's initial sizes
/// (table 6.7: 3 and 1) and types (FLOAT).
#[derive(Clone, Debug, PartialEq)]
pub struct ExtraArrays {
    /// GL_SECONDARY_COLOR_ARRAY.
    pub secondary: ClientArray,
    /// GL_FOG_COORDINATE_ARRAY.
    pub fog: ClientArray,
    /// GL_EDGE_FLAG_ARRAY (GLboolean bytes; read by the polygon-mode outlines).
    pub edge: ClientArray,
}

impl Default for ExtraArrays {
    fn default() -> Self {
        Self {
            secondary: ClientArray { size: 3, ..ClientArray::default() },
            fog: ClientArray { size: 1, ..ClientArray::default() },
            edge: ClientArray { size: 1, ty: crate::enums::ArrayType::UnsignedByte, ..ClientArray::default() },
        }
    }
}

/// glSecondaryColor3f (alpha becomes 1, as Mesa stores it; integer forms are normalised by
/// the callers, as for glColor).
pub(crate) fn secondary_color3f<B: Backend>(ctx: &mut GlContext<B>, r: f32, g: f32, b: f32) {
    let c = [r, g, b, 1.0];
    ctx.record(|| crate::lists::ListOp::SecondaryColor(c));
    ctx.current.secondary = c;
}

/// glFogCoordf.
pub(crate) fn fog_coord_f<B: Backend>(ctx: &mut GlContext<B>, c: f32) {
    ctx.record(|| crate::lists::ListOp::FogCoord(c));
    ctx.current.fog_coord = c;
}

/// glSecondaryColorPointer of any type (integers normalised).
pub(crate) fn secondary_color_pointer<B: Backend>(
    ctx: &mut GlContext<B>,
    size: i32,
    ty: GLenum,
    stride: i32,
    data: ArrayData<'_>,
) {
    crate::arrays::pointer(ctx, Which::Secondary, size, ty, stride, data)
}

/// glFogCoordPointer (FLOAT or DOUBLE).
pub(crate) fn fog_coord_pointer<B: Backend>(ctx: &mut GlContext<B>, ty: GLenum, stride: i32, data: ArrayData<'_>) {
    crate::arrays::pointer(ctx, Which::FogCoord, 1, ty, stride, data)
}

/// glEdgeFlagPointer (GLboolean bytes, from client memory or an ARRAY_BUFFER offset).
pub(crate) fn edge_flag_pointer<B: Backend>(ctx: &mut GlContext<B>, stride: i32, data: ArrayData<'_>) {
    crate::arrays::pointer(ctx, Which::EdgeFlag, 1, gl::UNSIGNED_BYTE, stride, data)
}

/// The glGet values of this module (None: not one of them).
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    let (cur, x) = (&ctx.current, &ctx.client.extra);
    let one = |v: usize| Some(vec![v as f32]);
    match pname {
        gl::CURRENT_SECONDARY_COLOR => Some(cur.secondary.to_vec()),
        gl::CURRENT_FOG_COORDINATE => Some(vec![cur.fog_coord]),
        gl::SECONDARY_COLOR_ARRAY_SIZE => one(x.secondary.size),
        gl::SECONDARY_COLOR_ARRAY_TYPE => Some(vec![x.secondary.ty.gl() as f32]),
        gl::SECONDARY_COLOR_ARRAY_STRIDE => one(x.secondary.stride),
        gl::SECONDARY_COLOR_ARRAY_BUFFER_BINDING => one(x.secondary.buffer as usize),
        gl::FOG_COORDINATE_ARRAY_TYPE => Some(vec![x.fog.ty.gl() as f32]),
        gl::FOG_COORDINATE_ARRAY_STRIDE => one(x.fog.stride),
        gl::FOG_COORDINATE_ARRAY_BUFFER_BINDING => one(x.fog.buffer as usize),
        gl::EDGE_FLAG_ARRAY_STRIDE => one(x.edge.stride),
        gl::EDGE_FLAG_ARRAY_BUFFER_BINDING => one(x.edge.buffer as usize),
        _ => None,
    }
}
