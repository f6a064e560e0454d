//! Layout image: chart footprints in distinct colours, dilated into the
//! gutter by `padding` texels (what a baker should do to a real texture).

use crate::error::{AtlasError, Result};
use crate::raster::{conservative_rows, dilate};

/// Renders the layout as RGBA8 (row y = texel row y, i.e. v ∈ [y/N,(y+1)/N)).
pub fn render(corner_uv: &[[[f64; 2]; 3]], face_chart: &[u32], resolution: u32, padding: u32) -> Vec<u8> {
    let n = resolution as usize;
    let mut label = vec![0u32; n * n];
    for (t, &c) in corner_uv.iter().zip(face_chart) {
        if c == u32::MAX {
            continue;
        }
        let p = t.map(|q| [q[0] * n as f64, q[1] * n as f64]);
        conservative_rows(p, n as i64, n as i64, |y, a, b| {
            for x in a..=b {
                label[y as usize * n + x as usize] = c + 1;
            }
        });
    }
    let inside = label.clone();
    dilate(&mut label, n, n, padding);
    let mut img = vec![0u8; n * n * 4];
    for i in 0..n * n {
        if label[i] == 0 {
            continue;
        }
        // Cheap integer hash → saturated colour; gutter texels drawn darker.
        let h = label[i].wrapping_mul(2654435761);
        let rgb = [(h >> 24) as u8 | 0x40, (h >> 16) as u8 | 0x40, (h >> 8) as u8 | 0x40];
        let k = if inside[i] != 0 { 1.0 } else { 0.6 };
        for d in 0..3 {
            img[4 * i + d] = (rgb[d] as f64 * k) as u8;
        }
        img[4 * i + 3] = 255;
    }
    img
}

/// Writes the layout PNG.
pub fn write_png(path: &std::path::Path, rgba: Vec<u8>, resolution: u32) -> Result<()> {
    let img = image::RgbaImage::from_raw(resolution, resolution, rgba)
        .ok_or_else(|| AtlasError::Image("buffer size".into()))?;
    img.save(path).map_err(|e| AtlasError::Image(e.to_string()))
}
