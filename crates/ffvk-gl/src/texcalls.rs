//! Texture objects and image specification: glGen/Delete/BindTexture, glTexImage2D,
//! glTexSubImage2D, glPixelStorei, glGenerateMipmap and GENERATE_MIPMAP.

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::{self, BaseFormat};
use crate::texture::{
    image_target_any, image_target_of, Level, TexTarget, TextureObject, MAX_LEVELS, MAX_TEXTURE_SIZE,
};
use crate::GLenum;

/// glGenTextures.
pub(crate) fn gen_textures<B: Backend>(ctx: &mut GlContext<B>, n: i32) -> Vec<u32> {
    if ctx.in_begin() {
        return Vec::new();
    }
    if n < 0 {
        ctx.set_error(gl::INVALID_VALUE);
        return Vec::new();
    }
    let n = n as usize;
    // The cap is checked before anything is reserved.
    let names = crate::alloc::room_for(ctx.textures.objects.len(), n)
        .then(|| crate::alloc::try_with_capacity(n, crate::alloc::MAX_NAMES))
        .flatten()
        .filter(|_| ctx.textures.objects.try_reserve(n).is_ok());
    let Some(mut names) = names else {
        ctx.set_error(gl::OUT_OF_MEMORY);
        return Vec::new();
    };
    while names.len() < n {
        let name = ctx.textures.next_name;
        ctx.textures.next_name = ctx.textures.next_name.wrapping_add(1).max(1);
        if ctx.textures.objects.contains_key(&name) {
            continue;
        }
        // Generated names are reserved but have no kind until first bound.
        let id = ctx.textures.next_id;
        ctx.textures.next_id += 1;
        ctx.textures.objects.insert(name, TextureObject::new(id));
        names.push(name);
    }
    names
}

/// glDeleteTextures: bindings revert to the default object; the backend frees the image
/// once in-flight frames are done with it.
pub(crate) fn delete_textures<B: Backend>(ctx: &mut GlContext<B>, names: &[u32]) {
    if ctx.in_begin() {
        return;
    }
    for &name in names {
        if name == 0 {
            continue;
        }
        let Some(obj) = ctx.textures.objects.remove(&name) else { continue };
        crate::fbo::detach_texture(ctx, name);
        ctx.textures.extra.unbind_texture(name);
        for u in ctx.textures.units.iter_mut() {
            if u.bound_1d == name {
                u.bound_1d = 0;
            }
            if u.bound_2d == name {
                u.bound_2d = 0;
            }
            if u.bound_cube == name {
                u.bound_cube = 0;
            }
            if u.bound_3d == name {
                u.bound_3d = 0;
            }
            if u.bound_rect == name {
                u.bound_rect = 0;
            }
        }
        ctx.list.cmds.push(Cmd::DeleteTexture { id: obj.id });
    }
    ctx.dirty();
}

