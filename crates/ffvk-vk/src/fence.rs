//! A fence that another thread can wait on: what a pipelined present needs to know that
//! a frame's host copy has landed without the rendering thread waiting for it.

use std::sync::atomic::Ordering;
use std::sync::Arc;

use ash::vk;

use crate::device::Device;
use crate::error::{check, VkError, VkResult};

/// A fence signalled after all work submitted to the device's queue so far.
///
/// [`Fence::signal_after_queue`] and [`Fence::reset`] belong to the thread that submits to
/// the queue; [`Fence::wait`] may run on any thread (vkWaitForFences needs no external
/// synchronisation of the fence), but never while the owner resets it.
pub struct Fence {
    raw: vk::Fence,
    device: Arc<Device>,
}

impl Fence {
    /// An unsignalled fence.
    pub fn new(device: &Arc<Device>) -> VkResult<Self> {
        // SAFETY: valid device; the fence is destroyed in drop.
        let raw = unsafe { device.raw().create_fence(&vk::FenceCreateInfo::default(), None) }
            .map_err(check("vkCreateFence"))?;
        Ok(Self { raw, device: device.clone() })
    }

    /// Signals the fence once everything submitted to the queue before has completed (an
    /// empty submission). Call from the thread that submits to the queue, with the fence
    /// unsignalled and not pending.
    pub fn signal_after_queue(&self) -> VkResult<()> {
        if self.device.faults.device_lost.load(Ordering::SeqCst) {
            return Err(VkError::DeviceLost);
        }
        // SAFETY: the queue is used from the submitting thread only (caller's contract); a
        // submission without batches still signals the fence after the earlier work.
        unsafe { self.device.raw().queue_submit2(self.device.queue(), &[], self.raw) }.map_err(check("vkQueueSubmit2"))
    }

    /// Waits until the fence is signalled (it must have been submitted).
    pub fn wait(&self) -> VkResult<()> {
        if self.device.faults.device_lost.load(Ordering::SeqCst) {
            return Err(VkError::DeviceLost);
        }
        // SAFETY: the fence belongs to this device; waiting from any thread is allowed.
        unsafe { self.device.raw().wait_for_fences(&[self.raw], true, u64::MAX) }.map_err(check("vkWaitForFences"))
    }

    /// Unsignals the fence (it must not be pending, nor waited on by another thread).
    pub fn reset(&self) -> VkResult<()> {
        // SAFETY: the caller's contract: no pending submission, no concurrent wait.
        unsafe { self.device.raw().reset_fences(&[self.raw]) }.map_err(check("vkResetFences"))
    }
}

impl Drop for Fence {
    fn drop(&mut self) {
        // SAFETY: owners drop a fence only after waiting for its submission (or never
        // submitting it), so no queue operation references it.
        unsafe { self.device.raw().destroy_fence(self.raw, None) };
    }
}

/// A timeline semaphore: submissions set it to increasing values
/// ([`crate::SubmitSync::timeline`]), any thread waits for a value ([`Timeline::wait`]).
/// Unlike a [`Fence`] it needs no reset, so a waiting thread and the submitting one never
/// contend for it, and the signal rides on the submission of the work itself.
pub struct Timeline {
    raw: vk::Semaphore,
    device: Arc<Device>,
}

impl Timeline {
    /// A timeline at 0; None without the `timelineSemaphore` feature.
    pub fn new(device: &Arc<Device>) -> VkResult<Option<Self>> {
        if !device.caps().timeline_semaphore {
            return Ok(None);
        }
        let mut ty =
            vk::SemaphoreTypeCreateInfo::default().semaphore_type(vk::SemaphoreType::TIMELINE).initial_value(0);
        let info = vk::SemaphoreCreateInfo::default().push_next(&mut ty);
        // SAFETY: valid device with the feature enabled; destroyed in drop.
        let raw = unsafe { device.raw().create_semaphore(&info, None) }.map_err(check("vkCreateSemaphore"))?;
        Ok(Some(Self { raw, device: device.clone() }))
    }

    /// The semaphore (for [`crate::SubmitSync::timeline`]).
    pub fn raw(&self) -> vk::Semaphore {
        self.raw
    }

    /// Waits until the timeline reaches `value` (a submitted signal's).
    pub fn wait(&self, value: u64) -> VkResult<()> {
        if self.device.faults.device_lost.load(Ordering::SeqCst) {
            return Err(VkError::DeviceLost);
        }
        let (sems, values) = ([self.raw], [value]);
        let info = vk::SemaphoreWaitInfo::default().semaphores(&sems).values(&values);
        // SAFETY: the semaphore belongs to this device; waiting from any thread is allowed.
        unsafe { self.device.raw().wait_semaphores(&info, u64::MAX) }.map_err(check("vkWaitSemaphores"))
    }
}

impl Drop for Timeline {
    fn drop(&mut self) {
        // SAFETY: owners drop a timeline only after waiting for its last signal, so no
        // queue operation references it.
        unsafe { self.device.raw().destroy_semaphore(self.raw, None) };
    }
}
