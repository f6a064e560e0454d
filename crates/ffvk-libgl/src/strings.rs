//! glGetString's answers: what ffvk really is and implements, nothing more.

use ffvk::gl;

use crate::Ctx;

/// GL_VENDOR.
pub const VENDOR: &[u8] = b"ffvk\0";
/// GL_RENDERER.
pub const RENDERER: &[u8] = b"ffvk (fixed-function GL on Vulkan)\0";
/// GL_VERSION: 1.3 because ffvk lacks what 1.4/1.5 add (fog coordinates, secondary
/// colour, buffer objects) and GLSL; the FBO path comes as an extension.
pub const VERSION: &[u8] = b"1.3 ffvk 0.1 (fixed-function subset)\0";
/// GL_EXTENSIONS: only extensions whose entry points and tokens ffvk implements.
pub const EXTENSIONS: &[u8] = b"GL_ARB_multitexture GL_ARB_texture_cube_map GL_EXT_framebuffer_object\0";

/// glGetString.
pub fn get_string(c: &mut Ctx, name: u32) -> *const u8 {
    match name {
        gl::VENDOR => VENDOR.as_ptr(),
        gl::RENDERER => RENDERER.as_ptr(),
        gl::VERSION => VERSION.as_ptr(),
        gl::EXTENSIONS => EXTENSIONS.as_ptr(),
        _ => {
            // Includes GL_SHADING_LANGUAGE_VERSION: there is no GLSL in a 1.3 context.
            c.record(gl::INVALID_ENUM);
            std::ptr::null()
        }
    }
}
