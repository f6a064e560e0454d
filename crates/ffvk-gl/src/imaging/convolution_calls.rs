//! The convolution calls of GL_ARB_imaging (GL 2.1 §3.6.3, §6.1.9): glConvolutionFilter1D/2D,
//! glSeparableFilter2D, glCopyConvolutionFilter1D/2D, glConvolutionParameter*,
//! glGetConvolutionFilter, glGetSeparableFilter, glGetConvolutionParameter*; their display-list
//! ops (all but the queries are compiled, GL 2.1 §5.4: client pixel data with the unpack
//! state of compile time); and the hooks of the pixel paths that run
//! [`Convolution::convolve`] (glDrawPixels, glCopyPixels, glReadPixels, glTexImage1D/2D,
//! glTexSubImage1D/2D).
//!
//! A filter image is unpacked as glDrawPixels unpacks, up to the expansion to RGBA (no pixel
//! transfer), then scaled and biased by the filter's CONVOLUTION_FILTER_SCALE/BIAS and kept
//! as floats in its internal format. glCopyConvolutionFilter reads the read buffer the same
//! way (8-bit colour). glGetConvolutionFilter returns it as table 6.1 says (L and I as R).

use super::convolution::{slot, Dims, Filter, FilterBase, MAX_CONVOLUTION_HEIGHT, MAX_CONVOLUTION_WIDTH};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::{self, PixelStore};
use crate::GLenum;

/// Which filter-defining call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// glConvolutionFilter1D / glCopyConvolutionFilter1D.
    One,
    /// glConvolutionFilter2D / glCopyConvolutionFilter2D.
    Two,
    /// glSeparableFilter2D.
    Separable,
}

impl Kind {
    fn target(self) -> GLenum {
        match self {
            Self::One => gl::CONVOLUTION_1D,
            Self::Two => gl::CONVOLUTION_2D,
            Self::Separable => gl::SEPARABLE_2D,
        }
    }
}

/// A compiled filter definition (client bytes and unpack state of compile time).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FilterOp {
    kind: Kind,
    target: GLenum,
    internal: GLenum,
    size: (i32, i32),
    format: GLenum,
    ty: GLenum,
    row: Vec<u8>,
    column: Vec<u8>,
    unpack: PixelStore,
}

/// The compiled convolution calls.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum ConvOp {
    /// glConvolutionFilter1D/2D, glSeparableFilter2D.
    Filter(Box<FilterOp>),
    /// glCopyConvolutionFilter1D/2D: kind, target, internal format, (x, y, w, h).
    Copy(Kind, GLenum, GLenum, [i32; 4]),
    /// glConvolutionParameter*: target, pname, values, scalar form.
    Param(GLenum, GLenum, Vec<f32>, bool),
}

/// Replays a compiled op.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &ConvOp) {
    match op {
        ConvOp::Filter(f) => {
            let saved = std::mem::replace(&mut ctx.textures.unpack, f.unpack);
            let column = (f.kind == Kind::Separable).then_some(&f.column[..]);
            filter(ctx, f.kind, f.target, f.internal, f.size, (f.format, f.ty), &f.row, column);
            ctx.textures.unpack = saved;
        }
        ConvOp::Copy(kind, target, internal, rect) => copy_filter(ctx, *kind, *target, *internal, *rect),
        ConvOp::Param(target, pname, v, scalar) => parameter(ctx, *target, *pname, v, *scalar),
    }
}

fn record<B: Backend>(ctx: &mut GlContext<B>, op: impl FnOnce() -> ConvOp) -> bool {
    ctx.record(|| crate::lists::ListOp::Conv(op())) || ctx.in_begin()
}

/// Formats a filter image may have (GL 2.1 §3.6.3: colour formats, no index/depth/stencil).
fn filter_format(format: GLenum) -> bool {
    matches!(
        format,
        gl::RED
            | gl::GREEN
            | gl::BLUE
            | gl::ALPHA
            | gl::RGB
            | gl::BGR
            | gl::RGBA
            | gl::BGRA
            | gl::LUMINANCE
            | gl::LUMINANCE_ALPHA
    )
}

