//! glPushClientAttrib / glPopClientAttrib (GL 2.1 §6.1.14): the client attribute stack,
//! GL_MAX_CLIENT_ATTRIB_STACK_DEPTH (16, as llvmpipe) entries deep. Client state is not
//! compiled into display lists: both calls execute at once, also while a list is compiled.
//!
//! What each group holds, as Mesa (llvmpipe) saves it (measured):
//! - CLIENT_PIXEL_STORE_BIT: the pack and unpack pixel-store state and the
//!   PIXEL_PACK/UNPACK_BUFFER bindings;
//! - CLIENT_VERTEX_ARRAY_BIT: every vertex array (enable, size, type, stride, pointer and
//!   its buffer binding), the client-active texture unit, ARRAY_BUFFER_BINDING and
//!   ELEMENT_ARRAY_BUFFER_BINDING. Bindings come back as saved, also the name of a buffer
//!   deleted since the push (Mesa keeps the object alive for the saved state; ffvk has no
//!   object behind the name then, so draws read nothing from it).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::GLbitfield;

/// GL_MAX_CLIENT_ATTRIB_STACK_DEPTH.
pub const MAX_DEPTH: usize = 16;

/// One pushed entry.
#[derive(Clone, Debug)]
pub(crate) struct SavedClient {
    pixel: Option<PixelGroup>,
    arrays: Option<ArrayGroup>,
}

#[derive(Clone, Debug)]
struct PixelGroup {
    pack: crate::pixels::PixelStore,
    unpack: crate::pixels::PixelStore,
    pack_buffer: u32,
    unpack_buffer: u32,
}

#[derive(Clone, Debug)]
struct ArrayGroup {
    client: crate::state::ClientState,
    array_buffer: u32,
    element_buffer: u32,
}

/// glPushClientAttrib (any mask is accepted; bits beyond the two groups save nothing).
pub(crate) fn push_client_attrib<B: Backend>(ctx: &mut GlContext<B>, mask: GLbitfield) {
    if ctx.in_begin() {
        return;
    }
    if ctx.client_stack.len() >= MAX_DEPTH {
        return ctx.set_error(gl::STACK_OVERFLOW);
    }
    let (t, b) = (&ctx.textures, &ctx.buffers);
    let pixel = (mask & gl::CLIENT_PIXEL_STORE_BIT != 0).then_some(PixelGroup {
        pack: t.pack,
        unpack: t.unpack,
        pack_buffer: b.pack,
        unpack_buffer: b.unpack,
    });
    let arrays = (mask & gl::CLIENT_VERTEX_ARRAY_BIT != 0).then(|| ArrayGroup {
        client: ctx.client.clone(),
        array_buffer: b.array,
        element_buffer: b.element,
    });
    ctx.client_stack.push(SavedClient { pixel, arrays });
}

/// glPopClientAttrib.
pub(crate) fn pop_client_attrib<B: Backend>(ctx: &mut GlContext<B>) {
    if ctx.in_begin() {
        return;
    }
    let Some(s) = ctx.client_stack.pop() else { return ctx.set_error(gl::STACK_UNDERFLOW) };
    if let Some(p) = s.pixel {
        (ctx.textures.pack, ctx.textures.unpack) = (p.pack, p.unpack);
        (ctx.buffers.pack, ctx.buffers.unpack) = (p.pack_buffer, p.unpack_buffer);
    }
    if let Some(a) = s.arrays {
        ctx.client = a.client;
        (ctx.buffers.array, ctx.buffers.element) = (a.array_buffer, a.element_buffer);
    }
    ctx.dirty();
}

/// GL_CLIENT_ATTRIB_STACK_DEPTH and its maximum (None: not one of them).
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: crate::GLenum) -> Option<Vec<f32>> {
    match pname {
        gl::CLIENT_ATTRIB_STACK_DEPTH => Some(vec![ctx.client_stack.len() as f32]),
        gl::MAX_CLIENT_ATTRIB_STACK_DEPTH => Some(vec![MAX_DEPTH as f32]),
        _ => None,
    }
}
