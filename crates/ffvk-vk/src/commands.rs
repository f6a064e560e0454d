//! Command recording and submission: a ring of frames in flight, each with its own
//! command buffer, fence and graveyard for deferred destruction.
//!
//! An object retired while frame *k* records is dropped when frame *k*'s fence has been
//! waited on — after every command that could reference it has completed.

use std::any::Any;
use std::sync::atomic::Ordering;
use std::sync::Arc;

use ash::vk;

use crate::device::Device;
use crate::error::{check, VkError, VkResult};
use crate::pipeline::{Pipeline, PipelineLayout};
use crate::resource::{Buffer, Image};

struct Slot {
    cmd: vk::CommandBuffer,
    fence: vk::Fence,
    submitted: bool,
    graveyard: Vec<Box<dyn Any>>,
}

/// The frame ring. Owns the command pool, command buffers and fences.
pub struct Frames {
    pool: vk::CommandPool,
    slots: Vec<Slot>,
    current: usize,
    recording: bool,
    device: Arc<Device>,
}

/// Semaphores for a submission that talks to a swapchain.
#[derive(Default, Clone, Copy)]
pub struct SubmitSync {
    /// Waited on at colour-attachment output (the acquire semaphore).
    pub wait: Option<vk::Semaphore>,
    /// Signalled when the work is done (the present semaphore).
    pub signal: Option<vk::Semaphore>,
    /// A timeline semaphore ([`crate::Timeline`]) set to this value when the work is done.
    pub timeline: Option<(vk::Semaphore, u64)>,
}

impl Frames {
    /// Creates `count` frames in flight.
    pub fn new(device: &Arc<Device>, count: usize) -> VkResult<Self> {
        let d = device.raw();
        let info = vk::CommandPoolCreateInfo::default()
            .flags(vk::CommandPoolCreateFlags::RESET_COMMAND_BUFFER)
            .queue_family_index(device.queue_family());
        // SAFETY: valid device.
        let pool = unsafe { d.create_command_pool(&info, None) }.map_err(check("vkCreateCommandPool"))?;
        let mut frames = Self { pool, slots: Vec::new(), current: 0, recording: false, device: device.clone() };
        let alloc = vk::CommandBufferAllocateInfo::default()
            .command_pool(pool)
            .level(vk::CommandBufferLevel::PRIMARY)
            .command_buffer_count(count.max(1) as u32);
        // SAFETY: valid pool.
        let cmds = unsafe { d.allocate_command_buffers(&alloc) }.map_err(check("vkAllocateCommandBuffers"))?;
        for cmd in cmds {
            // SAFETY: valid device.
            let fence =
                unsafe { d.create_fence(&vk::FenceCreateInfo::default(), None) }.map_err(check("vkCreateFence"))?;
            frames.slots.push(Slot { cmd, fence, submitted: false, graveyard: Vec::new() });
        }
        Ok(frames)
    }

