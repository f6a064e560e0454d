//! GL 1.2 3D textures: glTexImage3D (and PROXY_TEXTURE_3D), glTexSubImage3D,
//! glCopyTexSubImage3D, the image pixel-store state (IMAGE_HEIGHT, SKIP_IMAGES) and its
//! glGet values. A 3D texture is one face whose levels carry a depth; the backend holds a
//! VK_IMAGE_TYPE_3D image and receives the image slice by slice (`Cmd::TexUpload`'s and
//! `Cmd::CopyTex`'s `face` is the z slice). Binding, parameters, mip-maps and the enable
//! go through the common texture paths with [`TexTarget::Tex3D`].

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::{self, BaseFormat, PixelStore};
use crate::texcalls::{active_object, auto_mipmap, check_format_type, define_level, format_type_reason};
use crate::texture::{Level, TexTarget, MAX_3D_LEVELS, MAX_3D_TEXTURE_SIZE};
use crate::GLenum;

/// Backend id of the default 3D texture object (apart from the counter's ids).
pub const DEFAULT_ID: u64 = 1 << 62;

/// The pixel-store values only 3D images use (GL 2.1 table 6.39/6.40).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ImageStore {
    /// GL_UNPACK_IMAGE_HEIGHT (0 = the image's height).
    pub unpack_image_height: i32,
    /// GL_UNPACK_SKIP_IMAGES.
    pub unpack_skip_images: i32,
    /// GL_PACK_IMAGE_HEIGHT.
    pub pack_image_height: i32,
    /// GL_PACK_SKIP_IMAGES.
    pub pack_skip_images: i32,
}

/// A compiled glTexImage3D / glTexSubImage3D / glCopyTexSubImage3D (pixels and unpack
/// state of compile time, as for the 2D calls).
#[derive(Clone, Debug)]
pub(crate) enum Tex3DOp {
    Image {
        target: GLenum,
        level: i32,
        internal: i32,
        size: (i32, i32, i32),
        border: i32,
        format: GLenum,
        ty: GLenum,
        pixels: Option<Vec<u8>>,
        unpack: PixelStore,
        images: ImageStore,
    },
    SubImage {
        target: GLenum,
        level: i32,
        offset: (i32, i32, i32),
        size: (i32, i32, i32),
        format: GLenum,
        ty: GLenum,
        pixels: Vec<u8>,
        unpack: PixelStore,
        images: ImageStore,
    },
    CopySub {
        target: GLenum,
        level: i32,
        offset: (i32, i32, i32),
        rect: [i32; 4],
    },
}

/// Runs a compiled 3D call with its compile-time unpack state (its image already in the
/// host's byte order: swapping off).
pub(crate) fn replay<B: Backend>(ctx: &mut GlContext<B>, op: &Tex3DOp) {
    let (saved, saved_images) = (ctx.textures.unpack, ctx.textures.images);
    let saved_swap = std::mem::replace(&mut ctx.raster.pixel.swap_bytes[0], false);
    match op {
        Tex3DOp::Image { target, level, internal, size, border, format, ty, pixels, unpack, images } => {
            (ctx.textures.unpack, ctx.textures.images) = (*unpack, *images);
            tex_image_3d(ctx, *target, *level, *internal, *size, *border, *format, *ty, pixels.as_deref());
        }
        Tex3DOp::SubImage { target, level, offset, size, format, ty, pixels, unpack, images } => {
            (ctx.textures.unpack, ctx.textures.images) = (*unpack, *images);
            tex_sub_image_3d(ctx, *target, *level, *offset, *size, *format, *ty, pixels);
        }
        Tex3DOp::CopySub { target, level, offset, rect } => copy_tex_sub_image_3d(ctx, *target, *level, *offset, *rect),
    }
    (ctx.textures.unpack, ctx.textures.images) = (saved, saved_images);
    ctx.raster.pixel.swap_bytes[0] = saved_swap;
}

