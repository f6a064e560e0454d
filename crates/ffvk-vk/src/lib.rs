//! The thin Vulkan layer under ffvk: the only crate with `unsafe`.
//!
//! Every Vulkan object has exactly one owner that destroys it on drop (RAII); objects
//! still referenced by in-flight work are retired through [`Frames::retire`]. Image
//! layouts are tracked per subresource ([`Image::transition`]), never guessed.
#![warn(unsafe_op_in_unsafe_fn, missing_docs)]

mod commands;
mod device;
mod error;
mod instance;
mod pipeline;
mod resource;
pub mod swapchain;

pub use ash::vk;
pub use commands::{DescriptorWrite, Frames, Load, Recorder, SubmitSync};
pub use device::{Caps, Device, DeviceChoice, Faults};
pub use error::{VkError, VkResult};
pub use instance::{message_echo, set_message_echo, Instance, InstanceOptions, Message, MessageLog, Severity};
pub use pipeline::{
    Blend, GraphicsDesc, Pipeline, PipelineCache, PipelineLayout, Sampler, SamplerDesc, ShaderModule, VertexAttribute,
};
pub use resource::{Buffer, Image, ImageDesc, Range, Usage, ViewKey};
