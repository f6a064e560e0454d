//! Transfer commands between renderings: texture allocation and uploads, framebuffer
//! copies (and their elision into render-to-texture), mip generation, DrawPixels.

use ffvk_gl::cmd::{ChainStorage, Cmd, RenderTarget};
use ffvk_vk::{vk, Range, Recorder, Usage};

use crate::exec::{rect, ELIDE_DEPTH};
use crate::{textures, RenderError, Renderer};

impl Renderer {
    /// The format of depth textures' chains: a depth-stencil format the device samples and
    /// attaches, linearly filtered where one is (else the render target's, filtered nearest).
    fn depth_texture_format(&self) -> vk::Format {
        let need = vk::FormatFeatureFlags::DEPTH_STENCIL_ATTACHMENT
            | vk::FormatFeatureFlags::SAMPLED_IMAGE
            | vk::FormatFeatureFlags::TRANSFER_SRC
            | vk::FormatFeatureFlags::TRANSFER_DST;
        let linear = need | vk::FormatFeatureFlags::SAMPLED_IMAGE_FILTER_LINEAR;
        let candidates = [self.target.depth_format(), vk::Format::D24_UNORM_S8_UINT, vk::Format::D32_SFLOAT_S8_UINT];
        candidates
            .into_iter()
            .find(|&f| self.device.format_supports(f, linear))
            .or_else(|| candidates.into_iter().find(|&f| self.device.format_supports(f, need)))
            .unwrap_or(self.target.depth_format())
    }

    /// The format of DEPTH_COMPONENT32(F) textures and renderbuffers: D32_SFLOAT where the
    /// device samples it, attaches it and copies it, and filters it linearly if it filters
    /// the other depth chains so (lavapipe filters no depth format); None keeps them in
    /// the 24-bit formats.
    pub(crate) fn depth32_format(&self) -> Option<vk::Format> {
        let need = vk::FormatFeatureFlags::DEPTH_STENCIL_ATTACHMENT
            | vk::FormatFeatureFlags::SAMPLED_IMAGE
            | vk::FormatFeatureFlags::TRANSFER_SRC
            | vk::FormatFeatureFlags::TRANSFER_DST;
        let linear = |f| self.device.format_supports(f, vk::FormatFeatureFlags::SAMPLED_IMAGE_FILTER_LINEAR);
        let d32 = vk::Format::D32_SFLOAT;
        let ok = self.device.format_supports(d32, need) && (linear(d32) || !linear(self.depth_texture_format()));
        ok.then_some(d32)
    }

    /// D32_SFLOAT_S8_UINT where the device renders into, samples and copies it (and filters
    /// it linearly if it filters the 24-bit formats): DEPTH32F_STENCIL8's storage.
    pub(crate) fn depth32_stencil_format(&self) -> Option<vk::Format> {
        let need = vk::FormatFeatureFlags::DEPTH_STENCIL_ATTACHMENT
            | vk::FormatFeatureFlags::SAMPLED_IMAGE
            | vk::FormatFeatureFlags::TRANSFER_SRC
            | vk::FormatFeatureFlags::TRANSFER_DST;
        let linear = |f| self.device.format_supports(f, vk::FormatFeatureFlags::SAMPLED_IMAGE_FILTER_LINEAR);
        let f = vk::Format::D32_SFLOAT_S8_UINT;
        let ok = self.device.format_supports(f, need) && (linear(f) || !linear(self.depth_texture_format()));
        ok.then_some(f)
    }

