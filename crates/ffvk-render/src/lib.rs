//! ffvk's Vulkan renderer: executes a frame's [`ffvk_gl::cmd::CommandList`] on
//! [`ffvk_vk`], implementing [`ffvk_gl::Backend`].
//!
//! Per flush: vertices are streamed into the slot's ring once; runs of clears and draws
//! become one dynamic rendering (textures they sample are transitioned first); transfer
//! commands (uploads, copies, mip generation) go between renderings. Shader modules,
//! pipelines and samplers are cached by key; nothing is allocated per draw in the steady
//! state.
#![warn(missing_docs)]

mod accum;
mod attach;
mod conv;
mod depthio;
mod disk_cache;
mod drawables;
mod exec;
mod framecopy;
mod frontback;
mod keys;
mod listgeom;
mod pipelines;
mod present;
mod queries;
mod srgbmip;
mod stream;
mod target;
mod texread;
mod textures;
mod transfer;
mod worker;

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use ffvk_gl::cmd::CommandList;
use ffvk_gl::{Backend, BackendError};
use ffvk_shadergen::{FragmentKey, ShaderCompiler, ShaderError, VertexKey};
use ffvk_vk::{Device, Frames, Pipeline, PipelineLayout, Sampler, SamplerDesc, ShaderModule, VkError};
pub use worker::UberMode;

pub use disk_cache::DiskCacheStats;
pub use framecopy::{FrameCopies, FrameCopy, HostAllocator, COPY_SLOTS};
pub use keys::{lower_env, PipelineKey};
pub use target::Target;