    /// The recorder of the current frame, beginning it if needed (waits for the slot's
    /// previous use to complete first).
    pub fn recorder(&mut self) -> VkResult<Recorder> {
        if !self.recording {
            self.wait_slot(self.current)?;
            let slot = &self.slots[self.current];
            let d = self.device.raw();
            let begin = vk::CommandBufferBeginInfo::default().flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT);
            // SAFETY: the slot's previous submission completed (fence waited), so the
            // buffer is not pending.
            unsafe {
                d.reset_command_buffer(slot.cmd, vk::CommandBufferResetFlags::empty())
                    .map_err(check("vkResetCommandBuffer"))?;
                d.begin_command_buffer(slot.cmd, &begin).map_err(check("vkBeginCommandBuffer"))?;
            }
            self.recording = true;
        }
        Ok(Recorder { raw: self.slots[self.current].cmd, device: self.device.clone() })
    }

    /// Index of the slot being (or next to be) recorded; per-frame rings key on it.
    pub fn slot(&self) -> usize {
        self.current
    }

    /// Number of frames in flight.
    pub fn len(&self) -> usize {
        self.slots.len()
    }

    /// Whether there are no slots (never: `new` creates at least one).
    pub fn is_empty(&self) -> bool {
        self.slots.is_empty()
    }

    /// Whether commands are being recorded.
    pub fn is_recording(&self) -> bool {
        self.recording
    }

    /// Ends and submits the current frame; the next `recorder()` uses the next slot.
    pub fn submit(&mut self, sync: SubmitSync) -> VkResult<()> {
        if !self.recording {
            // Still honour the semaphores with an empty submission.
            self.recorder()?;
        }
        let d = self.device.raw();
        let slot = &mut self.slots[self.current];
        self.recording = false;
        // SAFETY: the buffer is in the recording state.
        unsafe { d.end_command_buffer(slot.cmd) }.map_err(check("vkEndCommandBuffer"))?;
        if self.device.faults.device_lost.load(Ordering::SeqCst) {
            return Err(VkError::DeviceLost);
        }
        let cmds = [vk::CommandBufferSubmitInfo::default().command_buffer(slot.cmd)];
        let waits: Vec<_> = sync
            .wait
            .iter()
            .map(|&s| {
                vk::SemaphoreSubmitInfo::default()
                    .semaphore(s)
                    .stage_mask(vk::PipelineStageFlags2::COLOR_ATTACHMENT_OUTPUT)
            })
            .collect();
        let signals: Vec<_> = sync
            .signal
            .iter()
            .map(|&s| (s, 0))
            .chain(sync.timeline)
            .map(|(s, value)| {
                vk::SemaphoreSubmitInfo::default()
                    .semaphore(s)
                    .value(value)
                    .stage_mask(vk::PipelineStageFlags2::ALL_COMMANDS)
            })
            .collect();
        let info = [vk::SubmitInfo2::default()
            .command_buffer_infos(&cmds)
            .wait_semaphore_infos(&waits)
            .signal_semaphore_infos(&signals)];
        // SAFETY: the fence is unsignalled (reset after its last wait); arrays are locals.
        unsafe { d.queue_submit2(self.device.queue(), &info, slot.fence) }.map_err(check("vkQueueSubmit2"))?;
        slot.submitted = true;
        self.current = (self.current + 1) % self.slots.len();
        Ok(())
    }

    /// Submits what is recorded (if anything) and waits for all frames.
    pub fn finish(&mut self) -> VkResult<()> {
        if self.recording {
            self.submit(SubmitSync::default())?;
        }
        for i in 0..self.slots.len() {
            self.wait_slot(i)?;
        }
        Ok(())
    }

    /// Keeps `object` alive until the work recorded so far has completed.
    pub fn retire<T: Any>(&mut self, object: T) {
        // Between frames the current slot is the next one, whose graveyard is cleared when
        // its recording starts (after waiting for its use frames ago, not for the frame just
        // submitted): the object then belongs to the last submitted slot.
        let n = self.slots.len();
        let slot = if self.recording { self.current } else { (self.current + n.max(1) - 1) % n.max(1) };
        // No slots: nothing was ever submitted, so the object may go at once.
        if let Some(s) = self.slots.get_mut(slot) {
            s.graveyard.push(Box::new(object));
        }
    }

    fn wait_slot(&mut self, i: usize) -> VkResult<()> {
        let d = self.device.raw();
        let slot = &mut self.slots[i];
        if slot.submitted {
            if self.device.faults.device_lost.load(Ordering::SeqCst) {
                return Err(VkError::DeviceLost);
            }
            // SAFETY: the fence belongs to this device and was submitted.
            unsafe {
                d.wait_for_fences(&[slot.fence], true, u64::MAX).map_err(check("vkWaitForFences"))?;
                d.reset_fences(&[slot.fence]).map_err(check("vkResetFences"))?;
            }
            slot.submitted = false;
        }
        slot.graveyard.clear();
        Ok(())
    }
}

impl Drop for Frames {
    fn drop(&mut self) {
        if self.recording {
            // Discard unsubmitted work: nothing references it on the device.
            // SAFETY: the buffer is recording; ending it makes it executable but unused.
            let _ = unsafe { self.device.raw().end_command_buffer(self.slots[self.current].cmd) };
        }
        let _ = self.device.wait_idle();
        let d = self.device.raw();
        for slot in self.slots.drain(..) {
            drop(slot.graveyard);
            // SAFETY: device idle: no pending use of fences or buffers.
            unsafe { d.destroy_fence(slot.fence, None) };
        }
        // SAFETY: device idle; destroying the pool frees its command buffers.
        unsafe { d.destroy_command_pool(self.pool, None) };
    }
}

/// Most descriptors one [`Recorder::push_descriptors`] call writes (ffvk's uniform block,
/// eight texture units and their polycube indexes, with room to spare; lavapipe's
/// maxPushDescriptors is 32).
pub const MAX_PUSH_WRITES: usize = 24;

