//! Errors, enables, queries, raster state and lighting.

use ffvk::{gl, Gl};

use super::{exports, param_count};
use crate::ffi;

/// Params of a `…v` call converted to f32 (integer forms: colours map to [−1, 1]).
unsafe fn params_i(pname: u32, p: *const i32) -> Option<Vec<f32>> {
    let colour = param_count(pname) == 4 && !matches!(pname, gl::POSITION | gl::OBJECT_PLANE | gl::EYE_PLANE);
    // SAFETY: GL's contract: `p` holds param_count(pname) values.
    let v = unsafe { ffi::read(p, param_count(pname)) }?;
    Some(
        v.into_iter()
            .map(|x| if colour { ((2.0 * f64::from(x) + 1.0) / f64::from(u32::MAX)) as f32 } else { x as f32 })
            .collect(),
    )
}

/// Params of a float `…v` call.
unsafe fn params_f(pname: u32, p: *const f32) -> Option<Vec<f32>> {
    // SAFETY: GL's contract: `p` holds param_count(pname) values.
    unsafe { ffi::read(p, param_count(pname)) }
}

/// glAccum: GL_INVALID_OPERATION while the read drawable is not the draw drawable (what
/// Mesa does, after GLX_SGI_make_current_read: the accumulation buffer is the draw
/// drawable's), else ffvk's.
fn accum(c: &mut crate::Ctx, op: u32, value: f32) {
    if c.gl.backend().reads_elsewhere() {
        c.record(gl::INVALID_OPERATION);
        return;
    }
    c.gl.accum(op, value);
}

/// Bytes a 32×32 stipple bitmap spans under the unpack (or pack) pixel store.
fn stipple_len(c: &mut crate::Ctx, pack: bool) -> usize {
    let mut q =
        |unpack: u32, packed: u32| c.gl.get_integer_v(if pack { packed } else { unpack }).first().copied().unwrap_or(0);
    let store = ffvk_gl::pixels::PixelStore {
        alignment: q(gl::UNPACK_ALIGNMENT, gl::PACK_ALIGNMENT),
        row_length: q(gl::UNPACK_ROW_LENGTH, gl::PACK_ROW_LENGTH),
        skip_rows: q(gl::UNPACK_SKIP_ROWS, gl::PACK_SKIP_ROWS),
        skip_pixels: q(gl::UNPACK_SKIP_PIXELS, gl::PACK_SKIP_PIXELS),
    };
    ffvk_gl::stipple::bitmap_len(&store)
}

/// Reports a NULL params pointer and records the error in the current context.
fn gen_queries(c: &mut crate::Ctx, n: i32, out: *mut u32) {
    let v = c.gl.gen_queries(n);
    // SAFETY: GL's contract: `out` has room for `n` names.
    unsafe { ffi::write(out, &v) }
}

fn delete_queries(c: &mut crate::Ctx, n: i32, p: *const u32) {
    // SAFETY: GL's contract: `p` holds `n` names.
    match unsafe { ffi::read(p, usize::try_from(n).unwrap_or(0)) } {
        Some(v) if n >= 0 => c.gl.delete_queries(&v),
        _ => c.record(gl::INVALID_VALUE),
    }
}

fn null(c: &mut crate::Ctx, name: &str) {
    crate::current::report_once(&format!("{name}: NULL pointer, GL_INVALID_VALUE recorded"));
    c.record(gl::INVALID_VALUE);
}

