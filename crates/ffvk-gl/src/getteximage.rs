//! glGetTexImage: a level image read back from the backend and packed into the client's
//! format and type (GL 2.1 §6.1.4), or into the bound PIXEL_PACK_BUFFER.
//!
//! The backend stores colour textures as RGBA8 with the base format already expanded
//! (`BaseFormat::expand`); the query maps each texel back through GL 2.1 table 6.1
//! (LUMINANCE → R = L, G = B = 0, A = 1; INTENSITY → R = I; ALPHA → 0, 0, 0, A), so the
//! pack step's LUMINANCE = R + G + B yields L. As Mesa does, a LUMINANCE or
//! LUMINANCE_ALPHA request of an RGB(A) image takes L from R alone.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pack::{self, PackLayout};
use crate::pixels::BaseFormat;
use crate::texture::{image_target, TexTarget, MAX_3D_LEVELS, MAX_LEVELS};
use crate::GLenum;

/// The object kind and face of a glGetTexImage target (a cube face, or any other bind
/// target; GL_TEXTURE_CUBE_MAP itself is not an image). None = INVALID_ENUM.
pub(crate) fn query_target(target: GLenum) -> Option<(TexTarget, usize)> {
    if let Some((TexTarget::CubeMap, f)) = image_target(target) {
        return Some((TexTarget::CubeMap, f));
    }
    match TexTarget::from_gl(target)? {
        TexTarget::CubeMap => None,
        t => Some((t, 0)),
    }
}

/// Levels a target can have (Mesa's `_mesa_max_texture_levels`).
pub(crate) fn max_levels(t: TexTarget) -> usize {
    match t {
        TexTarget::Tex3D => MAX_3D_LEVELS,
        TexTarget::Tex1D | TexTarget::Tex2D | TexTarget::CubeMap => MAX_LEVELS,
        // ARB_texture_rectangle: level 0 only.
        TexTarget::Rect => 1,
    }
}

/// What kind of values a client format asks for.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Color,
    Depth,
    Stencil,
    DepthStencil,
    Index,
}

/// Mesa's format/type check for a pack (INVALID_ENUM for unknown enums, INVALID_OPERATION
/// for a mismatched pair), and the kind of the format.
fn check_format_type(format: GLenum, ty: GLenum) -> Result<Kind, GLenum> {
    let kind = match format {
        gl::COLOR_INDEX => Kind::Index,
        gl::DEPTH_COMPONENT => Kind::Depth,
        gl::STENCIL_INDEX => Kind::Stencil,
        crate::depthtex::DEPTH_STENCIL => Kind::DepthStencil,
        f if crate::pixels::format_components(f).is_some() => Kind::Color,
        _ => return Err(gl::INVALID_ENUM),
    };
    // The two depth-stencil types: EXT_packed_depth_stencil's and ARB_depth_buffer_float's.
    let ds_type = crate::depthtex::is_ds_type(ty);
    if !crate::pixels::is_pixel_type(ty) && !ds_type {
        return Err(gl::INVALID_ENUM);
    }
    match kind {
        _ if ty == gl::BITMAP => (matches!(kind, Kind::Index | Kind::Stencil)).then_some(kind).ok_or(gl::INVALID_ENUM),
        Kind::DepthStencil if !ds_type => Err(gl::INVALID_ENUM),
        _ if ds_type && kind != Kind::DepthStencil => Err(gl::INVALID_OPERATION),
        Kind::Color => pack::check_packed_pair(format, ty).map(|_| kind),
        _ if pack::pixel_bytes(gl::RGBA, ty).is_some() && crate::pixels::type_size(ty).is_none() => {
            // Packed colour types carry no depth, stencil or index values.
            Err(gl::INVALID_OPERATION)
        }
        _ => Ok(kind),
    }
}

/// Table 6.1: the RGBA a texel of `base` returns, from its expanded RGBA8 (or RGBA16,
/// `one` = 65535) storage.
pub(crate) fn texel<T: Copy + Default>(base: BaseFormat, s: &[T], one: T) -> [T; 4] {
    let z = T::default();
    match base {
        BaseFormat::Alpha => [z, z, z, s[3]],
        BaseFormat::Luminance | BaseFormat::Intensity => [s[0], z, z, one],
        BaseFormat::LuminanceAlpha => [s[0], z, z, s[3]],
        BaseFormat::Red => [s[0], z, z, one],
        BaseFormat::Rg => [s[0], s[1], z, one],
        BaseFormat::Rgb => [s[0], s[1], s[2], one],
        BaseFormat::Rgba => [s[0], s[1], s[2], s[3]],
    }
}

