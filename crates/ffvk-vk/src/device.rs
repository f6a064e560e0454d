//! Physical-device choice, the logical device, its queue and the memory allocator.
//!
//! lavapipe is chosen by default so results are reproducible everywhere; a real GPU is
//! selected with `FFVK_DEVICE=gpu` (first non-CPU device) or `FFVK_DEVICE=<name substring>`.

use std::ffi::CStr;
use std::mem::ManuallyDrop;
use std::sync::atomic::{AtomicBool, AtomicU32, Ordering};
use std::sync::{Arc, Mutex};

use ash::{ext, khr, vk};
use gpu_allocator::vulkan::{Allocation, AllocationCreateDesc, AllocationScheme, Allocator, AllocatorCreateDesc};
use gpu_allocator::MemoryLocation;

use crate::error::{check, VkError, VkResult};
use crate::instance::Instance;

/// Which physical device to use.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum DeviceChoice {
    /// Mesa's lavapipe (the default; also what `FFVK_DEVICE` unset means).
    #[default]
    Lavapipe,
    /// The first non-CPU device.
    Gpu,
    /// The first device whose name contains this text.
    Named(String),
}

impl DeviceChoice {
    /// Reads `FFVK_DEVICE` (`lavapipe`, `gpu`, or a name substring).
    pub fn from_env() -> Self {
        match std::env::var("FFVK_DEVICE").ok().as_deref() {
            None | Some("") | Some("lavapipe") | Some("cpu") => Self::Lavapipe,
            Some("gpu") => Self::Gpu,
            Some(name) => Self::Named(name.to_string()),
        }
    }
}

/// Optional device capabilities ffvk uses when present.
#[derive(Clone, Copy, Debug, Default)]
pub struct Caps {
    /// VK_EXT_custom_border_color (GL's TEXTURE_BORDER_COLOR).
    pub custom_border_color: bool,
    /// VK_EXT_non_seamless_cube_map (GL 2.1 samples cube maps per face).
    pub non_seamless_cube_map: bool,
    /// VK_EXT_provoking_vertex with last-vertex mode (GL's flat shading).
    pub provoking_vertex_last: bool,
    /// VK_EXT_depth_clip_control (clip z in [-1, 1]).
    pub depth_clip_control: bool,
    /// The logicOp feature (glLogicOp).
    pub logic_op: bool,
    /// The shaderClipDistance feature (user clip planes).
    pub clip_distance: bool,
    /// `maxSamplerLodBias`.
    pub max_sampler_lod_bias: f32,
    /// `minUniformBufferOffsetAlignment`.
    pub ubo_align: u64,
    /// `maxImageDimension2D`.
    pub max_image_2d: u32,
    /// `maxImageDimension3D` (GL_MAX_3D_TEXTURE_SIZE is bounded by it).
    pub max_image_3d: u32,
    /// `maxViewportDimensions`.
    pub max_viewport: [u32; 2],
    /// `viewportBoundsRange`.
    pub viewport_bounds: [f32; 2],
    /// Vulkan 1.2 `shaderOutputLayer`: gl_Layer from the vertex shader (layered cube capture).
    pub shader_output_layer: bool,
    /// Vulkan 1.2 `timelineSemaphore` ([`crate::Timeline`]: a frame's submission signals
    /// what another thread waits for, without a submission of its own).
    pub timeline_semaphore: bool,
    /// VK_EXT_line_rasterization `bresenhamLines`: GL's diamond-exit-like line pixels.
    pub bresenham_lines: bool,
    /// VK_EXT_line_rasterization `stippledBresenhamLines` (GL's line stipple).
    pub stippled_lines: bool,
    /// VK_EXT_line_rasterization `smoothLines` (GL's LINE_SMOOTH).
    pub smooth_lines: bool,
    /// VK_EXT_line_rasterization `stippledSmoothLines`.
    pub stippled_smooth_lines: bool,
    /// `wideLines`: line widths other than 1 (dynamic state of every pipeline when set).
    pub wide_lines: bool,
    /// `largePoints`: point sizes other than 1.
    pub large_points: bool,
    /// `lineWidthRange` ([1, 1] without `wideLines`).
    pub line_width_range: [f32; 2],
    /// `lineWidthGranularity`.
    pub line_width_granularity: f32,
    /// `pointSizeRange` ([1, 1] without `largePoints`).
    pub point_size_range: [f32; 2],
    /// `pointSizeGranularity`.
    pub point_size_granularity: f32,
    /// The device is the CPU (lavapipe): transfers are memcpys on the host, shaders JIT code.
    pub cpu: bool,
    /// `pipelineCacheUUID`: keys on-disk caches to this driver build and device.
    pub pipeline_cache_uuid: [u8; 16],
    /// `driverVersion`, `vendorID`, `deviceID` (also part of on-disk cache keys).
    pub driver_version: [u32; 3],
    /// `occlusionQueryPrecise`: occlusion queries count samples exactly (GL's SAMPLES_PASSED).
    pub precise_occlusion: bool,
    /// VK_EXT_external_memory_host's `minImportedHostPointerAlignment` (None: the extension
    /// is missing): host memory of this alignment and size granule can back a buffer
    /// ([`crate::Buffer::import_host`]), e.g. a MIT-SHM segment the device copies frames into.
    pub host_import_align: Option<u64>,
}

