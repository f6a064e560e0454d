//! Per-frame streaming buffers (vertices, uniforms, staging texels). Each frame slot owns
//! its rings; a ring is rewound when its slot starts recording again, i.e. after that
//! slot's fence was waited on. A ring that runs out grows to the next power of two; the old
//! buffer is retired through the frame ring (its contents carried over), so steady-state
//! frames allocate nothing.

use std::sync::Arc;

use ffvk_vk::{vk, Buffer, Device, Frames, VkResult};

/// One growable host-visible ring.
pub struct Ring {
    buffer: Buffer,
    used: u64,
    usage: vk::BufferUsageFlags,
    name: &'static str,
}

impl Ring {
    /// A ring of `size` bytes.
    pub fn new(device: &Arc<Device>, name: &'static str, size: u64, usage: vk::BufferUsageFlags) -> VkResult<Self> {
        Ok(Self { buffer: Buffer::new(device, name, size, usage, true)?, used: 0, usage, name })
    }

    /// Rewinds (the slot's previous work completed).
    pub fn rewind(&mut self) {
        self.used = 0;
    }

    /// Copies `bytes` in at an `align`ed offset; returns the offset.
    pub fn push(&mut self, device: &Arc<Device>, frames: &mut Frames, bytes: &[u8], align: u64) -> VkResult<u64> {
        let start = self.used.div_ceil(align) * align;
        let end = start + bytes.len() as u64;
        if end > self.buffer.size() {
            let size = end.max(self.buffer.size() * 2).next_power_of_two();
            let mut fresh = Buffer::new(device, self.name, size, self.usage, true)?;
            // Keep what this frame already pushed at the same offsets: offsets handed out
            // before the growth (uniform blocks of draws not yet recorded) are read from
            // whichever buffer is current when their draw is recorded.
            let kept = self.used as usize;
            if let (Some(dst), Some(src)) = (fresh.mapped(), self.buffer.mapped_ref()) {
                dst[..kept].copy_from_slice(&src[..kept]);
            }
            let old = std::mem::replace(&mut self.buffer, fresh);
            frames.retire(old);
            return self.push(device, frames, bytes, align);
        }
        if let Some(m) = self.buffer.mapped() {
            m[start as usize..end as usize].copy_from_slice(bytes);
        }
        self.used = end;
        Ok(start)
    }

    /// The current buffer.
    pub fn buffer(&self) -> &Buffer {
        &self.buffer
    }
}

/// The rings of one frame slot.
pub struct SlotRings {
    /// Vertices.
    pub vertices: Ring,
    /// Uniform blocks.
    pub uniforms: Ring,
    /// Texel uploads.
    pub staging: Ring,
    /// The last fragment-stage block pushed into `uniforms` this frame: offset and bytes.
    last_fragment: Option<u64>,
    /// The bytes of the block at `last_fragment` (kept across frames: no per-frame allocation).
    last_fragment_bytes: Vec<u8>,
}

impl SlotRings {
    /// Rings with starting sizes suited to small scenes (they grow on demand).
    pub fn new(device: &Arc<Device>) -> VkResult<Self> {
        Ok(Self {
            vertices: Ring::new(device, "vertex ring", 1 << 20, vk::BufferUsageFlags::VERTEX_BUFFER)?,
            uniforms: Ring::new(device, "uniform ring", 1 << 18, vk::BufferUsageFlags::UNIFORM_BUFFER)?,
            staging: Ring::new(device, "staging ring", 1 << 20, vk::BufferUsageFlags::TRANSFER_SRC)?,
            last_fragment: None,
            last_fragment_bytes: Vec::new(),
        })
    }

    /// Rewinds all three.
    pub fn rewind(&mut self) {
        self.vertices.rewind();
        self.uniforms.rewind();
        self.staging.rewind();
        self.last_fragment = None;
    }

    /// Pushes a fragment-stage uniform block, or returns the offset of the last one pushed
    /// when its bytes are the same: consecutive draws then bind the fragment stage the very
    /// same constants (lavapipe compares and keeps them, instead of copying them and its
    /// rasteriser state anew per draw).
    pub fn push_fragment(
        &mut self,
        device: &Arc<Device>,
        frames: &mut Frames,
        bytes: &[u8],
        align: u64,
    ) -> VkResult<u64> {
        if let Some(offset) = self.last_fragment {
            if self.last_fragment_bytes == bytes {
                return Ok(offset);
            }
        }
        let offset = self.uniforms.push(device, frames, bytes, align)?;
        self.last_fragment_bytes.clear();
        self.last_fragment_bytes.extend_from_slice(bytes);
        self.last_fragment = Some(offset);
        Ok(offset)
    }
}
