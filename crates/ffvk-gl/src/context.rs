//! The GL context: state, the error model, the command list and the backend it flushes to.
//!
//! Error model (GL 2.1 §2.5): a failing call records its error and has no other effect;
//! the first error is kept until glGetError reads it.

use std::panic::Location;
use std::sync::Arc;

use glam::{Mat4, Vec4};

use crate::cmd::{BoundUnit, CommandList, DrawState, DrawUniforms, LightingShape, Prim, Vertex};
use crate::consts as gl;
use crate::enums::{CompareFunc, MatrixMode, ShadeModel};
use crate::state::*;
use crate::texture::{TexTarget, TextureObject};
use crate::GLenum;

/// Largest point size handed to the shader (GL_ALIASED_POINT_SIZE_RANGE's max).
const MAX_POINT_SIZE: f32 = crate::query::POINT_SIZE_MAX;

/// What a backend can fail with; mapped to GL_OUT_OF_MEMORY where GL would report it.
#[derive(Debug, thiserror::Error)]
pub enum BackendError {
    /// Device or host memory exhausted.
    #[error("out of memory: {0}")]
    OutOfMemory(String),
    /// The device was lost; the context is unusable.
    #[error("device lost")]
    DeviceLost,
    /// Anything else (shader compile failure, driver error).
    #[error("{0}")]
    Other(String),
}

/// Which buffer of a depth-stencil image [`Backend::read_depth_stencil`] reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DepthStencilAspect {
    /// The depth buffer.
    Depth,
    /// The stencil buffer.
    Stencil,
    /// The depth buffer as the bits of f32 values: a 32-bit depth buffer's values at full
    /// precision (reads only; `Backend::depth32`).
    DepthFloat,
}

