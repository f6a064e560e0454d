//! State queries (glGet*, glIs*): executed on the ffvk context and compared
//! with the output values the trace recorded.
//!
//! A query has no effect on GL state; its GL error (if any) flows to the
//! context exactly as GL records it, so the trace's own glGetError calls judge
//! errors. Values that legitimately differ between drivers are skipped by the
//! table in [`skipped`].

use ffvk_gl::{consts as gl, enum_name, GLenum, Gl};
use ffvk_trace::Value;

use super::{GlState, Outcome};
use crate::args::{Args, Result};

/// A query whose answer differs from the one the trace recorded.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct QueryMismatch {
    /// The pname (or cap, string name, ...) queried; `None` for queries without one.
    pub pname: Option<GLenum>,
    /// The traced answer, formatted.
    pub trace: String,
    /// ffvk's answer, formatted.
    pub ffvk: String,
    /// ffvk answered nothing (it raised a GL error): a mismatch only if GL took the
    /// query, which the trace's next glGetError tells (GL leaves the output as it was on
    /// error, and apitrace records it anyway).
    pub rejected: bool,
}

/// How to compare one answer.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Cmp {
    /// Integers, enums and booleans: equal, but for the last bits of the values GL maps
    /// from [0, 1] to the whole integer range (colours, depth: ffvk maps in single
    /// precision, Mesa in double), a relative 1e-6 that leaves any enum or count exact.
    Exact,
    /// Floats: equal within a relative 1e-4 (matrices and colours are computed in
    /// single precision on both sides, in different orders).
    Near,
}

/// pnames whose values are the implementation's, not the program's: limits
/// (GL_MAX_*, ffvk documents its own), framebuffer and texture component
/// precisions (*_BITS, *_SIZE of an image), point/line ranges, object names
/// (bindings: the replayer's names differ from the trace's), residency,
/// multisampling and compressed-format lists, the version queries of GL 3.0, and
/// what the trace or the replay itself makes differ (list base, client-array layout).
fn skipped(pname: GLenum) -> bool {
    const EXACT: &[GLenum] = &[
        gl::AUX_BUFFERS,
        gl::SAMPLE_BUFFERS,
        gl::SAMPLES,
        gl::DOUBLEBUFFER,
        gl::STEREO,
        gl::NUM_COMPRESSED_TEXTURE_FORMATS,
        gl::COMPRESSED_TEXTURE_FORMATS,
        gl::TEXTURE_RESIDENT,
        gl::LIST_INDEX,
        0x8865, // GL_CURRENT_QUERY: a name
        gl::TEXTURE_COMPRESSED_IMAGE_SIZE,
        gl::TEXTURE_INTERNAL_FORMAT,
        // GL 3.0 version identification (llvmpipe's compatibility context answers them,
        // GL 2.1 ffvk does not): the driver's version and extension count.
        0x821B, // GL_MAJOR_VERSION
        0x821C, // GL_MINOR_VERSION
        0x821D, // GL_NUM_EXTENSIONS
        0x821E, // GL_CONTEXT_FLAGS
        0x9126, // GL_CONTEXT_PROFILE_MASK
        // The replayer applies glListBase itself (it maps the trace's list names).
        gl::LIST_BASE,
        0x8B9A, // GL_IMPLEMENTATION_COLOR_READ_TYPE
        0x8B9B, // GL_IMPLEMENTATION_COLOR_READ_FORMAT
        gl::FEEDBACK_BUFFER_SIZE,
        gl::SELECTION_BUFFER_SIZE,
    ];
    if EXACT.contains(&pname) {
        return true;
    }
    let Some(name) = enum_name(pname) else { return false };
    name.starts_with("GL_MAX_")
        || name.ends_with("_BITS")
        || name.contains("_BINDING")
        || name.ends_with("_RANGE")
        || name.ends_with("_GRANULARITY")
        // apitrace records a pointer call to user memory only as the fake call before a
        // draw, so the client-array layout the program set is unknown until then.
        || name.ends_with("_ARRAY_SIZE")
        || name.ends_with("_ARRAY_TYPE")
        || name.ends_with("_ARRAY_STRIDE")
        || (name.starts_with("GL_TEXTURE_") && name.ends_with("_SIZE") && pname != gl::TEXTURE_BORDER)
        || (name.starts_with("GL_RENDERBUFFER_") && name.ends_with("_SIZE"))
}

