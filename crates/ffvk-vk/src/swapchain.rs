//! Window-system surfaces and swapchains (owned by the cm_demo work; see crates/cm_demo).
//!
//! [`Surface`] and [`Swapchain`] own their handles and destroy them on drop. Presentation
//! copies an RGBA8 framebuffer whose memory row 0 is GL's *bottom* row into the acquired
//! swapchain image with one `vkCmdBlitImage` whose destination y offsets are swapped: that
//! flips it upright and converts RGBA to the swapchain's format (BGRA usually) in one go.
//! Layouts are tracked by [`Image`]: framebuffer → TransferSrc; swapchain image
//! UNDEFINED → TransferDst → Present.
//!
//! The blit is recorded in the swapchain's own command buffers (one per frame in flight,
//! each with its acquire semaphore and fence) and submitted after the renderer's work on the
//! same queue, so the barriers order it after the rendering. "Present ready" semaphores
//! are per swapchain *image*: a semaphore handed to vkQueuePresentKHR may only be reused
//! once that image is acquired again.

use std::ffi::{c_ulong, c_void, CStr, CString};
use std::sync::Arc;

use raw_window_handle::{HandleError, HasDisplayHandle, HasWindowHandle, RawDisplayHandle, RawWindowHandle};

use ash::{khr, vk};

use crate::device::Device;
use crate::error::{check, VkError, VkResult};
use crate::instance::Instance;
use crate::resource::{Buffer, Image, ImageDesc, Range, Usage};

/// Native window handles a surface is created from.
#[derive(Clone, Copy, Debug)]
pub enum WindowHandles {
    /// Xlib `Display*` and `Window`.
    Xlib {
        /// `Display*`.
        display: *mut c_void,
        /// `Window`.
        window: c_ulong,
    },
    /// XCB `xcb_connection_t*` and `xcb_window_t`.
    Xcb {
        /// `xcb_connection_t*`.
        connection: *mut c_void,
        /// `xcb_window_t`.
        window: u32,
    },
    /// Wayland `wl_display*` and `wl_surface*`.
    Wayland {
        /// `wl_display*`.
        display: *mut c_void,
        /// `wl_surface*`.
        surface: *mut c_void,
    },
}

/// Instance extensions a surface for these handles needs (pass them in
/// [`crate::InstanceOptions::extensions`]).
pub fn required_extensions(handles: &WindowHandles) -> Vec<CString> {
    let platform: &CStr = match handles {
        WindowHandles::Xlib { .. } => khr::xlib_surface::NAME,
        WindowHandles::Xcb { .. } => khr::xcb_surface::NAME,
        WindowHandles::Wayland { .. } => khr::wayland_surface::NAME,
    };
    vec![khr::surface::NAME.to_owned(), platform.to_owned()]
}

impl WindowHandles {
    /// The native handles of a window-system window (X11 via Xlib or XCB, or Wayland).
    pub fn from_window<W: HasWindowHandle + HasDisplayHandle + ?Sized>(window: &W) -> VkResult<Self> {
        let bad = |e: HandleError| VkError::Invalid(format!("window handle: {e}"));
        let d = window.display_handle().map_err(bad)?;
        let w = window.window_handle().map_err(bad)?;
        Ok(match (d.as_raw(), w.as_raw()) {
            (RawDisplayHandle::Xlib(d), RawWindowHandle::Xlib(w)) => WindowHandles::Xlib {
                display: d.display.map_or(std::ptr::null_mut(), |p| p.as_ptr()),
                window: w.window,
            },
            (RawDisplayHandle::Xcb(d), RawWindowHandle::Xcb(w)) => WindowHandles::Xcb {
                connection: d.connection.map_or(std::ptr::null_mut(), |p| p.as_ptr()),
                window: w.window.get(),
            },
            (RawDisplayHandle::Wayland(d), RawWindowHandle::Wayland(w)) => {
                WindowHandles::Wayland { display: d.display.as_ptr(), surface: w.surface.as_ptr() }
            }
            (d, _) => return Err(VkError::Invalid(format!("unsupported window system {d:?} (X11 and Wayland are)"))),
        })
    }
}

/// Keeps the window a surface draws into alive for as long as the surface.
type Keepalive = Arc<dyn std::any::Any + Send + Sync>;

