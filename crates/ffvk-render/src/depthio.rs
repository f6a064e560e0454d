//! The depth and stencil buffers on the CPU: reads of one aspect of the current target's
//! depth-stencil image (glReadPixels of DEPTH_COMPONENT / STENCIL_INDEX / DEPTH_STENCIL,
//! glCopyPixels of DEPTH / STENCIL) and writes of stencil values (glDrawPixels and
//! glCopyPixels of stencil indices: ffvk-gl merges the write mask and scissor first).

use ffvk_gl::cmd::RenderTarget;
use ffvk_gl::DepthStencilAspect;
use ffvk_vk::{vk, Image, Range, Recorder, Usage};

use crate::exec::rect;
use crate::{textures, RenderError, Renderer, Target};

/// The current target's depth-stencil image and its attached level, if it has one.
fn depth_image<'a>(
    target: &'a mut Target,
    textures: &'a mut textures::TextureTable,
    current: RenderTarget,
) -> Option<(&'a mut Image, u32, u32)> {
    match current {
        RenderTarget::Default => Some((&mut target.depth, 0, 0)),
        RenderTarget::Fbo { depth: Some((id, _)), depth_level, depth_layer, .. } => textures
            .get_mut(id)
            .map(|t| &mut t.image)
            .filter(|i| i.has_depth() && depth_level < i.desc().levels && depth_layer < i.desc().layers)
            .map(|i| (i, depth_level, depth_layer)),
        RenderTarget::Fbo { .. } | RenderTarget::LayeredCube { .. } | RenderTarget::Paraboloid { .. } => None,
    }
}

impl Renderer {
    /// Reads `[x, y, w, h]` of the current target's depth (24-bit unorm values) or stencil
    /// buffer after everything recorded, bottom row first; zeros without such a buffer.
    pub(crate) fn read_depth_stencil_back(
        &mut self,
        [x, y, w, h]: [i32; 4],
        aspect: DepthStencilAspect,
    ) -> Result<Vec<u32>, RenderError> {
        let n = (w.max(0) as usize) * (h.max(0) as usize);
        self.ensure_readback(n * 4)?;
        let rec = self.frames.recorder()?;
        let mut format = None;
        if let (Some((img, level, layer)), Some(buf)) = (
            depth_image(
                crate::drawables::read_target(&mut self.target, &mut self.drawables),
                &mut self.textures,
                self.current,
            ),
            &self.readback,
        ) {
            let mut barriers = Vec::new();
            img.transition(Range::one(level, layer), Usage::TransferSrc, &mut barriers);
            rec.barriers(&barriers);
            let flag = match aspect {
                DepthStencilAspect::Depth | DepthStencilAspect::DepthFloat => vk::ImageAspectFlags::DEPTH,
                DepthStencilAspect::Stencil => vk::ImageAspectFlags::STENCIL,
            };
            rec.copy_image_aspect_to_buffer(img, flag, level, layer, (x, y), (w as u32, h as u32), buf, 0);
            format = Some(img.desc().format);
        }
        self.frames.submit(Default::default())?;
        self.stats.submits += 1;
        self.frames.finish()?;
        let (Some(format), Some(m)) = (format, self.readback.as_ref().and_then(|b| b.mapped_ref())) else {
            return Ok(vec![0; n]);
        };
        let word = |i: usize| u32::from_le_bytes([m[4 * i], m[4 * i + 1], m[4 * i + 2], m[4 * i + 3]]);
        Ok(match (aspect, format) {
            (DepthStencilAspect::Stencil, _) => m[..n].iter().map(|&s| u32::from(s)).collect(),
            // Floats as they are (a 32-bit depth buffer), else the unorm value as one.
            (DepthStencilAspect::DepthFloat, vk::Format::D32_SFLOAT | vk::Format::D32_SFLOAT_S8_UINT) => {
                (0..n).map(word).collect()
            }
            (DepthStencilAspect::DepthFloat, vk::Format::D16_UNORM) => {
                (0..n).map(|i| (f32::from(u16::from_le_bytes([m[2 * i], m[2 * i + 1]])) / 65_535.0).to_bits()).collect()
            }
            (DepthStencilAspect::DepthFloat, _) => {
                (0..n).map(|i| ((f64::from(word(i) & 0x00FF_FFFF) / 16_777_215.0) as f32).to_bits()).collect()
            }
            // D32_SFLOAT(_S8_UINT) depth copies as floats: brought to the 24 bits GL reports.
            (DepthStencilAspect::Depth, vk::Format::D32_SFLOAT | vk::Format::D32_SFLOAT_S8_UINT) => (0..n)
                .map(|i| (f64::from(f32::from_bits(word(i)).clamp(0.0, 1.0)) * 16_777_215.0).round() as u32)
                .collect(),
            // D16_UNORM: two bytes a texel, widened by bit replication.
            (DepthStencilAspect::Depth, vk::Format::D16_UNORM) => (0..n)
                .map(|i| {
                    let v = u32::from(u16::from_le_bytes([m[2 * i], m[2 * i + 1]]));
                    (v << 8) | (v >> 8)
                })
                .collect(),
            // D24 formats copy as X8_D24: the depth in the low 24 bits.
            (DepthStencilAspect::Depth, _) => (0..n).map(|i| word(i) & 0x00FF_FFFF).collect(),
        })
    }