/// glPixelStore of the four image values; false = not one of them.
pub(crate) fn pixel_store<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum, param: i32) -> bool {
    let s = &mut ctx.textures.images;
    let slot = match pname {
        gl::UNPACK_IMAGE_HEIGHT => &mut s.unpack_image_height,
        gl::UNPACK_SKIP_IMAGES => &mut s.unpack_skip_images,
        gl::PACK_IMAGE_HEIGHT => &mut s.pack_image_height,
        gl::PACK_SKIP_IMAGES => &mut s.pack_skip_images,
        _ => return false,
    };
    if param < 0 {
        ctx.set_error(gl::INVALID_VALUE);
    } else {
        *slot = param;
    }
    true
}

/// glGet of the 3D values; None = not one of them.
pub(crate) fn get<B: Backend>(ctx: &GlContext<B>, pname: GLenum) -> Option<Vec<f32>> {
    let t = &ctx.textures;
    let v = match pname {
        gl::TEXTURE_BINDING_3D => crate::imageunits::binding(t, t.active, TexTarget::Tex3D) as f32,
        gl::MAX_3D_TEXTURE_SIZE => MAX_3D_TEXTURE_SIZE as f32,
        gl::UNPACK_IMAGE_HEIGHT => t.images.unpack_image_height as f32,
        gl::UNPACK_SKIP_IMAGES => t.images.unpack_skip_images as f32,
        gl::PACK_IMAGE_HEIGHT => t.images.pack_image_height as f32,
        gl::PACK_SKIP_IMAGES => t.images.pack_skip_images as f32,
        _ => return None,
    };
    Some(vec![v])
}

/// Bytes of a full 3D chain as llvmpipe lays it out: each slice as a 2D level (4-byte
/// texels, rows padded to 16 bytes, heights to 4 rows), depth halving with the levels.
fn chain_bytes_3d(mut w: u64, mut h: u64, mut d: u64) -> u64 {
    let mut total = 0u64;
    loop {
        let slice = (w * 4).div_ceil(16) * 16 * h.div_ceil(4) * 4;
        total = total.saturating_add(slice.saturating_mul(d));
        if w <= 1 && h <= 1 && d <= 1 {
            return total;
        }
        (w, h, d) = ((w / 2).max(1), (h / 2).max(1), (d / 2).max(1));
    }
}

/// Whether the backend can hold the chain a 3D level implies (the image is anchored at
/// level 0, so a small image at a high level implies a huge level 0). When it cannot, the
/// level is stored (queries see it) but has no storage: reported once, sampled as absent.
pub(crate) fn chain_allocatable<B: Backend>(ctx: &mut GlContext<B>, level: usize, (w, h, d): (u32, u32, u32)) -> bool {
    let ok = chain_bytes_3d(w.into(), h.into(), d.into()) <= crate::proxy::MAX_IMAGE_BYTES;
    if !ok {
        ctx.report(format_args!(
            "glTexImage3D: level {level} implies a {w}x{h}x{d} level 0, too large for ffvk's one-image chain; \
             the texture has no storage until its level 0 is defined"
        ));
    }
    ok
}

/// Whether a level's size and border are legal (Mesa's `_mesa_legal_texture_dimensions`
/// for 3D, without borders: ffvk stores none).
fn legal_size(level: i32, (w, h, d): (i32, i32, i32), border: i32) -> bool {
    let max = MAX_3D_TEXTURE_SIZE >> level;
    border == 0 && [w, h, d].iter().all(|&v| (0..=max).contains(&v))
}

/// The source offset of slice `z` in a client 3D image, and the bytes the whole image
/// needs; None = does not fit the address space.
fn slice_layout(
    store: &PixelStore,
    images: &ImageStore,
    (w, h, d): (usize, usize, usize),
    format: GLenum,
    ty: GLenum,
) -> Option<(usize, usize)> {
    let px = pixels::pixel_bytes(format, ty)?;
    let row_bytes = pixels::row_stride(store, w, 8 * px)?;
    let rows = if images.unpack_image_height > 0 { images.unpack_image_height as usize } else { h };
    let stride = row_bytes.checked_mul(rows)?;
    let skip = usize::try_from(images.unpack_skip_images.max(0)).ok()?;
    let last = stride.checked_mul(skip.checked_add(d.checked_sub(1)?)?)?;
    let need = last.checked_add(pixels::image_size(store, w, h, format, ty)?)?;
    Some((stride, need))
}