/// The executor of command lists (ffvk's Vulkan renderer, or a null backend in tests).
pub trait Backend {
    /// Executes and clears the recorded work (a flush point).
    fn execute(&mut self, list: &mut CommandList) -> Result<(), BackendError>;
    /// Executes pending work, then reads `[x, y, w, h]` of the colour buffer as RGBA8,
    /// rows bottom-first (GL order). The rectangle lies inside the framebuffer.
    fn read_rgba8(&mut self, list: &mut CommandList, rect: [i32; 4]) -> Result<Vec<u8>, BackendError>;
    /// Reads `level`, `layer` (cube face or 3D slice) of texture `id` after everything in
    /// `list`: `size` RGBA8 texels, bottom row first (glGetTexImage; RGBA16, 8 bytes a
    /// texel, for a 16-bit chain, `wide.rs`), or for a depth texture's chain one f32 depth
    /// value (4 bytes) a texel. None = the backend holds no
    /// such image; the default executes `list` and reads none.
    fn read_texture(
        &mut self,
        list: &mut CommandList,
        id: u64,
        level: u32,
        layer: u32,
        size: (u32, u32),
    ) -> Result<Option<Vec<u8>>, BackendError> {
        let _ = (id, level, layer, size);
        self.execute(list)?;
        Ok(None)
    }
    /// Reads the stencil indices (one byte a texel, bottom row first) of `level`, `layer`
    /// of a depth-stencil texture chain `id` after everything in `list` (glGetTexImage of
    /// DEPTH_STENCIL). None = the backend holds no such image or it has no stencil; the
    /// default executes `list` and reads none.
    fn read_texture_stencil(
        &mut self,
        list: &mut CommandList,
        id: u64,
        level: u32,
        layer: u32,
        size: (u32, u32),
    ) -> Result<Option<Vec<u8>>, BackendError> {
        let _ = (id, level, layer, size);
        self.execute(list)?;
        Ok(None)
    }
    /// Executes pending work, then reads `[x, y, w, h]` of the current target's depth
    /// buffer (`DepthStencilAspect::Depth`: 24-bit unsigned normalized values; `DepthFloat`:
    /// f32 bits) or stencil buffer (8-bit values), rows bottom-first; the rectangle lies
    /// inside the framebuffer.
    /// The default reads zeros.
    fn read_depth_stencil(
        &mut self,
        list: &mut CommandList,
        rect: [i32; 4],
        aspect: DepthStencilAspect,
    ) -> Result<Vec<u32>, BackendError> {
        let _ = aspect;
        self.execute(list)?;
        Ok(vec![0; (rect[2].max(0) * rect[3].max(0)) as usize])
    }
    /// Whether DEPTH_COMPONENT32(F) textures and renderbuffers are stored in 32 bits
    /// (`ChainStorage::Depth32`, `Cmd::RenderbufferAlloc::depth32`; GL reports the bits
    /// kept: 32, else 24). The default keeps 24.
    fn depth32(&self) -> bool {
        false
    }
    /// Whether DEPTH32F_STENCIL8 textures are stored with 32-bit float depth
    /// (`ChainStorage::Depth32Stencil`; GL reports 32 depth bits, else 24). The default
    /// keeps 24.
    fn depth32_stencil(&self) -> bool {
        false
    }
    /// Whether textures stored at 16 bits a component (`ChainStorage::Rgba16`, `wide.rs`)
    /// can be a framebuffer object's colour buffer, rendered, blended and cleared at 16
    /// bits; else such framebuffers are FRAMEBUFFER_UNSUPPORTED. The default: no.
    fn wide_color_attachments(&self) -> bool {
        false
    }
    /// Executes pending work and waits for the device.
    fn finish(&mut self, list: &mut CommandList) -> Result<(), BackendError>;
    /// Size of the default framebuffer.
    fn framebuffer_size(&self) -> (u32, u32);
    /// Size of the default framebuffer reads come from: another drawable's than the draw
    /// one while a window system binds a read drawable (GLX 1.3 §3.3.7); reads are clipped
    /// to it. The default is [`Self::framebuffer_size`].
    fn read_framebuffer_size(&self) -> (u32, u32) {
        self.framebuffer_size()
    }
    /// Bits of the default framebuffer's stencil buffer: 0 for a window whose GLX/EGL
    /// config has none (the stencil test then passes, GL 2.1 §4.1.5). The default has
    /// [`crate::stencil::STENCIL_BITS`].
    fn default_stencil_bits(&self) -> u32 {
        crate::stencil::STENCIL_BITS
    }
    /// Executes pending work, then the samples counted by occlusion query `id`
    /// (`Cmd::Query`); None while not available, unless `wait`, which waits for it. The
    /// default counts nothing.
    fn query_result(&mut self, list: &mut CommandList, id: u32, wait: bool) -> Result<Option<u64>, BackendError> {
        let _ = (id, wait);
        self.execute(list)?;
        Ok(Some(0))
    }
}

/// A backend that executes nothing and reads back black: enough to drive the GL
/// state machine alone (unit tests, the replayer's coverage report).
pub struct NullBackend;

impl Backend for NullBackend {
    fn read_texture(
        &mut self,
        list: &mut CommandList,
        _id: u64,
        _level: u32,
        _layer: u32,
        (w, h): (u32, u32),
    ) -> Result<Option<Vec<u8>>, BackendError> {
        self.execute(list)?;
        Ok(Some(vec![0; w as usize * h as usize * 4]))
    }
    fn execute(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        *list = CommandList::default();
        Ok(())
    }
    fn read_rgba8(&mut self, list: &mut CommandList, rect: [i32; 4]) -> Result<Vec<u8>, BackendError> {
        self.execute(list)?;
        Ok(vec![0; (rect[2].max(0) * rect[3].max(0) * 4) as usize])
    }
    fn finish(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        self.execute(list)
    }
    fn framebuffer_size(&self) -> (u32, u32) {
        (16, 16)
    }
}

