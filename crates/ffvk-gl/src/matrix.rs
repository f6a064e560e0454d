//! Matrix stacks with GL's (Mesa's) depths, and GL/GLU matrix constructors.
//!
//! Matrices are f32 column-major like GL's; GLU's constructors compute in f64 and convert,
//! as SGI GLU does before calling glMultMatrixd.

use glam::{DMat4, DVec3, Mat4};

/// Depth of the modelview stack (GL_MAX_MODELVIEW_STACK_DEPTH on Mesa).
pub const MODELVIEW_DEPTH: usize = 32;
/// Depth of the projection stack (Mesa: 32).
pub const PROJECTION_DEPTH: usize = 32;
/// Depth of each texture stack (Mesa: 10).
pub const TEXTURE_DEPTH: usize = 10;

/// A matrix stack; `top` is the current matrix.
#[derive(Clone, Debug, PartialEq)]
pub struct Stack {
    items: Vec<Mat4>,
    max: usize,
}

/// Stack over- or underflow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StackError {
    /// Push on a full stack.
    Overflow,
    /// Pop of the last entry.
    Underflow,
}

impl Stack {
    /// A stack holding the identity, with room for `max` entries.
    pub fn new(max: usize) -> Self {
        Self { items: vec![Mat4::IDENTITY], max }
    }
    /// Current matrix.
    pub fn top(&self) -> Mat4 {
        *self.items.last().unwrap_or(&Mat4::IDENTITY)
    }
    /// Replaces the current matrix.
    pub fn set(&mut self, m: Mat4) {
        if let Some(t) = self.items.last_mut() {
            *t = m;
        }
    }
    /// Current = current × m (GL post-multiplies).
    pub fn mult(&mut self, m: Mat4) {
        let t = self.top();
        self.set(t * m);
    }
    /// glPushMatrix.
    pub fn push(&mut self) -> Result<(), StackError> {
        if self.items.len() >= self.max {
            return Err(StackError::Overflow);
        }
        self.items.push(self.top());
        Ok(())
    }
    /// glPopMatrix.
    pub fn pop(&mut self) -> Result<(), StackError> {
        if self.items.len() <= 1 {
            return Err(StackError::Underflow);
        }
        self.items.pop();
        Ok(())
    }
    /// Entries on the stack (GL_*_STACK_DEPTH).
    pub fn depth(&self) -> usize {
        self.items.len()
    }
    /// Maximum depth.
    pub fn max_depth(&self) -> usize {
        self.max
    }
}

/// glRotate's matrix (angle in degrees; the axis is normalised, as GL says).
pub fn rotate(angle: f32, x: f32, y: f32, z: f32) -> Mat4 {
    let len = (x * x + y * y + z * z).sqrt();
    if len == 0.0 {
        return Mat4::IDENTITY;
    }
    Mat4::from_axis_angle(glam::Vec3::new(x / len, y / len, z / len), angle.to_radians())
}

/// glFrustum's matrix; None when GL reports INVALID_VALUE.
pub fn frustum(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Option<Mat4> {
    if n <= 0.0 || f <= 0.0 || l == r || b == t || n == f {
        return None;
    }
    let m = DMat4::from_cols_array(&[
        2.0 * n / (r - l),
        0.0,
        0.0,
        0.0,
        0.0,
        2.0 * n / (t - b),
        0.0,
        0.0,
        (r + l) / (r - l),
        (t + b) / (t - b),
        -(f + n) / (f - n),
        -1.0,
        0.0,
        0.0,
        -2.0 * f * n / (f - n),
        0.0,
    ]);
    Some(m.as_mat4())
}

/// glOrtho's matrix; None when GL reports INVALID_VALUE.
pub fn ortho(l: f64, r: f64, b: f64, t: f64, n: f64, f: f64) -> Option<Mat4> {
    if l == r || b == t || n == f {
        return None;
    }
    let m = DMat4::from_cols_array(&[
        2.0 / (r - l),
        0.0,
        0.0,
        0.0,
        0.0,
        2.0 / (t - b),
        0.0,
        0.0,
        0.0,
        0.0,
        -2.0 / (f - n),
        0.0,
        -(r + l) / (r - l),
        -(t + b) / (t - b),
        -(f + n) / (f - n),
        1.0,
    ]);
    Some(m.as_mat4())
}

/// gluPerspective's matrix (SGI GLU: no matrix when the arguments are degenerate).
pub fn glu_perspective(fovy: f64, aspect: f64, near: f64, far: f64) -> Option<Mat4> {
    let radians = fovy / 2.0 * std::f64::consts::PI / 180.0;
    let dz = far - near;
    let sine = radians.sin();
    if dz == 0.0 || sine == 0.0 || aspect == 0.0 {
        return None;
    }
    let cotangent = radians.cos() / sine;
    let m = DMat4::from_cols_array(&[
        cotangent / aspect,
        0.0,
        0.0,
        0.0,
        0.0,
        cotangent,
        0.0,
        0.0,
        0.0,
        0.0,
        -(far + near) / dz,
        -1.0,
        0.0,
        0.0,
        -2.0 * near * far / dz,
        0.0,
    ]);
    Some(m.as_mat4())
}

/// gluLookAt's matrix (rotation, then the translation by −eye, as SGI GLU composes it).
pub fn glu_look_at(eye: DVec3, center: DVec3, up: DVec3) -> Mat4 {
    let norm = |v: DVec3| {
        let l = v.length();
        if l == 0.0 {
            v
        } else {
            v / l
        }
    };
    let forward = norm(center - eye);
    let side = norm(forward.cross(up));
    let up = side.cross(forward);
    let rot = DMat4::from_cols_array(&[
        side.x, up.x, -forward.x, 0.0, side.y, up.y, -forward.y, 0.0, side.z, up.z, -forward.z, 0.0, 0.0, 0.0, 0.0, 1.0,
    ]);
    // GLU multiplies the rotation in float (glMultMatrixf) and then calls glTranslated.
    rot.as_mat4() * Mat4::from_translation(glam::Vec3::new(-eye.x as f32, -eye.y as f32, -eye.z as f32))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stack_limits() {
        let mut s = Stack::new(2);
        assert_eq!(s.pop(), Err(StackError::Underflow));
        assert!(s.push().is_ok());
        assert_eq!(s.push(), Err(StackError::Overflow));
        assert_eq!(s.depth(), 2);
    }

    #[test]
    fn perspective_maps_near_to_minus_one() {
        let p = glu_perspective(90.0, 1.0, 1.0, 10.0).unwrap();
        let v = p * glam::Vec4::new(0.0, 0.0, -1.0, 1.0);
        assert!((v.z / v.w + 1.0).abs() < 1e-6);
        assert!(frustum(0.0, 1.0, 0.0, 1.0, 0.0, 1.0).is_none());
    }
}
