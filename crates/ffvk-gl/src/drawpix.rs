//! glRasterPos, glWindowPos and glDrawPixels.
//!
//! The raster position keeps its colour, texture coordinates and distance (GL 2.1 §2.13;
//! glRasterPos lights and generates them in `cpu_vertex::raster_values`).
//! DrawPixels unpacks the image on the CPU, applies the pixel transfer (`pixelmap.rs`) and
//! draws its fragments through the per-fragment operations (`pixfrag.rs`); an image that
//! no fragment operation would change (no zoom, tests, blending, fog, texturing or masks)
//! is copied into the colour buffer directly, which gives the same pixels faster.

use glam::Vec4;

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels;
use crate::GLenum;

/// glRasterPos4f: object → window coordinates through the current matrices.
pub(crate) fn raster_pos<B: Backend>(ctx: &mut GlContext<B>, p: Vec4) {
    if ctx.record(|| crate::rasterpos::list_op(p)) {
        return;
    }
    raster_pos_at(ctx, p)
}

/// The raster position of `p` (glRasterPos2/3/4 after list recording).
pub(crate) fn raster_pos_at<B: Backend>(ctx: &mut GlContext<B>, p: Vec4) {
    if ctx.in_begin() {
        return;
    }
    let eye = ctx.transform.modelview.top() * p;
    let clip = ctx.transform.projection.top() * eye;
    // User clip planes clip the raster position too (GL 2.1 §2.13).
    let inside = clip.x.abs() <= clip.w
        && clip.y.abs() <= clip.w
        && clip.z.abs() <= clip.w
        && clip.w > 0.0
        && crate::clip::keeps(&ctx.raster.clip, eye);
    ctx.raster_pos.valid = inside;
    if !inside {
        // GL keeps the other raster values of the last valid position (Mesa too).
        return;
    }
    let ndc = clip.truncate() / clip.w;
    let [vx, vy, vw, vh] = ctx.transform.viewport;
    let [n, f] = ctx.transform.depth_range;
    ctx.raster_pos.window = [
        vx as f32 + (ndc.x + 1.0) * vw as f32 / 2.0,
        vy as f32 + (ndc.y + 1.0) * vh as f32 / 2.0,
        n + (ndc.z + 1.0) * (f - n) / 2.0,
    ];
    ctx.raster_pos.w = clip.w;
    let (color, tex) = crate::cpu_vertex::raster_values(ctx, p);
    let rp = &mut ctx.raster_pos;
    rp.color = color;
    rp.tex = tex;
    rp.distance = eye.truncate().length();
    crate::feedback::note_raster_pos(ctx, Some(p));
}

/// glWindowPos's raster values (GL 2.1 §2.13.1): the current colour (clamped) and texture
/// coordinates as they are — no lighting, texgen or texture matrix.
pub(crate) fn latch_current<B: Backend>(ctx: &mut GlContext<B>, distance: f32) {
    let rp = &mut ctx.raster_pos;
    rp.color = ctx.current.color.map(|c| c.clamp(0.0, 1.0));
    rp.tex = ctx.current.tex;
    rp.distance = distance;
}

/// glWindowPos2i.
pub(crate) fn window_pos2i<B: Backend>(ctx: &mut GlContext<B>, x: i32, y: i32) {
    if ctx.record(|| crate::lists::ListOp::WindowPos(x, y)) {
        return;
    }
    window_pos(ctx, x as f32, y as f32)
}

/// glWindowPos2f.
pub(crate) fn window_pos<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32) {
    if ctx.in_begin() {
        return;
    }
    crate::rasterpos::set_window(ctx, x, y, 0.0)
}