/// A GL context over a backend. Implements [`crate::Gl`].
pub struct GlContext<B: Backend> {
    pub(crate) error: GLenum,
    pub(crate) transform: Transform,
    pub(crate) raster: Raster,
    pub(crate) lighting: Lighting,
    pub(crate) textures: Textures,
    pub(crate) current: Current,
    pub(crate) client: ClientState,
    pub(crate) buffers: crate::buffers::Buffers,
    pub(crate) immediate: Immediate,
    pub(crate) list: CommandList,
    /// Draw state shared by draws until something changes (then rebuilt).
    pub(crate) draw_state: Option<Arc<DrawState>>,
    pub(crate) backend: B,
    /// Set when the backend failed irrecoverably (device lost): calls become no-ops.
    pub(crate) lost: bool,
    pub(crate) last_backend_error: Option<String>,
    pub(crate) attrib_stack: Vec<crate::attrib::Saved>,
    pub(crate) lists: crate::lists::Lists,
    pub(crate) raster_pos: RasterPos,
    /// glPushClientAttrib's stack (`clientattrib.rs`).
    pub(crate) client_stack: Vec<crate::clientattrib::SavedClient>,
    pub(crate) fbo: crate::fbo::Framebuffers,
    pub(crate) capture: Option<crate::capture::Capture>,
    /// ffvk's direct dual-paraboloid look-up is on.
    /// The draws being emitted carry colours lit on the CPU (`matdraw.rs`): their state
    /// is built unlit (the separate specular colour as the colour sum).
    pub(crate) prelit: bool,
    pub(crate) dp_direct: bool,
    /// Scratch vertices for array draws (kept to avoid per-draw allocation).
    pub(crate) scratch: Vec<Vertex>,
    /// Where debug messages go.
    pub(crate) messages: crate::debug::Messages,
    /// Occlusion query objects.
    pub(crate) queries: crate::queries::Queries,
    /// glRenderMode, the selection and feedback buffers and the name stack.
    pub(crate) select: crate::select::SelectState,
}

impl<B: Backend> GlContext<B> {
    /// A context in GL's initial state, with the viewport covering the framebuffer.
    pub fn new(backend: B) -> Self {
        let (w, h) = backend.framebuffer_size();
        let (w, h) = (w as i32, h as i32);
        // The default objects: backend ids 1 and 2.
        let mut textures = Textures { next_id: 4, next_name: 1, ..Textures::default() };
        let (mut tex2d, mut cube) = (TextureObject::new(1), TextureObject::new(2));
        tex2d.set_target(TexTarget::Tex2D);
        cube.set_target(TexTarget::CubeMap);
        textures.objects.insert(0, tex2d);
        textures.default_cube = Some(cube);
        // The default 1D object: backend id 3.
        let mut tex1d = TextureObject::new(3);
        tex1d.set_target(TexTarget::Tex1D);
        textures.default_1d = Some(tex1d);
        // The default 3D object: a backend id of its own, out of the counter's way.
        let mut tex3d = TextureObject::new(crate::tex3d::DEFAULT_ID);
        tex3d.set_target(TexTarget::Tex3D);
        textures.default_3d = Some(tex3d);
        let mut rect = TextureObject::new(crate::texrect::DEFAULT_ID);
        rect.set_target(TexTarget::Rect);
        textures.default_rect = Some(rect);
        Self {
            error: gl::NO_ERROR,
            transform: Transform::new(w, h),
            raster: Raster::new(w, h),
            lighting: Lighting::default(),
            textures,
            current: Current::default(),
            client: ClientState::default(),
            buffers: crate::buffers::Buffers::default(),
            immediate: Immediate::default(),
            list: CommandList::default(),
            draw_state: None,
            backend,
            lost: false,
            last_backend_error: None,
            attrib_stack: Vec::new(),
            lists: crate::lists::Lists::default(),
            raster_pos: RasterPos::default(),
            client_stack: Vec::new(),
            fbo: crate::fbo::Framebuffers::default(),
            capture: None,
            dp_direct: false,
            prelit: false,
            scratch: Vec::new(),
            messages: crate::debug::Messages::default(),
            queries: crate::queries::Queries::default(),
            select: crate::select::SelectState::default(),
        }
    }

