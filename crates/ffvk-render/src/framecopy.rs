//! Pipelined host copies of the default framebuffer, for a windowing layer that puts the
//! pixels on screen itself (ffvk-libgl's X11 present on CPU devices).
//!
//! [`FrameCopies::submit`] records the framebuffer → host-buffer copy at the end of the
//! frame, submits it and returns at once with a [`FrameCopy`] that another thread waits
//! on: the rendering thread goes on with the next frame while the device finishes this one
//! and the other thread shows it. A small ring of buffers, each with its own completion signal, bounds
//! how far ahead the renderer gets; nothing is allocated per frame in the steady state.
//!
//! The frame's own submission signals its copy's completion (a timeline semaphore value),
//! where the device has timeline semaphores; otherwise a fence per buffer, signalled by
//! an empty submission after the frame's.
//!
//! A ring given a host allocator ([`FrameCopies::with_host_memory`]) on a device with
//! VK_EXT_external_memory_host binds its buffers to that memory (e.g. MIT-SHM segments the
//! X server reads), and the device writes a B8G8R8A8 frame there upright, one copy region
//! per row ([`FrameCopy::in_host_memory`]): the host does not touch the pixels at all.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Condvar, Mutex};

use ffvk_vk::{vk, Buffer, Fence, HostMemory, Range, SubmitSync, Timeline, Usage};

use crate::present::flip_to_bgra;
use crate::{RenderError, Renderer};

/// Frames whose copy may be in flight at once (one being rendered into, one being shown,
/// one waiting).
pub const COPY_SLOTS: usize = 3;

struct Slot {
    buffer: Buffer,
    /// Whether the copy in `buffer` is upright B8G8R8A8 (the device flipped it into host
    /// memory of the ring's allocator) rather than the framebuffer's rows as they are.
    upright: std::sync::atomic::AtomicBool,
    done: Done,
    /// Whether the copy was submitted and not yet reclaimed.
    submitted: Mutex<bool>,
    /// Whether a [`FrameCopy`] of this slot is alive (its reader has not finished), and
    /// whether the renderer waits for it to go (only then is `freed` notified: a notify
    /// is a futex system call even without waiters).
    busy: Mutex<Busy>,
    freed: Condvar,
}

#[derive(Default)]
struct Busy {
    held: bool,
    waited: bool,
}

/// How a slot's copy is known to have landed.
enum Done {
    /// The ring's timeline reaches the value (set by the frame's submission).
    Timeline(Arc<Timeline>, AtomicU64),
    /// The fence is signalled (an empty submission after the frame's).
    Fence(Fence),
}

/// Makes host memory for a ring buffer: at least `bytes` (the first argument), aligned to
/// and a multiple of the second (the device's import alignment); None: an ordinary buffer.
pub type HostAllocator = Box<dyn FnMut(u64, u64) -> Option<Arc<dyn HostMemory>> + Send>;

/// The ring of host copies of one renderer's framebuffer.
#[derive(Default)]
pub struct FrameCopies {
    slots: Vec<Arc<Slot>>,
    next: usize,
    /// The ring's timeline (None: fences) and its last value, once the first slot is made.
    timeline: Option<Option<Arc<Timeline>>>,
    value: u64,
    /// Where buffers' memory comes from (None: ffvk's allocator).
    host: Option<HostAllocator>,
    /// Scratch of the per-row copy regions.
    regions: Vec<vk::BufferImageCopy>,
}

/// One frame's pixels on their way to the host. `Send`: the reader may be another thread.
pub struct FrameCopy {
    slot: Arc<Slot>,
    size: (u32, u32),
    /// The framebuffer's colour format (B8G8R8A8 for a window's: no swizzle on the way).
    format: vk::Format,
}

impl FrameCopies {
    /// An empty ring (buffers are made at the first frame).
    pub fn new() -> Self {
        Self::default()
    }

    /// An empty ring whose buffers are bound to memory of `host` where the device can
    /// import host memory ([`ffvk_vk::Caps::host_import_align`]; otherwise, or when `host`
    /// or the import fails, ordinary buffers).
    pub fn with_host_memory(host: HostAllocator) -> Self {
        let mut ring = Self::default();
        ring.host = Some(host);
        ring
    }

