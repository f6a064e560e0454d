//! Render-target attachments: the default framebuffer, FBO attachments, the layered cube
//! capture's 2D-array view and the paraboloid capture's map, each transitioned first.

use ffvk_gl::cmd::RenderTarget;
use ffvk_vk::{vk, Range, Usage, ViewKey};

use crate::exec::ELIDE_DEPTH;

/// Backend id of the scratch colour image of depth/stencil-only framebuffer objects (never
/// a GL object's id).
const NO_COLOR: u64 = u64::MAX - 1;
use crate::{textures, RenderError, Renderer};

impl Renderer {
    /// Transitions the current target's attachments and returns their views and size.
    #[allow(clippy::type_complexity)]
    pub(crate) fn attachments(
        &mut self,
        barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
    ) -> Result<(Option<vk::ImageView>, Option<vk::ImageView>, (u32, u32)), RenderError> {
        let (color, color_rb, depth, depth_level, depth_layer) = match self.current {
            RenderTarget::Default => {
                let size = (self.target.width(), self.target.height());
                let (color, depth) = self.target.attachments();
                color.transition(Range::one(0, 0), Usage::ColorAttachment, barriers);
                depth.transition(Range::one(0, 0), Usage::DepthAttachment, barriers);
                return Ok((Some(color.view_2d(0, 0)?), Some(depth.view_2d(0, 0)?), size));
            }
            RenderTarget::Fbo { color, color_rb, depth, depth_level, depth_layer, .. } => {
                (color, color_rb, depth, depth_level, depth_layer)
            }
            RenderTarget::LayeredCube { id, level, size } => {
                return self.layered_attachments(id, level, size, barriers)
            }
            RenderTarget::Paraboloid { id, size } => {
                // Level 0 of the map, with the renderer's own depth image of its size.
                let dims = (size, size);
                if self.elide_depth != Some(dims) {
                    let fmt = Some(self.target.depth_format());
                    self.textures.alloc_renderbuffer(&self.device, &mut self.frames, ELIDE_DEPTH, dims, fmt)?;
                    self.elide_depth = Some(dims);
                }
                (Some((id, 0, 0, dims)), None, Some((ELIDE_DEPTH, dims)), 0, 0)
            }
        };
        let mut size = (u32::MAX, u32::MAX);
        let mut attach = |tex: Option<&mut textures::TexImage>, level: u32, layer: u32, usage: Usage| {
            let t = tex?;
            // An image is only attached where it was created for that use: GL's completeness
            // rules keep a depth renderbuffer off the colour attachment, and this keeps the
            // device safe should a target ever slip through.
            let need = match usage {
                Usage::DepthAttachment => vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT,
                _ => vk::ImageUsageFlags::COLOR_ATTACHMENT,
            };
            if level >= t.image.desc().levels || !t.image.desc().usage.contains(need) {
                return None;
            }
            t.image.transition(Range::one(level, layer), usage, barriers);
            let (w, h) = t.image.level_extent(level);
            size = (size.0.min(w), size.1.min(h));
            t.image.view_2d(level, layer).ok()
        };
        let cv = match (color, color_rb) {
            (Some((id, face, level, _)), _) => attach(self.textures.get_mut(id), level, face, Usage::ColorAttachment),
            (None, Some((id, _))) => attach(self.textures.get_mut(id), 0, 0, Usage::ColorAttachment),
            _ => None,
        };
        let dv = depth
            .and_then(|(id, _)| attach(self.textures.get_mut(id), depth_level, depth_layer, Usage::DepthAttachment));
        if size.0 == u32::MAX {
            size = (0, 0);
        }
        // Only depth/stencil attached (complete in GL, as on Mesa): the pipelines' colour
        // output goes to a scratch image of the attachment's size that nothing reads.
        let cv = match (cv, dv) {
            (None, Some(_)) if color.is_none() && color_rb.is_none() => {
                let stale = self.textures.get_mut(NO_COLOR).is_none_or(|t| t.image.level_extent(0) != size);
                if stale {
                    self.textures.alloc_renderbuffer(&self.device, &mut self.frames, NO_COLOR, size, None)?;
                }
                let t = self.textures.get_mut(NO_COLOR);
                t.and_then(|t| {
                    t.image.transition(Range::one(0, 0), Usage::ColorAttachment, barriers);
                    t.image.view_2d(0, 0).ok()
                })
            }
            (cv, _) => cv,
        };
        Ok((cv, dv, size))
    }