    /// Installs a debug-message callback (KHR_debug's glDebugMessageCallback): it receives
    /// every GL error this context records and every call ffvk accepts without doing what
    /// GL does, as text naming the call. `None` restores the default (the `log` crate when
    /// a logger is installed, else the first message of each kind on stderr).
    pub fn set_debug_callback(&mut self, callback: Option<crate::debug::DebugCallback>) {
        self.messages.callback = callback;
    }

    /// The backend (e.g. to reach the renderer's statistics).
    pub fn backend(&self) -> &B {
        &self.backend
    }

    /// Mutable access to the backend.
    pub fn backend_mut(&mut self) -> &mut B {
        &mut self.backend
    }

    /// The last backend failure's message (device lost, shader failure, ...).
    pub fn last_backend_error(&self) -> Option<&str> {
        self.last_backend_error.as_deref()
    }

    /// Whether the bound framebuffer can be rendered into or read from; records
    /// INVALID_FRAMEBUFFER_OPERATION when it cannot (GL 3.0 §4.4.4).
    #[track_caller]
    pub(crate) fn framebuffer_complete(&mut self) -> bool {
        if self.fbo.bound == 0 || self.capture.is_some() || self.fbo_status() == gl::FRAMEBUFFER_COMPLETE {
            return true;
        }
        let status = crate::debug::enum_label(self.fbo_status());
        let fbo = self.fbo.bound;
        self.set_error_why(
            gl::INVALID_FRAMEBUFFER_OPERATION,
            format_args!("framebuffer {fbo} is incomplete: {status}"),
        );
        false
    }

    /// The framebuffer check of an array draw: as [`Self::framebuffer_complete`], but not
    /// while a list is compiled (Mesa reports nothing for an empty draw then).
    #[track_caller]
    pub(crate) fn draw_framebuffer_ok(&mut self) -> bool {
        self.lists.compiling.is_some() || self.framebuffer_complete()
    }

    /// Records `e` unless an error is already pending, and reports it as a debug message
    /// that names the GL call of the caller's source line.
    #[track_caller]
    pub(crate) fn set_error(&mut self, e: GLenum) {
        self.record_error(e, Location::caller(), None);
    }

    /// [`Self::set_error`] with the reason: the offending argument, sizes given and needed.
    #[track_caller]
    pub(crate) fn set_error_why(&mut self, e: GLenum, why: std::fmt::Arguments<'_>) {
        self.record_error(e, Location::caller(), Some(why));
    }

    fn record_error(&mut self, e: GLenum, loc: &'static Location<'static>, why: Option<std::fmt::Arguments<'_>>) {
        if self.error == gl::NO_ERROR {
            self.error = e;
        }
        // Every error is reported (KHR_debug), the sticky first one and later ones alike.
        if self.messages.wanted(crate::debug::DebugType::Error, loc) {
            let m = crate::debug::error_message(e, loc, why);
            self.messages.deliver(&m, loc);
        }
    }

    /// Reports a call that ffvk accepts without doing what GL does (not implemented, draw
    /// skipped): no GL error, but the picture may differ from real GL's.
    #[track_caller]
    pub(crate) fn report(&mut self, what: std::fmt::Arguments<'_>) {
        self.report_kind(crate::debug::DebugType::UndefinedBehavior, what);
    }

    /// [`Self::report`] with another message type.
    #[track_caller]
    pub(crate) fn report_kind(&mut self, kind: crate::debug::DebugType, what: std::fmt::Arguments<'_>) {
        let loc = Location::caller();
        if self.messages.wanted(kind, loc) {
            let m = crate::debug::report_message(kind, loc, what);
            self.messages.deliver(&m, loc);
        }
    }

