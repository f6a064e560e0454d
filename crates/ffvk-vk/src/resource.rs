//! Buffers and images, each owning its memory, with per-subresource layout tracking.
//!
//! Layout strategy: every (mip level, array layer) of an image remembers the [`Usage`] it
//! was last put in. A transition to a new usage emits a barrier only when the layout
//! changes or one side writes (write-after-write and read-after-write hazards); read after
//! read in the same layout needs none. Stages and access masks come from one table,
//! [`Usage::sync`], so barriers are derived, never guessed at the call site.

use std::sync::Arc;

use ash::vk;
use gpu_allocator::vulkan::Allocation;
use gpu_allocator::MemoryLocation;

use crate::device::Device;
use crate::error::{check, VkError, VkResult};
use crate::host::HostMemory;

/// How a subresource is used next (or was used last).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Usage {
    /// Contents undefined (fresh or discarded).
    Undefined,
    /// Source of a copy or blit.
    TransferSrc,
    /// Destination of a copy, blit or clear.
    TransferDst,
    /// Sampled in a vertex or fragment shader.
    Sampled,
    /// Colour attachment of a rendering.
    ColorAttachment,
    /// Depth attachment of a rendering.
    DepthAttachment,
    /// Handed to the presentation engine.
    Present,
}

impl Usage {
    /// (layout, stages, accesses) of this usage: the one table barriers are derived from.
    pub fn sync(self) -> (vk::ImageLayout, vk::PipelineStageFlags2, vk::AccessFlags2) {
        use vk::{AccessFlags2 as A, ImageLayout as L, PipelineStageFlags2 as S};
        match self {
            Usage::Undefined => (L::UNDEFINED, S::NONE, A::NONE),
            Usage::TransferSrc => (L::TRANSFER_SRC_OPTIMAL, S::ALL_TRANSFER, A::TRANSFER_READ),
            Usage::TransferDst => (L::TRANSFER_DST_OPTIMAL, S::ALL_TRANSFER, A::TRANSFER_WRITE),
            Usage::Sampled => {
                (L::SHADER_READ_ONLY_OPTIMAL, S::VERTEX_SHADER | S::FRAGMENT_SHADER, A::SHADER_SAMPLED_READ)
            }
            Usage::ColorAttachment => (
                L::COLOR_ATTACHMENT_OPTIMAL,
                S::COLOR_ATTACHMENT_OUTPUT,
                A::COLOR_ATTACHMENT_READ | A::COLOR_ATTACHMENT_WRITE,
            ),
            Usage::DepthAttachment => (
                L::DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
                S::EARLY_FRAGMENT_TESTS | S::LATE_FRAGMENT_TESTS,
                A::DEPTH_STENCIL_ATTACHMENT_READ | A::DEPTH_STENCIL_ATTACHMENT_WRITE,
            ),
            Usage::Present => (L::PRESENT_SRC_KHR, S::NONE, A::NONE),
        }
    }

    fn writes(self) -> bool {
        matches!(self, Usage::TransferDst | Usage::ColorAttachment | Usage::DepthAttachment)
    }
}

/// A buffer with its memory. Host-visible buffers stay mapped.
pub struct Buffer {
    raw: vk::Buffer,
    allocation: Option<Allocation>,
    /// Memory imported from the host ([`Buffer::import_host`]), freed before the host
    /// memory it holds is released.
    imported: Option<(vk::DeviceMemory, Arc<dyn HostMemory>)>,
    size: u64,
    device: Arc<Device>,
}

