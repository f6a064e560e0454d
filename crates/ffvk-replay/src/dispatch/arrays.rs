//! Client-side vertex arrays and the draws that read them.
//!
//! apitrace does not record a `glVertexPointer` that points at user memory
//! when the program makes it; just before each draw it emits *fake* pointer
//! calls whose pointer argument is a blob holding the bytes the draw reads
//! (from the pointer up to the last vertex used). The trait copies arrays at
//! the pointer call too, so the fake calls map one to one. A pointer that is
//! not a blob, while a buffer is bound, is an offset into that buffer object
//! ([`ArrayData::Offset`]). Every GL type goes to ffvk as recorded.

use ffvk_gl::{consts as gl, ArrayData, GLenum, Gl};

use super::{unsupported_because, GlState, Outcome};
use crate::args::{Args, ReplayError, Result};

/// How many complete elements each client array holds (for bounds checks:
/// a draw past the recorded bytes means the trace is corrupt).
#[derive(Clone, Debug, Default)]
pub struct ClientArrays {
    /// Vertex array elements, when the array is enabled.
    vertex_enabled: bool,
    vertex_len: usize,
}

/// Bytes of one component of `ty`, or `None` for types the arrays cannot hold.
fn type_size(ty: GLenum) -> Option<usize> {
    Some(match ty {
        gl::BYTE | gl::UNSIGNED_BYTE => 1,
        gl::SHORT | gl::UNSIGNED_SHORT => 2,
        gl::INT | gl::UNSIGNED_INT | gl::FLOAT => 4,
        gl::DOUBLE => 8,
        _ => return None,
    })
}

