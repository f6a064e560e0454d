//! The second places a settable state needs: its glGet query and its glPushAttrib group.
//! One row per state; a state added without its query or attrib group fails here (set a
//! non-default value inside a push: the query sees it, the pop restores the default).

use ffvk_gl::consts as gl;
use ffvk_gl::{blend, stencil};
use ffvk_gl::{GLbitfield, GLenum, Gl, GlContext, NullBackend};

type Set = fn(&mut GlContext<NullBackend>);

/// (glGet pname, setter of a non-default value, attrib group).
const VALUES: &[(&str, GLenum, Set, GLbitfield)] = &[
    ("glDepthFunc", gl::DEPTH_FUNC, |g| g.depth_func(gl::GEQUAL), gl::DEPTH_BUFFER_BIT),
    ("glDepthMask", gl::DEPTH_WRITEMASK, |g| g.depth_mask(false), gl::DEPTH_BUFFER_BIT),
    ("glClearDepth", gl::DEPTH_CLEAR_VALUE, |g| g.clear_depth(0.25), gl::DEPTH_BUFFER_BIT),
    ("glColorMask", gl::COLOR_WRITEMASK, |g| g.color_mask(false, true, false, true), gl::COLOR_BUFFER_BIT),
    ("glClearColor", gl::COLOR_CLEAR_VALUE, |g| g.clear_color(0.5, 0.25, 1.0, 1.0), gl::COLOR_BUFFER_BIT),
    ("glClearAccum", gl::ACCUM_CLEAR_VALUE, |g| g.clear_accum(0.5, -0.25, 1.0, 0.0), gl::ACCUM_BUFFER_BIT),
    ("glBlendFunc src", gl::BLEND_SRC, |g| g.blend_func(gl::SRC_ALPHA, gl::ONE), gl::COLOR_BUFFER_BIT),
    ("glBlendFunc dst", gl::BLEND_DST, |g| g.blend_func(gl::SRC_ALPHA, gl::ONE), gl::COLOR_BUFFER_BIT),
    ("glAlphaFunc func", gl::ALPHA_TEST_FUNC, |g| g.alpha_func(gl::LESS, 0.5), gl::COLOR_BUFFER_BIT),
    ("glAlphaFunc ref", gl::ALPHA_TEST_REF, |g| g.alpha_func(gl::LESS, 0.5), gl::COLOR_BUFFER_BIT),
    ("glCullFace", gl::CULL_FACE_MODE, |g| g.cull_face(gl::FRONT), gl::POLYGON_BIT),
    ("glFrontFace", gl::FRONT_FACE, |g| g.front_face(gl::CW), gl::POLYGON_BIT),
    ("glShadeModel", gl::SHADE_MODEL, |g| g.shade_model(gl::FLAT), gl::LIGHTING_BIT),
    ("glPointSize", gl::POINT_SIZE, |g| g.point_size(3.0), gl::POINT_BIT),
    ("glLineWidth", gl::LINE_WIDTH, |g| g.line_width(2.0), gl::LINE_BIT),
    (
        "glPointParameter min",
        ffvk_gl::points::POINT_SIZE_MIN,
        |g| g.point_parameter_f(ffvk_gl::points::POINT_SIZE_MIN, 2.0),
        gl::POINT_BIT,
    ),
    (
        "glPointParameter max",
        ffvk_gl::points::POINT_SIZE_MAX,
        |g| g.point_parameter_f(ffvk_gl::points::POINT_SIZE_MAX, 9.0),
        gl::POINT_BIT,
    ),
    (
        "glPointParameter fade",
        ffvk_gl::points::POINT_FADE_THRESHOLD_SIZE,
        |g| g.point_parameter_f(ffvk_gl::points::POINT_FADE_THRESHOLD_SIZE, 3.0),
        gl::POINT_BIT,
    ),
    (
        "glPointParameter attenuation",
        ffvk_gl::points::POINT_DISTANCE_ATTENUATION,
        |g| g.point_parameter_fv(ffvk_gl::points::POINT_DISTANCE_ATTENUATION, &[0.0, 1.0, 0.0]),
        gl::POINT_BIT,
    ),
    (
        "glPointParameter origin",
        ffvk_gl::points::POINT_SPRITE_COORD_ORIGIN,
        |g| g.point_parameter_i(ffvk_gl::points::POINT_SPRITE_COORD_ORIGIN, ffvk_gl::points::LOWER_LEFT as i32),
        gl::POINT_BIT,
    ),
    ("glEdgeFlag", gl::EDGE_FLAG, |g| g.edge_flag(false), gl::CURRENT_BIT),
    // GL_ARB_imaging's post-colour-matrix scale and bias (pixel mode).
    (
        "glPixelTransfer POST_COLOR_MATRIX_RED_SCALE",
        gl::POST_COLOR_MATRIX_RED_SCALE,
        |g| g.pixel_transfer_f(gl::POST_COLOR_MATRIX_RED_SCALE, 0.5),
        gl::PIXEL_MODE_BIT,
    ),
    (
        "glPixelTransfer POST_COLOR_MATRIX_ALPHA_BIAS",
        gl::POST_COLOR_MATRIX_ALPHA_BIAS,
        |g| g.pixel_transfer_f(gl::POST_COLOR_MATRIX_ALPHA_BIAS, 0.25),
        gl::PIXEL_MODE_BIT,
    ),
    // Found by the replayer's query comparison (glGet answered INVALID_ENUM for these).
    ("glPolygonMode", gl::POLYGON_MODE, |g| g.polygon_mode(gl::FRONT, gl::LINE), gl::POLYGON_BIT),
    ("glColorMaterial face", gl::COLOR_MATERIAL_FACE, |g| g.color_material(gl::FRONT, gl::DIFFUSE), gl::LIGHTING_BIT),
    (
        "glColorMaterial parameter",
        gl::COLOR_MATERIAL_PARAMETER,
        |g| g.color_material(gl::FRONT, gl::DIFFUSE),
        gl::LIGHTING_BIT,
    ),
    (
        "glLightModel colour control",
        gl::LIGHT_MODEL_COLOR_CONTROL,
        |g| g.light_model_i(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SEPARATE_SPECULAR_COLOR as i32),
        gl::LIGHTING_BIT,
    ),
    (
        "glHint perspective",
        gl::PERSPECTIVE_CORRECTION_HINT,
        |g| g.hint(gl::PERSPECTIVE_CORRECTION_HINT, gl::NICEST),
        gl::HINT_BIT,
    ),
    ("glHint point smooth", gl::POINT_SMOOTH_HINT, |g| g.hint(gl::POINT_SMOOTH_HINT, gl::FASTEST), gl::HINT_BIT),
    ("glHint line smooth", gl::LINE_SMOOTH_HINT, |g| g.hint(gl::LINE_SMOOTH_HINT, gl::NICEST), gl::HINT_BIT),
    ("glHint polygon smooth", gl::POLYGON_SMOOTH_HINT, |g| g.hint(gl::POLYGON_SMOOTH_HINT, gl::NICEST), gl::HINT_BIT),
    ("glHint mipmap", gl::GENERATE_MIPMAP_HINT, |g| g.hint(gl::GENERATE_MIPMAP_HINT, gl::FASTEST), gl::HINT_BIT),
    ("glSecondaryColor", gl::CURRENT_SECONDARY_COLOR, |g| g.secondary_color3f(0.5, 0.25, 1.0), gl::CURRENT_BIT),
    ("glFogCoord", gl::CURRENT_FOG_COORDINATE, |g| g.fog_coord_f(4.5), gl::CURRENT_BIT),
    ("glLineStipple pattern", gl::LINE_STIPPLE_PATTERN, |g| g.line_stipple(2, 0x0F0F), gl::LINE_BIT),
    ("glLineStipple repeat", gl::LINE_STIPPLE_REPEAT, |g| g.line_stipple(3, 0xFFFF), gl::LINE_BIT),
    ("glScissor", gl::SCISSOR_BOX, |g| g.scissor(1, 2, 3, 4), gl::SCISSOR_BIT),
    ("glViewport", gl::VIEWPORT, |g| g.viewport(1, 2, 3, 4), gl::VIEWPORT_BIT),
    ("glDepthRange", gl::DEPTH_RANGE, |g| g.depth_range(0.25, 0.75), gl::VIEWPORT_BIT),
    ("glMatrixMode", gl::MATRIX_MODE, |g| g.matrix_mode(gl::PROJECTION), gl::TRANSFORM_BIT),
    ("glColor", gl::CURRENT_COLOR, |g| g.color4f(0.5, 0.5, 0.5, 0.5), gl::CURRENT_BIT),
    ("glNormal", gl::CURRENT_NORMAL, |g| g.normal3f(1.0, 0.0, 0.0), gl::CURRENT_BIT),
    ("glTexCoord", gl::CURRENT_TEXTURE_COORDS, |g| g.tex_coord2f(0.5, 0.5), gl::CURRENT_BIT),
    (
        "glLightModel ambient",
        gl::LIGHT_MODEL_AMBIENT,
        |g| g.light_model_fv(gl::LIGHT_MODEL_AMBIENT, &[0.5, 0.5, 0.5, 1.0]),
        gl::LIGHTING_BIT,
    ),
    (
        "glLightModel two side",
        gl::LIGHT_MODEL_TWO_SIDE,
        |g| g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1),
        gl::LIGHTING_BIT,
    ),
    (
        "glLightModel local viewer",
        gl::LIGHT_MODEL_LOCAL_VIEWER,
        |g| g.light_model_i(gl::LIGHT_MODEL_LOCAL_VIEWER, 1),
        gl::LIGHTING_BIT,
    ),
    ("glBindTexture 1D", gl::TEXTURE_BINDING_1D, |g| g.bind_texture(gl::TEXTURE_1D, 7), gl::TEXTURE_BIT),
    ("glBindTexture 2D", gl::TEXTURE_BINDING_2D, |g| g.bind_texture(gl::TEXTURE_2D, 7), gl::TEXTURE_BIT),
    ("glBindTexture 3D", gl::TEXTURE_BINDING_3D, |g| g.bind_texture(gl::TEXTURE_3D, 7), gl::TEXTURE_BIT),
    ("glBindTexture rectangle", 0x84F6, |g| g.bind_texture(0x84F5, 7), gl::TEXTURE_BIT),
    ("glFog mode", gl::FOG_MODE, |g| g.fog_i(gl::FOG_MODE, gl::LINEAR as i32), gl::FOG_BIT),
    ("glFog density", gl::FOG_DENSITY, |g| g.fog_f(gl::FOG_DENSITY, 0.5), gl::FOG_BIT),
    ("glFog start", gl::FOG_START, |g| g.fog_f(gl::FOG_START, 2.0), gl::FOG_BIT),
    ("glFog end", gl::FOG_END, |g| g.fog_f(gl::FOG_END, 5.0), gl::FOG_BIT),
    ("glFog index", gl::FOG_INDEX, |g| g.fog_f(gl::FOG_INDEX, 3.0), gl::FOG_BIT),
    ("glFog color", gl::FOG_COLOR, |g| g.fog_fv(gl::FOG_COLOR, &[0.5, 0.25, 1.0, 1.0]), gl::FOG_BIT),
    (
        "glFog coordinate source",
        gl::FOG_COORDINATE_SOURCE,
        |g| g.fog_i(gl::FOG_COORDINATE_SOURCE, gl::FOG_COORDINATE as i32),
        gl::FOG_BIT,
    ),
    (
        "glFog distance mode (NV_fog_distance)",
        gl::FOG_DISTANCE_MODE_NV,
        |g| g.fog_i(gl::FOG_DISTANCE_MODE_NV, gl::EYE_RADIAL_NV as i32),
        gl::FOG_BIT,
    ),
    ("glListBase", gl::LIST_BASE, |g| g.list_base(5), gl::LIST_BIT),
    ("glHint fog", gl::FOG_HINT, |g| g.hint(gl::FOG_HINT, gl::NICEST), gl::HINT_BIT),
    ("glBlendColor", gl::BLEND_COLOR, |g| g.blend_color(0.5, 0.25, 1.0, 0.75), gl::COLOR_BUFFER_BIT),
    ("glBlendEquation", gl::BLEND_EQUATION, |g| g.blend_equation(gl::MAX), gl::COLOR_BUFFER_BIT),
    (
        "glBlendEquationSeparate alpha",
        blend::BLEND_EQUATION_ALPHA,
        |g| g.blend_equation_separate(gl::FUNC_ADD, gl::MIN),
        gl::COLOR_BUFFER_BIT,
    ),
    (
        "glBlendFuncSeparate src rgb",
        blend::BLEND_SRC_RGB,
        |g| g.blend_func_separate(gl::DST_COLOR, gl::ONE, gl::ZERO, gl::ONE),
        gl::COLOR_BUFFER_BIT,
    ),
    (
        "glBlendFuncSeparate dst rgb",
        blend::BLEND_DST_RGB,
        |g| g.blend_func_separate(gl::ONE, gl::DST_COLOR, gl::ONE, gl::ONE),
        gl::COLOR_BUFFER_BIT,
    ),
    (
        "glBlendFuncSeparate src alpha",
        blend::BLEND_SRC_ALPHA,
        |g| g.blend_func_separate(gl::ONE, gl::ZERO, gl::CONSTANT_ALPHA, gl::ZERO),
        gl::COLOR_BUFFER_BIT,
    ),
    (
        "glBlendFuncSeparate dst alpha",
        blend::BLEND_DST_ALPHA,
        |g| g.blend_func_separate(gl::ONE, gl::ZERO, gl::ONE, gl::CONSTANT_COLOR),
        gl::COLOR_BUFFER_BIT,
    ),
    ("glPolygonOffset factor", gl::POLYGON_OFFSET_FACTOR, |g| g.polygon_offset(2.0, 3.0), gl::POLYGON_BIT),
    ("glPolygonOffset units", gl::POLYGON_OFFSET_UNITS, |g| g.polygon_offset(2.0, 3.0), gl::POLYGON_BIT),
    (
        "glActiveStencilFaceEXT",
        gl::ACTIVE_STENCIL_FACE_EXT,
        |g| g.active_stencil_face(gl::BACK),
        gl::STENCIL_BUFFER_BIT,
    ),
    (
        "glStencilFuncSeparateATI back func",
        ffvk_gl::stencil::STENCIL_BACK_FUNC,
        |g| g.stencil_func_separate_ati(gl::LESS, gl::GREATER, 1, 3),
        gl::STENCIL_BUFFER_BIT,
    ),
    ("glStencilFunc func", gl::STENCIL_FUNC, |g| g.stencil_func(gl::LESS, 3, 7), gl::STENCIL_BUFFER_BIT),
    ("glStencilFunc ref", gl::STENCIL_REF, |g| g.stencil_func(gl::LESS, 3, 7), gl::STENCIL_BUFFER_BIT),
    ("glStencilFunc mask", gl::STENCIL_VALUE_MASK, |g| g.stencil_func(gl::LESS, 3, 7), gl::STENCIL_BUFFER_BIT),
    ("glStencilOp fail", gl::STENCIL_FAIL, |g| g.stencil_op(gl::ZERO, gl::INCR, gl::DECR), gl::STENCIL_BUFFER_BIT),
    (
        "glStencilOp depth fail",
        gl::STENCIL_PASS_DEPTH_FAIL,
        |g| g.stencil_op(gl::ZERO, gl::INCR, gl::DECR),
        gl::STENCIL_BUFFER_BIT,
    ),
    (
        "glStencilOp pass",
        gl::STENCIL_PASS_DEPTH_PASS,
        |g| g.stencil_op(gl::ZERO, gl::INCR, gl::DECR),
        gl::STENCIL_BUFFER_BIT,
    ),
    ("glStencilMask", gl::STENCIL_WRITEMASK, |g| g.stencil_mask(3), gl::STENCIL_BUFFER_BIT),
    (
        "glStencilFuncSeparate back",
        stencil::STENCIL_BACK_FUNC,
        |g| g.stencil_func_separate(gl::BACK, gl::GREATER, 1, 1),
        gl::STENCIL_BUFFER_BIT,
    ),
    (
        "glStencilOpSeparate back",
        stencil::STENCIL_BACK_FAIL,
        |g| g.stencil_op_separate(gl::BACK, gl::INVERT, gl::KEEP, gl::KEEP),
        gl::STENCIL_BUFFER_BIT,
    ),
    (
        "glStencilMaskSeparate back",
        stencil::STENCIL_BACK_WRITEMASK,
        |g| g.stencil_mask_separate(gl::BACK, 1),
        gl::STENCIL_BUFFER_BIT,
    ),
    ("glClearStencil", gl::STENCIL_CLEAR_VALUE, |g| g.clear_stencil(9), gl::STENCIL_BUFFER_BIT),
    ("glLogicOp", gl::LOGIC_OP_MODE, |g| g.logic_op(gl::XOR), gl::COLOR_BUFFER_BIT),
    ("glDrawBuffer", gl::DRAW_BUFFER, |g| g.draw_buffer(gl::NONE), gl::COLOR_BUFFER_BIT),
    // Small state completeness: colour index (state only in RGBA), raster position,
    // draw buffers, sample coverage.
    ("glIndex", gl::CURRENT_INDEX, |g| g.index_f(4.0), gl::CURRENT_BIT),
    ("glClearIndex", gl::INDEX_CLEAR_VALUE, |g| g.clear_index(3.0), gl::COLOR_BUFFER_BIT),
    ("glIndexMask", gl::INDEX_WRITEMASK, |g| g.index_mask(0x0F), gl::COLOR_BUFFER_BIT),
    ("glRasterPos4", gl::CURRENT_RASTER_POSITION, |g| g.raster_pos4f(0.5, 0.5, 0.0, 2.0), gl::CURRENT_BIT),
    ("glWindowPos3", gl::CURRENT_RASTER_POSITION, |g| g.window_pos3f(3.0, 4.0, 0.5), gl::CURRENT_BIT),
    ("glDrawBuffers", 0x8825, |g| g.draw_buffers(1, &[gl::NONE]), gl::COLOR_BUFFER_BIT),
    ("glSampleCoverage value", gl::SAMPLE_COVERAGE_VALUE, |g| g.sample_coverage(0.5, false), gl::MULTISAMPLE_BIT),
    ("glSampleCoverage invert", gl::SAMPLE_COVERAGE_INVERT, |g| g.sample_coverage(1.0, true), gl::MULTISAMPLE_BIT),
    ("glReadBuffer", gl::READ_BUFFER, |g| g.read_buffer(gl::FRONT), gl::PIXEL_MODE_BIT),
    ("glMapGrid1 segments", gl::MAP1_GRID_SEGMENTS, |g| g.map_grid1_f(5, 0.0, 1.0), gl::EVAL_BIT),
    ("glMapGrid1 domain", gl::MAP1_GRID_DOMAIN, |g| g.map_grid1_f(1, -1.0, 2.0), gl::EVAL_BIT),
    ("glMapGrid2 segments", gl::MAP2_GRID_SEGMENTS, |g| g.map_grid2_f(3, 0.0, 1.0, 4, 0.0, 1.0), gl::EVAL_BIT),
    ("glMapGrid2 domain", gl::MAP2_GRID_DOMAIN, |g| g.map_grid2_f(1, 0.5, 1.0, 1, -1.0, 0.0), gl::EVAL_BIT),
    ("glPixelZoom x", gl::ZOOM_X, |g| g.pixel_zoom(2.0, 1.0), gl::PIXEL_MODE_BIT),
    ("glPixelZoom y", gl::ZOOM_Y, |g| g.pixel_zoom(1.0, -3.0), gl::PIXEL_MODE_BIT),
    // ARB_imaging convolution (`imaging/convolution.rs`).
    (
        "glPixelTransfer POST_CONVOLUTION_RED_SCALE",
        gl::POST_CONVOLUTION_RED_SCALE,
        |g| g.pixel_transfer_f(gl::POST_CONVOLUTION_RED_SCALE, 0.5),
        gl::PIXEL_MODE_BIT,
    ),
    (
        "glPixelTransfer POST_CONVOLUTION_GREEN_SCALE",
        gl::POST_CONVOLUTION_GREEN_SCALE,
        |g| g.pixel_transfer_f(gl::POST_CONVOLUTION_GREEN_SCALE, 0.5),
        gl::PIXEL_MODE_BIT,
    ),
    (
        "glPixelTransfer POST_CONVOLUTION_BLUE_SCALE",
        gl::POST_CONVOLUTION_BLUE_SCALE,
        |g| g.pixel_transfer_f(gl::POST_CONVOLUTION_BLUE_SCALE, 0.5),
        gl::PIXEL_MODE_BIT,
    ),
    (
        "glPixelTransfer POST_CONVOLUTION_ALPHA_SCALE",
        gl::POST_CONVOLUTION_ALPHA_SCALE,
        |g| g.pixel_transfer_f(gl::POST_CONVOLUTION_ALPHA_SCALE, 0.5),
        gl::PIXEL_MODE_BIT,
    ),
    (
        "glPixelTransfer POST_CONVOLUTION_RED_BIAS",
        gl::POST_CONVOLUTION_RED_BIAS,
        |g| g.pixel_transfer_f(gl::POST_CONVOLUTION_RED_BIAS, 0.5),
        gl::PIXEL_MODE_BIT,
    ),
    (
        "glPixelTransfer POST_CONVOLUTION_GREEN_BIAS",
        gl::POST_CONVOLUTION_GREEN_BIAS,
        |g| g.pixel_transfer_f(gl::POST_CONVOLUTION_GREEN_BIAS, 0.5),
        gl::PIXEL_MODE_BIT,
    ),
    (
        "glPixelTransfer POST_CONVOLUTION_BLUE_BIAS",
        gl::POST_CONVOLUTION_BLUE_BIAS,
        |g| g.pixel_transfer_f(gl::POST_CONVOLUTION_BLUE_BIAS, 0.5),
        gl::PIXEL_MODE_BIT,
    ),
    (
        "glPixelTransfer POST_CONVOLUTION_ALPHA_BIAS",
        gl::POST_CONVOLUTION_ALPHA_BIAS,
        |g| g.pixel_transfer_f(gl::POST_CONVOLUTION_ALPHA_BIAS, 0.5),
        gl::PIXEL_MODE_BIT,
    ),
    ("glPixelTransfer RED_SCALE", gl::RED_SCALE, |g| g.pixel_transfer_f(gl::RED_SCALE, 0.5), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer GREEN_SCALE", gl::GREEN_SCALE, |g| g.pixel_transfer_f(gl::GREEN_SCALE, 0.5), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer BLUE_SCALE", gl::BLUE_SCALE, |g| g.pixel_transfer_f(gl::BLUE_SCALE, 0.5), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer ALPHA_SCALE", gl::ALPHA_SCALE, |g| g.pixel_transfer_f(gl::ALPHA_SCALE, 0.5), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer DEPTH_SCALE", gl::DEPTH_SCALE, |g| g.pixel_transfer_f(gl::DEPTH_SCALE, 0.5), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer RED_BIAS", gl::RED_BIAS, |g| g.pixel_transfer_f(gl::RED_BIAS, 0.5), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer GREEN_BIAS", gl::GREEN_BIAS, |g| g.pixel_transfer_f(gl::GREEN_BIAS, 0.5), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer BLUE_BIAS", gl::BLUE_BIAS, |g| g.pixel_transfer_f(gl::BLUE_BIAS, 0.5), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer ALPHA_BIAS", gl::ALPHA_BIAS, |g| g.pixel_transfer_f(gl::ALPHA_BIAS, 0.5), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer DEPTH_BIAS", gl::DEPTH_BIAS, |g| g.pixel_transfer_f(gl::DEPTH_BIAS, 0.5), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer INDEX_SHIFT", gl::INDEX_SHIFT, |g| g.pixel_transfer_f(gl::INDEX_SHIFT, 1.0), gl::PIXEL_MODE_BIT),
    (
        "glPixelTransfer INDEX_OFFSET",
        gl::INDEX_OFFSET,
        |g| g.pixel_transfer_f(gl::INDEX_OFFSET, 1.0),
        gl::PIXEL_MODE_BIT,
    ),
    ("glPixelTransfer MAP_COLOR", gl::MAP_COLOR, |g| g.pixel_transfer_f(gl::MAP_COLOR, 1.0), gl::PIXEL_MODE_BIT),
    ("glPixelTransfer MAP_STENCIL", gl::MAP_STENCIL, |g| g.pixel_transfer_f(gl::MAP_STENCIL, 1.0), gl::PIXEL_MODE_BIT),
    ("glRasterPos", gl::CURRENT_RASTER_POSITION, |g| g.window_pos2i(3, 4), gl::CURRENT_BIT),
    (
        "glRasterPos colour",
        gl::CURRENT_RASTER_COLOR,
        |g| {
            g.color4f(0.5, 0.25, 0.0, 1.0);
            g.window_pos2i(3, 4)
        },
        gl::CURRENT_BIT,
    ),
    (
        "glRasterPos texcoord",
        gl::CURRENT_RASTER_TEXTURE_COORDS,
        |g| {
            g.tex_coord2f(0.5, 0.25);
            g.window_pos2i(3, 4)
        },
        gl::CURRENT_BIT,
    ),
];