/// The checks shared by the defining calls, in the order GL lists them: target, internal
/// format, width, height. Returns the slot and base format.
fn check_define<B: Backend>(
    ctx: &mut GlContext<B>,
    kind: Kind,
    target: GLenum,
    internal: GLenum,
    (w, h): (i32, i32),
) -> Option<(usize, FilterBase)> {
    if target != kind.target() {
        ctx.set_error_why(gl::INVALID_ENUM, format_args!("target 0x{target:04X} is not 0x{:04X}", kind.target()));
        return None;
    }
    let Some(base) = FilterBase::from_internal(internal) else {
        ctx.set_error_why(gl::INVALID_ENUM, format_args!("0x{internal:04X} is not a filter internal format"));
        return None;
    };
    if !(0..=MAX_CONVOLUTION_WIDTH as i32).contains(&w) {
        ctx.set_error_why(gl::INVALID_VALUE, format_args!("width {w} is outside 0..={MAX_CONVOLUTION_WIDTH}"));
        return None;
    }
    if kind != Kind::One && !(0..=MAX_CONVOLUTION_HEIGHT as i32).contains(&h) {
        ctx.set_error_why(gl::INVALID_VALUE, format_args!("height {h} is outside 0..={MAX_CONVOLUTION_HEIGHT}"));
        return None;
    }
    slot(target).map(|s| (s, base))
}

/// Stores a filter from RGBA pixels (`row`: w×h, or the row filter; `column`: separable).
fn store<B: Backend>(
    ctx: &mut GlContext<B>,
    s: usize,
    internal: GLenum,
    base: FilterBase,
    (w, h): (usize, usize),
    row: &[[f32; 4]],
    column: &[[f32; 4]],
) {
    let p = ctx.raster.pixel.conv.params[s];
    let k = |c: &[f32; 4]| base.coefficients([0, 1, 2, 3].map(|i| c[i] * p.scale[i] + p.bias[i]));
    ctx.raster.pixel.conv.filters[s] = Filter {
        internal,
        base,
        width: w,
        height: h,
        k: row.iter().map(k).collect(),
        column: column.iter().map(k).collect(),
    };
}

/// glConvolutionFilter1D (`kind` One, h = 1), glConvolutionFilter2D, glSeparableFilter2D
/// (`row` and `column` images of w and h pixels).
#[allow(clippy::too_many_arguments)]
pub(crate) fn filter<B: Backend>(
    ctx: &mut GlContext<B>,
    kind: Kind,
    target: GLenum,
    internal: GLenum,
    (w, h): (i32, i32),
    (format, ty): (GLenum, GLenum),
    row: &[u8],
    column: Option<&[u8]>,
) {
    let unpack = ctx.textures.unpack;
    let h = if kind == Kind::One { 1 } else { h };
    if record(ctx, || {
        ConvOp::Filter(Box::new(FilterOp {
            kind,
            target,
            internal,
            size: (w, h),
            format,
            ty,
            row: row.to_vec(),
            column: column.unwrap_or(&[]).to_vec(),
            unpack,
        }))
    }) {
        return;
    }
    let Some((s, base)) = check_define(ctx, kind, target, internal, (w, h)) else { return };
    if !filter_format(format) {
        return ctx.set_error_why(gl::INVALID_ENUM, format_args!("format 0x{format:04X} is not a filter format"));
    }
    if let Err(e) = crate::texcalls::check_format_type(format, ty) {
        return ctx.set_error_why(e, format_args!("{}", crate::texcalls::format_type_reason(format, ty)));
    }
    let (wu, hu) = (w as usize, h as usize);
    // The separable filter's two images are one row each.
    let images: Vec<(&[u8], usize, usize)> = match column {
        Some(c) => vec![(row, wu, 1), (c, hu, 1)],
        None => vec![(row, wu, hu)],
    };
    for &(data, iw, ih) in &images {
        let need = pixels::image_size(&unpack, iw, ih, format, ty).unwrap_or(usize::MAX);
        if data.len() < need {
            return ctx.set_error_why(
                gl::INVALID_OPERATION,
                format_args!("filter image has {} bytes, {need} needed", data.len()),
            );
        }
    }
    let unpacked: Vec<_> =
        images.iter().map(|&(data, iw, ih)| pixels::unpack_rgba(&unpack, iw, ih, format, ty, data)).collect();
    let column = unpacked.get(1).map_or(&[][..], |c| &c[..]);
    store(ctx, s, internal, base, (wu, hu), &unpacked[0], column);
}

