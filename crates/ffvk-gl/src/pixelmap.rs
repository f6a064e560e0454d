//! glPixelTransfer, glPixelZoom, glPixelMap and glGetPixelMap (GL 2.1 §3.6.3–3.6.5): the
//! pixel-mode state (PIXEL_MODE_BIT), the ten pixel maps (in no attribute group), their
//! glGet values, and the colour/depth transfer every pixel path applies on the CPU
//! (glDrawPixels, glReadPixels, glTexImage*, glTexSubImage*, glCopyPixels, and
//! glCopyTexImage* when the transfer is not the identity).
//!
//! Validation and stored values follow Mesa (the reference): map sizes 1..=256 and a power
//! of two for S_TO_S and I_TO_R..I_TO_A (not I_TO_I), colour maps clamped to [0, 1], the
//! integer forms converted as Mesa's UINT/USHORT_TO_FLOAT and back.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::GLenum;

pub use crate::bitmap::bitmap_bytes;

/// GL_MAX_PIXEL_MAP_TABLE (Mesa: 256).
pub const MAX_PIXEL_MAP_TABLE: usize = 256;
/// Number of pixel maps (PIXEL_MAP_I_TO_I .. PIXEL_MAP_A_TO_A).
const MAPS: usize = 10;

/// Pixel transfer and zoom: the PIXEL_MODE_BIT part of this module's state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixelMode {
    /// GL_ZOOM_X, GL_ZOOM_Y.
    pub zoom: [f32; 2],
    /// GL_RED/GREEN/BLUE/ALPHA_SCALE.
    pub scale: [f32; 4],
    /// GL_RED/GREEN/BLUE/ALPHA_BIAS.
    pub bias: [f32; 4],
    /// GL_DEPTH_SCALE, GL_DEPTH_BIAS.
    pub depth: [f32; 2],
    /// GL_INDEX_SHIFT, GL_INDEX_OFFSET.
    pub index: [i32; 2],
    /// GL_MAP_COLOR.
    pub map_color: bool,
    /// GL_MAP_STENCIL.
    pub map_stencil: bool,
}

impl Default for PixelMode {
    fn default() -> Self {
        Self {
            zoom: [1.0; 2],
            scale: [1.0; 4],
            bias: [0.0; 4],
            depth: [1.0, 0.0],
            index: [0, 0],
            map_color: false,
            map_stencil: false,
        }
    }
}

/// Pixel modes and maps.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelPath {
    /// Transfer and zoom (PIXEL_MODE_BIT).
    pub mode: PixelMode,
    /// The maps in GL's token order (I_TO_I, S_TO_S, I_TO_R, I_TO_G, I_TO_B, I_TO_A,
    /// R_TO_R, G_TO_G, B_TO_B, A_TO_A); each starts as one entry 0.
    pub maps: [Vec<f32>; MAPS],
    /// GL_UNPACK_LSB_FIRST, GL_PACK_LSB_FIRST (pixel-store state, read by glBitmap).
    pub lsb_first: [bool; 2],
    /// GL_UNPACK_SWAP_BYTES, GL_PACK_SWAP_BYTES (applied to texture images, `packed.rs`).
    pub swap_bytes: [bool; 2],
    /// Convolution (ARB_imaging: filters, parameters, post-convolution scale and bias).
    pub conv: crate::imaging::convolution::Convolution,
}

impl Default for PixelPath {
    fn default() -> Self {
        Self {
            mode: PixelMode::default(),
            maps: std::array::from_fn(|_| vec![0.0]),
            lsb_first: [false; 2],
            swap_bytes: [false; 2],
            conv: Default::default(),
        }
    }
}

/// The colour part of the transfer (scale and bias, then the colour maps when MAP_COLOR
/// is on), applied to RGBA after the client format's expansion (GL 2.1 §3.6.5).
#[derive(Clone, Copy, Debug)]
pub struct ColorTransfer<'a> {
    scale: [f32; 4],
    bias: [f32; 4],
    maps: Option<[&'a [f32]; 4]>,
}

