//! The default framebuffer: an 8-bit RGBA colour image and a depth-stencil image.
//!
//! Row convention: framebuffer row y *is* GL window row y (no Y flip in the viewport), so
//! memory row 0 is GL's bottom row. CopyTexImage, ReadPixels and render-to-texture carry
//! over 1:1; only presentation and top-first PNGs flip.
//!
//! Channel order: R8G8B8A8 ([`COLOR_FORMAT`]), except a window's framebuffer on the host
//! present (ffvk-libgl on lavapipe), which is B8G8R8A8 ([`WINDOW_FORMAT`], the X server's
//! BGRX words): its frames then reach the window by plain row copies, no swizzle pass.
//! Rendering does not see the difference (clears, blending, masks and logic ops are per
//! channel); every byte-level read or write of the colour image consults
//! [`Target::color_format`] and converts with [`swap_red_blue`] (ReadPixels, DrawPixels,
//! the host frame copy), and CopyTexImage blits where the formats differ.

use std::sync::Arc;

use ffvk_vk::{vk, Device, Image, ImageDesc, VkError, VkResult};

/// Colour format of the framebuffer.
pub const COLOR_FORMAT: vk::Format = vk::Format::R8G8B8A8_UNORM;

/// Colour format of a window's framebuffer on the host present (`Renderer::new_for_window`).
pub const WINDOW_FORMAT: vk::Format = vk::Format::B8G8R8A8_UNORM;

/// Converts 8-bit pixels between RGBA and an image of `format` in place: B8G8R8A8 swaps
/// bytes 0 and 2 of each pixel (the same swap both ways), every other format is unchanged.
pub fn swap_red_blue(format: vk::Format, pixels: &mut [u8]) {
    if format != vk::Format::B8G8R8A8_UNORM {
        return;
    }
    for p in pixels.chunks_exact_mut(4) {
        p.swap(0, 2);
    }
}

/// Colour + depth render target.
pub struct Target {
    /// Colour image: the back buffer (what a swap shows and the frame copies read).
    pub color: Image,
    /// Depth image.
    pub depth: Image,
    depth_format: vk::Format,
    depth_only_format: vk::Format,
    /// The front buffer, made when a program first selects it (`frontback.rs`).
    pub(crate) front: Option<Image>,
    /// A depth-stencil image a FRONT_AND_BACK segment's second pass starts from.
    pub(crate) depth_saved: Option<Image>,
    /// Which buffers draws go to and reads come from (`frontback.rs`).
    pub(crate) buffers: crate::frontback::Selection,
    /// Whether GL sees a stencil buffer in this framebuffer (its GLX/EGL config has one).
    stencil: bool,
}

impl Target {
    /// Creates the images ([`COLOR_FORMAT`] colour).
    pub fn new(device: &Arc<Device>, width: u32, height: u32) -> VkResult<Self> {
        Self::with_format(device, width, height, COLOR_FORMAT)
    }

    /// Creates the images with a colour image of `color_format` ([`COLOR_FORMAT`] or
    /// [`WINDOW_FORMAT`]).
    pub fn with_format(device: &Arc<Device>, width: u32, height: u32, color_format: vk::Format) -> VkResult<Self> {
        Self::with_formats(device, width, height, color_format, true)
    }

    /// As [`Self::with_format`]; without `stencil` (a GLX/EGL config without stencil bits)
    /// the depth image is [`Self::depth_only_format`]'s: its depth clears are plain fills
    /// rather than lavapipe's stencil-keeping read-modify-write, and GL sees no stencil
    /// buffer ([`Self::has_stencil`]).
    pub fn with_formats(
        device: &Arc<Device>,
        width: u32,
        height: u32,
        color_format: vk::Format,
        stencil: bool,
    ) -> VkResult<Self> {
        // 24-bit unorm depth with 8-bit stencil first, as GL reports (DEPTH_BITS 24,
        // STENCIL_BITS 8) and llvmpipe uses: polygon offset units and depth precision then
        // match the reference at every depth. Every depth image ffvk makes (renderbuffers
        // with stencil, captures) has this format, so each can hold stencil.
        let depth_format = [vk::Format::D24_UNORM_S8_UINT, vk::Format::D32_SFLOAT_S8_UINT]
            .into_iter()
            .find(|&f| {
                device.format_supports(
                    f,
                    vk::FormatFeatureFlags::DEPTH_STENCIL_ATTACHMENT
                        | vk::FormatFeatureFlags::TRANSFER_SRC
                        | vk::FormatFeatureFlags::TRANSFER_DST,
                )
            })
            .ok_or(VkError::MissingFeature("a depth-stencil attachment format"))?;
        // Depth-only renderbuffers: the same 24 unorm depth bits without stencil where the
        // device has them (identical depth tests and polygon offsets), else the combined one.
        let depth_only_format = if depth_format == vk::Format::D24_UNORM_S8_UINT
            && device.format_supports(
                vk::Format::X8_D24_UNORM_PACK32,
                vk::FormatFeatureFlags::DEPTH_STENCIL_ATTACHMENT
                    | vk::FormatFeatureFlags::TRANSFER_SRC
                    | vk::FormatFeatureFlags::TRANSFER_DST,
            ) {
            vk::Format::X8_D24_UNORM_PACK32
        } else {
            depth_format
        };
        let color = Image::new(
            device,
            "framebuffer colour",
            ImageDesc {
                format: color_format,
                width,
                height,
                levels: 1,
                layers: 1,
                cube: false,
                // SAMPLED: GL_ACCUM and GL_LOAD read it in a shader (accum.rs).
                usage: vk::ImageUsageFlags::COLOR_ATTACHMENT
                    | vk::ImageUsageFlags::SAMPLED
                    | vk::ImageUsageFlags::TRANSFER_SRC
                    | vk::ImageUsageFlags::TRANSFER_DST,
            },
        )?;
        let depth = Image::new(
            device,
            "framebuffer depth",
            ImageDesc {
                format: if stencil { depth_format } else { depth_only_format },
                width,
                height,
                levels: 1,
                layers: 1,
                cube: false,
                // Transfers: depth and stencil reads, stencil writes (`depthio.rs`).
                usage: vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT
                    | vk::ImageUsageFlags::TRANSFER_SRC
                    | vk::ImageUsageFlags::TRANSFER_DST,
            },
        )?;
        Ok(Self {
            color,
            depth,
            depth_format,
            depth_only_format,
            front: None,
            depth_saved: None,
            buffers: Default::default(),
            stencil,
        })
    }

