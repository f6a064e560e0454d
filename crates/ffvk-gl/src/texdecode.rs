//! CPU decoders of the block-compressed texture formats ffvk accepts (S3TC DXT1/3/5 and
//! unsigned RGTC1/2): 4×4 blocks into RGBA8 texels, the arithmetic of Mesa's decoders
//! (integer interpolation, bit-replicated 5/6-bit expansion), so the images match llvmpipe.

/// A block-compressed format: how its blocks decode.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BlockFormat {
    /// DXT1 without alpha (index 3 of the 3-colour mode is opaque black).
    Dxt1Rgb,
    /// DXT1 with 1-bit alpha (index 3 of the 3-colour mode is transparent black).
    Dxt1Rgba,
    /// DXT3: explicit 4-bit alpha.
    Dxt3,
    /// DXT5: interpolated alpha.
    Dxt5,
    /// RGTC1, unsigned red.
    Red,
    /// RGTC2, unsigned red and green.
    Rg,
}

impl BlockFormat {
    /// Its GL internal format.
    pub const fn gl(self) -> crate::GLenum {
        use crate::compressed as c;
        match self {
            Self::Dxt1Rgb => c::COMPRESSED_RGB_S3TC_DXT1,
            Self::Dxt1Rgba => c::COMPRESSED_RGBA_S3TC_DXT1,
            Self::Dxt3 => c::COMPRESSED_RGBA_S3TC_DXT3,
            Self::Dxt5 => c::COMPRESSED_RGBA_S3TC_DXT5,
            Self::Red => c::COMPRESSED_RED_RGTC1,
            Self::Rg => c::COMPRESSED_RG_RGTC2,
        }
    }

    /// Bytes of one 4×4 block.
    pub const fn block_bytes(self) -> usize {
        match self {
            Self::Dxt1Rgb | Self::Dxt1Rgba | Self::Red => 8,
            Self::Dxt3 | Self::Dxt5 | Self::Rg => 16,
        }
    }

    /// Bytes of a `w`×`h` image (whole blocks, GL's imageSize).
    pub const fn image_bytes(self, w: usize, h: usize) -> usize {
        w.div_ceil(4) * h.div_ceil(4) * self.block_bytes()
    }
}

fn expand565(c: u16) -> [u32; 3] {
    let (r, g, b) = (u32::from(c >> 11), u32::from((c >> 5) & 0x3f), u32::from(c & 0x1f));
    [(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)]
}

/// The 16 RGBA texels of a DXT colour block (`four` forces the 4-colour mode, as DXT3/5).
fn color_block(b: &[u8], four: bool, alpha_hole: bool) -> [[u8; 4]; 16] {
    let (c0, c1) = (u16::from_le_bytes([b[0], b[1]]), u16::from_le_bytes([b[2], b[3]]));
    let (e0, e1) = (expand565(c0), expand565(c1));
    let mix = |f: fn(u32, u32) -> u32| [0, 1, 2].map(|k| f(e0[k], e1[k]) as u8);
    let opaque = |c: [u8; 3]| [c[0], c[1], c[2], 255];
    let palette = if four || c0 > c1 {
        [
            opaque(mix(|a, _| a)),
            opaque(mix(|_, b| b)),
            opaque(mix(|a, b| (2 * a + b) / 3)),
            opaque(mix(|a, b| (a + 2 * b) / 3)),
        ]
    } else {
        [
            opaque(mix(|a, _| a)),
            opaque(mix(|_, b| b)),
            opaque(mix(|a, b| (a + b) / 2)),
            [0, 0, 0, if alpha_hole { 0 } else { 255 }],
        ]
    };
    let bits = u32::from_le_bytes([b[4], b[5], b[6], b[7]]);
    std::array::from_fn(|i| palette[((bits >> (2 * i)) & 3) as usize])
}

