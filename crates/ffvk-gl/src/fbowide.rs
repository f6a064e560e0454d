//! Framebuffer objects whose colour buffer is a texture stored at 16 bits a component
//! (`wide.rs`: RGBA16, RGB16, RGBA12, RGB12, the 16- and 12-bit LUMINANCE,
//! LUMINANCE_ALPHA and ALPHA formats, R16, RG16): rendered, blended and cleared
//! at 16 bits by the backend (`Backend::wide_color_attachments`), read back at 16 bits by
//! glReadPixels (LUMINANCE and pixel transfers included), glCopyPixels, glBlitFramebuffer
//! (`blit.rs`) and the transferred glCopyTex* path.
//!
//! The chain keeps GL's expanded texels (`pixels.rs`: RGB's alpha 1, ALPHA's colour 0, R
//! and RG's missing channels 0 and alpha 1, LUMINANCE as (L, L, L, 1), INTENSITY as
//! (I, I, I, I)), which sampling, copies (llvmpipe's copies out of such buffers give those
//! texels) and glGetTexImage rely on; rendering keeps them so: draws write only the
//! channels the base format has ([`GlContext::wide_write_mask`]), the fragment shader
//! replicates red where the texels do ([`GlContext::wide_replicate`]), clears write the
//! expanded colour ([`expanded`]). INTENSITY levels (whose texels keep I in alpha,
//! where blending must read the fragment's alpha) and the 10/10/10/2 formats (llvmpipe
//! rounds them at 10 bits) stay FRAMEBUFFER_UNSUPPORTED, as GL allows.

use crate::cmd::{ChainStorage, RenderTarget};
use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::pixels::BaseFormat;
use crate::texture::image_target;
use crate::GLenum;

/// Channels (RGBA) a draw into a chain of `base` writes: those the base format has, and
/// for LUMINANCE(_ALPHA) the replicas of red their texels keep (the fragment shader
/// writes them, `DrawState::replicate_red`); None for INTENSITY, rendered at 16 bits
/// nowhere (its texels keep I in alpha too, which blending must not read as the
/// fragment's alpha).
fn kept_channels(base: BaseFormat) -> Option<[bool; 4]> {
    match base {
        BaseFormat::Rgba | BaseFormat::LuminanceAlpha => Some([true; 4]),
        BaseFormat::Rgb | BaseFormat::Luminance => Some([true, true, true, false]),
        BaseFormat::Alpha => Some([false, false, false, true]),
        BaseFormat::Red => Some([true, false, false, false]),
        BaseFormat::Rg => Some([true, true, false, false]),
        BaseFormat::Intensity => None,
    }
}

/// Whether a chain of `base` keeps red in green and blue too (LUMINANCE(_ALPHA) texels).
fn replicates_red(base: BaseFormat) -> bool {
    matches!(base, BaseFormat::Luminance | BaseFormat::LuminanceAlpha)
}

/// A colour as the chain of `base` stores it (the channels it lacks at their expanded
/// values): what a full clear or a blit writes, so either leaves GL's texels.
pub(crate) fn expanded(base: BaseFormat, [r, g, b, a]: [f32; 4]) -> [f32; 4] {
    match base {
        BaseFormat::Rgb => [r, g, b, 1.0],
        BaseFormat::Alpha => [0.0, 0.0, 0.0, a],
        BaseFormat::Red => [r, 0.0, 0.0, 1.0],
        BaseFormat::Rg => [r, g, 0.0, 1.0],
        BaseFormat::Luminance => [r, r, r, 1.0],
        BaseFormat::LuminanceAlpha => [r, r, r, a],
        BaseFormat::Intensity | BaseFormat::Rgba => [r, g, b, a],
    }
}

/// A 16-bit colour attachment: backend id, face, level, size and the level's format.
#[derive(Clone, Copy)]
struct WideAttachment {
    id: u64,
    face: u32,
    level: u32,
    size: (u32, u32),
    base: BaseFormat,
    internal: i32,
}

impl<B: Backend> GlContext<B> {
    /// Whether a level of `internal` and `base`, stored at 16 bits a component, renders
    /// as llvmpipe renders into it (see the module comment).
    pub(crate) fn wide_attachable(&self, internal: i32, base: BaseFormat) -> bool {
        let packed = matches!(internal as GLenum, gl::RGB10_A2 | gl::RGB10);
        self.backend.wide_color_attachments() && !packed && kept_channels(base).is_some()
    }

