//! Share groups: several GL contexts over one [`GlContext`] (one backend, one namespace).
//!
//! GL (2.1 appendix D) lets contexts share display lists, texture objects and buffer
//! objects; everything else is each context's own. ffvk keeps one `GlContext` per share
//! group: the shared objects stay in it, and a context's own state is a
//! [`PrivateState`] swapped in when that context becomes current
//! ([`GlContext::swap_private`]). Framebuffer objects (shared under EXT_framebuffer_object)
//! stay in the group as a whole, their binding included.

use crate::cmd::CommandList;
use crate::context::{Backend, BackendError, GlContext, NullBackend};
use crate::state::*;
use crate::GLenum;

/// One context's own state: everything GL does not share between contexts.
pub struct PrivateState {
    error: GLenum,
    transform: Transform,
    raster: Raster,
    lighting: Lighting,
    current: Current,
    client: ClientState,
    immediate: Immediate,
    attrib_stack: Vec<crate::attrib::Saved>,
    raster_pos: RasterPos,
    client_stack: Vec<crate::clientattrib::SavedClient>,
    select: crate::select::SelectState,
    units: [TexUnit; UNITS],
    active_unit: usize,
    extra_units: crate::imageunits::ExtraUnits,
    tex_unpack: crate::pixels::PixelStore,
    tex_pack: crate::pixels::PixelStore,
    images: crate::tex3d::ImageStore,
    /// Array, element, pack and unpack buffer bindings.
    buffer_bindings: [u32; 4],
}

/// A backend of a given size that executes nothing (to build GL's initial state).
struct Sized(u32, u32);

impl Backend for Sized {
    fn execute(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        NullBackend.execute(list)
    }
    fn read_rgba8(&mut self, list: &mut CommandList, rect: [i32; 4]) -> Result<Vec<u8>, BackendError> {
        NullBackend.read_rgba8(list, rect)
    }
    fn finish(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        NullBackend.finish(list)
    }
    fn framebuffer_size(&self) -> (u32, u32) {
        (self.0, self.1)
    }
}

impl PrivateState {
    /// GL's initial state of a new context whose first drawable is `w`×`h` (the viewport
    /// and scissor box cover it).
    pub fn initial(w: u32, h: u32) -> Self {
        let mut fresh = GlContext::new(Sized(w.max(1), h.max(1)));
        let mut p = Self {
            error: crate::consts::NO_ERROR,
            transform: Transform::new(1, 1),
            raster: Raster::new(1, 1),
            lighting: Lighting::default(),
            current: Current::default(),
            client: ClientState::default(),
            immediate: Immediate::default(),
            attrib_stack: Vec::new(),
            raster_pos: RasterPos::default(),
            client_stack: Vec::new(),
            select: Default::default(),
            units: Default::default(),
            active_unit: 0,
            extra_units: Default::default(),
            tex_unpack: Default::default(),
            tex_pack: Default::default(),
            images: Default::default(),
            buffer_bindings: [0; 4],
        };
        fresh.swap_private(&mut p);
        p
    }
}

impl<B: Backend> GlContext<B> {
    /// Exchanges this context's own state with `other` (the shared objects stay): makes
    /// another context of the share group current. Recorded work keeps the state it was
    /// recorded with, so nothing needs flushing first.
    pub fn swap_private(&mut self, other: &mut PrivateState) {
        use std::mem::swap;
        swap(&mut self.error, &mut other.error);
        swap(&mut self.transform, &mut other.transform);
        swap(&mut self.raster, &mut other.raster);
        swap(&mut self.lighting, &mut other.lighting);
        swap(&mut self.current, &mut other.current);
        swap(&mut self.client, &mut other.client);
        swap(&mut self.immediate, &mut other.immediate);
        swap(&mut self.attrib_stack, &mut other.attrib_stack);
        swap(&mut self.raster_pos, &mut other.raster_pos);
        swap(&mut self.client_stack, &mut other.client_stack);
        swap(&mut self.select, &mut other.select);
        swap(&mut self.textures.units, &mut other.units);
        swap(&mut self.textures.active, &mut other.active_unit);
        swap(&mut self.textures.extra, &mut other.extra_units);
        swap(&mut self.textures.unpack, &mut other.tex_unpack);
        swap(&mut self.textures.pack, &mut other.tex_pack);
        swap(&mut self.textures.images, &mut other.images);
        let b = &mut self.buffers;
        for (mine, theirs) in
            [&mut b.array, &mut b.element, &mut b.pack, &mut b.unpack].into_iter().zip(other.buffer_bindings.iter_mut())
        {
            swap(mine, theirs);
        }
        self.dirty();
    }
}

impl<B: Backend> GlContext<B> {
    /// The colour buffer the backend renders into (the default framebuffer unless a
    /// framebuffer object is bound) as RGBA8, rows bottom-first, after the pending work:
    /// for window-system layers (GLX pixmaps), untouched by the program's pack state.
    /// None when the backend fails.
    pub fn read_framebuffer_rgba8(&mut self) -> Option<Vec<u8>> {
        let (w, h) = self.backend.framebuffer_size();
        self.backend.read_rgba8(&mut self.list, [0, 0, w as i32, h as i32]).ok()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::consts as gl;
    use crate::Gl;

    /// Two contexts over one group: objects are seen by both, state is each one's own, and
    /// swapping back restores the first context's state.
    #[test]
    fn objects_shared_state_private() {
        let mut ctx = GlContext::new(NullBackend);
        ctx.enable(gl::LIGHTING);
        ctx.clear_color(0.5, 0.0, 0.0, 1.0);
        let tex = ctx.gen_textures(1)[0];
        ctx.bind_texture(gl::TEXTURE_2D, tex);
        let list = ctx.gen_lists(1);
        ctx.new_list(list, gl::COMPILE);
        ctx.end_list();
        // Context B, current for the first time: GL's initial state.
        let mut other = PrivateState::initial(16, 16);
        ctx.swap_private(&mut other);
        assert!(!ctx.is_enabled(gl::LIGHTING));
        assert_eq!(ctx.get_float_v(gl::COLOR_CLEAR_VALUE), vec![0.0; 4]);
        assert_eq!(ctx.get_integer_v(gl::TEXTURE_BINDING_2D), vec![0]);
        assert!(ctx.is_texture(tex) && ctx.is_list(list));
        ctx.disable(gl::CULL_FACE);
        // Back to A.
        ctx.swap_private(&mut other);
        assert!(ctx.is_enabled(gl::LIGHTING));
        assert_eq!(ctx.get_float_v(gl::COLOR_CLEAR_VALUE), vec![0.5, 0.0, 0.0, 1.0]);
        assert_eq!(ctx.get_integer_v(gl::TEXTURE_BINDING_2D), vec![tex as i32]);
        assert_eq!(ctx.get_error(), gl::NO_ERROR);
    }
}