/// Fault injection for reliability tests.
#[derive(Default, Debug)]
pub struct Faults {
    /// The next N allocations fail with out-of-memory.
    pub fail_allocations: AtomicU32,
    /// Every submission reports VK_ERROR_DEVICE_LOST.
    pub device_lost: AtomicBool,
}

/// The logical device: owns the ash device, its queue and the allocator.
pub struct Device {
    raw: ash::Device,
    physical: vk::PhysicalDevice,
    queue: vk::Queue,
    queue_family: u32,
    allocator: ManuallyDrop<Mutex<Allocator>>,
    push_descriptor: khr::push_descriptor::Device,
    line_rasterization: Option<ext::line_rasterization::Device>,
    external_memory_host: Option<ext::external_memory_host::Device>,
    caps: Caps,
    name: String,
    /// Fault injection switches.
    pub faults: Faults,
    // Last, so the instance outlives the device.
    instance: Arc<Instance>,
}

const REQUIRED_EXTS: [&CStr; 1] = [khr::push_descriptor::NAME];

impl Device {
    /// Picks a physical device and creates the logical device.
    pub fn new(instance: Arc<Instance>, choice: &DeviceChoice) -> VkResult<Arc<Self>> {
        Self::new_with_extensions(instance, choice, &[])
    }

