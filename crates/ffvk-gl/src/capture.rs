//! ffvk's layered cube capture: the six faces of a dynamic cube map rendered in one
//! layered rendering (a 2D-array view of the cube level, `gl_Layer` from the vertex
//! shader, each draw instanced ×6) — a path no GL implementation offers.
//!
//! ```text
//! ctx.begin_cube_capture(tex, 0, [0.0, 0.0, 0.0], 0.1, 20.0)?;   // like 6 × (viewport, gluPerspective(90), gluLookAt)
//! ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);        // clears all six faces
//! draw_environment(&mut ctx);                                    // modelview = world transforms
//! ctx.end_cube_capture();
//! ```
//!
//! Inside the bracket the projection matrix is ignored; each face uses a 90° perspective
//! with the slides' view directions and up vectors (+X, −X, +Y, −Y, +Z, −Z order), after
//! the modelview, which starts as a translation by −center. Lighting and eye-linear
//! texgen therefore see world-space (not per-face eye-space) positions.

use glam::{Mat4, Vec3};

use crate::cmd::{Paraboloid, RenderTarget};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::matrix;
use crate::texture::TexTarget;

/// An active capture.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Capture {
    pub(crate) target: RenderTarget,
    pub(crate) face_vp: [Mat4; 6],
    /// None: cube capture; else the paraboloid hemisphere captured.
    pub(crate) paraboloid: Option<Paraboloid>,
    /// Paraboloid near, far.
    pub(crate) dp: [f32; 4],
    saved_viewport: [i32; 4],
    /// Of a cube capture, the one face drawn into now ([`each_face`]); None: all six.
    pub(crate) face: Option<u32>,
}

/// Why a capture could not begin.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CaptureError {
    /// The name is not a cube map with a square image at `level` on every face (or, for a
    /// paraboloid capture, not a 2D texture with a square level 0).
    #[error("not a cube map with six equal square faces at that level, or not a square 2D texture")]
    NotACube,
    /// A capture is already active, or glBegin is open.
    #[error("a capture is already active or glBegin is open")]
    Busy,
    /// The texture is stored in a format ffvk does not render into (16 bits a component,
    /// `wide.rs`, or depth).
    #[error("the texture is stored in a format ffvk does not render into (16-bit or depth)")]
    NotRenderable,
}