exports! { procs;
    glGetError() -> u32 = gl::NO_ERROR => |c| c.take_error();
    glFinish() => |c| {
        c.gl.finish();
        c.update_pixmap();
        c.show_front();
        c.settle_window();
    };
    glFlush() => |c| {
        c.gl.flush();
        c.update_pixmap();
        c.show_front();
    };
    glEnable(cap: u32) => |c| c.gl.enable(cap);
    glDisable(cap: u32) => |c| c.gl.disable(cap);
    glIsEnabled(cap: u32) -> u8 = 0 => |c| u8::from(c.gl.is_enabled(cap));
    glGetIntegerv(pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_integer_v(pname);
        // SAFETY: GL's contract: `out` has room for every value the query returns.
        unsafe { ffi::write(out, &v) }
    };
    glGetFloatv(pname: u32, out: *mut f32) => |c| {
        let v = c.gl.get_float_v(pname);
        // SAFETY: as glGetIntegerv.
        unsafe { ffi::write(out, &v) }
    };
    glGetDoublev(pname: u32, out: *mut f64) => |c| {
        let v = c.gl.get_double_v(pname);
        // SAFETY: as glGetIntegerv.
        unsafe { ffi::write(out, &v) }
    };
    glGetBooleanv(pname: u32, out: *mut u8) => |c| {
        let v: Vec<u8> = c.gl.get_boolean_v(pname).into_iter().map(u8::from).collect();
        // SAFETY: as glGetIntegerv.
        unsafe { ffi::write(out, &v) }
    };
    glGetString(name: u32) -> *const u8 = std::ptr::null() => |c| crate::strings::get_string(c, name);
    glPushAttrib(mask: u32) => |c| c.gl.push_attrib(mask);
    glPopAttrib() => |c| c.gl.pop_attrib();
    glClearColor(r: f32, g: f32, b: f32, a: f32) => |c| c.gl.clear_color(r, g, b, a);
    glClearDepth(d: f64) => |c| c.gl.clear_depth(d);
    glClearDepthf(d: f32) => |c| c.gl.clear_depth(f64::from(d));
    glClear(mask: u32) => |c| c.gl.clear(mask);
    glViewport(x: i32, y: i32, w: i32, h: i32) => |c| c.gl.viewport(x, y, w, h);
    glDepthRange(n: f64, f: f64) => |c| c.gl.depth_range(n, f);
    glScissor(x: i32, y: i32, w: i32, h: i32) => |c| c.gl.scissor(x, y, w, h);
    glDepthFunc(func: u32) => |c| c.gl.depth_func(func);
    glDepthMask(flag: u8) => |c| c.gl.depth_mask(flag != 0);
    glColorMask(r: u8, g: u8, b: u8, a: u8) => |c| c.gl.color_mask(r != 0, g != 0, b != 0, a != 0);
    glCullFace(mode: u32) => |c| c.gl.cull_face(mode);
    glFrontFace(mode: u32) => |c| c.gl.front_face(mode);
    glShadeModel(mode: u32) => |c| c.gl.shade_model(mode);
    glProvokingVertex(mode: u32) => |c| c.gl.provoking_vertex(mode);
    glProvokingVertexEXT(mode: u32) => |c| c.gl.provoking_vertex(mode);
    glBlendFunc(s: u32, d: u32) => |c| c.gl.blend_func(s, d);
    glBlendFuncSeparate(sr: u32, dr: u32, sa: u32, da: u32) => |c| c.gl.blend_func_separate(sr, dr, sa, da);
    glBlendEquation(mode: u32) => |c| c.gl.blend_equation(mode);
    glBlendEquationSeparate(rgb: u32, alpha: u32) => |c| c.gl.blend_equation_separate(rgb, alpha);
    glBlendColor(r: f32, g: f32, b: f32, a: f32) => |c| c.gl.blend_color(r, g, b, a);
    glPolygonOffset(factor: f32, units: f32) => |c| c.gl.polygon_offset(factor, units);
    glAlphaFunc(func: u32, r: f32) => |c| c.gl.alpha_func(func, r);
    glPointSize(s: f32) => |c| c.gl.point_size(s);
    glLineWidth(w: f32) => |c| c.gl.line_width(w);
    glEdgeFlag(flag: u8) => |c| c.gl.edge_flag(flag != 0);
    glEdgeFlagv(p: *const u8) => |c| {
        // SAFETY: GL's contract: one GLboolean.
        let read = unsafe { ffi::read(p, 1) };
        match read {
            Some(v) => c.gl.edge_flag(v[0] != 0),
            None => null(c, "glEdgeFlagv"),
        }
    };
    glLineStipple(factor: i32, pattern: u16) => |c| c.gl.line_stipple(factor, pattern);
    glPolygonStipple(mask: *const u8) => |c| {
        // SAFETY: GL's contract: a 32×32 bitmap under the unpack state.
        let read = unsafe { ffi::read(mask, stipple_len(c, false)) };
        match read {
            Some(v) => c.gl.polygon_stipple(&v),
            None => null(c, "glPolygonStipple"),
        }
    };
    glGetPolygonStipple(out: *mut u8) => |c| {
        let mut v = vec![0u8; stipple_len(c, true)];
        if out.is_null() {
            return null(c, "glGetPolygonStipple");
        }
        // SAFETY: GL's contract: `out` holds the bitmap under the pack state; bytes
        // outside the bitmap are kept.
        unsafe { std::ptr::copy_nonoverlapping(out, v.as_mut_ptr(), v.len()) };
        c.gl.get_polygon_stipple(&mut v);
        // SAFETY: as above.
        unsafe { std::ptr::copy_nonoverlapping(v.as_ptr(), out, v.len()) };
    };
    glPointParameterf(pname: u32, v: f32) => |c| c.gl.point_parameter_f(pname, v);
    glPointParameteri(pname: u32, v: i32) => |c| c.gl.point_parameter_i(pname, v);
    glPointParameterfv(pname: u32, p: *const f32) => |c| {
        // SAFETY: GL's contract (count by pname).
        let read = unsafe { params_f(pname, p) };
        match read {
            Some(v) => c.gl.point_parameter_fv(pname, &v),
            None => null(c, "glPointParameterfv"),
        }
    };
    glPointParameteriv(pname: u32, p: *const i32) => |c| {
        // SAFETY: GL's contract (count by pname).
        let read = unsafe { ffi::read(p, param_count(pname)) };
        match read {
            Some(v) => c.gl.point_parameter_iv(pname, &v),
            None => null(c, "glPointParameteriv"),
        }
    };
    glPolygonMode(face: u32, mode: u32) => |c| c.gl.polygon_mode(face, mode);
    glHint(target: u32, mode: u32) => |c| c.gl.hint(target, mode);
    glDrawBuffer(buf: u32) => |c| c.gl.draw_buffer(buf);
    glReadBuffer(buf: u32) => |c| c.gl.read_buffer(buf);
    glStencilFunc(func: u32, r: i32, mask: u32) => |c| c.gl.stencil_func(func, r, mask);
    glStencilFuncSeparate(face: u32, func: u32, r: i32, mask: u32) => |c| c.gl.stencil_func_separate(face, func, r, mask);
    glStencilOp(sfail: u32, dpfail: u32, dppass: u32) => |c| c.gl.stencil_op(sfail, dpfail, dppass);
    glStencilOpSeparate(face: u32, sfail: u32, dpfail: u32, dppass: u32) => |c| c.gl.stencil_op_separate(face, sfail, dpfail, dppass);
    glStencilMask(mask: u32) => |c| c.gl.stencil_mask(mask);
    glStencilMaskSeparate(face: u32, mask: u32) => |c| c.gl.stencil_mask_separate(face, mask);
    glActiveStencilFaceEXT(face: u32) => |c| c.gl.active_stencil_face(face);
    glStencilFuncSeparateATI(front: u32, back: u32, r: i32, mask: u32) => |c| c.gl.stencil_func_separate_ati(front, back, r, mask);
    glClearStencil(s: i32) => |c| c.gl.clear_stencil(s);
    glClearAccum(r: f32, g: f32, b: f32, a: f32) => |c| c.gl.clear_accum(r, g, b, a);
    glAccum(op: u32, value: f32) => |c| accum(c, op, value);
    glGenQueries(n: i32, out: *mut u32) => |c| gen_queries(c, n, out);
    glGenQueriesARB(n: i32, out: *mut u32) => |c| gen_queries(c, n, out);
    glDeleteQueries(n: i32, p: *const u32) => |c| delete_queries(c, n, p);
    glDeleteQueriesARB(n: i32, p: *const u32) => |c| delete_queries(c, n, p);
    glIsQuery(id: u32) -> u8 = 0 => |c| u8::from(c.gl.is_query(id));
    glIsQueryARB(id: u32) -> u8 = 0 => |c| u8::from(c.gl.is_query(id));
    glBeginQuery(target: u32, id: u32) => |c| c.gl.begin_query(target, id);
    glBeginQueryARB(target: u32, id: u32) => |c| c.gl.begin_query(target, id);
    glEndQuery(target: u32) => |c| c.gl.end_query(target);
    glEndQueryARB(target: u32) => |c| c.gl.end_query(target);
    glGetQueryiv(target: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_query_iv(target, pname);
        // SAFETY: GL's contract: room for one value.
        unsafe { ffi::write(out, &[v]) }
    };
    glGetQueryivARB(target: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_query_iv(target, pname);
        // SAFETY: GL's contract: room for one value.
        unsafe { ffi::write(out, &[v]) }
    };
    glGetQueryObjectiv(id: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_query_object_iv(id, pname);
        // SAFETY: GL's contract: room for one value.
        unsafe { ffi::write(out, &[v]) }
    };
    glGetQueryObjectivARB(id: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_query_object_iv(id, pname);
        // SAFETY: GL's contract: room for one value.
        unsafe { ffi::write(out, &[v]) }
    };
    glGetQueryObjectuiv(id: u32, pname: u32, out: *mut u32) => |c| {
        let v = c.gl.get_query_object_uiv(id, pname);
        // SAFETY: GL's contract: room for one value.
        unsafe { ffi::write(out, &[v]) }
    };
    glGetQueryObjectuivARB(id: u32, pname: u32, out: *mut u32) => |c| {
        let v = c.gl.get_query_object_uiv(id, pname);
        // SAFETY: GL's contract: room for one value.
        unsafe { ffi::write(out, &[v]) }
    };
    glLogicOp(op: u32) => |c| c.gl.logic_op(op);
    glClipPlane(plane: u32, eq: *const f64) => |c| {
        // SAFETY: GL's contract: four doubles.
        let read = unsafe { ffi::read(eq, 4) };
        match read {
            Some(v) => c.gl.clip_plane(plane, [v[0], v[1], v[2], v[3]]),
            None => null(c, "glClipPlane"),
        }
    };
    glGetClipPlane(plane: u32, out: *mut f64) => |c| {
        let v = c.gl.get_clip_plane(plane);
        // SAFETY: GL's contract: `out` has room for four doubles.
        unsafe { ffi::write(out, &v) }
    };
}

