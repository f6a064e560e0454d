//! Texture images from files (PNG, JPEG) through the `image` crate.
//!
//! Every colour type is converted to 8-bit RGBA (grey → R=G=B, missing alpha → 1; 16-bit
//! and float channels are rounded to 8 bits). Rows are returned bottom-first, ready for
//! glTexImage2D (GL's first row is the bottom one); memory is bounded: a forged header
//! cannot make the decoder allocate more than [`MAX_DECODE_BYTES`].

use std::path::Path;

use ffvk_gl::{consts as gl, Gl};

/// Largest decoded image accepted (bytes of RGBA8).
pub const MAX_DECODE_BYTES: u64 = 256 << 20;

/// Why a texture file could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    /// Opening or reading failed.
    #[error("cannot read {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The cause.
        source: std::io::Error,
    },
    /// Not a supported image, or truncated/corrupt, or over the size limit.
    #[error("cannot decode {path}: {source}")]
    Decode {
        /// The file.
        path: String,
        /// The cause.
        source: image::ImageError,
    },
}

/// A decoded image: size and RGBA8 rows, bottom row first.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TexelImage {
    /// Width.
    pub width: u32,
    /// Height.
    pub height: u32,
    /// RGBA8 texels, bottom row first.
    pub rgba: Vec<u8>,
}

/// Loads a PNG or JPEG file as RGBA8, bottom row first.
pub fn load(path: &Path) -> Result<TexelImage, FileError> {
    let name = path.display().to_string();
    let reader = image::ImageReader::open(path).map_err(|source| FileError::Io { path: name.clone(), source })?;
    let mut reader = reader.with_guessed_format().map_err(|source| FileError::Io { path: name.clone(), source })?;
    let mut limits = image::Limits::default();
    limits.max_alloc = Some(MAX_DECODE_BYTES);
    limits.max_image_width = Some(ffvk_gl::texture::MAX_TEXTURE_SIZE as u32);
    limits.max_image_height = Some(ffvk_gl::texture::MAX_TEXTURE_SIZE as u32);
    reader.limits(limits);
    let img = reader.decode().map_err(|source| FileError::Decode { path: name, source })?;
    let mut rgba = img.to_rgba8();
    image::imageops::flip_vertical_in_place(&mut rgba);
    Ok(TexelImage { width: rgba.width(), height: rgba.height(), rgba: rgba.into_raw() })
}

/// glTexImage2D of a file's image into `target` `level` as RGBA (unpack alignment 4 fits
/// RGBA8 rows).
pub fn tex_image_2d_from_file<G: Gl + ?Sized>(
    g: &mut G,
    target: u32,
    level: i32,
    path: &Path,
) -> Result<(), FileError> {
    let t = load(path)?;
    g.tex_image_2d(
        target,
        level,
        gl::RGBA as i32,
        t.width as i32,
        t.height as i32,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&t.rgba),
    );
    Ok(())
}