/// Renderer failures.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// From the Vulkan layer.
    #[error(transparent)]
    Vk(#[from] VkError),
    /// From shader generation.
    #[error(transparent)]
    Shader(#[from] ShaderError),
}

impl From<RenderError> for BackendError {
    fn from(e: RenderError) -> Self {
        match e {
            RenderError::Vk(VkError::OutOfMemory { what, detail }) => {
                BackendError::OutOfMemory(format!("{what}: {detail}"))
            }
            RenderError::Vk(VkError::DeviceLost) => BackendError::DeviceLost,
            e => BackendError::Other(e.to_string()),
        }
    }
}

/// Counters for tests and benchmarks.
#[derive(Clone, Copy, Debug, Default)]
pub struct Stats {
    /// GL draws recorded.
    pub gl_draws: u64,
    /// Vulkan draws issued (after batching).
    pub vk_draws: u64,
    /// Pipelines created.
    pub pipelines: u64,
    /// Vertex shader modules created (one per distinct vertex key).
    pub vertex_shaders: u64,
    /// Fragment shader modules created (one per distinct fragment key).
    pub fragment_shaders: u64,
    /// Renderings begun.
    pub renderings: u64,
    /// Submissions.
    pub submits: u64,
    /// glCopyTexImage2D calls replaced by rendering straight into the texture.
    pub elided_copies: u64,
    /// glClears recorded as vkCmdClearAttachments inside a rendering (the others are the
    /// load operations of the rendering they begin).
    pub attachment_clears: u64,
    /// Nanoseconds spent in GLSL→SPIR-V (shaderc) on the drawing thread.
    pub shaderc_ns: u64,
    /// Nanoseconds spent in vkCreateShaderModule on the drawing thread.
    pub module_ns: u64,
    /// Nanoseconds spent in vkCreateGraphicsPipelines on the drawing thread.
    pub pipeline_ns: u64,
    /// Draw states drawn with the general (uber) variant while their own pipeline compiled.
    pub uber_binds: u64,
    /// Specialised pipelines compiled on the worker thread and swapped in.
    pub async_pipelines: u64,
    /// Vertex bytes copied into the per-frame vertex ring (immediate mode, arrays, and
    /// display-list draws the compiled path does not cover).
    pub frame_vertex_bytes: u64,
    /// Vertex bytes of display-list geometry uploaded into its own buffers (once per
    /// geometry, `Cmd::DrawList`).
    pub list_vertex_bytes: u64,
    /// Display-list draws drawn from resident geometry.
    pub list_draws: u64,
}

/// Pipelines by key, hashed with aHash (fixed keys): looked up once per draw state.
pub(crate) type PipelineMap = HashMap<PipelineKey, Pipeline, std::hash::BuildHasherDefault<ahash::AHasher>>;

/// The Vulkan backend of a GL context.
pub struct Renderer {
    pub(crate) compiler: ShaderCompiler,
    /// Shader modules per stage half of the key: a change one stage does not see reuses
    /// the other stage's module.
    pub(crate) vs_modules: HashMap<VertexKey, Arc<ShaderModule>>,
    /// Fragment shader modules.
    pub(crate) fs_modules: HashMap<FragmentKey, Arc<ShaderModule>>,
    pub(crate) pipelines: PipelineMap,
    /// General-variant modules per structure half (`ffvk_shadergen::uber_structure`).
    pub(crate) uber_vs_modules: HashMap<VertexKey, Arc<ShaderModule>>,
    /// General-variant fragment modules.
    pub(crate) uber_fs_modules: HashMap<FragmentKey, Arc<ShaderModule>>,
    /// General-variant pipelines, keyed by the structure in place of the program key.
    pub(crate) uber_pipelines: PipelineMap,
    pub(crate) uber_mode: UberMode,
    /// The compile thread (started on the first job).
    pub(crate) worker: Option<worker::Worker>,
    /// Specialised stage keys sent to the worker and not back yet (counted once).
    pub(crate) pending_vs: HashSet<VertexKey>,
    /// Fragment keys in flight.
    pub(crate) pending_fs: HashSet<FragmentKey>,
    /// Specialised pipelines the worker failed to build: compiled on first use (and their
    /// error reported there).
    pub(crate) uber_failed: HashSet<PipelineKey>,
    pub(crate) samplers: HashMap<SamplerDesc, Sampler>,
    pub(crate) textures: textures::TextureTable,
    pub(crate) rings: Vec<stream::SlotRings>,
    /// Resident display-list geometry (`listgeom.rs`).
    pub(crate) list_buffers: listgeom::ListBuffers,
    pub(crate) readback: Option<ffvk_vk::Buffer>,
    /// Depth for layered cube captures (six layers, sized to the last captured face).
    pub(crate) layered_depth: Option<ffvk_vk::Image>,
    /// Size of the depth image copy elision renders with.
    pub(crate) elide_depth: Option<(u32, u32)>,
    /// A 2D image in a 3D texture's format that converting copies into a slice go through
    /// (`transfer.rs`, `copy_tex`), kept for the next such copy.
    pub(crate) slice_scratch: Option<ffvk_vk::Image>,
    /// A LINEAR depth texture was sampled NEAREST (reported once).
    pub(crate) warned_depth_linear: bool,
    /// The device renders into 16-bit chains (`textures::wide_attachable`, asked once).
    wide_attachable: bool,
    pub(crate) target: Target,
    /// Other drawables' framebuffers, and the read drawable (`drawables.rs`).
    pub(crate) drawables: drawables::Drawables,
    /// The default framebuffer's accumulation buffer (created at its first use).
    pub(crate) accum: accum::AccumBuffer,
    /// Occlusion-query slots of the GL queries.
    pub(crate) queries: queries::Queries,
    pub(crate) stats: Stats,
    /// Scratch for segment recording (kept: no allocation per segment).
    pub(crate) scratch_bound: Vec<exec::Bound>,
    /// Scratch barrier list.
    pub(crate) scratch_barriers: Vec<ffvk_vk::vk::ImageMemoryBarrier2<'static>>,
    /// Where rendering currently goes (GL's framebuffer binding).
    pub(crate) current: ffvk_gl::cmd::RenderTarget,
    // Declared before `layout` and `device`: dropped first, after waiting for the GPU.
    pub(crate) frames: Frames,
    /// The on-disk SPIR-V and pipeline cache (`disk_cache`; None when turned off).
    pub(crate) disk_cache: Option<disk_cache::DiskCache>,
    /// The VkPipelineCache every pipeline is created with, saved to `disk_cache` on drop.
    pub(crate) pipeline_cache: Option<ffvk_vk::PipelineCache>,
    /// Bytes of saved cache data the driver kept when the cache was opened.
    pub(crate) pipeline_cache_loaded: u64,
    pub(crate) layout: Arc<PipelineLayout>,
    pub(crate) device: Arc<Device>,
}

/// What a renderer's default framebuffer is ([`Renderer::with_framebuffer`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Framebuffer {
    /// A window's on the host present: B8G8R8A8 where the device has it
    /// ([`Renderer::new_for_window`]).
    pub window: bool,
    /// Whether it has a stencil buffer (GL_STENCIL_BITS 8); without one its depth image is
    /// stencil-less ([`Target::with_formats`]).
    pub stencil: bool,
}