    /// `Cmd::WriteDepthStencil`: depth (24-bit unorm) or stencil values into the current
    /// target's depth-stencil image, in the layout of its format.
    pub(crate) fn write_depth_stencil(
        &mut self,
        rec: &Recorder,
        aspect: DepthStencilAspect,
        (x, y): (i32, i32),
        (w, h): (u32, u32),
        data: &[u32],
    ) -> Result<(), RenderError> {
        let Some((size, format)) = depth_image(&mut self.target, &mut self.textures, self.current)
            .map(|(i, level, _)| (i.level_extent(level), i.desc().format))
        else {
            return Ok(());
        };
        let r = rect(x, y, w as i32, h as i32, size);
        if r.extent.width == 0 || r.extent.height == 0 {
            return Ok(());
        }
        let (dx, dy) = ((r.offset.x - x) as usize, (r.offset.y - y) as usize);
        let mut bytes = Vec::with_capacity((r.extent.width * r.extent.height * 4) as usize);
        for row in 0..r.extent.height as usize {
            let start = (row + dy) * w as usize + dx;
            for &v in &data[start..start + r.extent.width as usize] {
                match (aspect, format) {
                    (DepthStencilAspect::Stencil, _) => bytes.push(v as u8),
                    (DepthStencilAspect::DepthFloat, vk::Format::D32_SFLOAT | vk::Format::D32_SFLOAT_S8_UINT) => {
                        bytes.extend_from_slice(&v.to_le_bytes())
                    }
                    (DepthStencilAspect::DepthFloat, vk::Format::D16_UNORM) => {
                        let d = f64::from(f32::from_bits(v).clamp(0.0, 1.0));
                        bytes.extend_from_slice(&((d * 65_535.0).round() as u16).to_le_bytes())
                    }
                    (DepthStencilAspect::DepthFloat, _) => {
                        let d = f64::from(f32::from_bits(v).clamp(0.0, 1.0));
                        bytes.extend_from_slice(&((d * 16_777_215.0).round() as u32).to_le_bytes())
                    }
                    (DepthStencilAspect::Depth, vk::Format::D32_SFLOAT | vk::Format::D32_SFLOAT_S8_UINT) => {
                        bytes.extend_from_slice(&((f64::from(v) / 16_777_215.0) as f32).to_le_bytes())
                    }
                    (DepthStencilAspect::Depth, vk::Format::D16_UNORM) => {
                        bytes.extend_from_slice(&((v >> 8) as u16).to_le_bytes())
                    }
                    (DepthStencilAspect::Depth, _) => bytes.extend_from_slice(&(v & 0x00FF_FFFF).to_le_bytes()),
                }
            }
        }
        let slot = self.frames.slot();
        let at = self.rings[slot].staging.push(&self.device, &mut self.frames, &bytes, 16)?;
        let buf = self.rings[slot].staging.buffer();
        let Some((img, level, layer)) = depth_image(&mut self.target, &mut self.textures, self.current) else {
            return Ok(());
        };
        let mut b = Vec::new();
        img.transition(Range::one(level, layer), Usage::TransferDst, &mut b);
        rec.barriers(&b);
        let flag = match aspect {
            DepthStencilAspect::Depth | DepthStencilAspect::DepthFloat => vk::ImageAspectFlags::DEPTH,
            DepthStencilAspect::Stencil => vk::ImageAspectFlags::STENCIL,
        };
        let extent = (r.extent.width, r.extent.height);
        rec.copy_buffer_to_image_aspect(buf, at, img, flag, level, layer, (r.offset.x, r.offset.y), extent);
        Ok(())
    }
}
