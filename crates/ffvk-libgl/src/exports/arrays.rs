//! Client-array state and the draws that read the arrays (see [`crate::arrays`]).

use std::ffi::c_void;

use ffvk::{gl, ArrayData, Gl};

use super::exports;
use crate::arrays::Kind;
use crate::{ffi, Ctx};

/// Stores a pointer call's array (nothing is read until a draw); with an ARRAY_BUFFER
/// bound the pointer is an offset, handed to ffvk at once (it reads the buffer).
pub(super) fn pointer(c: &mut Ctx, kind: Kind, size: i32, ty: u32, stride: i32, p: *const c_void) {
    let e = c.arrays.set(kind, size, ty, stride, p.cast());
    if e != gl::NO_ERROR {
        return c.record(e);
    }
    if c.arrays.array_buffer != 0 {
        let at = ArrayData::Offset(p as usize);
        match kind {
            Kind::Vertex => c.gl.vertex_pointer_data(size, ty, stride, at),
            Kind::Normal => c.gl.normal_pointer_data(ty, stride, at),
            Kind::Color => c.gl.color_pointer_data(size, ty, stride, at),
            Kind::TexCoord => c.gl.tex_coord_pointer_data(size, ty, stride, at),
            Kind::Secondary => c.gl.secondary_color_pointer_data(size, ty, stride, at),
            Kind::FogCoord => c.gl.fog_coord_pointer_data(ty, stride, at),
            Kind::EdgeFlag => c.gl.edge_flag_pointer_data(stride, at),
        }
    }
}

/// Reads `count` indices of `ty` at `p` as u32.
unsafe fn indices(count: i32, ty: u32, p: *const c_void) -> Result<Vec<u32>, u32> {
    let n = usize::try_from(count).map_err(|_| gl::INVALID_VALUE)?;
    // SAFETY: GL's contract: `p` holds `count` indices of `ty` (each of the three types).
    let v = unsafe {
        match ty {
            gl::UNSIGNED_BYTE => ffi::read(p.cast::<u8>(), n).map(|v| v.into_iter().map(u32::from).collect()),
            gl::UNSIGNED_SHORT => ffi::read(p.cast::<u16>(), n).map(|v| v.into_iter().map(u32::from).collect()),
            gl::UNSIGNED_INT => ffi::read(p.cast::<u32>(), n),
            _ => return Err(gl::INVALID_ENUM),
        }
    };
    // NULL without a bound element buffer (ffvk has none) is not memory GL may read.
    v.ok_or(gl::INVALID_OPERATION)
}

/// Uploads `n` elements of every enabled array, or records why the draw cannot read them.
fn upload(c: &mut Ctx, name: &str, n: usize) -> bool {
    if c.arrays.null_enabled() {
        crate::current::report_once(&format!("{name}: an enabled client array is NULL, GL_INVALID_OPERATION recorded"));
        c.record(gl::INVALID_OPERATION);
        return false;
    }
    c.arrays.upload(&mut c.gl, n);
    true
}

pub(super) fn draw_elements(c: &mut Ctx, name: &str, mode: u32, count: i32, ty: u32, p: *const c_void) {
    if c.arrays.element_buffer != 0 {
        // Indices in the element buffer: read back to size the client arrays' upload.
        let per = match ty {
            gl::UNSIGNED_BYTE => 1,
            gl::UNSIGNED_SHORT => 2,
            _ => 4,
        };
        let want = isize::try_from(count.max(0) as usize * per).unwrap_or(isize::MAX);
        let bytes = c.gl.get_buffer_sub_data(gl::ELEMENT_ARRAY_BUFFER, p as isize, want);
        let max = bytes
            .chunks_exact(per)
            .map(|b| match per {
                1 => u32::from(b[0]),
                2 => u32::from(u16::from_ne_bytes([b[0], b[1]])),
                _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            })
            .max();
        let n = max.map_or(0, |m| m as usize + 1);
        if upload(c, name, n) {
            c.gl.draw_elements_data(mode, count, ty, ArrayData::Offset(p as usize));
        }
        return;
    }
    // SAFETY: GL's contract, see `indices`.
    match unsafe { indices(count, ty, p) } {
        Err(e) => c.record(e),
        Ok(ix) => {
            let n = ix.iter().max().map_or(0, |&m| m as usize + 1);
            if upload(c, name, n) {
                if n > usize::from(u16::MAX) {
                    c.gl.draw_elements_u32(mode, &ix)
                } else {
                    c.gl.draw_elements_u16(mode, &ix.iter().map(|&i| i as u16).collect::<Vec<_>>())
                }
            }
        }
    }
}