impl Default for Framebuffer {
    /// Offscreen, with stencil.
    fn default() -> Self {
        Self { window: false, stencil: true }
    }
}

/// The colour format of a window's framebuffer on the host present: B8G8R8A8 where the
/// device renders, blends, samples and copies it, else [`target::COLOR_FORMAT`].
fn window_color_format(device: &Device) -> ffvk_vk::vk::Format {
    use ffvk_vk::vk::FormatFeatureFlags as F;
    let need = F::COLOR_ATTACHMENT
        | F::COLOR_ATTACHMENT_BLEND
        | F::SAMPLED_IMAGE
        | F::TRANSFER_SRC
        | F::TRANSFER_DST
        | F::BLIT_SRC;
    if device.format_supports(target::WINDOW_FORMAT, need) {
        target::WINDOW_FORMAT
    } else {
        target::COLOR_FORMAT
    }
}

/// Frames in flight.
pub const FRAMES_IN_FLIGHT: usize = 2;

impl Renderer {
    /// A renderer drawing into an offscreen framebuffer of `width`×`height`.
    pub fn new(device: &Arc<Device>, width: u32, height: u32) -> Result<Self, RenderError> {
        Self::with_framebuffer(device, width, height, Framebuffer::default())
    }

    /// A renderer whose default framebuffer is as `fb` describes (a window's on the host
    /// present, with or without stencil: what the program's GLX/EGL config asked for).
    pub fn with_framebuffer(
        device: &Arc<Device>,
        width: u32,
        height: u32,
        fb: Framebuffer,
    ) -> Result<Self, RenderError> {
        let format = if fb.window { window_color_format(device) } else { target::COLOR_FORMAT };
        Self::with_formats(device, width, height, format, fb.stencil)
    }

    /// A renderer whose default framebuffer is a window's on the host present
    /// ([`FrameCopies`]): B8G8R8A8 where the device renders, blends, samples and copies that
    /// format (the X server's BGRX words: frames reach the window by row copies), else as
    /// [`Renderer::new`]. GL sees the same pixels either way (`target.rs`).
    pub fn new_for_window(device: &Arc<Device>, width: u32, height: u32) -> Result<Self, RenderError> {
        Self::with_framebuffer(device, width, height, Framebuffer { window: true, stencil: true })
    }

    fn with_formats(
        device: &Arc<Device>,
        width: u32,
        height: u32,
        color_format: ffvk_vk::vk::Format,
        stencil: bool,
    ) -> Result<Self, RenderError> {
        let frames = Frames::new(device, FRAMES_IN_FLIGHT)?;
        // Binding 0: the vertex stage's uniforms; 1..=8: the units' textures; 9..=16: polycube
        // indexes of those units; 17: the fragment stage's uniforms.
        let samplers = 2 * ffvk_shadergen::MAX_UNITS as u32;
        const _: () = assert!(ffvk_shadergen::FRAGMENT_UNIFORM_BINDING == 1 + 2 * ffvk_shadergen::MAX_UNITS as u32);
        let layout = Arc::new(PipelineLayout::with_fragment_block(device, samplers)?);
        let target = Target::with_formats(device, width, height, color_format, stencil)?;
        let mut rings = Vec::new();
        for _ in 0..FRAMES_IN_FLIGHT {
            rings.push(stream::SlotRings::new(device)?);
        }
        let mut disk_cache = disk_cache::DiskCache::open(device);
        let (pipeline_cache, pipeline_cache_loaded) = match disk_cache.as_mut() {
            Some(disk) => open_pipeline_cache(device, disk),
            None => (None, 0),
        };
        Ok(Self {
            compiler: ShaderCompiler::new()?,
            vs_modules: HashMap::new(),
            fs_modules: HashMap::new(),
            pipelines: PipelineMap::default(),
            uber_vs_modules: HashMap::new(),
            uber_fs_modules: HashMap::new(),
            uber_pipelines: PipelineMap::default(),
            uber_mode: UberMode::from_env(),
            worker: None,
            pending_vs: HashSet::new(),
            pending_fs: HashSet::new(),
            uber_failed: HashSet::new(),
            samplers: HashMap::new(),
            textures: textures::TextureTable::default(),
            rings,
            list_buffers: listgeom::ListBuffers::default(),
            readback: None,
            layered_depth: None,
            elide_depth: None,
            slice_scratch: None,
            warned_depth_linear: false,
            wide_attachable: textures::wide_attachable(device),
            target,
            drawables: drawables::Drawables::default(),
            accum: accum::AccumBuffer::default(),
            queries: queries::Queries::default(),
            stats: Stats::default(),
            scratch_bound: Vec::new(),
            scratch_barriers: Vec::new(),
            current: ffvk_gl::cmd::RenderTarget::Default,
            frames,
            disk_cache,
            pipeline_cache,
            pipeline_cache_loaded,
            layout,
            device: device.clone(),
        })
    }