    /// Records INVALID_OPERATION and returns true inside glBegin/glEnd.
    #[track_caller]
    pub(crate) fn in_begin(&mut self) -> bool {
        // While a list is compiled its glBegin (COMPILE or COMPILE_AND_EXECUTE) begins no
        // primitive for the calls GL does not compile (Mesa: queries, glFinish and pixel
        // store are fine there); compiled calls are refused by `record` instead, which
        // compiles GL's error (`lists::allowed_in_begin`).
        if self.compiling() {
            return false;
        }
        let Some(mode) = self.immediate.mode else { return false };
        let mode = crate::debug::mode_label(mode.gl());
        self.set_error_why(
            gl::INVALID_OPERATION,
            format_args!("not allowed between glBegin({mode}) and glEnd (only vertex attributes, glMaterial, glCallList and glEvalCoord are)"),
        );
        true
    }

    /// [`Self::in_begin`] for a call GL compiles into display lists but ffvk does not
    /// record as itself at this point (it is validated first, or turned into other
    /// calls): between the glBegin and glEnd of a list being compiled the list gets GL's
    /// error instead of the call (Mesa's OPCODE_ERROR), and the call is refused
    /// (COMPILE: not executed; COMPILE_AND_EXECUTE: INVALID_OPERATION now too).
    #[track_caller]
    pub(crate) fn refuse_in_begin(&mut self) -> bool {
        if self.immediate.mode.is_some() && self.compiling() {
            self.refuse_compiled();
            return true;
        }
        self.in_begin()
    }

    /// Any state that draws capture changed.
    pub(crate) fn dirty(&mut self) {
        // An unreferenced state goes back to the pool (no allocation on the next rebuild).
        if let Some(s) = self.draw_state.take() {
            self.list.recycle(s);
        }
    }

    #[track_caller]
    pub(crate) fn backend_result(&mut self, r: Result<(), BackendError>) {
        if let Err(e) = r {
            self.lost |= matches!(e, BackendError::DeviceLost);
            // Every backend failure is GL_OUT_OF_MEMORY to the program; the text says which.
            self.set_error_why(gl::OUT_OF_MEMORY, format_args!("the Vulkan backend failed: {e}"));
            log::error!("ffvk: {e}");
            self.last_backend_error = Some(e.to_string());
        }
    }

    /// Flush point: hands recorded work to the backend.
    pub fn flush_commands(&mut self) {
        if self.lost {
            // Nothing will execute it: drop it rather than let it grow without bound.
            self.list.reset();
            return;
        }
        if self.list.is_empty() {
            return;
        }
        let r = self.backend.execute(&mut self.list);
        self.list.reset();
        self.backend_result(r);
    }

    /// The matrix stack selected by glMatrixMode (texture: the active unit's). None, with
    /// INVALID_OPERATION, for the texture matrix of an image unit without coordinates
    /// (GL 2.1 §2.11.2; `imageunits.rs`).
    #[track_caller]
    pub(crate) fn stack(&mut self) -> Option<&mut crate::matrix::Stack> {
        Some(match self.transform.mode {
            MatrixMode::Projection => &mut self.transform.projection,
            MatrixMode::Texture => {
                let unit = crate::imageunits::fixed_unit(self, "the texture matrix")?;
                &mut self.transform.texture[unit]
            }
            MatrixMode::Modelview => &mut self.transform.modelview,
            MatrixMode::Color => &mut self.raster.imaging.color_matrix,
        })
    }

    /// The texture object a unit has bound to `target`.
    pub(crate) fn bound_object(&self, unit: usize, target: TexTarget) -> Option<&TextureObject> {
        let tex = &self.textures;
        match (target, crate::imageunits::binding(tex, unit, target)) {
            (TexTarget::Tex1D, 0) => tex.default_1d.as_ref(),
            (TexTarget::CubeMap, 0) => tex.default_cube.as_ref(),
            (TexTarget::Tex3D, 0) => tex.default_3d.as_ref(),
            (TexTarget::Rect, 0) => tex.default_rect.as_ref(),
            (_, name) => tex.objects.get(&name),
        }
    }

