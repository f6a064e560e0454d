//! Matrix stack calls.

use ffvk::Gl;

use super::exports;
use crate::ffi;

/// 16 values at `m`, or `None` for NULL.
unsafe fn mat<T: Copy + Default>(m: *const T) -> Option<[T; 16]> {
    // SAFETY: GL's contract: a matrix argument points at 16 values.
    let v = unsafe { ffi::read(m, 16) }?;
    let mut out = [T::default(); 16];
    out.copy_from_slice(&v);
    Some(out)
}

/// Applies `f` to the matrix or records the NULL.
fn with_mat<T>(c: &mut crate::Ctx, name: &str, m: Option<[T; 16]>, f: impl FnOnce(&mut ffvk::Context, &[T; 16])) {
    match m {
        Some(m) => f(&mut c.gl, &m),
        None => {
            crate::current::report_once(&format!("{name}: NULL matrix, GL_INVALID_VALUE recorded"));
            c.record(ffvk::gl::INVALID_VALUE);
        }
    }
}

exports! { procs;
    glMatrixMode(mode: u32) => |c| c.gl.matrix_mode(mode);
    glLoadIdentity() => |c| c.gl.load_identity();
    glLoadMatrixf(m: *const f32) => |c| {
        // SAFETY: GL's contract, see `mat`.
        let read = unsafe { mat(m) };
        with_mat(c, "glLoadMatrixf", read, |g, m| g.load_matrix_f(m))
    };
    glLoadMatrixd(m: *const f64) => |c| {
        // SAFETY: GL's contract, see `mat`.
        let read = unsafe { mat(m) };
        with_mat(c, "glLoadMatrixd", read, |g, m| g.load_matrix_d(m))
    };
    glMultMatrixf(m: *const f32) => |c| {
        // SAFETY: GL's contract, see `mat`.
        let read = unsafe { mat(m) };
        with_mat(c, "glMultMatrixf", read, |g, m| g.mult_matrix_f(m))
    };
    glMultMatrixd(m: *const f64) => |c| {
        // SAFETY: GL's contract, see `mat`.
        let read = unsafe { mat(m) };
        with_mat(c, "glMultMatrixd", read, |g, m| g.mult_matrix_d(m))
    };
    glTranslatef(x: f32, y: f32, z: f32) => |c| c.gl.translate_f(x, y, z);
    glTranslated(x: f64, y: f64, z: f64) => |c| c.gl.mult_matrix_d(&translation(x, y, z));
    glRotatef(a: f32, x: f32, y: f32, z: f32) => |c| c.gl.rotate_f(a, x, y, z);
    glRotated(a: f64, x: f64, y: f64, z: f64) => |c| c.gl.rotate_f(a as f32, x as f32, y as f32, z as f32);
    glScalef(x: f32, y: f32, z: f32) => |c| c.gl.scale_f(x, y, z);
    glScaled(x: f64, y: f64, z: f64) => |c| c.gl.mult_matrix_d(&scaling(x, y, z));
    glFrustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) => |c| c.gl.frustum(l, r, b, t, n, f);
    glOrtho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) => |c| c.gl.ortho(l, r, b, t, n, f);
    glPushMatrix() => |c| c.gl.push_matrix();
    glPopMatrix() => |c| c.gl.pop_matrix();
}

/// glTranslated's matrix, kept in double precision (column-major).
fn translation(x: f64, y: f64, z: f64) -> [f64; 16] {
    [1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, x, y, z, 1.0]
}

/// glScaled's matrix.
fn scaling(x: f64, y: f64, z: f64) -> [f64; 16] {
    [x, 0.0, 0.0, 0.0, 0.0, y, 0.0, 0.0, 0.0, 0.0, z, 0.0, 0.0, 0.0, 0.0, 1.0]
}
