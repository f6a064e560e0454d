//! The second places a settable state needs: its glGet query and its glPushAttrib group.
//! One row per state; a state added without its query or attrib group fails here (set a
//! non-default value inside a push: the query sees it, the pop restores the default).

use ffvk_gl::blend;
use ffvk_gl::consts as gl;
use ffvk_gl::{GLbitfield, GLenum, Gl, GlContext, NullBackend};

type Set = fn(&mut GlContext<NullBackend>);

/// (glGet pname, setter of a non-default value, attrib group).
const VALUES: &[(&str, GLenum, Set, GLbitfield)] = &[
    ("glDepthFunc", gl::DEPTH_FUNC, |g| g.depth_func(gl::GEQUAL), gl::DEPTH_BUFFER_BIT),
    ("glDepthMask", gl::DEPTH_WRITEMASK, |g| g.depth_mask(false), gl::DEPTH_BUFFER_BIT),
    ("glClearDepth", gl::DEPTH_CLEAR_VALUE, |g| g.clear_depth(0.25), gl::DEPTH_BUFFER_BIT),
    ("glColorMask", gl::COLOR_WRITEMASK, |g| g.color_mask(false, true, false, true), gl::COLOR_BUFFER_BIT),
    ("glClearColor", gl::COLOR_CLEAR_VALUE, |g| g.clear_color(0.5, 0.25, 1.0, 1.0), gl::COLOR_BUFFER_BIT),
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
    ("glBindTexture 2D", gl::TEXTURE_BINDING_2D, |g| g.bind_texture(gl::TEXTURE_2D, 7), gl::TEXTURE_BIT),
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
    (gl::TEXTURE_2D, gl::TEXTURE_BIT),
    (gl::TEXTURE_CUBE_MAP, gl::TEXTURE_BIT),
    (gl::TEXTURE_GEN_S, gl::TEXTURE_BIT),
    (gl::TEXTURE_GEN_Q, gl::TEXTURE_BIT),
    (gl::FOG, gl::FOG_BIT),
    (gl::POLYGON_OFFSET_FILL, gl::POLYGON_BIT),
    (gl::POLYGON_OFFSET_LINE, gl::POLYGON_BIT),
    (gl::POLYGON_OFFSET_POINT, gl::POLYGON_BIT),
    (gl::LINE_STIPPLE, gl::LINE_BIT),
    (gl::LINE_SMOOTH, gl::LINE_BIT),
    (gl::POINT_SMOOTH, gl::POINT_BIT),
    (gl::POLYGON_STIPPLE, gl::POLYGON_BIT),
    (ffvk_gl::points::POINT_SPRITE, gl::POINT_BIT),
];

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
