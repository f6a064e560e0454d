//! glReadPixels of the depth and stencil buffers (GL 2.1 §4.3.2, EXT_packed_depth_stencil):
//! DEPTH_COMPONENT, STENCIL_INDEX and DEPTH_STENCIL/UNSIGNED_INT_24_8, from the window's
//! depth-stencil buffer or a framebuffer object's depth and stencil attachments, with the
//! pixel transfer (DEPTH_SCALE/BIAS; INDEX_SHIFT/OFFSET and the S_TO_S map) and the
//! PACK_* layout. The conversions are Mesa's (`_mesa_pack_depth_span`,
//! `_mesa_pack_stencil_span`): llvmpipe is the reference the tests compare bytes with.

use crate::cmd::RenderTarget;
use crate::consts as gl;
use crate::context::{Backend, DepthStencilAspect, GlContext};
use crate::depthtex::{DEPTH_STENCIL, UNSIGNED_INT_24_8};
use crate::pixels::{self, PixelStore};
use crate::GLenum;

/// Whether glReadPixels/glDrawPixels with `format`/`ty` is this module's (depth, stencil or
/// the packed depth-stencil type).
pub(crate) fn takes(format: GLenum, ty: GLenum) -> bool {
    matches!(format, gl::DEPTH_COMPONENT | gl::STENCIL_INDEX | DEPTH_STENCIL) || ty == UNSIGNED_INT_24_8
}

/// Mesa's `_mesa_error_check_format_and_type` for the formats of [`takes`]: DEPTH_STENCIL
/// takes only UNSIGNED_INT_24_8 (else INVALID_ENUM), UNSIGNED_INT_24_8 only DEPTH_STENCIL
/// (else INVALID_OPERATION); depth and stencil take the plain types, stencil also BITMAP.
pub(crate) fn check(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    if format == DEPTH_STENCIL {
        return if ty == UNSIGNED_INT_24_8 { Ok(()) } else { Err(gl::INVALID_ENUM) };
    }
    if ty == UNSIGNED_INT_24_8 {
        return Err(gl::INVALID_OPERATION);
    }
    match (format, ty) {
        (gl::STENCIL_INDEX, gl::BITMAP) => Ok(()),
        (gl::DEPTH_COMPONENT | gl::STENCIL_INDEX, t) if pixels::type_size(t).is_some() => Ok(()),
        _ => crate::texcalls::check_format_type(format, ty),
    }
}

impl<B: Backend> GlContext<B> {
    /// Whether the current framebuffer has a depth buffer and a stencil buffer.
    pub(crate) fn depth_stencil_buffers(&self) -> [bool; 2] {
        match self.render_target() {
            RenderTarget::Default => [true, self.backend.default_stencil_bits() > 0],
            RenderTarget::Fbo { depth: Some(_), aspects, .. } => aspects,
            RenderTarget::Fbo { .. } | RenderTarget::Paraboloid { .. } | RenderTarget::LayeredCube { .. } => [false; 2],
        }
    }

    /// Bits of the read framebuffer's depth buffer as GL stores them: 16 for a
    /// DEPTH_COMPONENT16 attachment (llvmpipe keeps it in 16 bits; ffvk's image has 24,
    /// reads are brought to 16), 32 for a DEPTH_COMPONENT32(F) one the backend keeps in 32
    /// (read as floats, [`Self::read_depth_floats`]), else 24.
    pub(crate) fn depth_buffer_bits(&self) -> u32 {
        let Some(Some(f)) = self.fbo.fbos.get(&self.fbo.read_bound) else { return 24 };
        if self.capture.is_some() {
            return 24;
        }
        let rb = f.depth_rb.and_then(|n| self.fbo.rbs.get(&n).copied().flatten()).map(|r| r.internal);
        let tex = f.depth_tex.and_then(|k| crate::depthtex::attached(self, k)).map(|r| r.0.internal);
        match rb.or(tex) {
            Some(gl::DEPTH_COMPONENT16) => 16,
            Some(i) if crate::depthtex::is_depth32(i as i32) && self.backend.depth32() => 32,
            Some(crate::depthtex::DEPTH32F_STENCIL8) if self.backend.depth32_stencil() => 32,
            _ => 24,
        }
    }