/// glGetTexImage. With a PIXEL_PACK_BUFFER bound the image is written into it at
/// `offset` and nothing is returned; otherwise the packed client image is returned.
pub(crate) fn get_tex_image<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    level: i32,
    format: GLenum,
    ty: GLenum,
    offset: usize,
) -> Vec<u8> {
    if ctx.in_begin() {
        return Vec::new();
    }
    // Mesa's order: target, level, format/type, the image, format against the image,
    // then the pack buffer.
    let Some((t, face)) = query_target(target) else {
        ctx.set_error_why(gl::INVALID_ENUM, format_args!("target {target:#x} has no images to query"));
        return Vec::new();
    };
    if level < 0 || level as usize >= max_levels(t) {
        ctx.set_error(gl::INVALID_VALUE);
        return Vec::new();
    }
    let kind = match check_format_type(format, ty) {
        Ok(k) => k,
        Err(e) => {
            ctx.set_error(e);
            return Vec::new();
        }
    };
    let obj = crate::texcalls::active_object(ctx, t);
    let found = obj.and_then(|o| o.level(face, level as usize).copied().map(|l| (o.id, l)));
    // No image at that level: nothing is written, and GL records no error.
    let Some((_, lv)) = found else { return Vec::new() };
    let image_kind = match lv.internal as GLenum {
        i if crate::depthtex::has_stencil(i as i32) => Kind::DepthStencil,
        i if crate::depthtex::is_depth_internal(i as i32) => Kind::Depth,
        _ => Kind::Color,
    };
    let compatible = match kind {
        Kind::Color | Kind::Index => image_kind == Kind::Color,
        Kind::Depth => image_kind != Kind::Color,
        Kind::Stencil | Kind::DepthStencil => image_kind == Kind::DepthStencil,
    };
    if !compatible || kind == Kind::Index {
        ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("format {format:#x} does not match the texture's format"),
        );
        return Vec::new();
    }
    let (w, h, d) = (lv.width as usize, lv.height as usize, lv.depth.max(1) as usize);
    let l = layout(ctx);
    let pbo = ctx.buffers.pack;
    let bytes = if image_kind == Kind::Color {
        pack::image_bytes(&l, w, h, d, format, ty)
    } else {
        crate::readdepth::client_size(&ctx.textures.pack, w, h, ty)
    };
    if pbo != 0 {
        let size = ctx.buffers.data(pbo).map_or(0, <[u8]>::len);
        let fits = bytes.and_then(|n| n.checked_add(offset)).is_some_and(|end| end <= size);
        if !fits && bytes.is_some() {
            ctx.set_error_why(gl::INVALID_OPERATION, format_args!("the image does not fit the pixel pack buffer"));
            return Vec::new();
        }
        if ctx.buffers.is_mapped(pbo) {
            ctx.set_error_why(gl::INVALID_OPERATION, format_args!("the pixel pack buffer is mapped"));
            return Vec::new();
        }
    }
    if w == 0 || h == 0 || d == 0 {
        return Vec::new();
    }
    let Some(((id, lv), Some(bytes))) = found.map(|f| (f, bytes)) else { return Vec::new() };
    // PACK_SWAP_BYTES reverses each element's bytes of what is written (GL 2.1 §4.3.2).
    let swap = ctx.raster.pixel.swap_bytes[1];
    if image_kind != Kind::Color {
        let Some(mut out) = crate::depthget::pack(ctx, (id, level as u32, face), &lv, format, ty) else {
            ctx.set_error(gl::OUT_OF_MEMORY);
            return Vec::new();
        };
        crate::packed::swap_in_place(swap, &mut out, ty);
        if pbo == 0 {
            return out;
        }
        if let Some(dst) = ctx.buffers.data_mut(pbo).and_then(|s| s.get_mut(offset..offset + out.len())) {
            dst.copy_from_slice(&out);
        }
        return Vec::new();
    }
    let Some(mut texels) = read_texels(ctx, id, lv.base, level as u32, face, (w, h, d)) else { return Vec::new() };
    // Mesa: L of a LUMINANCE(_ALPHA) query is R alone, not R + G + B.
    if matches!(format, gl::LUMINANCE | gl::LUMINANCE_ALPHA) {
        match &mut texels {
            Texels::Narrow(t) => t.iter_mut().for_each(|[_, g, b, _]| (*g, *b) = (0, 0)),
            Texels::Wide(t) => t.iter_mut().for_each(|[_, g, b, _]| (*g, *b) = (0, 0)),
        }
    }
    let pack_into = |out: &mut [u8]| match &texels {
        Texels::Narrow(t) => pack::pack_rgba(out, &l, (w, h, d), format, ty, t),
        Texels::Wide(t) => crate::wide::pack(out, &l, (w, h, d), format, ty, t, lv.internal),
    };
    if pbo != 0 {
        let Some(store) = ctx.buffers.data_mut(pbo) else { return Vec::new() };
        pack_into(&mut store[offset..]);
        crate::packed::swap_in_place(swap, &mut store[offset..offset + bytes], ty);
        return Vec::new();
    }
    let Some(mut out) = crate::alloc::try_zeroed(bytes).filter(|_| bytes <= crate::alloc::MAX_CLIENT_BYTES) else {
        ctx.set_error(gl::OUT_OF_MEMORY);
        return Vec::new();
    };
    pack_into(&mut out);
    crate::packed::swap_in_place(swap, &mut out, ty);
    out
}