/// Capabilities: glIsEnabled and the groups GL 2.1 table 6.x puts them in (ENABLE_BIT
/// always, and their own group).
const CAPS: &[(GLenum, GLbitfield)] = &[
    (gl::DEPTH_TEST, gl::DEPTH_BUFFER_BIT),
    (gl::BLEND, gl::COLOR_BUFFER_BIT),
    (gl::ALPHA_TEST, gl::COLOR_BUFFER_BIT),
    (gl::CULL_FACE, gl::POLYGON_BIT),
    (gl::SCISSOR_TEST, gl::SCISSOR_BIT),
    (gl::LIGHTING, gl::LIGHTING_BIT),
    (gl::LIGHT0 + 3, gl::LIGHTING_BIT),
    (gl::COLOR_MATERIAL, gl::LIGHTING_BIT),
    (gl::NORMALIZE, gl::TRANSFORM_BIT),
    (gl::RESCALE_NORMAL, gl::TRANSFORM_BIT),
    (gl::TEXTURE_1D, gl::TEXTURE_BIT),
    (gl::TEXTURE_2D, gl::TEXTURE_BIT),
    (gl::TEXTURE_3D, gl::TEXTURE_BIT),
    (0x84F5, gl::TEXTURE_BIT),
    (gl::TEXTURE_CUBE_MAP, gl::TEXTURE_BIT),
    (gl::TEXTURE_GEN_S, gl::TEXTURE_BIT),
    (gl::TEXTURE_GEN_Q, gl::TEXTURE_BIT),
    (gl::FOG, gl::FOG_BIT),
    (gl::POLYGON_OFFSET_FILL, gl::POLYGON_BIT),
    (gl::POLYGON_OFFSET_LINE, gl::POLYGON_BIT),
    (gl::POLYGON_OFFSET_POINT, gl::POLYGON_BIT),
    (gl::STENCIL_TEST, gl::STENCIL_BUFFER_BIT),
    (gl::COLOR_LOGIC_OP, gl::COLOR_BUFFER_BIT),
    (gl::INDEX_LOGIC_OP, gl::COLOR_BUFFER_BIT),
    (gl::CLIP_PLANE0, gl::TRANSFORM_BIT),
    (gl::CLIP_PLANE0 + 7, gl::TRANSFORM_BIT),
    (gl::LINE_STIPPLE, gl::LINE_BIT),
    (gl::LINE_SMOOTH, gl::LINE_BIT),
    (gl::POINT_SMOOTH, gl::POINT_BIT),
    (gl::POLYGON_STIPPLE, gl::POLYGON_BIT),
    (ffvk_gl::points::POINT_SPRITE, gl::POINT_BIT),
    (gl::AUTO_NORMAL, gl::EVAL_BIT),
    (gl::MAP1_VERTEX_3, gl::EVAL_BIT),
    (gl::MAP1_INDEX, gl::EVAL_BIT),
    (gl::MAP2_TEXTURE_COORD_2, gl::EVAL_BIT),
    (gl::MAP2_VERTEX_4, gl::EVAL_BIT),
    (gl::CONVOLUTION_1D, gl::PIXEL_MODE_BIT),
    (gl::CONVOLUTION_2D, gl::PIXEL_MODE_BIT),
    (gl::SEPARABLE_2D, gl::PIXEL_MODE_BIT),
    // GL_ARB_imaging (pixel/enable in GL 2.1's tables).
    (gl::COLOR_TABLE, gl::PIXEL_MODE_BIT),
    (gl::POST_CONVOLUTION_COLOR_TABLE, gl::PIXEL_MODE_BIT),
    (gl::POST_COLOR_MATRIX_COLOR_TABLE, gl::PIXEL_MODE_BIT),
    (gl::HISTOGRAM, gl::PIXEL_MODE_BIT),
    (gl::MINMAX, gl::PIXEL_MODE_BIT),
];