    /// The read framebuffer's depth values in `src` as floats in [0, 1]: a 32-bit depth
    /// buffer's at full precision, the others from their 24-bit values; None after a
    /// backend failure (recorded).
    pub(crate) fn read_depth_floats(&mut self, src: [i32; 4]) -> Option<Vec<f32>> {
        if self.depth_buffer_bits() == 32 {
            let v = self.read_aspect(src, DepthStencilAspect::DepthFloat)?;
            return Some(v.into_iter().map(|b| f32::from_bits(b).clamp(0.0, 1.0)).collect());
        }
        Some(self.read_aspect(src, DepthStencilAspect::Depth)?.into_iter().map(depth_float).collect())
    }

    /// Whether the buffers `format` (DEPTH_COMPONENT, STENCIL_INDEX, DEPTH_STENCIL or the
    /// glCopyPixels types DEPTH, STENCIL) needs exist in the current framebuffer.
    pub(crate) fn has_buffers_for(&self, format: GLenum) -> bool {
        let [d, s] = self.depth_stencil_buffers();
        match format {
            gl::DEPTH_COMPONENT | gl::DEPTH => d,
            gl::STENCIL_INDEX | gl::STENCIL => s,
            _ => d && s,
        }
    }

    /// Reads one aspect of `src` (inside the framebuffer); None after a backend failure
    /// (recorded).
    pub(crate) fn read_aspect(&mut self, src: [i32; 4], aspect: DepthStencilAspect) -> Option<Vec<u32>> {
        self.sync_read_target();
        let r = self.backend.read_depth_stencil(&mut self.list, src, aspect);
        self.list.reset();
        match r {
            Ok(v) => Some(v),
            Err(e) => {
                self.backend_result(Err(e));
                None
            }
        }
    }
}

/// A 24-bit depth value as the float GL's conversions start from (Mesa's scale).
pub(crate) fn depth_float(z: u32) -> f32 {
    (f64::from(z) / 16_777_215.0) as f32
}

/// A depth in [0, 1] as a 24-bit depth value.
pub(crate) fn depth_u24(d: f32) -> u32 {
    (f64::from(d.clamp(0.0, 1.0)) * 16_777_215.0) as u32
}

/// The stencil transfer of GL 2.1 §3.6.5 on 8-bit values as Mesa applies it to reads and
/// copies: shift, offset (wrapping at 8 bits), then the S_TO_S map when MAP_STENCIL is on.
pub(crate) fn stencil_transfer(p: &crate::pixelmap::PixelPath, s: u32) -> u32 {
    let [shift, offset] = p.mode.index;
    let mut v = s as u8;
    if shift > 0 {
        v = (u32::from(v) << shift.min(31)) as u8;
    } else if shift < 0 {
        v = (u32::from(v) >> (-shift).min(31)) as u8;
    }
    v = v.wrapping_add(offset as u8);
    if p.mode.map_stencil {
        let map = &p.maps[1];
        v = map[usize::from(v) & (map.len() - 1)].round() as i64 as u8;
    }
    u32::from(v)
}

/// Bytes per row and the bytes a packed `w`×`h` image of `bits`-bit pixels spans (BITMAP:
/// one bit each, the last byte counted when partly used) under `store`; None when it would
/// not fit the address space.
fn layout(store: &PixelStore, w: usize, h: usize, bits: usize) -> Option<(usize, usize)> {
    let row_bytes = crate::pixels::row_stride(store, w, bits)?;
    Some((row_bytes, crate::pixels::image_end_bits(store, w, h, bits)?.div_ceil(8)))
}

/// Bytes of a client depth/stencil image (the size glReadPixels writes, glDrawPixels reads).
pub(crate) fn client_size(store: &PixelStore, w: usize, h: usize, ty: GLenum) -> Option<usize> {
    if w == 0 || h == 0 {
        return Some(0);
    }
    let bits = if ty == gl::BITMAP { 1 } else { 8 * pixel_size(ty) };
    layout(store, w, h, bits).map(|l| l.1)
}

/// Bytes of one client depth/stencil pixel of `ty` (FLOAT_32_UNSIGNED_INT_24_8_REV: 8).
pub(crate) fn pixel_size(ty: GLenum) -> usize {
    if ty == crate::depthtex::FLOAT_32_UNSIGNED_INT_24_8_REV {
        8
    } else {
        pixels::type_size(ty).unwrap_or(4)
    }
}

