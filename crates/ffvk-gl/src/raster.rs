//! The raster and per-fragment calls: clear values and glClear, viewport, depth range,
//! scissor, depth/colour masks and functions, culling, shading, blending, the alpha test,
//! point size, line width, polygon mode and hints (state in [`crate::state::Raster`]).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{BlendFactor, CompareFunc, Face, FrontFace, PolygonMode, ShadeModel};
use crate::facade::{clamp01, clamp01_f64, MAX_VIEWPORT, VIEWPORT_BOUNDS};
use crate::{GLbitfield, GLenum};

/// glClearColor.
pub(crate) fn clear_color<B: Backend>(ctx: &mut GlContext<B>, r: f32, g: f32, b: f32, a: f32) {
    if ctx.record(|| crate::lists::ListOp::ClearColor([r, g, b, a])) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    ctx.raster.clear_color = [r, g, b, a].map(clamp01);
}

/// glClearDepth.
pub(crate) fn clear_depth<B: Backend>(ctx: &mut GlContext<B>, d: f64) {
    if ctx.record(|| crate::lists::ListOp::ClearDepth(d)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    ctx.raster.clear_depth = clamp01_f64(d);
}

/// glClear.
pub(crate) fn clear<B: Backend>(ctx: &mut GlContext<B>, mask: GLbitfield) {
    if ctx.record(|| crate::lists::ListOp::Clear(mask)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let known = gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::ACCUM_BUFFER_BIT;
    if mask & !known != 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    // Checked before any part of the clear is recorded (the masked colour part too).
    if !ctx.framebuffer_complete() {
        return;
    }
    let r = &ctx.raster;
    let mut color =
        (mask & gl::COLOR_BUFFER_BIT != 0 && r.fixed.color_mask.iter().any(|&m| m)).then_some(r.clear_color);
    let depth = (mask & gl::DEPTH_BUFFER_BIT != 0 && r.fixed.depth_mask).then_some(r.clear_depth);
    if let Some(c) = color.filter(|_| !r.fixed.color_mask.iter().all(|&m| m)) {
        ctx.masked_color_clear(c);
        color = None;
    }
    if color.is_none() && depth.is_none() {
        return;
    }
    ctx.sync_target();
    let r = &ctx.raster;
    let cmd = crate::cmd::Cmd::Clear {
        color,
        depth,
        scissor: r.scissor_test.then_some(r.scissor),
        color_mask: r.fixed.color_mask,
    };
    ctx.list.cmds.push(cmd);
}

/// glViewport.
pub(crate) fn viewport<B: Backend>(ctx: &mut GlContext<B>, x: i32, y: i32, w: i32, h: i32) {
    if ctx.record(|| crate::lists::ListOp::Viewport([x, y, w, h])) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if w < 0 || h < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let [lo, hi] = VIEWPORT_BOUNDS;
    ctx.transform.viewport = [x.clamp(lo, hi), y.clamp(lo, hi), w.min(MAX_VIEWPORT), h.min(MAX_VIEWPORT)];
    ctx.dirty();
}

/// glDepthRange.
pub(crate) fn depth_range<B: Backend>(ctx: &mut GlContext<B>, near: f64, far: f64) {
    if ctx.record(|| crate::lists::ListOp::DepthRange(near, far)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    ctx.transform.depth_range = [clamp01_f64(near), clamp01_f64(far)];
    ctx.dirty();
}

/// glScissor.
pub(crate) fn scissor<B: Backend>(ctx: &mut GlContext<B>, x: i32, y: i32, w: i32, h: i32) {
    if ctx.record(|| crate::lists::ListOp::Scissor([x, y, w, h])) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if w < 0 || h < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    ctx.raster.scissor = [x, y, w, h];
    ctx.dirty();
}

/// glDepthFunc.
pub(crate) fn depth_func<B: Backend>(ctx: &mut GlContext<B>, func: GLenum) {
    if ctx.record(|| crate::lists::ListOp::DepthFunc(func)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Ok(func) = CompareFunc::try_from(func) else { return ctx.set_error(gl::INVALID_ENUM) };
    if ctx.raster.fixed.depth_func != func {
        ctx.raster.fixed.depth_func = func;
        ctx.dirty();
    }
}

/// glDepthMask.
pub(crate) fn depth_mask<B: Backend>(ctx: &mut GlContext<B>, flag: bool) {
    if ctx.record(|| crate::lists::ListOp::DepthMask(flag)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if ctx.raster.fixed.depth_mask != flag {
        ctx.raster.fixed.depth_mask = flag;
        ctx.dirty();
    }
}

/// glColorMask.
pub(crate) fn color_mask<B: Backend>(ctx: &mut GlContext<B>, r: bool, g: bool, b: bool, a: bool) {
    if ctx.record(|| crate::lists::ListOp::ColorMask([r, g, b, a])) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    ctx.raster.fixed.color_mask = [r, g, b, a];
    ctx.dirty();
}

/// glCullFace.
pub(crate) fn cull_face<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum) {
    if ctx.record(|| crate::lists::ListOp::CullFace(mode)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Ok(mode) = Face::try_from(mode) else { return ctx.set_error(gl::INVALID_ENUM) };
    ctx.raster.cull_face = mode;
    ctx.dirty();
}

/// glFrontFace.
pub(crate) fn front_face<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum) {
    if ctx.record(|| crate::lists::ListOp::FrontFace(mode)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Ok(mode) = FrontFace::try_from(mode) else { return ctx.set_error(gl::INVALID_ENUM) };
    ctx.raster.fixed.front_face = mode;
    ctx.dirty();
}

/// glShadeModel.
pub(crate) fn shade_model<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum) {
    if ctx.record(|| crate::lists::ListOp::ShadeModel(mode)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Ok(mode) = ShadeModel::try_from(mode) else { return ctx.set_error(gl::INVALID_ENUM) };
    if ctx.raster.shade_model != mode {
        ctx.raster.shade_model = mode;
        ctx.dirty();
    }
}

/// glBlendFunc.
pub(crate) fn blend_func<B: Backend>(ctx: &mut GlContext<B>, sfactor: GLenum, dfactor: GLenum) {
    if ctx.record(|| crate::lists::ListOp::BlendFunc(sfactor, dfactor)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let (Ok(s), Ok(d)) = (BlendFactor::try_from(sfactor), BlendFactor::try_from(dfactor)) else {
        return ctx.set_error(gl::INVALID_ENUM);
    };
    ctx.raster.blend_func = (s, d);
    ctx.raster.blend_ext.alpha = (s, d);
    ctx.dirty();
}

/// glAlphaFunc.
pub(crate) fn alpha_func<B: Backend>(ctx: &mut GlContext<B>, func: GLenum, reference: f32) {
    if ctx.record(|| crate::lists::ListOp::AlphaFunc(func, reference)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Ok(func) = CompareFunc::try_from(func) else { return ctx.set_error(gl::INVALID_ENUM) };
    ctx.raster.alpha_func = func;
    ctx.raster.alpha_ref = clamp01(reference);
    ctx.dirty();
}

/// glPointSize.
pub(crate) fn point_size<B: Backend>(ctx: &mut GlContext<B>, size: f32) {
    if ctx.record(|| crate::lists::ListOp::PointSize(size)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if size <= 0.0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    ctx.raster.point_size = size;
    ctx.dirty();
}

/// glPolygonMode.
pub(crate) fn polygon_mode<B: Backend>(ctx: &mut GlContext<B>, face: GLenum, mode: GLenum) {
    if ctx.record(|| crate::lists::ListOp::PolygonMode(face, mode)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let (Ok(face), Ok(mode)) = (Face::try_from(face), PolygonMode::try_from(mode)) else {
        return ctx.set_error(gl::INVALID_ENUM);
    };
    let pm = &mut ctx.raster.fixed.polygon_mode;
    if face != Face::Back {
        pm[0] = mode;
    }
    if face != Face::Front {
        pm[1] = mode;
    }
    ctx.dirty();
}

/// glHint.
pub(crate) fn hint<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, mode: GLenum) {
    if ctx.in_begin() {
        return;
    }
    let targets = [
        gl::PERSPECTIVE_CORRECTION_HINT,
        gl::POINT_SMOOTH_HINT,
        gl::LINE_SMOOTH_HINT,
        gl::POLYGON_SMOOTH_HINT,
        gl::FOG_HINT,
        gl::GENERATE_MIPMAP_HINT,
    ];
    if !targets.contains(&target) || !matches!(mode, gl::FASTEST | gl::NICEST | gl::DONT_CARE) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if target == gl::FOG_HINT {
        ctx.raster.fog.hint = mode;
    }
}
