//! Colour tables (GL 2.1 §3.6.3 "Color Table Specification", §3.6.5 "Color Table Lookup",
//! §6.1.7): glColorTable, glColorSubTable, glCopyColorTable, glCopyColorSubTable,
//! glColorTableParameter, glGetColorTable and glGetColorTableParameter, for COLOR_TABLE,
//! POST_CONVOLUTION_COLOR_TABLE, POST_COLOR_MATRIX_COLOR_TABLE and their proxies.
//!
//! A table's image is unpacked as glDrawPixels unpacks, stopping after the expansion to
//! RGBA (no pixel transfer), then scaled by COLOR_TABLE_SCALE, biased by COLOR_TABLE_BIAS
//! and clamped to [0, 1]. Widths are 0 or a power of two up to [`MAX_TABLE_WIDTH`]
//! (old Mesa's 256): beyond it TABLE_TOO_LARGE, a proxy request is answered with width 0 —
//! the proxy is how GL answers the largest width.

use super::{ColorTable, ImagingOp};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::{self, BaseFormat, PixelStore};
use crate::GLenum;

/// The largest table width (Mesa's MAX_COLOR_TABLE_SIZE was 256).
pub const MAX_TABLE_WIDTH: usize = 256;

/// The table a target names: (slot, proxy); None = INVALID_ENUM.
fn slot(target: GLenum) -> Option<(usize, bool)> {
    match target {
        gl::COLOR_TABLE => Some((0, false)),
        gl::POST_CONVOLUTION_COLOR_TABLE => Some((1, false)),
        gl::POST_COLOR_MATRIX_COLOR_TABLE => Some((2, false)),
        gl::PROXY_COLOR_TABLE => Some((0, true)),
        gl::PROXY_POST_CONVOLUTION_COLOR_TABLE => Some((1, true)),
        gl::PROXY_POST_COLOR_MATRIX_COLOR_TABLE => Some((2, true)),
        _ => None,
    }
}

/// Whether `target` is a proxy (its requests execute at once, also while compiling).
pub(crate) fn is_proxy(target: GLenum) -> bool {
    slot(target).is_some_and(|(_, p)| p)
}

/// The base format of a colour-table (or histogram, minmax) internal format: the
/// symbolic formats of ARB_imaging's list (not 1–4, compressed, float or RED/RG).
pub(crate) fn base_of(internal: i32) -> Option<BaseFormat> {
    let plain = internal > 4
        && !matches!(
            internal as u32,
            gl::COMPRESSED_ALPHA
                | gl::COMPRESSED_LUMINANCE
                | gl::COMPRESSED_LUMINANCE_ALPHA
                | gl::COMPRESSED_INTENSITY
                | gl::COMPRESSED_RGB
                | gl::COMPRESSED_RGBA
        )
        && !pixels::is_float_internal(internal);
    BaseFormat::from_internal(internal).filter(|b| plain && !matches!(b, BaseFormat::Red | BaseFormat::Rg))
}

/// The format/type check of the imaging calls' client images: a colour format (not
/// COLOR_INDEX, STENCIL_INDEX or DEPTH_COMPONENT: INVALID_ENUM), then glDrawPixels' rules.
pub(crate) fn check_color_format(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    if matches!(format, gl::COLOR_INDEX | gl::STENCIL_INDEX | gl::DEPTH_COMPONENT) || ty == gl::BITMAP {
        return Err(gl::INVALID_ENUM);
    }
    crate::texcalls::check_format_type(format, ty)
}

/// `n` RGBA groups of a client image (one row), unpacked under `store`; Err with GL's
/// error for a bad format or type or a short slice.
fn unpack_row(
    store: &PixelStore,
    n: usize,
    (format, ty): (GLenum, GLenum),
    data: &[u8],
) -> Result<Vec<[f32; 4]>, GLenum> {
    check_color_format(format, ty)?;
    let need = pixels::image_size(store, n, 1, format, ty).unwrap_or(usize::MAX);
    if n > 0 && data.len() < need {
        return Err(gl::INVALID_OPERATION);
    }
    Ok(pixels::unpack_rgba(store, n, 1, format, ty, data))
}

/// Scale, bias, clamp: a table entry from an RGBA group.
fn entry(c: [f32; 4], scale: [f32; 4], bias: [f32; 4]) -> [f32; 4] {
    [0, 1, 2, 3].map(|i| (c[i] * scale[i] + bias[i]).clamp(0.0, 1.0))
}