    /// Ends the frame: submits what is recorded plus a copy of the framebuffer into the
    /// next ring buffer, and returns without waiting for the device. Waits only when that
    /// buffer's previous frame is still being read (the ring is full).
    pub fn submit(&mut self, renderer: &mut Renderer) -> Result<FrameCopy, RenderError> {
        let (w, h) = (renderer.target.width(), renderer.target.height());
        let bytes = w as u64 * h as u64 * 4;
        if self.timeline.is_none() {
            self.timeline = Some(Timeline::new(&renderer.device)?.map(Arc::new));
        }
        let timeline = self.timeline.clone().flatten();
        if self.slots.len() < COPY_SLOTS {
            self.slots.push(Arc::new(Slot::new(renderer, bytes, timeline.clone(), self.host.as_mut())?));
            self.next = self.slots.len() - 1;
        }
        let i = self.next;
        self.next = (self.next + 1) % COPY_SLOTS;
        self.slots[i].reclaim()?;
        if self.slots[i].buffer.size() < bytes {
            // Idle (reclaimed): the old buffer can go at once.
            self.slots[i] = Arc::new(Slot::new(renderer, bytes, timeline, self.host.as_mut())?);
        }
        let slot = self.slots[i].clone();
        let rec = renderer.frames.recorder()?;
        let mut barriers = std::mem::take(&mut renderer.scratch_barriers);
        barriers.clear();
        renderer.target.color.transition(Range::one(0, 0), Usage::TransferSrc, &mut barriers);
        rec.barriers(&barriers);
        renderer.scratch_barriers = barriers;
        // Both also make the write visible to the host.
        let format = renderer.target.color_format();
        let upright = slot.buffer.host_memory().is_some() && format == vk::Format::B8G8R8A8_UNORM;
        if upright {
            let row = w as u64 * 4;
            rec.copy_image_to_buffer_flipped(&renderer.target.color, (w, h), row, &slot.buffer, &mut self.regions);
        } else {
            rec.copy_image_to_buffer(&renderer.target.color, 0, 0, (0, 0), (w, h), &slot.buffer, 0);
        }
        slot.upright.store(upright, Ordering::Relaxed);
        let sync = match &slot.done {
            Done::Timeline(t, value) => {
                self.value += 1;
                value.store(self.value, Ordering::Release);
                SubmitSync { timeline: Some((t.raw(), self.value)), ..Default::default() }
            }
            Done::Fence(_) => SubmitSync::default(),
        };
        renderer.frames.submit(sync)?;
        renderer.stats.submits += 1;
        if let Done::Fence(f) = &slot.done {
            f.signal_after_queue()?;
        }
        *lock(&slot.submitted) = true;
        lock(&slot.busy).held = true;
        Ok(FrameCopy { slot, size: (w, h), format })
    }
}

impl Drop for FrameCopies {
    fn drop(&mut self) {
        // A fence must not be destroyed while pending, nor a buffer the device still writes.
        for s in &self.slots {
            let _ = s.reclaim();
        }
    }
}

impl Slot {
    fn new(
        renderer: &Renderer,
        bytes: u64,
        timeline: Option<Arc<Timeline>>,
        host: Option<&mut HostAllocator>,
    ) -> Result<Self, RenderError> {
        let usage = vk::BufferUsageFlags::TRANSFER_DST;
        let done = match timeline {
            Some(t) => Done::Timeline(t, AtomicU64::new(0)),
            None => Done::Fence(Fence::new(&renderer.device)?),
        };
        let bytes = bytes.max(4);
        let imported = match (host, renderer.device.caps().host_import_align) {
            (Some(alloc), Some(align)) => alloc(bytes.div_ceil(align) * align, align).and_then(|m| {
                Buffer::import_host(&renderer.device, "frame copy (host memory)", m, bytes, usage)
                    .map_err(|e| log::info!("ffvk: frame copy into host memory refused: {e}"))
                    .ok()
            }),
            _ => None,
        };
        let buffer = match imported {
            Some(b) => b,
            None => Buffer::new(&renderer.device, "frame copy", bytes, usage, true)?,
        };
        Ok(Self {
            buffer,
            upright: Default::default(),
            done,
            submitted: Mutex::new(false),
            busy: Mutex::new(Busy::default()),
            freed: Condvar::new(),
        })
    }