/// Convolution parameters (glGetConvolutionParameter) are in the pixel group (GL 2.1 table
/// 6.19); the filters themselves are in no group (a filter defined inside a push stays).
#[test]
fn convolution_parameters_are_in_the_pixel_group_and_filters_in_none() {
    let targets = [gl::CONVOLUTION_1D, gl::CONVOLUTION_2D, gl::SEPARABLE_2D];
    let sets: [(GLenum, &[f32]); 4] = [
        (gl::CONVOLUTION_BORDER_MODE, &[gl::REPLICATE_BORDER as f32]),
        (gl::CONVOLUTION_BORDER_COLOR, &[0.5, 0.25, 1.0, 0.0]),
        (gl::CONVOLUTION_FILTER_SCALE, &[2.0, 3.0, 4.0, 5.0]),
        (gl::CONVOLUTION_FILTER_BIAS, &[-1.0, 0.5, 0.0, 1.0]),
    ];
    for target in targets {
        for (pname, v) in sets {
            let mut g = GlContext::new(NullBackend);
            let initial = g.get_convolution_parameter_fv(target, pname);
            assert!(!initial.is_empty() && initial != v, "0x{pname:04X} has a different initial value");
            g.push_attrib(gl::PIXEL_MODE_BIT);
            g.convolution_parameter_fv(target, pname, v);
            assert_eq!(g.get_convolution_parameter_fv(target, pname), v, "0x{target:04X} 0x{pname:04X}");
            g.pop_attrib();
            assert_eq!(g.get_convolution_parameter_fv(target, pname), initial, "PIXEL_MODE_BIT restores it");
            assert_eq!(g.get_error(), gl::NO_ERROR);
        }
        let mut g = GlContext::new(NullBackend);
        g.push_attrib(gl::ALL_ATTRIB_BITS);
        let px = [255u8; 12];
        match target {
            gl::CONVOLUTION_1D => g.convolution_filter_1d(target, gl::RGB, 3, gl::RGBA, gl::UNSIGNED_BYTE, &px),
            gl::CONVOLUTION_2D => g.convolution_filter_2d(target, gl::RGB, 3, 1, gl::RGBA, gl::UNSIGNED_BYTE, &px),
            _ => g.separable_filter_2d(target, gl::RGB, 3, 1, gl::RGBA, gl::UNSIGNED_BYTE, &px, &px),
        }
        g.pop_attrib();
        assert_eq!(g.get_convolution_parameter_fv(target, gl::CONVOLUTION_WIDTH), [3.0], "0x{target:04X} kept");
        assert_eq!(g.get_convolution_parameter_fv(target, gl::CONVOLUTION_FORMAT), [gl::RGB as f32]);
        assert_eq!(g.get_error(), gl::NO_ERROR);
    }
}

