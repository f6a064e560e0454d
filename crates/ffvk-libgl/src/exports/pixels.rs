//! Raster position, glDrawPixels/glReadPixels, display lists and framebuffer objects.

use std::ffi::c_void;

use ffvk::{gl, Gl};
use ffvk_gl::pixels::image_size;

use super::exports;
use crate::{ffi, Ctx};

#[allow(clippy::too_many_arguments)] // glReadPixels' own parameters
fn read_pixels(c: &mut Ctx, x: i32, y: i32, w: i32, h: i32, format: u32, ty: u32, out: *mut c_void) {
    if c.arrays.pack_buffer != 0 {
        // `out` is an offset into the bound PIXEL_PACK_BUFFER (GL 2.1 §4.3.2), which
        // ffvk-gl checks and writes.
        return c.gl.read_pixels_to_pack_buffer(x, y, w, h, format, ty, out as usize);
    }
    let data = c.gl.read_pixels(x, y, w, h, format, ty);
    let room = match (usize::try_from(w), usize::try_from(h)) {
        (Ok(w), Ok(h)) => image_size(&c.pack, w, h, format, ty).unwrap_or(0),
        _ => 0,
    };
    if out.is_null() && !data.is_empty() {
        return c.record(gl::INVALID_VALUE);
    }
    // SAFETY: GL's contract: `out` has room for the image the pack state describes; no
    // more than that is written.
    unsafe { ffi::write(out.cast::<u8>(), &data[..data.len().min(room)]) }
}

fn get_tex_image(c: &mut Ctx, target: u32, level: i32, format: u32, ty: u32, out: *mut c_void) {
    // With a PIXEL_PACK_BUFFER bound `out` is an offset and ffvk-gl writes the buffer.
    let data = c.gl.get_tex_image(target, level, format, ty, out as usize);
    if c.arrays.pack_buffer != 0 || out.is_null() || data.is_empty() {
        return;
    }
    // SAFETY: GL's contract: `out` has room for the image the pack state describes, which
    // is what `data` holds.
    unsafe { ffi::write(out.cast::<u8>(), &data) }
}

fn draw_pixels(c: &mut Ctx, w: i32, h: i32, format: u32, ty: u32, p: *const c_void) {
    let n = match (usize::try_from(w), usize::try_from(h)) {
        (Ok(w), Ok(h)) => image_size(&c.unpack, w, h, format, ty).unwrap_or(0),
        _ => 0,
    };
    if let Some(px) = super::buffers::unpack_bytes(c, p, n) {
        return c.gl.draw_pixels(w, h, format, ty, &px);
    }
    // SAFETY: GL's contract: `p` holds the image the unpack state describes.
    match unsafe { ffi::bytes(p.cast(), n) } {
        Some(px) => c.gl.draw_pixels(w, h, format, ty, px),
        None => c.record(gl::INVALID_VALUE),
    }
}

#[allow(clippy::too_many_arguments)] // glBitmap's own parameters
fn bitmap(c: &mut Ctx, w: i32, h: i32, xo: f32, yo: f32, xm: f32, ym: f32, p: *const u8) {
    let n = ffvk_gl::pixelmap::bitmap_bytes(&c.unpack, w.max(0) as usize, h.max(0) as usize);
    if let Some(px) = super::buffers::unpack_bytes(c, p.cast(), n) {
        return c.gl.bitmap(w, h, xo, yo, xm, ym, Some(&px));
    }
    if p.is_null() {
        return c.gl.bitmap(w, h, xo, yo, xm, ym, None);
    }
    // SAFETY: GL's contract: `p` holds the bitmap the unpack state describes.
    match unsafe { ffi::bytes(p, n) } {
        Some(px) => c.gl.bitmap(w, h, xo, yo, xm, ym, Some(px)),
        None => c.record(gl::INVALID_VALUE),
    }
}