exports! { procs_light;
    glLightf(l: u32, pname: u32, v: f32) => |c| c.gl.light_f(l, pname, v);
    glLighti(l: u32, pname: u32, v: i32) => |c| c.gl.light_f(l, pname, v as f32);
    glLightfv(l: u32, pname: u32, p: *const f32) => |c| {
        // SAFETY: GL's contract (count by pname).
        let read = unsafe { params_f(pname, p) };
        match read {
            Some(v) => c.gl.light_fv(l, pname, &v),
            None => null(c, "glLightfv"),
        }
    };
    glLightiv(l: u32, pname: u32, p: *const i32) => |c| {
        // SAFETY: GL's contract (count by pname).
        let read = unsafe { params_i(pname, p) };
        match read {
            Some(v) => c.gl.light_fv(l, pname, &v),
            None => null(c, "glLightiv"),
        }
    };
    glLightModelf(pname: u32, v: f32) => |c| if v.fract() == 0.0 {
        c.gl.light_model_i(pname, v as i32)
    } else {
        c.gl.light_model_fv(pname, &[v])
    };
    glLightModeli(pname: u32, v: i32) => |c| c.gl.light_model_i(pname, v);
    glLightModelfv(pname: u32, p: *const f32) => |c| {
        // SAFETY: GL's contract (count by pname).
        let read = unsafe { params_f(pname, p) };
        match read {
            Some(v) => c.gl.light_model_fv(pname, &v),
            None => null(c, "glLightModelfv"),
        }
    };
    glLightModeliv(pname: u32, p: *const i32) => |c| {
        // SAFETY: GL's contract (count by pname).
        let read = unsafe { params_i(pname, p) };
        match read {
            Some(v) => c.gl.light_model_fv(pname, &v),
            None => null(c, "glLightModeliv"),
        }
    };
    glMaterialf(face: u32, pname: u32, v: f32) => |c| c.gl.material_f(face, pname, v);
    glMateriali(face: u32, pname: u32, v: i32) => |c| c.gl.material_f(face, pname, v as f32);
    glMaterialfv(face: u32, pname: u32, p: *const f32) => |c| {
        // SAFETY: GL's contract (count by pname).
        let read = unsafe { params_f(pname, p) };
        match read {
            Some(v) => c.gl.material_fv(face, pname, &v),
            None => null(c, "glMaterialfv"),
        }
    };
    glMaterialiv(face: u32, pname: u32, p: *const i32) => |c| {
        // SAFETY: GL's contract (count by pname).
        let read = unsafe { params_i(pname, p) };
        match read {
            Some(v) => c.gl.material_fv(face, pname, &v),
            None => null(c, "glMaterialiv"),
        }
    };
    glColorMaterial(face: u32, mode: u32) => |c| c.gl.color_material(face, mode);
    glFogf(pname: u32, v: f32) => |c| c.gl.fog_f(pname, v);
    glFogi(pname: u32, v: i32) => |c| c.gl.fog_i(pname, v);
    glFogfv(pname: u32, p: *const f32) => |c| {
        // SAFETY: GL's contract (count by pname).
        let read = unsafe { params_f(pname, p) };
        match read {
            Some(v) => c.gl.fog_fv(pname, &v),
            None => null(c, "glFogfv"),
        }
    };
    glFogiv(pname: u32, p: *const i32) => |c| {
        // SAFETY: GL's contract (count by pname).
        let read = unsafe { params_i(pname, p) };
        match read {
            Some(v) => c.gl.fog_fv(pname, &v),
            None => null(c, "glFogiv"),
        }
    };
    glGetLightfv(l: u32, pname: u32, out: *mut f32) => |c| {
        let v = c.gl.get_light_fv(l, pname);
        // SAFETY: GL's contract: `out` has room for every value of `pname` (4 at most).
        unsafe { crate::ffi::write(out, &v) }
    };
    glGetLightiv(l: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_light_iv(l, pname);
        // SAFETY: as glGetLightfv.
        unsafe { crate::ffi::write(out, &v) }
    };
    glGetMaterialfv(face: u32, pname: u32, out: *mut f32) => |c| {
        let v = c.gl.get_material_fv(face, pname);
        // SAFETY: as glGetLightfv.
        unsafe { crate::ffi::write(out, &v) }
    };
    glGetMaterialiv(face: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_material_iv(face, pname);
        // SAFETY: as glGetLightfv.
        unsafe { crate::ffi::write(out, &v) }
    };
}