/// A descriptor written with push descriptors.
#[derive(Clone, Copy)]
pub enum DescriptorWrite<'a> {
    /// A uniform-buffer range.
    Uniform {
        /// Binding.
        binding: u32,
        /// Buffer.
        buffer: &'a Buffer,
        /// Offset.
        offset: u64,
        /// Size.
        range: u64,
    },
    /// A combined image sampler (the view must be in SHADER_READ_ONLY_OPTIMAL).
    Texture {
        /// Binding.
        binding: u32,
        /// View.
        view: vk::ImageView,
        /// Sampler.
        sampler: vk::Sampler,
    },
}

/// Load operation of an attachment in [`Recorder::begin_rendering`].
#[derive(Clone, Copy, Debug)]
pub enum Load<T> {
    /// Keep the contents.
    Keep,
    /// Clear to a value.
    Clear(T),
    /// Contents do not matter.
    DontCare,
}

/// A depth value inside [0, 1] (NaN as 0), as Vulkan requires without
/// VK_EXT_depth_range_unrestricted.
fn unit(d: f32) -> f32 {
    if d.is_nan() {
        0.0
    } else {
        d.clamp(0.0, 1.0)
    }
}

/// Records into the current frame's command buffer. All methods are safe: the arguments
/// are Vulkan objects owned by live wrappers, and hazards are the caller's (validated).
pub struct Recorder {
    pub(crate) raw: vk::CommandBuffer,
    pub(crate) device: Arc<Device>,
}

impl Recorder {
    fn d(&self) -> &ash::Device {
        self.device.raw()
    }