/// glCopyConvolutionFilter1D (`kind` One, h = 1) and glCopyConvolutionFilter2D: the filter
/// from the read buffer's `rect` (pixels outside the framebuffer read as 0).
pub(crate) fn copy_filter<B: Backend>(
    ctx: &mut GlContext<B>,
    kind: Kind,
    target: GLenum,
    internal: GLenum,
    rect: [i32; 4],
) {
    let [x, y, w, h] = rect;
    let h = if kind == Kind::One { 1 } else { h };
    if record(ctx, || ConvOp::Copy(kind, target, internal, [x, y, w, h])) {
        return;
    }
    let Some((s, base)) = check_define(ctx, kind, target, internal, (w, h)) else { return };
    if !ctx.read_framebuffer_complete() {
        return;
    }
    if !ctx.reads_color() {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("no colour read buffer"));
    }
    let (wu, hu) = (w as usize, h as usize);
    let Some(rgba) = crate::texcopy::read_rect_rgba(ctx, [x, y, w, h]) else { return };
    store(ctx, s, internal, base, (wu, hu), &rgba, &[]);
}

/// glConvolutionParameterf/i (`scalar`) and glConvolutionParameterfv/iv (the integer forms
/// convert first: [`super::convolution::params_from_int`]).
pub(crate) fn parameter<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum, v: &[f32], scalar: bool) {
    if record(ctx, || ConvOp::Param(target, pname, v.to_vec(), scalar)) {
        return;
    }
    let Some(s) = slot(target) else { return ctx.set_error(gl::INVALID_ENUM) };
    let p = &mut ctx.raster.pixel.conv.params[s];
    match pname {
        gl::CONVOLUTION_BORDER_MODE => match v.first().map(|&m| m as GLenum) {
            Some(m @ (gl::REDUCE | gl::CONSTANT_BORDER | gl::REPLICATE_BORDER)) => p.border_mode = m,
            _ => ctx.set_error_why(gl::INVALID_ENUM, format_args!("{v:?} is not a convolution border mode")),
        },
        gl::CONVOLUTION_BORDER_COLOR | gl::CONVOLUTION_FILTER_SCALE | gl::CONVOLUTION_FILTER_BIAS if !scalar => {
            let Some(&[r, g, b, a]) = v.get(..4).and_then(|s| <&[f32; 4]>::try_from(s).ok()) else {
                return ctx.set_error_why(gl::INVALID_VALUE, format_args!("{} values, 4 needed", v.len()));
            };
            let to = match pname {
                gl::CONVOLUTION_BORDER_COLOR => &mut p.border_color,
                gl::CONVOLUTION_FILTER_SCALE => &mut p.scale,
                _ => &mut p.bias,
            };
            *to = [r, g, b, a];
        }
        _ => ctx.set_error_why(gl::INVALID_ENUM, format_args!("pname 0x{pname:04X} is not a convolution parameter")),
    }
}

/// glGetConvolutionParameterfv (glGetConvolutionParameteriv converts the result:
/// [`super::convolution::params_to_int`]); empty with INVALID_ENUM for a bad target or pname.
pub(crate) fn get_parameter<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum) -> Vec<f32> {
    if ctx.in_begin() {
        return Vec::new();
    }
    let Some(s) = slot(target) else {
        ctx.set_error(gl::INVALID_ENUM);
        return Vec::new();
    };
    let c = &ctx.raster.pixel.conv;
    let (p, f) = (&c.params[s], &c.filters[s]);
    match pname {
        gl::CONVOLUTION_BORDER_MODE => vec![p.border_mode as f32],
        gl::CONVOLUTION_BORDER_COLOR => p.border_color.to_vec(),
        gl::CONVOLUTION_FILTER_SCALE => p.scale.to_vec(),
        gl::CONVOLUTION_FILTER_BIAS => p.bias.to_vec(),
        gl::CONVOLUTION_FORMAT => vec![f.internal as f32],
        gl::CONVOLUTION_WIDTH => vec![f.width as f32],
        gl::CONVOLUTION_HEIGHT => vec![f.height as f32],
        gl::MAX_CONVOLUTION_WIDTH => vec![MAX_CONVOLUTION_WIDTH as f32],
        gl::MAX_CONVOLUTION_HEIGHT => vec![MAX_CONVOLUTION_HEIGHT as f32],
        _ => {
            ctx.set_error(gl::INVALID_ENUM);
            Vec::new()
        }
    }
}

