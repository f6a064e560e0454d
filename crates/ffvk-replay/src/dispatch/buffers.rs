//! GL 1.5 buffer objects, replayed through the trait's real calls (names mapped).
//!
//! apitrace records what a program writes into a mapped buffer as fake `memcpy` calls
//! between glMapBuffer and glUnmapBuffer, addressed by the traced mapping's pointer:
//! [`memcpy`] applies them to the mapping's copy, which glUnmapBuffer hands back
//! (glMapBufferRange's mappings too: the traced pointer is the range's start).

use ffvk_gl::{consts as gl, GLenum, Gl};

use super::{GlState, Outcome};
use crate::args::{Args, ReplayError, Result};

/// One mapped buffer: its traced address and the bytes the program sees.
#[derive(Debug)]
pub struct Mapping {
    target: GLenum,
    traced: u64,
    bytes: Vec<u8>,
}

/// Which buffers are bound (trace names), for telling offsets from client pointers.
#[derive(Debug, Default)]
pub struct Bound {
    /// ARRAY_BUFFER.
    pub array: u32,
    /// ELEMENT_ARRAY_BUFFER.
    pub element: u32,
    /// Live mappings.
    pub maps: Vec<Mapping>,
}

fn strip_arb(name: &str) -> &str {
    name.strip_suffix("ARB").unwrap_or(name)
}

/// Dispatches the area's calls.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, st: &mut GlState) -> Result<Option<Outcome>> {
    match strip_arb(name) {
        "glGenBuffers" => {
            let n = a.i(0)?;
            let ours = g.gen_buffers(n);
            for (t, o) in a.uints(1)?.into_iter().zip(ours) {
                st.names.buffers.insert(t, o);
            }
        }
        "glBindBuffer" => {
            let (target, trace) = (a.u(0)?, a.u(1)?);
            let ours = st.names.buffers.get_or_gen(trace, || g.gen_buffers(1).first().copied().unwrap_or(0));
            g.bind_buffer(target, ours);
            match target {
                gl::ARRAY_BUFFER => st.buffers.array = trace,
                gl::ELEMENT_ARRAY_BUFFER => st.buffers.element = trace,
                _ => {}
            }
        }
        "glDeleteBuffers" => {
            let names = a.uints(1)?;
            let ours: Vec<u32> = names.iter().filter_map(|&t| st.names.buffers.remove(t)).collect();
            for t in names {
                if st.buffers.array == t {
                    st.buffers.array = 0;
                }
                if st.buffers.element == t {
                    st.buffers.element = 0;
                }
            }
            g.delete_buffers(&ours);
        }
        "glBufferData" => {
            let (target, size, usage) = (a.u(0)?, a.i64(1)? as isize, a.u(3)?);
            let data = a.blob(2).map_err(|_| ReplayError::at(a.call, "glBufferData data is not recorded"))?;
            g.buffer_data(target, size, data, usage);
        }
        "glBufferSubData" => {
            let (target, offset) = (a.u(0)?, a.i64(1)? as isize);
            let data = a.blob(3)?.unwrap_or(&[]);
            let n = (a.i64(2)?.max(0) as usize).min(data.len());
            g.buffer_sub_data(target, offset, &data[..n]);
        }
        "glMapBuffer" => {
            let (target, access) = (a.u(0)?, a.u(1)?);
            if let (Some(bytes), Some(traced)) = (g.map_buffer(target, access), a.ret_handle()) {
                st.buffers.maps.retain(|m| m.target != target);
                st.buffers.maps.push(Mapping { target, traced, bytes });
            }
        }
        "glUnmapBuffer" => {
            let target = a.u(0)?;
            let i = st.buffers.maps.iter().position(|m| m.target == target);
            let m = i.map(|i| st.buffers.maps.swap_remove(i));
            g.unmap_buffer(target, m.as_ref().map(|m| m.bytes.as_slice()));
        }
        "glMapBufferRange" => {
            let (target, offset, length, access) = (a.u(0)?, a.i64(1)? as isize, a.i64(2)? as isize, a.u(3)?);
            if let (Some(bytes), Some(traced)) = (g.map_buffer_range(target, offset, length, access), a.ret_handle()) {
                st.buffers.maps.retain(|m| m.target != target);
                st.buffers.maps.push(Mapping { target, traced, bytes });
            }
        }
        "glFlushMappedBufferRange" => {
            let (target, offset, length) = (a.u(0)?, a.i64(1)? as isize, a.i64(2)? as isize);
            let m = st.buffers.maps.iter().find(|m| m.target == target);
            g.flush_mapped_buffer_range(target, offset, length, m.map(|m| m.bytes.as_slice()));
        }
        "glGetBufferSubData" | "glGetBufferPointerv" => return Ok(Some(Outcome::Harmless)),
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}

/// apitrace's `memcpy(dest, src, n)` into a mapped buffer; false when `dest` is in no
/// mapping (the call is then not replayed).
pub fn memcpy(a: &Args, st: &mut GlState) -> Result<bool> {
    let dest = a.handle(0)?;
    let src = a.blob(1)?.unwrap_or(&[]);
    for m in &mut st.buffers.maps {
        let Some(off) = dest.checked_sub(m.traced) else { continue };
        let Ok(off) = usize::try_from(off) else { continue };
        if off < m.bytes.len() {
            let n = src.len().min(m.bytes.len() - off);
            m.bytes[off..off + n].copy_from_slice(&src[..n]);
            return Ok(true);
        }
    }
    Ok(false)
}