/// Converts a client 3D image into one RGBA8 storage slice per z (after SKIP_IMAGES).
#[allow(clippy::too_many_arguments)]
fn unpack_slices<B: Backend>(
    ctx: &mut GlContext<B>,
    (w, h, d): (i32, i32, i32),
    format: GLenum,
    ty: GLenum,
    data: &[u8],
    base: BaseFormat,
) -> Option<Vec<Vec<u8>>> {
    let (wu, hu, du) = (w as usize, h as usize, d as usize);
    if wu == 0 || hu == 0 || du == 0 {
        return Some(Vec::new());
    }
    let (unpack, images) = (ctx.textures.unpack, ctx.textures.images);
    let Some((stride, need)) = slice_layout(&unpack, &images, (wu, hu, du), format, ty) else {
        ctx.set_error(gl::OUT_OF_MEMORY);
        return None;
    };
    if data.len() < need {
        // Real GL would read past the client's buffer; refuse instead.
        let n = data.len();
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("pixel slice has {n} bytes, {need} needed"));
        return None;
    }
    // UNPACK_SWAP_BYTES reverses each element's bytes, as for 1D and 2D images.
    let swapped = crate::packed::swapped(ctx.raster.pixel.swap_bytes[0], data, ty);
    let data = swapped.as_deref().unwrap_or(data);
    let skip = images.unpack_skip_images.max(0) as usize;
    // The pixel transfer (scale, bias, colour maps, GL_ARB_imaging's stages) applies to 3D
    // images as to 2D ones, slice by slice; a sink stores nothing.
    let mut slices = Vec::with_capacity(du);
    for z in 0..du {
        let slice = &data[(skip + z) * stride..];
        let Some(s) = crate::imaging::pipeline::unpack_to_storage(ctx, &unpack, wu, hu, format, ty, slice, base) else {
            return Some(Vec::new());
        };
        slices.push(s);
    }
    Some(slices)
}

