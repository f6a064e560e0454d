//! The matrix calls: glMatrixMode, load/multiply, glTranslate/Rotate/Scale, glFrustum,
//! glOrtho, the matrix stacks and the GLU matrix helpers (state in
//! [`crate::state::Transform`]).

use glam::{DMat4, DVec3, Mat4, Vec3};

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::enums::MatrixMode;
use crate::matrix::{self, StackError};
use crate::{GLenum, Gl};

/// glMatrixMode.
pub(crate) fn matrix_mode<B: Backend>(ctx: &mut GlContext<B>, mode: GLenum) {
    if ctx.record(|| crate::lists::ListOp::MatrixMode(mode)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    let Ok(mode) = MatrixMode::try_from(mode) else { return ctx.set_error(gl::INVALID_ENUM) };
    ctx.transform.mode = mode;
}

/// glLoadIdentity.
pub(crate) fn load_identity<B: Backend>(ctx: &mut GlContext<B>) {
    if ctx.record(|| crate::lists::ListOp::LoadMatrix(Mat4::IDENTITY)) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if let Some(s) = ctx.stack() {
        s.set(Mat4::IDENTITY);
        ctx.dirty();
    }
}

/// glLoadMatrixf.
pub(crate) fn load_matrix_f<B: Backend>(ctx: &mut GlContext<B>, m: &[f32; 16]) {
    if ctx.record(|| crate::lists::ListOp::LoadMatrix(Mat4::from_cols_array(m))) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if let Some(s) = ctx.stack() {
        s.set(Mat4::from_cols_array(m));
        ctx.dirty();
    }
}

/// glLoadMatrixd.
pub(crate) fn load_matrix_d<B: Backend>(ctx: &mut GlContext<B>, m: &[f64; 16]) {
    if ctx.record(|| crate::lists::ListOp::LoadMatrix(DMat4::from_cols_array(m).as_mat4())) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if let Some(s) = ctx.stack() {
        s.set(DMat4::from_cols_array(m).as_mat4());
        ctx.dirty();
    }
}

/// glMultMatrixf.
pub(crate) fn mult_matrix_f<B: Backend>(ctx: &mut GlContext<B>, m: &[f32; 16]) {
    ctx.mult(Mat4::from_cols_array(m))
}

/// glMultMatrixd.
pub(crate) fn mult_matrix_d<B: Backend>(ctx: &mut GlContext<B>, m: &[f64; 16]) {
    ctx.mult(DMat4::from_cols_array(m).as_mat4())
}

/// glTranslatef.
pub(crate) fn translate_f<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32, z: f32) {
    ctx.mult(Mat4::from_translation(Vec3::new(x, y, z)))
}

/// glRotatef.
pub(crate) fn rotate_f<B: Backend>(ctx: &mut GlContext<B>, angle: f32, x: f32, y: f32, z: f32) {
    if angle == 0.0 {
        // No rotation (and no axis to normalise), but still a call GL compiles into a
        // list and refuses between glBegin and glEnd: the identity, multiplied.
        return ctx.mult(Mat4::IDENTITY);
    }
    ctx.mult(matrix::rotate(angle, x, y, z))
}

/// glScalef.
pub(crate) fn scale_f<B: Backend>(ctx: &mut GlContext<B>, x: f32, y: f32, z: f32) {
    ctx.mult(Mat4::from_scale(Vec3::new(x, y, z)))
}

/// glFrustum.
pub(crate) fn frustum<B: Backend>(ctx: &mut GlContext<B>, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
    // Compiled between a list's glBegin/glEnd, the error is the list's (at execution).
    if !ctx.compiling() && ctx.in_begin() {
        return;
    }
    match matrix::frustum(l, r, b, t, n, f) {
        Some(m) => ctx.mult(m),
        None => ctx.set_error(gl::INVALID_VALUE),
    }
}

/// glOrtho.
pub(crate) fn ortho<B: Backend>(ctx: &mut GlContext<B>, l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) {
    // Compiled between a list's glBegin/glEnd, the error is the list's (at execution).
    if !ctx.compiling() && ctx.in_begin() {
        return;
    }
    match matrix::ortho(l, r, b, t, n, f) {
        Some(m) => ctx.mult(m),
        None => ctx.set_error(gl::INVALID_VALUE),
    }
}

/// glPushMatrix.
pub(crate) fn push_matrix<B: Backend>(ctx: &mut GlContext<B>) {
    if ctx.record(|| crate::lists::ListOp::PushMatrix) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    if let Some(Err(StackError::Overflow)) = ctx.stack().map(|s| s.push()) {
        ctx.set_error(gl::STACK_OVERFLOW);
    }
}

/// glPopMatrix.
pub(crate) fn pop_matrix<B: Backend>(ctx: &mut GlContext<B>) {
    if ctx.record(|| crate::lists::ListOp::PopMatrix) {
        return;
    }
    if ctx.in_begin() {
        return;
    }
    match ctx.stack().map(|s| s.pop()) {
        Some(Err(_)) => ctx.set_error(gl::STACK_UNDERFLOW),
        Some(Ok(())) => ctx.dirty(),
        None => {}
    }
}

/// gluPerspective.
pub(crate) fn glu_perspective<B: Backend>(ctx: &mut GlContext<B>, fovy: f64, aspect: f64, near: f64, far: f64) {
    if let Some(m) = matrix::glu_perspective(fovy, aspect, near, far) {
        ctx.mult(m);
    }
}

/// gluLookAt (the facade packs eye, centre and up into vectors).
pub(crate) fn glu_look_at<B: Backend>(ctx: &mut GlContext<B>, eye: DVec3, center: DVec3, up: DVec3) {
    ctx.mult(matrix::glu_look_at(eye, center, up))
}

/// gluOrtho2D.
pub(crate) fn glu_ortho_2d<B: Backend>(ctx: &mut GlContext<B>, l: f64, r: f64, b: f64, t: f64) {
    ctx.ortho(l, r, b, t, -1.0, 1.0)
}

impl<B: Backend> GlContext<B> {
    /// Multiplies the current matrix by `m` (glMultMatrix and the calls built on it).
    pub(crate) fn mult(&mut self, m: Mat4) {
        if self.record(|| crate::lists::ListOp::MultMatrix(m)) || self.in_begin() {
            return;
        }
        if let Some(s) = self.stack() {
            s.mult(m);
            self.dirty();
        }
    }
}