    pub(crate) fn transfer(&mut self, rec: &Recorder, cmd: &Cmd) -> Result<(), RenderError> {
        let slot = self.frames.slot();
        match cmd {
            Cmd::TexAlloc { id, target, size, depth, storage } => {
                let fmt = match storage {
                    ChainStorage::DepthStencil => Some(self.depth_texture_format()),
                    ChainStorage::Depth32 => Some(self.depth32_format().unwrap_or(self.depth_texture_format())),
                    ChainStorage::Depth32Stencil => {
                        Some(self.depth32_stencil_format().unwrap_or(self.depth_texture_format()))
                    }
                    ChainStorage::Rgba16 => Some(textures::WIDE_FORMAT),
                    ChainStorage::Srgb8 => Some(textures::SRGB_FORMAT),
                    ChainStorage::Rgba8 => None,
                };
                self.textures.alloc(&self.device, &mut self.frames, *id, *target, (size.0, size.1, *depth), fmt)?;
            }
            Cmd::TexUpload { id, face, level, offset, size, data } => {
                self.textures.ensure(&self.device, &mut self.frames, *id)?;
                if let Some(tex) = self.textures.get_mut(*id) {
                    let rings = &mut self.rings[slot];
                    textures::upload(
                        &self.device,
                        &mut self.frames,
                        rings,
                        rec,
                        tex,
                        *face,
                        *level,
                        *offset,
                        *size,
                        data,
                    )?;
                }
            }
            Cmd::StencilUpload { id, face, level, offset, size, data } => {
                self.textures.ensure(&self.device, &mut self.frames, *id)?;
                if let Some(tex) = self.textures.get_mut(*id) {
                    let rings = &mut self.rings[slot];
                    let (dev, frames) = (&self.device, &mut self.frames);
                    textures::upload_stencil(dev, frames, rings, rec, tex, (*face, *level), *offset, *size, data)?;
                }
            }
            Cmd::CopyTex { id, face, level, offset, src, .. } => {
                self.textures.ensure(&self.device, &mut self.frames, *id)?;
                self.copy_tex(rec, *id, *face, *level, *offset, *src)?
            }
            Cmd::SetTarget(t) => self.current = *t,
            Cmd::DefaultBuffers(b) => self.select_buffers(*b)?,
            Cmd::RenderbufferAlloc { id, size, depth, stencil, depth32 } => {
                // A depth-only renderbuffer gets a stencil-less image: its depth-only clears
                // are plain fills (on a combined image they must keep every stencil value, a
                // read-modify-write in lavapipe), with the same 24-bit depth; a 32-bit one
                // (DEPTH_COMPONENT32(F), DEPTH32F_STENCIL8) 32-bit float depth where the
                // device has it.
                let fmt = depth.then(|| match (*stencil, *depth32) {
                    (true, true) => self.depth32_stencil_format().unwrap_or(self.target.depth_format()),
                    (true, false) => self.target.depth_format(),
                    (false, true) => self.depth32_format().unwrap_or(self.target.depth_only_format()),
                    (false, false) => self.target.depth_only_format(),
                });
                self.textures.alloc_renderbuffer(&self.device, &mut self.frames, *id, *size, fmt)?;
            }
            Cmd::GenerateMipmap { id, base, last, decode_srgb } => {
                self.textures.ensure(&self.device, &mut self.frames, *id)?;
                if let Some(tex) = self.textures.get_mut(*id) {
                    let b = &mut self.scratch_barriers;
                    if *decode_srgb && tex.image.is_srgb_viewable() {
                        crate::srgbmip::generate(
                            &self.device,
                            &mut self.frames,
                            rec,
                            &mut tex.image,
                            (*base, *last),
                            b,
                        )?;
                    } else {
                        textures::generate_mipmaps(rec, &mut tex.image, *base, *last, b);
                    }
                }
            }
            Cmd::DeleteTexture { id } => self.textures.delete(&mut self.frames, *id),
            Cmd::PolycubeIndex { id, size, data } => {
                let rings = &mut self.rings[slot];
                self.textures.polycube_upload(&self.device, &mut self.frames, rings, rec, *id, *size, data)?;
            }
            Cmd::DrawPixels { x, y, w, h, data } => {
                self.each_drawn(|r| r.draw_pixels(rec, (*x, *y), (*w, *h), data))?
            }
            Cmd::WriteDepthStencil { aspect, x, y, w, h, data } => {
                self.write_depth_stencil(rec, *aspect, (*x, *y), (*w, *h), data)?
            }
            // GL_RETURN writes every drawn buffer; the other operations read one.
            Cmd::Accum { op: op @ ffvk_gl::accum::AccumCmd::Return(_), scissor, color_mask } => {
                self.each_drawn(|r| r.accum(rec, *op, *scissor, *color_mask))?
            }
            Cmd::Accum { op, scissor, color_mask } => self.accum(rec, *op, *scissor, *color_mask)?,
            Cmd::Query(q) => self.query_cmd(*q),
            Cmd::Clear { .. } | Cmd::Draw { .. } | Cmd::DrawList { .. } => {}
        }
        Ok(())
    }

