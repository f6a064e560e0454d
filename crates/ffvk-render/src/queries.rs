//! GL occlusion queries on Vulkan occlusion queries.
//!
//! A Vulkan query begun inside a rendering must end in it, and none may span command
//! buffers, while a GL query spans any number of draws, renderings and submissions. So
//! while a GL query is active, every rendering (segment) gets a Vulkan query slot of its
//! own, reset before the rendering begins and begun/ended inside it; the GL result is the
//! sum of the query's slots. Counting is precise where the device offers it
//! (`occlusionQueryPrecise`), as llvmpipe counts samples exactly.

use std::collections::HashMap;

use ffvk_gl::queries::QueryCmd;
use ffvk_vk::{QueryPool, Recorder};

use crate::{RenderError, Renderer};

/// Queries per pool.
const POOL: u32 = 256;

/// The occlusion-query slots and which GL query owns them.
#[derive(Default)]
pub(crate) struct Queries {
    pools: Vec<QueryPool>,
    /// Slots no GL query owns (indexes over all pools).
    free: Vec<u32>,
    /// GL query name → its slots, in recording order.
    owned: HashMap<u32, Vec<u32>>,
    /// The GL query counting now.
    active: Option<u32>,
}

impl Queries {
    fn release(&mut self, id: u32) {
        if let Some(slots) = self.owned.remove(&id) {
            self.free.extend(slots);
        }
    }

    /// Stops counting renderings for the active GL query (none gets a slot) until
    /// [`Self::resume_counting`] with what this returns.
    pub(crate) fn pause_counting(&mut self) -> Option<u32> {
        self.active.take()
    }

    /// Counts renderings for `active` again (what [`Self::pause_counting`] returned).
    pub(crate) fn resume_counting(&mut self, active: Option<u32>) {
        self.active = active;
    }

    fn slot(&self, slot: u32) -> Option<(&QueryPool, u32)> {
        self.pools.get((slot / POOL) as usize).map(|p| (p, slot % POOL))
    }
}

impl Renderer {
    /// Executes a query event (outside a rendering).
    pub(crate) fn query_cmd(&mut self, q: QueryCmd) {
        let qs = &mut self.queries;
        match q {
            QueryCmd::Begin(id) => {
                qs.release(id);
                qs.owned.insert(id, Vec::new());
                qs.active = Some(id);
            }
            QueryCmd::End(id) => {
                if qs.active == Some(id) {
                    qs.active = None;
                }
            }
            QueryCmd::Pause => qs.active = None,
            QueryCmd::Resume(id) => qs.active = qs.owned.contains_key(&id).then_some(id),
            QueryCmd::Delete(id) => {
                qs.release(id);
                if qs.active == Some(id) {
                    qs.active = None;
                }
            }
        }
    }

    /// Before a rendering begins: while a GL query is active, a fresh slot for it, reset.
    pub(crate) fn query_slot_for_rendering(&mut self, rec: &Recorder) -> Result<Option<u32>, RenderError> {
        let Some(id) = self.queries.active else { return Ok(None) };
        let qs = &mut self.queries;
        let slot = match qs.free.pop() {
            Some(s) => s,
            None => {
                let base = qs.pools.len() as u32 * POOL;
                qs.pools.push(QueryPool::occlusion(&self.device, POOL)?);
                qs.free.extend((base + 1..base + POOL).rev());
                base
            }
        };
        qs.owned.entry(id).or_default().push(slot);
        if let Some((pool, i)) = qs.slot(slot) {
            rec.reset_query(pool, i);
        }
        Ok(Some(slot))
    }

    /// Begins (`begin`) or ends the rendering's query slot.
    pub(crate) fn query_in_rendering(&self, rec: &Recorder, slot: Option<u32>, begin: bool) {
        let Some((pool, i)) = slot.and_then(|s| self.queries.slot(s)) else { return };
        if begin {
            rec.begin_query(pool, i, self.device.caps().precise_occlusion);
        } else {
            rec.end_query(pool, i);
        }
    }

    /// The samples GL query `id` counted (after `finish` when `wait`); None while any of
    /// its slots is not available.
    pub(crate) fn query_sum(&self, id: u32, wait: bool) -> Result<Option<u64>, RenderError> {
        let mut sum = 0u64;
        for &s in self.queries.owned.get(&id).map_or(&[][..], |v| v.as_slice()) {
            let Some((pool, i)) = self.queries.slot(s) else { continue };
            match pool.result(i, wait)? {
                Some(v) => sum = sum.saturating_add(v),
                None => return Ok(None),
            }
        }
        Ok(Some(sum))
    }
}