/// glDrawPixels.
pub(crate) fn draw_pixels<B: Backend>(ctx: &mut GlContext<B>, w: i32, h: i32, format: GLenum, ty: GLenum, px: &[u8]) {
    // UNPACK_SWAP_BYTES reverses each element's bytes (GL 2.1 §3.6.4), at compile time in a
    // list as the rest of the unpacking: a list holds the swapped image.
    let swapped = crate::packed::swapped(ctx.raster.pixel.swap_bytes[0], px, ty);
    let px = swapped.as_deref().unwrap_or(px);
    let unpack = ctx.textures.unpack;
    if ctx.record(|| {
        crate::lists::ListOp::DrawPixels(Box::new(crate::lists::TexImageOp {
            target: 0,
            level: 0,
            internal_or_x: 0,
            border_or_y: 0,
            size: (w, h),
            format,
            ty,
            pixels: Some(px.to_vec()),
            unpack,
        }))
    }) {
        return;
    }
    draw_pixels_unpacked(ctx, w, h, format, ty, px)
}

/// glDrawPixels of an image whose bytes are already in the host's order (a compiled one).
pub(crate) fn draw_pixels_unpacked<B: Backend>(
    ctx: &mut GlContext<B>,
    w: i32,
    h: i32,
    format: GLenum,
    ty: GLenum,
    px: &[u8],
) {
    if ctx.in_begin() {
        return;
    }
    draw_pixels_image(ctx, w, h, format, ty, px)
}

/// glDrawPixels once recorded: the checks and the fragments.
fn draw_pixels_image<B: Backend>(ctx: &mut GlContext<B>, w: i32, h: i32, format: GLenum, ty: GLenum, px: &[u8]) {
    if w < 0 || h < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    // Mesa finds no destination colour buffer in an incomplete framebuffer: INVALID_OPERATION
    // (not INVALID_FRAMEBUFFER_OPERATION), checked before format and type and before the
    // raster position.
    if ctx.fbo.bound != 0 && ctx.capture.is_none() && ctx.fbo_status() != gl::FRAMEBUFFER_COMPLETE {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    if format == gl::COLOR_INDEX && crate::cindex::index_type(ty) {
        // Indices become RGBA through the pixel maps, then take the RGBA path.
        let need = crate::cindex::image_size(&ctx.textures.unpack, w as usize, h as usize, ty).unwrap_or(usize::MAX);
        if px.len() < need {
            return ctx.set_error_why(
                gl::INVALID_OPERATION,
                format_args!("pixel slice has {} bytes, {need} needed", px.len()),
            );
        }
        let rgba = crate::cindex::rgba_float_bytes(ctx, w as usize, h as usize, ty, px);
        return crate::cindex::as_plain_rgba(ctx, |ctx| draw_pixels_image(ctx, w, h, gl::RGBA, gl::FLOAT, &rgba));
    }
    // Depth, stencil and depth-stencil images (`readdepth.rs` checks, `dspix.rs` draws):
    // Mesa's format/type errors, then the buffers they go into must exist.
    let ds = crate::readdepth::takes(format, ty);
    let check = if ds { crate::readdepth::check(format, ty) } else { crate::texcalls::check_format_type(format, ty) };
    if let Err(e) = check {
        return ctx.set_error_why(e, format_args!("{}", crate::texcalls::format_type_reason(format, ty)));
    }
    if ds && !ctx.has_buffers_for(format) {
        return ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("the draw framebuffer has no buffer for {}", crate::debug::enum_label(format)),
        );
    }
    let depth = format == gl::DEPTH_COMPONENT;
    // GL_SELECT / GL_FEEDBACK: a hit or DRAW_PIXEL_TOKEN at a valid raster position.
    if !ctx.raster_pos.valid || crate::feedback::pixel_token(ctx, gl::DRAW_PIXEL_TOKEN) || w == 0 || h == 0 {
        return;
    }
    let (wu, hu) = (w as usize, h as usize);
    let need = if ds {
        crate::readdepth::client_size(&ctx.textures.unpack, wu, hu, ty)
    } else {
        pixels::image_size(&ctx.textures.unpack, wu, hu, format, ty)
    }
    .unwrap_or(usize::MAX);
    if px.len() < need {
        return ctx
            .set_error_why(gl::INVALID_OPERATION, format_args!("pixel slice has {} bytes, {need} needed", px.len()));
    }
    if !ctx.framebuffer_complete() {
        return;
    }
    // Mesa rounds the raster position to the image's corner (lroundf), then zooms.
    let [x, y] = [ctx.raster_pos.window[0].round(), ctx.raster_pos.window[1].round()];
    let zoom = ctx.raster.pixel.mode.zoom;
    if depth {
        let d: Vec<f32> = pixels::unpack_components(&ctx.textures.unpack, wu, hu, ty, px)
            .into_iter()
            .map(|v| ctx.raster.pixel.depth(v))
            .collect();
        return crate::pixfrag::emit(ctx, [x, y], zoom, wu, hu, crate::pixfrag::Source::Depth(&d));
    }
    if ds {
        return crate::dspix::draw_pixels(ctx, wu, hu, format, ty, px);
    }
    let mut rgba = pixels::unpack_rgba(&ctx.textures.unpack, wu, hu, format, ty, px);
    if let Some(t) = ctx.raster.pixel.color_transfer() {
        rgba.iter_mut().for_each(|c| *c = t.apply(*c));
    }
    // GL_ARB_imaging's stages (`imaging/pipeline.rs`); a sink draws nothing.
    let (wu, hu) = if crate::imaging::pipeline::active(ctx) {
        let Some((w, h, px)) = crate::imaging::pipeline::run(ctx, (wu, hu, rgba)) else { return };
        rgba = px;
        (w, h)
    } else {
        (wu, hu)
    };
    // Convolution's REDUCE may leave nothing to draw.
    if wu == 0 || hu == 0 {
        return;
    }
    rgba.iter_mut().for_each(|c| *c = c.map(|v| v.clamp(0.0, 1.0)));
    draw_colors(ctx, [x, y], zoom, wu, hu, &rgba);
}