/// A `VkSurfaceKHR`. Destroyed on drop (before its instance and its window, which it
/// keeps alive).
pub struct Surface {
    raw: vk::SurfaceKHR,
    loader: khr::surface::Instance,
    // Dropped after `raw` is destroyed (Drop runs before fields are dropped).
    _window: Option<Keepalive>,
    instance: Arc<Instance>,
}

impl Surface {
    /// Creates a surface for a native window.
    ///
    /// # Safety
    /// The handles must be valid, and the window and display connection must outlive the
    /// surface (and any swapchain made from it).
    pub unsafe fn new(instance: &Arc<Instance>, handles: WindowHandles) -> VkResult<Self> {
        let (entry, vi) = (instance.entry(), instance.raw());
        // SAFETY (all arms): the caller guarantees live native handles; the instance was
        // created with the extensions `required_extensions` names (else the loader fails).
        let raw = match handles {
            WindowHandles::Xlib { display, window } => {
                let info = vk::XlibSurfaceCreateInfoKHR::default().dpy(display.cast()).window(window);
                // SAFETY: see above (live handles, extension enabled).
                unsafe { khr::xlib_surface::Instance::new(entry, vi).create_xlib_surface(&info, None) }
            }
            WindowHandles::Xcb { connection, window } => {
                let info = vk::XcbSurfaceCreateInfoKHR::default().connection(connection).window(window);
                // SAFETY: see above (live handles, extension enabled).
                unsafe { khr::xcb_surface::Instance::new(entry, vi).create_xcb_surface(&info, None) }
            }
            WindowHandles::Wayland { display, surface } => {
                let info = vk::WaylandSurfaceCreateInfoKHR::default().display(display).surface(surface);
                // SAFETY: see above (live handles, extension enabled).
                unsafe { khr::wayland_surface::Instance::new(entry, vi).create_wayland_surface(&info, None) }
            }
        }
        .map_err(check("vkCreate*SurfaceKHR"))?;
        Ok(Self { raw, loader: khr::surface::Instance::new(entry, vi), _window: None, instance: instance.clone() })
    }
}

impl Surface {
    /// Creates a surface for `window` and keeps the window alive as long as the surface:
    /// the safe constructor (no raw handles outlive their window).
    pub fn for_window<W>(instance: &Arc<Instance>, window: Arc<W>) -> VkResult<Self>
    where
        W: HasWindowHandle + HasDisplayHandle + Send + Sync + 'static,
    {
        let handles = WindowHandles::from_window(&*window)?;
        // SAFETY: the handles come from `window`, which the surface holds until it is
        // destroyed, so they stay valid for the surface's whole life.
        let mut surface = unsafe { Self::new(instance, handles) }?;
        surface._window = Some(window);
        Ok(surface)
    }
}

impl Drop for Surface {
    fn drop(&mut self) {
        // SAFETY: the swapchain made from this surface owns it and destroys its swapchain first.
        unsafe { self.loader.destroy_surface(self.raw, None) };
        let _ = &self.instance;
    }
}

/// Present mode preference.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PresentPreference {
    /// FIFO (vsync; always available).
    Vsync,
    /// IMMEDIATE, else MAILBOX, else FIFO.
    Immediate,
    /// MAILBOX (no tearing, the newest frame wins), else FIFO.
    Mailbox,
}

/// What a present did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PresentOutcome {
    /// Shown.
    Presented,
    /// Shown, but the swapchain no longer matches the surface: recreate it.
    Suboptimal,
    /// Not shown: the swapchain is out of date (resize): recreate it.
    OutOfDate,
    /// Not shown: the surface has no area (minimised).
    Skipped,
}

struct FrameSync {
    acquired: vk::Semaphore,
    cmd: vk::CommandBuffer,
    fence: vk::Fence,
    submitted: bool,
    /// Host pixels of [`Swapchain::present_pixels`] (free once `fence` is waited).
    staging: Option<Buffer>,
}

