//! Texture images and the transfer commands on them: allocation, uploads, framebuffer
//! copies, GPU mip-chain generation and deferred deletion.

use std::collections::HashMap;
use std::sync::Arc;

use ffvk_gl::texture::TexTarget;
use ffvk_vk::{vk, Device, Frames, Image, ImageDesc, Range, Recorder, Usage, VkResult};

use crate::stream::SlotRings;

/// Colour format of every texture (GL base formats are expanded, see `ffvk_gl::pixels`).
pub const TEXTURE_FORMAT: vk::Format = vk::Format::R8G8B8A8_UNORM;
/// Storage of colour textures whose internal format has more than 8 bits a component
/// (RGBA16, LUMINANCE16, …; `ffvk_gl::wide`): sampled, copied into and read back, and
/// attached as an FBO's colour buffer where the device renders and blends into it
/// ([`wide_attachable`]; else ffvk-gl reports such framebuffer objects unsupported).
pub const WIDE_FORMAT: vk::Format = vk::Format::R16G16B16A16_UNORM;

/// Marks an sRGB chain (GL 2.1's SRGB8, SRGB8_ALPHA8, SLUMINANCE8…) in [`TextureTable::alloc`]:
/// the image is [`TEXTURE_FORMAT`] (uploads, copies, attachments and read-backs move the
/// encoded bytes as they are, as GL 2.1 without FRAMEBUFFER_SRGB does) and sampled through
/// this format's view, so texels decode to linear before filtering. L/LA/A chains are
/// expanded into RGBA as for [`TEXTURE_FORMAT`]: the sRGB view decodes R, G, B and leaves A
/// linear, which is what sRGB luminance-alpha formats say of their alpha.
pub const SRGB_FORMAT: vk::Format = vk::Format::R8G8B8A8_SRGB;

/// Whether the device renders and blends into [`WIDE_FORMAT`] (lavapipe does): 16-bit
/// chains then get colour-attachment usage and framebuffer objects render at 16 bits.
pub fn wide_attachable(device: &Device) -> bool {
    device.format_supports(
        WIDE_FORMAT,
        vk::FormatFeatureFlags::COLOR_ATTACHMENT | vk::FormatFeatureFlags::COLOR_ATTACHMENT_BLEND,
    )
}

/// A chain whose allocation failed: target, level-0 size, depth-stencil format.
type OwedChain = (TexTarget, (u32, u32, u32), Option<vk::Format>);

/// A texture object's Vulkan image.
pub struct TexImage {
    /// The image (full mip chain; 6 layers for cubes).
    pub image: Image,
    /// Kind.
    pub target: TexTarget,
}

/// All texture images by backend id.
#[derive(Default)]
pub struct TextureTable {
    images: HashMap<u64, TexImage>,
    /// Chains whose allocation failed (out of memory), retried on the texture's next use so
    /// the GL object, which believes it has storage, gets it once memory is available.
    failed: HashMap<u64, OwedChain>,
    /// Polycube index images (`R16G16B16A16_UINT`) of 2D textures, by texture id.
    polycube: HashMap<u64, Image>,
}

impl TextureTable {
    /// The image of a texture, if allocated.
    pub fn get_mut(&mut self, id: u64) -> Option<&mut TexImage> {
        self.images.get_mut(&id)
    }