    /// Resolves a unit as Mesa does: the highest enabled *complete* target wins.
    fn resolve_unit(&self, i: usize) -> Option<BoundUnit> {
        let u = &self.textures.units[i];
        // Mesa's precedence: cube > 3D > rectangle > 2D > 1D.
        let order = [
            (u.enabled_cube, TexTarget::CubeMap),
            (u.enabled_3d, TexTarget::Tex3D),
            (u.enabled_rect, TexTarget::Rect),
            (u.enabled_2d, TexTarget::Tex2D),
            (u.enabled_1d, TexTarget::Tex1D),
        ];
        for (enabled, target) in order {
            if !enabled {
                continue;
            }
            let Some(obj) = self.bound_object(i, target) else { continue };
            // A bound sampler object replaces the texture's sampling state (`samplers.rs`).
            let mut params = crate::samplers::merged(self, i, &obj.params);
            let Some(mut levels) = obj.completeness_with(&params) else { continue };
            // A depth image (sampled as (d, d, d, d)) expands as DEPTH_TEXTURE_MODE.
            let base_internal = obj.faces.first().and_then(|f| f.get(levels.base as usize)).copied().flatten();
            match base_internal.and_then(|l| crate::shadow::mode_base(l.internal, &obj.params.depth)) {
                Some(m) => levels.format = m,
                None => params.depth.compare = false,
            }
            let texgen = std::array::from_fn(|c| u.texgen[c].enabled.then_some(u.texgen[c].mode));
            return Some(BoundUnit {
                id: obj.id,
                target,
                levels,
                params,
                env_mode: u.env_mode,
                combine: u.env_mode.combines().then(|| u.combine.key(u.env_mode == crate::enums::EnvMode::Combine4Nv)),
                texgen,
                texmat: !is_identity(&self.transform.texture[i].top()),
                unit_lod_bias: u.lod_bias,
                seamless: self.raster.cube_seamless,
                polycube: obj.polycube.filter(|_| target == TexTarget::Tex2D),
            });
        }
        None
    }

