//! Colour index, glRasterPos4/glWindowPos3, texture priorities and residency,
//! glDrawBuffers, glSampleCoverage, the client attribute stack and the imaging subset.

use std::ffi::c_void;

use ffvk::{gl, ArrayData, Gl};
use ffvk_gl::ImagingCall;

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

// The imaging subset takes no parameters here: every call is INVALID_OPERATION whatever
// its arguments (as on Mesa), and extra C arguments are harmless (see `crate::stubs`).
exports! { procs_imaging;
    glColorTable() => |c| c.gl.imaging(ImagingCall::ColorTable);
    glColorTableParameterfv() => |c| c.gl.imaging(ImagingCall::ColorTableParameterfv);
    glColorTableParameteriv() => |c| c.gl.imaging(ImagingCall::ColorTableParameteriv);
    glCopyColorTable() => |c| c.gl.imaging(ImagingCall::CopyColorTable);
    glGetColorTable() => |c| c.gl.imaging(ImagingCall::GetColorTable);
    glGetColorTableParameterfv() => |c| c.gl.imaging(ImagingCall::GetColorTableParameterfv);
    glGetColorTableParameteriv() => |c| c.gl.imaging(ImagingCall::GetColorTableParameteriv);
    glColorSubTable() => |c| c.gl.imaging(ImagingCall::ColorSubTable);
    glCopyColorSubTable() => |c| c.gl.imaging(ImagingCall::CopyColorSubTable);
    glHistogram() => |c| c.gl.imaging(ImagingCall::Histogram);
    glResetHistogram() => |c| c.gl.imaging(ImagingCall::ResetHistogram);
    glGetHistogram() => |c| c.gl.imaging(ImagingCall::GetHistogram);
    glGetHistogramParameterfv() => |c| c.gl.imaging(ImagingCall::GetHistogramParameterfv);
    glGetHistogramParameteriv() => |c| c.gl.imaging(ImagingCall::GetHistogramParameteriv);
    glMinmax() => |c| c.gl.imaging(ImagingCall::Minmax);
    glResetMinmax() => |c| c.gl.imaging(ImagingCall::ResetMinmax);
    glGetMinmax() => |c| c.gl.imaging(ImagingCall::GetMinmax);
    glGetMinmaxParameterfv() => |c| c.gl.imaging(ImagingCall::GetMinmaxParameterfv);
    glGetMinmaxParameteriv() => |c| c.gl.imaging(ImagingCall::GetMinmaxParameteriv);
}