    /// Like [`Device::new`], also enabling `extra` device extensions (e.g. VK_KHR_swapchain);
    /// a missing one is an error naming it.
    pub fn new_with_extensions(
        instance: Arc<Instance>,
        choice: &DeviceChoice,
        extra: &[&'static CStr],
    ) -> VkResult<Arc<Self>> {
        let vi = instance.raw();
        // SAFETY: valid instance.
        let physicals = unsafe { vi.enumerate_physical_devices() }.map_err(check("vkEnumeratePhysicalDevices"))?;
        let mut candidates = Vec::new();
        for &pd in &physicals {
            // SAFETY: pd comes from this instance.
            let props = unsafe { vi.get_physical_device_properties(pd) };
            let name = props.device_name_as_c_str().map(|c| c.to_string_lossy().into_owned()).unwrap_or_default();
            let is_cpu = props.device_type == vk::PhysicalDeviceType::CPU;
            let ok = match choice {
                DeviceChoice::Lavapipe => is_cpu && name.contains("llvmpipe"),
                DeviceChoice::Gpu => !is_cpu,
                DeviceChoice::Named(n) => name.contains(n.as_str()),
            };
            if ok && props.api_version >= vk::API_VERSION_1_3 {
                candidates.push((pd, props, name));
            }
        }
        let Some((physical, props, name)) = candidates.into_iter().next() else {
            return Err(VkError::NoDevice(format!("asked for {choice:?}")));
        };

        // SAFETY: valid physical device.
        let ext_props = unsafe { vi.enumerate_device_extension_properties(physical) }
            .map_err(check("vkEnumerateDeviceExtensionProperties"))?;
        let has = |n: &CStr| ext_props.iter().any(|e| e.extension_name_as_c_str().ok() == Some(n));
        for e in REQUIRED_EXTS {
            if !has(e) {
                return Err(VkError::MissingFeature("VK_KHR_push_descriptor"));
            }
        }
        for e in extra {
            if !has(e) {
                return Err(VkError::MissingFeature(e.to_str().unwrap_or("a device extension")));
            }
        }
        let mut exts: Vec<*const std::ffi::c_char> =
            REQUIRED_EXTS.iter().chain(extra.iter()).map(|e| e.as_ptr()).collect();
        let mut caps = Caps {
            max_sampler_lod_bias: props.limits.max_sampler_lod_bias,
            ubo_align: props.limits.min_uniform_buffer_offset_alignment.max(16),
            max_image_2d: props.limits.max_image_dimension2_d,
            max_image_3d: props.limits.max_image_dimension3_d,
            max_viewport: props.limits.max_viewport_dimensions,
            viewport_bounds: props.limits.viewport_bounds_range,
            cpu: props.device_type == vk::PhysicalDeviceType::CPU,
            pipeline_cache_uuid: props.pipeline_cache_uuid,
            driver_version: [props.driver_version, props.vendor_id, props.device_id],
            line_width_range: props.limits.line_width_range,
            line_width_granularity: props.limits.line_width_granularity,
            point_size_range: props.limits.point_size_range,
            point_size_granularity: props.limits.point_size_granularity,
            ..Caps::default()
        };

        // Query optional features.
        let mut border = vk::PhysicalDeviceCustomBorderColorFeaturesEXT::default();
        let mut seamless = vk::PhysicalDeviceNonSeamlessCubeMapFeaturesEXT::default();
        let mut provoking = vk::PhysicalDeviceProvokingVertexFeaturesEXT::default();
        let mut clip = vk::PhysicalDeviceDepthClipControlFeaturesEXT::default();
        let mut lines = vk::PhysicalDeviceLineRasterizationFeaturesEXT::default();
        let mut f13 = vk::PhysicalDeviceVulkan13Features::default();
        let mut f12 = vk::PhysicalDeviceVulkan12Features::default();
        let base_features = {
            let mut f2 = vk::PhysicalDeviceFeatures2::default().push_next(&mut f13).push_next(&mut f12);
            if has(ext::custom_border_color::NAME) {
                f2 = f2.push_next(&mut border);
            }
            if has(ext::non_seamless_cube_map::NAME) {
                f2 = f2.push_next(&mut seamless);
            }
            if has(ext::provoking_vertex::NAME) {
                f2 = f2.push_next(&mut provoking);
            }
            if has(ext::depth_clip_control::NAME) {
                f2 = f2.push_next(&mut clip);
            }
            if has(ext::line_rasterization::NAME) {
                f2 = f2.push_next(&mut lines);
            }
            // SAFETY: valid physical device; the chain borrows locals.
            unsafe { vi.get_physical_device_features2(physical, &mut f2) };
            f2.features
        };
        caps.logic_op = base_features.logic_op != 0;
        caps.clip_distance = base_features.shader_clip_distance != 0;
        caps.precise_occlusion = base_features.occlusion_query_precise != 0;
        if f13.dynamic_rendering == 0 || f13.synchronization2 == 0 {
            return Err(VkError::MissingFeature("dynamicRendering and synchronization2 (Vulkan 1.3)"));
        }
        caps.custom_border_color = border.custom_border_colors != 0 && border.custom_border_color_without_format != 0;
        caps.non_seamless_cube_map = seamless.non_seamless_cube_map != 0;
        caps.provoking_vertex_last = provoking.provoking_vertex_last != 0;
        caps.depth_clip_control = clip.depth_clip_control != 0;
        caps.shader_output_layer = f12.shader_output_layer != 0;
        caps.timeline_semaphore = f12.timeline_semaphore != 0;
        caps.bresenham_lines = lines.bresenham_lines != 0;
        caps.stippled_lines = caps.bresenham_lines && lines.stippled_bresenham_lines != 0;
        caps.smooth_lines = caps.bresenham_lines && lines.smooth_lines != 0;
        caps.stippled_smooth_lines = caps.smooth_lines && lines.stippled_smooth_lines != 0;
        // SAFETY: valid physical device.
        let core = unsafe { vi.get_physical_device_features(physical) };
        caps.wide_lines = core.wide_lines != 0;
        caps.large_points = core.large_points != 0;
        if !caps.wide_lines {
            caps.line_width_range = [1.0, 1.0];
        }
        if !caps.large_points {
            caps.point_size_range = [1.0, 1.0];
        }

        let mut en_border = vk::PhysicalDeviceCustomBorderColorFeaturesEXT::default()
            .custom_border_colors(true)
            .custom_border_color_without_format(true);
        let mut en_seamless = vk::PhysicalDeviceNonSeamlessCubeMapFeaturesEXT::default().non_seamless_cube_map(true);
        let mut en_provoking = vk::PhysicalDeviceProvokingVertexFeaturesEXT::default().provoking_vertex_last(true);
        let mut en_clip = vk::PhysicalDeviceDepthClipControlFeaturesEXT::default().depth_clip_control(true);
        let mut en_lines = vk::PhysicalDeviceLineRasterizationFeaturesEXT::default()
            .bresenham_lines(true)
            .stippled_bresenham_lines(caps.stippled_lines)
            .smooth_lines(caps.smooth_lines)
            .stippled_smooth_lines(caps.stippled_smooth_lines);
        let mut en13 = vk::PhysicalDeviceVulkan13Features::default().dynamic_rendering(true).synchronization2(true);
        let mut en12 = vk::PhysicalDeviceVulkan12Features::default()
            .shader_output_layer(caps.shader_output_layer)
            .timeline_semaphore(caps.timeline_semaphore);
        let base = vk::PhysicalDeviceFeatures::default()
            .fill_mode_non_solid(true)
            .wide_lines(caps.wide_lines)
            .large_points(caps.large_points)
            .logic_op(caps.logic_op)
            .shader_clip_distance(caps.clip_distance)
            .occlusion_query_precise(caps.precise_occlusion);

        // SAFETY: valid physical device.
        let families = unsafe { vi.get_physical_device_queue_family_properties(physical) };
        let queue_family = families
            .iter()
            .position(|f| f.queue_flags.contains(vk::QueueFlags::GRAPHICS))
            .ok_or_else(|| VkError::NoDevice("no graphics queue".into()))? as u32;
        let prio = [1.0f32];
        let qinfo = [vk::DeviceQueueCreateInfo::default().queue_family_index(queue_family).queue_priorities(&prio)];

        let mut info = vk::DeviceCreateInfo::default().queue_create_infos(&qinfo).enabled_features(&base);
        info = info.push_next(&mut en13).push_next(&mut en12);
        if caps.custom_border_color {
            exts.push(ext::custom_border_color::NAME.as_ptr());
            info = info.push_next(&mut en_border);
        }
        if caps.non_seamless_cube_map {
            exts.push(ext::non_seamless_cube_map::NAME.as_ptr());
            info = info.push_next(&mut en_seamless);
        }
        if caps.provoking_vertex_last {
            exts.push(ext::provoking_vertex::NAME.as_ptr());
            info = info.push_next(&mut en_provoking);
        }
        if caps.depth_clip_control {
            exts.push(ext::depth_clip_control::NAME.as_ptr());
            info = info.push_next(&mut en_clip);
        }
        if caps.bresenham_lines {
            exts.push(ext::line_rasterization::NAME.as_ptr());
            info = info.push_next(&mut en_lines);
        }
        if has(ext::external_memory_host::NAME) {
            let mut host = vk::PhysicalDeviceExternalMemoryHostPropertiesEXT::default();
            let mut p2 = vk::PhysicalDeviceProperties2::default().push_next(&mut host);
            // SAFETY: valid physical device; the chain borrows a local.
            unsafe { vi.get_physical_device_properties2(physical, &mut p2) };
            caps.host_import_align = Some(host.min_imported_host_pointer_alignment.max(1));
            exts.push(ext::external_memory_host::NAME.as_ptr());
        }
        info = info.enabled_extension_names(&exts);
        let raw = {
            let _lifecycle = crate::lifecycle::guard();
            // SAFETY: all pointers in `info` borrow locals alive across the call.
            unsafe { vi.create_device(physical, &info, None) }.map_err(check("vkCreateDevice"))?
        };
        // SAFETY: family/index exist (one queue requested).
        let queue = unsafe { raw.get_device_queue(queue_family, 0) };
        let allocator = Allocator::new(&AllocatorCreateDesc {
            instance: vi.clone(),
            device: raw.clone(),
            physical_device: physical,
            debug_settings: Default::default(),
            buffer_device_address: false,
            allocation_sizes: Default::default(),
        });
        let allocator = match allocator {
            Ok(a) => a,
            Err(e) => {
                // SAFETY: nothing was created from the device yet.
                unsafe { raw.destroy_device(None) };
                return Err(VkError::OutOfMemory { what: "allocator".into(), detail: e.to_string() });
            }
        };
        let push_descriptor = khr::push_descriptor::Device::new(vi, &raw);
        let line_rasterization = caps.bresenham_lines.then(|| ext::line_rasterization::Device::new(vi, &raw));
        let external_memory_host =
            caps.host_import_align.is_some().then(|| ext::external_memory_host::Device::new(vi, &raw));
        log::info!("ffvk: using Vulkan device {name}");
        Ok(Arc::new(Self {
            raw,
            physical,
            queue,
            queue_family,
            allocator: ManuallyDrop::new(Mutex::new(allocator)),
            push_descriptor,
            line_rasterization,
            external_memory_host,
            caps,
            name,
            faults: Faults::default(),
            instance,
        }))
    }

    /// The device's name (e.g. "llvmpipe (LLVM 15.0.6, 256 bits)").
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Optional capabilities.
    pub fn caps(&self) -> &Caps {
        &self.caps
    }

    /// The instance this device belongs to.
    pub fn instance(&self) -> &Arc<Instance> {
        &self.instance
    }

    /// Whether a format supports the given optimal-tiling features.
    pub fn format_supports(&self, format: vk::Format, features: vk::FormatFeatureFlags) -> bool {
        // SAFETY: valid physical device.
        let p = unsafe { self.instance.raw().get_physical_device_format_properties(self.physical, format) };
        p.optimal_tiling_features.contains(features)
    }

    /// Blocks until the device is idle.
    pub fn wait_idle(&self) -> VkResult<()> {
        // SAFETY: valid device; no other thread submits (GL contexts are single-threaded).
        unsafe { self.raw.device_wait_idle() }.map_err(check("vkDeviceWaitIdle"))
    }

    pub(crate) fn raw(&self) -> &ash::Device {
        &self.raw
    }

    pub(crate) fn physical(&self) -> vk::PhysicalDevice {
        self.physical
    }

    pub(crate) fn queue(&self) -> vk::Queue {
        self.queue
    }

    pub(crate) fn queue_family(&self) -> u32 {
        self.queue_family
    }

    pub(crate) fn push_descriptor(&self) -> &khr::push_descriptor::Device {
        &self.push_descriptor
    }

    /// VK_EXT_line_rasterization's commands, when the extension is enabled.
    pub(crate) fn line_rasterization(&self) -> Option<&ext::line_rasterization::Device> {
        self.line_rasterization.as_ref()
    }

    pub(crate) fn external_memory_host(&self) -> Option<&ext::external_memory_host::Device> {
        self.external_memory_host.as_ref()
    }

    pub(crate) fn allocate(
        &self,
        name: &str,
        requirements: vk::MemoryRequirements,
        location: MemoryLocation,
        linear: bool,
    ) -> VkResult<Allocation> {
        let injected =
            self.faults.fail_allocations.fetch_update(Ordering::SeqCst, Ordering::SeqCst, |n| n.checked_sub(1)).is_ok();
        if injected {
            return Err(VkError::OutOfMemory { what: name.into(), detail: "injected fault".into() });
        }
        let desc = AllocationCreateDesc {
            name,
            requirements,
            location,
            linear,
            allocation_scheme: AllocationScheme::GpuAllocatorManaged,
        };
        self.allocator
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .allocate(&desc)
            .map_err(|e| VkError::OutOfMemory { what: name.into(), detail: e.to_string() })
    }

    pub(crate) fn free(&self, allocation: Allocation) {
        if let Err(e) = self.allocator.lock().unwrap_or_else(|e| e.into_inner()).free(allocation) {
            log::error!("ffvk: freeing device memory failed: {e}");
        }
    }

    /// Bytes currently allocated from device memory blocks, and blocks (for soak tests).
    pub fn memory_stats(&self) -> (u64, usize) {
        let alloc = self.allocator.lock().unwrap_or_else(|e| e.into_inner());
        let report = alloc.generate_report();
        (report.total_allocated_bytes, report.blocks.len())
    }
}

impl Drop for Device {
    fn drop(&mut self) {
        // SAFETY: every object created from this device is owned by a value holding an
        // Arc<Device>, so all are gone by now; the allocator's blocks are freed before the
        // device they came from.
        unsafe {
            let _ = self.raw.device_wait_idle();
            ManuallyDrop::drop(&mut self.allocator);
            let _lifecycle = crate::lifecycle::guard();
            self.raw.destroy_device(None);
        }
    }
}