/// glMap's control points, orders and domains: glGetMap, in no attribute group (GL 2.1
/// table 6.37: "—"), so glPopAttrib of every group keeps a map set inside the push.
#[test]
fn evaluator_maps_are_in_no_attrib_group() {
    let mut g = GlContext::new(NullBackend);
    g.push_attrib(0xFFFF_FFFF);
    g.map2_f(gl::MAP2_NORMAL, 0.0, 2.0, 3, 1, -1.0, 1.0, 3, 1, &[0.5, 0.25, 1.0]);
    g.pop_attrib();
    assert_eq!(g.get_map_fv(gl::MAP2_NORMAL, gl::COEFF), vec![0.5, 0.25, 1.0]);
    assert_eq!(g.get_map_fv(gl::MAP2_NORMAL, gl::DOMAIN), vec![0.0, 2.0, -1.0, 1.0]);
    assert_eq!(g.get_map_iv(gl::MAP2_NORMAL, gl::ORDER), vec![1, 1]);
    assert_eq!(g.get_error(), gl::NO_ERROR);
}

/// GL_PROVOKING_VERTEX: in no attribute group as Mesa keeps it (llvmpipe's glPopAttrib
/// of every group leaves it; `tests/tests/provoking.rs` compares).
#[test]
fn provoking_vertex_is_in_no_attrib_group() {
    let mut g = GlContext::new(NullBackend);
    g.push_attrib(0xFFFF_FFFF);
    g.provoking_vertex(gl::FIRST_VERTEX_CONVENTION);
    g.pop_attrib();
    assert_eq!(get(&mut g, gl::PROVOKING_VERTEX), vec![gl::FIRST_VERTEX_CONVENTION as f32]);
}

