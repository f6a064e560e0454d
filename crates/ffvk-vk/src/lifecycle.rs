//! One process-wide lock around creating and destroying instances and devices.
//!
//! Vulkan allows these calls on different instances from different threads at once, but
//! the Khronos validation layer 1.3.239 crashed here once (SIGSEGV inside
//! `libVkLayer_khronos_validation.so`, in a test thread that created and destroyed
//! contexts while the other test thread did the same; not reproduced in 48 runs since).
//! The layer keeps process-global state across instances, so ffvk never enters it from two
//! lifecycles at once. The calls are rare and slow anyway: serialising them costs nothing
//! measurable.

use std::sync::{Mutex, MutexGuard};

static LOCK: Mutex<()> = Mutex::new(());

/// Held across one vkCreate/vkDestroy of an instance or device (and what is created with
/// it). A panic while held cannot leave the `()` inconsistent, so poisoning is ignored.
pub(crate) fn guard() -> MutexGuard<'static, ()> {
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}
