//! Colour index, glRasterPos4/glWindowPos3, texture priorities and residency,
//! glDrawBuffers, glSampleCoverage, the client attribute stack and the imaging subset.

use std::ffi::c_void;

use ffvk::{gl, ArrayData, Gl};

use super::{exports, forms};
use crate::{ffi, Ctx};

/// What glPushClientAttrib saved of this layer's own client state (pointers and pixel
/// stores it reads C memory with).
#[derive(Debug)]
pub struct SavedClient {
    mask: u32,
    arrays: crate::arrays::ClientArrays,
    unpack: ffvk_gl::pixels::PixelStore,
    pack: ffvk_gl::pixels::PixelStore,
}

fn client_depth(c: &mut Ctx) -> i32 {
    c.gl.get_integer_v(gl::CLIENT_ATTRIB_STACK_DEPTH).first().copied().unwrap_or(0)
}

fn push_client(c: &mut Ctx, mask: u32) {
    let before = client_depth(c);
    c.gl.push_client_attrib(mask);
    if client_depth(c) > before {
        let saved = SavedClient { mask, arrays: c.arrays.clone(), unpack: c.unpack, pack: c.pack };
        c.client_stack.push(saved);
    }
}

fn pop_client(c: &mut Ctx) {
    let before = client_depth(c);
    c.gl.pop_client_attrib();
    if client_depth(c) < before {
        let Some(s) = c.client_stack.pop() else { return };
        if s.mask & gl::CLIENT_VERTEX_ARRAY_BIT != 0 {
            // Pixel-buffer bindings belong to the pixel-store group.
            let (pack_buffer, unpack_buffer) = (c.arrays.pack_buffer, c.arrays.unpack_buffer);
            c.arrays = s.arrays.clone();
            (c.arrays.pack_buffer, c.arrays.unpack_buffer) = (pack_buffer, unpack_buffer);
        }
        if s.mask & gl::CLIENT_PIXEL_STORE_BIT != 0 {
            (c.unpack, c.pack) = (s.unpack, s.pack);
            (c.arrays.pack_buffer, c.arrays.unpack_buffer) = (s.arrays.pack_buffer, s.arrays.unpack_buffer);
        }
    }
}

/// `n` names at `p` (none for a negative `n` or NULL: ffvk records the error).
unsafe fn names(n: i32, p: *const u32) -> Vec<u32> {
    // SAFETY: GL's contract: `p` holds `n` names.
    unsafe { ffi::read(p, usize::try_from(n).unwrap_or(0)) }.unwrap_or_default()
}

forms! { procs_index;
    glIndexd glIndexdv: f64 [i] => |c, v| c.gl.index_f(v[0] as f32);
    glIndexf glIndexfv: f32 [i] => |c, v| c.gl.index_f(v[0] as f32);
    glIndexi glIndexiv: i32 [i] => |c, v| c.gl.index_f(v[0] as f32);
    glIndexs glIndexsv: i16 [i] => |c, v| c.gl.index_f(v[0] as f32);
    glIndexub glIndexubv: u8 [i] => |c, v| c.gl.index_f(v[0] as f32);
    glRasterPos4d glRasterPos4dv: f64 [x, y, z, w] => |c, v| c.gl.raster_pos4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32);
    glRasterPos4f glRasterPos4fv: f32 [x, y, z, w] => |c, v| c.gl.raster_pos4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32);
    glRasterPos4i glRasterPos4iv: i32 [x, y, z, w] => |c, v| c.gl.raster_pos4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32);
    glRasterPos4s glRasterPos4sv: i16 [x, y, z, w] => |c, v| c.gl.raster_pos4f(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32);
    glWindowPos3d glWindowPos3dv: f64 [x, y, z] => |c, v| c.gl.window_pos3f(v[0] as f32, v[1] as f32, v[2] as f32);
    glWindowPos3f glWindowPos3fv: f32 [x, y, z] => |c, v| c.gl.window_pos3f(v[0] as f32, v[1] as f32, v[2] as f32);
    glWindowPos3i glWindowPos3iv: i32 [x, y, z] => |c, v| c.gl.window_pos3f(v[0] as f32, v[1] as f32, v[2] as f32);
    glWindowPos3s glWindowPos3sv: i16 [x, y, z] => |c, v| c.gl.window_pos3f(v[0] as f32, v[1] as f32, v[2] as f32);
}