/// glClipPlane: no glGet pname (glGetClipPlane), in TRANSFORM_BIT.
#[test]
fn clip_planes_are_in_the_transform_group() {
    let mut g = GlContext::new(NullBackend);
    g.push_attrib(gl::TRANSFORM_BIT);
    g.clip_plane(gl::CLIP_PLANE0 + 2, [1.0, 2.0, 3.0, 4.0]);
    assert_eq!(g.get_clip_plane(gl::CLIP_PLANE0 + 2), vec![1.0, 2.0, 3.0, 4.0]);
    g.pop_attrib();
    assert_eq!(g.get_clip_plane(gl::CLIP_PLANE0 + 2), vec![0.0; 4]);
    assert_eq!(g.get_error(), gl::NO_ERROR);
}

/// glBindSampler: SAMPLER_BINDING (per active unit) is in no attribute group — llvmpipe
/// keeps the binding across glPopAttrib(TEXTURE_BIT) (measured, `tests/tests/samplers.rs`).
#[test]
fn sampler_bindings_are_in_no_attrib_group() {
    let mut g = GlContext::new(NullBackend);
    let s = g.gen_samplers(1)[0];
    g.push_attrib(gl::ALL_ATTRIB_BITS);
    g.bind_sampler(0, s);
    assert_eq!(get(&mut g, gl::SAMPLER_BINDING), vec![s as f32]);
    g.pop_attrib();
    assert_eq!(get(&mut g, gl::SAMPLER_BINDING), vec![s as f32]);
}