    /// The device.
    pub fn device(&self) -> &Arc<Device> {
        &self.device
    }

    /// Counters.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Display-list geometries with a resident buffer now (freed at the recording after
    /// their list is deleted).
    pub fn resident_list_geometries(&self) -> usize {
        self.list_buffers.len()
    }

    /// How draws without a pipeline are drawn (initially from `FFVK_UBER`).
    pub fn uber_mode(&self) -> UberMode {
        self.uber_mode
    }

    /// Sets how draws without a pipeline are drawn from now on.
    pub fn set_uber_mode(&mut self, mode: UberMode) {
        self.uber_mode = mode;
    }

    /// Waits until every pipeline queued on the worker thread is built and swapped in
    /// (tests and benchmarks; drawing never waits).
    pub fn wait_for_pipelines(&mut self) {
        while self.worker.as_ref().is_some_and(|w| !w.pending.is_empty()) {
            if !self.take_finished() {
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
        }
    }

    /// Use of the on-disk cache so far (all zero when it is turned off: `FFVK_CACHE=0`).
    pub fn disk_cache_stats(&self) -> DiskCacheStats {
        self.disk_cache.as_ref().map(|c| c.stats).unwrap_or_default()
    }

    /// The directory of this device's on-disk cache entries (None when turned off).
    pub fn disk_cache_dir(&self) -> Option<&std::path::Path> {
        self.disk_cache.as_ref().map(|c| c.dir())
    }

    /// Bytes of the saved pipeline cache (the on-disk cache's `pipelines.bin`) that the driver kept
    /// when this renderer opened it: the cache's size right after creation beyond an empty
    /// cache's. 0 without a cache, without a saved file, or when the driver rejected it.
    pub fn pipeline_cache_loaded_bytes(&self) -> u64 {
        self.pipeline_cache_loaded
    }

    /// Number of live texture images.
    pub fn live_textures(&self) -> usize {
        self.textures.len()
    }

    /// The framebuffer (for presentation and copies by the windowing layer).
    pub fn target_mut(&mut self) -> &mut Target {
        &mut self.target
    }

    /// The frame ring (for swapchain submission by the windowing layer).
    pub fn frames_mut(&mut self) -> &mut Frames {
        &mut self.frames
    }
}

impl Backend for Renderer {
    fn depth32(&self) -> bool {
        self.depth32_format().is_some()
    }

    fn depth32_stencil(&self) -> bool {
        self.depth32_stencil_format().is_some()
    }

    fn wide_color_attachments(&self) -> bool {
        self.wide_attachable
    }

    fn execute(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        self.record(list)?;
        self.frames.submit(Default::default()).map_err(RenderError::from)?;
        self.stats.submits += 1;
        Ok(())
    }

    fn read_rgba8(&mut self, list: &mut CommandList, rect: [i32; 4]) -> Result<Vec<u8>, BackendError> {
        self.record(list)?;
        Ok(self.read_back(rect)?)
    }