    pub(crate) fn build_draw_state(&self) -> DrawState {
        let mv = self.transform.modelview.top();
        let proj = self.transform.projection.top();
        let inv = mv.inverse();
        let l = &self.lighting;
        let mut u: DrawUniforms = bytemuck::Zeroable::zeroed();
        u.mvp = (proj * mv).to_cols_array();
        u.modelview = mv.to_cols_array();
        u.normal_matrix = inv.transpose().to_cols_array();
        for i in 0..UNITS {
            u.texmat[i] = self.transform.texture[i].top().to_cols_array();
            let unit = &self.textures.units[i];
            for c in 0..4 {
                u.obj_plane[i * 4 + c] = unit.texgen[c].object_plane.to_array();
                u.eye_plane[i * 4 + c] = unit.texgen[c].eye_plane.to_array();
            }
            u.env_color[i] = unit.env_color;
        }
        for (i, light) in l.lights.iter().enumerate() {
            u.light_ambient[i] = light.ambient.to_array();
            u.light_diffuse[i] = light.diffuse.to_array();
            u.light_specular[i] = light.specular.to_array();
            u.light_position[i] = light.position.to_array();
            let cos = if light.spot_cutoff == 180.0 { -2.0 } else { light.spot_cutoff.to_radians().cos() };
            u.light_spot[i] = light.spot_direction.extend(cos).to_array();
            let [k0, k1, k2] = light.attenuation;
            u.light_atten[i] = [k0, k1, k2, light.spot_exponent];
        }
        for f in 0..2 {
            let m = &l.material[f];
            u.mat_emission[f] = m.emission.to_array();
            u.mat_ambient[f] = m.ambient.to_array();
            u.mat_diffuse[f] = m.diffuse.to_array();
            u.mat_specular[f] = m.specular.to_array();
        }
        u.mat_shininess = [l.material[0].shininess, l.material[1].shininess, 0.0, 0.0];
        u.scene_ambient = l.model_ambient.to_array();
        // RESCALE_NORMAL factor: 1/|third column of the inverse's upper 3x3| (GL 2.1 §2.11.3).
        let row = glam::Vec3::new(inv.x_axis.z, inv.y_axis.z, inv.z_axis.z);
        let f = if row.length() > 0.0 { 1.0 / row.length() } else { 1.0 };
        // GL keeps any positive point size (NaN and infinity too); the shader gets a
        // finite one (Vulkan clamps it to the device's range).
        let ps = self.raster.point_size;
        let ps = if ps.is_nan() { 1.0 } else { ps.min(MAX_POINT_SIZE) };
        u.misc = [0.0, f, ps, 0.0];
        u.alpha_ref = [self.raster.alpha_ref, 0.0, 0.0, 0.0];
        (u.fog_color, u.fog_params) = self.raster.fog.uniforms();
        u.clip_plane = self.raster.clip.uniforms();
        (u.point_atten, u.point_clamp) = crate::points::uniforms(&self.raster.points);
        u.viewport = self.transform.viewport.map(|v| v as f32);
        u.stipple = crate::stipple::uniform(&self.raster.stipple.pattern);
        if let Some(c) = &self.capture {
            u.face_vp = c.face_vp.map(|m| m.to_cols_array());
            u.dp = c.dp;
        }

        let mask = l.light_enabled.iter().enumerate().fold(0u8, |m, (i, &e)| if e { m | 1 << i } else { m });
        let r = &self.raster;
        let mut fixed = r.fixed;
        fixed.blend = r.blend_enabled.then(|| r.blend_ext.pipeline(r.blend_func));
        fixed.polygon_mode = crate::polymode::effective(r);
        fixed.depth_bias = r.blend_ext.depth_bias(fixed.polygon_mode[0]);
        fixed.cull = r.cull_enabled.then_some(r.cull_face);
        let stencil_bits = self.stencil_bits();
        fixed.stencil = r.stencil.pipeline(stencil_bits);
        fixed.logic_op = r.buffers.logic_enabled.then_some(r.buffers.logic_op);
        if !self.draws_color() {
            // glDrawBuffer(NONE) (or an attachment ffvk does not render): no colour writes.
            fixed.color_mask = [false; 4];
        }
        // A 16-bit colour attachment keeps its base format's expanded channels (`fbowide.rs`).
        fixed.color_mask = self.wide_write_mask(fixed.color_mask);
        if self.draw_lacks_alpha() {
            // An RGB attachment: destination alpha reads 1 and is never written (`noalpha.rs`).
            fixed.blend = fixed.blend.map(crate::noalpha::opaque_blend);
            fixed.color_mask[3] = false;
        }
        fixed.line_stipple = r.lines.stipple;
        fixed.line_smooth = r.lines.smooth;
        let units: [Option<BoundUnit>; UNITS] = std::array::from_fn(|i| self.resolve_unit(i));
        for (i, p) in units.iter().enumerate().filter_map(|(i, b)| Some((i, b.as_ref()?.polycube?))) {
            [u.polycube[2 * i], u.polycube[2 * i + 1]] = p.uniforms();
        }
        DrawState {
            uniforms: u,
            units,
            lighting: LightingShape {
                enabled: l.enabled && !self.prelit,
                mask,
                two_side: l.two_side,
                local_viewer: l.local_viewer,
                separate_specular: l.separate_specular,
                color_material: l.color_material.then_some((l.color_material_face, l.color_material_mode)),
            },
            normalize: l.normalize,
            rescale_normal: l.rescale_normal,
            alpha_func: (r.alpha_test && r.alpha_func != CompareFunc::Always).then_some(r.alpha_func),
            flat: r.shade_model == ShadeModel::Flat,
            raster: fixed,
            viewport: self.transform.viewport,
            depth_range: self.transform.depth_range,
            scissor: r.scissor_test.then_some(r.scissor),
            layered: self.capture.as_ref().is_some_and(|c| c.paraboloid.is_none()),
            capture_face: self.capture.as_ref().and_then(|c| c.face),
            paraboloid: self.capture.as_ref().and_then(|c| c.paraboloid),
            dp_direct: self.dp_direct,
            fog: r.fog.enabled.then_some(r.fog.mode),
            fog_coord: r.fog.enabled && r.fog.source == crate::enums::FogCoordSource::FogCoordinate,
            fog_distance: r.fog.distance,
            color_sum: if self.prelit { l.separate_specular } else { r.color_sum && !l.enabled },
            stencil_dynamic: r.stencil.dynamic(stencil_bits),
            clip_planes: r.clip.mask(),
            line_width: crate::lines::draw_width(r.line_width),
            line_stipple: (r.lines.factor as u32, r.lines.pattern),
            point_sprite: r.points.sprite.then(|| {
                let p = &r.points;
                (
                    p.coord_replace.iter().enumerate().fold(0u8, |m, (i, &c)| if c { m | 1 << i } else { m }),
                    p.origin_lower,
                )
            }),
            point_atten: r.points.attenuated(),
            point_smooth: r.points.smooth && !r.points.sprite,
            polygon_stipple: r.stipple.enabled,
            replicate_red: self.wide_replicate(),
        }
    }