/// glColorTable.
pub(crate) fn color_table<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    internal: i32,
    width: i32,
    format: GLenum,
    ty: GLenum,
    data: &[u8],
) {
    let store = ctx.textures.unpack;
    // Proxy requests are not compiled (GL 2.1 §5.4): they execute at once.
    if !is_proxy(target)
        && ctx.record(|| ImagingOp::ColorTable(target, internal, width, format, ty, data.to_vec(), store).into())
    {
        return;
    }
    color_table_with(ctx, target, internal, width, (format, ty), data, store)
}

/// glColorTable under the unpack state `store` (the list's, when replayed).
pub(crate) fn color_table_with<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    internal: i32,
    width: i32,
    ft: (GLenum, GLenum),
    data: &[u8],
    store: PixelStore,
) {
    if ctx.in_begin() {
        return;
    }
    let Some((i, proxy)) = slot(target) else { return ctx.set_error(gl::INVALID_ENUM) };
    let Some(base) = base_of(internal) else {
        return ctx.set_error_why(gl::INVALID_ENUM, format_args!("glColorTable: internal format 0x{internal:04X}"));
    };
    if let Err(e) = check_color_format(ft.0, ft.1) {
        return ctx.set_error_why(e, format_args!("{}", crate::texcalls::format_type_reason(ft.0, ft.1)));
    }
    // Mesa's order: the power of two, then the limit; a proxy takes width 0 instead.
    let bad = width < 0 || (width != 0 && !(width as u32).is_power_of_two());
    let large = width as i64 > MAX_TABLE_WIDTH as i64;
    if proxy {
        let p = &mut ctx.raster.imaging.proxies[i];
        *p = if bad || large {
            ColorTable { internal: 0, base: BaseFormat::Rgba, entries: Vec::new(), proxy_width: 0 }
        } else {
            ColorTable { internal, base, entries: Vec::new(), proxy_width: width as usize }
        };
        return;
    }
    if bad {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("glColorTable: width {width} is not a power of two"));
    }
    if large {
        return ctx.set_error_why(gl::TABLE_TOO_LARGE, format_args!("glColorTable: width {width} > {MAX_TABLE_WIDTH}"));
    }
    let rgba = match unpack_row(&store, width as usize, ft, data) {
        Ok(v) => v,
        Err(e) => return ctx.set_error_why(e, format_args!("glColorTable: table has {} bytes", data.len())),
    };
    let m = &mut ctx.raster.imaging;
    let (scale, bias) = (m.table_scale[i], m.table_bias[i]);
    m.tables[i] = ColorTable {
        internal,
        base,
        entries: rgba.into_iter().map(|c| entry(c, scale, bias)).collect(),
        proxy_width: 0,
    };
}

/// glColorSubTable.
pub(crate) fn color_sub_table<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    start: i32,
    count: i32,
    format: GLenum,
    ty: GLenum,
    data: &[u8],
) {
    let store = ctx.textures.unpack;
    if ctx.record(|| ImagingOp::ColorSubTable(target, start, count, format, ty, data.to_vec(), store).into()) {
        return;
    }
    color_sub_table_with(ctx, target, start, count, (format, ty), data, store)
}

/// glColorSubTable under the unpack state `store`.
pub(crate) fn color_sub_table_with<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    start: i32,
    count: i32,
    ft: (GLenum, GLenum),
    data: &[u8],
    store: PixelStore,
) {
    if ctx.in_begin() {
        return;
    }
    let Some((i, false)) = slot(target) else { return ctx.set_error(gl::INVALID_ENUM) };
    if let Err(e) = check_color_format(ft.0, ft.1) {
        return ctx.set_error_why(e, format_args!("{}", crate::texcalls::format_type_reason(ft.0, ft.1)));
    }
    let Some(range) = sub_range(ctx, i, start, count) else { return };
    let rgba = match unpack_row(&store, range.len(), ft, data) {
        Ok(v) => v,
        Err(e) => return ctx.set_error_why(e, format_args!("glColorSubTable: table has {} bytes", data.len())),
    };
    store_entries(ctx, i, range, &rgba);
}

/// The entries `start..start + count` of table `i`, or INVALID_VALUE (None) when they do
/// not lie inside it.
fn sub_range<B: Backend>(ctx: &mut GlContext<B>, i: usize, start: i32, count: i32) -> Option<std::ops::Range<usize>> {
    let w = ctx.raster.imaging.tables[i].entries.len() as i64;
    if start < 0 || count < 0 || i64::from(start) + i64::from(count) > w {
        ctx.set_error_why(gl::INVALID_VALUE, format_args!("entries {start}+{count} outside the table's {w}"));
        return None;
    }
    Some(start as usize..(start + count) as usize)
}