fn get(g: &mut GlContext<NullBackend>, pname: GLenum) -> Vec<f32> {
    let v = g.get_float_v(pname);
    assert_eq!(g.get_error(), gl::NO_ERROR, "glGet(0x{pname:04X}) is answered");
    v
}

#[test]
fn every_settable_value_has_a_query_and_an_attrib_group() {
    for &(name, pname, set, group) in VALUES {
        let mut g = GlContext::new(NullBackend);
        let initial = get(&mut g, pname);
        g.push_attrib(group);
        set(&mut g);
        assert_eq!(g.get_error(), gl::NO_ERROR, "{name}");
        let changed = get(&mut g, pname);
        assert_ne!(changed, initial, "{name}: glGet sees the new value");
        g.pop_attrib();
        assert_eq!(get(&mut g, pname), initial, "{name}: glPopAttrib restores it");
        // Another group leaves it alone.
        let other = if group == gl::CURRENT_BIT { gl::POINT_BIT } else { gl::CURRENT_BIT };
        g.push_attrib(other);
        set(&mut g);
        g.pop_attrib();
        assert_eq!(get(&mut g, pname), changed, "{name}: not restored by another group");
    }
}

#[test]
fn every_capability_has_is_enabled_and_attrib_groups() {
    for &(cap, group) in CAPS {
        for mask in [gl::ENABLE_BIT, group] {
            let mut g = GlContext::new(NullBackend);
            assert!(!g.is_enabled(cap), "0x{cap:04X} starts disabled");
            g.push_attrib(mask);
            g.enable(cap);
            assert!(g.is_enabled(cap), "glIsEnabled(0x{cap:04X}) sees glEnable");
            g.pop_attrib();
            assert!(!g.is_enabled(cap), "0x{cap:04X}: group 0x{mask:X} restores it");
            assert_eq!(g.get_error(), gl::NO_ERROR);
        }
    }
}

