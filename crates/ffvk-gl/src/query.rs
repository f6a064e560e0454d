//! glIsEnabled, glGet* (values kept as floats, converted for glGetIntegerv here), glGetError,
//! and glFlush/glFinish.
//!
//! Implementation limits are llvmpipe's (the reference) where lavapipe allows them, and
//! smaller where ffvk does less; docs/PORTING.md lists them.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{Capability, ClientArray};
use crate::matrix::{MODELVIEW_DEPTH, PROJECTION_DEPTH, TEXTURE_DEPTH};
use crate::texture::{TexTarget, MAX_CUBE_SIZE, MAX_TEXTURE_SIZE};
use crate::GLenum;

/// Largest point size (llvmpipe's; lavapipe's pointSizeRange is [0, 255]).
pub(crate) const POINT_SIZE_MAX: f32 = 255.0;
/// GL_POINT_SIZE_GRANULARITY (llvmpipe's).
const POINT_SIZE_GRANULARITY: f32 = 0.1;

/// The flag glIsEnabled answers for `cap`; None = INVALID_ENUM.
pub(crate) fn enabled_state<B: Backend>(ctx: &GlContext<B>, cap: GLenum) -> Option<bool> {
    if let Ok(c) = Capability::try_from(cap) {
        return Some(crate::caps::get(ctx, c));
    }
    // Client arrays are client state, but glIsEnabled answers for them too.
    let c = &ctx.client;
    Some(match ClientArray::try_from(cap).ok()? {
        ClientArray::VertexArray => c.vertex.enabled,
        ClientArray::NormalArray => c.normal.enabled,
        ClientArray::ColorArray => c.color.enabled,
        ClientArray::TextureCoordArray => c.tex[c.active].enabled,
        ClientArray::SecondaryColorArray => c.extra.secondary.enabled,
        ClientArray::FogCoordArray => c.extra.fog.enabled,
        // Accepted and ignored by glEnableClientState: ffvk draws neither.
        ClientArray::IndexArray => c.index.enabled,
        ClientArray::EdgeFlagArray => c.extra.edge.enabled,
    })
}

/// glIsEnabled, with its errors.
pub(crate) fn is_enabled<B: Backend>(ctx: &mut GlContext<B>, cap: GLenum) -> bool {
    if ctx.in_begin() {
        return false;
    }
    // Texgen is coordinate-set state: Mesa's INVALID_OPERATION on the image units beyond.
    if (gl::TEXTURE_GEN_S..=gl::TEXTURE_GEN_Q).contains(&cap)
        && crate::imageunits::fixed_unit(ctx, "glIsEnabled(GL_TEXTURE_GEN_x)").is_none()
    {
        return false;
    }
    enabled_state(ctx, cap).unwrap_or_else(|| {
        ctx.set_error_why(gl::INVALID_ENUM, format_args!("cap {} is not a capability", crate::debug::enum_label(cap)));
        false
    })
}

/// glGetIntegerv: [`get`]'s values converted as GL 2.1 §6.1.2 specifies.
pub(crate) fn get_integer_v<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum) -> Vec<i32> {
    if ctx.in_begin() || !coord_state_ok(ctx, pname) {
        return Vec::new();
    }
    if let Some(v) = crate::index::get_int(ctx, pname) {
        return v;
    }
    match get(ctx, pname) {
        // Normalised values (colours, normals, depths) map [-1, 1] onto the integer
        // range, truncating as Mesa's FLOAT_TO_INT does.
        Some(v) if is_normalized(pname) => v.iter().map(|&f| (2147483647.0 * f as f64) as i32).collect(),
        Some(v) => v.iter().map(|&f| f.round() as i32).collect(),
        None => {
            unknown_pname(ctx, pname);
            Vec::new()
        }
    }
}

/// glGetFloatv.
pub(crate) fn get_float_v<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum) -> Vec<f32> {
    if ctx.in_begin() || !coord_state_ok(ctx, pname) {
        return Vec::new();
    }
    get(ctx, pname).unwrap_or_else(|| {
        unknown_pname(ctx, pname);
        Vec::new()
    })
}

/// False (with Mesa's INVALID_OPERATION) for a glGet of a coordinate set's state while the
/// active unit is an image unit without one (`imageunits.rs`).
#[track_caller]
fn coord_state_ok<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum) -> bool {
    !crate::imageunits::is_coord_state(pname) || crate::imageunits::fixed_unit(ctx, "glGet").is_some()
}