    /// Copy elision: a segment on the default framebuffer or a framebuffer object whose
    /// result is only ever read by the CopyTex right after it (copying the region at the
    /// origin onto a whole texture level), before a full colour+depth clear, is rendered
    /// straight into that level and the copy dropped — the slides' `glCopyTexImage2D` per
    /// cube face becomes render-to-face. Returns the index after the elided copy, or None
    /// when the pattern does not apply.
    pub(crate) fn render_into_copy_target(
        &mut self,
        rec: &Recorder,
        cmds: &[Cmd],
        start: usize,
        end: usize,
        vbase: u64,
    ) -> Result<Option<usize>, RenderError> {
        let original = self.current;
        // A copy from another (read) drawable reads what this segment did not draw.
        if self.reads_elsewhere() {
            return Ok(None);
        }
        let Some((source, has_depth)) = self.elidable_source() else { return Ok(None) };
        // Only allocations of the copy's own texture may sit between the segment and the copy.
        let mut j = end;
        while matches!(cmds.get(j), Some(Cmd::TexAlloc { .. })) {
            j += 1;
        }
        let Some(&Cmd::CopyTex { id, face, level, offset: (0, 0), src: [0, 0, w, h], .. }) = cmds.get(j) else {
            return Ok(None);
        };
        if cmds[end..j].iter().any(|c| !matches!(c, Cmd::TexAlloc { id: a, .. } if *a == id)) {
            return Ok(None);
        }
        let overwritten = matches!(
            cmds.get(j + 1),
            Some(Cmd::Clear {
                color: Some(_),
                depth: Some(_),
                scissor: None,
                color_mask: [true, true, true, true],
                ..
            })
        );
        // Every draw must stay inside the copied region (its viewport and scissor), and the
        // stencil buffer stay out of it (the substitute depth image has none of its values).
        let inside = cmds[start..end].iter().all(|c| match c {
            Cmd::Clear { stencil: Some(_), .. } => false,
            Cmd::Draw { state, .. } | Cmd::DrawList { state, .. } if state.raster.stencil.is_some() => false,
            Cmd::Draw { state, .. } | Cmd::DrawList { state, .. } => {
                let [x, y, vw, vh] = state.viewport;
                let scissored =
                    state.scissor.is_some_and(|[sx, sy, sw, sh]| sx >= 0 && sy >= 0 && sx + sw <= w && sy + sh <= h);
                (x >= 0 && y >= 0 && x + vw <= w && y + vh <= h) || scissored
            }
            _ => true,
        });
        // The segment must begin by clearing the copied region (colour, and depth where the
        // source has it): its draws then start from the same values in the texture level as
        // in the source. Without that clear they would start from the level's old texels and
        // the substitute depth image's stale values (a texture upload between the glClear and
        // the draws ends the clear's rendering, for one).
        let covers =
            |s: Option<[i32; 4]>| s.is_none_or(|[sx, sy, sw, sh]| sx <= 0 && sy <= 0 && sx + sw >= w && sy + sh >= h);
        let (mut color_cleared, mut depth_cleared) = (false, !has_depth);
        for c in cmds[start..end].iter().take_while(|c| matches!(c, Cmd::Clear { .. })) {
            if let Cmd::Clear { color, depth, scissor, color_mask, .. } = c {
                if covers(*scissor) {
                    color_cleared |= color.is_some() && color_mask.iter().all(|&m| m);
                    depth_cleared |= depth.is_some();
                }
            }
        }
        let cleared = color_cleared && depth_cleared;
        if !overwritten || !inside || !cleared || w <= 0 || h <= 0 {
            return Ok(None);
        }
        for c in &cmds[end..j] {
            self.transfer(rec, c)?;
        }
        let Some(tex) = self.textures.get_mut(id) else { return Ok(None) };
        // A 3D texture's slice is no 2D attachment: its copy stays a copy; so does a copy
        // into a 16-bit chain (the elision renders into R8G8B8A8 levels only).
        let mismatch = level >= tex.image.desc().levels
            || tex.image.level_extent(level) != (w as u32, h as u32)
            || tex.image.desc().format != textures::TEXTURE_FORMAT;
        // Rendering into the source itself is no copy to elide.
        if mismatch || tex.image.is_3d() || source == Some(id) {
            return Ok(None);
        }
        let size = (w as u32, h as u32);
        if has_depth && self.elide_depth != Some(size) {
            let fmt = Some(self.target.depth_format());
            self.textures.alloc_renderbuffer(&self.device, &mut self.frames, ELIDE_DEPTH, size, fmt)?;
            self.elide_depth = Some(size);
        }
        self.current = RenderTarget::Fbo {
            color: Some((id, face, level, size)),
            color_rb: None,
            depth: has_depth.then_some((ELIDE_DEPTH, size)),
            depth_level: 0,
            depth_layer: 0,
            // The stencil aspect is attached only to be cleared with the depth (see
            // `render_segment_with`): no draw here uses it (`inside`) and nothing reads it.
            aspects: [has_depth, has_depth],
        };
        let r = self.render_segment(rec, &cmds[start..end], vbase);
        self.current = original;
        r?;
        self.stats.elided_copies += 1;
        Ok(Some(j + 1))
    }

