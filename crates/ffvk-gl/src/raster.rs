//! The raster and per-fragment calls: clear values and glClear, viewport, depth range,
//! scissor, depth/colour masks and functions, culling, shading, blending, the alpha test,
//! point size, line width, polygon mode and hints (state in [`crate::state::Raster`]).

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::{BlendFactor, CompareFunc, Face, FrontFace, PolygonMode, ShadeModel};
use crate::{GLbitfield, GLenum};

use glam::Mat4;

use crate::cmd::{Cmd, Prim, Vertex};
use crate::state::UNITS;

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
    // GL_SELECT / GL_FEEDBACK clear nothing (Mesa clears in GL_RENDER only).
    if !ctx.framebuffer_complete() || ctx.select.diverts() {
        return;
    }
    if mask & gl::ACCUM_BUFFER_BIT != 0 {
        crate::accum::clear(ctx);
    }
    let draws_color = ctx.draws_color();
    let bits = ctx.stencil_bits();
    let wide = ctx.wide_draw_base();
    let r = &ctx.raster;
    let mut color = (mask & gl::COLOR_BUFFER_BIT != 0 && draws_color && r.fixed.color_mask.iter().any(|&m| m))
        .then_some(r.clear_color);
    // A 16-bit colour attachment keeps its base format's expanded channels (`fbowide.rs`).
    if let Some(base) = wide {
        color = color.map(|c| crate::fbowide::expanded(base, c));
    }
    // An RGB attachment stores alpha 1 (`noalpha.rs`).
    if ctx.draw_lacks_alpha() {
        color = color.map(|[r, g, b, _]| [r, g, b, 1.0]);
    }
    let depth = (mask & gl::DEPTH_BUFFER_BIT != 0 && r.fixed.depth_mask).then_some(r.clear_depth);
    let mut stencil =
        if mask & gl::STENCIL_BUFFER_BIT != 0 { crate::stencil::clear_value(&r.stencil, bits) } else { None };
    if let Some(c) = color.filter(|_| !r.fixed.color_mask.iter().all(|&m| m)) {
        ctx.masked_color_clear(c);
        color = None;
    }
    if let Some((v, m)) = stencil.filter(|&(_, m)| m != (1 << bits) - 1) {
        crate::stencil::masked_clear(ctx, v, m);
        stencil = None;
    }
    let stencil = stencil.map(|(v, _)| v);
    if color.is_none() && depth.is_none() && stencil.is_none() {
        return;
    }
    ctx.sync_target();
    let r = &ctx.raster;
    let cmd = crate::cmd::Cmd::Clear {
        color,
        depth,
        stencil,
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
    // GL 2.1 §5.4: glHint is compiled into display lists.
    if ctx.record(|| crate::lists::ListOp::Hint(target, mode)) {
        return;
    }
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
    match target {
        gl::FOG_HINT => ctx.raster.fog.hint = mode,
        _ => ctx.raster.hints.set(target, mode),
    }
}

/// The glHint targets other than FOG_HINT (GL 2.1 table 6.36), each DONT_CARE at first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Hints {
    /// (target, mode) pairs.
    pub values: [(GLenum, GLenum); 5],
}

impl Default for Hints {
    fn default() -> Self {
        let t = [
            gl::PERSPECTIVE_CORRECTION_HINT,
            gl::POINT_SMOOTH_HINT,
            gl::LINE_SMOOTH_HINT,
            gl::POLYGON_SMOOTH_HINT,
            gl::GENERATE_MIPMAP_HINT,
        ];
        Self { values: t.map(|t| (t, gl::DONT_CARE)) }
    }
}

impl Hints {
    fn set(&mut self, target: GLenum, mode: GLenum) {
        if let Some(v) = self.values.iter_mut().find(|(t, _)| *t == target) {
            v.1 = mode;
        }
    }

    /// The mode of `target`, None when it is not one of these hints.
    pub(crate) fn get(&self, target: GLenum) -> Option<GLenum> {
        self.values.iter().find(|(t, _)| *t == target).map(|&(_, m)| m)
    }
}

pub(crate) fn clamp01(v: f32) -> f32 {
    // NaN becomes 0, as in Mesa (no NaN reaches a Vulkan struct or a shader from here).
    if v.is_nan() {
        0.0
    } else {
        v.clamp(0.0, 1.0)
    }
}

/// [`clamp01`] of a double, as glDepthRange and glClearDepth take them.
pub(crate) fn clamp01_f64(v: f64) -> f32 {
    clamp01(v as f32)
}

/// GL_MAX_VIEWPORT_DIMS (both dimensions).
pub(crate) const MAX_VIEWPORT: i32 = crate::texture::MAX_TEXTURE_SIZE;

/// The viewport bounds range glViewport clamps the corner to (Mesa's, on llvmpipe; larger
/// than GL's minimum of [-2·max, 2·max - 1]).
pub(crate) const VIEWPORT_BOUNDS: [i32; 2] = [-32768, 32767];

impl<B: Backend> GlContext<B> {
    /// The colour part of glClear under a partial colour mask. Vulkan clears write every
    /// channel, so it is drawn instead: a quad over the whole target in the clear colour,
    /// honouring the mask and scissor, with every other fragment operation off.
    pub(crate) fn masked_color_clear(&mut self, c: [f32; 4]) {
        self.clear_quad(c, |_| {});
    }

    /// A quad over the whole target drawn for a clear, with the fragment operations GL's
    /// clear ignores turned off (stencil, logic op, clip planes too); `adjust` sets what
    /// the clear writes.
    pub(crate) fn clear_quad(&mut self, c: [f32; 4], adjust: impl FnOnce(&mut crate::cmd::DrawState)) {
        let mut s = self.build_draw_state();
        (s.raster.stencil, s.raster.logic_op, s.clip_planes) = (None, None, 0);
        let (w, h) = self.target_size();
        s.uniforms.mvp = Mat4::IDENTITY.to_cols_array();
        s.units = [None; UNITS];
        s.lighting.enabled = false;
        s.alpha_func = None;
        s.fog = None;
        s.flat = false;
        let r = &mut s.raster;
        (r.depth_test, r.depth_mask, r.blend, r.cull, r.polygon_mode) =
            (false, false, None, None, [PolygonMode::Fill; 2]);
        s.viewport = [0, 0, w as i32, h as i32];
        s.depth_range = [0.0, 1.0];
        adjust(&mut s);
        let v = |x: f32, y: f32| Vertex { position: [x, y, 0.0, 1.0], color: c, ..Vertex::default() };
        let verts = [v(-1.0, -1.0), v(1.0, -1.0), v(1.0, 1.0), v(-1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0)];
        self.sync_target();
        let first = self.list.vertices.len() as u32;
        self.list.vertices.extend_from_slice(&verts);
        let state = std::sync::Arc::new(s);
        // GL's clear generates no fragments: an active occlusion query does not count it.
        let query = crate::queries::pause(self);
        self.list.cmds.push(Cmd::Draw { prim: Prim::Triangles, first, count: verts.len() as u32, state });
        crate::queries::resume(self, query);
    }
}
