//! Resident copies of display-list geometry (`Cmd::DrawList`): each `ListGeometry` is
//! copied into a vertex buffer of its own the first time a draw references it, and drawn
//! from there on every later call, so a list's vertices cross the CPU once, not per call.
//! The copy lives while the list holds the geometry: after glDeleteLists (or a list
//! recompiled, or its context gone) the next recording finds the `Weak` dead and retires
//! the buffer through the frame ring (freed once the work that read it has completed).
//! The buffer holds the indexed form ([`ListGeometry::unique`] then its 32-bit
//! [`ListGeometry::indices`]): drawn indexed, each shared vertex is shaded once.
//! Host-visible memory: on lavapipe device-local is the same memory; a GPU would gain
//! from a staged copy into device-local memory (not done).

use std::collections::hash_map::Entry;
use std::collections::HashMap;
use std::sync::{Arc, Weak};

use ffvk_gl::cmd::{ListGeometry, Vertex};
use ffvk_vk::{vk, Buffer, Device, Frames, VkResult};

/// One geometry's buffer.
struct Resident {
    geometry: Weak<ListGeometry>,
    buffer: Buffer,
}

/// The renderer's resident list geometry, by [`ListGeometry::id`].
#[derive(Default)]
pub(crate) struct ListBuffers {
    entries: HashMap<u64, Resident>,
    /// Scratch for [`ListBuffers::sweep`].
    dead: Vec<u64>,
}

impl ListBuffers {
    /// The buffer holding `g`'s distinct vertices at offset 0 and its indices at the
    /// returned offset (uploaded now if it is new), and the bytes uploaded.
    pub(crate) fn locate(&mut self, device: &Arc<Device>, g: &Arc<ListGeometry>) -> VkResult<(&Buffer, u64, u64)> {
        let index_offset = std::mem::size_of_val(g.unique.as_slice()) as u64;
        match self.entries.entry(g.id) {
            Entry::Occupied(e) => Ok((&e.into_mut().buffer, index_offset, 0)),
            Entry::Vacant(slot) => {
                let vertices: &[u8] = bytemuck::cast_slice(&g.unique);
                let indices: &[u8] = bytemuck::cast_slice(&g.indices);
                let bytes = vertices.len() + indices.len();
                let size = (bytes as u64).max(std::mem::size_of::<Vertex>() as u64);
                let usage = vk::BufferUsageFlags::VERTEX_BUFFER | vk::BufferUsageFlags::INDEX_BUFFER;
                let mut buffer = Buffer::new(device, "display-list vertices", size, usage, true)?;
                if let Some(m) = buffer.mapped() {
                    m[..vertices.len()].copy_from_slice(vertices);
                    m[vertices.len()..bytes].copy_from_slice(indices);
                }
                let e = slot.insert(Resident { geometry: Arc::downgrade(g), buffer });
                Ok((&e.buffer, index_offset, bytes as u64))
            }
        }
    }

    /// Retires the buffers of geometry no list holds any more.
    pub(crate) fn sweep(&mut self, frames: &mut Frames) {
        self.dead.clear();
        self.dead.extend(self.entries.iter().filter(|(_, e)| e.geometry.strong_count() == 0).map(|(&id, _)| id));
        for id in &self.dead {
            if let Some(e) = self.entries.remove(id) {
                frames.retire(e.buffer);
            }
        }
    }

    /// Geometries resident now.
    pub(crate) fn len(&self) -> usize {
        self.entries.len()
    }
}