    /// (Re)allocates a texture's chain of level-0 size `size` (width, height, depth: a 3D
    /// texture's is a VK_IMAGE_TYPE_3D image whose levels halve the depth too, any other's
    /// depth is 1); the previous image is retired. `depth_format`: a depth texture's chain,
    /// in that depth-stencil format (sampled through its depth aspect, attachable as an
    /// FBO's depth-stencil buffer at any level); [`WIDE_FORMAT`]: a 16-bit colour chain
    /// (attachable where [`wide_attachable`]); [`SRGB_FORMAT`]: an sRGB chain; None:
    /// [`TEXTURE_FORMAT`].
    pub fn alloc(
        &mut self,
        device: &Arc<Device>,
        frames: &mut Frames,
        id: u64,
        target: TexTarget,
        size: (u32, u32, u32),
        chain_format: Option<vk::Format>,
    ) -> VkResult<()> {
        let three_d = target == TexTarget::Tex3D;
        let depth = if three_d { size.2.max(1) } else { 1 };
        let levels = 32 - size.0.max(size.1).max(depth).max(1).leading_zeros();
        let srgb = chain_format == Some(SRGB_FORMAT);
        let attach = match chain_format {
            None | Some(SRGB_FORMAT) => vk::ImageUsageFlags::COLOR_ATTACHMENT,
            Some(WIDE_FORMAT) if wide_attachable(device) => vk::ImageUsageFlags::COLOR_ATTACHMENT,
            Some(WIDE_FORMAT) => vk::ImageUsageFlags::empty(),
            Some(_) => vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT,
        };
        let desc = ImageDesc {
            format: chain_format.filter(|_| !srgb).unwrap_or(TEXTURE_FORMAT),
            width: size.0.max(1),
            height: size.1.max(1),
            levels,
            layers: if target == TexTarget::CubeMap { 6 } else { 1 },
            cube: target == TexTarget::CubeMap,
            usage: vk::ImageUsageFlags::SAMPLED
                | vk::ImageUsageFlags::TRANSFER_DST
                | vk::ImageUsageFlags::TRANSFER_SRC
                | attach,
        };
        let made = if srgb {
            Image::new_srgb_viewable(device, "sRGB texture", desc, three_d.then_some(depth))
        } else if three_d {
            Image::new_3d(device, "3D texture", desc, depth)
        } else {
            Image::new(device, "texture", desc)
        };
        let image = match made {
            Ok(i) => i,
            Err(e) => {
                // The old chain (wrong size now) goes; the new one is owed.
                if let Some(old) = self.images.remove(&id) {
                    frames.retire(old.image);
                }
                self.failed.insert(id, (target, size, chain_format));
                return Err(e);
            }
        };
        self.failed.remove(&id);
        if let Some(old) = self.images.insert(id, TexImage { image, target }) {
            frames.retire(old.image);
        }
        Ok(())
    }

    /// Retries the allocation of a texture whose chain failed to allocate (no-op otherwise).
    pub fn ensure(&mut self, device: &Arc<Device>, frames: &mut Frames, id: u64) -> VkResult<()> {
        match self.failed.get(&id) {
            Some(&(target, size, fmt)) if !self.images.contains_key(&id) => {
                self.alloc(device, frames, id, target, size, fmt)
            }
            _ => Ok(()),
        }
    }

    /// (Re)allocates a renderbuffer (colour RGBA8 or depth) under its backend id.
    pub fn alloc_renderbuffer(
        &mut self,
        device: &Arc<Device>,
        frames: &mut Frames,
        id: u64,
        size: (u32, u32),
        depth_format: Option<vk::Format>,
    ) -> VkResult<()> {
        let (format, usage) = match depth_format {
            // Transfers: glReadPixels/glCopyPixels of depth and stencil, stencil writes.
            Some(f) => (
                f,
                vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT
                    | vk::ImageUsageFlags::TRANSFER_SRC
                    | vk::ImageUsageFlags::TRANSFER_DST,
            ),
            None => (
                TEXTURE_FORMAT,
                vk::ImageUsageFlags::COLOR_ATTACHMENT
                    | vk::ImageUsageFlags::TRANSFER_SRC
                    | vk::ImageUsageFlags::TRANSFER_DST,
            ),
        };
        let desc =
            ImageDesc { format, width: size.0.max(1), height: size.1.max(1), levels: 1, layers: 1, cube: false, usage };
        let image = Image::new(device, "renderbuffer", desc)?;
        if let Some(old) = self.images.insert(id, TexImage { image, target: TexTarget::Tex2D }) {
            frames.retire(old.image);
        }
        Ok(())
    }

