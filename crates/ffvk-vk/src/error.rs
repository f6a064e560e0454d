//! Errors of the Vulkan layer: closed, and each says what to install or fix.

use ash::vk;

/// Everything that can go wrong below the GL layer.
#[derive(Debug, thiserror::Error)]
pub enum VkError {
    /// libvulkan.so could not be loaded.
    #[error("no Vulkan loader found ({0}); install the Debian packages libvulkan1 mesa-vulkan-drivers")]
    NoLoader(String),
    /// No physical device matched the request.
    #[error("no suitable Vulkan device ({0}); for lavapipe install mesa-vulkan-drivers")]
    NoDevice(String),
    /// Validation was requested but the Khronos layer is not installed.
    #[error("VK_LAYER_KHRONOS_validation is not installed; install the Debian package vulkan-validationlayers")]
    NoValidationLayer,
    /// A required device extension or feature is missing.
    #[error("the Vulkan device lacks {0}")]
    MissingFeature(&'static str),
    /// Device memory could not be allocated.
    #[error("out of device memory while allocating {what}: {detail}")]
    OutOfMemory {
        /// What was being allocated.
        what: String,
        /// Allocator message.
        detail: String,
    },
    /// The device was lost (driver crash, or simulated by fault injection).
    #[error("Vulkan device lost")]
    DeviceLost,
    /// Any other failing Vulkan call.
    #[error("{call} failed: {result:?}")]
    Call {
        /// The entry point.
        call: &'static str,
        /// What it returned.
        result: vk::Result,
    },
    /// A request the wrapper refuses (bad size, format without support, ...).
    #[error("invalid request: {0}")]
    Invalid(String),
}

/// Result of the Vulkan layer.
pub type VkResult<T> = Result<T, VkError>;

/// Maps a failing `vk::Result` of `call` into a [`VkError`].
pub(crate) fn check(call: &'static str) -> impl Fn(vk::Result) -> VkError {
    move |result| match result {
        vk::Result::ERROR_DEVICE_LOST => VkError::DeviceLost,
        vk::Result::ERROR_OUT_OF_DEVICE_MEMORY | vk::Result::ERROR_OUT_OF_HOST_MEMORY => {
            VkError::OutOfMemory { what: call.to_string(), detail: format!("{result:?}") }
        }
        result => VkError::Call { call, result },
    }
}
