//! GL 2.1's sRGB internal formats (EXT_texture_sRGB folded into the core): SRGB(8),
//! SRGB_ALPHA / SRGB8_ALPHA8, SLUMINANCE(8), SLUMINANCE_ALPHA / SLUMINANCE8_ALPHA8 and the
//! generic COMPRESSED_S* forms (stored uncompressed, as ffvk stores COMPRESSED_RGB). Their
//! base formats are in `pixels::BaseFormat::from_internal`'s table with the other formats.
//!
//! GL 2.1 without FRAMEBUFFER_SRGB (Mesa's GL 2.1 context does not enable it) converts
//! nothing when images go in or out: uploads, glCopyTexImage, glGetTexImage and rendering
//! into an attached sRGB texture move the encoded values as they are; only sampling decodes
//! R, G, B to linear (alpha stays linear), before filtering, and GENERATE_MIPMAP averages
//! the decoded values. The chain is stored as `cmd::ChainStorage::Srgb8` (RGBA8 bytes, the
//! base format expanded, sampled through an sRGB view).

use crate::GLenum;

/// GL_SRGB.
pub const SRGB: GLenum = 0x8C40;
/// GL_SRGB8.
pub const SRGB8: GLenum = 0x8C41;
/// GL_SRGB_ALPHA.
pub const SRGB_ALPHA: GLenum = 0x8C42;
/// GL_SRGB8_ALPHA8.
pub const SRGB8_ALPHA8: GLenum = 0x8C43;
/// GL_SLUMINANCE_ALPHA.
pub const SLUMINANCE_ALPHA: GLenum = 0x8C44;
/// GL_SLUMINANCE8_ALPHA8.
pub const SLUMINANCE8_ALPHA8: GLenum = 0x8C45;
/// GL_SLUMINANCE.
pub const SLUMINANCE: GLenum = 0x8C46;
/// GL_SLUMINANCE8.
pub const SLUMINANCE8: GLenum = 0x8C47;
/// GL_COMPRESSED_SRGB.
pub const COMPRESSED_SRGB: GLenum = 0x8C48;
/// GL_COMPRESSED_SRGB_ALPHA.
pub const COMPRESSED_SRGB_ALPHA: GLenum = 0x8C49;
/// GL_COMPRESSED_SLUMINANCE.
pub const COMPRESSED_SLUMINANCE: GLenum = 0x8C4A;
/// GL_COMPRESSED_SLUMINANCE_ALPHA.
pub const COMPRESSED_SLUMINANCE_ALPHA: GLenum = 0x8C4B;

/// Whether `internal` is one of GL 2.1's sRGB internal formats.
pub fn is_srgb(internal: i32) -> bool {
    (SRGB..=COMPRESSED_SLUMINANCE_ALPHA).contains(&(internal as GLenum))
}

/// Whether GENERATE_MIPMAP averages an sRGB image's texels decoded (then encodes them), as
/// llvmpipe does for the RGB/RGBA ones; its SLUMINANCE* images are averaged as stored
/// (Mesa's CPU fallback for formats llvmpipe cannot render into), measured in
/// tests/tests/srgb.rs.
pub fn mipmaps_decoded(internal: i32) -> bool {
    is_srgb(internal) && !is_luminance(internal)
}

/// Whether `internal` is one of the sRGB luminance (luminance-alpha) formats, which llvmpipe
/// cannot render into (a framebuffer with one attached is FRAMEBUFFER_UNSUPPORTED there).
pub fn is_luminance(internal: i32) -> bool {
    matches!(
        internal as GLenum,
        SLUMINANCE
            | SLUMINANCE8
            | SLUMINANCE_ALPHA
            | SLUMINANCE8_ALPHA8
            | COMPRESSED_SLUMINANCE
            | COMPRESSED_SLUMINANCE_ALPHA
    )
}

/// TEXTURE_INTERNAL_FORMAT of a level of `internal`: COMPRESSED_SLUMINANCE(_ALPHA), which
/// llvmpipe stores uncompressed, report their base format there (Mesa's rule for a generic
/// compressed format left uncompressed); every other format reports itself
/// (COMPRESSED_SRGB(_ALPHA) as ffvk's COMPRESSED_RGB(A), stored uncompressed).
pub fn reported_internal(internal: i32) -> i32 {
    match internal as GLenum {
        COMPRESSED_SLUMINANCE => crate::consts::LUMINANCE as i32,
        COMPRESSED_SLUMINANCE_ALPHA => crate::consts::LUMINANCE_ALPHA as i32,
        _ => internal,
    }
}

/// Whether `internal` is an unsized (generic) sRGB format, which glTexStorage rejects.
pub fn is_unsized(internal: GLenum) -> bool {
    matches!(
        internal,
        SRGB | SRGB_ALPHA
            | SLUMINANCE
            | SLUMINANCE_ALPHA
            | COMPRESSED_SRGB
            | COMPRESSED_SRGB_ALPHA
            | COMPRESSED_SLUMINANCE
            | COMPRESSED_SLUMINANCE_ALPHA
    )
}