impl ColorTransfer<'_> {
    /// One RGBA colour through the transfer.
    pub fn apply(&self, c: [f32; 4]) -> [f32; 4] {
        let mut out = [0.0; 4];
        for i in 0..4 {
            let v = c[i] * self.scale[i] + self.bias[i];
            out[i] = match self.maps {
                // Mesa: the index is round(clamp(v) × (size − 1)).
                Some(m) => m[i][((v.clamp(0.0, 1.0) * (m[i].len() - 1) as f32) + 0.5) as usize],
                None => v,
            };
        }
        out
    }
}

impl PixelPath {
    /// The colour transfer, or None when it is the identity (nothing to apply).
    pub fn color_transfer(&self) -> Option<ColorTransfer<'_>> {
        let m = &self.mode;
        let maps = m.map_color.then(|| [&self.maps[6][..], &self.maps[7][..], &self.maps[8][..], &self.maps[9][..]]);
        (m.scale != [1.0; 4] || m.bias != [0.0; 4] || maps.is_some()).then_some(ColorTransfer {
            scale: m.scale,
            bias: m.bias,
            maps,
        })
    }

    /// A depth value through DEPTH_SCALE and DEPTH_BIAS, clamped to [0, 1].
    pub fn depth(&self, d: f32) -> f32 {
        (d * self.mode.depth[0] + self.mode.depth[1]).clamp(0.0, 1.0)
    }

    /// The PIXEL_MODE_BIT part of a glPopAttrib.
    pub(crate) fn pop(&mut self, s: &Self) {
        self.mode = s.mode;
        self.conv.pop(&s.conv);
    }
}

fn map_slot(map: GLenum) -> Option<usize> {
    (gl::PIXEL_MAP_I_TO_I..=gl::PIXEL_MAP_A_TO_A).contains(&map).then(|| (map - gl::PIXEL_MAP_I_TO_I) as usize)
}

/// Whether a map holds indices (I_TO_I, S_TO_S) rather than colour components.
fn index_map(slot: usize) -> bool {
    slot < 2
}

/// The display-list ops of this module.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum PixelOp {
    /// glPixelTransferf.
    Transfer(GLenum, f32),
    /// glPixelZoom.
    Zoom(f32, f32),
    /// glPixelMapfv: map, size and the values (converted to floats at compile time).
    Map(GLenum, i32, Vec<f32>),
    /// glBitmap (the bitmap unpacked at compile time: one bit per byte, rows bottom-first).
    Bitmap(Box<crate::bitmap::BitmapOp>),
    /// glCopyPixels.
    CopyPixels([i32; 4], GLenum),
}

/// Replays a compiled op.
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &PixelOp) {
    match op {
        PixelOp::Transfer(p, v) => pixel_transfer(ctx, *p, *v),
        PixelOp::Zoom(x, y) => pixel_zoom(ctx, *x, *y),
        PixelOp::Map(m, n, v) => pixel_map(ctx, *m, *n, v),
        PixelOp::Bitmap(b) => crate::bitmap::execute(ctx, b),
        PixelOp::CopyPixels(r, ty) => crate::copypix::copy_pixels(ctx, *r, *ty),
    }
}

/// glPixelTransferf (glPixelTransferi converts its value to float first).
pub(crate) fn pixel_transfer<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum, v: f32) {
    if ctx.record(|| crate::lists::ListOp::Pixel(PixelOp::Transfer(pname, v))) || ctx.in_begin() {
        return;
    }
    let m = &mut ctx.raster.pixel.mode;
    match pname {
        gl::MAP_COLOR => m.map_color = v != 0.0,
        gl::MAP_STENCIL => m.map_stencil = v != 0.0,
        gl::INDEX_SHIFT => m.index[0] = v as i32,
        gl::INDEX_OFFSET => m.index[1] = v as i32,
        gl::RED_SCALE => m.scale[0] = v,
        gl::GREEN_SCALE => m.scale[1] = v,
        gl::BLUE_SCALE => m.scale[2] = v,
        gl::ALPHA_SCALE => m.scale[3] = v,
        gl::RED_BIAS => m.bias[0] = v,
        gl::GREEN_BIAS => m.bias[1] = v,
        gl::BLUE_BIAS => m.bias[2] = v,
        gl::ALPHA_BIAS => m.bias[3] = v,
        gl::DEPTH_SCALE => m.depth[0] = v,
        gl::DEPTH_BIAS => m.depth[1] = v,
        _ if ctx.raster.pixel.conv.set_transfer(pname, v) => {}
        // GL_ARB_imaging's POST_COLOR_MATRIX scales and biases, else INVALID_ENUM.
        _ => crate::imaging::pixel_transfer(ctx, pname, v),
    }
}