    /// The 16-bit colour attachment draws into framebuffer object `name` write (`read`:
    /// reads read), if it is one.
    fn wide_attachment_of(&self, name: u32, read: bool) -> Option<WideAttachment> {
        if name == 0 || self.capture.is_some() {
            return None;
        }
        let f = self.fbo.fbos.get(&name).copied().flatten()?;
        let a = if read { f.read_color() } else { f.draw_color() }?;
        let (_, face) = image_target(a.target)?;
        let obj = self.textures.objects.get(&a.texture)?;
        if obj.chain_storage() != ChainStorage::Rgba16 {
            return None;
        }
        let l = obj.level(face, a.level as usize)?;
        let (face, level, size) = (face as u32, a.level as u32, (l.width, l.height));
        Some(WideAttachment { id: obj.id, face, level, size, base: l.base, internal: l.internal })
    }

    /// Whether the read framebuffer's colour buffer is a 16-bit texture level.
    pub(crate) fn wide_read(&self) -> bool {
        self.wide_attachment_of(self.fbo.read_bound, true).is_some()
    }

    /// The base format of the draw framebuffer's 16-bit colour attachment, if it has one.
    pub(crate) fn wide_draw_base(&self) -> Option<BaseFormat> {
        self.wide_attachment_of(self.fbo.bound, false).map(|a| a.base)
    }

    /// GL_RED_BITS…ALPHA_BITS of the draw framebuffer's 16-bit colour attachment (its
    /// internal format's sizes, as llvmpipe reports them), if it has one.
    pub(crate) fn wide_color_bits(&self) -> Option<[i32; 4]> {
        let a = self.wide_attachment_of(self.fbo.bound, false)?;
        let [r, g, b, alpha, ..] = crate::wide::sizes(a.internal)?;
        Some([r, g, b, alpha])
    }

    /// `DrawState::replicate_red` of draws into the draw framebuffer: whether its colour
    /// attachment is a 16-bit LUMINANCE(_ALPHA) level.
    pub(crate) fn wide_replicate(&self) -> bool {
        self.wide_draw_base().is_some_and(replicates_red)
    }

    /// The channels of GL colour mask `mask` a draw into the draw framebuffer's 16-bit
    /// colour attachment writes: those its base format keeps, a LUMINANCE's replicas
    /// with its red (`mask` elsewhere).
    pub(crate) fn wide_write_mask(&self, mask: [bool; 4]) -> [bool; 4] {
        let Some(base) = self.wide_draw_base() else { return mask };
        let [r, g, b, a] = if replicates_red(base) { [mask[0], mask[0], mask[0], mask[3]] } else { mask };
        let kept = kept_channels(base).unwrap_or([true; 4]);
        [r && kept[0], g && kept[1], b && kept[2], a && kept[3]]
    }

    /// `src` (inside the read framebuffer) of the read framebuffer's 16-bit colour
    /// attachment, as 16-bit RGBA texels of its base format (glReadPixels' RGBA of it:
    /// missing colour channels 0, missing alpha 1), rows bottom-first; None when the read
    /// framebuffer has no such attachment or the read failed (recorded).
    pub(crate) fn read_wide_rect(&mut self, src: [i32; 4]) -> Option<(Vec<[u16; 4]>, i32)> {
        let (mut px, a) = self.read_wide_stored(src)?;
        px.iter_mut().for_each(|t| *t = crate::getteximage::texel(a.base, &t[..], u16::MAX));
        Some((px, a.internal))
    }

    /// `src` of the read framebuffer's 16-bit colour attachment as stored (GL's expanded
    /// texels, what copies and blits out of it carry), rows bottom-first, with the
    /// attachment; None as [`Self::read_wide_rect`].
    fn read_wide_stored(&mut self, src: [i32; 4]) -> Option<(Vec<[u16; 4]>, WideAttachment)> {
        let a = self.wide_attachment_of(self.fbo.read_bound, true)?;
        if !matches!(self.read_target(), RenderTarget::Fbo { color: Some(_), .. }) || self.lost {
            return None;
        }
        self.sync_read_target();
        let read = self.backend.read_texture(&mut self.list, a.id, a.level, a.face, a.size);
        self.list.reset();
        let px = match read {
            Ok(Some(px)) if px.len() == a.size.0 as usize * a.size.1 as usize * crate::wide::TEXEL_BYTES => px,
            Ok(_) => return None,
            Err(e) => {
                self.backend_result(Err(e));
                return None;
            }
        };
        let [x, y, w, h] = src.map(|v| v.max(0) as usize);
        let stride = a.size.0 as usize;
        let mut out = Vec::with_capacity(w * h);
        for row in y..y + h {
            for col in x..x + w {
                let at = (row * stride + col) * crate::wide::TEXEL_BYTES;
                let c = &px[at..at + crate::wide::TEXEL_BYTES];
                out.push([0, 1, 2, 3].map(|i| u16::from_le_bytes([c[2 * i], c[2 * i + 1]])));
            }
        }
        Some((out, a))
    }

    /// `src` of the read framebuffer's 16-bit colour attachment as stored (see
    /// [`Self::read_wide_stored`]); None without one.
    pub(crate) fn read_wide_texels(&mut self, src: [i32; 4]) -> Option<Vec<[u16; 4]>> {
        self.read_wide_stored(src).map(|(px, _)| px)
    }

