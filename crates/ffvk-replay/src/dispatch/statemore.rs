//! Colour index, glRasterPos4/glWindowPos3, texture priorities and residency,
//! glDrawBuffers, glSampleCoverage, the client attribute stack and the imaging subset
//! (GL_ARB_imaging's tables, histogram and minmax replayed; convolution answered as Mesa).

use ffvk_gl::{consts as gl, ArrayData, Gl};

use super::{GlState, Outcome};
use crate::args::{Args, ReplayError, Result};

/// The replayer's own client-side bookkeeping saved by a glPushClientAttrib ffvk took.
#[derive(Debug)]
pub struct SavedClient {
    mask: u32,
    array: u32,
    element: u32,
    arrays: super::arrays::ClientArrays,
    pack_store: std::collections::HashMap<u32, i32>,
}

/// ffvk's GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: the bookkeeping follows exactly the pushes and
/// pops GL takes (none between glBegin and glEnd, none past the limit or below empty).
const MAX_CLIENT_DEPTH: usize = 16;

/// The first value of a scalar or `…v` argument.
fn first(a: &Args, i: usize) -> Result<f64> {
    a.doubles(i)?.first().copied().ok_or_else(|| ReplayError::at(a.call, "an empty vector"))
}

/// `n` components of a `…v` argument.
fn vector(a: &Args, n: usize) -> Result<Vec<f32>> {
    let v = a.floats(0, n)?;
    if v.len() < n {
        return Err(ReplayError::at(a.call, format!("a vector of {} numbers, {n} needed", v.len())));
    }
    Ok(v)
}

