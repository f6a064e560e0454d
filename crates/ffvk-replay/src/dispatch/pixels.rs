//! Raster position, glDrawPixels and glReadPixels.

use ffvk_gl::Gl;

use super::{unsupported_because, GlState, Outcome};
use crate::args::{Args, ReplayError, Result};

/// Dispatches the area's calls.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, _st: &mut GlState) -> Result<Option<Outcome>> {
    match name {
        "glRasterPos2f" | "glRasterPos2i" | "glRasterPos2d" | "glRasterPos2s" => g.raster_pos3f(a.f(0)?, a.f(1)?, 0.0),
        "glRasterPos3f" | "glRasterPos3i" | "glRasterPos3d" | "glRasterPos3s" => {
            g.raster_pos3f(a.f(0)?, a.f(1)?, a.f(2)?)
        }
        "glRasterPos2fv" | "glRasterPos2iv" | "glRasterPos2dv" | "glRasterPos2sv" | "glRasterPos3fv"
        | "glRasterPos3iv" | "glRasterPos3dv" | "glRasterPos3sv" => {
            let v = a.floats(0, 3)?;
            g.raster_pos3f(v[0], v[1], if name.starts_with("glRasterPos2") { 0.0 } else { v[2] })
        }
        // The trait's window position is integral; fractional positions round.
        "glWindowPos2i" | "glWindowPos2f" | "glWindowPos2d" | "glWindowPos2s" => {
            g.window_pos2i(a.d(0)?.round() as i32, a.d(1)?.round() as i32)
        }
        "glWindowPos2iv" | "glWindowPos2fv" | "glWindowPos2dv" | "glWindowPos2sv" => {
            let v = a.doubles(0)?;
            match v.as_slice() {
                [x, y, ..] => g.window_pos2i(x.round() as i32, y.round() as i32),
                _ => return Err(ReplayError::at(a.call, "window position is not 2 numbers")),
            }
        }
        "glDrawPixels" => {
            let (w, h, format, ty) = (a.i(0)?, a.i(1)?, a.u(2)?, a.u(3)?);
            let Ok(pixels) = a.blob(4) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            let pixels = pixels.ok_or_else(|| ReplayError::at(a.call, "pixels recorded as NULL"))?;
            g.draw_pixels(w, h, format, ty, pixels);
        }
        "glReadPixels" => {
            // The result went to the program's memory; reading keeps ffvk's
            // error state and synchronisation the same as the program's.
            let (x, y, w, h, format, ty) = (a.i(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.u(4)?, a.u(5)?);
            // An out-of-range size would allocate wildly: GL itself caps
            // framebuffers far below this.
            if w.saturating_mul(h) > 1 << 26 {
                return Err(ReplayError::at(a.call, format!("implausible read of {w}x{h} pixels")));
            }
            let _ = g.read_pixels(x, y, w, h, format, ty);
        }
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}