/// The checks of the two image queries: target (one of `targets`), format, type.
fn check_get<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    targets: &[GLenum],
    format: GLenum,
    ty: GLenum,
) -> bool {
    if ctx.in_begin() {
        return false;
    }
    if !targets.contains(&target) || !filter_format(format) {
        ctx.set_error(gl::INVALID_ENUM);
        return false;
    }
    if let Err(e) = crate::texcalls::check_format_type(format, ty) {
        ctx.set_error_why(e, format_args!("{}", crate::texcalls::format_type_reason(format, ty)));
        return false;
    }
    true
}

/// glGetConvolutionFilter of CONVOLUTION_1D or CONVOLUTION_2D, packed by the pack state.
pub(crate) fn get_filter<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, format: GLenum, ty: GLenum) -> Vec<u8> {
    if !check_get(ctx, target, &[gl::CONVOLUTION_1D, gl::CONVOLUTION_2D], format, ty) {
        return Vec::new();
    }
    let f = &ctx.raster.pixel.conv.filters[slot(target).unwrap_or(0)];
    let px: Vec<[f32; 4]> = f.k.iter().map(|&k| f.base.returned(k)).collect();
    pack(ctx, f.width, f.height.max(1), format, ty, &px)
}

/// glGetSeparableFilter: the row and column filters, each packed as a one-row image.
pub(crate) fn get_separable_filter<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    format: GLenum,
    ty: GLenum,
) -> (Vec<u8>, Vec<u8>) {
    if !check_get(ctx, target, &[gl::SEPARABLE_2D], format, ty) {
        return (Vec::new(), Vec::new());
    }
    let f = &ctx.raster.pixel.conv.filters[2];
    let row: Vec<[f32; 4]> = f.k.iter().map(|&k| f.base.returned(k)).collect();
    let column: Vec<[f32; 4]> = f.column.iter().map(|&k| f.base.returned(k)).collect();
    (pack(ctx, row.len(), 1, format, ty, &row), pack(ctx, column.len(), 1, format, ty, &column))
}

/// Packs float RGBA by the pack state: FLOAT exactly, the other types from 8-bit colour.
fn pack<B: Backend>(
    ctx: &mut GlContext<B>,
    w: usize,
    h: usize,
    format: GLenum,
    ty: GLenum,
    px: &[[f32; 4]],
) -> Vec<u8> {
    let store = ctx.textures.pack;
    let out = if ty == gl::FLOAT {
        pack_float(&store, w, h, format, px)
    } else {
        let rgba: Vec<u8> = px.iter().flat_map(|c| c.map(pixels::to_unorm8)).collect();
        pixels::pack_from_rgba8(&store, w, h, format, ty, &rgba)
    };
    out.unwrap_or_else(|| {
        ctx.set_error(gl::OUT_OF_MEMORY);
        Vec::new()
    })
}

fn pack_float(store: &PixelStore, w: usize, h: usize, format: GLenum, px: &[[f32; 4]]) -> Option<Vec<u8>> {
    let n = pixels::format_components(format)?;
    let row_bytes = pixels::row_stride(store, w, 8 * n * 4)?;
    let mut out = crate::alloc::try_zeroed(pixels::image_size(store, w, h, format, gl::FLOAT)?)?;
    for y in 0..h {
        for x in 0..w {
            let c = px.get(y * w + x)?;
            let vals: Vec<f32> = match format {
                gl::RED => vec![c[0]],
                gl::GREEN => vec![c[1]],
                gl::BLUE => vec![c[2]],
                gl::ALPHA => vec![c[3]],
                gl::LUMINANCE => vec![c[0] + c[1] + c[2]],
                gl::LUMINANCE_ALPHA => vec![c[0] + c[1] + c[2], c[3]],
                gl::RGB => vec![c[0], c[1], c[2]],
                gl::BGR => vec![c[2], c[1], c[0]],
                gl::BGRA => vec![c[2], c[1], c[0], c[3]],
                _ => c.to_vec(),
            };
            let at =
                (store.skip_rows.max(0) as usize + y) * row_bytes + (store.skip_pixels.max(0) as usize + x) * n * 4;
            for (i, v) in vals.iter().enumerate() {
                out.get_mut(at + i * 4..at + i * 4 + 4)?.copy_from_slice(&v.to_ne_bytes());
            }
        }
    }
    Some(out)
}

