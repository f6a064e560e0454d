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

/// Why no snapshot was taken (the replay goes on).
#[derive(Debug)]
pub enum Skip {
    /// Between glBegin and glEnd, where GL allows no readback.
    InsideBeginEnd,
    /// The bound framebuffer is not complete (the status GL gives).
    Incomplete(u32),
    /// The readback failed.
    Read(ffvk::SnapshotError),
}

impl std::fmt::Display for Skip {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Skip::InsideBeginEnd => f.write_str("inside glBegin/glEnd"),
            Skip::Incomplete(status) => write!(f, "the bound framebuffer is incomplete (status 0x{status:04X})"),
            Skip::Read(e) => e.fmt(f),
        }
    }
}

/// Reads the bound draw framebuffer (an FBO at its colour attachment's size,
/// else the default framebuffer of `default` size) as an upright RGB image.
///
/// The program's state is left as the trace has it: its pack state is reset
/// around the read and restored after (glretrace does the same), and its
/// pending GL error is taken out first and kept in `st.saved_error` for the
/// trace's next glGetError, while any error the snapshot itself causes is
/// dropped. Where GL allows no readback (inside glBegin/glEnd, an incomplete
/// framebuffer) nothing is read.
pub fn capture(g: &mut dyn Gl, st: &mut GlState, default: (u32, u32)) -> Result<image::RgbImage, Skip> {
    if st.in_begin {
        // Not even glGetError is allowed here.
        return Err(Skip::InsideBeginEnd);
    }
    let pending = g.get_error();
    // GL records only the first error: an older saved one wins.
    if st.saved_error == gl::NO_ERROR {
        st.saved_error = pending;
    }
    let result = read(g, st, default);
    let _ = g.get_error();
    result
}

fn read(g: &mut dyn Gl, st: &GlState, default: (u32, u32)) -> Result<image::RgbImage, Skip> {
    let status = g.check_framebuffer_status(gl::FRAMEBUFFER);
    if status != gl::FRAMEBUFFER_COMPLETE {
        return Err(Skip::Incomplete(status));
    }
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
    Ok(image::DynamicImage::ImageRgba8(rgba.map_err(Skip::Read)?).into_rgb8())
}
