//! The convolution calls of GL_ARB_imaging with their C arguments: filter images read from C
//! memory by the unpack state (or from a bound pixel unpack buffer), parameters in every
//! form, the queries written back.

use std::ffi::c_void;

use ffvk::{gl, Gl};
use ffvk_gl::imaging::convolution::{params_from_int, params_to_int};
use ffvk_gl::pixels::image_size;

use super::exports;
use crate::{ffi, Ctx};

/// A `w`×`h` client image at `p` as the unpack state describes it (None: NULL, recorded).
fn image(c: &mut Ctx, w: i32, h: i32, format: u32, ty: u32, p: *const c_void) -> Option<Vec<u8>> {
    let n = match (usize::try_from(w), usize::try_from(h)) {
        (Ok(w), Ok(h)) => image_size(&c.unpack, w, h, format, ty).unwrap_or(0),
        _ => 0,
    };
    if let Some(px) = super::buffers::unpack_bytes(c, p, n) {
        return Some(px);
    }
    // SAFETY: GL's contract: `p` holds the image the unpack state describes.
    unsafe { ffi::bytes(p.cast(), n) }.map(<[u8]>::to_vec)
}

#[allow(clippy::too_many_arguments)] // glSeparableFilter2D's own parameters
fn separable(
    c: &mut Ctx,
    target: u32,
    internal: u32,
    w: i32,
    h: i32,
    f: u32,
    ty: u32,
    r: *const c_void,
    col: *const c_void,
) {
    match (image(c, w, 1, f, ty, r), image(c, h, 1, f, ty, col)) {
        (Some(row), Some(column)) => c.gl.separable_filter_2d(target, internal, w, h, f, ty, &row, &column),
        _ => c.record(gl::INVALID_VALUE),
    }
}

/// `n` values at `p` (4 for the vector parameters, 1 otherwise).
fn values<T: Copy>(pname: u32, p: *const T) -> Option<Vec<T>> {
    let n = if pname == gl::CONVOLUTION_BORDER_MODE { 1 } else { 4 };
    // SAFETY: GL's contract: `p` holds the parameter's values.
    unsafe { ffi::read(p, n) }
}

fn write<T: Copy>(out: *mut T, v: &[T]) {
    if !out.is_null() {
        // SAFETY: GL's contract: `out` has room for the image or values the query returns.
        unsafe { ffi::write(out, v) }
    }
}

exports! { procs;
    glConvolutionFilter1D(target: u32, internal: u32, w: i32, format: u32, ty: u32, p: *const c_void) => |c| match image(c, w, 1, format, ty, p) {
        Some(px) => c.gl.convolution_filter_1d(target, internal, w, format, ty, &px),
        None => c.record(gl::INVALID_VALUE),
    };
    glConvolutionFilter2D(target: u32, internal: u32, w: i32, h: i32, format: u32, ty: u32, p: *const c_void) => |c| match image(c, w, h, format, ty, p) {
        Some(px) => c.gl.convolution_filter_2d(target, internal, w, h, format, ty, &px),
        None => c.record(gl::INVALID_VALUE),
    };
    glSeparableFilter2D(target: u32, internal: u32, w: i32, h: i32, format: u32, ty: u32, row: *const c_void, column: *const c_void) => |c| separable(c, target, internal, w, h, format, ty, row, column);
    glCopyConvolutionFilter1D(target: u32, internal: u32, x: i32, y: i32, w: i32) => |c| c.gl.copy_convolution_filter_1d(target, internal, x, y, w);
    glCopyConvolutionFilter2D(target: u32, internal: u32, x: i32, y: i32, w: i32, h: i32) => |c| c.gl.copy_convolution_filter_2d(target, internal, x, y, w, h);
    glConvolutionParameterf(target: u32, pname: u32, v: f32) => |c| c.gl.convolution_parameter_f(target, pname, v);
    glConvolutionParameteri(target: u32, pname: u32, v: i32) => |c| c.gl.convolution_parameter_f(target, pname, v as f32);
    glConvolutionParameterfv(target: u32, pname: u32, p: *const f32) => |c| match values(pname, p) {
        Some(v) => c.gl.convolution_parameter_fv(target, pname, &v),
        None => c.record(gl::INVALID_VALUE),
    };
    glConvolutionParameteriv(target: u32, pname: u32, p: *const i32) => |c| match values(pname, p) {
        Some(v) => c.gl.convolution_parameter_fv(target, pname, &params_from_int(pname, &v)),
        None => c.record(gl::INVALID_VALUE),
    };
    glGetConvolutionFilter(target: u32, format: u32, ty: u32, out: *mut c_void) => |c| {
        let v = c.gl.get_convolution_filter(target, format, ty);
        write(out.cast::<u8>(), &v)
    };
    glGetSeparableFilter(target: u32, format: u32, ty: u32, row: *mut c_void, column: *mut c_void, _span: *mut c_void) => |c| {
        let (r, col) = c.gl.get_separable_filter(target, format, ty);
        write(row.cast::<u8>(), &r);
        write(column.cast::<u8>(), &col)
    };
    glGetConvolutionParameterfv(target: u32, pname: u32, out: *mut f32) => |c| {
        let v = c.gl.get_convolution_parameter_fv(target, pname);
        write(out, &v)
    };
    glGetConvolutionParameteriv(target: u32, pname: u32, out: *mut i32) => |c| {
        let v = c.gl.get_convolution_parameter_fv(target, pname);
        write(out, &params_to_int(pname, &v))
    };
}