    /// Width.
    pub fn width(&self) -> u32 {
        self.color.desc().width
    }

    /// Height.
    pub fn height(&self) -> u32 {
        self.color.desc().height
    }

    /// Colour format ([`COLOR_FORMAT`], or [`WINDOW_FORMAT`] for a window's framebuffer).
    pub fn color_format(&self) -> vk::Format {
        self.color.desc().format
    }

    /// Depth-stencil format (of every depth image the renderer makes but the depth-only
    /// renderbuffers).
    pub fn depth_format(&self) -> vk::Format {
        self.depth_format
    }

    /// Format of depth-only renderbuffers (GL_DEPTH_COMPONENT*): `X8_D24_UNORM_PACK32`
    /// where supported beside a D24S8 [`Self::depth_format`], else that format.
    pub fn depth_only_format(&self) -> vk::Format {
        self.depth_only_format
    }

    /// Whether the framebuffer has a stencil buffer GL sees (GL_STENCIL_BITS 8, else 0 and
    /// the stencil test passes). Its depth image ([`Self::depth`]) has the
    /// combined format with stencil, else the depth-only one (combined where the device
    /// has no depth-only format; its stencil aspect then goes unused).
    pub fn has_stencil(&self) -> bool {
        self.stencil
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use ffvk_gl::cmd::{Cmd, CommandList};
    use ffvk_gl::Backend;

    use super::WINDOW_FORMAT;
    use crate::Renderer;

    /// A window's framebuffer (B8G8R8A8) keeps GL's RGBA order: a clear and glDrawPixels
    /// read back with glReadPixels give the bytes an R8G8B8A8 framebuffer gives.
    #[test]
    fn window_framebuffer_reads_and_writes_in_rgba_order() {
        let instance = match ffvk_vk::Instance::new(&ffvk_vk::InstanceOptions::default()) {
            Ok(i) => Arc::new(i),
            Err(e) => return eprintln!("no Vulkan: {e}"),
        };
        let device = ffvk_vk::Device::new(instance, &ffvk_vk::DeviceChoice::from_env()).expect("device");
        let mut results = Vec::new();
        for window in [false, true] {
            let mut r = if window { Renderer::new_for_window(&device, 4, 2) } else { Renderer::new(&device, 4, 2) }
                .expect("renderer");
            if window {
                assert_eq!(r.target.color_format(), WINDOW_FORMAT, "the device renders B8G8R8A8");
            }
            let mut list = CommandList::default();
            list.cmds.push(Cmd::Clear {
                color: Some([1.0, 0.0, 0.2, 1.0]),
                depth: None,
                stencil: None,
                scissor: None,
                color_mask: [true; 4],
            });
            list.cmds.push(Cmd::DrawPixels { x: 2, y: 0, w: 2, h: 1, data: vec![10, 20, 30, 40, 50, 60, 70, 80] });
            r.execute(&mut list).expect("execute");
            results.push(r.read_back([0, 0, 4, 2]).expect("read"));
        }
        assert_eq!(&results[1][..4], &[255, 0, 51, 255], "cleared pixel, RGBA");
        assert_eq!(&results[1][8..16], &[10, 20, 30, 40, 50, 60, 70, 80], "drawn pixels, RGBA");
        assert_eq!(results[0], results[1], "RGBA and BGRA framebuffers read the same");
    }
}