/// Dispatches the area's calls.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, st: &mut GlState) -> Result<Option<Outcome>> {
    match name {
        "glEnableClientState" => {
            let array = a.u(0)?;
            if array == gl::VERTEX_ARRAY {
                st.arrays.vertex_enabled = true;
            }
            g.enable_client_state(array);
        }
        "glDisableClientState" => {
            let array = a.u(0)?;
            if array == gl::VERTEX_ARRAY {
                st.arrays.vertex_enabled = false;
            }
            g.disable_client_state(array);
        }
        "glClientActiveTexture" => g.client_active_texture(a.u(0)?),
        "glVertexPointer" | "glColorPointer" | "glTexCoordPointer" => {
            let (size, ty, stride) = (a.i(0)?, a.u(1)?, a.i(2)?);
            let data = match array_data(a, 3, st.buffers.array)? {
                Ok(d) => d,
                Err(why) => return Ok(Some(why)),
            };
            match name {
                "glVertexPointer" => {
                    st.arrays.vertex_len = elements(&data, size, ty, stride);
                    g.vertex_pointer_data(size, ty, stride, data)
                }
                "glColorPointer" => g.color_pointer_data(size, ty, stride, data),
                _ => g.tex_coord_pointer_data(size, ty, stride, data),
            }
        }
        "glSecondaryColorPointer" | "glSecondaryColorPointerEXT" => {
            let (size, ty, stride) = (a.i(0)?, a.u(1)?, a.i(2)?);
            let data = match array_data(a, 3, st.buffers.array)? {
                Ok(d) => d,
                Err(why) => return Ok(Some(why)),
            };
            g.secondary_color_pointer_data(size, ty, stride, data);
        }
        "glEdgeFlagPointer" => {
            let stride = a.i(0)?;
            let data = match array_data(a, 1, st.buffers.array)? {
                Ok(d) => d,
                Err(why) => return Ok(Some(why)),
            };
            g.edge_flag_pointer_data(stride, data);
        }
        "glFogCoordPointer" | "glFogCoordPointerEXT" => {
            let (ty, stride) = (a.u(0)?, a.i(1)?);
            let data = match array_data(a, 2, st.buffers.array)? {
                Ok(d) => d,
                Err(why) => return Ok(Some(why)),
            };
            g.fog_coord_pointer_data(ty, stride, data);
        }
        "glNormalPointer" => {
            let (ty, stride) = (a.u(0)?, a.i(1)?);
            let data = match array_data(a, 2, st.buffers.array)? {
                Ok(d) => d,
                Err(why) => return Ok(Some(why)),
            };
            g.normal_pointer_data(ty, stride, data);
        }
        "glInterleavedArrays" => {
            let (format, stride) = (a.u(0)?, a.i(1)?);
            let data = match array_data(a, 2, st.buffers.array)? {
                Ok(d) => d,
                Err(why) => return Ok(Some(why)),
            };
            st.arrays.vertex_enabled = true;
            st.arrays.vertex_len = usize::MAX;
            g.interleaved_arrays(format, stride, data);
        }
        "glArrayElement" => g.array_element(a.i(0)?),
        "glMultiDrawElements" => {
            // (mode, count[], type, indices[], drawcount): each list a recorded blob, or
            // an offset into the bound element buffer.
            let (mode, ty, n) = (a.u(0)?, a.u(2)?, a.i(4)?.max(0) as usize);
            let count: Vec<i32> = a.uints(1)?.into_iter().take(n).map(|v| v as i32).collect();
            let Some(lists) = a.value(3)?.as_array() else {
                return Ok(Some(unsupported_because(a, "index lists not recorded")));
            };
            let mut data = Vec::with_capacity(n);
            for v in lists.iter().take(n) {
                match v {
                    ffvk_trace::Value::Blob(b) => data.push(ArrayData::Client(b)),
                    other if st.buffers.element != 0 => {
                        data.push(ArrayData::Offset(other.as_pointer().unwrap_or(0) as usize))
                    }
                    _ => return Ok(Some(unsupported_because(a, "index lists not recorded"))),
                }
            }
            g.multi_draw_elements(mode, &count, ty, &data);
        }
        "glMultiDrawArrays" => {
            let (mode, n) = (a.u(0)?, a.i(3)?.max(0) as usize);
            let first: Vec<i32> = a.uints(1)?.into_iter().take(n).map(|v| v as i32).collect();
            let count: Vec<i32> = a.uints(2)?.into_iter().take(n).map(|v| v as i32).collect();
            g.multi_draw_arrays(mode, &first, &count);
        }
        "glMultiModeDrawArraysIBM" => {
            // (mode[], first[], count[], primcount, modestride): apitrace records the modes
            // as primcount enums, read with the stride already.
            let n = a.i(3)?.max(0) as usize;
            let modes: Vec<GLenum> = a.uints(0)?.into_iter().take(n).collect();
            let first: Vec<i32> = a.uints(1)?.into_iter().take(n).map(|v| v as i32).collect();
            let count: Vec<i32> = a.uints(2)?.into_iter().take(n).map(|v| v as i32).collect();
            g.multi_mode_draw_arrays(&modes, &first, &count);
        }
        "glMultiModeDrawElementsIBM" => {
            // (mode[], count[], type, indices[], primcount, modestride).
            let (ty, n) = (a.u(2)?, a.i(4)?.max(0) as usize);
            let modes: Vec<GLenum> = a.uints(0)?.into_iter().take(n).collect();
            let count: Vec<i32> = a.uints(1)?.into_iter().take(n).map(|v| v as i32).collect();
            let Some(lists) = a.value(3)?.as_array() else {
                return Ok(Some(unsupported_because(a, "index lists not recorded")));
            };
            let mut data = Vec::with_capacity(n);
            for v in lists.iter().take(n) {
                match v {
                    ffvk_trace::Value::Blob(b) => data.push(ArrayData::Client(b)),
                    other if st.buffers.element != 0 => {
                        data.push(ArrayData::Offset(other.as_pointer().unwrap_or(0) as usize))
                    }
                    _ => return Ok(Some(unsupported_because(a, "index lists not recorded"))),
                }
            }
            g.multi_mode_draw_elements(&modes, &count, ty, &data);
        }
        "glDrawArrays" => {
            let (mode, first, count) = (a.u(0)?, a.i(1)?, a.i(2)?);
            if count > 0 && first >= 0 && st.arrays.vertex_enabled && st.arrays.vertex_len != usize::MAX {
                let end = first as usize + count as usize;
                if end > st.arrays.vertex_len {
                    return Err(ReplayError::at(
                        a.call,
                        format!("draws vertices up to {end} but the recorded array holds {}", st.arrays.vertex_len),
                    ));
                }
            }
            g.draw_arrays(mode, first, count);
        }
        "glDrawElements" | "glDrawRangeElements" => {
            // glDrawRangeElements(mode, start, end, count, type, indices).
            let shift = if name == "glDrawRangeElements" { 2 } else { 0 };
            let (mode, count, ty) = (a.u(0)?, a.i(1 + shift)?, a.u(2 + shift)?);
            // glDrawRangeElements' end < start is INVALID_VALUE before anything else.
            if shift == 2 && a.u(2)? < a.u(1)? {
                g.draw_range_elements(mode, a.u(1)?, a.u(2)?, count, ty, ArrayData::Client(&[]));
                return Ok(Some(Outcome::Done));
            }
            if count < 0 || !matches!(ty, gl::UNSIGNED_BYTE | gl::UNSIGNED_SHORT | gl::UNSIGNED_INT) {
                // The typed draw makes GL's checks in Mesa's order (count, mode, type).
                g.draw_elements_typed(mode, count, ty, &[]);
                return Ok(Some(Outcome::Done));
            }
            if st.buffers.element != 0 {
                // Indices are an offset into the bound element buffer.
                let offset = a.value(3 + shift)?.as_pointer().unwrap_or(0) as usize;
                if shift == 2 {
                    g.draw_range_elements(mode, a.u(1)?, a.u(2)?, count, ty, ArrayData::Offset(offset));
                } else {
                    g.draw_elements_data(mode, count, ty, ArrayData::Offset(offset));
                }
                return Ok(Some(Outcome::Done));
            }
            let Ok(bytes) = a.blob(3 + shift) else { return Ok(Some(unsupported_because(a, "index pointer"))) };
            let bytes = bytes.unwrap_or(&[]);
            let count = count as usize;
            let indices: Vec<u32> = match ty {
                gl::UNSIGNED_BYTE => bytes.iter().map(|&b| u32::from(b)).collect(),
                gl::UNSIGNED_SHORT => {
                    bytes.chunks_exact(2).map(|c| u32::from(u16::from_ne_bytes([c[0], c[1]]))).collect()
                }
                gl::UNSIGNED_INT => {
                    bytes.chunks_exact(4).map(|c| u32::from_ne_bytes([c[0], c[1], c[2], c[3]])).collect()
                }
                // Rejected above.
                _ => return Ok(Some(Outcome::Done)),
            };
            if indices.len() < count {
                return Err(ReplayError::at(
                    a.call,
                    format!("{count} indices drawn but only {} recorded", indices.len()),
                ));
            }
            let indices = &indices[..count];
            if st.arrays.vertex_enabled && st.arrays.vertex_len != usize::MAX {
                if let Some(&max) = indices.iter().max() {
                    if max as usize >= st.arrays.vertex_len {
                        return Err(ReplayError::at(
                            a.call,
                            format!("index {max} beyond the recorded array of {}", st.arrays.vertex_len),
                        ));
                    }
                }
            }
            if ty == gl::UNSIGNED_INT {
                g.draw_elements_u32(mode, indices);
            } else {
                let short: Vec<u16> = indices.iter().map(|&i| i as u16).collect();
                g.draw_elements_u16(mode, &short);
            }
        }
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}

