//! 3D texture uploads on real GL: the client image padded to every byte GL reads under
//! the UNPACK state, IMAGE_HEIGHT and SKIP_IMAGES included.

use std::borrow::Cow;
use std::ffi::c_void;

use crate::RefGl;
use ffvk_gl::consts as c;

impl RefGl {
    /// `data` padded (with zeros) to what a `w`×`h`×`d` upload reads: slice z starts
    /// (SKIP_IMAGES + z) images of IMAGE_HEIGHT (or `h`) rows in, so the whole image reads
    /// like a 2D image of (SKIP_IMAGES + d − 1)·rows + `h` rows. None = too large to pad.
    fn unpack_source_3d<'a>(
        &self,
        data: &'a [u8],
        format: u32,
        ty: u32,
        (w, h, d): (i32, i32, i32),
    ) -> Option<Cow<'a, [u8]>> {
        if w <= 0 || h <= 0 || d <= 0 {
            return Some(Cow::Borrowed(data));
        }
        let image_height = self.get_int(c::UNPACK_IMAGE_HEIGHT);
        let skip = self.get_int(c::UNPACK_SKIP_IMAGES).max(0);
        let rows = if image_height > 0 { image_height } else { h };
        let total = i64::from(skip + d - 1) * i64::from(rows) + i64::from(h);
        self.unpack_source(data, format, ty, w, i32::try_from(total).ok()?)
    }

    /// glTexImage3D with `pixels` padded to what GL reads.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn tex_image_3d_impl(
        &mut self,
        target: u32,
        level: i32,
        internal_format: i32,
        size: (i32, i32, i32),
        border: i32,
        format: u32,
        ty: u32,
        pixels: Option<&[u8]>,
    ) {
        let src = pixels.and_then(|p| self.unpack_source_3d(p, format, ty, size));
        let ptr: *const c_void = src.as_deref().map_or(std::ptr::null(), |s| s.as_ptr().cast());
        let (w, h, d) = size;
        let g = self.current();
        // SAFETY: context current; `ptr` is null or covers every byte GL reads.
        unsafe { g.TexImage3D(target, level, internal_format, w, h, d, border, format, ty, ptr) };
    }

    /// glTexSubImage3D with `pixels` padded to what GL reads.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn tex_sub_image_3d_impl(
        &mut self,
        target: u32,
        level: i32,
        (x, y, z): (i32, i32, i32),
        size: (i32, i32, i32),
        format: u32,
        ty: u32,
        pixels: &[u8],
    ) {
        let Some(src) = self.unpack_source_3d(pixels, format, ty, size) else { return };
        let (w, h, d) = size;
        let g = self.current();
        // SAFETY: context current; `src` covers every byte GL reads (unpack_source_3d).
        unsafe { g.TexSubImage3D(target, level, x, y, z, w, h, d, format, ty, src.as_ptr().cast()) };
    }
}