/// glTexEnv state has glGetTexEnv as its query and TEXTURE_BIT as its group: each value
/// set inside a push reads back changed, and the pop restores the initial value.
#[test]
fn every_tex_env_value_has_a_query_and_the_texture_bit() {
    let e = |v: GLenum| v as i32;
    let rows: &[(GLenum, GLenum, i32)] = &[
        (gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, e(gl::COMBINE)),
        (gl::TEXTURE_ENV, gl::COMBINE_RGB, e(gl::DOT3_RGBA)),
        (gl::TEXTURE_ENV, gl::COMBINE_ALPHA, e(gl::INTERPOLATE)),
        (gl::TEXTURE_ENV, gl::SOURCE0_RGB, e(gl::CONSTANT)),
        (gl::TEXTURE_ENV, gl::SOURCE1_RGB, e(gl::TEXTURE3)),
        (gl::TEXTURE_ENV, gl::SOURCE2_RGB, e(gl::PRIMARY_COLOR)),
        (gl::TEXTURE_ENV, gl::SOURCE0_ALPHA, e(gl::PREVIOUS)),
        (gl::TEXTURE_ENV, gl::SOURCE1_ALPHA, e(gl::ONE)),
        (gl::TEXTURE_ENV, gl::SOURCE2_ALPHA, e(gl::ZERO)),
        (gl::TEXTURE_ENV, gl::OPERAND0_RGB, e(gl::ONE_MINUS_SRC_COLOR)),
        (gl::TEXTURE_ENV, gl::OPERAND1_RGB, e(gl::SRC_ALPHA)),
        (gl::TEXTURE_ENV, gl::OPERAND2_RGB, e(gl::ONE_MINUS_SRC_ALPHA)),
        (gl::TEXTURE_ENV, gl::OPERAND0_ALPHA, e(gl::ONE_MINUS_SRC_ALPHA)),
        (gl::TEXTURE_ENV, gl::OPERAND1_ALPHA, e(gl::ONE_MINUS_SRC_ALPHA)),
        (gl::TEXTURE_ENV, gl::OPERAND2_ALPHA, e(gl::ONE_MINUS_SRC_ALPHA)),
        (gl::TEXTURE_ENV, gl::RGB_SCALE, 2),
        (gl::TEXTURE_ENV, gl::ALPHA_SCALE, 4),
        (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, 3),
    ];
    for &(target, pname, v) in rows {
        let mut g = GlContext::new(NullBackend);
        g.active_texture(gl::TEXTURE5);
        let initial = g.get_tex_env_iv(target, pname);
        assert_eq!(initial.len(), 1, "0x{pname:04X} has a query");
        g.push_attrib(gl::TEXTURE_BIT);
        g.tex_env_i(target, pname, v);
        assert_eq!(g.get_tex_env_iv(target, pname), [v], "0x{pname:04X} reads back");
        assert_eq!(g.get_tex_env_fv(target, pname), [v as f32], "0x{pname:04X} as a float");
        g.pop_attrib();
        assert_eq!(g.get_tex_env_iv(target, pname), initial, "0x{pname:04X} restored by TEXTURE_BIT");
        assert_eq!(g.get_error(), gl::NO_ERROR);
    }
    let mut g = GlContext::new(NullBackend);
    g.push_attrib(gl::TEXTURE_BIT);
    g.tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, &[0.5, 1.0, 0.0, 0.25]);
    assert_eq!(g.get_tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR), [0.5, 1.0, 0.0, 0.25]);
    g.pop_attrib();
    assert_eq!(g.get_tex_env_fv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR), [0.0; 4]);
}

