//! The default framebuffer: an RGBA8 colour image and a depth-stencil image.
//!
//! Row convention: framebuffer row y *is* GL window row y (no Y flip in the viewport), so
//! memory row 0 is GL's bottom row. CopyTexImage, ReadPixels and render-to-texture carry
//! over 1:1; only presentation and top-first PNGs flip.

use std::sync::Arc;

use ffvk_vk::{vk, Device, Image, ImageDesc, VkError, VkResult};

/// Colour format of the framebuffer.
pub const COLOR_FORMAT: vk::Format = vk::Format::R8G8B8A8_UNORM;

/// Colour + depth render target.
pub struct Target {
    /// Colour image.
    pub color: Image,
    /// Depth image.
    pub depth: Image,
    depth_format: vk::Format,
    depth_only_format: vk::Format,
}

impl Target {
    /// Creates the images.
    pub fn new(device: &Arc<Device>, width: u32, height: u32) -> VkResult<Self> {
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
                format: COLOR_FORMAT,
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
                format: depth_format,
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
        Ok(Self { color, depth, depth_format, depth_only_format })
    }

    /// Width.
    pub fn width(&self) -> u32 {
        self.color.desc().width
    }

    /// Height.
    pub fn height(&self) -> u32 {
        self.color.desc().height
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
}
