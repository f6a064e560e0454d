//! The thin Vulkan layer under ffvk: the only crate with `unsafe`.
//!
//! Every Vulkan object has exactly one owner that destroys it on drop (RAII); objects
//! still referenced by in-flight work are retired through [`Frames::retire`]. Image
//! layouts are tracked per subresource ([`Image::transition`]), never guessed.
#![warn(unsafe_op_in_unsafe_fn, missing_docs)]

mod commands;
mod device;
mod error;
mod fence;
mod host;
mod instance;
mod lifecycle;
mod pipeline;
mod query;
mod resource;
pub mod swapchain;

pub use ash::vk;
pub use commands::{DescriptorWrite, Frames, Load, Recorder, SubmitSync, MAX_PUSH_WRITES};
pub use device::{Caps, Device, DeviceChoice, Faults};
pub use error::{VkError, VkResult};
pub use fence::{Fence, Timeline};
pub use host::{AlignedHostMemory, HostMemory};
pub use instance::{message_echo, set_message_echo, Instance, InstanceOptions, Message, MessageLog, Severity};
pub use pipeline::{
    Blend, GraphicsDesc, Pipeline, PipelineCache, PipelineLayout, Sampler, SamplerDesc, ShaderModule, StencilFace,
    VertexAttribute,
};
pub use query::QueryPool;
pub use resource::{Buffer, Image, ImageDesc, Range, Usage, ViewKey};

/// Tells the C allocator (glibc) to keep freed memory in the process instead of returning
/// it to the kernel at once: no heap trimming below 256 MiB, blocks up to 32 MiB from the
/// heap rather than fresh mappings. lavapipe's worker threads allocate and free large
/// vertex buffers per draw; with glibc's defaults each time meant an madvise/munmap and the
/// page faults and page zeroing of touching fresh memory again (measured on a replay of
/// xscreensaver's superquadrics: 1.8 s of 3 s CPU in the kernel, 0.2 s with this).
/// Process-wide: for ffvk's own programs (ffvk-replay, the bench), not for libraries.
pub fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        extern "C" {
            fn mallopt(param: std::ffi::c_int, value: std::ffi::c_int) -> std::ffi::c_int;
        }
        const M_TRIM_THRESHOLD: std::ffi::c_int = -1;
        const M_MMAP_THRESHOLD: std::ffi::c_int = -3;
        // SAFETY: mallopt only sets allocator tuning parameters; these values are in range
        // (the mmap threshold's maximum on 64-bit is 32 MiB).
        unsafe {
            mallopt(M_TRIM_THRESHOLD, 256 << 20);
            mallopt(M_MMAP_THRESHOLD, 32 << 20);
        }
    }
}
