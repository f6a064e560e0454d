//! Raster position, glDrawPixels, glReadPixels, glBitmap, glCopyPixels, pixel zoom,
//! transfer and maps.

use ffvk_gl::Gl;

use super::{unsupported_because, GlState, Outcome};
use crate::args::{Args, ReplayError, Result};

/// Dispatches the area's calls.
pub fn dispatch(name: &str, a: &Args, g: &mut dyn Gl, st: &mut GlState) -> Result<Option<Outcome>> {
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
            if let Some(bytes) = super::pbo::unpack_bytes(a, 4, g)? {
                g.draw_pixels(w, h, format, ty, &bytes);
                return Ok(Some(Outcome::Done));
            }
            let Ok(pixels) = a.blob(4) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            match pixels {
                Some(pixels) => g.draw_pixels(w, h, format, ty, pixels),
                // NULL client memory: GL still checks the size, format and
                // type (Mesa then draws nothing). An empty image of the same
                // sign gets exactly those checks and draws nothing.
                None => g.draw_pixels(w.min(0), h.min(0), format, ty, &[]),
            }
        }
        "glBitmap" => {
            let (w, h) = (a.i(0)?, a.i(1)?);
            let (xo, yo, xm, ym) = (a.f(2)?, a.f(3)?, a.f(4)?, a.f(5)?);
            let Ok(bits) = a.blob(6) else { return Ok(Some(unsupported_because(a, "pixel buffer object"))) };
            g.bitmap(w, h, xo, yo, xm, ym, bits)
        }
        "glPixelZoom" => g.pixel_zoom(a.f(0)?, a.f(1)?),
        "glPixelTransferf" | "glPixelTransferi" => g.pixel_transfer_f(a.u(0)?, a.f(1)?),
        "glPixelMapfv" => g.pixel_map_fv(a.u(0)?, a.i(1)?, &a.floats(2, 0)?),
        "glPixelMapuiv" => g.pixel_map_uiv(a.u(0)?, a.i(1)?, &a.uints(2)?),
        "glPixelMapusv" => {
            let v: Vec<u16> = a.uints(2)?.into_iter().map(|x| x as u16).collect();
            g.pixel_map_usv(a.u(0)?, a.i(1)?, &v)
        }
        "glCopyPixels" => g.copy_pixels(a.i(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.u(4)?),
        "glGetTexImage" => {
            // The image went to the program's memory (or, as here, into a bound pack
            // buffer at the pointer's offset); running it keeps errors and buffer
            // contents the same as the program's.
            let (target, level, format, ty) = (a.u(0)?, a.i(1)?, a.u(2)?, a.u(3)?);
            let offset = a.handle(4).or_else(|_| a.i64(4).map(|v| v as u64)).unwrap_or(0);
            let _ = g.get_tex_image(target, level, format, ty, usize::try_from(offset).unwrap_or(usize::MAX));
        }
        "glReadPixels" => {
            // The result went to the program's memory; reading keeps ffvk's
            // error state and synchronisation the same as the program's.
            let (x, y, w, h, format, ty) = (a.i(0)?, a.i(1)?, a.i(2)?, a.i(3)?, a.u(4)?, a.u(5)?);
            // GL reads only the part inside the framebuffer (the rest of the
            // program's buffer is undefined) and raises no error for a rectangle
            // reaching outside; the errors depend on the sign of the size, not
            // its magnitude. Clipping here keeps a 100000x100000 read from
            // allocating 40 GB for pixels nobody looks at.
            let (cx, cw) = clip_span(x, w, st.target_size().0);
            let (cy, ch) = clip_span(y, h, st.target_size().1);
            if super::pbo::read_into_pack_buffer(a, g, (x, y, w, h), format, ty)? {
                return Ok(Some(Outcome::Done));
            }
            let _ = g.read_pixels(cx, cy, cw, ch, format, ty);
        }
        _ => return Ok(None),
    }
    Ok(Some(Outcome::Done))
}

/// The part of `[start, start + len)` inside `[0, size)`, as (start, len);
/// a negative `len` is passed through for GL to reject.
fn clip_span(start: i32, len: i32, size: i32) -> (i32, i32) {
    if len < 0 {
        return (start, len);
    }
    let size = i64::from(size.max(0));
    let lo = i64::from(start).clamp(0, size);
    let hi = (i64::from(start) + i64::from(len)).clamp(0, size);
    // Both within [0, size], an i32.
    (lo as i32, (hi - lo).max(0) as i32)
}

#[cfg(test)]
mod tests {
    use super::clip_span;

    #[test]
    fn read_rectangles_clip_to_the_framebuffer() {
        assert_eq!(clip_span(0, 100_000, 64), (0, 64));
        assert_eq!(clip_span(-10, 20, 64), (0, 10));
        assert_eq!(clip_span(60, 20, 64), (60, 4));
        assert_eq!(clip_span(100, 20, 64), (64, 0));
        assert_eq!(clip_span(i32::MAX, i32::MAX, 64), (64, 0));
        assert_eq!(clip_span(5, -1, 64), (5, -1));
    }
}
