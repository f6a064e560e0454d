//! The convolution calls of GL_ARB_imaging, replayed with their arguments: filter images
//! from the trace's blobs (or a bound pixel unpack buffer), parameters in every form, the
//! queries executed (their results went to the program's memory).

use ffvk_gl::imaging::convolution::params_from_int;
use ffvk_gl::Gl;

use super::{unsupported_because, Outcome};
use crate::args::{Args, Result};

/// A filter image argument: the unpack buffer's bytes at its offset, the trace's blob, or
/// nothing for NULL (GL's checks still run).
fn image(a: &Args, i: usize, g: &mut dyn Gl) -> Result<Option<Vec<u8>>> {
    if let Some(bytes) = super::pbo::unpack_bytes(a, i, g)? {
        return Ok(Some(bytes));
    }
    Ok(a.blob(i).ok().map(|b| b.unwrap_or(&[]).to_vec()))
}

/// Integer vector argument `i`.
fn ints(a: &Args, i: usize) -> Result<Vec<i32>> {
    Ok(a.doubles(i)?.into_iter().map(|v| v as i32).collect())
}

/// Dispatches the convolution calls; None = not one of them.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl) -> Result<Option<Outcome>> {
    let pbo = |a: &Args| Ok(Some(unsupported_because(a, "filter image not in the trace")));
    match name {
        "glConvolutionFilter1D" => {
            let (target, internal, w, format, ty) = (a.u(0)?, a.u(1)?, a.i(2)?, a.u(3)?, a.u(4)?);
            let Some(px) = image(a, 5, g)? else { return pbo(a) };
            g.convolution_filter_1d(target, internal, w, format, ty, &px);
        }
        "glConvolutionFilter2D" => {
            let (target, internal, w, h, format, ty) = (a.u(0)?, a.u(1)?, a.i(2)?, a.i(3)?, a.u(4)?, a.u(5)?);
            let Some(px) = image(a, 6, g)? else { return pbo(a) };
            g.convolution_filter_2d(target, internal, w, h, format, ty, &px);
        }
        "glSeparableFilter2D" => {
            let (target, internal, w, h, format, ty) = (a.u(0)?, a.u(1)?, a.i(2)?, a.i(3)?, a.u(4)?, a.u(5)?);
            let (Some(row), Some(column)) = (image(a, 6, g)?, image(a, 7, g)?) else { return pbo(a) };
            g.separable_filter_2d(target, internal, w, h, format, ty, &row, &column);
        }
        "glCopyConvolutionFilter1D" => g.copy_convolution_filter_1d(a.u(0)?, a.u(1)?, a.i(2)?, a.i(3)?, a.i(4)?),
        "glCopyConvolutionFilter2D" => {
            g.copy_convolution_filter_2d(a.u(0)?, a.u(1)?, a.i(2)?, a.i(3)?, a.i(4)?, a.i(5)?)
        }
        "glConvolutionParameterf" => g.convolution_parameter_f(a.u(0)?, a.u(1)?, a.f(2)?),
        "glConvolutionParameteri" => g.convolution_parameter_f(a.u(0)?, a.u(1)?, a.i(2)? as f32),
        "glConvolutionParameterfv" => g.convolution_parameter_fv(a.u(0)?, a.u(1)?, &a.floats(2, 0)?),
        "glConvolutionParameteriv" => {
            let pname = a.u(1)?;
            g.convolution_parameter_fv(a.u(0)?, pname, &params_from_int(pname, &ints(a, 2)?))
        }
        // The answers went to the program's memory: executed for their errors.
        "glGetConvolutionFilter" => {
            let _ = g.get_convolution_filter(a.u(0)?, a.u(1)?, a.u(2)?);
        }
        "glGetSeparableFilter" => {
            let _ = g.get_separable_filter(a.u(0)?, a.u(1)?, a.u(2)?);
        }
        "glGetConvolutionParameterfv" | "glGetConvolutionParameteriv" => {
            let _ = g.get_convolution_parameter_fv(a.u(0)?, a.u(1)?);
        }
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}
