//! The real-GL side of ARB_map_buffer_range and glGetTexImage (ffvk-gl's `maprange.rs`,
//! `getteximage.rs`), copy-in/copy-out like glMapBuffer in `buffers.rs`.

use std::ffi::c_void;

use ffvk_gl::consts as c;
use ffvk_gl::pack::{image_bytes, PackLayout};
use ffvk_gl::GLenum;

use crate::RefGl;

impl RefGl {
    /// The pointer GL holds for the buffer mapped at `target` (null when none).
    fn map_pointer(&self, target: GLenum) -> *mut c_void {
        let mut p: *mut c_void = std::ptr::null_mut();
        let g = self.current();
        // SAFETY: context current; GL writes one pointer.
        unsafe { g.GetBufferPointerv(target, c::BUFFER_MAP_POINTER, (&mut p as *mut *mut c_void).cast_const()) };
        p
    }

    /// glMapBufferRange: a copy of the mapped bytes (zeros for a mapping without READ).
    pub(crate) fn map_buffer_range_impl(
        &mut self,
        target: GLenum,
        offset: isize,
        length: isize,
        access: u32,
    ) -> Option<Vec<u8>> {
        let g = self.current();
        // SAFETY: context current; scalar arguments; GL returns its pointer or null.
        let p = unsafe { g.MapBufferRange(target, offset, length, access) };
        if p.is_null() {
            return None;
        }
        let n = usize::try_from(length).unwrap_or(0);
        if access & c::MAP_READ_BIT == 0 {
            return Some(vec![0; n]);
        }
        // SAFETY: GL mapped `length` readable bytes at `p` until glUnmapBuffer.
        Some(unsafe { std::slice::from_raw_parts(p.cast::<u8>(), n) }.to_vec())
    }

    /// glFlushMappedBufferRange after copying that part of `mapping` into GL's mapping.
    pub(crate) fn flush_mapped_buffer_range_impl(
        &mut self,
        target: GLenum,
        offset: isize,
        length: isize,
        mapping: Option<&[u8]>,
    ) {
        let len = self.buffer_param(target, c::BUFFER_MAP_LENGTH).max(0) as usize;
        let p = self.map_pointer(target);
        if let (Some(m), Ok(o), Ok(n)) = (mapping, usize::try_from(offset), usize::try_from(length)) {
            let fits = o.checked_add(n).is_some_and(|e| e <= len && e <= m.len());
            if fits && !p.is_null() {
                // SAFETY: GL mapped `len` writable bytes at `p`; `o + n <= len`.
                unsafe { std::ptr::copy_nonoverlapping(m[o..].as_ptr(), p.cast::<u8>().add(o), n) };
            }
        }
        let g = self.current();
        // SAFETY: context current; scalar arguments.
        unsafe { g.FlushMappedBufferRange(target, offset, length) }
    }

    /// glGetTexImage into a buffer sized from the level's size and the PACK state, or
    /// into the bound pack buffer at `offset`.
    pub(crate) fn get_tex_image_impl(
        &mut self,
        target: GLenum,
        level: i32,
        format: GLenum,
        ty: GLenum,
        offset: usize,
    ) -> Vec<u8> {
        if self.get_int(c::PIXEL_PACK_BUFFER_BINDING) != 0 {
            let g = self.current();
            // SAFETY: context current; with a pack buffer bound the pointer is an offset.
            unsafe { g.GetTexImage(target, level, format, ty, offset as *mut c_void) };
            return Vec::new();
        }
        let cube = (c::TEXTURE_CUBE_MAP_POSITIVE_X..=c::TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&target);
        let max = if target == c::TEXTURE_3D { 12 } else { 15 };
        let known = cube || matches!(target, c::TEXTURE_1D | c::TEXTURE_2D | c::TEXTURE_3D);
        if !known || !(0..max).contains(&level) {
            // GL records its error before looking at the pointer; nothing is written.
            let g = self.current();
            // SAFETY: context current; a null pointer is never written through.
            unsafe { g.GetTexImage(target, level, format, ty, std::ptr::null_mut()) };
            return Vec::new();
        }
        let dim = |pname| {
            let mut v = 0;
            let g = self.current();
            // SAFETY: context current; valid target and level, so no error; one integer.
            unsafe { g.GetTexLevelParameteriv(target, level, pname, &mut v) };
            v.max(0) as usize
        };
        let (w, h, d) = (dim(c::TEXTURE_WIDTH), dim(c::TEXTURE_HEIGHT), dim(c::TEXTURE_DEPTH).max(1));
        let s = self.pack_store();
        let l = PackLayout {
            alignment: s.alignment,
            row_length: s.row_length,
            skip_rows: s.skip_rows,
            skip_pixels: s.skip_pixels,
            image_height: self.get_int(c::PACK_IMAGE_HEIGHT),
            skip_images: self.get_int(c::PACK_SKIP_IMAGES),
        };
        // Room for the largest pixel GL could write (RGBA FLOAT) whatever the pair.
        let exact = image_bytes(&l, w, h, d, format, ty);
        let room = exact.max(image_bytes(&l, w, h, d, c::RGBA, c::FLOAT)).unwrap_or(0);
        let n = exact.unwrap_or(room);
        let mut out = vec![0u8; room.max(16)];
        let g = self.current();
        // SAFETY: context current; `out` holds every byte GL writes for the level under
        // the PACK state just read.
        unsafe { g.GetTexImage(target, level, format, ty, out.as_mut_ptr().cast()) };
        out.truncate(n);
        out
    }
}