    fn read_texture(
        &mut self,
        list: &mut CommandList,
        id: u64,
        level: u32,
        layer: u32,
        size: (u32, u32),
    ) -> Result<Option<Vec<u8>>, BackendError> {
        self.record(list)?;
        Ok(self.read_texture_back(id, level, layer, size)?)
    }

    fn read_texture_stencil(
        &mut self,
        list: &mut CommandList,
        id: u64,
        level: u32,
        layer: u32,
        size: (u32, u32),
    ) -> Result<Option<Vec<u8>>, BackendError> {
        self.record(list)?;
        Ok(self.read_texture_stencil_back(id, level, layer, size)?)
    }

    fn read_depth_stencil(
        &mut self,
        list: &mut CommandList,
        rect: [i32; 4],
        aspect: ffvk_gl::DepthStencilAspect,
    ) -> Result<Vec<u32>, BackendError> {
        self.record(list)?;
        Ok(self.read_depth_stencil_back(rect, aspect)?)
    }

    fn finish(&mut self, list: &mut CommandList) -> Result<(), BackendError> {
        self.record(list)?;
        if self.frames.is_recording() {
            self.stats.submits += 1;
        }
        self.frames.finish().map_err(RenderError::from)?;
        Ok(())
    }

    fn framebuffer_size(&self) -> (u32, u32) {
        (self.target.width(), self.target.height())
    }

    fn read_framebuffer_size(&self) -> (u32, u32) {
        self.read_size()
    }

    fn default_stencil_bits(&self) -> u32 {
        if self.target.has_stencil() {
            ffvk_gl::stencil::STENCIL_BITS
        } else {
            0
        }
    }

    fn query_result(&mut self, list: &mut CommandList, id: u32, wait: bool) -> Result<Option<u64>, BackendError> {
        self.record(list)?;
        // The slots' commands must be submitted before their results can become available.
        if self.frames.is_recording() {
            self.frames.submit(Default::default()).map_err(RenderError::from)?;
            self.stats.submits += 1;
        }
        if wait {
            self.frames.finish().map_err(RenderError::from)?;
        }
        Ok(self.query_sum(id, wait)?)
    }
}

impl Drop for Renderer {
    fn drop(&mut self) {
        // Wait for the GPU before any cached object is destroyed. After a device loss (real,
        // or simulated, where the queue still runs) the frame ring cannot wait: wait on the
        // device instead, which returns at once when it really is lost.
        if self.frames.finish().is_err() {
            let _ = self.device.wait_idle();
        }
        // Join the compile thread; what it finished is kept (its SPIR-V saved) and destroyed
        // with the rest.
        if let Some(mut w) = self.worker.take() {
            for d in w.finish() {
                self.integrate(d);
            }
        }
        if let (Some(cache), Some(disk)) = (&self.pipeline_cache, self.disk_cache.as_mut()) {
            match cache.data() {
                Ok(bytes) => disk.save_pipeline_data(&bytes),
                Err(e) => log::warn!("ffvk: cannot read the pipeline cache: {e}"),
            }
        }
    }
}

/// Creates the VkPipelineCache from the disk cache's saved data, with the number of saved
/// bytes the driver kept (see [`Renderer::pipeline_cache_loaded_bytes`]).
fn open_pipeline_cache(
    device: &Arc<Device>,
    disk: &mut disk_cache::DiskCache,
) -> (Option<ffvk_vk::PipelineCache>, u64) {
    let initial = disk.pipeline_data();
    match ffvk_vk::PipelineCache::new(device, &initial) {
        Ok(c) => {
            // The driver silently ignores data it does not accept: compare with an empty cache.
            let size = |c: &ffvk_vk::PipelineCache| c.data().map_or(0, |d| d.len() as u64);
            let loaded = if initial.is_empty() {
                0
            } else {
                let empty = ffvk_vk::PipelineCache::new(device, &[]).map_or(0, |e| size(&e));
                size(&c).saturating_sub(empty)
            };
            (Some(c), loaded)
        }
        Err(e) => {
            log::warn!("ffvk: pipeline cache disabled: {e}");
            (None, 0)
        }
    }
}