/// The 16 values of an interpolated 8-bit channel block (DXT5 alpha, RGTC).
fn channel_block(b: &[u8]) -> [u8; 16] {
    let (a0, a1) = (u32::from(b[0]), u32::from(b[1]));
    let bits = b[2..8].iter().rev().fold(0u64, |acc, &x| (acc << 8) | u64::from(x));
    std::array::from_fn(|i| {
        let code = ((bits >> (3 * i)) & 7) as u32;
        (match code {
            0 => a0,
            1 => a1,
            _ if a0 > a1 => (a0 * (8 - code) + a1 * (code - 1)) / 7,
            6 => 0,
            7 => 255,
            _ => (a0 * (6 - code) + a1 * (code - 1)) / 5,
        }) as u8
    })
}

/// The 16 RGBA texels of one block, row-major from the block's first row.
fn block(f: BlockFormat, b: &[u8]) -> [[u8; 4]; 16] {
    match f {
        BlockFormat::Dxt1Rgb => color_block(b, false, false),
        BlockFormat::Dxt1Rgba => color_block(b, false, true),
        BlockFormat::Dxt3 => {
            let mut t = color_block(&b[8..], true, false);
            let bits = u64::from_le_bytes(b[..8].try_into().unwrap_or_default());
            for (i, px) in t.iter_mut().enumerate() {
                px[3] = ((bits >> (4 * i)) & 0xf) as u8 * 17;
            }
            t
        }
        BlockFormat::Dxt5 => {
            let mut t = color_block(&b[8..], true, false);
            for (px, a) in t.iter_mut().zip(channel_block(b)) {
                px[3] = a;
            }
            t
        }
        BlockFormat::Red => channel_block(b).map(|r| [r, 0, 0, 255]),
        BlockFormat::Rg => {
            let (r, g) = (channel_block(b), channel_block(&b[8..]));
            std::array::from_fn(|i| [r[i], g[i], 0, 255])
        }
    }
}

/// Decodes a `w`×`h` image of whole blocks into RGBA8 texels, rows from the first.
/// `data` holds at least [`BlockFormat::image_bytes`] bytes (the caller checked).
pub fn decode(f: BlockFormat, w: usize, h: usize, data: &[u8]) -> Vec<u8> {
    let mut out = vec![0u8; w * h * 4];
    let (bw, bb) = (w.div_ceil(4), f.block_bytes());
    for by in 0..h.div_ceil(4) {
        for bx in 0..bw {
            let at = (by * bw + bx) * bb;
            let Some(src) = data.get(at..at + bb) else { return out };
            for (i, px) in block(f, src).iter().enumerate() {
                let (x, y) = (bx * 4 + i % 4, by * 4 + i / 4);
                if x < w && y < h {
                    out[(y * w + x) * 4..][..4].copy_from_slice(px);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dxt1_three_colour_mode_has_a_hole() {
        // c0 = pure blue (0x001f) < c1 = pure red (0xf800): 3-colour mode.
        let mut b = [0x1f, 0x00, 0x00, 0xf8, 0, 0, 0, 0];
        b[4] = 0b1110_0100; // texels 0..3: indices 0, 1, 2, 3
        let t = block(BlockFormat::Dxt1Rgba, &b);
        assert_eq!(t[0], [0, 0, 255, 255]);
        assert_eq!(t[1], [255, 0, 0, 255]);
        assert_eq!(t[2], [127, 0, 127, 255]);
        assert_eq!(t[3], [0, 0, 0, 0]);
        assert_eq!(block(BlockFormat::Dxt1Rgb, &b)[3], [0, 0, 0, 255]);
    }

    #[test]
    fn interpolated_channel_both_modes() {
        // a0 > a1: code 2 = (6*a0 + a1)/7.
        let b = [210, 70, 0b0000_0010, 0, 0, 0, 0, 0];
        assert_eq!(channel_block(&b)[0], 190);
        // a0 <= a1: codes 6 and 7 are 0 and 255.
        let b = [70, 210, 0b0011_1110, 0, 0, 0, 0, 0];
        assert_eq!(channel_block(&b)[..2], [0, 255]);
    }
}