/// Colour fragments of a `w`×`h` image at `origin` (glDrawPixels, glCopyPixels).
pub(crate) fn draw_colors<B: Backend>(
    ctx: &mut GlContext<B>,
    origin: [f32; 2],
    zoom: [f32; 2],
    w: usize,
    h: usize,
    rgba: &[[f32; 4]],
) {
    if !plain(ctx, zoom) {
        return crate::pixfrag::emit(ctx, origin, zoom, w, h, crate::pixfrag::Source::Color(rgba));
    }
    if !ctx.draws_color() {
        return;
    }
    // The first pixel whose centre lies inside the image rectangle (the rule of the
    // fragment path; an image at x = 3.99998 starts at pixel 4).
    let (x, y) = ((origin[0] - 0.5).ceil() as i32, (origin[1] - 0.5).ceil() as i32);
    let data = rgba.iter().flat_map(|c| c.map(pixels::to_unorm8)).collect();
    ctx.sync_target();
    ctx.list.cmds.push(Cmd::DrawPixels { x, y, w: w as u32, h: h as u32, data });
}

/// Whether no fragment operation would change a colour image drawn at zoom 1: then a copy
/// gives GL's pixels. Read from the draw state the fragment path would use.
fn plain<B: Backend>(ctx: &GlContext<B>, zoom: [f32; 2]) -> bool {
    // A capture's targets take no direct copy: the fragment path says so (`pixfrag::emit`).
    // A 16-bit colour buffer takes the fragments' colours at 16 bits (the copy has 8).
    if zoom != [1.0, 1.0] || ctx.capture.is_some() || ctx.wide_draw_base().is_some() {
        return false;
    }
    let s = ctx.build_draw_state();
    let r = &s.raster;
    !r.depth_test
        && r.stencil.is_none()
        && s.alpha_func.is_none()
        && r.blend.is_none()
        && s.fog.is_none()
        && r.logic_op.is_none()
        && s.scissor.is_none()
        && r.color_mask == [true; 4]
        && s.units.iter().all(Option::is_none)
}