/// glBindTexture.
pub(crate) fn bind_texture<B: Backend>(ctx: &mut GlContext<B>, target: GLenum, name: u32) {
    if ctx.record(|| crate::lists::ListOp::BindTexture(target, name)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Some(t) = TexTarget::from_gl(target) else {
        return ctx.set_error_why(gl::INVALID_ENUM, format_args!("target {} is not a texture target", label(target)));
    };
    if name != 0 {
        let id = ctx.textures.next_id;
        let obj = ctx.textures.objects.entry(name).or_insert_with(|| TextureObject::new(id));
        if obj.id == id {
            ctx.textures.next_id += 1;
        }
        match obj.target {
            Some(k) if k != t => {
                return ctx
                    .set_error_why(gl::INVALID_OPERATION, format_args!("texture {name} is a {k:?} texture, not {t:?}"))
            }
            _ => obj.set_target(t),
        }
    }
    let unit = ctx.textures.active;
    crate::imageunits::set_binding(&mut ctx.textures, unit, t, name);
    // Only the fixed-function units are drawn with.
    if unit < crate::imageunits::FIXED_UNITS {
        ctx.dirty();
    }
}

/// The object bound to `t` on the active unit (mutable).
pub(crate) fn active_object<B: Backend>(ctx: &mut GlContext<B>, t: TexTarget) -> Option<&mut TextureObject> {
    let name = bound_name(ctx, t);
    let tex = &mut ctx.textures;
    match t {
        TexTarget::Tex1D if name == 0 => tex.default_1d.as_mut(),
        TexTarget::CubeMap if name == 0 => tex.default_cube.as_mut(),
        TexTarget::Tex3D if name == 0 => tex.default_3d.as_mut(),
        TexTarget::Rect if name == 0 => tex.default_rect.as_mut(),
        _ => tex.objects.get_mut(&name),
    }
}

/// GL name of the texture bound to `t` on the active unit (0: the default object).
pub(crate) fn bound_name<B: Backend>(ctx: &GlContext<B>, t: TexTarget) -> u32 {
    crate::imageunits::binding(&ctx.textures, ctx.textures.active, t)
}

/// glPixelStorei.
pub(crate) fn pixel_store<B: Backend>(ctx: &mut GlContext<B>, pname: GLenum, param: i32) {
    if ctx.in_begin() {
        return;
    }
    let t = &mut ctx.textures;
    let (store, what) = match pname {
        gl::UNPACK_ALIGNMENT | gl::UNPACK_ROW_LENGTH | gl::UNPACK_SKIP_ROWS | gl::UNPACK_SKIP_PIXELS => {
            (&mut t.unpack, pname)
        }
        gl::PACK_ALIGNMENT | gl::PACK_ROW_LENGTH | gl::PACK_SKIP_ROWS | gl::PACK_SKIP_PIXELS => (&mut t.pack, pname),
        gl::UNPACK_LSB_FIRST | gl::PACK_LSB_FIRST => {
            // Read by glBitmap (`bitmap.rs`); kept with the pixel maps.
            ctx.raster.pixel.lsb_first[usize::from(pname == gl::PACK_LSB_FIRST)] = param != 0;
            return;
        }
        gl::UNPACK_SWAP_BYTES | gl::PACK_SWAP_BYTES => {
            let pack = pname == gl::PACK_SWAP_BYTES;
            ctx.raster.pixel.swap_bytes[usize::from(pack)] = param != 0;
            // Texture images and glDrawPixels swap their elements (`packed::swapped`; bitmaps
            // have none); the pack side and ARB_imaging's tables do not.
            if param != 0 {
                let what = if pack {
                    "ARB_imaging's queries (glReadPixels and glGetTexImage only)"
                } else {
                    "glColorTable and the convolution filters (texture images and glDrawPixels only)"
                };
                ctx.report(format_args!("{} is not applied by {what}", label(pname)));
            }
            return;
        }
        gl::UNPACK_IMAGE_HEIGHT | gl::UNPACK_SKIP_IMAGES | gl::PACK_IMAGE_HEIGHT | gl::PACK_SKIP_IMAGES => {
            crate::tex3d::pixel_store(ctx, pname, param);
            return;
        }
        _ => {
            return ctx
                .set_error_why(gl::INVALID_ENUM, format_args!("pname {} is not a pixel-store parameter", label(pname)))
        }
    };
    match what {
        gl::UNPACK_ALIGNMENT | gl::PACK_ALIGNMENT => {
            if ![1, 2, 4, 8].contains(&param) {
                return ctx.set_error(gl::INVALID_VALUE);
            }
            store.alignment = param;
        }
        _ if param < 0 => ctx.set_error(gl::INVALID_VALUE),
        gl::UNPACK_ROW_LENGTH | gl::PACK_ROW_LENGTH => store.row_length = param,
        gl::UNPACK_SKIP_ROWS | gl::PACK_SKIP_ROWS => store.skip_rows = param,
        _ => store.skip_pixels = param,
    }
}

/// Checks format and type of a client image: INVALID_ENUM for unknown ones.
pub(crate) fn check_format_type(format: GLenum, ty: GLenum) -> Result<(), GLenum> {
    let fmt_ok = pixels::format_components(format).is_some()
        || matches!(format, gl::COLOR_INDEX | gl::DEPTH_COMPONENT | gl::STENCIL_INDEX);
    if !fmt_ok || !pixels::is_pixel_type(ty) {
        return Err(gl::INVALID_ENUM);
    }
    // Mesa: BITMAP goes only with the index formats; any other pairing is a bad enum.
    if ty == gl::BITMAP && !matches!(format, gl::COLOR_INDEX | gl::STENCIL_INDEX) {
        return Err(gl::INVALID_ENUM);
    }
    if let Some(r) = crate::packed::element_size(format, ty) {
        return r.map(|_| ());
    }
    if pixels::format_components(format).is_none() || pixels::type_size(ty).is_none() {
        // Valid GL enums ffvk does not convert (half floats, depth, colour index).
        return Err(gl::INVALID_OPERATION);
    }
    Ok(())
}

/// Why [`check_format_type`] refused `format`/`ty`, for the debug message.
pub(crate) fn format_type_reason(format: GLenum, ty: GLenum) -> String {
    let (f, t) = (label(format), label(ty));
    match check_format_type(format, ty) {
        Ok(()) => String::new(),
        Err(gl::INVALID_OPERATION) if crate::packed::is_packed(ty) => {
            format!("packed type {t} does not go with format {f}")
        }
        Err(gl::INVALID_OPERATION) => format!("format {f} with type {t} is valid GL that ffvk does not convert"),
        Err(_) if !pixels::is_pixel_type(ty) => format!("type {t} is not a pixel type"),
        Err(_) if ty == gl::BITMAP => format!("type GL_BITMAP needs an index format, not {f}"),
        Err(_) => format!("format {f} is not a pixel format"),
    }
}

/// Why [`check_level`] refused a level, for the debug message.
pub(crate) fn level_reason(target: GLenum, level: i32, w: i32, h: i32, border: i32) -> String {
    let max = MAX_TEXTURE_SIZE;
    match check_level(target, level, w, h, border) {
        Ok(_) => String::new(),
        Err(_) if image_target_any(target).is_none() => {
            format!("target {} is not a texture image target", label(target))
        }
        Err(_) if level < 0 || level as usize >= MAX_LEVELS => format!("level {level} is outside 0..{MAX_LEVELS}"),
        Err(_) if target == crate::enums::TEXTURE_RECTANGLE => format!("a rectangle has level 0 only, not {level}"),
        Err(_) if w < 0 || h < 0 => format!("size {w}x{h} is negative"),
        Err(_) if border != 0 => format!("border {border} is not supported (only 0)"),
        Err(_) if w > max >> level || h > max >> level => format!(
            "{w}x{h} at level {level} exceeds GL_MAX_TEXTURE_SIZE {max} (largest at this level: {})",
            max >> level
        ),
        Err(_) => format!("cube map faces must be square, not {w}x{h}"),
    }
}

fn label(v: GLenum) -> String {
    crate::debug::enum_label(v)
}

/// Common validation of a level specification; returns (kind, face).
pub(crate) fn check_level(
    target: GLenum,
    level: i32,
    w: i32,
    h: i32,
    border: i32,
) -> Result<(TexTarget, usize), GLenum> {
    let (t, face) = image_target_any(target).ok_or(gl::INVALID_ENUM)?;
    let max = MAX_TEXTURE_SIZE;
    if level < 0 || level as usize >= MAX_LEVELS {
        return Err(gl::INVALID_VALUE);
    }
    if w < 0 || h < 0 || w > max >> level || h > max >> level || border != 0 {
        return Err(gl::INVALID_VALUE);
    }
    if t == TexTarget::CubeMap && w != h {
        return Err(gl::INVALID_VALUE);
    }
    // A rectangle has level 0 only (ARB_texture_rectangle).
    if t == TexTarget::Rect && level != 0 {
        return Err(gl::INVALID_VALUE);
    }
    Ok((t, face))
}

/// Records a level definition, reallocating the backing chain when its anchor moves.
pub(crate) fn define_level<B: Backend>(
    ctx: &mut GlContext<B>,
    t: TexTarget,
    face: usize,
    level: usize,
    lvl: Option<Level>,
) -> Option<u64> {
    let obj = active_object(ctx, t)?;
    // Mesa's last glTexImage check: an immutable (glTexStorage) object takes no new images.
    if obj.immutable_levels > 0 {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("the texture is immutable (glTexStorage)"));
        return None;
    }
    let before = (obj.chain_anchor(), obj.chain_storage());
    // tex3d.rs unpacks slices at 8 bits: a 16-bit 3D image keeps 8 bits of its data.
    let wide_3d = t == TexTarget::Tex3D && lvl.is_some_and(|l| crate::wide::is_wide(l.internal));
    obj.faces[face][level] = lvl;
    let storage = obj.chain_storage();
    let after = obj.chain_anchor();
    let id = obj.id;
    if wide_3d {
        ctx.report(format_args!(
            "glTexImage3D: a 16-bit internal format's 3D image is stored from 8-bit values (2D, 1D and cube images keep 16)"
        ));
    }
    if let (Some((w, h, depth)), true) = (after, before != (after, storage)) {
        if t == TexTarget::Tex3D && !crate::tex3d::chain_allocatable(ctx, level, (w, h, depth)) {
            ctx.dirty();
            return Some(id);
        }
        ctx.list.cmds.push(Cmd::TexAlloc { id, target: t, size: (w, h), depth, storage });
    }
    ctx.dirty();
    Some(id)
}

