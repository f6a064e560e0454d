//! GL 1.5 buffer objects with C semantics: glMapBuffer returns a pointer into a copy of
//! the store that this layer keeps alive until glUnmapBuffer hands it back to ffvk
//! (ffvk's map is copy-in/copy-out); array and index pointers are offsets while a buffer
//! is bound (see [`crate::arrays`]). Also glInterleavedArrays, glMultiDraw* and
//! glGetPointerv.

use std::ffi::c_void;

use ffvk::{gl, Gl};

use super::exports;
use crate::arrays::Kind;
use crate::{ffi, Ctx};

fn gen(c: &mut Ctx, n: i32, out: *mut u32) {
    let v = c.gl.gen_buffers(n);
    // SAFETY: GL's contract: `out` has room for `n` names.
    unsafe { ffi::write(out, &v) }
}

fn delete(c: &mut Ctx, n: i32, p: *const u32) {
    // SAFETY: GL's contract: `p` holds `n` names.
    match unsafe { ffi::read(p, usize::try_from(n).unwrap_or(0)) } {
        Some(v) if n >= 0 => {
            c.arrays.forget_buffer(&v);
            c.gl.delete_buffers(&v);
        }
        _ => c.record(gl::INVALID_VALUE),
    }
}

fn bind(c: &mut Ctx, target: u32, name: u32) {
    c.gl.bind_buffer(target, name);
    // What ffvk now has bound (unchanged when the call failed).
    let now = |c: &mut Ctx, pname| c.gl.get_integer_v(pname).first().map(|&v| v as u32);
    match target {
        gl::ARRAY_BUFFER => c.arrays.array_buffer = now(c, gl::ARRAY_BUFFER_BINDING).unwrap_or(c.arrays.array_buffer),
        gl::ELEMENT_ARRAY_BUFFER => {
            c.arrays.element_buffer = now(c, gl::ELEMENT_ARRAY_BUFFER_BINDING).unwrap_or(c.arrays.element_buffer)
        }
        gl::PIXEL_PACK_BUFFER => {
            c.arrays.pack_buffer = now(c, gl::PIXEL_PACK_BUFFER_BINDING).unwrap_or(c.arrays.pack_buffer)
        }
        gl::PIXEL_UNPACK_BUFFER => {
            c.arrays.unpack_buffer = now(c, gl::PIXEL_UNPACK_BUFFER_BINDING).unwrap_or(c.arrays.unpack_buffer)
        }
        _ => {}
    }
}

fn data(c: &mut Ctx, target: u32, size: isize, p: *const c_void, usage: u32) {
    let n = usize::try_from(size).unwrap_or(0);
    // SAFETY: GL's contract: a non-null `p` holds `size` bytes.
    let bytes = if p.is_null() { None } else { unsafe { ffi::bytes(p.cast(), n) } };
    c.gl.buffer_data(target, size, bytes, usage);
}

fn sub_data(c: &mut Ctx, target: u32, offset: isize, size: isize, p: *const c_void) {
    // SAFETY: GL's contract: `p` holds `size` bytes.
    match unsafe { ffi::bytes(p.cast(), usize::try_from(size).unwrap_or(0)) } {
        Some(b) if size >= 0 => c.gl.buffer_sub_data(target, offset, b),
        _ => c.record(gl::INVALID_VALUE),
    }
}

fn get_sub_data(c: &mut Ctx, target: u32, offset: isize, size: isize, out: *mut c_void) {
    let v = c.gl.get_buffer_sub_data(target, offset, size);
    // SAFETY: GL's contract: `out` has room for `size` bytes (none written on error).
    unsafe { ffi::write(out.cast::<u8>(), &v) }
}

fn map(c: &mut Ctx, target: u32, access: u32) -> *mut c_void {
    match c.gl.map_buffer(target, access) {
        Some(mut v) => {
            let p = v.as_mut_ptr().cast::<c_void>();
            c.maps.retain(|(t, _)| *t != target);
            // The heap block does not move when `maps` grows: the pointer stays valid.
            c.maps.push((target, v));
            p
        }
        None => std::ptr::null_mut(),
    }
}