/// A pointer call's array: the recorded client bytes, or an offset into the bound
/// ARRAY_BUFFER (`bound`, a trace name), or the coverage outcome when neither.
fn array_data<'a>(a: &Args<'a>, arg: usize, bound: u32) -> Result<std::result::Result<ArrayData<'a>, Outcome>> {
    if let Ok(bytes) = a.blob(arg) {
        if bound == 0 || bytes.is_some() {
            return Ok(Ok(ArrayData::Client(bytes.unwrap_or(&[]))));
        }
    }
    match a.value(arg)?.as_pointer() {
        Some(offset) if bound != 0 => Ok(Ok(ArrayData::Offset(offset as usize))),
        _ => Ok(Err(unsupported_because(a, "client memory not recorded"))),
    }
}

/// Whole elements in a recorded array (usize::MAX for a buffer's: ffvk bounds those).
fn elements(data: &ArrayData<'_>, size: i32, ty: GLenum, stride: i32) -> usize {
    let ArrayData::Client(bytes) = data else { return usize::MAX };
    let (Some(comp), true) = (type_size(ty), size > 0 && stride >= 0) else { return 0 };
    let elem = comp * size as usize;
    let stride = if stride == 0 { elem } else { stride as usize };
    if bytes.len() < elem {
        0
    } else {
        (bytes.len() - elem) / stride + 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_strided_elements() {
        let d = [0u8; 20];
        // Two 2-float elements 12 bytes apart; the trailing partial stride is not needed.
        assert_eq!(elements(&ArrayData::Client(&d), 2, gl::FLOAT, 12), 2);
        assert_eq!(elements(&ArrayData::Client(&d[..3]), 1, gl::FLOAT, 0), 0);
        assert_eq!(elements(&ArrayData::Client(&d), 1, 0x1234, 0), 0);
        assert_eq!(elements(&ArrayData::Offset(4), 3, gl::FLOAT, 0), usize::MAX);
    }
}