/// A swapchain with its images (wrapped for layout tracking) and presentation sync.
pub struct Swapchain {
    raw: vk::SwapchainKHR,
    loader: khr::swapchain::Device,
    images: Vec<Image>,
    /// Signalled by the blit of image i, waited on by its present.
    present_ready: Vec<vk::Semaphore>,
    extent: vk::Extent2D,
    format: vk::Format,
    mode: vk::PresentModeKHR,
    preference: PresentPreference,
    frames: Vec<FrameSync>,
    current: usize,
    pool: vk::CommandPool,
    physical: vk::PhysicalDevice,
    // Last: the swapchain is destroyed (in drop) before its surface, the device outlives both.
    surface: Surface,
    device: Arc<Device>,
}

/// What a present copies from.
enum Source<'a> {
    /// The framebuffer image, blitted (flipped, converted).
    Blit(&'a mut Image),
    /// Pixels written by the host into the slot's staging buffer.
    Pixels(&'a mut dyn FnMut(&mut [u8], u32, u32)),
}

/// The command a present records.
enum Copy {
    Blit(vk::Image, [i32; 2]),
    Buffer(vk::Buffer),
}

/// Frames in flight of the presentation blit.
const FRAMES: usize = 2;

/// The physical device of `device`.
fn physical_of(device: &Device) -> VkResult<vk::PhysicalDevice> {
    Ok(device.physical())
}

impl Swapchain {
    /// Creates a swapchain of about `size` (the surface's own extent wins when it has one).
    /// The device must have VK_KHR_swapchain enabled.
    pub fn new(
        device: &Arc<Device>,
        surface: Surface,
        size: (u32, u32),
        preference: PresentPreference,
    ) -> VkResult<Self> {
        let vi = device.instance().raw();
        // The extension's entry points are NULL unless the device enabled it: fail cleanly
        // instead of calling ash's panicking stubs.
        // SAFETY: valid device; the name is NUL-terminated.
        let has_swapchain =
            unsafe { vi.get_device_proc_addr(device.raw().handle(), c"vkCreateSwapchainKHR".as_ptr()) }.is_some();
        if !has_swapchain {
            return Err(VkError::MissingFeature("VK_KHR_swapchain enabled on the device"));
        }
        let physical = physical_of(device)?;
        // SAFETY: valid physical device, queue family and surface of this instance.
        let supported =
            unsafe { surface.loader.get_physical_device_surface_support(physical, device.queue_family(), surface.raw) }
                .map_err(check("vkGetPhysicalDeviceSurfaceSupportKHR"))?;
        if !supported {
            return Err(VkError::MissingFeature("presentation from the graphics queue"));
        }
        let d = device.raw();
        let info = vk::CommandPoolCreateInfo::default()
            .flags(vk::CommandPoolCreateFlags::RESET_COMMAND_BUFFER)
            .queue_family_index(device.queue_family());
        // SAFETY: valid device.
        let pool = unsafe { d.create_command_pool(&info, None) }.map_err(check("vkCreateCommandPool"))?;
        let mut chain = Self {
            raw: vk::SwapchainKHR::null(),
            loader: khr::swapchain::Device::new(vi, d),
            images: Vec::new(),
            present_ready: Vec::new(),
            extent: vk::Extent2D::default(),
            format: vk::Format::UNDEFINED,
            mode: vk::PresentModeKHR::FIFO,
            preference,
            frames: Vec::new(),
            current: 0,
            pool,
            physical,
            surface,
            device: device.clone(),
        };
        let alloc = vk::CommandBufferAllocateInfo::default()
            .command_pool(pool)
            .level(vk::CommandBufferLevel::PRIMARY)
            .command_buffer_count(FRAMES as u32);
        // SAFETY: valid pool.
        let cmds = unsafe { d.allocate_command_buffers(&alloc) }.map_err(check("vkAllocateCommandBuffers"))?;
        for cmd in cmds {
            // SAFETY: valid device (each object is pushed at once, so drop destroys it on error).
            let acquired = unsafe { d.create_semaphore(&vk::SemaphoreCreateInfo::default(), None) }
                .map_err(check("vkCreateSemaphore"))?;
            // SAFETY: valid device; the fence is destroyed with the frame (or below on error).
            let fence = match unsafe { d.create_fence(&vk::FenceCreateInfo::default(), None) } {
                Ok(f) => f,
                Err(r) => {
                    // SAFETY: unused semaphore.
                    unsafe { d.destroy_semaphore(acquired, None) };
                    return Err(check("vkCreateFence")(r));
                }
            };
            chain.frames.push(FrameSync { acquired, cmd, fence, submitted: false, staging: None });
        }
        chain.recreate(size)?;
        Ok(chain)
    }

    /// The current extent (0×0 while minimised).
    pub fn extent(&self) -> (u32, u32) {
        (self.extent.width, self.extent.height)
    }

    /// The swapchain images' format.
    pub fn format(&self) -> vk::Format {
        self.format
    }

    /// The present mode in use.
    pub fn present_mode(&self) -> vk::PresentModeKHR {
        self.mode
    }

    /// Number of swapchain images.
    pub fn image_count(&self) -> usize {
        self.images.len()
    }

    fn wait_all(&mut self) -> VkResult<()> {
        let d = self.device.raw();
        for f in &mut self.frames {
            if f.submitted {
                // SAFETY: the fence was submitted on this device.
                unsafe {
                    d.wait_for_fences(&[f.fence], true, u64::MAX).map_err(check("vkWaitForFences"))?;
                    d.reset_fences(&[f.fence]).map_err(check("vkResetFences"))?;
                }
                f.submitted = false;
            }
        }
        Ok(())
    }

    /// (Re)creates the swapchain for the surface's current extent (or `size` when the
    /// surface leaves it to us). A 0×0 surface (minimised) leaves no swapchain; presents
    /// are then skipped until a later recreate.
    pub fn recreate(&mut self, size: (u32, u32)) -> VkResult<()> {
        self.wait_all()?;
        // Presents may still read the old images; only an idle queue makes them free.
        self.device.wait_idle()?;
        let sl = self.surface.loader.clone();
        let s = self.surface.raw;
        // SAFETY: valid physical device and surface.
        let caps = unsafe { sl.get_physical_device_surface_capabilities(self.physical, s) }
            .map_err(check("vkGetPhysicalDeviceSurfaceCapabilitiesKHR"))?;
        let extent = if caps.current_extent.width != u32::MAX {
            caps.current_extent
        } else {
            vk::Extent2D {
                width: size.0.clamp(caps.min_image_extent.width, caps.max_image_extent.width),
                height: size.1.clamp(caps.min_image_extent.height, caps.max_image_extent.height),
            }
        };
        self.destroy_images();
        if extent.width == 0 || extent.height == 0 {
            self.destroy_raw();
            self.extent = vk::Extent2D::default();
            return Ok(());
        }
        if !caps.supported_usage_flags.contains(vk::ImageUsageFlags::TRANSFER_DST) {
            return Err(VkError::MissingFeature("swapchain images usable as transfer destination"));
        }
        // SAFETY: valid physical device and surface.
        let formats = unsafe { sl.get_physical_device_surface_formats(self.physical, s) }
            .map_err(check("vkGetPhysicalDeviceSurfaceFormatsKHR"))?;
        // UNORM, not SRGB: the framebuffer's bytes are shown as they are, like GL's window.
        let format = [vk::Format::B8G8R8A8_UNORM, vk::Format::R8G8B8A8_UNORM]
            .into_iter()
            .find_map(|f| formats.iter().find(|sf| sf.format == f).copied())
            .or_else(|| formats.first().copied())
            .ok_or(VkError::MissingFeature("a surface format"))?;
        if !self.device.format_supports(format.format, vk::FormatFeatureFlags::BLIT_DST) {
            return Err(VkError::MissingFeature("blits into the swapchain format"));
        }
        // SAFETY: valid physical device and surface.
        let modes = unsafe { sl.get_physical_device_surface_present_modes(self.physical, s) }
            .map_err(check("vkGetPhysicalDeviceSurfacePresentModesKHR"))?;
        let wanted: &[vk::PresentModeKHR] = match self.preference {
            PresentPreference::Vsync => &[vk::PresentModeKHR::FIFO],
            PresentPreference::Immediate => {
                &[vk::PresentModeKHR::IMMEDIATE, vk::PresentModeKHR::MAILBOX, vk::PresentModeKHR::FIFO]
            }
            PresentPreference::Mailbox => &[vk::PresentModeKHR::MAILBOX, vk::PresentModeKHR::FIFO],
        };
        // FIFO is always supported (the spec requires it).
        let mode = wanted.iter().copied().find(|m| modes.contains(m)).unwrap_or(vk::PresentModeKHR::FIFO);
        let mut count = caps.min_image_count + 1;
        if caps.max_image_count > 0 {
            count = count.min(caps.max_image_count);
        }
        let alpha = [
            vk::CompositeAlphaFlagsKHR::OPAQUE,
            vk::CompositeAlphaFlagsKHR::INHERIT,
            vk::CompositeAlphaFlagsKHR::PRE_MULTIPLIED,
            vk::CompositeAlphaFlagsKHR::POST_MULTIPLIED,
        ]
        .into_iter()
        .find(|a| caps.supported_composite_alpha.contains(*a))
        .unwrap_or(vk::CompositeAlphaFlagsKHR::OPAQUE);
        let old = self.raw;
        let info = vk::SwapchainCreateInfoKHR::default()
            .surface(s)
            .min_image_count(count)
            .image_format(format.format)
            .image_color_space(format.color_space)
            .image_extent(extent)
            .image_array_layers(1)
            .image_usage(vk::ImageUsageFlags::TRANSFER_DST)
            .image_sharing_mode(vk::SharingMode::EXCLUSIVE)
            .pre_transform(caps.current_transform)
            .composite_alpha(alpha)
            .present_mode(mode)
            .clipped(true)
            .old_swapchain(old);
        // SAFETY: valid device and surface; `old` (if any) is retired by this call.
        let raw = unsafe { self.loader.create_swapchain(&info, None) }.map_err(check("vkCreateSwapchainKHR"))?;
        self.destroy_raw();
        self.raw = raw;
        // SAFETY: live swapchain.
        let handles = unsafe { self.loader.get_swapchain_images(raw) }.map_err(check("vkGetSwapchainImagesKHR"))?;
        let desc = ImageDesc {
            format: format.format,
            width: extent.width,
            height: extent.height,
            levels: 1,
            layers: 1,
            cube: false,
            usage: vk::ImageUsageFlags::TRANSFER_DST,
        };
        let d = self.device.raw();
        for h in handles {
            self.images.push(Image::wrap(&self.device, h, desc));
            // SAFETY: valid device.
            let sem = unsafe { d.create_semaphore(&vk::SemaphoreCreateInfo::default(), None) }
                .map_err(check("vkCreateSemaphore"))?;
            self.present_ready.push(sem);
        }
        self.extent = extent;
        self.format = format.format;
        self.mode = mode;
        log::info!(
            "ffvk: swapchain {}x{} {:?} {:?}, {} images",
            extent.width,
            extent.height,
            format.format,
            mode,
            self.images.len()
        );
        Ok(())
    }

    /// Acquires an image, blits `src` (`src_size`, GL bottom-first rows) into it upright,
    /// and presents it. Call after the rendering that wrote `src` was submitted.
    pub fn present(&mut self, src: &mut Image) -> VkResult<PresentOutcome> {
        self.present_from(Source::Blit(src))
    }

    /// Acquires an image, lets `fill` write its pixels (B8G8R8A8, top row first, tightly
    /// packed, `width`×`height` of the swapchain) into a host staging buffer, copies that
    /// into the image and presents it. For CPU devices, where `vkCmdBlitImage` is a shader
    /// draw per pixel but a buffer copy is a memcpy; needs a B8G8R8A8 swapchain format.
    pub fn present_pixels(&mut self, fill: &mut dyn FnMut(&mut [u8], u32, u32)) -> VkResult<PresentOutcome> {
        if !matches!(self.format, vk::Format::B8G8R8A8_UNORM | vk::Format::B8G8R8A8_SRGB) {
            return Err(VkError::MissingFeature("a B8G8R8A8 swapchain format for pixel presents"));
        }
        self.present_from(Source::Pixels(fill))
    }

    fn present_from(&mut self, src: Source<'_>) -> VkResult<PresentOutcome> {
        if self.raw == vk::SwapchainKHR::null() {
            return Ok(PresentOutcome::Skipped);
        }
        let d = self.device.raw();
        let slot = self.current;
        {
            let f = &mut self.frames[slot];
            if f.submitted {
                // SAFETY: the fence was submitted on this device.
                unsafe {
                    d.wait_for_fences(&[f.fence], true, u64::MAX).map_err(check("vkWaitForFences"))?;
                    d.reset_fences(&[f.fence]).map_err(check("vkResetFences"))?;
                }
                f.submitted = false;
            }
        }
        let acquired = self.frames[slot].acquired;
        // SAFETY: live swapchain; the semaphore is unsignalled (its last wait completed: fence).
        let index = match unsafe { self.loader.acquire_next_image(self.raw, u64::MAX, acquired, vk::Fence::null()) } {
            Ok((i, _suboptimal)) => i as usize,
            Err(vk::Result::ERROR_OUT_OF_DATE_KHR) => return Ok(PresentOutcome::OutOfDate),
            Err(r) => return Err(check("vkAcquireNextImageKHR")(r)),
        };
        let cmd = self.frames[slot].cmd;
        let (dw, dh) = (self.extent.width, self.extent.height);
        let mut barriers = Vec::new();
        let copy = match src {
            Source::Pixels(fill) => {
                let bytes = dw as u64 * dh as u64 * 4;
                let f = &mut self.frames[slot];
                // The slot's fence was waited: its old staging buffer is free to replace.
                if f.staging.as_ref().is_none_or(|b| b.size() < bytes) {
                    let usage = vk::BufferUsageFlags::TRANSFER_SRC;
                    f.staging = Some(Buffer::new(&self.device, "present staging", bytes, usage, true)?);
                }
                let staging = f.staging.as_mut().ok_or(VkError::MissingFeature("a staging buffer"))?;
                let raw = staging.raw();
                let mapped = staging.mapped().ok_or(VkError::MissingFeature("a mapped staging buffer"))?;
                fill(&mut mapped[..bytes as usize], dw, dh);
                Copy::Buffer(raw)
            }
            Source::Blit(src) => {
                src.transition(Range::one(0, 0), Usage::TransferSrc, &mut barriers);
                Copy::Blit(src.raw(), [src.desc().width as i32, src.desc().height as i32])
            }
        };
        let dst = &mut self.images[index];
        // A presented image's contents are not needed again: start from UNDEFINED.
        dst.discard(Range::one(0, 0));
        let first_dst = barriers.len();
        dst.transition(Range::one(0, 0), Usage::TransferDst, &mut barriers);
        for b in &mut barriers[first_dst..] {
            // Chain the layout transition to the acquire semaphore's wait (ALL_TRANSFER).
            b.src_stage_mask = vk::PipelineStageFlags2::ALL_TRANSFER;
        }
        let mut after = Vec::new();
        dst.transition(Range::one(0, 0), Usage::Present, &mut after);
        let dst_raw = dst.raw();
        let begin = vk::CommandBufferBeginInfo::default().flags(vk::CommandBufferUsageFlags::ONE_TIME_SUBMIT);
        // SAFETY: the slot's fence was waited, so its buffer is not pending; the images are
        // live, in the layouts the barriers establish; regions lie inside both resources.
        unsafe {
            d.reset_command_buffer(cmd, vk::CommandBufferResetFlags::empty()).map_err(check("vkResetCommandBuffer"))?;
            d.begin_command_buffer(cmd, &begin).map_err(check("vkBeginCommandBuffer"))?;
            d.cmd_pipeline_barrier2(cmd, &vk::DependencyInfo::default().image_memory_barriers(&barriers));
            if let Copy::Buffer(buffer) = copy {
                let region = vk::BufferImageCopy {
                    buffer_offset: 0,
                    buffer_row_length: 0,
                    buffer_image_height: 0,
                    image_subresource: color_layers(),
                    image_offset: vk::Offset3D { x: 0, y: 0, z: 0 },
                    image_extent: vk::Extent3D { width: dw, height: dh, depth: 1 },
                };
                d.cmd_copy_buffer_to_image(cmd, buffer, dst_raw, vk::ImageLayout::TRANSFER_DST_OPTIMAL, &[region]);
            } else if let Copy::Blit(src_raw, [sw, sh]) = copy {
                let (dw, dh) = (dw as i32, dh as i32);
                let region = vk::ImageBlit {
                    src_subresource: color_layers(),
                    src_offsets: [vk::Offset3D { x: 0, y: 0, z: 0 }, vk::Offset3D { x: sw, y: sh, z: 1 }],
                    dst_subresource: color_layers(),
                    // y swapped: source row 0 (GL's bottom) lands on the window's bottom row.
                    dst_offsets: [vk::Offset3D { x: 0, y: dh, z: 0 }, vk::Offset3D { x: dw, y: 0, z: 1 }],
                };
                // NEAREST: equal sizes copy exactly; during a resize the stretch is transient.
                d.cmd_blit_image(
                    cmd,
                    src_raw,
                    vk::ImageLayout::TRANSFER_SRC_OPTIMAL,
                    dst_raw,
                    vk::ImageLayout::TRANSFER_DST_OPTIMAL,
                    &[region],
                    vk::Filter::NEAREST,
                );
            }
            d.cmd_pipeline_barrier2(cmd, &vk::DependencyInfo::default().image_memory_barriers(&after));
            d.end_command_buffer(cmd).map_err(check("vkEndCommandBuffer"))?;
        }
        let ready = self.present_ready[index];
        let waits =
            [vk::SemaphoreSubmitInfo::default().semaphore(acquired).stage_mask(vk::PipelineStageFlags2::ALL_TRANSFER)];
        let signals =
            [vk::SemaphoreSubmitInfo::default().semaphore(ready).stage_mask(vk::PipelineStageFlags2::ALL_COMMANDS)];
        let cmds = [vk::CommandBufferSubmitInfo::default().command_buffer(cmd)];
        let submit = vk::SubmitInfo2::default()
            .wait_semaphore_infos(&waits)
            .command_buffer_infos(&cmds)
            .signal_semaphore_infos(&signals);
        // SAFETY: single-threaded queue use; all objects live; the fence is unsignalled.
        unsafe { d.queue_submit2(self.device.queue(), &[submit], self.frames[slot].fence) }.map_err(|r| {
            if r == vk::Result::ERROR_DEVICE_LOST {
                VkError::DeviceLost
            } else {
                check("vkQueueSubmit2")(r)
            }
        })?;
        self.frames[slot].submitted = true;
        self.current = (slot + 1) % self.frames.len();

        let swapchains = [self.raw];
        let indices = [index as u32];
        let wait = [ready];
        let info = vk::PresentInfoKHR::default().wait_semaphores(&wait).swapchains(&swapchains).image_indices(&indices);
        // SAFETY: the image was acquired and its blit submitted to signal `ready`.
        match unsafe { self.loader.queue_present(self.device.queue(), &info) } {
            Ok(false) => Ok(PresentOutcome::Presented),
            Ok(true) => Ok(PresentOutcome::Suboptimal),
            Err(vk::Result::ERROR_OUT_OF_DATE_KHR) => Ok(PresentOutcome::OutOfDate),
            Err(r) => Err(check("vkQueuePresentKHR")(r)),
        }
    }

    fn destroy_images(&mut self) {
        self.images.clear();
        let d = self.device.raw();
        for s in self.present_ready.drain(..) {
            // SAFETY: called with the queue idle (recreate, drop): no pending wait or signal.
            unsafe { d.destroy_semaphore(s, None) };
        }
    }

    fn destroy_raw(&mut self) {
        if self.raw != vk::SwapchainKHR::null() {
            // SAFETY: queue idle; the wrapped images (not owned) were dropped before.
            unsafe { self.loader.destroy_swapchain(self.raw, None) };
            self.raw = vk::SwapchainKHR::null();
        }
    }
}

fn color_layers() -> vk::ImageSubresourceLayers {
    vk::ImageSubresourceLayers {
        aspect_mask: vk::ImageAspectFlags::COLOR,
        mip_level: 0,
        base_array_layer: 0,
        layer_count: 1,
    }
}

impl Drop for Swapchain {
    fn drop(&mut self) {
        let _ = self.wait_all();
        let _ = self.device.wait_idle();
        self.destroy_images();
        self.destroy_raw();
        let d = self.device.raw();
        for f in self.frames.drain(..) {
            // SAFETY: device idle: the semaphores and fences have no pending use.
            unsafe {
                d.destroy_semaphore(f.acquired, None);
                d.destroy_fence(f.fence, None);
            }
        }
        // SAFETY: device idle; destroying the pool frees its command buffers.
        unsafe { d.destroy_command_pool(self.pool, None) };
    }
}