#[track_caller]
fn unknown_pname<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum) {
    ctx.set_error_why(
        gl::INVALID_ENUM,
        format_args!("pname {} is not a state ffvk can query", crate::debug::enum_label(pname)),
    );
}

/// glGetError: the sticky error, then NO_ERROR.
pub(crate) fn get_error<B: Backend>(ctx: &mut GlContext<B>) -> GLenum {
    if ctx.immediate.mode.is_some() {
        // GL: GetError between Begin and End is itself an error and returns 0.
        ctx.set_error(gl::INVALID_OPERATION);
        return gl::NO_ERROR;
    }
    std::mem::replace(&mut ctx.error, gl::NO_ERROR)
}

/// glFinish: executes the recorded commands and waits for them.
pub(crate) fn finish<B: Backend>(ctx: &mut GlContext<B>) {
    if ctx.in_begin() || ctx.lost {
        return;
    }
    let r = ctx.backend.finish(&mut ctx.list);
    ctx.list.reset();
    ctx.backend_result(r);
}

/// glFlush: submits the recorded commands.
pub(crate) fn flush<B: Backend>(ctx: &mut GlContext<B>) {
    if ctx.in_begin() {
        return;
    }
    ctx.flush_commands();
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
            | gl::ACCUM_CLEAR_VALUE
            | gl::CURRENT_SECONDARY_COLOR
            | gl::CURRENT_RASTER_COLOR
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
        // Coordinate-set state: `get_*_v` refused image units beyond them.
        gl::TEXTURE_MATRIX => t.texture.get(unit).map(|s| s.top().to_cols_array().to_vec()),
        gl::MATRIX_MODE => one(t.mode.gl() as f32),
        gl::MODELVIEW_STACK_DEPTH => one(t.modelview.depth() as f32),
        gl::PROJECTION_STACK_DEPTH => one(t.projection.depth() as f32),
        gl::TEXTURE_STACK_DEPTH => t.texture.get(unit).map(|s| vec![s.depth() as f32]),
        gl::MAX_MODELVIEW_STACK_DEPTH => one(MODELVIEW_DEPTH as f32),
        gl::MAX_PROJECTION_STACK_DEPTH => one(PROJECTION_DEPTH as f32),
        gl::MAX_TEXTURE_STACK_DEPTH => one(TEXTURE_DEPTH as f32),
        gl::MAX_TEXTURE_SIZE => one(MAX_TEXTURE_SIZE as f32),
        gl::MAX_VIEWPORT_DIMS => Some(vec![crate::raster::MAX_VIEWPORT as f32; 2]),
        gl::MAX_CUBE_MAP_TEXTURE_SIZE => one(MAX_CUBE_SIZE as f32),
        gl::MAX_TEXTURE_UNITS
        | gl::MAX_TEXTURE_COORDS
        | gl::MAX_TEXTURE_IMAGE_UNITS
        | gl::MAX_COMBINED_TEXTURE_IMAGE_UNITS
        | gl::MAX_VERTEX_TEXTURE_IMAGE_UNITS => crate::imageunits::get_limit(pname),
        gl::MAX_LIGHTS => one(crate::state::LIGHTS as f32),
        gl::MAX_LIST_NESTING => one(crate::lists::MAX_NESTING as f32),
        // Vulkan snaps vertices to subPixelPrecisionBits, which ffvk-gl does not see; 8 is
        // lavapipe's value and that of the common GPUs (Vulkan's minimum is 4).
        gl::SUBPIXEL_BITS => one(8.0),
        gl::MAX_CLIP_PLANES => one(crate::state::CLIP_PLANES as f32),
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
        gl::ATTRIB_STACK_DEPTH => one(ctx.attrib_stack.len() as f32),
        gl::CURRENT_COLOR => Some(ctx.current.color.to_vec()),
        gl::CURRENT_NORMAL => Some(ctx.current.normal.to_vec()),
        gl::EDGE_FLAG => one(b(ctx.current.edge_flag)),
        gl::CURRENT_TEXTURE_COORDS => ctx.current.tex.get(unit).map(|c| c.to_vec()),
        gl::COLOR_CLEAR_VALUE => Some(r.clear_color.to_vec()),
        gl::DEPTH_CLEAR_VALUE => one(r.clear_depth),
        gl::DEPTH_FUNC => one(r.fixed.depth_func.gl() as f32),
        gl::DEPTH_WRITEMASK => one(b(r.fixed.depth_mask)),
        gl::COLOR_WRITEMASK => Some(r.fixed.color_mask.iter().map(|&m| b(m)).collect()),
        gl::SHADE_MODEL => one(r.shade_model.gl() as f32),
        gl::PROVOKING_VERTEX => one(crate::provoking::convention(r).gl() as f32),
        gl::QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION => one(crate::provoking::QUADS_FOLLOW as u8 as f32),
        gl::CULL_FACE_MODE => one(r.cull_face.gl() as f32),
        gl::FRONT_FACE => one(r.fixed.front_face.gl() as f32),
        gl::BLEND_SRC => one(r.blend_func.0.gl() as f32),
        gl::BLEND_DST => one(r.blend_func.1.gl() as f32),
        gl::ALPHA_TEST_FUNC => one(r.alpha_func.gl() as f32),
        gl::ALPHA_TEST_REF => one(r.alpha_ref),
        gl::SCISSOR_BOX => Some(r.scissor.iter().map(|&v| v as f32).collect()),
        gl::POINT_SIZE => one(r.point_size),
        gl::TEXTURE_BINDING_1D => one(crate::imageunits::binding(tex, unit, TexTarget::Tex1D) as f32),
        gl::TEXTURE_BINDING_2D => one(crate::imageunits::binding(tex, unit, TexTarget::Tex2D) as f32),
        gl::TEXTURE_BINDING_CUBE_MAP => one(crate::imageunits::binding(tex, unit, TexTarget::CubeMap) as f32),
        gl::TEXTURE_BINDING_3D
        | gl::MAX_3D_TEXTURE_SIZE
        | gl::UNPACK_IMAGE_HEIGHT
        | gl::UNPACK_SKIP_IMAGES
        | gl::PACK_IMAGE_HEIGHT
        | gl::PACK_SKIP_IMAGES => crate::tex3d::get(ctx, pname),
        crate::texrect::TEXTURE_BINDING_RECTANGLE | crate::texrect::MAX_RECTANGLE_TEXTURE_SIZE => {
            crate::texrect::get(ctx, pname)
        }
        // GL 3.0's count, which Mesa answers in every compatibility context (programs and
        // piglit ask it before glGetStringi or glGetString).
        gl::NUM_EXTENSIONS => one(crate::strings::EXTENSIONS.len() as f32),
        // GL 2.0's GL_CURRENT_PROGRAM and the pipeline object binding Mesa answers in
        // compatibility contexts: no program is ever current (fixed function only).
        gl::CURRENT_PROGRAM | 0x825A => one(0.0),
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
        gl::LIGHT_MODEL_COLOR_CONTROL => {
            one(if ctx.lighting.separate_specular { gl::SEPARATE_SPECULAR_COLOR } else { gl::SINGLE_COLOR } as f32)
        }
        gl::COLOR_MATERIAL_FACE => one(ctx.lighting.color_material_face.gl() as f32),
        gl::COLOR_MATERIAL_PARAMETER => one(ctx.lighting.color_material_mode.gl() as f32),
        gl::POLYGON_MODE => Some(r.fixed.polygon_mode.iter().map(|m| m.gl() as f32).collect()),
        gl::LIST_MODE => one(ctx.lists.compiling.as_ref().map_or(0, |c| c.mode()) as f32),
        gl::PERSPECTIVE_CORRECTION_HINT
        | gl::POINT_SMOOTH_HINT
        | gl::LINE_SMOOTH_HINT
        | gl::POLYGON_SMOOTH_HINT
        | gl::GENERATE_MIPMAP_HINT => r.hints.get(pname).map(|m| vec![m as f32]),
        gl::FRAMEBUFFER_BINDING => one(ctx.fbo.bound as f32),
        gl::READ_FRAMEBUFFER_BINDING => one(ctx.fbo.read_bound as f32),
        gl::RENDERBUFFER_BINDING => one(ctx.fbo.bound_rb as f32),
        gl::LIST_INDEX => one(ctx.lists.compiling.as_ref().map_or(0, |c| c.name) as f32),
        gl::RED_BITS | gl::GREEN_BITS | gl::BLUE_BITS | gl::ALPHA_BITS => {
            // A 16-bit colour attachment's sizes (`fbowide.rs`), else 8.
            let i = (pname - gl::RED_BITS) as usize;
            // An RGB attachment has no alpha bits (`noalpha.rs`).
            let bits = ctx.wide_color_bits().map_or(8.0, |b| b[i] as f32);
            one(if pname == gl::ALPHA_BITS && ctx.draw_lacks_alpha() { 0.0 } else { bits })
        }
        gl::DEPTH_BITS => one(ctx.depth_bits() as f32),
        gl::FOG_MODE
        | gl::FOG_DENSITY
        | gl::FOG_START
        | gl::FOG_END
        | gl::FOG_INDEX
        | gl::FOG_COLOR
        | gl::FOG_COORDINATE_SOURCE
        | gl::FOG_DISTANCE_MODE_NV
        | gl::FOG_HINT => crate::fog::get(&r.fog, pname),
        gl::DRAW_BUFFER => one(ctx.draw_buffer_value() as f32),
        gl::READ_BUFFER => one(ctx.read_buffer_value() as f32),
        gl::DOUBLEBUFFER => one(b(ctx.fbo.bound == 0)),
        gl::STEREO => one(0.0),
        gl::AUX_BUFFERS => one(0.0),
        // Every capability is also a glGet value (GL 2.1 §6.1.2: its glIsEnabled state).
        crate::points::POINT_SIZE_MIN
        | crate::points::POINT_SIZE_MAX
        | crate::points::POINT_FADE_THRESHOLD_SIZE
        | crate::points::POINT_DISTANCE_ATTENUATION
        | crate::points::POINT_SPRITE_COORD_ORIGIN => crate::points::get(&r.points, pname),
        _ => crate::arrays::get(ctx, pname)
            .or_else(|| crate::accum::get(ctx, pname))
            .or_else(|| crate::select::get(&ctx.select, pname))
            .or_else(|| crate::seccolor::get(ctx, pname))
            .or_else(|| crate::blend::get(r, pname))
            .or_else(|| crate::stencil::get(&r.stencil, ctx.stencil_bits(), pname))
            .or_else(|| crate::drawbuf::get(&r.buffers, pname))
            .or_else(|| crate::eval::get(&r.eval, pname))
            .or_else(|| crate::statemore::get(ctx, pname))
            .or_else(|| crate::compressed::get(pname))
            .or_else(|| crate::pixelmap::get_state(ctx, pname))
            .or_else(|| crate::limits::get(pname))
            .or_else(|| enabled_state(ctx, pname).map(|v| vec![b(v)])),
    }
}

