//! Colour-index calls in ffvk's RGBA context (GL 2.1 §2.7, §4.2.2, §4.2.3, §2.8): the
//! current index (glIndex*), the clear index (glClearIndex), the index write mask
//! (glIndexMask) and the index array (glIndexPointer, GL_INDEX_ARRAY). In RGBA mode none
//! of them changes a pixel, exactly as in GL; they are state for glGet, PushAttrib and
//! display lists, with Mesa's (llvmpipe's) values and errors.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::statemore::MoreOp;
use crate::{ArrayData, GLenum};

/// The colour-buffer part of the index state (COLOR_BUFFER_BIT).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IndexState {
    /// GL_INDEX_CLEAR_VALUE: Mesa keeps an integer (the value given, truncated).
    pub clear: f32,
    /// GL_INDEX_WRITEMASK (all ones initially).
    pub mask: u32,
}

impl Default for IndexState {
    fn default() -> Self {
        Self { clear: 0.0, mask: u32::MAX }
    }
}

/// glIndexf (every glIndex form converts to float; allowed between glBegin and glEnd).
pub(crate) fn index_f<B: Backend>(ctx: &mut GlContext<B>, c: f32) {
    if ctx.record(|| crate::lists::ListOp::More(MoreOp::Index(c))) {
        return;
    }
    ctx.current.index = c;
}

/// glClearIndex.
pub(crate) fn clear_index<B: Backend>(ctx: &mut GlContext<B>, c: f32) {
    if ctx.record(|| crate::lists::ListOp::More(MoreOp::ClearIndex(c))) || ctx.in_begin() {
        return;
    }
    // Mesa stores (GLuint)c: the integer part (measured: 7.5 reads back as 7, -3.25 as -3).
    ctx.raster.index.clear = c.trunc();
}

/// glIndexMask.
pub(crate) fn index_mask<B: Backend>(ctx: &mut GlContext<B>, mask: u32) {
    if ctx.record(|| crate::lists::ListOp::More(MoreOp::IndexMask(mask))) || ctx.in_begin() {
        return;
    }
    ctx.raster.index.mask = mask;
}

/// glIndexPointer: UNSIGNED_BYTE, SHORT, INT, FLOAT or DOUBLE indices (GL 2.1 table 2.4);
/// executed at once (client state). Nothing reads the array in RGBA mode.
pub(crate) fn index_pointer<B: Backend>(ctx: &mut GlContext<B>, ty: GLenum, stride: i32, data: ArrayData<'_>) {
    if ctx.in_begin() {
        return;
    }
    if stride < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let t = match ty {
        gl::UNSIGNED_BYTE | gl::SHORT | gl::INT | gl::FLOAT | gl::DOUBLE => crate::enums::ArrayType::try_from(ty),
        _ => return ctx.set_error(gl::INVALID_ENUM),
    };
    let Ok(t) = t else { return ctx.set_error(gl::INVALID_ENUM) };
    let bound = ctx.buffers.array;
    let a = &mut ctx.client.index;
    a.size = 1;
    a.ty = t;
    a.stride = stride as usize;
    a.client.clear();
    match data {
        ArrayData::Client(b) => {
            a.buffer = 0;
            a.offset = 0;
            a.client.extend_from_slice(b);
        }
        ArrayData::Offset(o) => {
            a.buffer = bound;
            a.offset = o;
        }
    }
}

/// The glGet values of this module (None: not one of them).
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    let one = |v: f32| Some(vec![v]);
    let a = &ctx.client.index;
    match pname {
        gl::CURRENT_INDEX => one(ctx.current.index),
        gl::INDEX_CLEAR_VALUE => one(ctx.raster.index.clear),
        // Mesa answers the mask as a GLint (all ones is -1 in the float forms).
        gl::INDEX_WRITEMASK => one(ctx.raster.index.mask as i32 as f32),
        gl::INDEX_BITS => one(0.0),
        gl::INDEX_MODE => one(0.0),
        gl::RGBA_MODE => one(1.0),
        gl::INDEX_ARRAY_TYPE => one(a.ty.gl() as f32),
        gl::INDEX_ARRAY_STRIDE => one(a.stride as f32),
        gl::INDEX_ARRAY_BUFFER_BINDING => one(a.buffer as f32),
        _ => None,
    }
}

/// Integer values that a float cannot carry exactly (glGetIntegerv).
pub(crate) fn get_int<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<i32>> {
    match pname {
        gl::INDEX_WRITEMASK => Some(vec![ctx.raster.index.mask as i32]),
        _ => None,
    }
}
