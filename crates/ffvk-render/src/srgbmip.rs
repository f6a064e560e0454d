//! Mip-chain generation of an sRGB chain (`textures::SRGB_FORMAT`). The chain's image is
//! UNORM (its bytes move as they are everywhere else), but GL generates sRGB mipmaps as
//! Mesa does: decode, average in linear, encode. A blit does exactly that between sRGB
//! images, so the base level is copied (bytes as they are) into a scratch image created as
//! sRGB, the levels are blitted there, and copied back.

use ffvk_vk::{vk, Device, Frames, Image, ImageDesc, Range, Recorder, Usage, VkResult};
use std::sync::Arc;

use crate::textures::{self, SRGB_FORMAT};

/// Slices (3D) or layers a level's copy covers one call each.
fn slices(image: &Image, level: u32) -> u32 {
    if image.is_3d() {
        image.level_depth(level)
    } else {
        image.desc().layers
    }
}

/// Copies `levels` levels of every layer/slice between `a` (from `a_base`) and `b` (from
/// `b_base`), both already in TransferSrc / TransferDst.
fn copy_levels(rec: &Recorder, a: &Image, a_base: u32, b: &Image, b_base: u32, levels: u32) {
    for l in 0..levels {
        let extent = a.level_extent(a_base + l);
        for s in 0..slices(a, a_base + l) {
            rec.copy_image(a, a_base + l, s, (0, 0), b, b_base + l, s, (0, 0), extent);
        }
    }
}

/// Generates levels `base + 1 ..= last` of `image` (an sRGB-viewable chain) from `base`,
/// averaging decoded texels; the scratch image is retired into `frames`.
pub(crate) fn generate(
    device: &Arc<Device>,
    frames: &mut Frames,
    rec: &Recorder,
    image: &mut Image,
    (base, last): (u32, u32),
    barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
) -> VkResult<()> {
    let last = last.min(image.desc().levels - 1);
    if last <= base {
        return Ok(());
    }
    let levels = last - base + 1;
    let (w, h) = image.level_extent(base);
    let layers = image.desc().layers;
    let desc = ImageDesc {
        format: SRGB_FORMAT,
        width: w,
        height: h,
        levels,
        layers,
        cube: false,
        usage: vk::ImageUsageFlags::TRANSFER_SRC | vk::ImageUsageFlags::TRANSFER_DST,
    };
    let mut scratch = if image.is_3d() {
        Image::new_3d(device, "sRGB mipmap scratch", desc, image.level_depth(base))?
    } else {
        Image::new(device, "sRGB mipmap scratch", desc)?
    };
    let range = |base_level, levels| Range { base_level, levels, base_layer: 0, layers };
    barriers.clear();
    image.transition(range(base, 1), Usage::TransferSrc, barriers);
    scratch.transition(range(0, 1), Usage::TransferDst, barriers);
    rec.barriers(barriers);
    copy_levels(rec, image, base, &scratch, 0, 1);
    textures::generate_mipmaps(rec, &mut scratch, 0, levels - 1, barriers);
    barriers.clear();
    scratch.transition(range(1, levels - 1), Usage::TransferSrc, barriers);
    image.transition(range(base + 1, levels - 1), Usage::TransferDst, barriers);
    rec.barriers(barriers);
    copy_levels(rec, &scratch, 1, image, base + 1, levels - 1);
    frames.retire(scratch);
    Ok(())
}