    /// Appends a draw whose vertices `fill` writes straight into the frame's vertex array
    /// (no intermediate buffer: steady-state frames reuse the list's capacity).
    #[track_caller]
    pub(crate) fn emit_with(&mut self, fill: impl FnOnce(&mut Vec<Vertex>) -> Prim) {
        if self.lost || !self.framebuffer_complete() {
            return;
        }
        self.sync_target();
        let first = self.list.vertices.len();
        let prim = fill(&mut self.list.vertices);
        let count = self.list.vertices.len() - first;
        if count == 0 {
            return;
        }
        let state = self.current_state();
        self.list.cmds.push(crate::cmd::Cmd::Draw { prim, first: first as u32, count: count as u32, state });
        // Keep command lists bounded for programs that never reach a flush point.
        if self.list.vertices.len() > 1 << 20 {
            self.flush_commands();
        }
    }

    /// Appends a draw of a display list's compiled geometry (`lists_compiled.rs`): the
    /// vertices stay in the list's buffer, nothing is copied into the frame.
    pub(crate) fn emit_geometry(&mut self, prim: Prim, geometry: &Arc<crate::cmd::ListGeometry>) {
        if self.lost || !self.framebuffer_complete() || geometry.is_empty() {
            return;
        }
        self.sync_target();
        let state = self.current_state();
        self.list.cmds.push(crate::cmd::Cmd::DrawList { prim, geometry: geometry.clone(), state });
    }

    /// The shared draw state, rebuilt after a change into a recycled allocation.
    fn current_state(&mut self) -> Arc<DrawState> {
        if let Some(s) = &self.draw_state {
            return s.clone();
        }
        let fresh = self.build_draw_state();
        let state = match self.list.state_pool.pop() {
            Some(mut a) => match Arc::get_mut(&mut a) {
                Some(slot) => {
                    *slot = fresh;
                    a
                }
                None => Arc::new(fresh),
            },
            None => Arc::new(fresh),
        };
        self.draw_state = Some(state.clone());
        state
    }

    /// The current vertex with the given position (immediate mode).
    pub(crate) fn vertex_at(&self, p: Vec4) -> Vertex {
        let c = &self.current;
        let [r, g, b, _] = c.secondary;
        Vertex {
            position: p.to_array(),
            normal: c.normal,
            color: c.color,
            tex: c.tex,
            secondary: [r, g, b],
            fog_coord: c.fog_coord,
            edge_flag: c.edge_flag as u32,
        }
    }

    /// Eye-space transform of a light position or plane at specification time.
    pub(crate) fn modelview(&self) -> Mat4 {
        self.transform.modelview.top()
    }
}