    /// Issues image barriers (no-op for an empty list).
    pub fn barriers(&self, images: &[vk::ImageMemoryBarrier2<'static>]) {
        if images.is_empty() {
            return;
        }
        let info = vk::DependencyInfo::default().image_memory_barriers(images);
        // SAFETY: recording command buffer; barriers name live images.
        unsafe { self.d().cmd_pipeline_barrier2(self.raw, &info) };
    }

    /// A global memory barrier.
    pub fn memory_barrier(
        &self,
        src_stage: vk::PipelineStageFlags2,
        src_access: vk::AccessFlags2,
        dst_stage: vk::PipelineStageFlags2,
        dst_access: vk::AccessFlags2,
    ) {
        let mb = [vk::MemoryBarrier2::default()
            .src_stage_mask(src_stage)
            .src_access_mask(src_access)
            .dst_stage_mask(dst_stage)
            .dst_access_mask(dst_access)];
        let info = vk::DependencyInfo::default().memory_barriers(&mb);
        // SAFETY: recording command buffer.
        unsafe { self.d().cmd_pipeline_barrier2(self.raw, &info) };
    }

    /// Begins dynamic rendering into a colour and/or depth view of `layers` layers
    /// (6 for a layered cube capture, else 1).
    pub fn begin_rendering(
        &self,
        color: Option<(vk::ImageView, Load<[f32; 4]>)>,
        depth: Option<(vk::ImageView, Load<f32>)>,
        stencil: Option<(vk::ImageView, Load<u32>)>,
        area: vk::Rect2D,
        layers: u32,
    ) {
        fn ops<T>(l: &Load<T>) -> vk::AttachmentLoadOp {
            match l {
                Load::Keep => vk::AttachmentLoadOp::LOAD,
                Load::Clear(_) => vk::AttachmentLoadOp::CLEAR,
                Load::DontCare => vk::AttachmentLoadOp::DONT_CARE,
            }
        }
        // At most one colour attachment: an Option's slice, not a Vec (no allocation).
        let colors: Option<vk::RenderingAttachmentInfo<'_>> = color
            .iter()
            .map(|(view, load)| {
                let clear = match load {
                    Load::Clear(c) => *c,
                    _ => [0.0; 4],
                };
                vk::RenderingAttachmentInfo::default()
                    .image_view(*view)
                    .image_layout(vk::ImageLayout::COLOR_ATTACHMENT_OPTIMAL)
                    .load_op(ops(load))
                    .store_op(vk::AttachmentStoreOp::STORE)
                    .clear_value(vk::ClearValue { color: vk::ClearColorValue { float32: clear } })
            })
            .next();
        let depth_info = depth.map(|(view, load)| {
            let d = match load {
                Load::Clear(d) => d,
                _ => 1.0,
            };
            vk::RenderingAttachmentInfo::default()
                .image_view(view)
                .image_layout(vk::ImageLayout::DEPTH_STENCIL_ATTACHMENT_OPTIMAL)
                .load_op(ops(&load))
                .store_op(vk::AttachmentStoreOp::STORE)
                .clear_value(vk::ClearValue {
                    depth_stencil: vk::ClearDepthStencilValue { depth: unit(d), stencil: 0 },
                })
        });
        let stencil_info = stencil.map(|(view, load)| {
            let s = match load {
                Load::Clear(s) => s,
                _ => 0,
            };
            vk::RenderingAttachmentInfo::default()
                .image_view(view)
                .image_layout(vk::ImageLayout::DEPTH_STENCIL_ATTACHMENT_OPTIMAL)
                .load_op(ops(&load))
                .store_op(vk::AttachmentStoreOp::STORE)
                .clear_value(vk::ClearValue { depth_stencil: vk::ClearDepthStencilValue { depth: 1.0, stencil: s } })
        });
        let mut info =
            vk::RenderingInfo::default().render_area(area).layer_count(layers).color_attachments(colors.as_slice());
        if let Some(d) = depth_info.as_ref() {
            info = info.depth_attachment(d);
        }
        if let Some(s) = stencil_info.as_ref() {
            info = info.stencil_attachment(s);
        }
        // SAFETY: recording, outside a rendering; views are live and in the stated layouts.
        unsafe { self.d().cmd_begin_rendering(self.raw, &info) };
    }

    /// Sets the stencil compare mask, write mask and reference of the front and back faces
    /// (the pipeline declares them dynamic).
    pub fn set_stencil(&self, [front, back]: [[u32; 3]; 2]) {
        let (f, b) = (vk::StencilFaceFlags::FRONT, vk::StencilFaceFlags::BACK);
        // SAFETY: recording; plain values.
        unsafe {
            let d = self.d();
            d.cmd_set_stencil_compare_mask(self.raw, f, front[0]);
            d.cmd_set_stencil_compare_mask(self.raw, b, back[0]);
            d.cmd_set_stencil_write_mask(self.raw, f, front[1]);
            d.cmd_set_stencil_write_mask(self.raw, b, back[1]);
            d.cmd_set_stencil_reference(self.raw, f, front[2]);
            d.cmd_set_stencil_reference(self.raw, b, back[2]);
        }
    }

    /// Ends dynamic rendering.
    pub fn end_rendering(&self) {
        // SAFETY: inside a rendering begun by begin_rendering.
        unsafe { self.d().cmd_end_rendering(self.raw) };
    }

    /// Sets viewport (GL convention: y is the framebuffer row, no flip) and depth range.
    /// Values are brought inside the device's limits first (GL clamps them too, to its
    /// own limits; this keeps any that slip through valid Vulkan): width and height to
    /// `maxViewportDimensions` (at least 1), the corners to `viewportBoundsRange`, depths
    /// to [0, 1] with NaN as 0.
    pub fn set_viewport(&self, x: f32, y: f32, w: f32, h: f32, min_depth: f32, max_depth: f32) {
        let caps = self.device.caps();
        let [lo, hi] = caps.viewport_bounds;
        let fit = |v: f32, max: u32| if v.is_nan() { 1.0 } else { v.clamp(1.0, max.max(1) as f32) };
        let (width, height) = (fit(w, caps.max_viewport[0]), fit(h, caps.max_viewport[1]));
        let corner = |v: f32, size: f32| if v.is_nan() { 0.0 } else { v.clamp(lo, (hi - size).max(lo)) };
        let (x, y) = (corner(x, width), corner(y, height));
        let vp = [vk::Viewport { x, y, width, height, min_depth: unit(min_depth), max_depth: unit(max_depth) }];
        // SAFETY: recording; viewport is dynamic state of every ffvk pipeline.
        unsafe { self.d().cmd_set_viewport(self.raw, 0, &vp) };
    }

    /// Sets the scissor rectangle.
    pub fn set_scissor(&self, rect: vk::Rect2D) {
        // SAFETY: recording; scissor is dynamic state.
        unsafe { self.d().cmd_set_scissor(self.raw, 0, &[rect]) };
    }

    /// Sets the line width (dynamic state of every pipeline on a `wideLines` device; else a
    /// no-op). The width is brought inside `lineWidthRange` (NaN as 1).
    pub fn set_line_width(&self, width: f32) {
        let caps = self.device.caps();
        if !caps.wide_lines {
            return;
        }
        let [lo, hi] = caps.line_width_range;
        let w = if width.is_nan() { 1.0 } else { width.clamp(lo, hi) };
        // SAFETY: recording; line width is dynamic state of every ffvk pipeline (wideLines).
        unsafe { self.d().cmd_set_line_width(self.raw, w) };
    }

    /// Sets the line stipple factor (clamped to 1..=256) and pattern (dynamic state of every
    /// pipeline on a device with stippled Bresenham lines; else a no-op).
    pub fn set_line_stipple(&self, factor: u32, pattern: u16) {
        let caps = self.device.caps();
        if !caps.stippled_lines && !caps.stippled_smooth_lines {
            return;
        }
        let Some(lr) = self.device.line_rasterization() else { return };
        // SAFETY: recording; the extension is enabled and the state dynamic in every pipeline.
        unsafe { (lr.fp().cmd_set_line_stipple_ext)(self.raw, factor.clamp(1, 256), pattern) };
    }

    /// Sets the cull mode (dynamic state of every ffvk pipeline; core in Vulkan 1.3).
    pub fn set_cull_mode(&self, cull: vk::CullModeFlags) {
        // SAFETY: recording; cull mode is dynamic state of every ffvk pipeline.
        unsafe { self.d().cmd_set_cull_mode(self.raw, cull) };
    }

    /// Sets the front face *in Vulkan framebuffer terms* (dynamic state of every ffvk
    /// pipeline; core in Vulkan 1.3). It also decides `gl_FrontFacing` in fragment shaders.
    pub fn set_front_face(&self, front: vk::FrontFace) {
        // SAFETY: recording; front face is dynamic state of every ffvk pipeline.
        unsafe { self.d().cmd_set_front_face(self.raw, front) };
    }

    /// Binds a graphics pipeline.
    pub fn bind_pipeline(&self, p: &Pipeline) {
        // SAFETY: recording; live pipeline.
        unsafe { self.d().cmd_bind_pipeline(self.raw, vk::PipelineBindPoint::GRAPHICS, p.raw()) };
    }

    /// Pushes descriptors of set 0 (at most [`MAX_PUSH_WRITES`]; extra writes are ignored).
    pub fn push_descriptors(&self, layout: &PipelineLayout, writes: &[DescriptorWrite<'_>]) {
        // Fixed-size arrays: no allocation per draw.
        let mut buffers = [[vk::DescriptorBufferInfo::default()]; MAX_PUSH_WRITES];
        let mut images = [[vk::DescriptorImageInfo::default()]; MAX_PUSH_WRITES];
        let n = writes.len().min(MAX_PUSH_WRITES);
        for (i, w) in writes[..n].iter().enumerate() {
            match w {
                DescriptorWrite::Uniform { buffer, offset, range, .. } => {
                    buffers[i] = [vk::DescriptorBufferInfo { buffer: buffer.raw(), offset: *offset, range: *range }]
                }
                DescriptorWrite::Texture { view, sampler, .. } => {
                    images[i] = [vk::DescriptorImageInfo {
                        sampler: *sampler,
                        image_view: *view,
                        image_layout: vk::ImageLayout::SHADER_READ_ONLY_OPTIMAL,
                    }]
                }
            }
        }
        let mut vk_writes = [vk::WriteDescriptorSet::default(); MAX_PUSH_WRITES];
        for (i, w) in writes[..n].iter().enumerate() {
            vk_writes[i] = match w {
                DescriptorWrite::Uniform { binding, .. } => vk::WriteDescriptorSet::default()
                    .dst_binding(*binding)
                    .descriptor_type(vk::DescriptorType::UNIFORM_BUFFER)
                    .buffer_info(&buffers[i]),
                DescriptorWrite::Texture { binding, .. } => vk::WriteDescriptorSet::default()
                    .dst_binding(*binding)
                    .descriptor_type(vk::DescriptorType::COMBINED_IMAGE_SAMPLER)
                    .image_info(&images[i]),
            };
        }
        // SAFETY: recording; the layout was created with a push-descriptor set 0; infos are locals.
        unsafe {
            self.device.push_descriptor().cmd_push_descriptor_set(
                self.raw,
                vk::PipelineBindPoint::GRAPHICS,
                layout.raw(),
                0,
                &vk_writes[..n],
            )
        };
    }

    /// Binds a vertex buffer at binding 0.
    pub fn bind_vertex_buffer(&self, buffer: &Buffer, offset: u64) {
        // SAFETY: recording; live buffer with VERTEX_BUFFER usage.
        unsafe { self.d().cmd_bind_vertex_buffers(self.raw, 0, &[buffer.raw()], &[offset]) };
    }

    /// Binds 32-bit indices at `offset` of `buffer` for [`Recorder::draw_indexed`].
    pub fn bind_index_buffer_u32(&self, buffer: &Buffer, offset: u64) {
        // SAFETY: recording; live buffer with INDEX_BUFFER usage, offset a multiple of 4.
        unsafe { self.d().cmd_bind_index_buffer(self.raw, buffer.raw(), offset, vk::IndexType::UINT32) };
    }

    /// Indexed draw of `indices` indices from the bound index buffer, starting at `first`.
    pub fn draw_indexed(&self, indices: u32, first: u32, instances: u32) {
        // SAFETY: recording inside a rendering with a bound pipeline, vertex and index buffer.
        unsafe { self.d().cmd_draw_indexed(self.raw, indices, instances, first, 0, 0) };
    }

    /// Non-indexed draw.
    pub fn draw(&self, vertices: u32, first: u32, instances: u32) {
        // SAFETY: recording inside a rendering with a bound pipeline.
        unsafe { self.d().cmd_draw(self.raw, vertices, instances, first, 0) };
    }

    /// Non-indexed draw of instances `first_instance`… (`gl_InstanceIndex` counts from it).
    pub fn draw_instances(&self, vertices: u32, first: u32, first_instance: u32, instances: u32) {
        // SAFETY: recording inside a rendering with a bound pipeline.
        unsafe { self.d().cmd_draw(self.raw, vertices, instances, first, first_instance) };
    }

    /// [`Recorder::draw_indexed`] of instances `first_instance`….
    pub fn draw_indexed_instances(&self, indices: u32, first: u32, first_instance: u32, instances: u32) {
        // SAFETY: recording inside a rendering with a bound pipeline, vertex and index buffer.
        unsafe { self.d().cmd_draw_indexed(self.raw, indices, instances, first, 0, first_instance) };
    }

    /// Clears parts of the current rendering's attachments (all `layers` layers).
    pub fn clear_attachments(
        &self,
        color: Option<[f32; 4]>,
        depth: Option<f32>,
        stencil: Option<u32>,
        rect: vk::Rect2D,
        layers: u32,
    ) {
        let mut atts = Vec::new();
        if let Some(c) = color {
            atts.push(vk::ClearAttachment {
                aspect_mask: vk::ImageAspectFlags::COLOR,
                color_attachment: 0,
                clear_value: vk::ClearValue { color: vk::ClearColorValue { float32: c } },
            });
        }
        if let Some(d) = depth {
            atts.push(vk::ClearAttachment {
                aspect_mask: vk::ImageAspectFlags::DEPTH,
                color_attachment: 0,
                clear_value: vk::ClearValue {
                    depth_stencil: vk::ClearDepthStencilValue { depth: unit(d), stencil: 0 },
                },
            });
        }
        if let Some(s) = stencil {
            atts.push(vk::ClearAttachment {
                aspect_mask: vk::ImageAspectFlags::STENCIL,
                color_attachment: 0,
                clear_value: vk::ClearValue { depth_stencil: vk::ClearDepthStencilValue { depth: 1.0, stencil: s } },
            });
        }
        if atts.is_empty() || rect.extent.width == 0 || rect.extent.height == 0 {
            return;
        }
        let rects = [vk::ClearRect { rect, base_array_layer: 0, layer_count: layers }];
        // SAFETY: recording inside a rendering; rect is inside the render area (caller clips).
        unsafe { self.d().cmd_clear_attachments(self.raw, &atts, &rects) };
    }

    /// Copies a region between images (both already in TransferSrc/TransferDst).
    #[allow(clippy::too_many_arguments)]
    pub fn copy_image(
        &self,
        src: &Image,
        src_level: u32,
        src_layer: u32,
        src_xy: (i32, i32),
        dst: &Image,
        dst_level: u32,
        dst_layer: u32,
        dst_xy: (i32, i32),
        extent: (u32, u32),
    ) {
        let region = vk::ImageCopy {
            src_subresource: layers(src, src_level, src_layer),
            src_offset: vk::Offset3D { x: src_xy.0, y: src_xy.1, z: src.place(src_layer).1 },
            dst_subresource: layers(dst, dst_level, dst_layer),
            dst_offset: vk::Offset3D { x: dst_xy.0, y: dst_xy.1, z: dst.place(dst_layer).1 },
            extent: vk::Extent3D { width: extent.0, height: extent.1, depth: 1 },
        };
        // SAFETY: recording outside rendering; layouts tracked by the caller; region clipped.
        unsafe {
            self.d().cmd_copy_image(
                self.raw,
                src.raw(),
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                dst.raw(),
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &[region],
            )
        };
    }

    /// [`Self::copy_image`] between colour images of different formats: a blit of the same
    /// size (no filtering), converting each texel (TransferSrc / TransferDst, tracked by the
    /// caller; both formats blittable).
    #[allow(clippy::too_many_arguments)]
    pub fn blit_image(
        &self,
        src: &Image,
        src_level: u32,
        src_layer: u32,
        src_xy: (i32, i32),
        dst: &Image,
        dst_level: u32,
        dst_layer: u32,
        dst_xy: (i32, i32),
        extent: (u32, u32),
    ) {
        let corners = |image: &Image, layer: u32, (x, y): (i32, i32)| {
            let z = image.place(layer).1;
            [vk::Offset3D { x, y, z }, vk::Offset3D { x: x + extent.0 as i32, y: y + extent.1 as i32, z: z + 1 }]
        };
        let region = vk::ImageBlit {
            src_subresource: layers(src, src_level, src_layer),
            src_offsets: corners(src, src_layer, src_xy),
            dst_subresource: layers(dst, dst_level, dst_layer),
            dst_offsets: corners(dst, dst_layer, dst_xy),
        };
        // SAFETY: recording outside rendering; layouts tracked by the caller; region clipped
        // by the caller to both images.
        unsafe {
            self.d().cmd_blit_image(
                self.raw,
                src.raw(),
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                dst.raw(),
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &[region],
                vk::Filter::NEAREST,
            )
        };
    }

    /// Blits one level to another (for mip generation): whole extents, linear filter (nearest
    /// for a depth image).
    pub fn blit_level(&self, image: &Image, src_level: u32, dst_level: u32, base_layer: u32, layer_count: u32) {
        let (sw, sh) = image.level_extent(src_level);
        let (dw, dh) = image.level_extent(dst_level);
        // A 3D level is blitted whole (its depth halves too); it has one layer.
        let (sd, dd) = (image.level_depth(src_level) as i32, image.level_depth(dst_level) as i32);
        let (base_layer, layer_count) = if image.is_3d() { (0, 1) } else { (base_layer, layer_count) };
        let sub = |level| vk::ImageSubresourceLayers {
            aspect_mask: image.aspect(),
            mip_level: level,
            base_array_layer: base_layer,
            layer_count,
        };
        let region = vk::ImageBlit {
            src_subresource: sub(src_level),
            src_offsets: [vk::Offset3D::default(), vk::Offset3D { x: sw as i32, y: sh as i32, z: sd }],
            dst_subresource: sub(dst_level),
            dst_offsets: [vk::Offset3D::default(), vk::Offset3D { x: dw as i32, y: dh as i32, z: dd }],
        };
        // SAFETY: recording; the levels are in TransferSrc / TransferDst (tracked by caller).
        unsafe {
            self.d().cmd_blit_image(
                self.raw,
                image.raw(),
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                image.raw(),
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &[region],
                // Vulkan blits depth-stencil images with NEAREST only.
                if image.has_depth() { vk::Filter::NEAREST } else { vk::Filter::LINEAR },
            )
        };
    }

    /// Copies tightly packed texels from a buffer into an image region (TransferDst).
    #[allow(clippy::too_many_arguments)]
    pub fn copy_buffer_to_image(
        &self,
        buffer: &Buffer,
        offset: u64,
        image: &Image,
        level: u32,
        layer: u32,
        xy: (i32, i32),
        extent: (u32, u32),
    ) {
        self.copy_buffer_to_image_aspect(buffer, offset, image, image.aspect(), level, layer, xy, extent)
    }

    /// [`Self::copy_buffer_to_image`] into one aspect (`aspect`) of an image: a depth-stencil
    /// image takes its depth and its stencil texels in separate copies.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_buffer_to_image_aspect(
        &self,
        buffer: &Buffer,
        offset: u64,
        image: &Image,
        aspect: vk::ImageAspectFlags,
        level: u32,
        layer: u32,
        xy: (i32, i32),
        extent: (u32, u32),
    ) {
        let region = vk::BufferImageCopy {
            buffer_offset: offset,
            buffer_row_length: 0,
            buffer_image_height: 0,
            image_subresource: vk::ImageSubresourceLayers { aspect_mask: aspect, ..layers(image, level, layer) },
            image_offset: vk::Offset3D { x: xy.0, y: xy.1, z: image.place(layer).1 },
            image_extent: vk::Extent3D { width: extent.0, height: extent.1, depth: 1 },
        };
        // SAFETY: recording outside rendering; image in TRANSFER_DST (tracked by caller).
        unsafe {
            self.d().cmd_copy_buffer_to_image(
                self.raw,
                buffer.raw(),
                image.raw(),
                vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                &[region],
            )
        };
    }

    /// Copies an image region (TransferSrc) into a buffer, tightly packed, then makes the
    /// transfer write visible to the host.
    #[allow(clippy::too_many_arguments)]
    pub fn copy_image_to_buffer(
        &self,
        image: &Image,
        level: u32,
        layer: u32,
        xy: (i32, i32),
        extent: (u32, u32),
        buffer: &Buffer,
        offset: u64,
    ) {
        self.copy_image_aspect_to_buffer(image, image.aspect(), level, layer, xy, extent, buffer, offset)
    }

    /// [`Self::copy_image_to_buffer`] of one aspect (`aspect`) of an image (a depth-stencil
    /// image's depth or stencil texels).
    #[allow(clippy::too_many_arguments)]
    pub fn copy_image_aspect_to_buffer(
        &self,
        image: &Image,
        aspect: vk::ImageAspectFlags,
        level: u32,
        layer: u32,
        xy: (i32, i32),
        extent: (u32, u32),
        buffer: &Buffer,
        offset: u64,
    ) {
        let region = vk::BufferImageCopy {
            buffer_offset: offset,
            buffer_row_length: 0,
            buffer_image_height: 0,
            image_subresource: vk::ImageSubresourceLayers { aspect_mask: aspect, ..layers(image, level, layer) },
            image_offset: vk::Offset3D { x: xy.0, y: xy.1, z: image.place(layer).1 },
            image_extent: vk::Extent3D { width: extent.0, height: extent.1, depth: 1 },
        };
        self.copy_regions_for_host(image, buffer, &[region]);
    }

    /// Copies `extent` of level 0, layer 0 of `image` (from its origin, in TRANSFER_SRC)
    /// into `buffer` as rows of `row` bytes (a texel's size × width: tightly packed), the
    /// image's last row first: a bottom-up GL
    /// framebuffer lands top row first, as a window system stores it. One region per row;
    /// `regions` is the caller's scratch (no allocation once it has grown). The write is
    /// made visible to the host.
    pub fn copy_image_to_buffer_flipped(
        &self,
        image: &Image,
        extent: (u32, u32),
        row: u64,
        buffer: &Buffer,
        regions: &mut Vec<vk::BufferImageCopy>,
    ) {
        let (w, h) = extent;
        regions.clear();
        regions.extend((0..h).map(|y| vk::BufferImageCopy {
            buffer_offset: (h - 1 - y) as u64 * row,
            buffer_row_length: 0,
            buffer_image_height: 0,
            image_subresource: layers(image, 0, 0),
            image_offset: vk::Offset3D { x: 0, y: y as i32, z: image.place(0).1 },
            image_extent: vk::Extent3D { width: w, height: 1, depth: 1 },
        }));
        if regions.is_empty() {
            return;
        }
        self.copy_regions_for_host(image, buffer, regions);
    }

    /// `regions` of `image` (in TRANSFER_SRC) into `buffer`, the write made visible to the
    /// host: the read-backs' common tail.
    fn copy_regions_for_host(&self, image: &Image, buffer: &Buffer, regions: &[vk::BufferImageCopy]) {
        // SAFETY: recording outside rendering; image in TRANSFER_SRC (tracked by caller);
        // every region lies in the image and in the buffer (the callers' sizes).
        unsafe {
            self.d().cmd_copy_image_to_buffer(
                self.raw,
                image.raw(),
                vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                buffer.raw(),
                regions,
            )
        };
        self.memory_barrier(
            vk::PipelineStageFlags2::ALL_TRANSFER,
            vk::AccessFlags2::TRANSFER_WRITE,
            vk::PipelineStageFlags2::HOST,
            vk::AccessFlags2::HOST_READ,
        );
    }
}

fn layers(image: &Image, level: u32, layer: u32) -> vk::ImageSubresourceLayers {
    vk::ImageSubresourceLayers {
        aspect_mask: image.aspect(),
        mip_level: level,
        base_array_layer: image.place(layer).0,
        layer_count: 1,
    }
}