/// A glGet*{f,i}v value of a family query (texture parameters, texgen, lights, materials)
/// before the float or integer conversion, which follows Mesa's getters (what llvmpipe
/// returns).
pub(crate) enum Queried {
    /// Enums, integers and booleans (exact in both forms).
    Ints(Vec<i32>),
    /// Reals the integer form truncates (positions, directions, planes, cutoffs, ...).
    Floats(Vec<f32>),
    /// Reals the integer form rounds (LOD range and bias as Mesa's IROUND; shininess and
    /// colour indexes as lroundf).
    Rounded(Vec<f32>),
    /// Colour components, and TEXTURE_PRIORITY: the integer form maps [-1, 1] onto the
    /// integer range (Mesa's FLOAT_TO_INT, truncated, saturating).
    Color(Vec<f32>),
}

fn float_to_int(v: f32) -> i32 {
    (2147483647.0 * f64::from(v)) as i32
}

impl Queried {
    /// The glGet…fv values.
    pub(crate) fn floats(self) -> Vec<f32> {
        match self {
            Self::Ints(v) => v.into_iter().map(|i| i as f32).collect(),
            Self::Floats(v) | Self::Rounded(v) | Self::Color(v) => v,
        }
    }

    /// The glGet…iv values.
    pub(crate) fn ints(self) -> Vec<i32> {
        match self {
            Self::Ints(v) => v,
            Self::Floats(v) => v.into_iter().map(|f| f as i32).collect(),
            Self::Rounded(v) => v.into_iter().map(|f| f.round() as i32).collect(),
            Self::Color(v) => v.into_iter().map(float_to_int).collect(),
        }
    }
}