/// Byte offset of pixel (x, y) of a client image of `ty` (not BITMAP).
pub(crate) fn offset_of(store: &PixelStore, w: usize, ty: GLenum) -> impl Fn(usize, usize) -> usize {
    let tsize = pixel_size(ty);
    let (row_bytes, _) = layout(store, w, 1, 8 * tsize).unwrap_or((0, 0));
    let (sr, sp) = (store.skip_rows.max(0) as usize, store.skip_pixels.max(0) as usize);
    move |x, y| (sr + y) * row_bytes + (sp + x) * tsize
}

/// What one packed value is.
enum Value {
    /// A depth in [0, 1] (after scale and bias), and for UNSIGNED_INT without transfer the
    /// exact 32-bit value (Mesa's path).
    Depth(f32, Option<u32>),
    /// A stencil index after the transfer.
    Stencil(u32),
    /// A packed DEPTH_STENCIL word.
    Packed(u32),
}

/// Mesa's float → integer conversions of `_mesa_pack_depth_span` (truncating, as its
/// FLOAT_TO_UBYTE/BYTE/SHORT/UINT/INT macros; UNSIGNED_SHORT rounds).
pub(crate) fn put_depth(dst: &mut [u8], ty: GLenum, d: f32, raw: Option<u32>) {
    match ty {
        gl::UNSIGNED_BYTE => dst[0] = (d * 255.0) as i32 as u8,
        gl::BYTE => dst[0] = (((255.0 * d) as i32 - 1) / 2) as i8 as u8,
        gl::UNSIGNED_SHORT => dst.copy_from_slice(&((d * 65535.0).round_ties_even() as u16).to_ne_bytes()),
        gl::SHORT => dst.copy_from_slice(&((((65535.0 * d) as i32 - 1) / 2) as i16).to_ne_bytes()),
        gl::UNSIGNED_INT => {
            let v = raw.unwrap_or((f64::from(d) * 4_294_967_295.0) as u32);
            dst.copy_from_slice(&v.to_ne_bytes())
        }
        gl::INT => dst.copy_from_slice(&((2_147_483_647.0 * f64::from(d)) as i32).to_ne_bytes()),
        _ => dst.copy_from_slice(&d.to_ne_bytes()),
    }
}

/// Mesa's stencil packing: integer types take the index (BYTE its low 7 bits), FLOAT its value.
fn put_stencil(dst: &mut [u8], ty: GLenum, s: u32) {
    match ty {
        gl::UNSIGNED_BYTE => dst[0] = s as u8,
        gl::BYTE => dst[0] = (s & 0x7F) as u8,
        gl::UNSIGNED_SHORT | gl::SHORT => dst.copy_from_slice(&(s as u16).to_ne_bytes()),
        gl::UNSIGNED_INT | gl::INT => dst.copy_from_slice(&s.to_ne_bytes()),
        _ => dst.copy_from_slice(&(s as f32).to_ne_bytes()),
    }
}

/// glReadPixels' format/type and buffer checks for DEPTH_COMPONENT, STENCIL_INDEX or
/// DEPTH_STENCIL, after the Begin/End, size and framebuffer checks of
/// `texcopy::read_checks`; false when one failed (recorded).
pub(crate) fn read_checks<B: Backend>(ctx: &mut GlContext<B>, format: GLenum, ty: GLenum) -> bool {
    if let Err(e) = check(format, ty) {
        ctx.set_error_why(e, format_args!("{}", crate::texcalls::format_type_reason(format, ty)));
        return false;
    }
    if !ctx.read_has_buffers_for(format) {
        ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("the read framebuffer has no buffer for {}", crate::debug::enum_label(format)),
        );
        return false;
    }
    true
}