/// Selection and feedback state (GL 2.1 table 6.31): a glGet query each and no attrib
/// group, so glPopAttrib(ALL_ATTRIB_BITS) leaves it as set.
#[test]
fn selection_and_feedback_state_has_queries_and_no_attrib_group() {
    let rows: &[(&str, GLenum, Set, f32)] = &[
        ("glSelectBuffer", gl::SELECTION_BUFFER_SIZE, |g| g.select_buffer(32), 32.0),
        ("glFeedbackBuffer size", gl::FEEDBACK_BUFFER_SIZE, |g| g.feedback_buffer(24, gl::_3D_COLOR), 24.0),
        (
            "glFeedbackBuffer type",
            gl::FEEDBACK_BUFFER_TYPE,
            |g| g.feedback_buffer(24, gl::_3D_COLOR),
            gl::_3D_COLOR as f32,
        ),
        (
            "glRenderMode",
            gl::RENDER_MODE,
            |g| {
                g.select_buffer(8);
                g.render_mode(gl::SELECT);
            },
            gl::SELECT as f32,
        ),
        (
            "glPushName",
            gl::NAME_STACK_DEPTH,
            |g| {
                g.select_buffer(8);
                g.render_mode(gl::SELECT);
                g.push_name(1);
                g.push_name(2);
            },
            2.0,
        ),
    ];
    for &(name, pname, set, want) in rows {
        let mut g = GlContext::new(NullBackend);
        g.push_attrib(gl::ALL_ATTRIB_BITS);
        set(&mut g);
        assert_eq!(get(&mut g, pname), [want], "{name}: glGet sees it");
        g.pop_attrib();
        assert_eq!(get(&mut g, pname), [want], "{name}: in no attrib group");
    }
    let mut g = GlContext::new(NullBackend);
    assert_eq!(get(&mut g, gl::RENDER_MODE), [gl::RENDER as f32]);
    assert_eq!(get(&mut g, gl::FEEDBACK_BUFFER_TYPE), [gl::_2D as f32]);
    assert_eq!(get(&mut g, gl::MAX_NAME_STACK_DEPTH), [64.0]);
}

/// Texture object parameters (GL 2.1 table 6.16, ARB_depth_texture/ARB_shadow rows and a
/// sampler one): glGetTexParameter sees each, glPopAttrib(TEXTURE_BIT) restores it on the
/// object bound at the push.
#[test]
fn texture_object_parameters_have_queries_and_the_texture_group() {
    use ffvk_gl::shadow::{COMPARE_R_TO_TEXTURE, DEPTH_TEXTURE_MODE, TEXTURE_COMPARE_FUNC, TEXTURE_COMPARE_MODE};
    let rows = [
        (DEPTH_TEXTURE_MODE, gl::LUMINANCE, gl::ALPHA),
        (TEXTURE_COMPARE_MODE, gl::NONE, COMPARE_R_TO_TEXTURE),
        (TEXTURE_COMPARE_FUNC, gl::LEQUAL, gl::GEQUAL),
        (gl::TEXTURE_MIN_FILTER, gl::NEAREST_MIPMAP_LINEAR, gl::LINEAR),
    ];
    for (pname, initial, set) in rows {
        let mut g = GlContext::new(NullBackend);
        let t = g.gen_textures(1)[0];
        g.bind_texture(gl::TEXTURE_2D, t);
        assert_eq!(g.get_tex_parameter_iv(gl::TEXTURE_2D, pname), [initial as i32], "{pname:#x} initial");
        g.push_attrib(gl::TEXTURE_BIT);
        g.tex_parameter_i(gl::TEXTURE_2D, pname, set as i32);
        assert_eq!(g.get_tex_parameter_iv(gl::TEXTURE_2D, pname), [set as i32], "{pname:#x} set");
        g.pop_attrib();
        assert_eq!(g.get_tex_parameter_iv(gl::TEXTURE_2D, pname), [initial as i32], "{pname:#x} popped");
        assert_eq!(g.get_error(), gl::NO_ERROR);
    }
}