impl Buffer {
    /// Creates a buffer; `host` = host-visible and mapped (upload/readback/streaming).
    pub fn new(device: &Arc<Device>, name: &str, size: u64, usage: vk::BufferUsageFlags, host: bool) -> VkResult<Self> {
        if size == 0 {
            return Err(VkError::Invalid(format!("zero-sized buffer {name}")));
        }
        let info = vk::BufferCreateInfo::default().size(size).usage(usage).sharing_mode(vk::SharingMode::EXCLUSIVE);
        let d = device.raw();
        // SAFETY: valid device and create info.
        let raw = unsafe { d.create_buffer(&info, None) }.map_err(check("vkCreateBuffer"))?;
        // SAFETY: raw is a live buffer of this device.
        let req = unsafe { d.get_buffer_memory_requirements(raw) };
        let location = if host { MemoryLocation::CpuToGpu } else { MemoryLocation::GpuOnly };
        let allocation = match device.allocate(name, req, location, true) {
            Ok(a) => a,
            Err(e) => {
                // SAFETY: unbound, unused buffer.
                unsafe { d.destroy_buffer(raw, None) };
                return Err(e);
            }
        };
        // SAFETY: memory from the allocator satisfies `req`; offset is its sub-allocation.
        if let Err(r) = unsafe { d.bind_buffer_memory(raw, allocation.memory(), allocation.offset()) } {
            device.free(allocation);
            // SAFETY: unused buffer.
            unsafe { d.destroy_buffer(raw, None) };
            return Err(check("vkBindBufferMemory")(r));
        }
        Ok(Self { raw, allocation: Some(allocation), imported: None, size, device: device.clone() })
    }

    /// A buffer of `size` bytes bound to `memory` (imported host memory; the device must
    /// have VK_EXT_external_memory_host, [`crate::Caps::host_import_align`]). The buffer
    /// keeps `memory` alive until its device memory is freed.
    pub fn import_host(
        device: &Arc<Device>,
        name: &str,
        memory: Arc<dyn HostMemory>,
        size: u64,
        usage: vk::BufferUsageFlags,
    ) -> VkResult<Self> {
        let (Some(ext), Some(align)) = (device.external_memory_host(), device.caps().host_import_align) else {
            return Err(VkError::MissingFeature("VK_EXT_external_memory_host"));
        };
        let (ptr, len) = (memory.ptr(), memory.len() as u64);
        if size == 0 || size > len || !len.is_multiple_of(align) || !(ptr as u64).is_multiple_of(align) {
            return Err(VkError::Invalid(format!(
                "{name}: host memory of {len} bytes at {ptr:p} cannot back {size} bytes (alignment {align})"
            )));
        }
        let handle = vk::ExternalMemoryHandleTypeFlags::HOST_ALLOCATION_EXT;
        let mut external = vk::ExternalMemoryBufferCreateInfo::default().handle_types(handle);
        let info = vk::BufferCreateInfo::default()
            .size(size)
            .usage(usage)
            .sharing_mode(vk::SharingMode::EXCLUSIVE)
            .push_next(&mut external);
        let d = device.raw();
        // SAFETY: valid device and create info (the chain borrows a local).
        let raw = unsafe { d.create_buffer(&info, None) }.map_err(check("vkCreateBuffer"))?;
        // SAFETY: raw is a live buffer of this device.
        let req = unsafe { d.get_buffer_memory_requirements(raw) };
        let mut host = vk::MemoryHostPointerPropertiesEXT::default();
        // SAFETY: the extension is enabled; `ptr` is valid host memory (HostMemory's contract).
        let r = unsafe {
            (ext.fp().get_memory_host_pointer_properties_ext)(d.handle(), handle, ptr.cast_const().cast(), &mut host)
        };
        let types = host.memory_type_bits & req.memory_type_bits;
        if r != vk::Result::SUCCESS || types == 0 || req.size > len {
            // SAFETY: unbound, unused buffer.
            unsafe { d.destroy_buffer(raw, None) };
            return Err(VkError::Invalid(format!("{name}: the device cannot import this host memory ({r:?})")));
        }
        let mut import = vk::ImportMemoryHostPointerInfoEXT::default().handle_type(handle).host_pointer(ptr.cast());
        let alloc = vk::MemoryAllocateInfo::default()
            .allocation_size(len)
            .memory_type_index(types.trailing_zeros())
            .push_next(&mut import);
        // SAFETY: the pointer is aligned, its size a multiple of the alignment, and the
        // memory outlives the allocation (`memory` is held until after vkFreeMemory).
        let mem = match unsafe { d.allocate_memory(&alloc, None) } {
            Ok(m) => m,
            Err(r) => {
                // SAFETY: unbound, unused buffer.
                unsafe { d.destroy_buffer(raw, None) };
                return Err(check("vkAllocateMemory (host pointer)")(r));
            }
        };
        // SAFETY: memory of an allowed type, large enough for `req`, offset 0.
        if let Err(r) = unsafe { d.bind_buffer_memory(raw, mem, 0) } {
            // SAFETY: unused buffer and memory.
            unsafe {
                d.destroy_buffer(raw, None);
                d.free_memory(mem, None);
            }
            return Err(check("vkBindBufferMemory")(r));
        }
        Ok(Self { raw, allocation: None, imported: Some((mem, memory)), size, device: device.clone() })
    }

