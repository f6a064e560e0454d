//! glGetTexImage's read-back: one level (and cube face or 3D slice) of a texture image
//! copied into the host-visible read-back buffer after everything recorded.

use ffvk_vk::{vk, Range, Usage};

use crate::{textures, RenderError, Renderer};

impl Renderer {
    /// RGBA8 texels of `level`, `layer` (cube face or z slice) of texture `id`, bottom row
    /// first, or a depth texture's f32 depth values (4 bytes a texel, at its format's
    /// precision); `size` is the level's width and height. None when the backend has no
    /// image of that size for it.
    pub(crate) fn read_texture_back(
        &mut self,
        id: u64,
        level: u32,
        layer: u32,
        (w, h): (u32, u32),
    ) -> Result<Option<Vec<u8>>, RenderError> {
        self.textures.ensure(&self.device, &mut self.frames, id)?;
        // 4 bytes a texel (RGBA8 or a depth word), 8 for a 16-bit chain.
        let wide = self.textures.get_mut(id).is_some_and(|t| t.image.desc().format == textures::WIDE_FORMAT);
        let n = w as usize * h as usize * if wide { 8 } else { 4 };
        self.ensure_readback(n)?;
        let Some(tex) = self.textures.get_mut(id) else { return Ok(None) };
        let img = &mut tex.image;
        let fits = level < img.desc().levels && img.level_extent(level) == (w, h);
        let depth = img.has_depth();
        if !matches!(img.desc().format, textures::TEXTURE_FORMAT | textures::WIDE_FORMAT) && !depth || !fits {
            return Ok(None);
        }
        let rec = self.frames.recorder()?;
        let mut barriers = Vec::new();
        img.transition(Range::one(level, layer), Usage::TransferSrc, &mut barriers);
        rec.barriers(&barriers);
        let aspect = if depth { vk::ImageAspectFlags::DEPTH } else { vk::ImageAspectFlags::COLOR };
        if let Some(buf) = &self.readback {
            rec.copy_image_aspect_to_buffer(img, aspect, level, layer, (0, 0), (w, h), buf, 0);
        }
        let format = img.desc().format;
        self.frames.submit(Default::default())?;
        self.stats.submits += 1;
        self.frames.finish()?;
        let Some(m) = self.readback.as_ref().and_then(|b| b.mapped_ref()) else { return Ok(None) };
        if !depth {
            return Ok(Some(m[..n].to_vec()));
        }
        let word = |i: usize| u32::from_le_bytes([m[4 * i], m[4 * i + 1], m[4 * i + 2], m[4 * i + 3]]);
        let texels = w as usize * h as usize;
        let values = (0..texels).map(|i| match format {
            vk::Format::D32_SFLOAT | vk::Format::D32_SFLOAT_S8_UINT => f32::from_bits(word(i)),
            vk::Format::D16_UNORM => f32::from(u16::from_le_bytes([m[2 * i], m[2 * i + 1]])) / 65535.0,
            // X8_D24: the depth in the low 24 bits.
            _ => ((f64::from(word(i) & 0x00FF_FFFF)) / 16_777_215.0) as f32,
        });
        Ok(Some(values.flat_map(f32::to_le_bytes).collect()))
    }

    /// The stencil indices (one byte a texel, bottom row first) of `level`, `layer` of the
    /// depth-stencil texture chain `id`; None when it has no stencil aspect or no image of
    /// that size.
    pub(crate) fn read_texture_stencil_back(
        &mut self,
        id: u64,
        level: u32,
        layer: u32,
        (w, h): (u32, u32),
    ) -> Result<Option<Vec<u8>>, RenderError> {
        self.textures.ensure(&self.device, &mut self.frames, id)?;
        let n = w as usize * h as usize;
        self.ensure_readback(n)?;
        let Some(tex) = self.textures.get_mut(id) else { return Ok(None) };
        let img = &mut tex.image;
        if !img.has_stencil() || level >= img.desc().levels || img.level_extent(level) != (w, h) {
            return Ok(None);
        }
        let rec = self.frames.recorder()?;
        let mut barriers = Vec::new();
        img.transition(Range::one(level, layer), Usage::TransferSrc, &mut barriers);
        rec.barriers(&barriers);
        if let Some(buf) = &self.readback {
            rec.copy_image_aspect_to_buffer(img, vk::ImageAspectFlags::STENCIL, level, layer, (0, 0), (w, h), buf, 0);
        }
        self.frames.submit(Default::default())?;
        self.stats.submits += 1;
        self.frames.finish()?;
        Ok(self.readback.as_ref().and_then(|b| b.mapped_ref()).map(|m| m[..n].to_vec()))
    }

    /// Makes the host-visible read-back buffer hold at least `n` bytes (the old one retired
    /// with the frame that may still read it).
    pub(crate) fn ensure_readback(&mut self, n: usize) -> Result<(), RenderError> {
        let size = (n as u64).max(4);
        if self.readback.as_ref().is_none_or(|b| b.size() < size) {
            let b = ffvk_vk::Buffer::new(&self.device, "readback", size, vk::BufferUsageFlags::TRANSFER_DST, true)?;
            if let Some(old) = self.readback.replace(b) {
                self.frames.retire(old);
            }
        }
        Ok(())
    }
}