    /// Two distinct images at once (copies between textures).
    pub fn pair_mut(&mut self, a: u64, b: u64) -> Option<(&mut TexImage, &mut TexImage)> {
        match self.images.get_disjoint_mut([&a, &b]) {
            [Some(x), Some(y)] => Some((x, y)),
            _ => None,
        }
    }

    /// The polycube index image of texture `id`, if it has one.
    pub fn polycube_index(&mut self, id: u64) -> Option<&mut Image> {
        self.polycube.get_mut(&id)
    }

    /// Replaces texture `id`'s polycube index with `size` texels of `data` (8 bytes each).
    #[allow(clippy::too_many_arguments)]
    pub fn polycube_upload(
        &mut self,
        device: &Arc<Device>,
        frames: &mut Frames,
        rings: &mut SlotRings,
        rec: &Recorder,
        id: u64,
        size: (u32, u32),
        data: &[u8],
    ) -> VkResult<()> {
        let desc = ImageDesc {
            format: vk::Format::R16G16B16A16_UINT,
            width: size.0,
            height: size.1,
            levels: 1,
            layers: 1,
            cube: false,
            usage: vk::ImageUsageFlags::SAMPLED | vk::ImageUsageFlags::TRANSFER_DST,
        };
        let mut image = Image::new(device, "polycube index", desc)?;
        let at = rings.staging.push(device, frames, data, 16)?;
        let mut barriers = Vec::new();
        image.transition(Range::one(0, 0), Usage::TransferDst, &mut barriers);
        rec.barriers(&barriers);
        rec.copy_buffer_to_image(rings.staging.buffer(), at, &image, 0, 0, (0, 0), size);
        if let Some(old) = self.polycube.insert(id, image) {
            frames.retire(old);
        }
        Ok(())
    }

    /// Frees a deleted texture once in-flight work is done with it.
    pub fn delete(&mut self, frames: &mut Frames, id: u64) {
        self.failed.remove(&id);
        if let Some(old) = self.polycube.remove(&id) {
            frames.retire(old);
        }
        if let Some(old) = self.images.remove(&id) {
            frames.retire(old.image);
        }
    }

    /// Number of live texture images (for leak tests).
    pub(crate) fn len(&self) -> usize {
        self.images.len()
    }
}

/// Records an upload of tightly packed RGBA8 texels (RGBA16, 8 bytes a texel, for a
/// 16-bit level) into one level region.
#[allow(clippy::too_many_arguments)]
pub fn upload(
    device: &Arc<Device>,
    frames: &mut Frames,
    rings: &mut SlotRings,
    rec: &Recorder,
    tex: &mut TexImage,
    face: u32,
    level: u32,
    offset: (u32, u32),
    size: (u32, u32),
    data: &[u8],
) -> VkResult<()> {
    let (lw, lh) = tex.image.level_extent(level);
    // `face` is the layer, or a 3D texture's z slice.
    let layers = tex.image.desc().layers.max(tex.image.level_depth(level));
    if level >= tex.image.desc().levels || offset.0 + size.0 > lw || offset.1 + size.1 > lh || face >= layers {
        log::warn!("ffvk: upload outside the texture's chain ignored");
        return Ok(());
    }
    if tex.image.has_depth() {
        // A depth chain's upload is f32 depth values, written into the depth aspect in the
        // layout of its format.
        let bytes = depth_words(tex.image.desc().format, data);
        let at = rings.staging.push(device, frames, &bytes, 16)?;
        let mut barriers = Vec::new();
        tex.image.transition(Range::one(level, face), Usage::TransferDst, &mut barriers);
        rec.barriers(&barriers);
        let (buf, o) = (rings.staging.buffer(), (offset.0 as i32, offset.1 as i32));
        rec.copy_buffer_to_image_aspect(buf, at, &tex.image, vk::ImageAspectFlags::DEPTH, level, face, o, size);
        return Ok(());
    }
    // ffvk-gl sends 8 bytes a texel for a 16-bit level and 4 for any other; a chain of the
    // other width (a level whose format differs from the chain's) gets them converted.
    let texels = size.0 as usize * size.1 as usize;
    let converted = match (tex.image.desc().format == WIDE_FORMAT, data.len() == texels * 8) {
        (true, false) => Some(data.iter().flat_map(|&v| (u16::from(v) * 257).to_le_bytes()).collect::<Vec<u8>>()),
        (false, true) => Some(
            data.chunks_exact(2)
                .map(|c| ((u32::from(u16::from_le_bytes([c[0], c[1]])) * 255 + 32767) / 65535) as u8)
                .collect(),
        ),
        _ => None,
    };
    let at = rings.staging.push(device, frames, converted.as_deref().unwrap_or(data), 16)?;
    let mut barriers = Vec::new();
    tex.image.transition(Range::one(level, face), Usage::TransferDst, &mut barriers);
    rec.barriers(&barriers);
    let buf = rings.staging.buffer();
    rec.copy_buffer_to_image(buf, at, &tex.image, level, face, (offset.0 as i32, offset.1 as i32), size);
    Ok(())
}