    /// The host memory the buffer is bound to (None: memory of ffvk's allocator).
    pub fn host_memory(&self) -> Option<&Arc<dyn HostMemory>> {
        self.imported.as_ref().map(|(_, m)| m)
    }

    /// Size in bytes.
    pub fn size(&self) -> u64 {
        self.size
    }

    /// The mapped bytes of a host-visible buffer.
    pub fn mapped(&mut self) -> Option<&mut [u8]> {
        self.allocation.as_mut().and_then(|a| a.mapped_slice_mut())
    }

    /// Read-only view of a host-visible buffer (imported host memory included).
    pub fn mapped_ref(&self) -> Option<&[u8]> {
        if let Some((_, m)) = &self.imported {
            // SAFETY: HostMemory's contract: `len()` ≥ `size` readable bytes for as long as
            // `m` (held by self) lives.
            return Some(unsafe { std::slice::from_raw_parts(m.ptr(), self.size as usize) });
        }
        self.allocation.as_ref().and_then(|a| a.mapped_slice())
    }

    pub(crate) fn raw(&self) -> vk::Buffer {
        self.raw
    }
}

impl Drop for Buffer {
    fn drop(&mut self) {
        // SAFETY: owners retire buffers through the frame ring, so no pending work uses it.
        unsafe { self.device.raw().destroy_buffer(self.raw, None) };
        if let Some(a) = self.allocation.take() {
            self.device.free(a);
        }
        if let Some((mem, host)) = self.imported.take() {
            // SAFETY: the buffer bound to it is gone and no pending work uses it; the host
            // memory is released only after (`host` dropped last).
            unsafe { self.device.raw().free_memory(mem, None) };
            drop(host);
        }
    }
}

/// What an image is created as.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageDesc {
    /// Format.
    pub format: vk::Format,
    /// Width of level 0.
    pub width: u32,
    /// Height of level 0.
    pub height: u32,
    /// Mip levels.
    pub levels: u32,
    /// Array layers (6 for a cube).
    pub layers: u32,
    /// Cube compatible.
    pub cube: bool,
    /// Usage flags.
    pub usage: vk::ImageUsageFlags,
}

/// A 2D (array / cube) image with its memory, views and tracked layouts.
pub struct Image {
    raw: vk::Image,
    allocation: Option<Allocation>,
    desc: ImageDesc,
    aspect: vk::ImageAspectFlags,
    /// Last usage per subresource, index = layer * levels + level.
    state: Vec<Usage>,
    views: Vec<(ViewKey, vk::ImageView)>,
    owned: bool,
    /// Depth of level 0: above 1 only for a 3D image ([`Image::new_3d`]; one layer).
    depth: u32,
    /// Created as VK_IMAGE_TYPE_3D.
    three_d: bool,
    /// The sRGB format views with [`ViewKey::srgb`] use (MUTABLE_FORMAT image).
    srgb_view: Option<vk::Format>,
    device: Arc<Device>,
}

/// Identifies an image view of an [`Image`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ViewKey {
    /// View type.
    pub ty: vk::ImageViewType,
    /// First level.
    pub base_level: u32,
    /// Level count.
    pub levels: u32,
    /// First layer.
    pub base_layer: u32,
    /// Layer count.
    pub layers: u32,
    /// Swizzle (for L/LA/I/A formats).
    pub swizzle: [vk::ComponentSwizzle; 4],
    /// Only the depth aspect of a depth-stencil image (a sampled depth texture); attachment
    /// views take every aspect.
    pub depth_only: bool,
    /// View the texels through the image's sRGB format ([`Image::new_srgb_viewable`]):
    /// sampling decodes them to linear. Ignored for other images. Every other use (copies,
    /// attachments, read-backs) sees the creation format's bytes as they are.
    pub srgb: bool,
}

/// A range of subresources.
#[derive(Clone, Copy, Debug)]
pub struct Range {
    /// First level.
    pub base_level: u32,
    /// Level count.
    pub levels: u32,
    /// First layer.
    pub base_layer: u32,
    /// Layer count.
    pub layers: u32,
}