/// glPixelMap*v: `mapsize` values read only when GL would accept the size.
fn pixel_map<T: Copy>(c: &mut Ctx, map: u32, mapsize: i32, p: *const T, set: fn(&mut ffvk::Context, u32, i32, &[T])) {
    let n = if (1..=ffvk_gl::pixelmap::MAX_PIXEL_MAP_TABLE as i32).contains(&mapsize) { mapsize as usize } else { 0 };
    // SAFETY: GL's contract: `p` holds `mapsize` values.
    let v = if n == 0 { Some(Vec::new()) } else { unsafe { ffi::read(p, n) } };
    match v {
        Some(v) => set(&mut c.gl, map, mapsize, &v),
        None => c.record(gl::INVALID_VALUE),
    }
}

/// glGetPixelMap*v: the map's entries written to `out`.
fn get_pixel_map<T: Copy>(c: &mut Ctx, map: u32, out: *mut T, get: fn(&mut ffvk::Context, u32) -> Vec<T>) {
    let v = get(&mut c.gl, map);
    // SAFETY: GL's contract: `out` has room for GL_PIXEL_MAP_x_SIZE values.
    unsafe { ffi::write(out, &v) }
}

fn names(c: &mut Ctx, n: i32, out: *mut u32, gen: fn(&mut ffvk::Context, i32) -> Vec<u32>) {
    let v = gen(&mut c.gl, n);
    // SAFETY: GL's contract: `out` has room for `n` names.
    unsafe { ffi::write(out, &v) }
}

fn delete(c: &mut Ctx, n: i32, p: *const u32, del: fn(&mut ffvk::Context, &[u32])) {
    // SAFETY: GL's contract: `p` holds `n` names.
    match unsafe { ffi::read(p, usize::try_from(n).unwrap_or(0)) } {
        Some(v) if n >= 0 => del(&mut c.gl, &v),
        _ => c.record(gl::INVALID_VALUE),
    }
}

/// glCallLists: `n` list numbers of `ty` at `p` (ffvk adds glListBase, also when the
/// call is compiled into a list).
fn call_lists(c: &mut Ctx, n: i32, ty: u32, p: *const c_void) {
    let per = ffvk_gl::enums::ListNameType::try_from(ty).map_or(0, |t| t.bytes());
    // SAFETY: GL's contract: `p` holds `n` list numbers of `ty` (nothing is read for an
    // invalid type or count, which ffvk then rejects).
    let bytes = unsafe { ffi::bytes(p.cast(), usize::try_from(n).unwrap_or(0) * per) };
    c.gl.call_lists(n, ty, bytes.unwrap_or(&[]));
}