fn store_entries<B: Backend>(ctx: &mut GlContext<B>, i: usize, range: std::ops::Range<usize>, rgba: &[[f32; 4]]) {
    let m = &mut ctx.raster.imaging;
    let (scale, bias) = (m.table_scale[i], m.table_bias[i]);
    for (e, c) in m.tables[i].entries[range].iter_mut().zip(rgba) {
        *e = entry(*c, scale, bias);
    }
}

/// `w` pixels of the read buffer's row `y` from `x`, as RGBA (outside the framebuffer: 0);
/// None after an error (recorded) or with nothing to read.
fn read_row<B: Backend>(ctx: &mut GlContext<B>, x: i32, y: i32, w: usize) -> Option<Vec<[f32; 4]>> {
    if !ctx.read_framebuffer_complete() {
        return None;
    }
    if !ctx.reads_color() {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("no colour read buffer"));
        return None;
    }
    crate::texcopy::read_rect_rgba(ctx, [x, y, i32::try_from(w).unwrap_or(i32::MAX), 1])
}

/// glCopyColorTable (from the read buffer, as glCopyPixels of one row would read it,
/// stopping after the expansion to RGBA).
pub(crate) fn copy_color_table<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    internal: i32,
    x: i32,
    y: i32,
    w: i32,
) {
    if ctx.record(|| ImagingOp::CopyColorTable(target, internal, x, y, w).into()) || ctx.in_begin() {
        return;
    }
    let Some((_, false)) = slot(target) else { return ctx.set_error(gl::INVALID_ENUM) };
    if base_of(internal).is_none() {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if w < 0 || (w != 0 && !(w as u32).is_power_of_two()) {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if w as usize > MAX_TABLE_WIDTH {
        return ctx.set_error(gl::TABLE_TOO_LARGE);
    }
    let Some(rgba) = read_row(ctx, x, y, w as usize) else { return };
    // The row as RGBA FLOAT client data: glColorTable's path from here.
    let bytes: Vec<u8> = rgba.iter().flatten().flat_map(|v| v.to_ne_bytes()).collect();
    let plain = PixelStore { alignment: 1, row_length: 0, skip_rows: 0, skip_pixels: 0 };
    color_table_with(ctx, target, internal, w, (gl::RGBA, gl::FLOAT), &bytes, plain)
}

/// glCopyColorSubTable.
pub(crate) fn copy_color_sub_table<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    start: i32,
    x: i32,
    y: i32,
    w: i32,
) {
    if ctx.record(|| ImagingOp::CopyColorSubTable(target, start, x, y, w).into()) || ctx.in_begin() {
        return;
    }
    let Some((i, false)) = slot(target) else { return ctx.set_error(gl::INVALID_ENUM) };
    let Some(range) = sub_range(ctx, i, start, w) else { return };
    let Some(rgba) = read_row(ctx, x, y, range.len()) else { return };
    store_entries(ctx, i, range, &rgba);
}

/// glColorTableParameterfv (glColorTableParameteriv converts each value to float).
pub(crate) fn color_table_parameter<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum, v: &[f32]) {
    if ctx.record(|| ImagingOp::TableParameter(target, pname, v.to_vec()).into()) || ctx.in_begin() {
        return;
    }
    let Some((i, false)) = slot(target) else { return ctx.set_error(gl::INVALID_ENUM) };
    if !matches!(pname, gl::COLOR_TABLE_SCALE | gl::COLOR_TABLE_BIAS) {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    let Some(v) = v.get(..4).and_then(|s| <[f32; 4]>::try_from(s).ok()) else {
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("{} values, 4 needed", v.len()));
    };
    let m = &mut ctx.raster.imaging;
    if pname == gl::COLOR_TABLE_SCALE {
        m.table_scale[i] = v;
    } else {
        m.table_bias[i] = v;
    }
}

/// The RGBA groups GL 2.1 table 6.1 returns for a table of `base` (components the table
/// lacks are 0; luminance and intensity come back as red).
pub(crate) fn returned(base: BaseFormat, e: [f32; 4]) -> [f32; 4] {
    let [r, g, b, a] = e;
    match base {
        BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
        BaseFormat::Luminance | BaseFormat::Intensity => [r, 0.0, 0.0, 0.0],
        BaseFormat::LuminanceAlpha => [r, 0.0, 0.0, a],
        BaseFormat::Rgb | BaseFormat::Red | BaseFormat::Rg => [r, g, b, 0.0],
        BaseFormat::Rgba => [r, g, b, a],
    }
}