    /// The draw framebuffer's 16-bit colour attachment as (texture id, face, level, base
    /// format), the level a blit into it uploads to; None without one.
    pub(crate) fn wide_draw_image(&self) -> Option<(u64, u32, u32, BaseFormat)> {
        self.wide_attachment_of(self.fbo.bound, false).map(|a| (a.id, a.face, a.level, a.base))
    }
}

/// glReadPixels of `rect` (its size already checked and allocatable) from the read
/// framebuffer's 16-bit colour attachment, converted from the 16 bits as llvmpipe converts
/// (`wide::pack`, glGetTexImage's conversions; through floats where a pixel transfer or a
/// LUMINANCE(_ALPHA) sum applies, `wide::pack_floats`); None where the read framebuffer
/// has no such attachment or the read failed, and where the imaging subset applies: that
/// reads the 8-bit values (reported).
pub(crate) fn read_pixels<B: Backend>(
    ctx: &mut GlContext<B>,
    rect: [i32; 4],
    format: GLenum,
    ty: GLenum,
) -> Option<Vec<u8>> {
    let a = ctx.wide_attachment_of(ctx.fbo.read_bound, true)?;
    let (internal, base) = (a.internal, a.base);
    if crate::imaging::pipeline::active(ctx) {
        ctx.report(format_args!(
            "glReadPixels: the imaging subset reads a 16-bit colour buffer's values rounded to 8 bits"
        ));
        return None;
    }
    let (w, h) = (rect[2].max(0) as usize, rect[3].max(0) as usize);
    let p = ctx.textures.pack;
    let l = crate::pack::PackLayout {
        alignment: p.alignment,
        row_length: p.row_length,
        skip_rows: p.skip_rows,
        skip_pixels: p.skip_pixels,
        image_height: 0,
        skip_images: 0,
    };
    // The caller's buffer as the 8-bit path sizes it (whole rows), at least what is packed.
    let packed = crate::pack::image_bytes(&l, w, h, 1, format, ty)?;
    let bytes = crate::pixels::image_size(&p, w, h, format, ty).unwrap_or(packed).max(packed);
    let mut texels = crate::alloc::try_with_capacity(w * h, crate::alloc::MAX_CLIENT_BYTES)?;
    texels.resize(w * h, [0u16; 4]);
    if let Some(((dx, dy), src)) = crate::texcopy::clip(ctx.read_size(), rect) {
        let (px, _) = ctx.read_wide_rect(src)?;
        let sw = src[2] as usize;
        for (i, t) in px.into_iter().enumerate() {
            texels[(i / sw + dy as usize) * w + i % sw + dx as usize] = t;
        }
    }
    let mut out = crate::alloc::try_zeroed(bytes)?;
    let transfer = ctx.raster.pixel.color_transfer();
    let luminance = matches!(format, gl::LUMINANCE | gl::LUMINANCE_ALPHA);
    // Mesa sums R + G + B for a luminance read only from an RGB-like buffer; a
    // LUMINANCE(_ALPHA), ALPHA or RED buffer's luminance is its red (its L).
    let sums = luminance && matches!(base, BaseFormat::Rgba | BaseFormat::Rgb | BaseFormat::Rg);
    if transfer.is_none() && !sums {
        // A luminance read of a buffer without the sum converts as integers, as RED and
        // (R, A) as RG would.
        let (format, texels) = match format {
            gl::LUMINANCE => (gl::RED, texels),
            gl::LUMINANCE_ALPHA => (crate::pixels::RG, texels.into_iter().map(|[r, _, _, a]| [r, a, 0, 0]).collect()),
            f => (f, texels),
        };
        return crate::wide::pack(&mut out, &l, (w, h, 1), format, ty, &texels, internal).then_some(out);
    }
    // Mesa's read path with transfer operations or a luminance sum: RGBA floats, the
    // transfer, packed from floats. Found by comparison with llvmpipe: a summed luminance
    // read is clamped and converted as the format conversion converts (1.0 wraps at
    // UNSIGNED_INT); other reads with a transfer keep FLOAT unclamped and saturate.
    let mut colors = crate::alloc::try_with_capacity(w * h, crate::alloc::MAX_CLIENT_BYTES)?;
    colors.extend(texels.iter().map(|t| {
        let c = t.map(crate::wide::to_float);
        let c = transfer.as_ref().map_or(c, |t| t.apply(c));
        let c = if ty == gl::FLOAT && !sums { c } else { c.map(|v| v.clamp(0.0, 1.0)) };
        // Without the sum, luminance is the (transferred) red alone.
        if luminance && !sums {
            [c[0], 0.0, 0.0, c[3]]
        } else {
            c
        }
    }));
    crate::wide::pack_floats(&mut out, &l, (w, h), format, ty, &colors, !sums).then_some(out)
}