/// glPixelZoom.
pub(crate) fn pixel_zoom<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32) {
    if ctx.record(|| crate::lists::ListOp::Pixel(PixelOp::Zoom(x, y))) || ctx.in_begin() {
        return;
    }
    ctx.raster.pixel.mode.zoom = [x, y];
}

/// glPixelMapfv: `size` entries of `values` (the integer forms convert before).
pub(crate) fn pixel_map<B: Backend>(ctx: &mut GlContext<B>, map: GLenum, size: i32, values: &[f32]) {
    let n = usize::try_from(size).unwrap_or(0).min(values.len());
    if ctx.record(|| crate::lists::ListOp::Pixel(PixelOp::Map(map, size, values[..n].to_vec()))) || ctx.in_begin() {
        return;
    }
    // Mesa's order: the size, the power of two, then the map name.
    if !(1..=MAX_PIXEL_MAP_TABLE as i32).contains(&size) {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("map size {size} is outside 1..=256"));
    }
    if (gl::PIXEL_MAP_S_TO_S..=gl::PIXEL_MAP_I_TO_A).contains(&map) && !(size as u32).is_power_of_two() {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("map size {size} is not a power of two"));
    }
    let Some(slot) = map_slot(map) else { return ctx.set_error(gl::INVALID_ENUM) };
    if values.len() < size as usize {
        return ctx
            .set_error_why(gl::INVALID_OPERATION, format_args!("values have {} entries, {size} needed", values.len()));
    }
    let v = &values[..size as usize];
    ctx.raster.pixel.maps[slot] = match slot {
        0 => v.to_vec(),
        1 => v.iter().map(|x| x.round()).collect(),
        _ => v.iter().map(|x| x.clamp(0.0, 1.0)).collect(),
    };
}

/// glPixelMapuiv's conversion to glPixelMapfv values.
pub fn map_from_uint(map: GLenum, v: &[u32]) -> Vec<f32> {
    let index = map_slot(map).is_some_and(index_map);
    v.iter().map(|&x| if index { x as f32 } else { (f64::from(x) / f64::from(u32::MAX)) as f32 }).collect()
}

/// glPixelMapusv's conversion to glPixelMapfv values.
pub fn map_from_ushort(map: GLenum, v: &[u16]) -> Vec<f32> {
    let index = map_slot(map).is_some_and(index_map);
    v.iter().map(|&x| if index { f32::from(x) } else { f32::from(x) / 65535.0 }).collect()
}

/// glGetPixelMapfv: the map's entries; empty with INVALID_ENUM for a bad map.
pub(crate) fn get_pixel_map<B: Backend>(ctx: &mut GlContext<B>, map: GLenum) -> Vec<f32> {
    if ctx.in_begin() {
        return Vec::new();
    }
    match map_slot(map) {
        Some(slot) => ctx.raster.pixel.maps[slot].clone(),
        None => {
            ctx.set_error(gl::INVALID_ENUM);
            Vec::new()
        }
    }
}

/// glGetPixelMapuiv's conversion of glGetPixelMapfv values, as measured on llvmpipe:
/// S_TO_S is copied as the bits of its floats (Mesa memcpys the float table), every other
/// map, I_TO_I included, goes through FLOAT_TO_UINT, which wraps beyond 1 (7.0 reads back
/// as 2^32 − 7).
pub fn map_to_uint(map: GLenum, v: &[f32]) -> Vec<u32> {
    v.iter()
        .map(
            |&x| {
                if map == gl::PIXEL_MAP_S_TO_S {
                    x.to_bits()
                } else {
                    (f64::from(x) * f64::from(u32::MAX)) as i64 as u32
                }
            },
        )
        .collect()
}