    /// Waits for the submitted copy.
    fn wait(&self) -> Result<(), RenderError> {
        match &self.done {
            Done::Timeline(t, value) => t.wait(value.load(Ordering::Acquire))?,
            Done::Fence(f) => f.wait()?,
        }
        Ok(())
    }

    /// Waits until no reader holds the slot and its copy has completed, then unsignals the
    /// fence (if it has one) for the next frame.
    fn reclaim(&self) -> Result<(), RenderError> {
        let mut busy = lock(&self.busy);
        while busy.held {
            busy.waited = true;
            busy = self.freed.wait(busy).unwrap_or_else(|e| e.into_inner());
        }
        busy.waited = false;
        drop(busy);
        let mut submitted = lock(&self.submitted);
        if *submitted {
            self.wait()?;
            if let Done::Fence(f) = &self.done {
                f.reset()?;
            }
            *submitted = false;
        }
        Ok(())
    }
}

impl FrameCopy {
    /// The framebuffer's size when the frame ended.
    pub fn size(&self) -> (u32, u32) {
        self.size
    }

    /// Waits for the copy; then, when the device wrote the frame upright in B8G8R8A8 into
    /// host memory of the ring's allocator (rows of width × 4 bytes, top row first), that
    /// memory: the frame is there until this copy is dropped. None: the frame must be
    /// written out with [`Self::write_bgra`].
    pub fn in_host_memory(&self) -> Result<Option<&Arc<dyn HostMemory>>, RenderError> {
        if !self.slot.upright.load(Ordering::Relaxed) {
            return Ok(None);
        }
        self.slot.wait()?;
        Ok(self.slot.buffer.host_memory())
    }

    /// Waits for the copy, then writes the frame into `dst` (B8G8R8A8 words, top row
    /// first, `dw`×`dh`; a different size is sampled by nearest neighbour).
    pub fn write_bgra(&self, dst: &mut [u8], (dw, dh): (u32, u32)) -> Result<(), RenderError> {
        self.slot.wait()?;
        let bytes = (self.size.0 as usize) * (self.size.1 as usize) * 4;
        let src = self.slot.buffer.mapped_ref().map(|m| &m[..bytes.min(m.len())]).unwrap_or(&[]);
        if src.len() < bytes {
            dst.fill(0);
            return Ok(());
        }
        if self.slot.upright.load(Ordering::Relaxed) {
            // Already upright: copy (or sample) the rows as they are.
            copy_upright(src, self.size, dst, (dw, dh));
        } else {
            flip_to_bgra(src, self.format, self.size, dst, (dw, dh));
        }
        Ok(())
    }
}

/// `src`: upright B8G8R8A8 rows of `sw`×`sh`, written into `dst` (`dw`×`dh`, nearest
/// neighbour where the sizes differ).
fn copy_upright(src: &[u8], (sw, sh): (u32, u32), dst: &mut [u8], (dw, dh): (u32, u32)) {
    let (sw, sh, dw, dh) = (sw as usize, sh as usize, dw as usize, dh as usize);
    if (sw, sh) == (dw, dh) {
        let n = dst.len().min(src.len());
        dst[..n].copy_from_slice(&src[..n]);
        return;
    }
    for (y, row) in dst.chunks_exact_mut(dw * 4).take(dh).enumerate() {
        let sy = (y * sh / dh).min(sh - 1);
        for (x, q) in row.chunks_exact_mut(4).enumerate() {
            let sx = ((x * sw / dw).min(sw - 1) + sy * sw) * 4;
            q.copy_from_slice(&src[sx..sx + 4]);
        }
    }
}

impl Drop for FrameCopy {
    fn drop(&mut self) {
        let mut busy = lock(&self.slot.busy);
        busy.held = false;
        if busy.waited {
            self.slot.freed.notify_all();
        }
    }
}