/// A level's texels as glGetTexImage sees them: 8 or 16 bits a component (`wide.rs`).
enum Texels {
    Narrow(Vec<[u8; 4]>),
    Wide(Vec<[u16; 4]>),
}

/// The context's PACK_* state.
fn layout<B: Backend>(ctx: &GlContext<B>) -> PackLayout {
    let (p, i) = (&ctx.textures.pack, &ctx.textures.images);
    PackLayout {
        alignment: p.alignment,
        row_length: p.row_length,
        skip_rows: p.skip_rows,
        skip_pixels: p.skip_pixels,
        image_height: i.pack_image_height,
        skip_images: i.pack_skip_images,
    }
}

/// The level's texels through table 6.1, slice by slice (a 3D level's z slices, or the
/// one face); None after a backend failure (recorded).
fn read_texels<B: Backend>(
    ctx: &mut GlContext<B>,
    id: u64,
    base: BaseFormat,
    level: u32,
    face: usize,
    (w, h, d): (usize, usize, usize),
) -> Option<Texels> {
    let mut texels = Vec::new();
    let mut wide = Vec::new();
    if texels.try_reserve(w * h * d).is_err() {
        ctx.set_error(gl::OUT_OF_MEMORY);
        return None;
    }
    ctx.sync_target();
    for z in 0..d {
        let layer = if d > 1 { z as u32 } else { face as u32 };
        let px = if ctx.lost {
            None
        } else {
            match ctx.backend.read_texture(&mut ctx.list, id, level, layer, (w as u32, h as u32)) {
                Ok(px) => px,
                Err(e) => {
                    ctx.list.reset();
                    ctx.backend_result(Err(e));
                    return None;
                }
            }
        };
        ctx.list.reset();
        let px = px.unwrap_or_else(|| {
            ctx.report(format_args!("glGetTexImage: the backend holds no colour image for the level; zeros returned"));
            vec![0; w * h * 4]
        });
        if px.len() == w * h * crate::wide::TEXEL_BYTES {
            // A 16-bit chain: its texels at full precision (the texels wide.rs stored).
            let words = px.chunks_exact(8).map(|c| [0, 1, 2, 3].map(|i| u16::from_le_bytes([c[2 * i], c[2 * i + 1]])));
            wide.extend(words.map(|s| texel(base, &s, u16::MAX)));
        } else {
            texels.extend(px.chunks_exact(4).take(w * h).map(|s| texel(base, s, 255)));
        }
    }
    // A chain is stored at one width, so its slices are all narrow or all wide.
    Some(if wide.is_empty() { Texels::Narrow(texels) } else { Texels::Wide(wide) })
}