/// glTexImage3D (target TEXTURE_3D or PROXY_TEXTURE_3D).
#[allow(clippy::too_many_arguments)]
pub(crate) fn tex_image_3d<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    level: i32,
    internal: i32,
    size: (i32, i32, i32),
    border: i32,
    format: GLenum,
    ty: GLenum,
    pixels: Option<&[u8]>,
) {
    let proxy = target == gl::PROXY_TEXTURE_3D;
    let (unpack, images, swap) = (ctx.textures.unpack, ctx.textures.images, ctx.raster.pixel.swap_bytes[0]);
    // Proxy requests execute immediately, also while compiling (GL 2.1 §5.4).
    if !proxy
        && ctx.record(|| {
            let pixels = pixels.map(|p| crate::packed::host_order(swap, p, ty));
            let op = Tex3DOp::Image { target, level, internal, size, border, format, ty, pixels, unpack, images };
            crate::lists::ListOp::Tex3D(Box::new(op))
        })
    {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if target != gl::TEXTURE_3D && !proxy {
        return ctx.set_error_why(gl::INVALID_ENUM, format_args!("glTexImage3D target must be GL_TEXTURE_3D"));
    }
    let (w, h, d) = size;
    if level < 0 || level as usize >= MAX_3D_LEVELS || !(0..=1).contains(&border) || w < 0 || h < 0 || d < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if crate::depthtex::takes(internal, format, ty) {
        // Mesa: depth and depth-stencil formats and data have no 3D images.
        let e = crate::depthtex::check_format(internal, format, ty).err().unwrap_or(gl::INVALID_OPERATION);
        return ctx.set_error_why(e, format_args!("depth formats have no 3D images"));
    }
    if let Err(e) = check_format_type(format, ty) {
        return ctx.set_error_why(e, format_args!("{}", format_type_reason(format, ty)));
    }
    let Some(base) = BaseFormat::from_internal(internal) else {
        // Mesa: depth and stencil formats are known but not for a 3D target.
        let depth = matches!(
            internal as u32,
            gl::DEPTH_COMPONENT
                | gl::DEPTH_COMPONENT16
                | gl::DEPTH_COMPONENT24
                | gl::DEPTH_COMPONENT32
                | gl::DEPTH24_STENCIL8
                | gl::STENCIL_INDEX
        );
        return ctx.set_error(if depth { gl::INVALID_OPERATION } else { gl::INVALID_VALUE });
    };
    let legal = legal_size(level, size, border);
    let fits = chain_bytes_3d(w.max(0) as u64, h.max(0) as u64, d.max(0) as u64) <= crate::proxy::MAX_IMAGE_BYTES;
    let lvl = Level { width: w as u32, height: h as u32, depth: d as u32, base, internal };
    if proxy {
        ctx.textures.proxy[crate::proxy::PROXY_3D][level as usize] = (legal && fits).then_some(lvl);
        return;
    }
    if !legal {
        let why = if border != 0 { "border 1 is not supported (only 0)".to_string() } else { too_big(level, size) };
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("{why}"));
    }
    if !fits {
        return ctx.set_error_why(gl::OUT_OF_MEMORY, format_args!("{w}x{h}x{d} 3D image too large"));
    }
    let slices = match pixels {
        Some(p) => match unpack_slices(ctx, size, format, ty, p, base) {
            Some(s) => Some(s),
            None => return,
        },
        None => None,
    };
    let lvl = (w > 0 && h > 0 && d > 0).then_some(lvl);
    let Some(id) = define_level(ctx, TexTarget::Tex3D, 0, level as usize, lvl) else { return };
    if lvl.is_some() {
        for (z, data) in slices.into_iter().flatten().enumerate() {
            let (face, level, offset, size) = (z as u32, level as u32, (0, 0), (w as u32, h as u32));
            ctx.list.cmds.push(Cmd::TexUpload { id, face, level, offset, size, data });
        }
    }
    auto_mipmap(ctx, TexTarget::Tex3D, level as usize);
}

fn too_big(level: i32, (w, h, d): (i32, i32, i32)) -> String {
    let max = MAX_3D_TEXTURE_SIZE >> level;
    format!("{w}x{h}x{d} at level {level} exceeds GL_MAX_3D_TEXTURE_SIZE {MAX_3D_TEXTURE_SIZE} (largest here: {max})")
}

/// The level image of the active unit's 3D texture for a sub-image call: checks target and
/// level; records the error and returns None when they are wrong.
fn sub_target<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, level: i32) -> Option<(u64, Level)> {
    if target != gl::TEXTURE_3D {
        ctx.set_error_why(gl::INVALID_ENUM, format_args!("the target must be GL_TEXTURE_3D"));
        return None;
    }
    if level < 0 || level as usize >= MAX_3D_LEVELS {
        ctx.set_error(gl::INVALID_VALUE);
        return None;
    }
    let found = active_object(ctx, TexTarget::Tex3D).and_then(|o| Some((o.id, *o.level(0, level as usize)?)));
    if found.is_none() {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("level {level} of the 3D texture is not defined"));
    }
    found
}

fn inside(l: &Level, (x, y, z): (i32, i32, i32), (w, h, d): (i32, i32, i32)) -> bool {
    let fits = |o: i32, n: i32, size: u32| o >= 0 && n >= 0 && i64::from(o) + i64::from(n) <= i64::from(size);
    fits(x, w, l.width) && fits(y, h, l.height) && fits(z, d, l.depth)
}

