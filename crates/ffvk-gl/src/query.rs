//! glIsEnabled and glGet* for the state ffvk keeps (values as floats; the facade converts).
//!
//! Implementation limits are llvmpipe's (the reference) where lavapipe allows them, and
//! smaller where ffvk does less; docs/PORTING.md lists them.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::matrix::{MODELVIEW_DEPTH, PROJECTION_DEPTH, TEXTURE_DEPTH};
use crate::texture::{MAX_CUBE_SIZE, MAX_TEXTURE_SIZE};
use crate::GLenum;

/// Largest point size (llvmpipe's; lavapipe's pointSizeRange is [0, 255]).
pub(crate) const POINT_SIZE_MAX: f32 = 255.0;
/// GL_POINT_SIZE_GRANULARITY (llvmpipe's).
const POINT_SIZE_GRANULARITY: f32 = 0.1;

/// glIsEnabled; None = INVALID_ENUM.
pub(crate) fn is_enabled<B: Backend>(ctx: &GlContext<B>, cap: GLenum) -> Option<bool> {
    let r = &ctx.raster;
    let l = &ctx.lighting;
    let u = &ctx.textures.units[ctx.textures.active];
    Some(match cap {
        gl::DEPTH_TEST => r.fixed.depth_test,
        gl::BLEND => r.blend_enabled,
        gl::CULL_FACE => r.cull_enabled,
        gl::ALPHA_TEST => r.alpha_test,
        gl::SCISSOR_TEST => r.scissor_test,
        gl::LIGHTING => l.enabled,
        c if (gl::LIGHT0..gl::LIGHT0 + 8).contains(&c) => l.light_enabled[(c - gl::LIGHT0) as usize],
        gl::COLOR_MATERIAL => l.color_material,
        gl::NORMALIZE => l.normalize,
        gl::RESCALE_NORMAL => l.rescale_normal,
        gl::TEXTURE_2D => u.enabled_2d,
        gl::TEXTURE_CUBE_MAP => u.enabled_cube,
        gl::TEXTURE_GEN_S | gl::TEXTURE_GEN_T | gl::TEXTURE_GEN_R | gl::TEXTURE_GEN_Q => {
            u.texgen[(cap - gl::TEXTURE_GEN_S) as usize].enabled
        }
        gl::TEXTURE_CUBE_MAP_SEAMLESS => r.cube_seamless,
        gl::FOG => r.fog.enabled,
        gl::VERTEX_ARRAY => ctx.client.vertex.enabled,
        gl::NORMAL_ARRAY => ctx.client.normal.enabled,
        gl::COLOR_ARRAY => ctx.client.color.enabled,
        gl::TEXTURE_COORD_ARRAY => ctx.client.tex[ctx.client.active].enabled,
        gl::DITHER => true,
        gl::POLYGON_OFFSET_POINT | gl::POLYGON_OFFSET_LINE | gl::POLYGON_OFFSET_FILL => {
            return crate::blend::is_enabled(&r.blend_ext, cap)
        }
        gl::POLYGON_STIPPLE => r.stipple.enabled,
        gl::LINE_STIPPLE | gl::LINE_SMOOTH => return crate::lines::is_enabled(&r.lines, cap),
        gl::POINT_SMOOTH | crate::points::POINT_SPRITE => return crate::points::is_enabled(&r.points, cap),
        gl::TEXTURE_1D | gl::STENCIL_TEST => false,
        _ => return None,
    })
}

/// Whether glGetIntegerv maps `pname`'s values from [-1, 1] onto the integer range.
pub(crate) fn is_normalized(pname: GLenum) -> bool {
    matches!(
        pname,
        gl::CURRENT_COLOR
            | gl::CURRENT_NORMAL
            | gl::COLOR_CLEAR_VALUE
            | gl::DEPTH_RANGE
            | gl::DEPTH_CLEAR_VALUE
            | gl::ALPHA_TEST_REF
            | gl::LIGHT_MODEL_AMBIENT
            | gl::FOG_COLOR
            | gl::BLEND_COLOR
    )
}