    /// Format of the current target's colour image: what the pipelines that render into it
    /// are built for (`PipelineKey::color_format`) — the window's (R8G8B8A8 or B8G8R8A8),
    /// a texture's chain (R8G8B8A8, or R16G16B16A16 for a 16-bit one) or R8G8B8A8 (colour
    /// renderbuffers, the scratch image of depth-only framebuffer objects).
    pub(crate) fn color_attachment_format(&mut self) -> vk::Format {
        let id = match self.current {
            RenderTarget::Default => return self.target.color_format(),
            RenderTarget::Fbo { color: Some((id, ..)), .. } => id,
            RenderTarget::LayeredCube { id, .. } | RenderTarget::Paraboloid { id, .. } => id,
            RenderTarget::Fbo { .. } => return textures::TEXTURE_FORMAT,
        };
        self.textures.get_mut(id).map_or(textures::TEXTURE_FORMAT, |t| t.image.desc().format)
    }

    /// A 2D-array view over the six faces of a cube level plus a matching layered depth image.
    #[allow(clippy::type_complexity)]
    pub(crate) fn layered_attachments(
        &mut self,
        id: u64,
        level: u32,
        size: u32,
        barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
    ) -> Result<(Option<vk::ImageView>, Option<vk::ImageView>, (u32, u32)), RenderError> {
        let Some(tex) = self.textures.get_mut(id) else { return Ok((None, None, (0, 0))) };
        // A depth chain is no colour attachment (nor a 16-bit one where the device cannot
        // render into it; ffvk-gl captures into 8-bit chains only).
        let attachable = tex.image.desc().usage.contains(vk::ImageUsageFlags::COLOR_ATTACHMENT);
        if level >= tex.image.desc().levels || tex.image.desc().layers != 6 || !attachable {
            return Ok((None, None, (0, 0)));
        }
        let faces = Range { base_level: level, levels: 1, base_layer: 0, layers: 6 };
        tex.image.transition(faces, Usage::ColorAttachment, barriers);
        let key = ViewKey {
            ty: vk::ImageViewType::TYPE_2D_ARRAY,
            base_level: level,
            levels: 1,
            base_layer: 0,
            layers: 6,
            swizzle: [vk::ComponentSwizzle::IDENTITY; 4],
            depth_only: false,
            srgb: false,
        };
        let cv = tex.image.view(key)?;
        let stale = self.layered_depth.as_ref().is_none_or(|d| d.desc().width != size);
        if stale {
            let desc = ffvk_vk::ImageDesc {
                format: self.target.depth_format(),
                width: size,
                height: size,
                levels: 1,
                layers: 6,
                cube: false,
                usage: vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT,
            };
            let fresh = ffvk_vk::Image::new(&self.device, "layered depth", desc)?;
            if let Some(old) = self.layered_depth.replace(fresh) {
                self.frames.retire(old);
            }
        }
        let Some(depth) = self.layered_depth.as_mut() else { return Ok((Some(cv), None, (size, size))) };
        depth.transition(
            Range { base_level: 0, levels: 1, base_layer: 0, layers: 6 },
            Usage::DepthAttachment,
            barriers,
        );
        let dv = depth.view(ViewKey { base_level: 0, ..key })?;
        Ok((Some(cv), Some(dv), (size, size)))
    }
}