/// Regenerates levels after a base-level change when GENERATE_MIPMAP is set.
pub(crate) fn auto_mipmap<B: Backend>(ctx: &mut GlContext<B>, t: TexTarget, level: usize) {
    let Some(obj) = active_object(ctx, t) else { return };
    // A rectangle has no mipmaps: GENERATE_MIPMAP is stored and has no effect (Mesa).
    if t == TexTarget::Rect || !obj.params.generate_mipmap || level != obj.params.base_level.max(0) as usize {
        return;
    }
    generate_levels(ctx, t);
}

/// Defines levels base+1..=q from the base level's size and records their generation.
pub(crate) fn generate_levels<B: Backend>(ctx: &mut GlContext<B>, t: TexTarget) {
    let Some(obj) = active_object(ctx, t) else { return };
    let base = obj.params.base_level.max(0) as usize;
    let Some(b) = obj.level(0, base).copied() else { return };
    let p = base + (b.width.max(b.height).max(b.depth) as f32).log2().floor() as usize;
    let q = p.min(obj.params.max_level.max(0) as usize).min(MAX_LEVELS - 1);
    for face in 0..obj.faces.len() {
        for level in base + 1..=q {
            let s = level - base;
            let (width, height, depth) = ((b.width >> s).max(1), (b.height >> s).max(1), (b.depth >> s).max(1));
            obj.faces[face][level] = Some(Level { width, height, depth, ..b });
        }
    }
    let id = obj.id;
    let decode_srgb = crate::srgb::mipmaps_decoded(b.internal);
    if q > base {
        ctx.list.cmds.push(Cmd::GenerateMipmap { id, base: base as u32, last: q as u32, decode_srgb });
    }
    ctx.dirty();
}

