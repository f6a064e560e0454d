//! The imaging stages of the pixel path, in GL 2.1 §3.6.5's order, after the scale/bias
//! and colour maps of `pixelmap.rs`:
//!
//! COLOR_TABLE look-up → convolution and its scale/bias (the `convolve` slot) →
//! POST_CONVOLUTION_COLOR_TABLE → colour matrix → POST_COLOR_MATRIX scale/bias →
//! POST_COLOR_MATRIX_COLOR_TABLE → histogram (sink?) → minmax (sink?).
//!
//! RGBA component groups only. The pixel paths (glDrawPixels, glCopyPixels, glReadPixels,
//! glTexImage*/glTexSubImage*) call [`run`] or one of its wrappers only when
//! [`active`] says a stage would act, so their fast paths are unchanged otherwise.
//! glCopyTexImage*/glCopyTexSubImage* copy on the GPU; with a stage active they read the
//! rectangle back and re-enter glTexImage/glTexSubImage (`texcopy::transferred_copy`).

use glam::{Mat4, Vec4};

use super::convolution::Dims;
use super::{histogram, tables};
use crate::context::{Backend, GlContext};
use crate::pixels::{self, BaseFormat, PixelStore};
use crate::GLenum;

/// An image of RGBA groups, bottom row first: (width, height, groups).
pub(crate) type Image = (usize, usize, Vec<[f32; 4]>);

/// Whether any imaging stage would change or consume a pixel of a 2D image
/// (glDrawPixels, glCopyPixels, glReadPixels), convolution included.
pub(crate) fn active<B: Backend>(ctx: &GlContext<B>) -> bool {
    ctx.raster.imaging.active() || ctx.raster.pixel.conv.applies(Dims::Two)
}

/// Convolution and the POST_CONVOLUTION scale and bias (GL 2.1 §3.6.5 "Convolution",
/// `convolution.rs`); REDUCE shrinks the image.
fn convolve<B: Backend>(ctx: &mut GlContext<B>, image: Image) -> Image {
    let (w, h, px) = image;
    ctx.raster.pixel.conv.convolve(Dims::Two, w, h, &px).unwrap_or((w, h, px))
}

/// The stages over a 2D `image` (already through scale/bias and the colour maps). None = a
/// histogram or minmax sink consumed the pixels (nothing is drawn, stored or returned).
pub(crate) fn run<B: Backend>(ctx: &mut GlContext<B>, image: Image) -> Option<Image> {
    run_stages(ctx, image, true)
}

/// COLOR_TABLE, then convolution when `convolve_too` (the texture paths convolve first in
/// `convolution_calls::tex_image`, with their own 1D/2D filter choice, and re-enter with
/// both stages off), then the rest of the chain.
fn run_stages<B: Backend>(ctx: &mut GlContext<B>, image: Image, convolve_too: bool) -> Option<Image> {
    let (mut w, mut h, mut px) = image;
    if ctx.raster.imaging.table_on[0] {
        let t = &ctx.raster.imaging.tables[0];
        px.iter_mut().for_each(|c| *c = tables::lookup(t, *c));
    }
    if convolve_too {
        (w, h, px) = convolve(ctx, (w, h, px));
    }
    let m = &mut ctx.raster.imaging;
    if m.table_on[1] {
        px.iter_mut().for_each(|c| *c = tables::lookup(&m.tables[1], *c));
    }
    let matrix = m.color_matrix.top();
    let (scale, bias) = (m.post_matrix_scale, m.post_matrix_bias);
    if matrix != Mat4::IDENTITY || scale != [1.0; 4] || bias != [0.0; 4] {
        for c in &mut px {
            let v = (matrix * Vec4::from_array(*c)).to_array();
            *c = [0, 1, 2, 3].map(|i| v[i] * scale[i] + bias[i]);
        }
    }
    if m.table_on[2] {
        px.iter_mut().for_each(|c| *c = tables::lookup(&m.tables[2], *c));
    }
    if m.histogram_on && histogram::count(&mut m.histogram, &px) {
        return None;
    }
    if m.minmax_on && histogram::update(&mut m.minmax, &px) {
        return None;
    }
    Some((w, h, px))
}

/// glTexImage*/glTexSubImage*'s unpacking with the whole pixel transfer: the client image
/// → RGBA → scale/bias/maps → [`run`] → texel storage of `base`. None = consumed by a
/// sink. Without an active stage this is `pixels::unpack_to_storage_with`.
#[allow(clippy::too_many_arguments)] // glTexImage's own parameters
pub(crate) fn unpack_to_storage<B: Backend>(
    ctx: &mut GlContext<B>,
    store: &PixelStore,
    w: usize,
    h: usize,
    format: GLenum,
    ty: GLenum,
    data: &[u8],
    base: BaseFormat,
) -> Option<Vec<u8>> {
    let transfer = ctx.raster.pixel.color_transfer();
    if !ctx.raster.imaging.active() {
        return Some(pixels::unpack_to_storage_with(store, transfer, w, h, format, ty, data, base));
    }
    let mut rgba = pixels::unpack_rgba(store, w, h, format, ty, data);
    if let Some(t) = transfer {
        rgba.iter_mut().for_each(|c| *c = t.apply(*c));
    }
    let (_, _, px) = run_stages(ctx, (w, h, rgba), false)?;
    Some(px.into_iter().flat_map(|c| base.expand(c).map(pixels::to_unorm8)).collect())
}

/// glReadPixels of RGBA8 pixels read from the framebuffer with the whole pixel transfer,
/// clamped and packed under the pack state. None = consumed by a sink (nothing written).
pub(crate) fn read_pixels<B: Backend>(
    ctx: &mut GlContext<B>,
    (w, h): (usize, usize),
    format: GLenum,
    ty: GLenum,
    rgba8: &[u8],
) -> Option<Vec<u8>> {
    let transfer = ctx.raster.pixel.color_transfer();
    let rgba: Vec<[f32; 4]> = rgba8
        .chunks_exact(4)
        .map(|p| {
            let c = [0, 1, 2, 3].map(|i| f32::from(p[i]) / 255.0);
            transfer.map_or(c, |t| t.apply(c))
        })
        .collect();
    let (w, h, px) = run(ctx, (w, h, rgba))?;
    let px: Vec<[f32; 4]> = px.into_iter().map(|c| c.map(|v| v.clamp(0.0, 1.0))).collect();
    Some(super::pack::pack_image(&ctx.textures.pack, (w, h), format, ty, &px, super::pack::Values::Color))
}