/// Records an upload of stencil indices (one byte a texel, tightly packed) into one level
/// region of a depth-stencil chain's stencil aspect (`Cmd::StencilUpload`); a chain without
/// one takes nothing.
#[allow(clippy::too_many_arguments)]
pub fn upload_stencil(
    device: &Arc<Device>,
    frames: &mut Frames,
    rings: &mut SlotRings,
    rec: &Recorder,
    tex: &mut TexImage,
    (face, level): (u32, u32),
    offset: (u32, u32),
    size: (u32, u32),
    data: &[u8],
) -> VkResult<()> {
    let (lw, lh) = tex.image.level_extent(level);
    let fits = level < tex.image.desc().levels
        && offset.0 + size.0 <= lw
        && offset.1 + size.1 <= lh
        && face < tex.image.desc().layers
        && data.len() >= size.0 as usize * size.1 as usize;
    if !tex.image.has_stencil() || !fits {
        log::warn!("ffvk: stencil upload outside a depth-stencil chain ignored");
        return Ok(());
    }
    let at = rings.staging.push(device, frames, data, 16)?;
    let mut barriers = Vec::new();
    tex.image.transition(Range::one(level, face), Usage::TransferDst, &mut barriers);
    rec.barriers(&barriers);
    let (buf, o) = (rings.staging.buffer(), (offset.0 as i32, offset.1 as i32));
    rec.copy_buffer_to_image_aspect(buf, at, &tex.image, vk::ImageAspectFlags::STENCIL, level, face, o, size);
    Ok(())
}

/// f32 depth values (little-endian) as the buffer words a copy into `format`'s depth
/// aspect reads: floats for D32_SFLOAT(_S8_UINT), 16-bit for D16, X8_D24 otherwise.
pub fn depth_words(format: vk::Format, data: &[u8]) -> Vec<u8> {
    let values = data.chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]).clamp(0.0, 1.0));
    match format {
        vk::Format::D32_SFLOAT | vk::Format::D32_SFLOAT_S8_UINT => data.to_vec(),
        vk::Format::D16_UNORM => values.flat_map(|d| ((d * 65535.0).round() as u16).to_le_bytes()).collect(),
        _ => values.flat_map(|d| ((f64::from(d) * 16_777_215.0).round() as u32).to_le_bytes()).collect(),
    }
}

/// Records a GPU mip-chain generation (linear blits, level by level, all faces).
pub fn generate_mipmaps(
    rec: &Recorder,
    image: &mut Image,
    base: u32,
    last: u32,
    barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
) {
    let layers = image.desc().layers;
    let last = last.min(image.desc().levels - 1);
    for level in base + 1..=last {
        barriers.clear();
        let all = |l| Range { base_level: l, levels: 1, base_layer: 0, layers };
        image.transition(all(level - 1), Usage::TransferSrc, barriers);
        image.transition(all(level), Usage::TransferDst, barriers);
        rec.barriers(barriers);
        rec.blit_level(image, level - 1, level, 0, layers);
    }
}