    /// Whether the current target's rendering can move into a copy's texture level: the id
    /// of its colour image (None: the window's) and whether it has a depth buffer. A
    /// framebuffer object qualifies when its colour image has the textures' format and its
    /// depth buffer, if any, the substitute depth image's (depth tests give the same results).
    fn elidable_source(&mut self) -> Option<(Option<u64>, bool)> {
        let (color, depth) = match self.current {
            // Front-buffer drawing or reading keeps its copies.
            RenderTarget::Default if self.target.back_only() => return Some((None, true)),
            RenderTarget::Fbo { color: Some((id, ..)), color_rb: None, depth, aspects, .. } => {
                (id, depth.filter(|_| aspects[0]))
            }
            RenderTarget::Fbo { color: None, color_rb: Some((id, _)), depth, aspects, .. } => {
                (id, depth.filter(|_| aspects[0]))
            }
            _ => return None,
        };
        let format = |t: &mut textures::TextureTable, id| t.get_mut(id).map(|t| t.image.desc().format);
        if format(&mut self.textures, color)? != textures::TEXTURE_FORMAT {
            return None;
        }
        let has_depth = match depth {
            // The stencil-less format has the same depth bits.
            Some((d, _)) => {
                let f = format(&mut self.textures, d)?;
                f == self.target.depth_format() || f == self.target.depth_only_format()
            }
            None => false,
        };
        // A depth buffer in another format (a depth texture's) keeps the copy.
        if depth.is_some() && !has_depth {
            return None;
        }
        Some((Some(color), has_depth))
    }

