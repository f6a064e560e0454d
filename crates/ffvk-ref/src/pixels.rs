//! Pixel transfers: uploads (padded to what GL reads), read-back (sized to what GL
//! writes under the current PACK state) and real GLU's mipmap builder.

use crate::pixel_layout;
use crate::RefGl;
use std::ffi::c_void;

/// GLU_OUT_OF_MEMORY: what gluBuild2DMipmaps reports when the image cannot be sized.
const GLU_OUT_OF_MEMORY: i32 = 100_902;

impl RefGl {
    /// glReadPixels into a buffer laid out by the current PACK state (rows bottom-first,
    /// each padded to PACK_ALIGNMENT; padding and skipped bytes are 0).
    pub(crate) fn read_pixels_impl(&mut self, x: i32, y: i32, w: i32, h: i32, format: u32, ty: u32) -> Vec<u8> {
        let store = self.pack_store();
        let mut out = Vec::new();
        let Some(len) = pixel_layout::pack_bytes(format, ty, w, h, store).filter(|&n| out.try_reserve_exact(n).is_ok())
        else {
            log::warn!("ffvk-ref: glReadPixels {w}x{h} is too large to allocate; skipped");
            return out;
        };
        out.resize(len, 0);
        let g = self.current();
        // SAFETY: context current; `out` holds every byte GL writes for this rectangle
        // under the PACK state just read (pixel_layout mirrors GL's packing rules, with
        // 16-byte pixels for pairs it does not know).
        unsafe { g.ReadPixels(x, y, w, h, format, ty, out.as_mut_ptr().cast()) };
        out
    }

    /// glReadPixels with `offset` as its pointer while a PIXEL_PACK_BUFFER is bound (GL
    /// writes the buffer); without one, a read into a buffer of our own, dropped.
    #[allow(clippy::too_many_arguments)] // glReadPixels' own parameters
    pub(crate) fn read_pixels_to_pack_buffer_impl(
        &mut self,
        x: i32,
        y: i32,
        w: i32,
        h: i32,
        format: u32,
        ty: u32,
        offset: usize,
    ) {
        const PIXEL_PACK_BUFFER_BINDING: u32 = 0x88ED;
        let mut bound = 0i32;
        let g = self.current();
        // SAFETY: context current; one integer is written.
        unsafe { g.GetIntegerv(PIXEL_PACK_BUFFER_BINDING, &mut bound) };
        if bound == 0 {
            let _ = self.read_pixels_impl(x, y, w, h, format, ty);
            return;
        }
        let g = self.current();
        // SAFETY: context current; with a pack buffer bound the pointer is an offset into
        // it, which GL checks against the buffer's size (no client memory is written).
        unsafe { g.ReadPixels(x, y, w, h, format, ty, offset as *mut c_void) };
    }

    /// GL_PIXEL_MAP_x_SIZE of `map` (0 for a name that is not a map), read without
    /// touching the error state GL's own call will set.
    pub(crate) fn pixel_map_size(&mut self, map: u32) -> usize {
        const I_TO_I: u32 = 0xC70;
        if !(I_TO_I..=I_TO_I + 9).contains(&map) {
            return 0;
        }
        let mut n = 0i32;
        let g = self.current();
        // SAFETY: context current; one integer is written.
        unsafe { g.GetIntegerv(map - I_TO_I + 0xCB0, &mut n) };
        n.clamp(0, 256) as usize
    }

    /// glDrawPixels with `pixels` padded to what GL reads.
    pub(crate) fn draw_pixels_impl(&mut self, w: i32, h: i32, format: u32, ty: u32, pixels: &[u8]) {
        let Some(src) = self.unpack_source(pixels, format, ty, w, h) else {
            log::warn!("ffvk-ref: glDrawPixels {w}x{h} too large; skipped");
            return;
        };
        let g = self.current();
        // SAFETY: context current; `src` covers every byte GL reads (unpack_source).
        unsafe { g.DrawPixels(w, h, format, ty, src.as_ptr().cast()) };
    }

    /// glTexImage2D; `None` pixels = undefined contents (a null pointer, as in GL).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn tex_image_2d_impl(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        width: i32,
        height: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    ) {
        let src = match pixels {
            None => None,
            Some(p) => {
                let src = self.unpack_source(p, format, ty, width, height);
                if src.is_none() {
                    // GL will reject such a size itself; a null source reads nothing.
                    log::warn!("ffvk-ref: glTexImage2D {width}x{height} too large; uploading no data");
                }
                src
            }
        };
        let ptr: *const c_void = src.as_deref().map_or(std::ptr::null(), |s| s.as_ptr().cast());
        let g = self.current();
        // SAFETY: context current; `ptr` is null or covers every byte GL reads.
        unsafe { g.TexImage2D(target, level, internal_format, width, height, border, format, ty, ptr) };
    }

    /// glTexSubImage2D with `pixels` padded to what GL reads.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn tex_sub_image_2d_impl(
        &mut self,
        target: u32,
        level: i32,
        xoffset: i32,
        yoffset: i32,
        width: i32,
        height: i32,
        format: u32,
        ty: u32,
        pixels: &[u8],
    ) {
        let Some(src) = self.unpack_source(pixels, format, ty, width, height) else {
            log::warn!("ffvk-ref: glTexSubImage2D {width}x{height} too large; skipped");
            return;
        };
        let g = self.current();
        // SAFETY: context current; `src` covers every byte GL reads (unpack_source).
        unsafe { g.TexSubImage2D(target, level, xoffset, yoffset, width, height, format, ty, src.as_ptr().cast()) };
    }

    /// glTexImage1D with `pixels` padded as for a 2D image of height 1.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn tex_image_1d_impl(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        width: i32,
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    ) {
        let src = pixels.and_then(|p| self.unpack_source(p, format, ty, width, 1));
        let ptr: *const c_void = src.as_deref().map_or(std::ptr::null(), |s| s.as_ptr().cast());
        let g = self.current();
        // SAFETY: context current; `ptr` is null or covers every byte GL reads.
        unsafe { g.TexImage1D(target, level, internal_format, width, border, format, ty, ptr) };
    }

    /// glTexSubImage1D with `pixels` padded to what GL reads.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn tex_sub_image_1d_impl(
        &mut self,
        target: u32,
        level: i32,
        xoffset: i32,
        width: i32,
        format: u32,
        ty: u32,
        pixels: &[u8],
    ) {
        let Some(src) = self.unpack_source(pixels, format, ty, width, 1) else { return };
        let g = self.current();
        // SAFETY: context current; `src` covers every byte GL reads (unpack_source).
        unsafe { g.TexSubImage1D(target, level, xoffset, width, format, ty, src.as_ptr().cast()) };
    }

    /// Real gluBuild2DMipmaps (it honours the UNPACK state, like GL).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn glu_build_2d_mipmaps_impl(
        &mut self,
        target: u32,
        internal_format: i32,
        width: i32,
        height: i32,
        format: u32,
        ty: u32,
        data: &[u8],
    ) -> i32 {
        let Some(src) = self.unpack_source(data, format, ty, width, height) else {
            return GLU_OUT_OF_MEMORY;
        };
        self.current();
        // SAFETY: our context is current (libGLU's GL calls go to it through libglvnd);
        // `src` covers every byte GLU reads for this image under the UNPACK state.
        unsafe { (self.glu.build_2d_mipmaps)(target, internal_format, width, height, format, ty, src.as_ptr().cast()) }
    }
}
