//! Presentation of the framebuffer into a swapchain image.