/// The slides' face directions and up vectors, in GL face order (+X, −X, +Y, −Y, +Z, −Z).
pub const FACE_VIEWS: [([f32; 3], [f32; 3]); 6] = [
    ([1.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
    ([-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
    ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
    ([0.0, -1.0, 0.0], [0.0, 0.0, -1.0]),
    ([0.0, 0.0, 1.0], [0.0, -1.0, 0.0]),
    ([0.0, 0.0, -1.0], [0.0, -1.0, 0.0]),
];

impl<B: Backend> GlContext<B> {
    /// Starts rendering into all six faces of `texture`'s `level` at once.
    pub fn begin_cube_capture(
        &mut self,
        texture: u32,
        level: u32,
        center: [f32; 3],
        near: f32,
        far: f32,
    ) -> Result<(), CaptureError> {
        if self.capture.is_some() || self.immediate.mode.is_some() {
            return Err(CaptureError::Busy);
        }
        let obj = self.textures.objects.get(&texture).ok_or(CaptureError::NotACube)?;
        if obj.target != Some(TexTarget::CubeMap) {
            return Err(CaptureError::NotACube);
        }
        if obj.chain_storage() != crate::cmd::ChainStorage::Rgba8 {
            return Err(CaptureError::NotRenderable);
        }
        let l0 = obj.level(0, level as usize).copied().ok_or(CaptureError::NotACube)?;
        if l0.width != l0.height || (1..6).any(|f| obj.level(f, level as usize).copied() != Some(l0)) {
            return Err(CaptureError::NotACube);
        }
        let proj = matrix::glu_perspective(90.0, 1.0, near as f64, far as f64).unwrap_or(Mat4::IDENTITY);
        let face_vp = FACE_VIEWS.map(|(dir, up)| {
            let view = matrix::glu_look_at(glam::DVec3::ZERO, Vec3::from(dir).as_dvec3(), Vec3::from(up).as_dvec3());
            proj * view
        });
        let size = l0.width;
        let target = RenderTarget::LayeredCube { id: obj.id, level, size };
        self.capture = Some(Capture {
            target,
            face_vp,
            paraboloid: None,
            dp: [0.0; 4],
            saved_viewport: self.transform.viewport,
            face: None,
        });
        self.transform.viewport = [0, 0, size as i32, size as i32];
        self.transform.modelview.push().ok();
        self.transform.modelview.set(Mat4::from_translation(-Vec3::from(center)));
        self.dirty();
        Ok(())
    }

    /// Starts rendering the scene around `center` straight into a paraboloid map: level 0 of
    /// the square 2D `texture`, front (directions with z ≤ 0, as
    /// [`crate::envmap::paraboloid_direction`] defines them) or back. The vertex stage
    /// projects every vertex through the paraboloid (Heidrich–Seidel) instead of the
    /// projection matrix; depth is the distance from `center`, mapped from [near, far].
    /// Geometry must be finely tessellated (edges are straight in the map, not on the
    /// paraboloid) and must cover every direction for the disc mask (alpha 1 inside the
    /// disc, the clear colour's alpha outside): draw a sky sphere first. Ends with
    /// [`GlContext::end_cube_capture`].
    pub fn begin_paraboloid_capture(
        &mut self,
        texture: u32,
        front: bool,
        center: [f32; 3],
        near: f32,
        far: f32,
    ) -> Result<(), CaptureError> {
        if self.capture.is_some() || self.immediate.mode.is_some() {
            return Err(CaptureError::Busy);
        }
        let obj = self.textures.objects.get(&texture).ok_or(CaptureError::NotACube)?;
        if obj.target != Some(TexTarget::Tex2D) {
            return Err(CaptureError::NotACube);
        }
        if obj.chain_storage() != crate::cmd::ChainStorage::Rgba8 {
            return Err(CaptureError::NotRenderable);
        }
        let l0 = obj.level(0, 0).copied().ok_or(CaptureError::NotACube)?;
        if l0.width != l0.height {
            return Err(CaptureError::NotACube);
        }
        let size = l0.width;
        let target = RenderTarget::Paraboloid { id: obj.id, size };
        self.capture = Some(Capture {
            target,
            face_vp: [Mat4::IDENTITY; 6],
            paraboloid: Some(if front { Paraboloid::Front } else { Paraboloid::Back }),
            dp: [near, far, 0.0, 0.0],
            saved_viewport: self.transform.viewport,
            face: None,
        });
        self.transform.viewport = [0, 0, size as i32, size as i32];
        self.transform.modelview.push().ok();
        self.transform.modelview.set(Mat4::from_translation(-Vec3::from(center)));
        self.dirty();
        Ok(())
    }

    /// Switches ffvk's *direct* dual-paraboloid look-up on or off: with units 0 and 1
    /// holding the front and back maps (TEXTURE_2D enabled) and REFLECTION_MAP texgen on unit
    /// 0 (its texture matrix may rotate eye to world), each fragment normalises its
    /// reflection vector and reads the exact paraboloid coordinates of the right map — no
    /// projective interpolation, no alpha mask, no seam blend. Replaces units 0 and 1's
    /// environment (the result colour is the map's, alpha the fragment's).
    pub fn set_dual_paraboloid_direct(&mut self, on: bool) {
        if self.dp_direct != on {
            self.dp_direct = on;
            self.dirty();
        }
    }

    /// Ends the capture; rendering returns to the bound framebuffer.
    pub fn end_cube_capture(&mut self) {
        if let Some(c) = self.capture.take() {
            self.transform.viewport = c.saved_viewport;
            if self.transform.modelview.pop().is_err() {
                self.transform.modelview.set(Mat4::IDENTITY);
            }
            self.dirty();
        } else {
            self.set_error(gl::INVALID_OPERATION);
        }
    }
}

/// Runs `draw` once per face of the active layered cube capture, each run drawing into
/// that face only with the face's projection × view as the projection matrix: primitives
/// the CPU builds from window-space positions (outlined polygons, per-face polygon modes,
/// facing, LINE/POINT offsets) are then built for each face as GL builds them when the
/// face is rendered on its own. Without such a capture (or inside a run) `draw` runs
/// once. Returns whether any run drew.
pub(crate) fn each_face<B: Backend>(ctx: &mut GlContext<B>, mut draw: impl FnMut(&mut GlContext<B>) -> bool) -> bool {
    let Some(c) = ctx.capture.filter(|c| c.paraboloid.is_none() && c.face.is_none()) else { return draw(ctx) };
    let projection = ctx.transform.projection.top();
    let mut drawn = false;
    for (face, vp) in (0..).zip(c.face_vp) {
        set_face(ctx, Some(face), vp);
        drawn |= draw(ctx);
    }
    set_face(ctx, None, projection);
    drawn
}

/// Selects the face (None: all six) and the projection matrix of a capture's draws.
fn set_face<B: Backend>(ctx: &mut GlContext<B>, face: Option<u32>, projection: Mat4) {
    if let Some(c) = ctx.capture.as_mut() {
        c.face = face;
    }
    ctx.transform.projection.set(projection);
    ctx.dirty();
}