exports! { procs;
    glClearIndex(i: f32) => |c| c.gl.clear_index(i);
    glIndexMask(mask: u32) => |c| c.gl.index_mask(mask);
    // Nothing reads the index array in RGBA mode: only the offset of a buffer matters.
    glIndexPointer(ty: u32, stride: i32, p: *const c_void) => |c| {
        let data = if c.arrays.array_buffer != 0 { ArrayData::Offset(p as usize) } else { ArrayData::Client(&[]) };
        c.gl.index_pointer(ty, stride, data)
    };
    glPrioritizeTextures(n: i32, t: *const u32, p: *const f32) => |c| {
        // SAFETY: GL's contract: `t` and `p` hold `n` values each.
        let (t, p) = unsafe { (names(n, t), ffi::read(p, usize::try_from(n).unwrap_or(0)).unwrap_or_default()) };
        c.gl.prioritize_textures(n, &t, &p)
    };
    // TRUE leaves `residences` as it is (GL 2.1 §3.8.12); ffvk keeps every texture resident.
    glAreTexturesResident(n: i32, t: *const u32, _residences: *mut u8) -> u8 = 0 => |c| {
        // SAFETY: GL's contract: `t` holds `n` names.
        let t = unsafe { names(n, t) };
        u8::from(c.gl.are_textures_resident(n, &t))
    };
    glSampleCoverage(value: f32, invert: u8) => |c| c.gl.sample_coverage(value, invert != 0);
    glDrawBuffers(n: i32, p: *const u32) => |c| {
        // SAFETY: GL's contract: `p` holds `n` buffers.
        let b = unsafe { names(n, p) };
        c.gl.draw_buffers(n, &b)
    };
    glPushClientAttrib(mask: u32) => |c| push_client(c, mask);
    glPopClientAttrib() => |c| pop_client(c);
}

/// glColorTable / glColorSubTable: `n` entries read from `p` (or the bound unpack buffer).
fn table_data(c: &mut Ctx, n: i32, format: u32, ty: u32, p: *const c_void) -> Option<Vec<u8>> {
    let bytes =
        usize::try_from(n).ok().and_then(|n| ffvk_gl::pixels::image_size(&c.unpack, n, 1, format, ty)).unwrap_or(0);
    if let Some(px) = super::buffers::unpack_bytes(c, p, bytes) {
        return Some(px);
    }
    if bytes == 0 {
        return Some(Vec::new());
    }
    // SAFETY: GL's contract: `p` holds the table the unpack state describes.
    let v = unsafe { ffi::bytes(p.cast(), bytes) }.map(<[u8]>::to_vec);
    if v.is_none() {
        c.record(gl::INVALID_VALUE);
    }
    v
}

/// A query's image written to `out` (or the bound pack buffer at offset `out`).
fn write_image(c: &mut Ctx, data: &[u8], out: *mut c_void) {
    if c.arrays.pack_buffer != 0 {
        return c.gl.buffer_sub_data(gl::PIXEL_PACK_BUFFER, out as isize, data);
    }
    if out.is_null() || data.is_empty() {
        return;
    }
    // SAFETY: GL's contract: `out` has room for the image the pack state describes, which
    // is what `data` holds.
    unsafe { ffi::write(out.cast::<u8>(), data) }
}

/// A parameter query's values written to `out`.
fn write_values<T: Copy>(out: *mut T, v: &[T]) {
    // SAFETY: GL's contract: `out` has room for the parameter's values (4 for the scales
    // and biases, else 1), which is what `v` holds.
    unsafe { ffi::write(out, v) }
}

