//! Snapshots of the current draw framebuffer, written as glretrace does:
//! upright RGB PNGs named PREFIX + call number (10 digits) + `.png`.

use std::path::PathBuf;

use ffvk_gl::{consts as gl, Gl};

use crate::dispatch::GlState;

/// Default value of each pack parameter (GL 2.1 table 4.5).
fn pack_default(pname: u32) -> i32 {
    if pname == gl::PACK_ALIGNMENT {
        4
    } else {
        0
    }
}

/// File name of the snapshot after call `no`.
pub fn file_name(prefix: &str, no: u32) -> PathBuf {
    PathBuf::from(format!("{prefix}{no:010}.png"))
}

/// Reads the bound draw framebuffer (an FBO at its colour attachment's size,
/// else the default framebuffer of `default` size) as an upright RGB image.
///
/// The program's pack state is reset around the read and restored after, so
/// neither the image nor the replay is disturbed (glretrace does the same).
pub fn capture(g: &mut dyn Gl, st: &GlState, default: (u32, u32)) -> Result<image::RgbImage, ffvk::SnapshotError> {
    let (w, h) = match st.fbo_size() {
        Some((w, h)) if w > 0 && h > 0 => (w as u32, h as u32),
        _ => default,
    };
    for &pname in st.pack_store.keys() {
        g.pixel_store_i(pname, pack_default(pname));
    }
    let rgba = ffvk::snapshot(g, w, h);
    for (&pname, &v) in &st.pack_store {
        g.pixel_store_i(pname, v);
    }
    Ok(image::DynamicImage::ImageRgba8(rgba?).into_rgb8())
}
