//! Histogram and minmax (GL 2.1 §3.6.3 "Histogram Table Specification", "Minmax Table
//! Specification", §3.6.5 "Histogram", "Minmax", §6.1.9–6.1.10): glHistogram (and
//! PROXY_HISTOGRAM), glResetHistogram, glGetHistogram, glGetHistogramParameter, glMinmax,
//! glResetMinmax, glGetMinmax, glGetMinmaxParameter, and the two stages themselves.
//!
//! Histogram widths are 0 or a power of two up to [`MAX_HISTOGRAM_WIDTH`] (Mesa's
//! HISTOGRAM_TABLE_SIZE, 256); beyond it TABLE_TOO_LARGE, a proxy gets width 0. The
//! counters are 32-bit (HISTOGRAM_x_SIZE 32); INTENSITY formats are not allowed.

use super::{Histogram, ImagingOp, Minmax};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::BaseFormat;
use crate::GLenum;

/// The largest histogram width.
pub const MAX_HISTOGRAM_WIDTH: usize = 256;

/// The base format of a histogram or minmax internal format (no INTENSITY).
fn base_of(internal: i32) -> Option<BaseFormat> {
    super::tables::base_of(internal).filter(|b| *b != BaseFormat::Intensity)
}

/// glHistogram.
pub(crate) fn histogram<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, width: i32, internal: i32, sink: bool) {
    let proxy = target == gl::PROXY_HISTOGRAM;
    if (!proxy && ctx.record(|| ImagingOp::Histogram(target, width, internal, sink).into())) || ctx.in_begin() {
        return;
    }
    if target != gl::HISTOGRAM && !proxy {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    if width < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let Some(base) = base_of(internal) else {
        return ctx.set_error_why(gl::INVALID_ENUM, format_args!("glHistogram: internal format 0x{internal:04X}"));
    };
    let bad = width != 0 && !(width as u32).is_power_of_two();
    let large = width as usize > MAX_HISTOGRAM_WIDTH;
    if proxy {
        ctx.raster.imaging.proxy_histogram = if bad || large {
            Histogram { internal: 0, base: BaseFormat::Rgba, width: 0, sink: false, counts: Vec::new() }
        } else {
            Histogram { internal, base, width: width as usize, sink, counts: Vec::new() }
        };
        return;
    }
    if bad {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("glHistogram: width {width} is not a power of two"));
    }
    if large {
        return ctx.set_error_why(gl::TABLE_TOO_LARGE, format_args!("glHistogram: width {width} > 256"));
    }
    let w = width as usize;
    ctx.raster.imaging.histogram = Histogram { internal, base, width: w, sink, counts: vec![[0; 4]; w] };
}

/// glResetHistogram.
pub(crate) fn reset_histogram<B: Backend>(ctx: &mut GlContext<B>, target: GLenum) {
    if ctx.record(|| ImagingOp::ResetHistogram(target).into()) || ctx.in_begin() {
        return;
    }
    if target != gl::HISTOGRAM {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    ctx.raster.imaging.histogram.counts.iter_mut().for_each(|c| *c = [0; 4]);
}

/// glGetHistogram: the counters (not normalised: each type takes the count as it is);
/// `reset` zeroes them afterwards.
pub(crate) fn get_histogram<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    reset: bool,
    format: GLenum,
    ty: GLenum,
) -> Vec<u8> {
    if !get_allowed(ctx, target, gl::HISTOGRAM, format, ty) {
        return Vec::new();
    }
    let h = &mut ctx.raster.imaging.histogram;
    let rgba: Vec<[f32; 4]> = h.counts.iter().map(|c| super::tables::returned(h.base, c.map(|n| n as f32))).collect();
    if reset {
        h.counts.iter_mut().for_each(|c| *c = [0; 4]);
    }
    super::pack::pack(&ctx.textures.pack, rgba.len(), format, ty, &rgba, super::pack::Values::Counts)
}

/// glGetHistogramParameterfv (HISTOGRAM or PROXY_HISTOGRAM).
pub(crate) fn get_histogram_parameter<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum) -> Vec<f32> {
    if ctx.in_begin() {
        return Vec::new();
    }
    let m = &ctx.raster.imaging;
    let h = match target {
        gl::HISTOGRAM => &m.histogram,
        gl::PROXY_HISTOGRAM => &m.proxy_histogram,
        _ => {
            ctx.set_error(gl::INVALID_ENUM);
            return Vec::new();
        }
    };
    let size = |present: bool| if present && h.width > 0 { 32.0 } else { 0.0 };
    let rgb = matches!(h.base, BaseFormat::Rgb | BaseFormat::Rgba);
    let alpha = matches!(h.base, BaseFormat::Alpha | BaseFormat::LuminanceAlpha | BaseFormat::Rgba);
    let lum = matches!(h.base, BaseFormat::Luminance | BaseFormat::LuminanceAlpha);
    let v = match pname {
        gl::HISTOGRAM_WIDTH => h.width as f32,
        gl::HISTOGRAM_FORMAT => h.internal as f32,
        gl::HISTOGRAM_RED_SIZE | gl::HISTOGRAM_GREEN_SIZE | gl::HISTOGRAM_BLUE_SIZE => size(rgb),
        gl::HISTOGRAM_ALPHA_SIZE => size(alpha),
        gl::HISTOGRAM_LUMINANCE_SIZE => size(lum),
        gl::HISTOGRAM_SINK => f32::from(u8::from(h.sink)),
        _ => {
            ctx.set_error(gl::INVALID_ENUM);
            return Vec::new();
        }
    };
    vec![v]
}

