//! Occlusion query pools (GL's SAMPLES_PASSED queries) and the commands that use them.

use std::sync::Arc;

use ash::vk;

use crate::commands::Recorder;
use crate::device::Device;
use crate::error::{check, VkResult};

/// A pool of occlusion queries.
pub struct QueryPool {
    raw: vk::QueryPool,
    count: u32,
    device: Arc<Device>,
}

impl QueryPool {
    /// Creates a pool of `count` occlusion queries.
    pub fn occlusion(device: &Arc<Device>, count: u32) -> VkResult<Self> {
        let info = vk::QueryPoolCreateInfo::default().query_type(vk::QueryType::OCCLUSION).query_count(count);
        // SAFETY: valid device and create info.
        let raw = unsafe { device.raw().create_query_pool(&info, None) }.map_err(check("vkCreateQueryPool"))?;
        Ok(Self { raw, count, device: device.clone() })
    }

    /// Number of queries.
    pub fn len(&self) -> u32 {
        self.count
    }

    /// Whether the pool has no queries.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// The 64-bit result of query `index`; None while it is not available (with `wait`,
    /// waits for it: only for a query whose commands were submitted).
    pub fn result(&self, index: u32, wait: bool) -> VkResult<Option<u64>> {
        if index >= self.count {
            return Ok(None);
        }
        let mut out = [0u64; 1];
        let flags = vk::QueryResultFlags::TYPE_64
            | if wait { vk::QueryResultFlags::WAIT } else { vk::QueryResultFlags::empty() };
        // SAFETY: live pool of this device; one query in range; the output has room for one
        // 64-bit value.
        match unsafe { self.device.raw().get_query_pool_results(self.raw, index, &mut out, flags) } {
            Ok(()) => Ok(Some(out[0])),
            Err(vk::Result::NOT_READY) => Ok(None),
            Err(r) => Err(check("vkGetQueryPoolResults")(r)),
        }
    }
}

impl Drop for QueryPool {
    fn drop(&mut self) {
        // SAFETY: owners retire pools through the frame ring, so no pending work uses it.
        unsafe { self.device.raw().destroy_query_pool(self.raw, None) };
    }
}

impl Recorder {
    /// Resets one query (outside a rendering).
    pub fn reset_query(&self, pool: &QueryPool, index: u32) {
        // SAFETY: recording, outside a rendering; index in range (the layer checks).
        unsafe { self.device.raw().cmd_reset_query_pool(self.raw, pool.raw, index, 1) };
    }

    /// Begins an occlusion query (after [`Recorder::reset_query`]); `precise` counts
    /// samples exactly (needs the occlusionQueryPrecise feature).
    pub fn begin_query(&self, pool: &QueryPool, index: u32, precise: bool) {
        let flags = if precise { vk::QueryControlFlags::PRECISE } else { vk::QueryControlFlags::empty() };
        // SAFETY: recording; the query was reset and is not active.
        unsafe { self.device.raw().cmd_begin_query(self.raw, pool.raw, index, flags) };
    }

    /// Ends an active query.
    pub fn end_query(&self, pool: &QueryPool, index: u32) {
        // SAFETY: recording; the query is active in this rendering.
        unsafe { self.device.raw().cmd_end_query(self.raw, pool.raw, index) };
    }
}
