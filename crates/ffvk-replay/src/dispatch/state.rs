//! Enables, attribute stack, clears, viewport and raster state, lighting.

use ffvk_gl::Gl;

use super::{GlState, Outcome};
use crate::args::{Args, Result};

/// Dispatches the area's calls (see the module docs).
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, _st: &mut GlState) -> Result<Option<Outcome>> {
    match name {
        "glEnable" => g.enable(a.u(0)?),
        "glDisable" => g.disable(a.u(0)?),
        "glPushAttrib" => g.push_attrib(a.u(0)?),
        "glPopAttrib" => g.pop_attrib(),
        "glFlush" => g.flush(),
        "glFinish" => g.finish(),
        "glClearColor" => g.clear_color(a.f(0)?, a.f(1)?, a.f(2)?, a.f(3)?),
        "glClearDepth" | "glClearDepthf" => g.clear_depth(a.d(0)?),
        "glClear" => g.clear(a.u(0)?),
        "glViewport" => g.viewport(a.i(0)?, a.i(1)?, a.i(2)?, a.i(3)?),
        "glDepthRange" | "glDepthRangef" => g.depth_range(a.d(0)?, a.d(1)?),
        "glScissor" => g.scissor(a.i(0)?, a.i(1)?, a.i(2)?, a.i(3)?),
        "glDepthFunc" => g.depth_func(a.u(0)?),
        "glDepthMask" => g.depth_mask(a.b(0)?),
        "glColorMask" => g.color_mask(a.b(0)?, a.b(1)?, a.b(2)?, a.b(3)?),
        "glCullFace" => g.cull_face(a.u(0)?),
        "glFrontFace" => g.front_face(a.u(0)?),
        "glShadeModel" => g.shade_model(a.u(0)?),
        "glProvokingVertex" | "glProvokingVertexEXT" => g.provoking_vertex(a.u(0)?),
        "glBlendFunc" => g.blend_func(a.u(0)?, a.u(1)?),
        "glBlendFuncSeparate" => g.blend_func_separate(a.u(0)?, a.u(1)?, a.u(2)?, a.u(3)?),
        "glBlendEquation" => g.blend_equation(a.u(0)?),
        "glBlendEquationSeparate" => g.blend_equation_separate(a.u(0)?, a.u(1)?),
        "glBlendColor" => g.blend_color(a.f(0)?, a.f(1)?, a.f(2)?, a.f(3)?),
        "glPolygonOffset" => g.polygon_offset(a.f(0)?, a.f(1)?),
        "glStencilFunc" => g.stencil_func(a.u(0)?, a.i(1)?, a.u(2)?),
        "glStencilFuncSeparate" => g.stencil_func_separate(a.u(0)?, a.u(1)?, a.i(2)?, a.u(3)?),
        "glStencilOp" => g.stencil_op(a.u(0)?, a.u(1)?, a.u(2)?),
        "glStencilOpSeparate" => g.stencil_op_separate(a.u(0)?, a.u(1)?, a.u(2)?, a.u(3)?),
        "glStencilMask" => g.stencil_mask(a.u(0)?),
        "glStencilMaskSeparate" => g.stencil_mask_separate(a.u(0)?, a.u(1)?),
        "glActiveStencilFace" | "glActiveStencilFaceEXT" => g.active_stencil_face(a.u(0)?),
        "glStencilFuncSeparateATI" => g.stencil_func_separate_ati(a.u(0)?, a.u(1)?, a.i(2)?, a.u(3)?),
        "glClearStencil" => g.clear_stencil(a.i(0)?),
        "glClearAccum" => g.clear_accum(a.f(0)?, a.f(1)?, a.f(2)?, a.f(3)?),
        "glAccum" => g.accum(a.u(0)?, a.f(1)?),
        // Occlusion queries keep the trace's names: glBeginQuery creates the object for a
        // name not generated here (compatibility contexts do).
        "glGenQueries" | "glGenQueriesARB" => {
            g.gen_queries(a.i(0)?);
        }
        "glDeleteQueries" | "glDeleteQueriesARB" => g.delete_queries(&a.uints(1)?),
        "glIsQuery" | "glIsQueryARB" => {
            g.is_query(a.u(0)?);
        }
        "glBeginQuery" | "glBeginQueryARB" => g.begin_query(a.u(0)?, a.u(1)?),
        "glEndQuery" | "glEndQueryARB" => g.end_query(a.u(0)?),
        "glGetQueryiv" | "glGetQueryivARB" => {
            g.get_query_iv(a.u(0)?, a.u(1)?);
        }
        "glGetQueryObjectiv" | "glGetQueryObjectivARB" => {
            g.get_query_object_iv(a.u(0)?, a.u(1)?);
        }
        "glGetQueryObjectuiv" | "glGetQueryObjectuivARB" => {
            g.get_query_object_uiv(a.u(0)?, a.u(1)?);
        }
        "glLogicOp" => g.logic_op(a.u(0)?),
        "glDrawBuffer" => g.draw_buffer(a.u(0)?),
        "glReadBuffer" => g.read_buffer(a.u(0)?),
        "glClipPlane" => {
            let mut eq = [0.0; 4];
            a.doubles_into(1, &mut eq)?;
            g.clip_plane(a.u(0)?, eq)
        }
        "glAlphaFunc" => g.alpha_func(a.u(0)?, a.f(1)?),
        "glPointSize" => g.point_size(a.f(0)?),
        "glLineWidth" => g.line_width(a.f(0)?),
        "glPointParameterf" => g.point_parameter_f(a.u(0)?, a.f(1)?),
        "glPointParameteri" => g.point_parameter_i(a.u(0)?, a.i(1)?),
        "glPointParameterfv" => g.point_parameter_fv(a.u(0)?, &a.floats(1, 1)?),
        "glPointParameteriv" => {
            g.point_parameter_iv(a.u(0)?, &a.doubles(1)?.into_iter().map(|v| v as i32).collect::<Vec<_>>())
        }
        // A mask the trace lacks is a missing argument; one neither bytes nor an array is unsupported.
        "glPolygonStipple" => {
            if let Some(bytes) = super::pbo::unpack_bytes(a, 0, g)? {
                g.polygon_stipple(&bytes);
                return Ok(Some(Outcome::Done));
            }
            a.value(0)?;
            match a.blob(0) {
                Ok(Some(mask)) => g.polygon_stipple(mask),
                // apitrace records the 128 bytes of glPolygonStipple as an array.
                Err(_) if matches!(a.value(0)?, ffvk_trace::Value::Array(_)) => {
                    let mask: Vec<u8> = a.uints(0)?.into_iter().map(|v| v as u8).collect();
                    g.polygon_stipple(&mask)
                }
                _ => return Ok(Some(super::unsupported_because(a, "a stipple mask not recorded as a blob"))),
            }
        }
        "glEdgeFlag" => g.edge_flag(a.b(0)?),
        "glEdgeFlagv" => g.edge_flag(a.doubles(0)?.first().is_some_and(|&v| v != 0.0)),
        "glLineStipple" => g.line_stipple(a.i(0)?, a.u(1)? as u16),
        "glPolygonMode" => g.polygon_mode(a.u(0)?, a.u(1)?),
        "glHint" => g.hint(a.u(0)?, a.u(1)?),
        // Lighting. The integer forms pass integers through unchanged
        // except colours, which GL maps from the integer range to [-1, 1].
        "glLightf" | "glLighti" => g.light_f(a.u(0)?, a.u(1)?, a.f(2)?),
        "glLightfv" => g.light_fv(a.u(0)?, a.u(1)?, &a.floats(2, 1)?),
        "glLightiv" => g.light_fv(a.u(0)?, a.u(1)?, &int_params(a.u(1)?, a.doubles(2)?)),
        "glLightModelf" | "glLightModeli" => {
            let (pname, v) = (a.u(0)?, a.d(1)?);
            if v.fract() == 0.0 {
                g.light_model_i(pname, v as i32)
            } else {
                g.light_model_fv(pname, &[v as f32])
            }
        }
        "glLightModelfv" => g.light_model_fv(a.u(0)?, &a.floats(1, 1)?),
        "glLightModeliv" => g.light_model_fv(a.u(0)?, &int_params(a.u(0)?, a.doubles(1)?)),
        "glMaterialf" | "glMateriali" => g.material_f(a.u(0)?, a.u(1)?, a.f(2)?),
        "glMaterialfv" => g.material_fv(a.u(0)?, a.u(1)?, &a.floats(2, 1)?),
        "glMaterialiv" => g.material_fv(a.u(0)?, a.u(1)?, &int_params(a.u(1)?, a.doubles(2)?)),
        "glColorMaterial" => g.color_material(a.u(0)?, a.u(1)?),
        // Fog: glFogiv's colour integers are normalised by the context (as GL does).
        "glFogf" => g.fog_f(a.u(0)?, a.f(1)?),
        "glFogi" => g.fog_i(a.u(0)?, a.i(1)?),
        "glFogfv" => g.fog_fv(a.u(0)?, &a.floats(1, 1)?),
        "glFogiv" => g.fog_iv(a.u(0)?, &a.doubles(1)?.into_iter().map(|v| v as i32).collect::<Vec<_>>()),
        // Selection and feedback: the buffers are the program's memory (the trace holds
        // what GL wrote); the mode switches are replayed so that drawing is suppressed
        // in SELECT / FEEDBACK mode as in GL.
        "glRenderMode" => {
            g.render_mode(a.u(0)?);
        }
        "glSelectBuffer" => g.select_buffer(a.i(0)?),
        "glFeedbackBuffer" => g.feedback_buffer(a.i(0)?, a.u(1)?),
        "glInitNames" => g.init_names(),
        "glLoadName" => g.load_name(a.u(0)?),
        "glPushName" => g.push_name(a.u(0)?),
        "glPopName" => g.pop_name(),
        "glPassThrough" => g.pass_through(a.f(0)?),
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}

/// Converts the integer `iv` parameter forms to floats: colours map the
/// full integer range linearly to [-1, 1] (GL 2.1 table 2.9), everything
/// else converts directly.
fn int_params(pname: u32, v: Vec<f64>) -> Vec<f32> {
    use ffvk_gl::consts as gl;
    let colour = matches!(pname, gl::AMBIENT | gl::DIFFUSE | gl::SPECULAR | gl::EMISSION | gl::AMBIENT_AND_DIFFUSE)
        || pname == gl::LIGHT_MODEL_AMBIENT;
    v.into_iter().map(|x| if colour { ((2.0 * x + 1.0) / f64::from(u32::MAX)) as f32 } else { x as f32 }).collect()
}