    /// The colour image reads come from (`draw`: the one this pass draws into; they differ
    /// on the default framebuffer only, front vs back): (image, level, layer) of the
    /// current target.
    pub(crate) fn read_source<'a>(
        target: &'a mut crate::Target,
        textures: &'a mut textures::TextureTable,
        current: RenderTarget,
        exclude: Option<u64>,
        other: Option<u64>,
        draw: bool,
    ) -> Option<(&'a mut ffvk_vk::Image, u32, u32, Option<&'a mut ffvk_vk::Image>)> {
        let (sid, level, layer) = match current {
            RenderTarget::Default => {
                let dst = other.and_then(|o| textures.get_mut(o)).map(|t| &mut t.image);
                let img = if draw { target.drawn() } else { target.read() };
                return Some((img, 0, 0, dst));
            }
            RenderTarget::Fbo { color: Some((id, face, level, _)), .. } => (id, level, face),
            RenderTarget::Fbo { color_rb: Some((id, _)), .. } => (id, 0, 0),
            RenderTarget::Fbo { .. } | RenderTarget::LayeredCube { .. } | RenderTarget::Paraboloid { .. } => {
                return None
            }
        };
        if exclude == Some(sid) {
            log::warn!("ffvk: copying a texture into itself is not supported");
            return None;
        }
        match other {
            Some(o) => {
                let (a, b) = textures.pair_mut(sid, o)?;
                Some((&mut a.image, level, layer, Some(&mut b.image)))
            }
            None => textures.get_mut(sid).map(|t| (&mut t.image, level, layer, None)),
        }
    }

    #[allow(clippy::too_many_arguments)]
    pub(crate) fn copy_tex(
        &mut self,
        rec: &Recorder,
        id: u64,
        face: u32,
        level: u32,
        offset: (u32, u32),
        src: [i32; 4],
    ) -> Result<(), RenderError> {
        let Some((from, slevel, slayer, Some(dst))) = Self::read_source(
            crate::drawables::read_target(&mut self.target, &mut self.drawables),
            &mut self.textures,
            self.current,
            Some(id),
            Some(id),
            false,
        ) else {
            return Ok(());
        };
        let (lw, lh) = dst.level_extent(level);
        let w = (src[2] as u32).min(lw.saturating_sub(offset.0));
        let h = (src[3] as u32).min(lh.saturating_sub(offset.1));
        // ffvk-gl copies into depth images on the CPU (`shadow.rs`): a colour copy never lands there.
        let outside = level >= dst.desc().levels || face >= dst.desc().layers.max(dst.level_depth(level));
        if outside || w == 0 || h == 0 || dst.has_depth() || from.has_depth() {
            return Ok(());
        }
        let b = &mut self.scratch_barriers;
        b.clear();
        from.transition(Range::one(slevel, slayer), Usage::TransferSrc, b);
        dst.transition(Range::one(level, face), Usage::TransferDst, b);
        rec.barriers(b);
        let at = (offset.0 as i32, offset.1 as i32);
        if from.desc().format == dst.desc().format {
            rec.copy_image(from, slevel, slayer, (src[0], src[1]), dst, level, face, at, (w, h));
        } else if dst.is_3d() && !from.is_3d() {
            // A converting copy into a slice of a 3D texture: blitted into a 2D image of the
            // texture's format, then copied into the slice. (lavapipe's blit places a 2D
            // source's rectangle at the destination's array layer, which is 0 for a 3D
            // image, whatever its z offset.)
            let fmt = dst.desc().format;
            let fits = |i: &ffvk_vk::Image| {
                let d = i.desc();
                d.format == fmt && d.width >= w && d.height >= h
            };
            if !self.slice_scratch.as_ref().is_some_and(fits) {
                let (sw, sh) = self.slice_scratch.as_ref().map_or((0, 0), |i| (i.desc().width, i.desc().height));
                let desc = ffvk_vk::ImageDesc {
                    format: fmt,
                    width: w.max(sw),
                    height: h.max(sh),
                    levels: 1,
                    layers: 1,
                    cube: false,
                    usage: vk::ImageUsageFlags::TRANSFER_SRC | vk::ImageUsageFlags::TRANSFER_DST,
                };
                let made = ffvk_vk::Image::new(&self.device, "3D slice copy", desc)?;
                if let Some(old) = self.slice_scratch.replace(made) {
                    self.frames.retire(old);
                }
            }
            let Some(tmp) = self.slice_scratch.as_mut() else { return Ok(()) };
            b.clear();
            tmp.transition(Range::one(0, 0), Usage::TransferDst, b);
            rec.barriers(b);
            rec.blit_image(from, slevel, slayer, (src[0], src[1]), tmp, 0, 0, (0, 0), (w, h));
            b.clear();
            tmp.transition(Range::one(0, 0), Usage::TransferSrc, b);
            rec.barriers(b);
            rec.copy_image(tmp, 0, 0, (0, 0), dst, level, face, at, (w, h));
        } else {
            // A window's BGRA framebuffer into an RGBA texture, or into a 16-bit chain: a copy
            // would move the bytes as they are; the blit converts (same size, so no filtering;
            // 8-bit unorm → 16-bit is exact).
            rec.blit_image(from, slevel, slayer, (src[0], src[1]), dst, level, face, at, (w, h));
        }
        Ok(())
    }

    pub(crate) fn draw_pixels(
        &mut self,
        rec: &Recorder,
        (x, y): (i32, i32),
        (w, h): (u32, u32),
        data: &[u8],
    ) -> Result<(), RenderError> {
        // Into the current target's colour image: the window's, or a framebuffer object's
        // colour attachment (ffvk-gl sends no direct copy while a capture is the target).
        let (size, format) =
            match Self::read_source(&mut self.target, &mut self.textures, self.current, None, None, true) {
                Some((img, level, _, _)) => (img.level_extent(level), img.desc().format),
                None => return Ok(()),
            };
        let r = rect(x, y, w as i32, h as i32, size);
        if r.extent.width == 0 || r.extent.height == 0 {
            return Ok(());
        }
        let (dx, dy) = ((r.offset.x - x) as usize, (r.offset.y - y) as usize);
        let mut clipped = Vec::with_capacity((r.extent.width * r.extent.height * 4) as usize);
        for row in 0..r.extent.height as usize {
            let start = ((row + dy) * w as usize + dx) * 4;
            clipped.extend_from_slice(&data[start..start + r.extent.width as usize * 4]);
        }
        // GL's RGBA into the image's order (a window's framebuffer may be BGRA); into a
        // 16-bit image widened exactly (×257: glBlitFramebuffer's 8-bit values; ffvk-gl
        // draws glDrawPixels into such images through the fragment path).
        crate::target::swap_red_blue(format, &mut clipped);
        if format == textures::WIDE_FORMAT {
            clipped = clipped.iter().flat_map(|&v| (u16::from(v) * 257).to_le_bytes()).collect();
        }
        let slot = self.frames.slot();
        let at = self.rings[slot].staging.push(&self.device, &mut self.frames, &clipped, 16)?;
        let buf = self.rings[slot].staging.buffer();
        let Some((img, level, layer, _)) =
            Self::read_source(&mut self.target, &mut self.textures, self.current, None, None, true)
        else {
            return Ok(());
        };
        let mut b = Vec::new();
        img.transition(Range::one(level, layer), Usage::TransferDst, &mut b);
        rec.barriers(&b);
        let extent = (r.extent.width, r.extent.height);
        rec.copy_buffer_to_image(buf, at, img, level, layer, (r.offset.x, r.offset.y), extent);
        Ok(())
    }
}