/// glTexImage2D, or glTexImage1D (`one_d`, height 1).
#[allow(clippy::too_many_arguments)]
pub(crate) fn tex_image_2d<B: Backend>(
    ctx: &mut GlContext<B>,
    one_d: bool,
    target: GLenum,
    level: i32,
    internal: i32,
    (w, h): (i32, i32),
    border: i32,
    format: GLenum,
    ty: GLenum,
    pixels: Option<&[u8]>,
) {
    let (unpack, swap) = (ctx.textures.unpack, ctx.raster.pixel.swap_bytes[0]);
    let proxy = crate::proxy::proxy_slot(target);
    // Proxy requests execute immediately, also while compiling (GL 2.1 §5.4).
    if proxy.is_none()
        && ctx.record(|| {
            let op = Box::new(crate::lists::TexImageOp {
                target,
                level,
                internal_or_x: internal,
                border_or_y: border,
                size: (w, h),
                format,
                ty,
                pixels: pixels.map(|p| crate::packed::host_order(swap, p, ty)),
                unpack,
            });
            if one_d {
                crate::lists::ListOp::TexImage1D(op)
            } else {
                crate::lists::ListOp::TexImage2D(op)
            }
        })
    {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let (t, face) = match (image_target_of(target, one_d), proxy) {
        (Some(v), _) => v,
        (None, Some(_)) => (TexTarget::Tex2D, 0),
        (None, None) => return ctx.set_error(gl::INVALID_ENUM),
    };
    if level < 0 || level as usize >= MAX_LEVELS || !(0..=1).contains(&border) || w < 0 || h < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    if crate::texrect::is_rect_image(target) && (level != 0 || border != 0) {
        return ctx.set_error_why(gl::INVALID_VALUE, format_args!("a rectangle has level 0 and no border only"));
    }
    if proxy.is_none() && crate::depthtex::takes(internal, format, ty) {
        if let (Some(p), true, Some(tf)) =
            (pixels, crate::shadow::uploads(internal, format), image_target_of(target, one_d))
        {
            return crate::shadow::tex_image(ctx, tf, target, level, internal, (w, h), border, (format, ty), p);
        }
        return crate::depthtex::tex_image(ctx, (t, face), target, level, internal, (w, h), border, format, ty);
    }
    if let (Some(slot), true) = (proxy, crate::shadow::uploads(internal, format)) {
        // A depth proxy: the format and type checks of the real call, then the fit.
        let t = if slot == 1 { TexTarget::CubeMap } else { TexTarget::Tex2D };
        if let Err(e) = crate::depthtex::check(t, gl::TEXTURE_2D, 0, internal, (0, 0), 0, format, ty) {
            return ctx.set_error(e);
        }
        return crate::proxy::tex_image_proxy(
            ctx,
            slot,
            level as usize,
            internal,
            BaseFormat::Intensity,
            (w, h),
            border,
        );
    }
    // COLOR_INDEX images are converted to RGBA through the pixel maps (`cindex.rs`).
    let index = format == gl::COLOR_INDEX && crate::cindex::index_type(ty);
    if let (false, Err(e)) = (index, check_format_type(format, ty)) {
        return ctx.set_error_why(e, format_args!("{}", format_type_reason(format, ty)));
    }
    let Some(base) = BaseFormat::from_internal(internal) else {
        // A depth internal format is known to GL; with a colour `format` the two disagree.
        let depth = matches!(
            internal as u32,
            gl::DEPTH_COMPONENT | gl::DEPTH_COMPONENT16 | gl::DEPTH_COMPONENT24 | gl::DEPTH_COMPONENT32
        );
        return ctx.set_error(if depth { gl::INVALID_OPERATION } else { gl::INVALID_VALUE });
    };
    if let Some(slot) = proxy {
        return crate::proxy::tex_image_proxy(ctx, slot, level as usize, internal, base, (w, h), border);
    }
    // Convolution (ARB_imaging): the call again with the convolved (REDUCE: smaller) image.
    if let Some(p) = pixels.filter(|_| !index) {
        let again = |ctx: &mut GlContext<B>, size, px: &[u8]| {
            tex_image_2d(ctx, one_d, target, level, internal, size, border, gl::RGBA, gl::FLOAT, Some(px))
        };
        if crate::imaging::convolution_calls::tex_image(ctx, one_d, (w, h), (format, ty), p, again) {
            return;
        }
    }
    pixels::report_storage(ctx, internal);
    // Mesa (gallium) keeps no texture borders: it strips them and stores the inner image
    // (GL_TEXTURE_BORDER then reads 0); the client image is read with its border.
    let mut store = ctx.textures.unpack;
    let full = (w as usize, h as usize);
    let (w, h, border) = if border == 1 && w >= 2 && (one_d || h >= 2) {
        store.row_length = if store.row_length > 0 { store.row_length } else { w };
        store.skip_pixels += 1;
        store.skip_rows += i32::from(!one_d);
        (w - 2, if one_d { h } else { h - 2 }, 0)
    } else {
        (w, h, border)
    };
    if let Err(e) = check_level(target, level, w, h, border) {
        return ctx.set_error_why(e, format_args!("{}", level_reason(target, level, w, h, border)));
    }
    let (wu, hu) = (w as usize, h as usize);
    let swapped = pixels.and_then(|p| crate::packed::swapped(ctx.raster.pixel.swap_bytes[0], p, ty));
    let pixels = swapped.as_deref().or(pixels);
    let data = match pixels {
        Some(p) => {
            let need = if index {
                crate::cindex::image_size(&ctx.textures.unpack, full.0, full.1, ty)
            } else {
                pixels::image_size(&ctx.textures.unpack, full.0, full.1, format, ty)
            };
            let need = need.unwrap_or(usize::MAX);
            if p.len() < need {
                // Real GL would read past the client's buffer; refuse instead.
                return ctx.set_error_why(
                    gl::INVALID_OPERATION,
                    format_args!("pixel slice has {} bytes, {need} needed", p.len()),
                );
            }
            if index {
                // The full image as packed RGBA floats; the border (if any) is skipped as above.
                let rgba = crate::cindex::rgba_float_bytes(ctx, full.0, full.1, ty, p);
                let u = ctx.textures.unpack;
                let plain = pixels::PixelStore {
                    alignment: 1,
                    row_length: full.0 as i32,
                    skip_rows: store.skip_rows - u.skip_rows,
                    skip_pixels: store.skip_pixels - u.skip_pixels,
                };
                Some(if crate::wide::is_wide(internal) {
                    crate::wide::unpack(&plain, None, wu, hu, gl::RGBA, gl::FLOAT, &rgba, base, internal)
                } else {
                    pixels::unpack_to_storage(&plain, wu, hu, gl::RGBA, gl::FLOAT, &rgba, base)
                })
            } else {
                // The pixel transfer and GL_ARB_imaging's stages (None: a sink took them).
                crate::wide::unpack_level(ctx, internal, (&store, wu, hu), (format, ty), p, base)
            }
        }
        None => None,
    };
    let lvl = (w > 0 && h > 0).then_some(Level { width: w as u32, height: h as u32, depth: 1, base, internal });
    let Some(id) = define_level(ctx, t, face, level as usize, lvl) else { return };
    if let (Some(data), Some(_)) = (data, lvl) {
        ctx.list.cmds.push(Cmd::TexUpload {
            id,
            face: face as u32,
            level: level as u32,
            offset: (0, 0),
            size: (w as u32, h as u32),
            data,
        });
    }
    auto_mipmap(ctx, t, level as usize);
}

/// glTexSubImage2D, or glTexSubImage1D (`one_d`, height 1).
#[allow(clippy::too_many_arguments)]
pub(crate) fn tex_sub_image_2d<B: Backend>(
    ctx: &mut GlContext<B>,
    one_d: bool,
    target: GLenum,
    level: i32,
    (x, y): (i32, i32),
    (w, h): (i32, i32),
    format: GLenum,
    ty: GLenum,
    pixels: &[u8],
) {
    let (unpack, swap) = (ctx.textures.unpack, ctx.raster.pixel.swap_bytes[0]);
    let proxy = crate::proxy::proxy_slot(target);
    // Proxy requests execute immediately, also while compiling (GL 2.1 §5.4).
    if proxy.is_none()
        && ctx.record(|| {
            let op = Box::new(crate::lists::TexImageOp {
                target,
                level,
                internal_or_x: x,
                border_or_y: y,
                size: (w, h),
                format,
                ty,
                pixels: Some(crate::packed::host_order(swap, pixels, ty)),
                unpack,
            });
            if one_d {
                crate::lists::ListOp::TexSubImage1D(op)
            } else {
                crate::lists::ListOp::TexSubImage2D(op)
            }
        })
    {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Some((t, face)) = image_target_of(target, one_d) else { return ctx.set_error(gl::INVALID_ENUM) };
    if level < 0 || level as usize >= MAX_LEVELS || w < 0 || h < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let Some(obj) = active_object(ctx, t) else { return ctx.set_error(gl::INVALID_OPERATION) };
    let Some(l) = obj.level(face, level as usize).copied() else { return ctx.set_error(gl::INVALID_OPERATION) };
    let id = obj.id;
    if crate::shadow::sub_takes(format, ty) {
        crate::shadow::tex_sub_image(ctx, (id, face, level as u32), &l, (x, y), (w, h), (format, ty), pixels);
        return auto_mipmap(ctx, t, level as usize);
    }
    if let Err(e) = check_format_type(format, ty) {
        return ctx.set_error_why(e, format_args!("{}", format_type_reason(format, ty)));
    }
    if crate::depthtex::is_depth_internal(l.internal) {
        // Colour data into a depth image.
        return ctx.set_error_why(gl::INVALID_OPERATION, format_args!("the data's format does not match the image's"));
    }
    let Some(obj) = active_object(ctx, t) else { return };
    if x < 0 || y < 0 || x + w > l.width as i32 || y + h > l.height as i32 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    let id = obj.id;
    if w == 0 || h == 0 {
        return;
    }
    let (wu, hu) = (w as usize, h as usize);
    let need = pixels::image_size(&ctx.textures.unpack, wu, hu, format, ty).unwrap_or(usize::MAX);
    if pixels.len() < need {
        return ctx.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("pixel slice has {} bytes, {need} needed", pixels.len()),
        );
    }
    // Convolution (ARB_imaging): the convolved (REDUCE: smaller) image at (x, y).
    let again = |ctx: &mut GlContext<B>, size, px: &[u8]| {
        tex_sub_image_2d(ctx, one_d, target, level, (x, y), size, gl::RGBA, gl::FLOAT, px)
    };
    if crate::imaging::convolution_calls::tex_image(ctx, one_d, (w, h), (format, ty), pixels, again) {
        return;
    }
    let swapped = crate::packed::swapped(ctx.raster.pixel.swap_bytes[0], pixels, ty);
    // The pixel transfer and GL_ARB_imaging's stages (a sink leaves the image as it was).
    let store = ctx.textures.unpack;
    let Some(data) = crate::wide::unpack_level(
        ctx,
        l.internal,
        (&store, wu, hu),
        (format, ty),
        swapped.as_deref().unwrap_or(pixels),
        l.base,
    ) else {
        return;
    };
    ctx.list.cmds.push(Cmd::TexUpload {
        id,
        face: face as u32,
        level: level as u32,
        offset: (x as u32, y as u32),
        size: (w as u32, h as u32),
        data,
    });
    auto_mipmap(ctx, t, level as usize);
}

/// glGenerateMipmap.
pub(crate) fn generate_mipmap<B: Backend>(ctx: &mut GlContext<B>, target: GLenum) {
    if ctx.in_begin() {
        return;
    }
    let Some(t) = TexTarget::from_gl(target).filter(|&t| t != TexTarget::Rect) else {
        return ctx.set_error(gl::INVALID_ENUM);
    };
    let Some(obj) = active_object(ctx, t) else { return };
    if obj.level(0, obj.params.base_level.max(0) as usize).is_none() {
        return ctx.set_error(gl::INVALID_OPERATION);
    }
    if t == TexTarget::CubeMap {
        let base = obj.params.base_level.max(0) as usize;
        let l0 = obj.level(0, base).copied();
        let cube_ok = l0.is_some() && (0..6).all(|f| obj.level(f, base).copied() == l0);
        if !cube_ok {
            return ctx.set_error(gl::INVALID_OPERATION);
        }
    }
    generate_levels(ctx, t);
}

/// glIsTexture.
pub(crate) fn is_texture<B: Backend>(ctx: &mut GlContext<B>, name: u32) -> bool {
    if ctx.in_begin() {
        return false;
    }
    name != 0 && ctx.textures.objects.get(&name).is_some_and(|t| t.target.is_some())
}

/// glActiveTexture.
pub(crate) fn active_texture<B: Backend>(ctx: &mut GlContext<B>, unit: GLenum) {
    if ctx.record(|| crate::lists::ListOp::ActiveTexture(unit)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    // Every image unit (GL 2.0): units from MAX_TEXTURE_COORDS on have no fixed-function
    // state (`imageunits.rs`).
    let i = unit.wrapping_sub(gl::TEXTURE0) as usize;
    if i >= crate::imageunits::COMBINED_UNITS {
        return ctx.set_error(gl::INVALID_ENUM);
    }
    ctx.textures.active = i;
}

/// Runs a glTexImage1D-family call with UNPACK_ROW_LENGTH and UNPACK_SKIP_ROWS at 0: GL
/// ignores them for one-dimensional images.
pub(crate) fn with_1d_unpack<B: Backend>(ctx: &mut GlContext<B>, f: impl FnOnce(&mut GlContext<B>)) {
    let saved = ctx.textures.unpack;
    ctx.textures.unpack.row_length = 0;
    ctx.textures.unpack.skip_rows = 0;
    f(ctx);
    ctx.textures.unpack = saved;
}