/// A poisoned lock still guards plain flags: take it.
fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

#[cfg(test)]
mod tests {
    use super::*;
    use ffvk_gl::cmd::{Cmd, CommandList};
    use ffvk_gl::Backend;

    /// Frames copied through the ring come back in order with their own contents while the
    /// renderer goes on (more frames than slots, read on another thread), and a ring can
    /// be dropped with copies never read.
    #[test]
    fn ring_returns_each_frame_in_order() {
        ring_in_order(false, false);
    }

    /// The same through a window's framebuffer (B8G8R8A8 on lavapipe): the frames come out
    /// in the same BGRA bytes.
    #[test]
    fn ring_of_a_window_framebuffer_returns_each_frame_in_order() {
        ring_in_order(true, false);
    }

    /// A window's framebuffer into host memory the ring was given (lavapipe imports it):
    /// the device writes each frame there upright, the same bytes `write_bgra` gives.
    #[test]
    fn ring_into_host_memory_holds_each_frame_upright() {
        ring_in_order(true, true);
    }

    /// A 8×4 frame whose bottom GL row (y 0) is green, the rest red of frame `n`; read back
    /// top row first the last row is green.
    fn ring_in_order(window: bool, host: bool) {
        fn assert_send<T: Send>() {}
        assert_send::<FrameCopy>();
        let instance = match ffvk_vk::Instance::new(&ffvk_vk::InstanceOptions::default()) {
            Ok(i) => Arc::new(i),
            Err(e) => return eprintln!("no Vulkan: {e}"),
        };
        let device = ffvk_vk::Device::new(instance, &ffvk_vk::DeviceChoice::from_env()).expect("device");
        let mut r = if window { Renderer::new_for_window(&device, 8, 4) } else { Renderer::new(&device, 8, 4) }
            .expect("renderer");
        let imports = host && device.caps().host_import_align.is_some();
        let mut copies = if host {
            FrameCopies::with_host_memory(Box::new(|len, align| {
                let m = ffvk_vk::AlignedHostMemory::new(len as usize, align as usize)?;
                Some(Arc::new(m) as Arc<dyn HostMemory>)
            }))
        } else {
            FrameCopies::new()
        };
        let (tx, rx) = std::sync::mpsc::sync_channel::<FrameCopy>(1);
        let reader = std::thread::spawn(move || {
            let mut frames = Vec::new();
            for c in rx {
                let mut dst = vec![0u8; 8 * 4 * 4];
                c.write_bgra(&mut dst, c.size()).expect("copy");
                let in_place = c.in_host_memory().expect("wait").map(|m| m.ptr() as usize);
                if let Some(p) = in_place {
                    let m = c.slot.buffer.mapped_ref().expect("host memory");
                    assert_eq!(m.as_ptr() as usize, p, "the buffer reads the host memory itself");
                    assert_eq!(&m[..dst.len()], &dst[..], "host memory holds the frame upright");
                }
                frames.push((dst[2], dst[7 * 4 + 1], dst[3 * 8 * 4 + 1], in_place.is_some()));
            }
            frames
        });
        for n in 0..7u8 {
            let mut list = CommandList::default();
            for (color, scissor) in
                [([n as f32 * 30.0 / 255.0, 0.0, 0.0, 1.0], None), ([0.0, 1.0, 0.0, 1.0], Some([0, 0, 8, 1]))]
            {
                list.cmds.push(Cmd::Clear {
                    color: Some(color),
                    depth: None,
                    stencil: None,
                    scissor,
                    color_mask: [true; 4],
                });
            }
            r.execute(&mut list).expect("clear");
            tx.send(copies.submit(&mut r).expect("submit")).expect("send");
        }
        drop(tx);
        let frames = reader.join().expect("reader");
        let want: Vec<_> = (0..7u8).map(|n| (n * 30, 0, 255, imports)).collect();
        assert_eq!(frames, want, "(red of the top row, green of the top row's end, green of the bottom row, in place)");
        let _unread = copies.submit(&mut r).expect("submit");
    }
}