/// glReadPixels of DEPTH_COMPONENT, STENCIL_INDEX or DEPTH_STENCIL, after
/// `texcopy::read_checks` passed.
pub(crate) fn read_pixels<B: Backend>(ctx: &mut GlContext<B>, rect: [i32; 4], format: GLenum, ty: GLenum) -> Vec<u8> {
    let [_, _, w, h] = rect;
    let (wu, hu) = (w as usize, h as usize);
    let store = ctx.textures.pack;
    let size = client_size(&store, wu, hu, ty).filter(|&n| n <= crate::alloc::MAX_CLIENT_BYTES);
    let Some(mut out) = size.and_then(crate::alloc::try_zeroed) else {
        ctx.set_error(gl::OUT_OF_MEMORY);
        return Vec::new();
    };
    // Pixels outside the framebuffer are left as they are (zero): GL leaves them undefined.
    let Some(((dx, dy), src)) = crate::texcopy::clip(ctx.read_size(), rect).filter(|_| !ctx.lost) else {
        return out;
    };
    let need_depth = format != gl::STENCIL_INDEX;
    let need_stencil = format != gl::DEPTH_COMPONENT;
    let bits = ctx.depth_buffer_bits();
    // A 32-bit depth buffer's DEPTH_COMPONENT values are read as floats (`floats`).
    let float_read = bits == 32 && format == gl::DEPTH_COMPONENT;
    let aspect = if float_read { DepthStencilAspect::DepthFloat } else { DepthStencilAspect::Depth };
    let depth = if need_depth { ctx.read_aspect(src, aspect) } else { Some(Vec::new()) };
    let stencil = if need_stencil { ctx.read_aspect(src, DepthStencilAspect::Stencil) } else { Some(Vec::new()) };
    let (Some(mut depth), Some(stencil)) = (depth, stencil) else { return out };
    let floats = float_read.then(|| std::mem::take(&mut depth));
    if bits == 16 {
        // The 16-bit value, widened back by bit replication: the float and UNSIGNED_INT
        // conversions below then give what a 16-bit buffer gives.
        depth.iter_mut().for_each(|z| {
            let z16 = (u64::from(*z) * 65_535 + 8_388_607) / 16_777_215;
            *z = (z16 as u32) << 8 | (z16 as u32) >> 8;
        });
    }
    let p = &ctx.raster.pixel;
    let scaled = p.mode.depth != [1.0, 0.0];
    let index_ops = p.mode.index != [0, 0] || p.mode.map_stencil;
    let sw = src[2] as usize;
    let value = |i: usize| match format {
        gl::DEPTH_COMPONENT if floats.is_some() => {
            let f = floats.as_ref().map_or(0.0, |v| f32::from_bits(v[i]).clamp(0.0, 1.0));
            Value::Depth(p.depth(f), None)
        }
        gl::DEPTH_COMPONENT => {
            let z = depth[i];
            let f = if bits == 16 { ((z >> 8) as f32) / 65_535.0 } else { depth_float(z) };
            // Mesa's exact UNSIGNED_INT path: the stored bits replicated to 32.
            let raw = if bits == 16 { (z >> 8) << 16 | (z >> 8) } else { (z << 8) | (z >> 16) };
            Value::Depth(p.depth(f), (!scaled).then_some(raw))
        }
        gl::STENCIL_INDEX => Value::Stencil(stencil_transfer(p, stencil[i])),
        // Mesa's exact path without transfer; else the depth through scale and bias.
        _ => {
            let z = if scaled { depth_u24(p.depth(depth_float(depth[i]))) } else { depth[i] };
            let s = if index_ops { stencil_transfer(p, stencil[i]) } else { stencil[i] };
            Value::Packed((z << 8) | (s & 0xFF))
        }
    };
    if ty == gl::BITMAP {
        let (row_bytes, _) = layout(&store, wu, hu, 1).unwrap_or((0, 0));
        let lsb = p.lsb_first[1];
        let (sr, sp) = (store.skip_rows.max(0) as usize, store.skip_pixels.max(0) as usize);
        for row in 0..src[3] as usize {
            for col in 0..sw {
                let Value::Stencil(s) = value(row * sw + col) else { continue };
                // Mesa starts each row at the byte of SKIP_PIXELS (its bit offset ignored).
                let bit = col + dx as usize;
                let at = (sr + row + dy as usize) * row_bytes + sp / 8 + bit / 8;
                let mask = if lsb { 1u8 << (bit % 8) } else { 0x80u8 >> (bit % 8) };
                if s != 0 {
                    if let Some(b) = out.get_mut(at) {
                        *b |= mask;
                    }
                }
            }
        }
        return out;
    }
    let tsize = pixels::type_size(ty).unwrap_or(4);
    let at = offset_of(&store, wu, ty);
    for row in 0..src[3] as usize {
        for col in 0..sw {
            let o = at(col + dx as usize, row + dy as usize);
            let Some(dst) = out.get_mut(o..o + tsize) else { continue };
            match value(row * sw + col) {
                Value::Depth(d, raw) => put_depth(dst, ty, d, raw),
                Value::Stencil(s) => put_stencil(dst, ty, s),
                Value::Packed(v) => dst.copy_from_slice(&v.to_ne_bytes()),
            }
        }
    }
    out
}