/// glTexSubImage3D.
#[allow(clippy::too_many_arguments)]
pub(crate) fn tex_sub_image_3d<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    level: i32,
    offset: (i32, i32, i32),
    size: (i32, i32, i32),
    format: GLenum,
    ty: GLenum,
    pixels: &[u8],
) {
    let (unpack, images, swap) = (ctx.textures.unpack, ctx.textures.images, ctx.raster.pixel.swap_bytes[0]);
    if ctx.record(|| {
        let pixels = crate::packed::host_order(swap, pixels, ty);
        let op = Tex3DOp::SubImage { target, level, offset, size, format, ty, pixels, unpack, images };
        crate::lists::ListOp::Tex3D(Box::new(op))
    }) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let (w, h, d) = size;
    if target == gl::TEXTURE_3D && (w < 0 || h < 0 || d < 0) {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let Some((id, l)) = sub_target(ctx, target, level) else { return };
    if let Err(e) = check_format_type(format, ty) {
        return ctx.set_error_why(e, format_args!("{}", format_type_reason(format, ty)));
    }
    if !inside(&l, offset, size) {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let Some(slices) = unpack_slices(ctx, size, format, ty, pixels, l.base) else { return };
    for (z, data) in slices.into_iter().enumerate() {
        let face = (offset.2 as usize + z) as u32;
        let (o, s) = ((offset.0 as u32, offset.1 as u32), (w as u32, h as u32));
        ctx.list.cmds.push(Cmd::TexUpload { id, face, level: level as u32, offset: o, size: s, data });
    }
    auto_mipmap(ctx, TexTarget::Tex3D, level as usize);
}

/// glCopyTexSubImage3D: a framebuffer rectangle into slice `zoffset` of a level.
pub(crate) fn copy_tex_sub_image_3d<B: Backend>(
    ctx: &mut GlContext<B>,
    target: GLenum,
    level: i32,
    offset: (i32, i32, i32),
    rect: [i32; 4],
) {
    if ctx.record(|| crate::lists::ListOp::Tex3D(Box::new(Tex3DOp::CopySub { target, level, offset, rect }))) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if target != gl::TEXTURE_3D {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    // Mesa checks the read framebuffer right after the target.
    if !ctx.read_framebuffer_complete() {
        return;
    }
    let Some((id, l)) = sub_target(ctx, target, level) else { return };
    if !ctx.reads_color() {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    let [_, _, w, h] = rect;
    if !inside(&l, offset, (w, h, 1)) {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    ctx.sync_read_target();
    let fb = ctx.read_size();
    if let Some(((dx, dy), src)) = crate::texcopy::clip(fb, rect) {
        let at = (offset.0 as u32 + dx, offset.1 as u32 + dy);
        let (face, level) = (offset.2 as u32, level as u32);
        ctx.list.cmds.push(Cmd::CopyTex { id, face, level, offset: at, src, base: l.base });
    }
    auto_mipmap(ctx, TexTarget::Tex3D, level as usize);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chain_bytes_match_llvmpipe_layout() {
        // 4x4x4: 64 texels of 16-byte rows in 4-row blocks, then 2x2x2 and 1x1x1.
        assert_eq!(chain_bytes_3d(4, 4, 4), 16 * 4 * 4 + 16 * 4 * 2 + 16 * 4);
        assert!(chain_bytes_3d(512, 512, 512) <= crate::proxy::MAX_IMAGE_BYTES);
        assert!(chain_bytes_3d(1024, 1024, 1024) > crate::proxy::MAX_IMAGE_BYTES);
    }

    #[test]
    fn slices_follow_image_height_and_skip_images() {
        let store = PixelStore { alignment: 1, ..PixelStore::default() };
        let images = ImageStore { unpack_image_height: 3, unpack_skip_images: 1, ..ImageStore::default() };
        let (stride, need) = slice_layout(&store, &images, (2, 2, 2), gl::RGBA, gl::UNSIGNED_BYTE).unwrap();
        assert_eq!(stride, 2 * 4 * 3);
        assert_eq!(need, stride * 2 + 2 * 2 * 4);
    }
}
