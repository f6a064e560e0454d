//! GL_TEXTURE_SWIZZLE_R/G/B/A's values (EXT/ARB_texture_swizzle).

use super::UnknownEnum;
use crate::consts as gl;
use crate::GLenum;

gl_enum! {
    /// Where one component of a swizzled texel comes from.
    Swizzle {
        /// GL_RED.
        Red = gl::RED,
        /// GL_GREEN.
        Green = gl::GREEN,
        /// GL_BLUE.
        Blue = gl::BLUE,
        /// GL_ALPHA.
        Alpha = gl::ALPHA,
        /// GL_ZERO.
        Zero = gl::ZERO,
        /// GL_ONE.
        One = gl::ONE,
    }
}

impl Swizzle {
    /// GL's initial swizzle: every component from itself.
    pub const IDENTITY: [Self; 4] = [Self::Red, Self::Green, Self::Blue, Self::Alpha];
}
