//! Calls compiled into a display list between glBegin and glEnd: those GL allows there
//! (vertex attributes, glMaterial, glCallList, glEvalCoord/Point, glVertex) execute, every
//! other one records INVALID_OPERATION when the list executes and has no effect (Mesa
//! compiles the error, as piglit's gl-1.0-beginend-coverage and gl-1.0-dlist-beginend
//! check). The error after each list, and the state the call would have changed,
//! compared with real GL (llvmpipe).

use ffvk::{gl, Gl};
use ffvk_tests::*;

type Call = (&'static str, fn(&mut dyn Gl));

const CALLS: &[Call] = &[
    ("glAlphaFunc", |g| g.alpha_func(gl::GREATER, 0.5)),
    ("glEnable", |g| g.enable(gl::DEPTH_TEST)),
    ("glDisable", |g| g.disable(gl::DITHER)),
    ("glMatrixMode", |g| g.matrix_mode(gl::PROJECTION)),
    ("glLoadIdentity", |g| g.load_identity()),
    ("glTranslatef", |g| g.translate_f(1.0, 2.0, 3.0)),
    ("glPushMatrix", |g| g.push_matrix()),
    ("glViewport", |g| g.viewport(1, 2, 3, 4)),
    ("glScissor", |g| g.scissor(1, 2, 3, 4)),
    ("glPolygonMode", |g| g.polygon_mode(gl::FRONT, gl::LINE)),
    ("glShadeModel", |g| g.shade_model(gl::FLAT)),
    ("glLightfv", |g| g.light_fv(gl::LIGHT0, gl::DIFFUSE, &[0.5, 0.5, 0.5, 1.0])),
    ("glLightModeli", |g| g.light_model_i(gl::LIGHT_MODEL_TWO_SIDE, 1)),
    ("glColorMaterial", |g| g.color_material(gl::FRONT, gl::AMBIENT)),
    ("glFogf", |g| g.fog_f(gl::FOG_DENSITY, 0.5)),
    ("glBindTexture", |g| g.bind_texture(gl::TEXTURE_2D, 0)),
    ("glTexParameteri", |g| g.tex_parameter_i(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32)),
    ("glTexEnvi", |g| g.tex_env_i(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::DECAL as i32)),
    ("glClear", |g| g.clear(gl::COLOR_BUFFER_BIT)),
    ("glClearColor", |g| g.clear_color(0.1, 0.2, 0.3, 0.4)),
    ("glPushAttrib", |g| g.push_attrib(gl::ALL_ATTRIB_BITS)),
    ("glLineWidth", |g| g.line_width(2.0)),
    ("glPointSize", |g| g.point_size(3.0)),
    ("glBlendFunc", |g| g.blend_func(gl::ONE, gl::ONE)),
    ("glDepthFunc", |g| g.depth_func(gl::ALWAYS)),
    ("glDepthMask", |g| g.depth_mask(false)),
    ("glCullFace", |g| g.cull_face(gl::FRONT)),
    ("glFrontFace", |g| g.front_face(gl::CW)),
    ("glHint", |g| g.hint(gl::FOG_HINT, gl::NICEST)),
    ("glRasterPos3f", |g| g.raster_pos3f(0.5, 0.5, 0.0)),
    ("glPolygonOffset", |g| g.polygon_offset(1.0, 1.0)),
    ("glActiveTexture", |g| g.active_texture(gl::TEXTURE1)),
    ("glRectf", |g| g.rect_f(0.0, 0.0, 1.0, 1.0)),
    ("glDrawArrays", |g| g.draw_arrays(gl::POINTS, 0, 1)),
    ("glBegin", |g| g.begin(gl::LINES)),
    // Not compiled: executed at once, outside any primitive for GL (no error).
    ("glGetFloatv", |g| {
        g.get_float_v(gl::LINE_WIDTH);
    }),
    ("glIsEnabled", |g| {
        g.is_enabled(gl::LIGHTING);
    }),
    // Allowed between glBegin and glEnd: no error.
    ("glColor4f", |g| g.color4f(0.1, 0.2, 0.3, 0.4)),
    ("glNormal3f", |g| g.normal3f(0.0, 1.0, 0.0)),
    ("glTexCoord2f", |g| g.tex_coord2f(0.25, 0.75)),
    ("glMaterialfv", |g| g.material_fv(gl::FRONT, gl::DIFFUSE, &[0.1, 0.2, 0.3, 1.0])),
    ("glEdgeFlag", |g| g.edge_flag(false)),
    ("glVertex2f", |g| g.vertex2f(0.0, 0.0)),
];

/// Per call: the error after the list executes, then a few states it would change.
fn run(g: &mut dyn Gl) -> Vec<(String, Vec<f32>)> {
    let mut out = Vec::new();
    for (name, call) in CALLS {
        let list = g.gen_lists(1);
        g.new_list(list, gl::COMPILE);
        g.begin(gl::POINTS);
        call(g);
        // A vertex after it: without one llvmpipe leaves the list's current colour
        // uninitialised (measured).
        g.vertex2f(0.5, 0.5);
        g.end();
        g.end_list();
        let compiled = g.get_error();
        g.call_list(list);
        let executed = g.get_error();
        g.delete_lists(list, 1);
        let state = [
            g.get_float_v(gl::ALPHA_TEST_FUNC),
            g.get_float_v(gl::VIEWPORT),
            g.get_float_v(gl::MATRIX_MODE),
            g.get_float_v(gl::SHADE_MODEL),
            g.get_float_v(gl::COLOR_CLEAR_VALUE),
            g.get_float_v(gl::LINE_WIDTH),
            g.get_float_v(gl::DEPTH_FUNC),
            g.get_float_v(gl::CURRENT_COLOR),
            g.get_float_v(gl::ATTRIB_STACK_DEPTH),
            g.get_float_v(gl::MODELVIEW_MATRIX),
        ]
        .concat();
        out.push((format!("{name}: compile 0x{compiled:04x}, execute 0x{executed:04x}"), state));
    }
    out
}

/// A list of a glRectf and one of a glBegin/glEnd, compiled outside any primitive and
/// called between the caller's glBegin and glEnd: INVALID_OPERATION at the call.
fn run_nested(g: &mut dyn Gl) -> Vec<u32> {
    let list = g.gen_lists(2);
    g.new_list(list, gl::COMPILE);
    g.rect_f(-1.0, -1.0, 1.0, 1.0);
    g.end_list();
    g.new_list(list + 1, gl::COMPILE);
    g.begin(gl::POINTS);
    g.vertex2f(0.0, 0.0);
    g.end();
    g.end_list();
    let mut out = vec![g.get_error()];
    for l in [list, list + 1] {
        g.begin(gl::POINTS);
        g.call_list(l);
        g.vertex2f(0.0, 0.0);
        g.end();
        out.push(g.get_error());
    }
    g.delete_lists(list, 2);
    out
}

#[test]
fn lists_drawing_inside_the_callers_begin() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run_nested(&mut ctx);
    teardown(ctx, &log);
    let mut r = ref_gl(16, 16);
    assert_eq!(ours, run_nested(&mut r));
}