impl Range {
    /// One level of one layer.
    pub fn one(level: u32, layer: u32) -> Self {
        Self { base_level: level, levels: 1, base_layer: layer, layers: 1 }
    }
}

/// The sRGB form of an 8-bit UNORM colour format.
fn srgb_of(format: vk::Format) -> Option<vk::Format> {
    match format {
        vk::Format::R8G8B8A8_UNORM => Some(vk::Format::R8G8B8A8_SRGB),
        vk::Format::B8G8R8A8_UNORM => Some(vk::Format::B8G8R8A8_SRGB),
        _ => None,
    }
}

fn aspect_of(format: vk::Format) -> vk::ImageAspectFlags {
    match format {
        vk::Format::D16_UNORM | vk::Format::D32_SFLOAT | vk::Format::X8_D24_UNORM_PACK32 => vk::ImageAspectFlags::DEPTH,
        vk::Format::D24_UNORM_S8_UINT | vk::Format::D32_SFLOAT_S8_UINT => {
            vk::ImageAspectFlags::DEPTH | vk::ImageAspectFlags::STENCIL
        }
        _ => vk::ImageAspectFlags::COLOR,
    }
}

impl Image {
    /// Creates an image in device-local memory.
    pub fn new(device: &Arc<Device>, name: &str, desc: ImageDesc) -> VkResult<Self> {
        Self::create(device, name, desc, None, None)
    }

    /// Creates a VK_IMAGE_TYPE_3D image of `depth` slices at level 0 (one layer, not cube;
    /// mip levels halve the depth too). Copies address a slice through their `layer`
    /// argument, which becomes the z offset.
    pub fn new_3d(device: &Arc<Device>, name: &str, desc: ImageDesc, depth: u32) -> VkResult<Self> {
        Self::create(device, name, ImageDesc { layers: 1, cube: false, ..desc }, Some(depth), None)
    }

    /// [`Self::new`] (or [`Self::new_3d`] with `depth`) of a UNORM image that sampled views
    /// may also read as its sRGB form (R8G8B8A8_UNORM / R8G8B8A8_SRGB; VK_IMAGE_CREATE_
    /// MUTABLE_FORMAT): GL 2.1's sRGB textures, whose bytes are copied and rendered as they
    /// are and decoded only when sampled.
    pub fn new_srgb_viewable(device: &Arc<Device>, name: &str, desc: ImageDesc, depth: Option<u32>) -> VkResult<Self> {
        let Some(srgb) = srgb_of(desc.format) else {
            return Err(VkError::Invalid(format!("image {name}: {:?} has no sRGB form", desc.format)));
        };
        let desc = if depth.is_some() { ImageDesc { layers: 1, cube: false, ..desc } } else { desc };
        Self::create(device, name, desc, depth, Some(srgb))
    }

    fn create(
        device: &Arc<Device>,
        name: &str,
        desc: ImageDesc,
        depth: Option<u32>,
        srgb_view: Option<vk::Format>,
    ) -> VkResult<Self> {
        let caps = device.caps();
        let max = if depth.is_some() { caps.max_image_3d } else { caps.max_image_2d };
        let d3 = depth.unwrap_or(1);
        let bad = desc.width == 0 || desc.height == 0 || d3 == 0;
        if bad || desc.width > max || desc.height > max || d3 > max || desc.levels == 0 {
            return Err(VkError::Invalid(format!("image {name} of {}x{}x{d3}", desc.width, desc.height)));
        }
        let mut flags = if desc.cube { vk::ImageCreateFlags::CUBE_COMPATIBLE } else { vk::ImageCreateFlags::empty() };
        if srgb_view.is_some() {
            flags |= vk::ImageCreateFlags::MUTABLE_FORMAT;
        }
        let ty = if depth.is_some() { vk::ImageType::TYPE_3D } else { vk::ImageType::TYPE_2D };
        let info = vk::ImageCreateInfo::default()
            .flags(flags)
            .image_type(ty)
            .format(desc.format)
            .extent(vk::Extent3D { width: desc.width, height: desc.height, depth: d3 })
            .mip_levels(desc.levels)
            .array_layers(desc.layers)
            .samples(vk::SampleCountFlags::TYPE_1)
            .tiling(vk::ImageTiling::OPTIMAL)
            .usage(desc.usage)
            .initial_layout(vk::ImageLayout::UNDEFINED);
        let d = device.raw();
        // SAFETY: valid device and create info.
        let raw = unsafe { d.create_image(&info, None) }.map_err(check("vkCreateImage"))?;
        // SAFETY: live image of this device.
        let req = unsafe { d.get_image_memory_requirements(raw) };
        let allocation = match device.allocate(name, req, MemoryLocation::GpuOnly, false) {
            Ok(a) => a,
            Err(e) => {
                // SAFETY: unbound, unused image.
                unsafe { d.destroy_image(raw, None) };
                return Err(e);
            }
        };
        // SAFETY: memory satisfies `req`.
        if let Err(r) = unsafe { d.bind_image_memory(raw, allocation.memory(), allocation.offset()) } {
            device.free(allocation);
            // SAFETY: unused image.
            unsafe { d.destroy_image(raw, None) };
            return Err(check("vkBindImageMemory")(r));
        }
        Ok(Self {
            raw,
            allocation: Some(allocation),
            desc,
            aspect: aspect_of(desc.format),
            state: vec![Usage::Undefined; (desc.levels * desc.layers) as usize],
            views: Vec::new(),
            owned: true,
            depth: d3,
            three_d: depth.is_some(),
            srgb_view,
            device: device.clone(),
        })
    }

