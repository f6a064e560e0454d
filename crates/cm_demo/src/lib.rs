//! `cm_demo`: the lecture's dynamic cube-map demo (slides 109–128) on ffvk.
//!
//! The scene ([`scene::draw_frame`]) is written only against [`ffvk::Gl`], so it renders on
//! ffvk and on real GL alike. Runners: [`headless`] (scripted frames, screenshots, the
//! [`contact`] sheet) and, with the `window` feature, `window` (winit + a Vulkan swapchain).
#![warn(missing_docs)]
#![forbid(unsafe_code)]

pub mod atlas;
pub mod cli;
pub mod contact;
pub mod envmap;
pub mod error;
pub mod font;
pub mod headless;
pub mod polycube;
pub mod scene;
pub mod shapes;
pub mod state;
#[cfg(feature = "window")]
pub mod window;

pub use error::DemoError;

/// Animation time between two scripted frames, seconds (scripted runs are deterministic).
pub const TIME_STEP: f32 = 1.0 / 30.0;