/// The numbers of a traced output (an array, a blob of bytes or one value);
/// `None` when the trace has none (an incomplete call, a NULL pointer).
fn traced(v: Option<&Value>) -> Option<Vec<f64>> {
    let num = |v: &Value| v.as_f64().or_else(|| v.as_i64().map(|i| i as f64));
    match v? {
        Value::Array(items) => items.iter().map(num).collect(),
        Value::Blob(b) => Some(b.iter().map(|&x| f64::from(x)).collect()),
        Value::Null | Value::Pointer(_) => None,
        other => num(other).map(|x| vec![x]),
    }
}

fn format(v: &[f64]) -> String {
    let items: Vec<String> =
        v.iter().map(|x| if x.fract() == 0.0 { format!("{x:.0}") } else { format!("{x}") }).collect();
    format!("[{}]", items.join(", "))
}

/// Compares the answers; apitrace sizes an output by its own table, so only the
/// common prefix is compared (an empty answer from ffvk is a mismatch).
fn compare(pname: Option<GLenum>, trace: Option<Vec<f64>>, ours: Vec<f64>, cmp: Cmp) -> Outcome {
    let Some(trace) = trace else { return Outcome::QueryCheck(None) };
    let differ = |(t, o): (&f64, &f64)| match cmp {
        Cmp::Exact => (t - o).abs() > 1e-6 * t.abs().max(o.abs()),
        Cmp::Near => (t - o).abs() > 1e-4 * t.abs().max(o.abs()).max(1.0),
    };
    let rejected = ours.is_empty() && !trace.is_empty();
    let bad = rejected || trace.iter().zip(&ours).any(differ);
    Outcome::QueryCheck(bad.then(|| QueryMismatch { pname, trace: format(&trace), ffvk: format(&ours), rejected }))
}

fn ints<T: Into<f64>>(v: Vec<T>) -> Vec<f64> {
    v.into_iter().map(Into::into).collect()
}

/// GL keeps only the first error: while one taken out by a snapshot is
/// pending, an error of the query would not have been recorded.
fn settle(g: &mut dyn Gl, st: &GlState) {
    if st.saved_error != gl::NO_ERROR {
        let _ = g.get_error();
    }
}

/// GL 3.0's version identification (MAJOR/MINOR_VERSION, NUM_EXTENSIONS, CONTEXT_FLAGS,
/// CONTEXT_PROFILE_MASK): a program asks only because the traced context reported GL 3.0
/// or later (piglit's extension checks on llvmpipe's compatibility context do); on
/// ffvk's GL 2.1 it would not ask, so the query is not run at all. Running it would
/// record an INVALID_ENUM the program never saw (GL 2.1 has no such pnames). The same
/// for GL 4.1's PROGRAM_PIPELINE_BINDING, which piglit's draw helpers query when the
/// traced context has ARB_separate_shader_objects.
fn context_version_query(pname: GLenum) -> bool {
    matches!(pname, 0x821B..=0x821E | 0x9126 | 0x825A)
}

