//! glGetTexImage of a depth texture's level (DEPTH_COMPONENT of every type, DEPTH_STENCIL
//! of UNSIGNED_INT_24_8 and FLOAT_32_UNSIGNED_INT_24_8_REV): the backend reads the depth
//! aspect of the texture's depth-stencil chain at its precision (`Backend::read_texture`
//! gives f32 values for it) and, for DEPTH_STENCIL, its stencil aspect
//! (`Backend::read_texture_stencil`), packed as
//! glReadPixels packs depth (`readdepth.rs`, Mesa's `_mesa_pack_depth_span`), with
//! DEPTH_SCALE/BIAS and the PACK_* layout.

use crate::cmd::CommandList;
use crate::context::{Backend, BackendError, GlContext};
use crate::texture::Level;
use crate::GLenum;

/// What `read` gives back after everything recorded (`Some(vec![])` where the backend
/// holds no such image or the context is lost), None after a backend failure.
fn read_after_recorded<B: Backend>(
    ctx: &mut GlContext<B>,
    read: impl FnOnce(&mut B, &mut CommandList) -> Result<Option<Vec<u8>>, BackendError>,
) -> Option<Vec<u8>> {
    ctx.sync_target();
    let px = if ctx.lost {
        None
    } else {
        match read(&mut ctx.backend, &mut ctx.list) {
            Ok(px) => px,
            Err(e) => {
                ctx.list.reset();
                ctx.backend_result(Err(e));
                return None;
            }
        }
    };
    ctx.list.reset();
    Some(px.unwrap_or_default())
}

/// The level's depth values (after everything recorded), None after a backend failure.
fn read_depth<B: Backend>(
    ctx: &mut GlContext<B>,
    id: u64,
    level: u32,
    face: usize,
    (w, h): (usize, usize),
) -> Option<Vec<f32>> {
    let size = (w as u32, h as u32);
    let px = read_after_recorded(ctx, |b, list| b.read_texture(list, id, level, face as u32, size))?;
    let mut d: Vec<f32> = px.chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    d.resize(w * h, 0.0);
    Some(d)
}

/// The level's stencil indices (after everything recorded); zeros where the backend keeps
/// none, None after a backend failure.
fn read_stencil<B: Backend>(
    ctx: &mut GlContext<B>,
    id: u64,
    level: u32,
    face: usize,
    (w, h): (usize, usize),
) -> Option<Vec<u8>> {
    let size = (w as u32, h as u32);
    let mut s = read_after_recorded(ctx, |b, list| b.read_texture_stencil(list, id, level, face as u32, size))?;
    s.resize(w * h, 0);
    Some(s)
}

/// Packs level `lv` (face `face`) of texture `id` as `format`/`ty` into `out` (the client
/// image or the pack buffer's bytes from the offset), after `getteximage`'s checks.
#[allow(clippy::too_many_arguments)]
pub(crate) fn pack<B: Backend>(
    ctx: &mut GlContext<B>,
    (id, level, face): (u64, u32, usize),
    lv: &Level,
    format: GLenum,
    ty: GLenum,
) -> Option<Vec<u8>> {
    let (w, h) = (lv.width as usize, lv.height as usize);
    let store = ctx.textures.pack;
    let size = crate::readdepth::client_size(&store, w, h, ty)?;
    let mut out = crate::alloc::try_zeroed(size).filter(|_| size <= crate::alloc::MAX_CLIENT_BYTES)?;
    let depth = read_depth(ctx, id, level, face, (w, h))?;
    let stencil =
        if format == crate::depthtex::DEPTH_STENCIL { read_stencil(ctx, id, level, face, (w, h))? } else { Vec::new() };
    // llvmpipe keeps DEPTH_COMPONENT16 textures in 16 bits: values come back at that
    // precision; DEPTH_COMPONENT32(F) at the float the chain holds; the rest at ffvk's 24
    // (`depthtex::depth_bits`).
    let bits = crate::depthtex::depth_bits(lv.internal, (ctx.backend.depth32(), ctx.backend.depth32_stencil()));
    let p = &ctx.raster.pixel;
    let scaled = p.mode.depth != [1.0, 0.0];
    let tsize = crate::readdepth::pixel_size(ty);
    let at = crate::readdepth::offset_of(&store, w, ty);
    for y in 0..h {
        for x in 0..w {
            let d = depth[y * w + x].clamp(0.0, 1.0);
            let o = at(x, y);
            let Some(dst) = out.get_mut(o..o + tsize) else { continue };
            let s = u32::from(stencil.get(y * w + x).copied().unwrap_or(0));
            if ty == crate::depthtex::FLOAT_32_UNSIGNED_INT_24_8_REV {
                dst[..4].copy_from_slice(&p.depth(d).to_ne_bytes());
                dst[4..].copy_from_slice(&s.to_ne_bytes());
                continue;
            }
            if format == crate::depthtex::DEPTH_STENCIL {
                // Without transfer the stored 24-bit value itself (Mesa copies the words).
                let z = if scaled {
                    crate::readdepth::depth_u24(p.depth(d))
                } else {
                    (f64::from(d) * 16_777_215.0).round() as u32
                };
                dst.copy_from_slice(&(z << 8 | s).to_ne_bytes());
                continue;
            }
            let (f, raw) = if bits == 32 {
                // A 32-bit float chain: the value itself (UNSIGNED_INT by Mesa's conversion).
                (d, None)
            } else if bits == 16 {
                let z = (f64::from(d) * 65_535.0).round() as u32;
                (z as f32 / 65_535.0, Some(z << 16 | z))
            } else {
                let z = (f64::from(d) * 16_777_215.0).round() as u32;
                (crate::readdepth::depth_float(z), Some((z << 8) | (z >> 16)))
            };
            crate::readdepth::put_depth(dst, ty, p.depth(f), raw.filter(|_| !scaled));
        }
    }
    Some(out)
}