fn map_range(c: &mut Ctx, target: u32, offset: isize, length: isize, access: u32) -> *mut c_void {
    match c.gl.map_buffer_range(target, offset, length, access) {
        Some(mut v) => {
            let p = v.as_mut_ptr().cast::<c_void>();
            c.maps.retain(|(t, _)| *t != target);
            // As glMapBuffer: the heap block stays put while `maps` grows.
            c.maps.push((target, v));
            p
        }
        None => std::ptr::null_mut(),
    }
}

fn flush_range(c: &mut Ctx, target: u32, offset: isize, length: isize) {
    let i = c.maps.iter().position(|(t, _)| *t == target);
    let m = i.map(|i| c.maps.swap_remove(i));
    c.gl.flush_mapped_buffer_range(target, offset, length, m.as_ref().map(|(_, v)| v.as_slice()));
    // The program keeps writing through the same pointer until glUnmapBuffer.
    c.maps.extend(m);
}

fn unmap(c: &mut Ctx, target: u32) -> u8 {
    let i = c.maps.iter().position(|(t, _)| *t == target);
    let m = i.map(|i| c.maps.swap_remove(i));
    u8::from(c.gl.unmap_buffer(target, m.as_ref().map(|(_, v)| v.as_slice())))
}

fn map_pointer(c: &mut Ctx, target: u32, pname: u32, out: *mut *mut c_void) {
    if pname != gl::BUFFER_MAP_POINTER {
        return c.record(gl::INVALID_ENUM);
    }
    let p = c.maps.iter_mut().find(|(t, _)| *t == target).map_or(std::ptr::null_mut(), |(_, v)| v.as_mut_ptr().cast());
    // SAFETY: GL's contract: `out` has room for one pointer.
    unsafe { ffi::write(out, &[p]) }
}

fn param(c: &mut Ctx, target: u32, pname: u32, out: *mut i32) {
    let v = c.gl.get_buffer_parameter_i(target, pname);
    // SAFETY: GL's contract: `out` has room for one integer.
    unsafe { ffi::write(out, &[v]) }
}

/// glInterleavedArrays: the enables GL sets and one pointer call per array.
fn interleaved(c: &mut Ctx, format: u32, stride: i32, p: *const c_void) {
    let Ok(f) = ffvk_gl::enums::InterleavedFormat::try_from(format) else { return c.record(gl::INVALID_ENUM) };
    if stride < 0 {
        return c.record(gl::INVALID_VALUE);
    }
    let l = f.layout();
    let (pc, pn, pv, packed) = l.offsets();
    let s = if stride == 0 { packed as i32 } else { stride };
    let at = |o: usize| p.cast::<u8>().wrapping_add(o).cast::<c_void>();
    for (array, on) in [
        (gl::TEXTURE_COORD_ARRAY, l.tex > 0),
        (gl::COLOR_ARRAY, l.color > 0),
        (gl::NORMAL_ARRAY, l.normal),
        (gl::VERTEX_ARRAY, true),
    ] {
        c.arrays.set_enabled(array, on);
        if on {
            c.gl.enable_client_state(array)
        } else {
            c.gl.disable_client_state(array)
        }
    }
    if l.tex > 0 {
        super::arrays::pointer(c, Kind::TexCoord, l.tex as i32, gl::FLOAT, s, at(0));
    }
    if l.color > 0 {
        let ty = if l.color_ubyte { gl::UNSIGNED_BYTE } else { gl::FLOAT };
        super::arrays::pointer(c, Kind::Color, l.color as i32, ty, s, at(pc));
    }
    if l.normal {
        super::arrays::pointer(c, Kind::Normal, 3, gl::FLOAT, s, at(pn));
    }
    super::arrays::pointer(c, Kind::Vertex, l.vertex as i32, gl::FLOAT, s, at(pv));
}

fn multi_arrays(c: &mut Ctx, mode: u32, first: *const i32, count: *const i32, n: i32) {
    let k = usize::try_from(n).unwrap_or(0);
    // SAFETY: GL's contract: both arrays hold `n` values.
    match unsafe { (ffi::read(first, k), ffi::read(count, k)) } {
        (Some(f), Some(cnt)) if n >= 0 => {
            if cnt.iter().any(|&x| x < 0) {
                return c.record(gl::INVALID_VALUE);
            }
            for (f, cnt) in f.into_iter().zip(cnt) {
                super::arrays::draw_arrays(c, mode, f, cnt);
            }
        }
        _ => c.record(gl::INVALID_VALUE),
    }
}

