//! glPushAttrib / glPopAttrib for the CURRENT, ENABLE, LIGHTING, TEXTURE, TRANSFORM,
//! VIEWPORT, COLOR_BUFFER, DEPTH_BUFFER, POLYGON, SCISSOR and PIXEL_MODE groups.
//!
//! Each push stores a snapshot of the state structs the mask touches; pop restores those
//! groups field-wise, leaving the others alone. Capability flags are saved and restored
//! through `caps.rs`, which knows each one's groups.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::state::{Current, Lighting, Raster};
use crate::GLbitfield;

/// GL_MAX_ATTRIB_STACK_DEPTH (Mesa: 16).
pub const MAX_DEPTH: usize = 16;

/// One pushed entry.
#[derive(Clone, Debug)]
pub(crate) struct Saved {
    mask: GLbitfield,
    current: Current,
    raster: Raster,
    lighting: Lighting,
    transform_mode: crate::enums::MatrixMode,
    viewport: ([i32; 4], [f32; 2]),
    units: Vec<crate::state::TexUnit>,
    /// The image units beyond the fixed-function ones (their bindings are TEXTURE_BIT state).
    extra_units: crate::imageunits::ExtraUnits,
    /// The parameters of every unit's bound objects (TEXTURE_BIT; GL 2.1 table 6.16).
    objects: Vec<(usize, crate::texture::TexTarget, crate::texture::TexParams)>,
    active: usize,
    caps: crate::caps::SavedCaps,
    /// GL_LIST_BASE (LIST_BIT).
    list_base: u32,
    /// The raster position, colour, texture coordinates and distance (CURRENT_BIT).
    raster_pos: crate::state::RasterPos,
}