#[test]
fn calls_compiled_between_begin_and_end() {
    let (mut ctx, log) = validated_context(16, 16);
    let ours = run(&mut ctx);
    teardown(ctx, &log);
    let mut r = ref_gl(16, 16);
    let theirs = run(&mut r);
    let bad: Vec<String> = ours
        .iter()
        .zip(&theirs)
        .filter(|(o, t)| o != t)
        .map(|(o, t)| format!("ffvk {o:?}\n  llvmpipe {t:?}"))
        .collect();
    assert!(bad.is_empty(), "{} of {} differ:\n{}", bad.len(), CALLS.len(), bad.join("\n"));
    assert_eq!(ours.len(), theirs.len());
}

/// Three lists compiled apart: one leaves a glBegin(QUADS) open at glEndList, the next
/// holds a colour and four vertices, the last a glEnd alone (GL 2.1 §5.4 compiles glBegin
/// and glEnd as any other call). `caller_begin`: called between the caller's own
/// glBegin(QUADS) and nothing else: the first list's glBegin is then the
/// INVALID_OPERATION, the caller's primitive takes the vertices and the third list ends
/// it (piglit's gl-1.0-dlist-beginend).
fn split_primitive(g: &mut dyn Gl, caller_begin: bool) {
    g.clear_color(0.0, 0.0, 0.0, 1.0);
    g.clear(gl::COLOR_BUFFER_BIT);
    let l = g.gen_lists(3);
    g.new_list(l, gl::COMPILE);
    g.begin(gl::QUADS);
    g.end_list();
    g.new_list(l + 1, gl::COMPILE);
    g.color4f(0.0, 1.0, 0.0, 1.0);
    for (x, y) in [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)] {
        g.vertex2f(x, y);
    }
    g.end_list();
    g.new_list(l + 2, gl::COMPILE);
    g.end();
    g.end_list();
    assert_eq!(g.get_error(), gl::NO_ERROR, "compiling the three lists");
    g.color4f(1.0, 0.0, 0.0, 1.0);
    if caller_begin {
        g.begin(gl::QUADS);
    }
    for n in l..l + 3 {
        g.call_list(n);
    }
}

#[test]
fn a_primitive_begun_in_one_list_and_ended_in_another() {
    let t = Tolerance::DEFAULT;
    judge("lists_split_primitive", 32, 32, t, &|g| split_primitive(g, false), &|g| {
        g.clear_color(0.0, 0.0, 0.0, 1.0);
        g.clear(gl::COLOR_BUFFER_BIT);
    });
    judge_expecting(
        "lists_split_primitive_in_callers_begin",
        32,
        32,
        t,
        gl::INVALID_OPERATION,
        &|g| split_primitive(g, true),
        &|g| {
            g.clear_color(0.0, 0.0, 0.0, 1.0);
            g.clear(gl::COLOR_BUFFER_BIT);
            g.end();
        },
    );
}