fn multi_elements(c: &mut Ctx, mode: u32, count: *const i32, ty: u32, idx: *const *const c_void, n: i32) {
    let k = usize::try_from(n).unwrap_or(0);
    // SAFETY: GL's contract: both arrays hold `n` values.
    match unsafe { (ffi::read(count, k), ffi::read(idx, k)) } {
        (Some(cnt), Some(ix)) if n >= 0 => {
            if cnt.iter().any(|&x| x < 0) {
                return c.record(gl::INVALID_VALUE);
            }
            for (cnt, p) in cnt.into_iter().zip(ix) {
                super::arrays::draw_elements(c, "glMultiDrawElements", mode, cnt, ty, p);
            }
        }
        _ => c.record(gl::INVALID_VALUE),
    }
}

/// The `n` modes of an IBM_multimode_draw_arrays call, `stride` bytes apart.
fn modes_of(mode: *const u32, n: usize, stride: i32) -> Option<Vec<u32>> {
    if mode.is_null() {
        return None;
    }
    let stride = isize::try_from(stride).ok()?;
    let at = |i: isize| {
        // SAFETY: GL's contract: mode i lies `i * stride` bytes after `mode`.
        unsafe { mode.cast::<u8>().offset(i * stride).cast::<u32>().read_unaligned() }
    };
    Some((0..n as isize).map(at).collect())
}

/// glMultiModeDrawArraysIBM: glDrawArrays per primitive with a positive count (as Mesa).
fn multi_mode_arrays(c: &mut Ctx, mode: *const u32, first: *const i32, count: *const i32, n: i32, stride: i32) {
    let k = usize::try_from(n).unwrap_or(0);
    // SAFETY: GL's contract: both arrays hold `n` values.
    let arrays = unsafe { (ffi::read(first, k), ffi::read(count, k)) };
    if let (Some(m), (Some(f), Some(cnt))) = (modes_of(mode, k, stride), arrays) {
        for ((m, f), cnt) in m.into_iter().zip(f).zip(cnt) {
            if cnt > 0 {
                super::arrays::draw_arrays(c, m, f, cnt);
            }
        }
    }
}

/// glMultiModeDrawElementsIBM: glDrawElements per primitive with a positive count.
fn multi_mode_elements(
    c: &mut Ctx,
    mode: *const u32,
    count: *const i32,
    ty: u32,
    idx: *const *const c_void,
    n: i32,
    stride: i32,
) {
    let k = usize::try_from(n).unwrap_or(0);
    // SAFETY: GL's contract: both arrays hold `n` values.
    let arrays = unsafe { (ffi::read(count, k), ffi::read(idx, k)) };
    if let (Some(m), (Some(cnt), Some(ix))) = (modes_of(mode, k, stride), arrays) {
        for ((m, cnt), p) in m.into_iter().zip(cnt).zip(ix) {
            if cnt > 0 {
                super::arrays::draw_elements(c, "glMultiModeDrawElementsIBM", m, cnt, ty, p);
            }
        }
    }
}

fn get_pointer(c: &mut Ctx, pname: u32, out: *mut *mut c_void) {
    if let Some(p) = super::select::pointer(c, pname) {
        // SAFETY: GL's contract: `out` has room for one pointer.
        return unsafe { ffi::write(out, &[p]) };
    }
    match c.arrays.pointer_of(pname) {
        Some(p) => {
            // SAFETY: GL's contract: `out` has room for one pointer.
            unsafe { ffi::write(out, &[p.cast_mut().cast()]) }
        }
        None => {
            // Not an array pointer libGL keeps: ffvk answers (0 or INVALID_ENUM).
            let v = c.gl.get_pointer_v(pname).unwrap_or(0);
            // SAFETY: as above.
            unsafe { ffi::write(out, &[v as *mut c_void]) }
        }
    }
}

