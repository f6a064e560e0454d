//! glGetTexImage's read-back: one level (and cube face or 3D slice) of a texture image
//! copied into the host-visible read-back buffer after everything recorded.

use ffvk_vk::{vk, Range, Usage};

use crate::{textures, RenderError, Renderer};

impl Renderer {
    /// RGBA8 texels of `level`, `layer` (cube face or z slice) of texture `id`, bottom row
    /// first; `size` is the level's width and height. None when the backend has no colour
    /// image of that size for it (never allocated, or a depth image).
    pub(crate) fn read_texture_back(
        &mut self,
        id: u64,
        level: u32,
        layer: u32,
        (w, h): (u32, u32),
    ) -> Result<Option<Vec<u8>>, RenderError> {
        self.textures.ensure(&self.device, &mut self.frames, id)?;
        let n = w as usize * h as usize * 4;
        let size = (n as u64).max(4);
        if self.readback.as_ref().is_none_or(|b| b.size() < size) {
            let b = ffvk_vk::Buffer::new(&self.device, "readback", size, vk::BufferUsageFlags::TRANSFER_DST, true)?;
            if let Some(old) = self.readback.replace(b) {
                self.frames.retire(old);
            }
        }
        let Some(tex) = self.textures.get_mut(id) else { return Ok(None) };
        let img = &mut tex.image;
        let fits = level < img.desc().levels && img.level_extent(level) == (w, h);
        if img.desc().format != textures::TEXTURE_FORMAT || !fits {
            return Ok(None);
        }
        let rec = self.frames.recorder()?;
        let mut barriers = Vec::new();
        img.transition(Range::one(level, layer), Usage::TransferSrc, &mut barriers);
        rec.barriers(&barriers);
        if let Some(buf) = &self.readback {
            rec.copy_image_to_buffer(img, level, layer, (0, 0), (w, h), buf, 0);
        }
        self.frames.submit(Default::default())?;
        self.stats.submits += 1;
        self.frames.finish()?;
        Ok(self.readback.as_ref().and_then(|b| b.mapped_ref()).map(|m| m[..n].to_vec()))
    }
}