/// glGetColorTable: the table's entries packed under the pack state (no pixel transfer).
pub(crate) fn get_color_table<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    format: GLenum,
    ty: GLenum,
) -> Vec<u8> {
    if ctx.in_begin() {
        return Vec::new();
    }
    let Some((i, false)) = slot(target) else {
        ctx.set_error(gl::INVALID_ENUM);
        return Vec::new();
    };
    if let Err(e) = check_color_format(format, ty) {
        ctx.set_error_why(e, format_args!("{}", crate::texcalls::format_type_reason(format, ty)));
        return Vec::new();
    }
    let t = &ctx.raster.imaging.tables[i];
    let rgba: Vec<[f32; 4]> = t.entries.iter().map(|&e| returned(t.base, e)).collect();
    super::pack::pack(&ctx.textures.pack, rgba.len(), format, ty, &rgba, super::pack::Values::Color)
}

/// glGetColorTableParameterfv (the iv form rounds).
pub(crate) fn get_color_table_parameter<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum) -> Vec<f32> {
    if ctx.in_begin() {
        return Vec::new();
    }
    let Some((i, proxy)) = slot(target) else {
        ctx.set_error(gl::INVALID_ENUM);
        return Vec::new();
    };
    let m = &ctx.raster.imaging;
    let t = if proxy { &m.proxies[i] } else { &m.tables[i] };
    let width = if proxy { t.proxy_width } else { t.entries.len() };
    let has = |c: usize| {
        let l = matches!(t.base, BaseFormat::Luminance | BaseFormat::LuminanceAlpha);
        let present = match c {
            0..=2 => matches!(t.base, BaseFormat::Rgb | BaseFormat::Rgba),
            3 => matches!(t.base, BaseFormat::Alpha | BaseFormat::LuminanceAlpha | BaseFormat::Rgba),
            4 => l,
            _ => t.base == BaseFormat::Intensity,
        };
        // Mesa keeps 8-bit-precision sizes for every table (ffvk stores floats).
        if present && width > 0 {
            8.0
        } else {
            0.0
        }
    };
    match pname {
        gl::COLOR_TABLE_SCALE if !proxy => m.table_scale[i].to_vec(),
        gl::COLOR_TABLE_BIAS if !proxy => m.table_bias[i].to_vec(),
        gl::COLOR_TABLE_FORMAT => vec![t.internal as f32],
        gl::COLOR_TABLE_WIDTH => vec![width as f32],
        gl::COLOR_TABLE_RED_SIZE => vec![has(0)],
        gl::COLOR_TABLE_GREEN_SIZE => vec![has(1)],
        gl::COLOR_TABLE_BLUE_SIZE => vec![has(2)],
        gl::COLOR_TABLE_ALPHA_SIZE => vec![has(3)],
        gl::COLOR_TABLE_LUMINANCE_SIZE => vec![has(4)],
        gl::COLOR_TABLE_INTENSITY_SIZE => vec![has(5)],
        _ => {
            ctx.set_error(gl::INVALID_ENUM);
            Vec::new()
        }
    }
}

/// The table look-up of GL 2.1 table 3.16: each component the table's base format
/// replaces is looked up at round(clamp(c) × (width − 1)); luminance replaces R, G and B,
/// intensity all four.
pub(crate) fn lookup(t: &ColorTable, c: [f32; 4]) -> [f32; 4] {
    let n = t.entries.len();
    if n == 0 {
        return c;
    }
    let at = |v: f32| &t.entries[((v.clamp(0.0, 1.0) * (n - 1) as f32) + 0.5) as usize];
    let [r, g, b, a] = c;
    match t.base {
        BaseFormat::Alpha => [r, g, b, at(a)[3]],
        BaseFormat::Luminance => [at(r)[0], at(g)[0], at(b)[0], a],
        BaseFormat::LuminanceAlpha => [at(r)[0], at(g)[0], at(b)[0], at(a)[3]],
        BaseFormat::Intensity => [at(r)[0], at(g)[0], at(b)[0], at(a)[0]],
        BaseFormat::Rgb | BaseFormat::Red | BaseFormat::Rg => [at(r)[0], at(g)[1], at(b)[2], a],
        BaseFormat::Rgba => [at(r)[0], at(g)[1], at(b)[2], at(a)[3]],
    }
}