exports! { procs;
    glGenBuffers(n: i32, out: *mut u32) => |c| gen(c, n, out);
    glGenBuffersARB(n: i32, out: *mut u32) => |c| gen(c, n, out);
    glDeleteBuffers(n: i32, p: *const u32) => |c| delete(c, n, p);
    glDeleteBuffersARB(n: i32, p: *const u32) => |c| delete(c, n, p);
    glIsBuffer(name: u32) -> u8 = 0 => |c| u8::from(c.gl.is_buffer(name));
    glIsBufferARB(name: u32) -> u8 = 0 => |c| u8::from(c.gl.is_buffer(name));
    glBindBuffer(target: u32, name: u32) => |c| bind(c, target, name);
    glBindBufferARB(target: u32, name: u32) => |c| bind(c, target, name);
    glBufferData(target: u32, size: isize, p: *const c_void, usage: u32) => |c| data(c, target, size, p, usage);
    glBufferDataARB(target: u32, size: isize, p: *const c_void, usage: u32) => |c| data(c, target, size, p, usage);
    glBufferSubData(target: u32, offset: isize, size: isize, p: *const c_void) => |c| sub_data(c, target, offset, size, p);
    glBufferSubDataARB(target: u32, offset: isize, size: isize, p: *const c_void) => |c| sub_data(c, target, offset, size, p);
    glGetBufferSubData(target: u32, offset: isize, size: isize, out: *mut c_void) => |c| get_sub_data(c, target, offset, size, out);
    glGetBufferSubDataARB(target: u32, offset: isize, size: isize, out: *mut c_void) => |c| get_sub_data(c, target, offset, size, out);
    glMapBuffer(target: u32, access: u32) -> *mut c_void = std::ptr::null_mut() => |c| map(c, target, access);
    glMapBufferARB(target: u32, access: u32) -> *mut c_void = std::ptr::null_mut() => |c| map(c, target, access);
    glUnmapBuffer(target: u32) -> u8 = 0 => |c| unmap(c, target);
    glMapBufferRange(target: u32, offset: isize, length: isize, access: u32) -> *mut c_void = std::ptr::null_mut() => |c| map_range(c, target, offset, length, access);
    glFlushMappedBufferRange(target: u32, offset: isize, length: isize) => |c| flush_range(c, target, offset, length);
    glUnmapBufferARB(target: u32) -> u8 = 0 => |c| unmap(c, target);
    glGetBufferParameteriv(target: u32, pname: u32, out: *mut i32) => |c| param(c, target, pname, out);
    glGetBufferParameterivARB(target: u32, pname: u32, out: *mut i32) => |c| param(c, target, pname, out);
    glGetBufferPointerv(target: u32, pname: u32, out: *mut *mut c_void) => |c| map_pointer(c, target, pname, out);
    glGetBufferPointervARB(target: u32, pname: u32, out: *mut *mut c_void) => |c| map_pointer(c, target, pname, out);
    glInterleavedArrays(format: u32, stride: i32, p: *const c_void) => |c| interleaved(c, format, stride, p);
    glMultiDrawArrays(mode: u32, first: *const i32, count: *const i32, n: i32) => |c| multi_arrays(c, mode, first, count, n);
    glMultiDrawElements(mode: u32, count: *const i32, ty: u32, idx: *const *const c_void, n: i32) => |c| multi_elements(c, mode, count, ty, idx, n);
    glGetPointerv(pname: u32, out: *mut *mut c_void) => |c| get_pointer(c, pname, out);
    glMultiModeDrawArraysIBM(mode: *const u32, first: *const i32, count: *const i32, n: i32, stride: i32) => |c| multi_mode_arrays(c, mode, first, count, n, stride);
    glMultiModeDrawElementsIBM(mode: *const u32, count: *const i32, ty: u32, idx: *const *const c_void, n: i32, stride: i32) => |c| multi_mode_elements(c, mode, count, ty, idx, n, stride);
}

/// `n` bytes of the bound PIXEL_UNPACK_BUFFER from offset `p` (GL 2.1 §3.6: image
/// pointers are offsets while one is bound), or None when no unpack buffer is bound.
pub(super) fn unpack_bytes(c: &mut Ctx, p: *const c_void, n: usize) -> Option<Vec<u8>> {
    if c.arrays.unpack_buffer == 0 {
        return None;
    }
    let len = isize::try_from(n).unwrap_or(isize::MAX);
    Some(c.gl.get_buffer_sub_data(gl::PIXEL_UNPACK_BUFFER, p as isize, len))
}