exports! { procs;
    glEnableClientState(a: u32) => |c| { c.arrays.set_enabled(a, true); c.gl.enable_client_state(a) };
    glDisableClientState(a: u32) => |c| { c.arrays.set_enabled(a, false); c.gl.disable_client_state(a) };
    glClientActiveTexture(unit: u32) => |c| client_active(c, unit);
    glClientActiveTextureARB(unit: u32) => |c| client_active(c, unit);
    glVertexPointer(size: i32, ty: u32, stride: i32, p: *const c_void) => |c| pointer(c, Kind::Vertex, size, ty, stride, p);
    glNormalPointer(ty: u32, stride: i32, p: *const c_void) => |c| pointer(c, Kind::Normal, 3, ty, stride, p);
    glColorPointer(size: i32, ty: u32, stride: i32, p: *const c_void) => |c| pointer(c, Kind::Color, size, ty, stride, p);
    glTexCoordPointer(size: i32, ty: u32, stride: i32, p: *const c_void) => |c| pointer(c, Kind::TexCoord, size, ty, stride, p);
    glSecondaryColorPointer(size: i32, ty: u32, stride: i32, p: *const c_void) => |c| pointer(c, Kind::Secondary, size, ty, stride, p);
    glSecondaryColorPointerEXT(size: i32, ty: u32, stride: i32, p: *const c_void) => |c| pointer(c, Kind::Secondary, size, ty, stride, p);
    glEdgeFlagPointer(stride: i32, p: *const c_void) => |c| pointer(c, Kind::EdgeFlag, 1, gl::UNSIGNED_BYTE, stride, p);
    glFogCoordPointer(ty: u32, stride: i32, p: *const c_void) => |c| pointer(c, Kind::FogCoord, 1, ty, stride, p);
    glFogCoordPointerEXT(ty: u32, stride: i32, p: *const c_void) => |c| pointer(c, Kind::FogCoord, 1, ty, stride, p);
    glDrawArrays(mode: u32, first: i32, count: i32) => |c| draw_arrays(c, mode, first, count);
    glDrawElements(mode: u32, count: i32, ty: u32, p: *const c_void) => |c| draw_elements(c, "glDrawElements", mode, count, ty, p);
    glDrawRangeElements(mode: u32, start: u32, end: u32, count: i32, ty: u32, p: *const c_void) => |c| {
        if end < start {
            c.record(gl::INVALID_VALUE)
        } else {
            draw_elements(c, "glDrawRangeElements", mode, count, ty, p)
        }
    };
    glArrayElement(i: i32) => |c| match usize::try_from(i) {
        Ok(_) if c.arrays.buffer_enabled() => {
            crate::current::report_once("glArrayElement: arrays in buffer objects are not read by this call; element skipped")
        }
        Ok(i) if !c.arrays.null_enabled() => c.arrays.array_element(&mut c.gl, i),
        Ok(_) => c.record(gl::INVALID_OPERATION),
        Err(_) => c.record(gl::INVALID_VALUE),
    };
}

/// glDrawArrays: the client arrays' elements uploaded, then ffvk's draw.
pub(super) fn draw_arrays(c: &mut Ctx, mode: u32, first: i32, count: i32) {
    let n = usize::try_from(first.max(0)).unwrap_or(0).saturating_add(usize::try_from(count).unwrap_or(0));
    if upload(c, "glDrawArrays", n) {
        c.gl.draw_arrays(mode, first, count)
    }
}

fn client_active(c: &mut Ctx, unit: u32) {
    let i = unit.wrapping_sub(gl::TEXTURE0) as usize;
    if i < crate::arrays::UNITS {
        c.arrays.unit = i;
    }
    c.gl.client_active_texture(unit);
}