    /// Wraps an image owned elsewhere (a swapchain image); views are still owned here.
    pub(crate) fn wrap(device: &Arc<Device>, raw: vk::Image, desc: ImageDesc) -> Self {
        Self {
            raw,
            allocation: None,
            desc,
            aspect: aspect_of(desc.format),
            state: vec![Usage::Undefined; (desc.levels * desc.layers) as usize],
            views: Vec::new(),
            owned: false,
            depth: 1,
            three_d: false,
            srgb_view: None,
            device: device.clone(),
        }
    }

    /// The creation description.
    pub fn desc(&self) -> &ImageDesc {
        &self.desc
    }

    /// Size of a mip level.
    pub fn level_extent(&self, level: u32) -> (u32, u32) {
        ((self.desc.width >> level).max(1), (self.desc.height >> level).max(1))
    }

    /// Depth of a mip level (1 unless 3D).
    pub fn level_depth(&self, level: u32) -> u32 {
        (self.depth >> level).max(1)
    }

    /// Whether the image is VK_IMAGE_TYPE_3D.
    pub fn is_3d(&self) -> bool {
        self.three_d
    }

    /// The (array layer, z offset) a copy's `layer` argument addresses: a 3D image has one
    /// layer and its slices at z.
    pub(crate) fn place(&self, layer: u32) -> (u32, i32) {
        if self.three_d {
            (0, layer as i32)
        } else {
            (layer, 0)
        }
    }

    /// The whole image as a range.
    pub fn full(&self) -> Range {
        Range { base_level: 0, levels: self.desc.levels, base_layer: 0, layers: self.desc.layers }
    }

    /// Tracked usage of one subresource.
    pub fn usage_of(&self, level: u32, layer: u32) -> Usage {
        self.state[(layer * self.desc.levels + level) as usize]
    }

    /// Forgets the contents of a range (next transition starts from UNDEFINED).
    pub fn discard(&mut self, r: Range) {
        let r = if self.three_d { Range { base_layer: 0, layers: 1, ..r } } else { r };
        for layer in r.base_layer..r.base_layer + r.layers {
            for level in r.base_level..r.base_level + r.levels {
                self.state[(layer * self.desc.levels + level) as usize] = Usage::Undefined;
            }
        }
    }