/// The query table: `Ok(None)` for names outside it.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, st: &mut GlState) -> Result<Option<Outcome>> {
    // (pname, traced output, ffvk's answer, comparison)
    let (pname, trace, ours, cmp): (Option<GLenum>, Option<Vec<f64>>, Vec<f64>, Cmp) = match name {
        "glGetIntegerv" | "glGetFloatv" | "glGetDoublev" | "glGetBooleanv" => {
            let p = a.u(0)?;
            if context_version_query(p) {
                return Ok(Some(Outcome::Done));
            }
            let ours = match name {
                "glGetIntegerv" => ints(g.get_integer_v(p)),
                "glGetFloatv" => ints(g.get_float_v(p)),
                "glGetDoublev" => g.get_double_v(p),
                _ => g.get_boolean_v(p).into_iter().map(|b| f64::from(u8::from(b))).collect(),
            };
            let cmp = if matches!(name, "glGetFloatv" | "glGetDoublev") { Cmp::Near } else { Cmp::Exact };
            (Some(p), traced(a.call.arg(1)), ours, cmp)
        }
        "glIsEnabled" => {
            let p = a.u(0)?;
            let ours = g.is_enabled(p);
            (Some(p), traced(a.call.ret.as_ref()), vec![f64::from(u8::from(ours))], Cmp::Exact)
        }
        "glIsTexture" | "glIsList" | "glIsBuffer" | "glIsFramebuffer" | "glIsRenderbuffer" => {
            let n = a.u(0)?;
            let ours = match name {
                "glIsTexture" => st.names.textures.get(n).is_some_and(|o| g.is_texture(o)),
                "glIsList" => st.names.lists.get(n).is_some_and(|o| g.is_list(o)),
                "glIsBuffer" => st.names.buffers.get(n).is_some_and(|o| g.is_buffer(o)),
                "glIsFramebuffer" => st.names.framebuffers.get(n).is_some_and(|o| g.is_framebuffer(o)),
                _ => st.names.renderbuffers.get(n).is_some_and(|o| g.is_renderbuffer(o)),
            };
            (None, traced(a.call.ret.as_ref()), vec![f64::from(u8::from(ours))], Cmp::Exact)
        }
        "glGetString" => {
            // Every string names the driver (vendor, renderer, versions, extensions):
            // compared loosely, both present or both NULL.
            let p = a.u(0)?;
            let ours = g.get_string(p).is_some();
            let trace = a.call.ret.as_ref().map(|v| vec![f64::from(u8::from(!matches!(v, Value::Null)))]);
            (Some(p), trace, vec![f64::from(u8::from(ours))], Cmp::Exact)
        }
        "glGetLightfv"
        | "glGetLightiv"
        | "glGetMaterialfv"
        | "glGetMaterialiv"
        | "glGetTexEnvfv"
        | "glGetTexEnviv"
        | "glGetTexGenfv"
        | "glGetTexGeniv"
        | "glGetTexGendv"
        | "glGetTexParameterfv"
        | "glGetTexParameteriv"
        | "glGetMapfv"
        | "glGetMapiv"
        | "glGetMapdv"
        | "glGetBufferParameteriv" => {
            let (t, p) = (a.u(0)?, a.u(1)?);
            let (ours, cmp) = match name {
                "glGetLightfv" => (ints(g.get_light_fv(t, p)), Cmp::Near),
                "glGetLightiv" => (ints(g.get_light_iv(t, p)), Cmp::Exact),
                "glGetMaterialfv" => (ints(g.get_material_fv(t, p)), Cmp::Near),
                "glGetMaterialiv" => (ints(g.get_material_iv(t, p)), Cmp::Exact),
                "glGetTexEnvfv" => (ints(g.get_tex_env_fv(t, p)), Cmp::Near),
                "glGetTexEnviv" => (ints(g.get_tex_env_iv(t, p)), Cmp::Exact),
                "glGetTexGenfv" | "glGetTexGendv" => (ints(g.get_tex_gen_fv(t, p)), Cmp::Near),
                "glGetTexGeniv" => (ints(g.get_tex_gen_iv(t, p)), Cmp::Exact),
                "glGetTexParameterfv" => (ints(g.get_tex_parameter_fv(t, p)), Cmp::Near),
                "glGetTexParameteriv" => (ints(g.get_tex_parameter_iv(t, p)), Cmp::Exact),
                "glGetMapfv" | "glGetMapdv" => (ints(g.get_map_fv(t, p)), Cmp::Near),
                "glGetMapiv" => (ints(g.get_map_iv(t, p)), Cmp::Exact),
                _ => (vec![f64::from(g.get_buffer_parameter_i(t, p))], Cmp::Exact),
            };
            (Some(p), traced(a.call.arg(2)), ours, cmp)
        }
        "glGetTexLevelParameteriv" | "glGetTexLevelParameterfv" => {
            let (t, level, p) = (a.u(0)?, a.i(1)?, a.u(2)?);
            let ours = vec![f64::from(g.get_tex_level_parameter_i(t, level, p))];
            (Some(p), traced(a.call.arg(3)), ours, Cmp::Near)
        }
        "glGetFramebufferAttachmentParameteriv" => {
            let (t, at, p) = (a.u(0)?, a.u(1)?, a.u(2)?);
            let ours = g.get_framebuffer_attachment_parameter_i(t, at, p);
            // OBJECT_NAME answers a name: the replayer's differ from the trace's.
            if p == 0x8CD1 {
                settle(g, st);
                return Ok(Some(Outcome::QueryCheck(None)));
            }
            (Some(p), traced(a.call.arg(3)), ours.into_iter().map(f64::from).collect(), Cmp::Exact)
        }
        "glGetClipPlane" => {
            let p = a.u(0)?;
            (Some(p), traced(a.call.arg(1)), g.get_clip_plane(p), Cmp::Near)
        }
        "glGetPixelMapfv" | "glGetPixelMapuiv" | "glGetPixelMapusv" => {
            let p = a.u(0)?;
            let (ours, cmp) = match name {
                "glGetPixelMapfv" => (ints(g.get_pixel_map_fv(p)), Cmp::Near),
                "glGetPixelMapuiv" => (ints(g.get_pixel_map_uiv(p)), Cmp::Exact),
                _ => (ints(g.get_pixel_map_usv(p)), Cmp::Exact),
            };
            (Some(p), traced(a.call.arg(1)), ours, cmp)
        }
        "glGetPointerv" => {
            // Only a buffer offset (or 0, never set) is comparable: ffvk keeps no address for
            // a client array (the replay copies it), where it answers None.
            let p = a.u(0)?;
            let ours = g.get_pointer_v(p);
            settle(g, st);
            let Some(ours) = ours else { return Ok(Some(Outcome::QueryCheck(None))) };
            let first = |v: &Value| match v {
                Value::Array(items) => items.first().and_then(Value::as_pointer),
                other => other.as_pointer(),
            };
            let trace = a.call.arg(1).and_then(first).map(|v| vec![v as f64]);
            (Some(p), trace, vec![ours as f64], Cmp::Exact)
        }
        "glGetPolygonStipple" => {
            // The program's memory holds the mask laid out by the pack state; apitrace
            // records its first 128 bytes, the same layout's.
            let store = |p| st.pack_store.get(&p).copied().unwrap_or(0).max(0) as usize;
            let align = st.pack_store.get(&gl::PACK_ALIGNMENT).copied().unwrap_or(4).clamp(1, 8) as usize;
            let row = store(gl::PACK_ROW_LENGTH).max(32).div_ceil(8).next_multiple_of(align);
            let len = (store(gl::PACK_SKIP_ROWS) + 32) * row + store(gl::PACK_SKIP_PIXELS).div_ceil(8);
            let mut mask = vec![0u8; len.min(1 << 24)];
            g.get_polygon_stipple(&mut mask);
            mask.truncate(128);
            (None, traced(a.value(0).ok()), ints(mask), Cmp::Exact)
        }
        _ => return Ok(None),
    };
    settle(g, st);
    if pname.is_some_and(skipped) {
        return Ok(Some(Outcome::QueryCheck(None)));
    }
    Ok(Some(compare(pname, trace, ours, cmp)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn driver_values_are_skipped_program_state_is_not() {
        for p in [gl::MAX_TEXTURE_SIZE, gl::RED_BITS, gl::TEXTURE_BINDING_2D, gl::LINE_WIDTH_RANGE, gl::SAMPLES] {
            assert!(skipped(p), "0x{p:04x}");
        }
        for p in
            [gl::VIEWPORT, gl::MODELVIEW_MATRIX, gl::LIGHTING, gl::TEXTURE_WIDTH, gl::TEXTURE_BORDER, gl::BLEND_SRC]
        {
            assert!(!skipped(p), "0x{p:04x}");
        }
    }

    #[test]
    fn floats_near_ints_exact_prefix_only() {
        let ok = |o: Outcome| o == Outcome::QueryCheck(None);
        assert!(ok(compare(Some(1), Some(vec![1.0, 0.5]), vec![1.00001, 0.5, 9.0], Cmp::Near)));
        assert!(!ok(compare(Some(1), Some(vec![2.0]), vec![3.0], Cmp::Exact)));
        assert!(!ok(compare(Some(1), Some(vec![2.0]), vec![], Cmp::Exact)));
        assert!(ok(compare(Some(1), None, vec![], Cmp::Exact)));
        assert_eq!(format(&[1.0, 0.5]), "[1, 0.5]");
    }
}