/// Dispatches the area's calls (see the module docs).
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, st: &mut GlState) -> Result<Option<Outcome>> {
    if let Some(done) = super::convolution::dispatch(name, a, g)? {
        return Ok(Some(done));
    }
    match name {
        "glIndexd" | "glIndexf" | "glIndexi" | "glIndexs" | "glIndexub" | "glIndexdv" | "glIndexfv" | "glIndexiv"
        | "glIndexsv" | "glIndexubv" => g.index_f(first(a, 0)? as f32),
        "glClearIndex" => g.clear_index(a.f(0)?),
        "glIndexMask" => g.index_mask(a.u(0)?),
        "glIndexPointer" => {
            let (ty, stride) = (a.u(0)?, a.i(1)?);
            // Nothing reads the index array in RGBA mode: the bytes are not needed.
            let data = match a.value(2)?.as_pointer() {
                Some(offset) if st.buffers.array != 0 => ArrayData::Offset(offset as usize),
                _ => ArrayData::Client(&[]),
            };
            g.index_pointer(ty, stride, data)
        }
        "glRasterPos4d" | "glRasterPos4f" | "glRasterPos4i" | "glRasterPos4s" => {
            g.raster_pos4f(a.f(0)?, a.f(1)?, a.f(2)?, a.f(3)?)
        }
        "glRasterPos4dv" | "glRasterPos4fv" | "glRasterPos4iv" | "glRasterPos4sv" => {
            let v = vector(a, 4)?;
            g.raster_pos4f(v[0], v[1], v[2], v[3])
        }
        "glWindowPos3d" | "glWindowPos3f" | "glWindowPos3i" | "glWindowPos3s" => {
            g.window_pos3f(a.f(0)?, a.f(1)?, a.f(2)?)
        }
        "glWindowPos3dv" | "glWindowPos3fv" | "glWindowPos3iv" | "glWindowPos3sv" => {
            let v = vector(a, 3)?;
            g.window_pos3f(v[0], v[1], v[2])
        }
        "glPrioritizeTextures" => {
            let n = a.i(0)?;
            let names: Vec<u32> = a.uints(1)?.into_iter().map(|t| st.names.textures.get(t).unwrap_or(0)).collect();
            g.prioritize_textures(n, &names, &a.floats(2, 0)?)
        }
        "glAreTexturesResident" => {
            let n = a.i(0)?;
            // A trace name ffvk never saw is no object there either: 0 gets the same error.
            let names: Vec<u32> = a.uints(1)?.into_iter().map(|t| st.names.textures.get(t).unwrap_or(0)).collect();
            g.are_textures_resident(n, &names);
        }
        "glSampleCoverage" => g.sample_coverage(a.f(0)?, a.b(1)?),
        "glDrawBuffers" => g.draw_buffers(a.i(0)?, &a.uints(1)?),
        "glPushClientAttrib" => {
            let mask = a.u(0)?;
            g.push_client_attrib(mask);
            if !st.in_begin && st.client_stack.len() < MAX_CLIENT_DEPTH {
                st.client_stack.push(SavedClient {
                    mask,
                    array: st.buffers.array,
                    element: st.buffers.element,
                    arrays: st.arrays.clone(),
                    pack_store: st.pack_store.clone(),
                });
            }
        }
        "glPopClientAttrib" => {
            g.pop_client_attrib();
            if !st.in_begin {
                if let Some(s) = st.client_stack.pop() {
                    if s.mask & gl::CLIENT_VERTEX_ARRAY_BIT != 0 {
                        (st.buffers.array, st.buffers.element, st.arrays) = (s.array, s.element, s.arrays);
                    }
                    if s.mask & gl::CLIENT_PIXEL_STORE_BIT != 0 {
                        st.pack_store = s.pack_store;
                    }
                }
            }
        }
        // GL_ARB_imaging's colour tables, histogram and minmax, with their arguments.
        "glColorTable" | "glColorSubTable" => {
            let (target, a1, a2, format, ty) = (a.u(0)?, a.i(1)?, a.i(2)?, a.u(3)?, a.u(4)?);
            let sub = name.starts_with("glColorSub");
            let bytes = match super::pbo::unpack_bytes(a, 5, g)? {
                Some(b) => b,
                None => a.blob(5).ok().flatten().map(<[u8]>::to_vec).unwrap_or_default(),
            };
            if sub {
                g.color_sub_table(target, a1, a2, format, ty, &bytes)
            } else {
                g.color_table(target, a1, a2, format, ty, &bytes)
            }
        }
        "glCopyColorTable" => g.copy_color_table(a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.i(4)?),
        "glCopyColorSubTable" => g.copy_color_sub_table(a.u(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.i(4)?),
        "glColorTableParameterfv" => g.color_table_parameter_fv(a.u(0)?, a.u(1)?, &a.floats(2, 0)?),
        "glColorTableParameteriv" => {
            let v: Vec<i32> = a.doubles(2)?.into_iter().map(|x| x as i32).collect();
            g.color_table_parameter_iv(a.u(0)?, a.u(1)?, &v)
        }
        // The queries' results went to the program's memory; running them keeps the
        // error state (and GetHistogram/GetMinmax's reset) the program's.
        "glGetColorTable" => {
            let _ = g.get_color_table(a.u(0)?, a.u(1)?, a.u(2)?);
        }
        "glGetColorTableParameterfv" => {
            let _ = g.get_color_table_parameter_fv(a.u(0)?, a.u(1)?);
        }
        "glGetColorTableParameteriv" => {
            let _ = g.get_color_table_parameter_iv(a.u(0)?, a.u(1)?);
        }
        "glHistogram" => g.histogram(a.u(0)?, a.i(1)?, a.i(2)?, a.b(3)?),
        "glResetHistogram" => g.reset_histogram(a.u(0)?),
        "glGetHistogram" => {
            let _ = g.get_histogram(a.u(0)?, a.b(1)?, a.u(2)?, a.u(3)?);
        }
        "glGetHistogramParameterfv" => {
            let _ = g.get_histogram_parameter_fv(a.u(0)?, a.u(1)?);
        }
        "glGetHistogramParameteriv" => {
            let _ = g.get_histogram_parameter_iv(a.u(0)?, a.u(1)?);
        }
        "glMinmax" => g.minmax(a.u(0)?, a.i(1)?, a.b(2)?),
        "glResetMinmax" => g.reset_minmax(a.u(0)?),
        "glGetMinmax" => {
            let _ = g.get_minmax(a.u(0)?, a.b(1)?, a.u(2)?, a.u(3)?);
        }
        "glGetMinmaxParameterfv" => {
            let _ = g.get_minmax_parameter_fv(a.u(0)?, a.u(1)?);
        }
        "glGetMinmaxParameteriv" => {
            let _ = g.get_minmax_parameter_iv(a.u(0)?, a.u(1)?);
        }
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}