fn b(v: bool) -> f32 {
    v as u32 as f32
}

/// glGet*; None = INVALID_ENUM.
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    let t = &ctx.transform;
    let r = &ctx.raster;
    let tex = &ctx.textures;
    let unit = tex.active;
    let one = |v: f32| Some(vec![v]);
    match pname {
        gl::VIEWPORT => Some(t.viewport.iter().map(|&v| v as f32).collect()),
        gl::DEPTH_RANGE => Some(t.depth_range.to_vec()),
        gl::MODELVIEW_MATRIX => Some(t.modelview.top().to_cols_array().to_vec()),
        gl::PROJECTION_MATRIX => Some(t.projection.top().to_cols_array().to_vec()),
        gl::TEXTURE_MATRIX => Some(t.texture[unit].top().to_cols_array().to_vec()),
        gl::MATRIX_MODE => one(t.mode.gl() as f32),
        gl::MODELVIEW_STACK_DEPTH => one(t.modelview.depth() as f32),
        gl::PROJECTION_STACK_DEPTH => one(t.projection.depth() as f32),
        gl::TEXTURE_STACK_DEPTH => one(t.texture[unit].depth() as f32),
        gl::MAX_MODELVIEW_STACK_DEPTH => one(MODELVIEW_DEPTH as f32),
        gl::MAX_PROJECTION_STACK_DEPTH => one(PROJECTION_DEPTH as f32),
        gl::MAX_TEXTURE_STACK_DEPTH => one(TEXTURE_DEPTH as f32),
        gl::MAX_TEXTURE_SIZE => one(MAX_TEXTURE_SIZE as f32),
        gl::MAX_VIEWPORT_DIMS => Some(vec![crate::facade::MAX_VIEWPORT as f32; 2]),
        gl::MAX_CUBE_MAP_TEXTURE_SIZE => one(MAX_CUBE_SIZE as f32),
        gl::MAX_TEXTURE_UNITS => one(crate::state::UNITS as f32),
        // No programmable stages: every unit is a fixed-function one with its own
        // coordinates, so glActiveTexture and glClientActiveTexture take the same range.
        gl::MAX_TEXTURE_COORDS | gl::MAX_TEXTURE_IMAGE_UNITS | gl::MAX_COMBINED_TEXTURE_IMAGE_UNITS => {
            one(crate::state::UNITS as f32)
        }
        gl::MAX_LIGHTS => one(crate::state::LIGHTS as f32),
        gl::MAX_TEXTURE_LOD_BIAS => one(16.0),
        gl::MAX_RENDERBUFFER_SIZE => one(MAX_TEXTURE_SIZE as f32),
        gl::ALIASED_POINT_SIZE_RANGE | gl::SMOOTH_POINT_SIZE_RANGE => Some(vec![1.0, POINT_SIZE_MAX]),
        gl::SMOOTH_POINT_SIZE_GRANULARITY => one(POINT_SIZE_GRANULARITY),
        gl::ALIASED_LINE_WIDTH_RANGE
        | gl::SMOOTH_LINE_WIDTH_RANGE
        | gl::SMOOTH_LINE_WIDTH_GRANULARITY
        | gl::LINE_WIDTH
        | gl::LINE_STIPPLE_PATTERN
        | gl::LINE_STIPPLE_REPEAT => crate::lines::get(&r.lines, r.line_width, pname),
        gl::MAX_ATTRIB_STACK_DEPTH => one(crate::attrib::MAX_DEPTH as f32),
        gl::CURRENT_COLOR => Some(ctx.current.color.to_vec()),
        gl::CURRENT_NORMAL => Some(ctx.current.normal.to_vec()),
        gl::EDGE_FLAG => one(b(ctx.current.edge_flag)),
        gl::CURRENT_TEXTURE_COORDS => Some(ctx.current.tex[unit].to_vec()),
        gl::COLOR_CLEAR_VALUE => Some(r.clear_color.to_vec()),
        gl::DEPTH_CLEAR_VALUE => one(r.clear_depth),
        gl::DEPTH_FUNC => one(r.fixed.depth_func.gl() as f32),
        gl::DEPTH_WRITEMASK => one(b(r.fixed.depth_mask)),
        gl::COLOR_WRITEMASK => Some(r.fixed.color_mask.iter().map(|&m| b(m)).collect()),
        gl::SHADE_MODEL => one(r.shade_model.gl() as f32),
        gl::CULL_FACE_MODE => one(r.cull_face.gl() as f32),
        gl::FRONT_FACE => one(r.fixed.front_face.gl() as f32),
        gl::BLEND_SRC => one(r.blend_func.0.gl() as f32),
        gl::BLEND_DST => one(r.blend_func.1.gl() as f32),
        gl::ALPHA_TEST_FUNC => one(r.alpha_func.gl() as f32),
        gl::ALPHA_TEST_REF => one(r.alpha_ref),
        gl::SCISSOR_BOX => Some(r.scissor.iter().map(|&v| v as f32).collect()),
        gl::POINT_SIZE => one(r.point_size),
        gl::TEXTURE_BINDING_2D => one(tex.units[unit].bound_2d as f32),
        gl::TEXTURE_BINDING_CUBE_MAP => one(tex.units[unit].bound_cube as f32),
        gl::ACTIVE_TEXTURE => one((gl::TEXTURE0 + unit as u32) as f32),
        gl::CLIENT_ACTIVE_TEXTURE => one((gl::TEXTURE0 + ctx.client.active as u32) as f32),
        gl::UNPACK_ALIGNMENT => one(tex.unpack.alignment as f32),
        gl::UNPACK_ROW_LENGTH => one(tex.unpack.row_length as f32),
        gl::UNPACK_SKIP_ROWS => one(tex.unpack.skip_rows as f32),
        gl::UNPACK_SKIP_PIXELS => one(tex.unpack.skip_pixels as f32),
        gl::PACK_ALIGNMENT => one(tex.pack.alignment as f32),
        gl::PACK_ROW_LENGTH => one(tex.pack.row_length as f32),
        gl::PACK_SKIP_ROWS => one(tex.pack.skip_rows as f32),
        gl::PACK_SKIP_PIXELS => one(tex.pack.skip_pixels as f32),
        gl::LIGHT_MODEL_AMBIENT => Some(ctx.lighting.model_ambient.to_array().to_vec()),
        gl::LIGHT_MODEL_TWO_SIDE => one(b(ctx.lighting.two_side)),
        gl::LIGHT_MODEL_LOCAL_VIEWER => one(b(ctx.lighting.local_viewer)),
        gl::FRAMEBUFFER_BINDING => one(ctx.fbo.bound as f32),
        gl::RENDERBUFFER_BINDING => one(ctx.fbo.bound_rb as f32),
        gl::LIST_INDEX => one(ctx.lists.compiling.as_ref().map_or(0, |c| c.name) as f32),
        gl::RED_BITS | gl::GREEN_BITS | gl::BLUE_BITS | gl::ALPHA_BITS => one(8.0),
        gl::DEPTH_BITS => one(24.0),
        gl::FOG_MODE
        | gl::FOG_DENSITY
        | gl::FOG_START
        | gl::FOG_END
        | gl::FOG_INDEX
        | gl::FOG_COLOR
        | gl::FOG_COORDINATE_SOURCE
        | gl::FOG_HINT => crate::fog::get(&r.fog, pname),
        crate::points::POINT_SIZE_MIN
        | crate::points::POINT_SIZE_MAX
        | crate::points::POINT_FADE_THRESHOLD_SIZE
        | crate::points::POINT_DISTANCE_ATTENUATION
        | crate::points::POINT_SPRITE_COORD_ORIGIN => crate::points::get(&r.points, pname),
        _ => crate::blend::get(r, pname),
    }
}
