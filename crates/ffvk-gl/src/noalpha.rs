//! Colour attachments without alpha (RGB textures and renderbuffers: RGB, RGB8, RGB5, R3_G3_B2,
//! RGB16, …): GL 2.1 §4.1.8 reads a destination alpha of 1 from a buffer that has none, and
//! ALPHA_BITS is 0. The backend stores such an image as RGBA (8 or 16 bits), so on its own a
//! draw would store the fragment's alpha and DST_ALPHA blending would see it.
//!
//! Two parts, both as Mesa's state tracker does (`st_atom_blend.c` `fix_xrgb_alpha`, and the
//! colour mask it narrows for formats without alpha):
//! - blend factors that read the destination alpha are replaced by the constant it would be
//!   (DST_ALPHA → ONE, ONE_MINUS_DST_ALPHA → ZERO, SRC_ALPHA_SATURATE → ZERO: min(As, 1 − 1)),
//!   which is right whatever the stored alpha is (an image allocated without data included);
//! - draws do not write alpha and clears write 1, so the stored alpha stays the 1 that an
//!   RGB upload expands to, which sampling the texture afterwards and read-backs rely on.
//!
//! Only the factor substitution is exact by itself: it is what makes blending right even
//! where the stored alpha is not 1, so the write mask is the complement, not the fix.

use crate::blend::Blend;
use crate::context::{Backend, GlContext};
use crate::enums::BlendFactor;
use crate::pixels::BaseFormat;

/// A blend factor as it reads on a destination whose alpha is 1.
fn opaque(f: BlendFactor) -> BlendFactor {
    match f {
        BlendFactor::DstAlpha => BlendFactor::One,
        BlendFactor::OneMinusDstAlpha | BlendFactor::SrcAlphaSaturate => BlendFactor::Zero,
        f => f,
    }
}

/// `blend` for a destination without alpha.
pub(crate) fn opaque_blend(b: Blend) -> Blend {
    Blend { rgb: (opaque(b.rgb.0), opaque(b.rgb.1)), alpha: (opaque(b.alpha.0), opaque(b.alpha.1)), ..b }
}

/// Whether a base format has no alpha that a draw could write (the ones GL reads as 1).
fn lacks_alpha(base: BaseFormat) -> bool {
    matches!(base, BaseFormat::Rgb)
}

impl<B: Backend> GlContext<B> {
    /// The base format of the draw framebuffer's selected colour attachment (texture level or
    /// renderbuffer), None for the window, a capture or no attachment.
    pub(crate) fn draw_color_base(&self) -> Option<BaseFormat> {
        if self.capture.is_some() || self.fbo.bound == 0 {
            return None;
        }
        let f = self.fbo.fbos.get(&self.fbo.bound).copied().flatten()?;
        let i = f.draw_index()?;
        if let Some(a) = f.colors[i] {
            let (t, face) = crate::texture::image_target(a.target)?;
            let obj = self.textures.objects.get(&a.texture)?;
            (obj.target == Some(t)).then_some(())?;
            return Some(obj.level(face, usize::try_from(a.level).ok()?)?.base);
        }
        let rb = self.fbo.rbs.get(&f.color_rbs[i]?).copied().flatten()?;
        BaseFormat::from_internal(rb.internal as i32)
    }

    /// Whether the draw framebuffer's colour buffer has no alpha (GL reads it as 1).
    pub(crate) fn draw_lacks_alpha(&self) -> bool {
        self.draw_color_base().is_some_and(lacks_alpha)
    }
}
