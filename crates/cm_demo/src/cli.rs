//! Command-line interface.

use std::path::PathBuf;

use clap::{Parser, ValueEnum};

/// The lecture's dynamic cube-map demo on ffvk (slides 109–128).
///
/// Keys: s shape, space reflection/normal map, c clamp/repeat, m texture matrix ×(−1,−1,−1),
/// a/z LOD bias ±0.5, f min filter, e environment, t atlas texturing, b atlas checker/normals,
/// y polycube texturing, p screenshot, arrows orbit, Esc quits.
#[derive(Parser, Debug, Clone)]
#[command(name = "cm_demo", version, about, long_about = None)]
pub struct Args {
    /// Render off-screen (no window) and exit after the frames.
    #[arg(long)]
    pub headless: bool,
    /// Framebuffer (window) size, WxH.
    #[arg(long, default_value = "800x600", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Frames to render (headless: at least one more than the number of keys; windowed:
    /// the run ends after them, 0 = run until Esc).
    #[arg(long)]
    pub frames: Option<u32>,
    /// Scripted key presses, whitespace separated, one per frame
    /// (s space c m a z f e t b p left right up down).
    #[arg(long, default_value = "")]
    pub keys: String,
    /// Write the last frame as PNG.
    #[arg(long)]
    pub screenshot: Option<PathBuf>,
    /// Write a labelled grid of every mode as PNG (each cell of --size).
    #[arg(long)]
    pub contact_sheet: Option<PathBuf>,
    /// Write the environment-map comparison as PNG: cube, sphere and dual-paraboloid map of
    /// the same environment, from the start view and from the side (each cell of --size).
    #[arg(long)]
    pub envmap_sheet: Option<PathBuf>,
    /// Write the texture representations side by side as PNG: per shape (torus, teapot,
    /// --mesh) one row of atlas, cube map and polycube with its cubes (each cell of --size).
    #[arg(long)]
    pub polycube_sheet: Option<PathBuf>,
    /// A Wavefront OBJ file to use as an extra reflective shape.
    #[arg(long)]
    pub mesh: Option<PathBuf>,
    /// A folder with posx.png negx.png posy.png negy.png posz.png negz.png (static cube map).
    #[arg(long)]
    pub cubemap: Option<PathBuf>,
    /// Start in atlas mode (`t`): the shape textured through its ffvk-atlas UVs.
    #[arg(long)]
    pub atlas: bool,
    /// Start in polycube mode (`y`): the shape textured through ffvk's PolyCube-Maps
    /// texture inside its polycube's wireframe (an ffvk extension: `--reference` ignores it).
    #[arg(long)]
    pub polycube: bool,
    /// Edge of the dynamic cube map's faces (default min(512, width, height)).
    #[arg(long)]
    pub cube_size: Option<u32>,
    /// Force the Vulkan validation layer on (default: on in debug builds).
    #[arg(long, conflicts_with = "no_validation")]
    pub validation: bool,
    /// Force the Vulkan validation layer off.
    #[arg(long)]
    pub no_validation: bool,
    /// Swapchain present mode.
    #[arg(long, value_enum, default_value_t = PresentMode::Fifo)]
    pub present_mode: PresentMode,
    /// Render the headless frames with real OpenGL (Mesa llvmpipe through ffvk-ref)
    /// instead of ffvk, to compare (development aid).
    #[arg(long)]
    pub reference: bool,
}

/// Swapchain present mode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PresentMode {
    /// Vsync.
    Fifo,
    /// No vsync (falls back to MAILBOX, then FIFO).
    Immediate,
}

impl Args {
    /// The validation choice: `Some` when forced by a flag, `None` for the build default.
    pub fn validation_override(&self) -> Option<bool> {
        if self.validation {
            Some(true)
        } else if self.no_validation {
            Some(false)
        } else {
            None
        }
    }

    /// Edge of the dynamic cube map: never larger than the framebuffer, because the faces
    /// are rendered into it and copied out (glCopyTexImage2D).
    pub fn cube_size(&self) -> u32 {
        let (w, h) = self.size;
        self.cube_size.unwrap_or(512).min(w).min(h).max(1)
    }
}

/// Parses `WxH`.
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(|| format!("size {s:?} is not WxH (e.g. 800x600)"))?;
    let parse = |v: &str| v.trim().parse::<u32>().map_err(|e| format!("size {s:?}: {e}"));
    let (w, h) = (parse(w)?, parse(h)?);
    if w == 0 || h == 0 || w > 8192 || h > 8192 {
        return Err(format!("size {s:?} must be between 1x1 and 8192x8192"));
    }
    Ok((w, h))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes() {
        assert_eq!(parse_size("800x600"), Ok((800, 600)));
        assert!(parse_size("800").is_err());
        assert!(parse_size("0x5").is_err());
        assert!(parse_size("ax5").is_err());
    }
}
