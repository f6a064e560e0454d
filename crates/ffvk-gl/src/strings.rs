//! glGetString: what ffvk is and implements, in one place.
//!
//! [`EXTENSIONS`] lists exactly the extensions whose tokens and entry points ffvk
//! implements (the Rust trait, ffvk-libgl and ffvk-replay all answer from it). Whoever
//! implements an extension adds its name here, in the same change.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::StringName;
use crate::GLenum;

/// GL_VENDOR.
pub const VENDOR: &str = "ffvk";
/// GL_RENDERER.
pub const RENDERER: &str = "ffvk (fixed-function GL on Vulkan)";
/// GL_VERSION: GL 2.1's fixed-function pipeline; GLSL objects and ARB programs are not
/// implemented (their calls are reported), docs/PORTING.md lists what else is missing.
pub const VERSION: &str = "2.1 ffvk 0.1 (fixed function, no GLSL)";
/// GL_EXTENSIONS, one name per entry.
pub const EXTENSIONS: &[&str] = &[
    "GL_ARB_depth_texture",
    "GL_ARB_imaging",
    "GL_ARB_map_buffer_range",
    "GL_ARB_multitexture",
    "GL_ARB_sampler_objects",
    "GL_ARB_shadow",
    "GL_ARB_texture_cube_map",
    "GL_ARB_texture_rectangle",
    "GL_ARB_texture_rg",
    "GL_ARB_texture_storage",
    "GL_ARB_texture_swizzle",
    "GL_ARB_vertex_buffer_object",
    "GL_ATI_separate_stencil",
    "GL_EXT_abgr",
    "GL_EXT_blend_color",
    "GL_EXT_blend_equation_separate",
    "GL_EXT_blend_func_separate",
    "GL_EXT_blend_minmax",
    "GL_EXT_blend_subtract",
    "GL_EXT_draw_range_elements",
    "GL_EXT_fog_coord",
    "GL_EXT_framebuffer_blit",
    "GL_EXT_framebuffer_object",
    "GL_EXT_multi_draw_arrays",
    "GL_EXT_provoking_vertex",
    "GL_EXT_secondary_color",
    "GL_EXT_stencil_two_side",
    "GL_EXT_texture_lod_bias",
    "GL_EXT_texture_sRGB",
    "GL_EXT_texture_swizzle",
    "GL_IBM_multimode_draw_arrays",
    "GL_NV_fog_distance",
    "GL_NV_texture_env_combine4",
];

/// The GL_EXTENSIONS string (names separated by spaces).
pub fn extensions() -> String {
    EXTENSIONS.join(" ")
}

/// glGetString; None with INVALID_ENUM (or INVALID_OPERATION inside glBegin/glEnd).
pub(crate) fn get_string<B: Backend>(ctx: &mut GlContext<B>, name: GLenum) -> Option<String> {
    if ctx.in_begin() {
        return None;
    }
    let Ok(n) = StringName::try_from(name) else {
        ctx.set_error(gl::INVALID_ENUM);
        return None;
    };
    Some(match n {
        StringName::Vendor => VENDOR.into(),
        StringName::Renderer => RENDERER.into(),
        StringName::Version => VERSION.into(),
        StringName::Extensions => extensions(),
        StringName::ShadingLanguageVersion => {
            // A valid token of GL 2.1 without a value ffvk can honestly give.
            ctx.report(format_args!("GL_SHADING_LANGUAGE_VERSION: ffvk implements no GLSL; answered \"\""));
            String::new()
        }
    })
}