/// glColorTableParameter*v: 4 values for the two names that take them.
fn table_params<T: Copy>(p: *const T, pname: u32) -> Vec<T> {
    let n = if matches!(pname, gl::COLOR_TABLE_SCALE | gl::COLOR_TABLE_BIAS) { 4 } else { 0 };
    // SAFETY: GL's contract: `p` holds the parameter's values.
    unsafe { ffi::read(p, n) }.unwrap_or_default()
}

// GL_ARB_imaging's colour tables, histogram and minmax, with their arguments.
exports! { procs_imaging_tables;
    glColorTable(t: u32, i: u32, w: i32, f: u32, ty: u32, p: *const c_void) => |c| {
        if let Some(d) = table_data(c, w, f, ty, p) { c.gl.color_table(t, i as i32, w, f, ty, &d) }
    };
    glColorSubTable(t: u32, s: i32, n: i32, f: u32, ty: u32, p: *const c_void) => |c| {
        if let Some(d) = table_data(c, n, f, ty, p) { c.gl.color_sub_table(t, s, n, f, ty, &d) }
    };
    glCopyColorTable(t: u32, i: u32, x: i32, y: i32, w: i32) => |c| c.gl.copy_color_table(t, i as i32, x, y, w);
    glCopyColorSubTable(t: u32, s: i32, x: i32, y: i32, w: i32) => |c| c.gl.copy_color_sub_table(t, s, x, y, w);
    glColorTableParameterfv(t: u32, pn: u32, p: *const f32) => |c| c.gl.color_table_parameter_fv(t, pn, &table_params(p, pn));
    glColorTableParameteriv(t: u32, pn: u32, p: *const i32) => |c| c.gl.color_table_parameter_iv(t, pn, &table_params(p, pn));
    glGetColorTable(t: u32, f: u32, ty: u32, out: *mut c_void) => |c| {
        let d = c.gl.get_color_table(t, f, ty);
        write_image(c, &d, out)
    };
    glGetColorTableParameterfv(t: u32, pn: u32, out: *mut f32) => |c| write_values(out, &c.gl.get_color_table_parameter_fv(t, pn));
    glGetColorTableParameteriv(t: u32, pn: u32, out: *mut i32) => |c| write_values(out, &c.gl.get_color_table_parameter_iv(t, pn));
    glHistogram(t: u32, w: i32, i: u32, sink: u8) => |c| c.gl.histogram(t, w, i as i32, sink != 0);
    glResetHistogram(t: u32) => |c| c.gl.reset_histogram(t);
    glGetHistogram(t: u32, reset: u8, f: u32, ty: u32, out: *mut c_void) => |c| {
        let d = c.gl.get_histogram(t, reset != 0, f, ty);
        write_image(c, &d, out)
    };
    glGetHistogramParameterfv(t: u32, pn: u32, out: *mut f32) => |c| write_values(out, &c.gl.get_histogram_parameter_fv(t, pn));
    glGetHistogramParameteriv(t: u32, pn: u32, out: *mut i32) => |c| write_values(out, &c.gl.get_histogram_parameter_iv(t, pn));
    glMinmax(t: u32, i: u32, sink: u8) => |c| c.gl.minmax(t, i as i32, sink != 0);
    glResetMinmax(t: u32) => |c| c.gl.reset_minmax(t);
    glGetMinmax(t: u32, reset: u8, f: u32, ty: u32, out: *mut c_void) => |c| {
        let d = c.gl.get_minmax(t, reset != 0, f, ty);
        write_image(c, &d, out)
    };
    glGetMinmaxParameterfv(t: u32, pn: u32, out: *mut f32) => |c| write_values(out, &c.gl.get_minmax_parameter_fv(t, pn));
    glGetMinmaxParameteriv(t: u32, pn: u32, out: *mut i32) => |c| write_values(out, &c.gl.get_minmax_parameter_iv(t, pn));
}