/// glPushAttrib: recorded into a list being compiled, else executed.
pub(crate) fn push_attrib<B: Backend>(ctx: &mut GlContext<B>, mask: GLbitfield) {
    if ctx.record(|| crate::lists::ListOp::PushAttrib(mask)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    push(ctx, mask);
}

/// glPopAttrib: recorded into a list being compiled, else executed.
pub(crate) fn pop_attrib<B: Backend>(ctx: &mut GlContext<B>) {
    if ctx.record(|| crate::lists::ListOp::PopAttrib) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    pop(ctx);
    // The restored draw/read buffers are the bound framebuffer objects' (`fbo.rs`).
    ctx.store_fbo_buffers();
}

/// The parameters of each unit's bound object of every target, for TEXTURE_BIT.
fn bound_params<B: Backend>(ctx: &GlContext<B>) -> Vec<(usize, crate::texture::TexTarget, crate::texture::TexParams)> {
    use crate::texture::TexTarget as T;
    let targets = [T::Tex1D, T::Tex2D, T::Tex3D, T::CubeMap, T::Rect];
    (0..ctx.textures.units.len())
        .flat_map(|u| targets.map(|t| (u, t)))
        .filter_map(|(u, t)| ctx.bound_object(u, t).map(|o| (u, t, o.params)))
        .collect()
}

/// Pushes the groups of `mask`.
fn push<B: Backend>(ctx: &mut GlContext<B>, mask: GLbitfield) {
    if ctx.attrib_stack.len() >= MAX_DEPTH {
        return ctx.set_error(gl::STACK_OVERFLOW);
    }
    let caps = crate::caps::save(ctx, mask);
    ctx.attrib_stack.push(Saved {
        mask,
        caps,
        current: ctx.current,
        raster: ctx.raster.clone(),
        lighting: {
            // The saved material holds what COLOR_MATERIAL tracked until now, as in GL.
            let mut l = ctx.lighting.clone();
            crate::lighting::latch_color_material(&mut l, ctx.current.color);
            l
        },
        transform_mode: ctx.transform.mode,
        viewport: (ctx.transform.viewport, ctx.transform.depth_range),
        units: ctx.textures.units.to_vec(),
        extra_units: ctx.textures.extra.clone(),
        objects: bound_params(ctx),
        active: ctx.textures.active,
        list_base: ctx.lists.base,
        raster_pos: ctx.raster_pos,
    });
}

/// Pops the top entry, restoring its groups.
fn pop<B: Backend>(ctx: &mut GlContext<B>) {
    let Some(s) = ctx.attrib_stack.pop() else { return ctx.set_error(gl::STACK_UNDERFLOW) };
    let m = s.mask;
    let has = |bit: GLbitfield| m & bit != 0;
    if has(gl::CURRENT_BIT) {
        ctx.current = s.current;
        ctx.raster_pos = s.raster_pos;
    }
    // Every capability flag the mask covers (ENABLE_BIT and each cap's own group).
    crate::caps::restore(ctx, &s.caps);
    let r = &mut ctx.raster;
    if has(gl::COLOR_BUFFER_BIT) {
        r.blend_enabled = s.raster.blend_enabled;
        r.blend_func = s.raster.blend_func;
        r.blend_ext.pop_color(&s.raster.blend_ext);
        r.buffers.pop_color(&s.raster.buffers);
        r.alpha_test = s.raster.alpha_test;
        r.alpha_func = s.raster.alpha_func;
        r.alpha_ref = s.raster.alpha_ref;
        r.clear_color = s.raster.clear_color;
        r.fixed.color_mask = s.raster.fixed.color_mask;
    }
    if has(gl::DEPTH_BUFFER_BIT) {
        r.fixed.depth_test = s.raster.fixed.depth_test;
        r.fixed.depth_func = s.raster.fixed.depth_func;
        r.fixed.depth_mask = s.raster.fixed.depth_mask;
        r.clear_depth = s.raster.clear_depth;
    }
    if has(gl::POLYGON_STIPPLE_BIT) {
        r.stipple.pattern = s.raster.stipple.pattern;
    }
    if has(gl::POLYGON_BIT) {
        r.cull_enabled = s.raster.cull_enabled;
        r.cull_face = s.raster.cull_face;
        r.fixed.front_face = s.raster.fixed.front_face;
        r.fixed.polygon_mode = s.raster.fixed.polygon_mode;
        r.stipple.enabled = s.raster.stipple.enabled;
        r.blend_ext.pop_polygon(&s.raster.blend_ext);
    }
    if has(gl::STENCIL_BUFFER_BIT) {
        r.stencil.pop(&s.raster.stencil);
    }
    if has(gl::SCISSOR_BIT) {
        r.scissor_test = s.raster.scissor_test;
        r.scissor = s.raster.scissor;
    }
    if has(gl::LIGHTING_BIT) {
        r.shade_model = s.raster.shade_model;
        // NORMALIZE and RESCALE_NORMAL live in the lighting struct but belong to the
        // enable and transform groups.
        let keep = (ctx.lighting.normalize, ctx.lighting.rescale_normal);
        ctx.lighting = s.lighting.clone();
        (ctx.lighting.normalize, ctx.lighting.rescale_normal) = keep;
    }
    if has(gl::POINT_BIT) {
        ctx.raster.point_size = s.raster.point_size;
        ctx.raster.points.pop_point(&s.raster.points);
    }
    if has(gl::LINE_BIT) {
        ctx.raster.line_width = s.raster.line_width;
        ctx.raster.lines.pop_line(&s.raster.lines);
    }
    if has(gl::TRANSFORM_BIT) {
        ctx.transform.mode = s.transform_mode;
        ctx.raster.clip = s.raster.clip;
        ctx.lighting.normalize = s.lighting.normalize;
        ctx.lighting.rescale_normal = s.lighting.rescale_normal;
    }
    if has(gl::FOG_BIT) {
        // Every fog value but the hint (GL 2.1 table 6.8; the hint is in GL_HINT_BIT).
        let hint = ctx.raster.fog.hint;
        ctx.raster.fog = crate::fog::Fog { hint, ..s.raster.fog };
    }
    if has(gl::HINT_BIT) {
        ctx.raster.fog.hint = s.raster.fog.hint;
        ctx.raster.hints = s.raster.hints;
    }
    if has(gl::PIXEL_MODE_BIT) {
        ctx.raster.buffers.pop_pixel(&s.raster.buffers);
        ctx.raster.pixel.pop(&s.raster.pixel);
    }
    if has(gl::VIEWPORT_BIT) {
        (ctx.transform.viewport, ctx.transform.depth_range) = s.viewport;
    }
    if has(gl::TEXTURE_BIT) {
        for (u, su) in ctx.textures.units.iter_mut().zip(s.units) {
            // Sampler bindings are in no attribute group (Mesa; `samplers.rs`).
            *u = crate::state::TexUnit { sampler: u.sampler, ..su };
        }
        ctx.textures.extra.restore_bindings(&s.extra_units);
        // The objects bound again get their parameters of the push (deleted ones are gone).
        for &(unit, t, params) in &s.objects {
            ctx.textures.active = unit;
            if let Some(o) = crate::texcalls::active_object(ctx, t) {
                o.params = params;
            }
        }
        ctx.textures.active = s.active;
    }
    if has(gl::ACCUM_BUFFER_BIT) {
        ctx.raster.accum = s.raster.accum;
    }
    if has(gl::LIST_BIT) {
        ctx.lists.base = s.list_base;
    }
    if has(gl::EVAL_BIT) {
        crate::eval::pop(&mut ctx.raster.eval, &s.raster.eval);
    }
    crate::statemore::pop(ctx, m, &s.raster);
    ctx.dirty();
}
