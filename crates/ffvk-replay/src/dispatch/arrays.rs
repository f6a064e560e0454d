//! Client-side vertex arrays and the draws that read them.
//!
//! apitrace does not record a `glVertexPointer` that points at user memory
//! when the program makes it; just before each draw it emits *fake* pointer
//! calls whose pointer argument is a blob holding the bytes the draw reads
//! (from the pointer up to the last vertex used). The trait copies arrays at
//! the pointer call too, so the fake calls map one to one. A pointer that is
//! not a blob is an offset into a buffer object, which ffvk does not have.
//!
//! The trait takes FLOAT arrays; other types are converted here (colours and
//! normals of integer types normalised, as GL does) into tightly packed floats.

use ffvk_gl::{consts as gl, GLenum, Gl};

use super::{unsupported_because, GlState, Outcome};
use crate::args::{Args, ReplayError, Result};

/// How many complete elements each client array holds (for bounds checks:
/// a draw past the recorded bytes means the trace is corrupt).
#[derive(Debug, Default)]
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

/// Decodes `bytes` (native-endian, as recorded) into tightly packed floats:
/// `size` components per element, `stride` bytes apart (0 = packed).
fn to_floats(bytes: &[u8], size: usize, ty: GLenum, stride: usize, normalise: bool) -> Option<Vec<f32>> {
    let comp = type_size(ty)?;
    let elem = comp * size;
    let stride = if stride == 0 { elem } else { stride };
    if elem == 0 || bytes.len() < elem {
        return Some(Vec::new());
    }
    let count = (bytes.len() - elem) / stride + 1;
    let mut out = Vec::with_capacity(count * size);
    for e in 0..count {
        for c in 0..size {
            let at = e * stride + c * comp;
            let b = &bytes[at..at + comp];
            let x = match ty {
                gl::FLOAT => f64::from(f32::from_ne_bytes(b.try_into().ok()?)),
                gl::DOUBLE => f64::from_ne_bytes(b.try_into().ok()?),
                gl::BYTE => f64::from(b[0] as i8),
                gl::UNSIGNED_BYTE => f64::from(b[0]),
                gl::SHORT => f64::from(i16::from_ne_bytes(b.try_into().ok()?)),
                gl::UNSIGNED_SHORT => f64::from(u16::from_ne_bytes(b.try_into().ok()?)),
                gl::INT => f64::from(i32::from_ne_bytes(b.try_into().ok()?)),
                _ => f64::from(u32::from_ne_bytes(b.try_into().ok()?)),
            };
            let x = if normalise { ffvk_gl::pixels::normalize_int(ty, x) } else { x };
            out.push(x as f32);
        }
    }
    Some(out)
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
            let data = match pointer_floats(a, 3, size, ty, stride, name == "glColorPointer")? {
                Ok(d) => d,
                Err(why) => return Ok(Some(why)),
            };
            match name {
                "glVertexPointer" => {
                    st.arrays.vertex_len = if size > 0 { data.len() / size as usize } else { 0 };
                    g.vertex_pointer(size, 0, &data)
                }
                "glColorPointer" => g.color_pointer(size, 0, &data),
                _ => g.tex_coord_pointer(size, 0, &data),
            }
        }
        "glNormalPointer" => {
            let (ty, stride) = (a.u(0)?, a.i(1)?);
            let data = match pointer_floats(a, 2, 3, ty, stride, true)? {
                Ok(d) => d,
                Err(why) => return Ok(Some(why)),
            };
            g.normal_pointer(0, &data);
        }
        "glDrawArrays" => {
            let (mode, first, count) = (a.u(0)?, a.i(1)?, a.i(2)?);
            if count > 0 && first >= 0 && st.arrays.vertex_enabled {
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
            // glDrawRangeElements' end < start is INVALID_VALUE before anything else; the
            // trait has no range draw, so a draw with the same first check stands in.
            if shift == 2 && a.u(2)? < a.u(1)? {
                g.draw_arrays(mode, 0, -1);
                return Ok(Some(Outcome::Done));
            }
            if count < 0 || !matches!(ty, gl::UNSIGNED_BYTE | gl::UNSIGNED_SHORT | gl::UNSIGNED_INT) {
                // The typed draw makes GL's checks in Mesa's order (count, mode, type).
                g.draw_elements_typed(mode, count, ty, &[]);
                return Ok(Some(Outcome::Done));
            }
            let Ok(bytes) = a.blob(3 + shift) else { return Ok(Some(unsupported_because(a, "buffer object"))) };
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
            if st.arrays.vertex_enabled {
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

/// The floats of a pointer call's array argument, or the coverage outcome
/// when the array lives in a buffer object or has a type ffvk cannot take.
fn pointer_floats(
    a: &Args,
    arg: usize,
    size: i32,
    ty: GLenum,
    stride: i32,
    normalise: bool,
) -> Result<std::result::Result<Vec<f32>, Outcome>> {
    let Ok(bytes) = a.blob(arg) else { return Ok(Err(unsupported_because(a, "buffer object"))) };
    let bytes = bytes.unwrap_or(&[]);
    if !(1..=4).contains(&size) || stride < 0 {
        // Invalid per GL: hand ffvk the values so it raises the error.
        return Ok(Ok(Vec::new()));
    }
    match to_floats(bytes, size as usize, ty, stride as usize, normalise) {
        Some(v) => Ok(Ok(v)),
        None => Ok(Err(unsupported_because(a, "array type"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn converts_strided_and_normalised() {
        let bytes: Vec<u8> = [1.0f32, 2.0, 9.0, 3.0, 4.0].iter().flat_map(|f| f.to_ne_bytes()).collect();
        // Two 2-component elements, 12 bytes apart; the trailing partial stride is not needed.
        assert_eq!(to_floats(&bytes[..20], 2, gl::FLOAT, 12, false).unwrap(), vec![1.0, 2.0, 3.0, 4.0]);
        assert_eq!(to_floats(&[255, 0], 2, gl::UNSIGNED_BYTE, 0, true).unwrap(), vec![1.0, 0.0]);
        assert!(to_floats(&[0; 4], 1, 0x1234, 0, false).is_none());
        assert!(to_floats(&[0; 3], 1, gl::FLOAT, 0, false).unwrap().is_empty());
    }
}