// ---- hooks of the pixel paths ----------------------------------------------------------

/// glTexImage1D/2D and glTexSubImage1D/2D with a convolution that applies: the client
/// image is unpacked and transferred, convolved, and the call re-entered with the result
/// (its new size) as plain RGBA floats, unrecorded and with convolution off. False = the
/// image is not convolved (the caller goes on); true = done here.
pub(crate) fn tex_image<B: Backend>(
    ctx: &mut GlContext<B>,
    one_d: bool,
    (w, h): (i32, i32),
    (format, ty): (GLenum, GLenum),
    px: &[u8],
    call: impl FnOnce(&mut GlContext<B>, (i32, i32), &[u8]),
) -> bool {
    let dims = if one_d { Dims::One } else { Dims::Two };
    if !ctx.raster.pixel.conv.applies(dims) || w <= 0 || h <= 0 || !filter_format(format) {
        return false;
    }
    let (wu, hu) = (w as usize, h as usize);
    let need = pixels::image_size(&ctx.textures.unpack, wu, hu, format, ty).unwrap_or(usize::MAX);
    if px.len() < need || crate::texcalls::check_format_type(format, ty).is_err() {
        // The caller's own checks record the error.
        return false;
    }
    let mut img = pixels::unpack_rgba(&ctx.textures.unpack, wu, hu, format, ty, px);
    if let Some(t) = ctx.raster.pixel.color_transfer() {
        img.iter_mut().for_each(|c| *c = t.apply(*c));
    }
    upload(ctx, dims, (wu, hu), &img, call)
}

/// Convolves a transferred image and hands it to `call` as plain RGBA floats (see
/// [`tex_image`]).
fn upload<B: Backend>(
    ctx: &mut GlContext<B>,
    dims: Dims,
    (w, h): (usize, usize),
    img: &[[f32; 4]],
    call: impl FnOnce(&mut GlContext<B>, (i32, i32), &[u8]),
) -> bool {
    // GL 2.1 §3.6.5's order: the COLOR_TABLE look-up comes before convolution; the
    // re-entered call runs the stages after it (`pipeline.rs`) with both turned off.
    let looked_up: Vec<[f32; 4]>;
    let img = if ctx.raster.imaging.table_on[0] {
        let t = &ctx.raster.imaging.tables[0];
        looked_up = img.iter().map(|&c| super::tables::lookup(t, c)).collect();
        &looked_up[..]
    } else {
        img
    };
    let Some((nw, nh, img)) = ctx.raster.pixel.conv.convolve(dims, w, h, img) else { return false };
    let bytes: Vec<u8> = img.iter().flat_map(|c| c.map(|v| v.clamp(0.0, 1.0))).flat_map(f32::to_ne_bytes).collect();
    let conv = std::mem::take(&mut ctx.raster.pixel.conv);
    let table = std::mem::replace(&mut ctx.raster.imaging.table_on[0], false);
    crate::cindex::as_plain_rgba(ctx, |ctx| {
        ctx.unrecorded(|ctx| call(ctx, (nw as i32, nh as i32), &bytes));
    });
    ctx.raster.pixel.conv = conv;
    ctx.raster.imaging.table_on[0] = table;
    true
}

/// glCopyTexImage1D/2D and glCopyTexSubImage1D/2D with a convolution that applies: the
/// read buffer's `rect` (8-bit colour, pixels outside the framebuffer 0) through the colour
/// transfer and convolution, then `call` as [`tex_image`] does. False = not convolved.
pub(crate) fn copy_tex_image<B: Backend>(
    ctx: &mut GlContext<B>,
    one_d: bool,
    rect: [i32; 4],
    call: impl FnOnce(&mut GlContext<B>, (i32, i32), &[u8]),
) -> bool {
    let dims = if one_d { Dims::One } else { Dims::Two };
    let [x, y, w, h] = rect;
    if !ctx.raster.pixel.conv.applies(dims) || w <= 0 || h <= 0 {
        return false;
    }
    let (wu, hu) = (w as usize, h as usize);
    let Some(mut img) = crate::texcopy::read_rect_rgba(ctx, [x, y, w, h]) else { return true };
    if let Some(t) = ctx.raster.pixel.color_transfer() {
        img.iter_mut().for_each(|c| *c = t.apply(*c));
    }
    upload(ctx, dims, (wu, hu), &img, call)
}