/// glMinmax.
pub(crate) fn minmax<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, internal: i32, sink: bool) {
    if ctx.record(|| ImagingOp::Minmax(target, internal, sink).into()) || ctx.in_begin() {
        return;
    }
    if target != gl::MINMAX {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    let Some(base) = base_of(internal) else {
        return ctx.set_error_why(gl::INVALID_ENUM, format_args!("glMinmax: internal format 0x{internal:04X}"));
    };
    ctx.raster.imaging.minmax = Minmax { internal, base, sink, ..Minmax::default() };
}

/// glResetMinmax: the minimum and maximum back to their initial values.
pub(crate) fn reset_minmax<B: Backend>(ctx: &mut GlContext<B>, target: GLenum) {
    if ctx.record(|| ImagingOp::ResetMinmax(target).into()) || ctx.in_begin() {
        return;
    }
    if target != gl::MINMAX {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    let m = &mut ctx.raster.imaging.minmax;
    (m.min, m.max) = (Minmax::default().min, Minmax::default().max);
}

/// glGetMinmax: the minimum then the maximum group, packed as colour components.
pub(crate) fn get_minmax<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    reset: bool,
    format: GLenum,
    ty: GLenum,
) -> Vec<u8> {
    if !get_allowed(ctx, target, gl::MINMAX, format, ty) {
        return Vec::new();
    }
    let m = &mut ctx.raster.imaging.minmax;
    let rgba = [super::tables::returned(m.base, m.min), super::tables::returned(m.base, m.max)];
    if reset {
        (m.min, m.max) = (Minmax::default().min, Minmax::default().max);
    }
    super::pack::pack(&ctx.textures.pack, 2, format, ty, &rgba, super::pack::Values::Color)
}

/// glGetMinmaxParameterfv.
pub(crate) fn get_minmax_parameter<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, pname: GLenum) -> Vec<f32> {
    if ctx.in_begin() {
        return Vec::new();
    }
    let m = &ctx.raster.imaging.minmax;
    match (target, pname) {
        (gl::MINMAX, gl::MINMAX_FORMAT) => vec![m.internal as f32],
        (gl::MINMAX, gl::MINMAX_SINK) => vec![f32::from(u8::from(m.sink))],
        _ => {
            ctx.set_error(gl::INVALID_ENUM);
            Vec::new()
        }
    }
}

/// The components a histogram or minmax of `base` takes (luminance is the red one).
fn components(base: BaseFormat) -> &'static [usize] {
    match base {
        BaseFormat::Alpha => &[3],
        BaseFormat::Luminance => &[0],
        BaseFormat::LuminanceAlpha => &[0, 3],
        BaseFormat::Rgb | BaseFormat::Red | BaseFormat::Rg => &[0, 1, 2],
        BaseFormat::Rgba | BaseFormat::Intensity => &[0, 1, 2, 3],
    }
}

/// The histogram stage: each component the format takes counted at
/// round(clamp(c) × (width − 1)). True = the sink consumed the pixels.
pub(crate) fn count(h: &mut Histogram, rgba: &[[f32; 4]]) -> bool {
    let n = h.counts.len();
    if n > 0 {
        let comps = components(h.base);
        for c in rgba {
            for &i in comps {
                let at = ((c[i].clamp(0.0, 1.0) * (n - 1) as f32) + 0.5) as usize;
                h.counts[at][i] = h.counts[at][i].wrapping_add(1);
            }
        }
    }
    h.sink
}

/// The minmax stage. True = the sink consumed the pixels.
pub(crate) fn update(m: &mut Minmax, rgba: &[[f32; 4]]) -> bool {
    let comps = components(m.base);
    for c in rgba {
        for &i in comps {
            m.min[i] = m.min[i].min(c[i]);
            m.max[i] = m.max[i].max(c[i]);
        }
    }
    m.sink
}

/// glGetHistogram's and glGetMinmax's checks, in Mesa's order (none inside glBegin/glEnd,
/// then the target, then the format/type pair); false = nothing is returned.
fn get_allowed<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, want: GLenum, format: GLenum, ty: GLenum) -> bool {
    if ctx.in_begin() {
        return false;
    }
    if target != want {
        ctx.set_error(gl::INVALID_ENUM);
        return false;
    }
    if let Err(e) = super::tables::check_color_format(format, ty) {
        ctx.set_error_why(e, format_args!("{}", crate::texcalls::format_type_reason(format, ty)));
        return false;
    }
    true
}