exports! { procs;
    glReadPixels(x: i32, y: i32, w: i32, h: i32, format: u32, ty: u32, out: *mut c_void) => |c| read_pixels(c, x, y, w, h, format, ty, out);
    glDrawPixels(w: i32, h: i32, format: u32, ty: u32, p: *const c_void) => |c| draw_pixels(c, w, h, format, ty, p);
    glGetTexImage(target: u32, level: i32, format: u32, ty: u32, out: *mut c_void) => |c| get_tex_image(c, target, level, format, ty, out);
    glRasterPos2i(x: i32, y: i32) => |c| c.gl.raster_pos3f(x as f32, y as f32, 0.0);
    glRasterPos2f(x: f32, y: f32) => |c| c.gl.raster_pos3f(x, y, 0.0);
    glRasterPos2d(x: f64, y: f64) => |c| c.gl.raster_pos3f(x as f32, y as f32, 0.0);
    glRasterPos3i(x: i32, y: i32, z: i32) => |c| c.gl.raster_pos3f(x as f32, y as f32, z as f32);
    glRasterPos3f(x: f32, y: f32, z: f32) => |c| c.gl.raster_pos3f(x, y, z);
    glRasterPos3d(x: f64, y: f64, z: f64) => |c| c.gl.raster_pos3f(x as f32, y as f32, z as f32);
    // ffvk's window position is integral; fractional positions round.
    glWindowPos2i(x: i32, y: i32) => |c| c.gl.window_pos2i(x, y);
    glWindowPos2f(x: f32, y: f32) => |c| c.gl.window_pos2i(x.round() as i32, y.round() as i32);
    glWindowPos2d(x: f64, y: f64) => |c| c.gl.window_pos2i(x.round() as i32, y.round() as i32);
    glBitmap(w: i32, h: i32, xo: f32, yo: f32, xm: f32, ym: f32, p: *const u8) => |c| bitmap(c, w, h, xo, yo, xm, ym, p);
    glPixelZoom(x: f32, y: f32) => |c| c.gl.pixel_zoom(x, y);
    glPixelTransferf(pname: u32, v: f32) => |c| c.gl.pixel_transfer_f(pname, v);
    glPixelTransferi(pname: u32, v: i32) => |c| c.gl.pixel_transfer_f(pname, v as f32);
    glPixelMapfv(map: u32, n: i32, p: *const f32) => |c| pixel_map(c, map, n, p, |g, m, n, v| g.pixel_map_fv(m, n, v));
    glPixelMapuiv(map: u32, n: i32, p: *const u32) => |c| pixel_map(c, map, n, p, |g, m, n, v| g.pixel_map_uiv(m, n, v));
    glPixelMapusv(map: u32, n: i32, p: *const u16) => |c| pixel_map(c, map, n, p, |g, m, n, v| g.pixel_map_usv(m, n, v));
    glGetPixelMapfv(map: u32, out: *mut f32) => |c| get_pixel_map(c, map, out, |g, m| g.get_pixel_map_fv(m));
    glGetPixelMapuiv(map: u32, out: *mut u32) => |c| get_pixel_map(c, map, out, |g, m| g.get_pixel_map_uiv(m));
    glGetPixelMapusv(map: u32, out: *mut u16) => |c| get_pixel_map(c, map, out, |g, m| g.get_pixel_map_usv(m));
    glCopyPixels(x: i32, y: i32, w: i32, h: i32, ty: u32) => |c| c.gl.copy_pixels(x, y, w, h, ty);
    glGenLists(range: i32) -> u32 = 0 => |c| c.gl.gen_lists(range);
    glNewList(list: u32, mode: u32) => |c| c.gl.new_list(list, mode);
    glEndList() => |c| c.gl.end_list();
    glCallList(list: u32) => |c| c.gl.call_list(list);
    glCallLists(n: i32, ty: u32, p: *const c_void) => |c| call_lists(c, n, ty, p);
    glListBase(base: u32) => |c| c.gl.list_base(base);
    glDeleteLists(list: u32, range: i32) => |c| c.gl.delete_lists(list, range);
    glIsList(list: u32) -> u8 = 0 => |c| u8::from(c.gl.is_list(list));
    glGenFramebuffers(n: i32, out: *mut u32) => |c| names(c, n, out, |g, n| g.gen_framebuffers(n));
    glGenFramebuffersEXT(n: i32, out: *mut u32) => |c| names(c, n, out, |g, n| g.gen_framebuffers(n));
    glDeleteFramebuffers(n: i32, p: *const u32) => |c| delete(c, n, p, |g, v| g.delete_framebuffers(v));
    glDeleteFramebuffersEXT(n: i32, p: *const u32) => |c| delete(c, n, p, |g, v| g.delete_framebuffers(v));
    glBindFramebuffer(t: u32, fb: u32) => |c| c.gl.bind_framebuffer(t, fb);
    glBindFramebufferEXT(t: u32, fb: u32) => |c| c.gl.bind_framebuffer(t, fb);
    glFramebufferTexture2D(t: u32, a: u32, tt: u32, tex: u32, l: i32) => |c| c.gl.framebuffer_texture_2d(t, a, tt, tex, l);
    glFramebufferTexture2DEXT(t: u32, a: u32, tt: u32, tex: u32, l: i32) => |c| c.gl.framebuffer_texture_2d(t, a, tt, tex, l);
    glCheckFramebufferStatus(t: u32) -> u32 = 0 => |c| c.gl.check_framebuffer_status(t);
    glCheckFramebufferStatusEXT(t: u32) -> u32 = 0 => |c| c.gl.check_framebuffer_status(t);
    glIsFramebuffer(fb: u32) -> u8 = 0 => |c| u8::from(c.gl.is_framebuffer(fb));
    glIsFramebufferEXT(fb: u32) -> u8 = 0 => |c| u8::from(c.gl.is_framebuffer(fb));
    glGenRenderbuffers(n: i32, out: *mut u32) => |c| names(c, n, out, |g, n| g.gen_renderbuffers(n));
    glGenRenderbuffersEXT(n: i32, out: *mut u32) => |c| names(c, n, out, |g, n| g.gen_renderbuffers(n));
    glDeleteRenderbuffers(n: i32, p: *const u32) => |c| delete(c, n, p, |g, v| g.delete_renderbuffers(v));
    glDeleteRenderbuffersEXT(n: i32, p: *const u32) => |c| delete(c, n, p, |g, v| g.delete_renderbuffers(v));
    glBindRenderbuffer(t: u32, rb: u32) => |c| c.gl.bind_renderbuffer(t, rb);
    glBindRenderbufferEXT(t: u32, rb: u32) => |c| c.gl.bind_renderbuffer(t, rb);
    glRenderbufferStorage(t: u32, i: u32, w: i32, h: i32) => |c| c.gl.renderbuffer_storage(t, i, w, h);
    glRenderbufferStorageEXT(t: u32, i: u32, w: i32, h: i32) => |c| c.gl.renderbuffer_storage(t, i, w, h);
    glFramebufferRenderbuffer(t: u32, a: u32, rt: u32, rb: u32) => |c| c.gl.framebuffer_renderbuffer(t, a, rt, rb);
    glFramebufferRenderbufferEXT(t: u32, a: u32, rt: u32, rb: u32) => |c| c.gl.framebuffer_renderbuffer(t, a, rt, rb);
    glIsRenderbuffer(rb: u32) -> u8 = 0 => |c| u8::from(c.gl.is_renderbuffer(rb));
    glIsRenderbufferEXT(rb: u32) -> u8 = 0 => |c| u8::from(c.gl.is_renderbuffer(rb));
    glGetFramebufferAttachmentParameteriv(t: u32, a: u32, p: u32, out: *mut i32) => |c| {
        if let Some(v) = c.gl.get_framebuffer_attachment_parameter_i(t, a, p) {
            // SAFETY: GL's contract: `out` has room for the one value these queries return.
            unsafe { crate::ffi::write(out, &[v]) }
        }
    };
    glGetFramebufferAttachmentParameterivEXT(t: u32, a: u32, p: u32, out: *mut i32) => |c| {
        if let Some(v) = c.gl.get_framebuffer_attachment_parameter_i(t, a, p) {
            // SAFETY: as glGetFramebufferAttachmentParameteriv.
            unsafe { crate::ffi::write(out, &[v]) }
        }
    };
    glBlitFramebuffer(sx0: i32, sy0: i32, sx1: i32, sy1: i32, dx0: i32, dy0: i32, dx1: i32, dy1: i32, m: u32, f: u32) => |c| c.gl.blit_framebuffer([sx0, sy0, sx1, sy1], [dx0, dy0, dx1, dy1], m, f);
    glBlitFramebufferEXT(sx0: i32, sy0: i32, sx1: i32, sy1: i32, dx0: i32, dy0: i32, dx1: i32, dy1: i32, m: u32, f: u32) => |c| c.gl.blit_framebuffer([sx0, sy0, sx1, sy1], [dx0, dy0, dx1, dy1], m, f);
}
