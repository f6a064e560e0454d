//! Reads of a framebuffer whose colour attachment is a texture of a base format other than
//! RGBA (LUMINANCE, LUMINANCE_ALPHA, INTENSITY, ALPHA, RED, RG, RGB; GL 3.0 compatibility
//! §4.3.2 and Mesa, which attach them): the backend stores such a texture as RGBA8,
//! expanded for sampling (L → L, L, L, 1: `BaseFormat::expand`), and a draw or clear
//! through the framebuffer writes all four channels, so a read would return L in G and B
//! and the cleared alpha of an RGB image. GL returns the attachment's components as
//! table 6.1 maps them (L → R = L, G = B = 0, A = 1; RGB → A = 1), the same mapping
//! glGetTexImage applies (`getteximage::texel`).

use crate::context::{Backend, GlContext};
use crate::pixels::BaseFormat;

impl<B: Backend> GlContext<B> {
    /// The base format of the read framebuffer's colour texture where a read must remap
    /// it (None: the window, a renderbuffer, or an RGBA texture).
    pub(crate) fn read_color_base(&self) -> Option<BaseFormat> {
        if self.capture.is_some() {
            return None;
        }
        let f = self.fbo.fbos.get(&self.fbo.read_bound)?.as_ref()?;
        let a = f.read_color()?;
        let (t, face) = crate::texture::image_target(a.target)?;
        let obj = self.textures.objects.get(&a.texture)?;
        (obj.target == Some(t)).then_some(())?;
        let base = obj.level(face, usize::try_from(a.level).ok()?)?.base;
        (base != BaseFormat::Rgba).then_some(base)
    }
}

/// Remaps RGBA8 pixels read from a colour buffer of base format `base` (table 6.1).
pub(crate) fn remap(base: BaseFormat, rgba: &mut [u8]) {
    for px in rgba.chunks_exact_mut(4) {
        let t = crate::getteximage::texel(base, px, 255);
        px.copy_from_slice(&t);
    }
}