/// glGetPixelMapusv's conversion (Mesa: I_TO_I and S_TO_S clamped to [0, 65535], colour
/// maps as FLOAT_TO_USHORT).
pub fn map_to_ushort(map: GLenum, v: &[f32]) -> Vec<u16> {
    let index = map_slot(map).is_some_and(index_map);
    v.iter().map(|&x| if index { x.clamp(0.0, 65535.0) as u16 } else { (x * 65535.0 + 0.5) as u16 }).collect()
}

/// The glGet values of the pixel path's state (the raster position's are in
/// `rasterpos.rs`); None = not one of them.
pub(crate) fn get_state<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    get(&ctx.raster.pixel, pname)
}

/// The glGet values of this module's state; None = not one of them.
pub(crate) fn get(p: &PixelPath, pname: GLenum) -> Option<Vec<f32>> {
    let m = &p.mode;
    let one = |v: f32| Some(vec![v]);
    let b = |v: bool| if v { 1.0 } else { 0.0 };
    match pname {
        gl::ZOOM_X => one(m.zoom[0]),
        gl::ZOOM_Y => one(m.zoom[1]),
        gl::MAP_COLOR => one(b(m.map_color)),
        gl::MAP_STENCIL => one(b(m.map_stencil)),
        gl::INDEX_SHIFT => one(m.index[0] as f32),
        gl::INDEX_OFFSET => one(m.index[1] as f32),
        gl::RED_SCALE => one(m.scale[0]),
        gl::GREEN_SCALE => one(m.scale[1]),
        gl::BLUE_SCALE => one(m.scale[2]),
        gl::ALPHA_SCALE => one(m.scale[3]),
        gl::RED_BIAS => one(m.bias[0]),
        gl::GREEN_BIAS => one(m.bias[1]),
        gl::BLUE_BIAS => one(m.bias[2]),
        gl::ALPHA_BIAS => one(m.bias[3]),
        gl::DEPTH_SCALE => one(m.depth[0]),
        gl::DEPTH_BIAS => one(m.depth[1]),
        gl::MAX_PIXEL_MAP_TABLE => one(MAX_PIXEL_MAP_TABLE as f32),
        gl::UNPACK_LSB_FIRST => one(b(p.lsb_first[0])),
        gl::PACK_LSB_FIRST => one(b(p.lsb_first[1])),
        gl::UNPACK_SWAP_BYTES => one(b(p.swap_bytes[0])),
        gl::PACK_SWAP_BYTES => one(b(p.swap_bytes[1])),
        _ if p.conv.get(pname).is_some() => p.conv.get(pname),
        s if (gl::PIXEL_MAP_I_TO_I_SIZE..=gl::PIXEL_MAP_A_TO_A_SIZE).contains(&s) => {
            one(p.maps[(s - gl::PIXEL_MAP_I_TO_I_SIZE) as usize].len() as f32)
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn color_maps_index_by_rounding() {
        let mut p = PixelPath::default();
        assert!(p.color_transfer().is_none());
        p.mode.map_color = true;
        p.maps[6] = vec![0.0, 0.25, 0.5, 1.0];
        p.maps[9] = vec![1.0];
        let t = p.color_transfer().unwrap();
        let c = t.apply([0.5, 0.0, 0.0, 0.0]);
        // round(0.5 × 3) = 2 (half up).
        assert_eq!(c, [0.5, 0.0, 0.0, 1.0]);
    }

    #[test]
    fn integer_forms_convert_as_mesa() {
        assert_eq!(map_from_uint(gl::PIXEL_MAP_I_TO_I, &[7]), vec![7.0]);
        assert_eq!(map_from_ushort(gl::PIXEL_MAP_R_TO_R, &[65535]), vec![1.0]);
        assert_eq!(map_to_ushort(gl::PIXEL_MAP_R_TO_R, &[0.5]), vec![32768]);
        assert_eq!(map_to_uint(gl::PIXEL_MAP_S_TO_S, &[1.0]), vec![1.0f32.to_bits()]);
        assert_eq!(map_to_uint(gl::PIXEL_MAP_I_TO_I, &[7.0]), vec![u32::MAX - 6]);
    }
}
