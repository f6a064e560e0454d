//! Matrix stack calls. The double forms go through the float entry points
//! except where the trait has a double form (glLoadMatrixd, glMultMatrixd).

use ffvk_gl::Gl;

use super::{GlState, Outcome};
use crate::args::{Args, ReplayError, Result};

/// Dispatches the area's calls.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, _st: &mut GlState) -> Result<Option<Outcome>> {
    match name {
        "glMatrixMode" => g.matrix_mode(a.u(0)?),
        "glLoadIdentity" => g.load_identity(),
        "glLoadMatrixf" => g.load_matrix_f(&mat_f(a, false)?),
        "glLoadMatrixd" => g.load_matrix_d(&mat_d(a, false)?),
        "glMultMatrixf" => g.mult_matrix_f(&mat_f(a, false)?),
        "glMultMatrixd" => g.mult_matrix_d(&mat_d(a, false)?),
        "glLoadTransposeMatrixf" => g.load_matrix_f(&mat_f(a, true)?),
        "glLoadTransposeMatrixd" => g.load_matrix_d(&mat_d(a, true)?),
        "glMultTransposeMatrixf" => g.mult_matrix_f(&mat_f(a, true)?),
        "glMultTransposeMatrixd" => g.mult_matrix_d(&mat_d(a, true)?),
        "glTranslatef" | "glTranslated" => g.translate_f(a.f(0)?, a.f(1)?, a.f(2)?),
        "glRotatef" | "glRotated" => g.rotate_f(a.f(0)?, a.f(1)?, a.f(2)?, a.f(3)?),
        "glScalef" | "glScaled" => g.scale_f(a.f(0)?, a.f(1)?, a.f(2)?),
        "glFrustum" | "glFrustumf" => g.frustum(a.d(0)?, a.d(1)?, a.d(2)?, a.d(3)?, a.d(4)?, a.d(5)?),
        "glOrtho" | "glOrthof" => g.ortho(a.d(0)?, a.d(1)?, a.d(2)?, a.d(3)?, a.d(4)?, a.d(5)?),
        "glPushMatrix" => g.push_matrix(),
        "glPopMatrix" => g.pop_matrix(),
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}

fn mat_d(a: &Args, transpose: bool) -> Result<[f64; 16]> {
    let v = a.doubles(0)?;
    let m: [f64; 16] = v
        .get(..16)
        .and_then(|s| s.try_into().ok())
        .ok_or_else(|| ReplayError::at(a.call, "matrix is not 16 numbers"))?;
    Ok(if transpose { std::array::from_fn(|i| m[(i % 4) * 4 + i / 4]) } else { m })
}

fn mat_f(a: &Args, transpose: bool) -> Result<[f32; 16]> {
    let m = mat_d(a, transpose)?;
    Ok(m.map(|x| x as f32))
}