    /// Appends the barriers that move `r` to `next`, and records the new state.
    pub fn transition(&mut self, r: Range, next: Usage, out: &mut Vec<vk::ImageMemoryBarrier2<'static>>) {
        // A 3D image's slices share one subresource per level: a slice range is its layer 0.
        let r = if self.three_d { Range { base_layer: 0, layers: 1, ..r } } else { r };
        let (new_layout, dst_stage, dst_access) = next.sync();
        for layer in r.base_layer..r.base_layer + r.layers {
            let mut level = r.base_level;
            while level < r.base_level + r.levels {
                let prev = self.usage_of(level, layer);
                // Coalesce a run of levels in the same previous state.
                let mut count = 1;
                while level + count < r.base_level + r.levels && self.usage_of(level + count, layer) == prev {
                    count += 1;
                }
                let needed = prev != next || prev.writes() || next.writes();
                if needed {
                    let (old_layout, src_stage, src_access) = prev.sync();
                    // A write only needs its *write* made available.
                    let src_access = src_access
                        & (vk::AccessFlags2::TRANSFER_WRITE
                            | vk::AccessFlags2::COLOR_ATTACHMENT_WRITE
                            | vk::AccessFlags2::DEPTH_STENCIL_ATTACHMENT_WRITE);
                    out.push(
                        vk::ImageMemoryBarrier2::default()
                            .src_stage_mask(src_stage)
                            .src_access_mask(src_access)
                            .dst_stage_mask(dst_stage)
                            .dst_access_mask(dst_access)
                            .old_layout(old_layout)
                            .new_layout(new_layout)
                            .image(self.raw)
                            .subresource_range(vk::ImageSubresourceRange {
                                aspect_mask: self.aspect,
                                base_mip_level: level,
                                level_count: count,
                                base_array_layer: layer,
                                layer_count: 1,
                            }),
                    );
                }
                for l in level..level + count {
                    self.state[(layer * self.desc.levels + l) as usize] = next;
                }
                level += count;
            }
        }
    }

    /// Gets or creates a view (cached per key, destroyed with the image).
    pub fn view(&mut self, key: ViewKey) -> VkResult<vk::ImageView> {
        if let Some((_, v)) = self.views.iter().find(|(k, _)| *k == key) {
            return Ok(*v);
        }
        let [r, g, b, a] = key.swizzle;
        let info = vk::ImageViewCreateInfo::default()
            .image(self.raw)
            .view_type(key.ty)
            .format(if key.srgb { self.srgb_view.unwrap_or(self.desc.format) } else { self.desc.format })
            .components(vk::ComponentMapping { r, g, b, a })
            .subresource_range(vk::ImageSubresourceRange {
                // A sampled view reads one aspect; attachments take both.
                aspect_mask: if key.depth_only { vk::ImageAspectFlags::DEPTH } else { self.aspect },
                base_mip_level: key.base_level,
                level_count: key.levels,
                base_array_layer: key.base_layer,
                layer_count: key.layers,
            });
        // SAFETY: valid device and image; the range was checked against desc by callers
        // (the validation layer reports any mistake).
        let v = unsafe { self.device.raw().create_image_view(&info, None) }.map_err(check("vkCreateImageView"))?;
        self.views.push((key, v));
        Ok(v)
    }

    /// A plain 2D view of one level and layer (attachments).
    pub fn view_2d(&mut self, level: u32, layer: u32) -> VkResult<vk::ImageView> {
        self.view(ViewKey {
            ty: vk::ImageViewType::TYPE_2D,
            base_level: level,
            levels: 1,
            base_layer: layer,
            layers: 1,
            swizzle: [vk::ComponentSwizzle::IDENTITY; 4],
            depth_only: false,
            srgb: false,
        })
    }

    /// Whether sampled views may read the image as sRGB ([`Self::new_srgb_viewable`]).
    pub fn is_srgb_viewable(&self) -> bool {
        self.srgb_view.is_some()
    }

    pub(crate) fn raw(&self) -> vk::Image {
        self.raw
    }

    pub(crate) fn aspect(&self) -> vk::ImageAspectFlags {
        self.aspect
    }

    /// Whether the image has a depth aspect (a depth or depth-stencil format).
    pub fn has_depth(&self) -> bool {
        self.aspect.contains(vk::ImageAspectFlags::DEPTH)
    }

    /// Whether the image has a stencil aspect (a stencil or depth-stencil format).
    pub fn has_stencil(&self) -> bool {
        self.aspect.contains(vk::ImageAspectFlags::STENCIL)
    }
}

impl Drop for Image {
    fn drop(&mut self) {
        let d = self.device.raw();
        // SAFETY: images are retired through the frame ring, so no pending work uses them.
        unsafe {
            for (_, v) in self.views.drain(..) {
                d.destroy_image_view(v, None);
            }
            if self.owned {
                d.destroy_image(self.raw, None);
            }
        }
        if let Some(a) = self.allocation.take() {
            self.device.free(a);
        }
    }
}
