//! Translation of a command list into Vulkan commands.
//!
//! Clears and draws between two transfer commands form a *segment*, recorded as one
//! dynamic rendering. Before it begins, every texture the segment samples is moved to
//! SHADER_READ_ONLY and the attachments to their attachment layouts (barriers derived from
//! the tracked state). Inside, consecutive draws with the same `Arc<DrawState>`, primitive
//! class and contiguous vertices are merged into one `vkCmdDraw`.

use std::sync::Arc;

use ffvk_gl::cmd::{BoundUnit, Cmd, CommandList, DrawState, Prim, RenderTarget, Vertex};
use ffvk_gl::consts as gl;
use ffvk_gl::texture::TexTarget;
use ffvk_shadergen::Stage;
use ffvk_vk::{
    vk, DescriptorWrite, GraphicsDesc, Load, Pipeline, Range, Recorder, Sampler, ShaderModule, Usage, VertexAttribute,
    ViewKey,
};

use crate::keys::{shader_key, PipelineKey};
use crate::{conv, textures, RenderError, Renderer};

/// Backend id of the depth image copy elision renders with (never a GL object's id).
const ELIDE_DEPTH: u64 = u64::MAX;

/// A draw's resolved descriptors.
pub(crate) struct Bound {
    state: *const DrawState,
    pipeline: PipelineKey,
    uniform_offset: u64,
    textures: [Option<(vk::ImageView, vk::Sampler)>; 4],
}

fn vertex_attributes(key: &ffvk_shadergen::ShaderKey) -> Vec<VertexAttribute> {
    let f4 = vk::Format::R32G32B32A32_SFLOAT;
    let mut a = vec![
        VertexAttribute { location: 0, format: f4, offset: 0 },
        VertexAttribute { location: 1, format: vk::Format::R32G32B32_SFLOAT, offset: 16 },
        VertexAttribute { location: 2, format: f4, offset: 28 },
    ];
    for i in 0..4 {
        a.push(VertexAttribute { location: 3 + i, format: f4, offset: 44 + 16 * i });
    }
    // Bind only what the shader reads: unread attributes draw a validation warning.
    a.retain(|v| key.uses_attribute(v.location));
    a
}

fn rect(x: i32, y: i32, w: i32, h: i32, fb: (u32, u32)) -> vk::Rect2D {
    let (x0, y0) = (x.clamp(0, fb.0 as i32), y.clamp(0, fb.1 as i32));
    let x1 = x.saturating_add(w.max(0)).clamp(0, fb.0 as i32);
    let y1 = y.saturating_add(h.max(0)).clamp(0, fb.1 as i32);
    vk::Rect2D {
        offset: vk::Offset2D { x: x0, y: y0 },
        extent: vk::Extent2D { width: (x1 - x0) as u32, height: (y1 - y0) as u32 },
    }
}

impl Renderer {
    /// Records the list into the current frame (no submission).
    pub(crate) fn record(&mut self, list: &mut CommandList) -> Result<(), RenderError> {
        if list.cmds.is_empty() {
            return Ok(());
        }
        let fresh = !self.frames.is_recording();
        let rec = self.frames.recorder()?;
        let slot = self.frames.slot();
        if fresh {
            self.rings[slot].rewind();
        }
        // A failing command (out of memory, shader error) loses only itself: the rest of the
        // list still runs, so deletions, allocations and bindings after it are not dropped.
        // The first error is returned.
        let mut first_error = None;
        let vbase = if list.vertices.is_empty() {
            Some(0)
        } else {
            let bytes: &[u8] = bytemuck::cast_slice(&list.vertices);
            let size = std::mem::size_of::<Vertex>() as u64;
            match self.rings[slot].vertices.push(&self.device, &mut self.frames, bytes, size) {
                Ok(v) => Some(v),
                Err(e) => {
                    first_error = Some(e.into());
                    None
                }
            }
        };
        let mut i = 0;
        while i < list.cmds.len() {
            let r = if matches!(list.cmds[i], Cmd::Clear { .. } | Cmd::Draw { .. }) {
                let end = list.cmds[i..]
                    .iter()
                    .position(|c| !matches!(c, Cmd::Clear { .. } | Cmd::Draw { .. }))
                    .map_or(list.cmds.len(), |p| i + p);
                // Without the frame's vertices no draw can run.
                let Some(vbase) = vbase else {
                    i = end;
                    continue;
                };
                match self.render_into_copy_target(&rec, &list.cmds, i, end, vbase) {
                    Ok(Some(next)) => {
                        i = next;
                        continue;
                    }
                    Ok(None) => {
                        let r = self.render_segment(&rec, &list.cmds[i..end], vbase);
                        i = end;
                        r
                    }
                    Err(e) => {
                        i = end;
                        Err(e)
                    }
                }
            } else {
                i += 1;
                self.transfer(&rec, &list.cmds[i - 1])
            };
            if let Err(e) = r {
                log::error!("ffvk: {e}");
                first_error.get_or_insert(e);
            }
        }
        list.reset();
        first_error.map_or(Ok(()), Err)
    }

    fn transfer(&mut self, rec: &Recorder, cmd: &Cmd) -> Result<(), RenderError> {
        let slot = self.frames.slot();
        match cmd {
            Cmd::TexAlloc { id, target, size } => {
                self.textures.alloc(&self.device, &mut self.frames, *id, *target, *size)?;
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
            Cmd::CopyTex { id, face, level, offset, src, .. } => {
                self.textures.ensure(&self.device, &mut self.frames, *id)?;
                self.copy_tex(rec, *id, *face, *level, *offset, *src)
            }
            Cmd::SetTarget(t) => self.current = *t,
            Cmd::RenderbufferAlloc { id, size, depth } => {
                let fmt = depth.then(|| self.target.depth_format());
                self.textures.alloc_renderbuffer(&self.device, &mut self.frames, *id, *size, fmt)?;
            }
            Cmd::GenerateMipmap { id, base, last } => {
                self.textures.ensure(&self.device, &mut self.frames, *id)?;
                if let Some(tex) = self.textures.get_mut(*id) {
                    textures::generate_mipmaps(rec, tex, *base, *last, &mut self.scratch_barriers);
                }
            }
            Cmd::DeleteTexture { id } => self.textures.delete(&mut self.frames, *id),
            Cmd::DrawPixels { x, y, w, h, data } => self.draw_pixels(rec, (*x, *y), (*w, *h), data)?,
            Cmd::Clear { .. } | Cmd::Draw { .. } => {}
        }
        Ok(())
    }

    /// Copy elision: a segment on the default framebuffer whose result is only ever read by
    /// the CopyTex right after it (copying the region at the origin onto a whole texture
    /// level), before a full colour+depth clear, is rendered straight into that level and
    /// the copy dropped — the slides' `glCopyTexImage2D` per cube face becomes render-to-face.
    /// Returns the index after the elided copy, or None when the pattern does not apply.
    fn render_into_copy_target(
        &mut self,
        rec: &Recorder,
        cmds: &[Cmd],
        start: usize,
        end: usize,
        vbase: u64,
    ) -> Result<Option<usize>, RenderError> {
        if self.current != RenderTarget::Default {
            return Ok(None);
        }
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
            Some(Cmd::Clear { color: Some(_), depth: Some(_), scissor: None, color_mask: [true, true, true, true] })
        );
        // Every draw must stay inside the copied region (its viewport and scissor).
        let inside = cmds[start..end].iter().all(|c| match c {
            Cmd::Draw { state, .. } => {
                let [x, y, vw, vh] = state.viewport;
                let scissored =
                    state.scissor.is_some_and(|[sx, sy, sw, sh]| sx >= 0 && sy >= 0 && sx + sw <= w && sy + sh <= h);
                (x >= 0 && y >= 0 && x + vw <= w && y + vh <= h) || scissored
            }
            _ => true,
        });
        if !overwritten || !inside || w <= 0 || h <= 0 {
            return Ok(None);
        }
        for c in &cmds[end..j] {
            self.transfer(rec, c)?;
        }
        let Some(tex) = self.textures.get_mut(id) else { return Ok(None) };
        if level >= tex.image.desc().levels || tex.image.level_extent(level) != (w as u32, h as u32) {
            return Ok(None);
        }
        let size = (w as u32, h as u32);
        if self.elide_depth != Some(size) {
            let fmt = Some(self.target.depth_format());
            self.textures.alloc_renderbuffer(&self.device, &mut self.frames, ELIDE_DEPTH, size, fmt)?;
            self.elide_depth = Some(size);
        }
        self.current = RenderTarget::Fbo {
            color: Some((id, face, level, size)),
            color_rb: None,
            depth: Some((ELIDE_DEPTH, size)),
        };
        let r = self.render_segment(rec, &cmds[start..end], vbase);
        self.current = RenderTarget::Default;
        r?;
        self.stats.elided_copies += 1;
        Ok(Some(j + 1))
    }

    /// The colour image reads come from: (image, level, layer) of the current target.
    fn read_source<'a>(
        target: &'a mut crate::Target,
        textures: &'a mut textures::TextureTable,
        current: RenderTarget,
        exclude: Option<u64>,
        other: Option<u64>,
    ) -> Option<(&'a mut ffvk_vk::Image, u32, u32, Option<&'a mut ffvk_vk::Image>)> {
        let (sid, level, layer) = match current {
            RenderTarget::Default => {
                let dst = other.and_then(|o| textures.get_mut(o)).map(|t| &mut t.image);
                return Some((&mut target.color, 0, 0, dst));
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
    fn copy_tex(&mut self, rec: &Recorder, id: u64, face: u32, level: u32, offset: (u32, u32), src: [i32; 4]) {
        let Some((from, slevel, slayer, Some(dst))) =
            Self::read_source(&mut self.target, &mut self.textures, self.current, Some(id), Some(id))
        else {
            return;
        };
        let (lw, lh) = dst.level_extent(level);
        let w = (src[2] as u32).min(lw.saturating_sub(offset.0));
        let h = (src[3] as u32).min(lh.saturating_sub(offset.1));
        if level >= dst.desc().levels || w == 0 || h == 0 {
            return;
        }
        let b = &mut self.scratch_barriers;
        b.clear();
        from.transition(Range::one(slevel, slayer), Usage::TransferSrc, b);
        dst.transition(Range::one(level, face), Usage::TransferDst, b);
        rec.barriers(b);
        let at = (offset.0 as i32, offset.1 as i32);
        rec.copy_image(from, slevel, slayer, (src[0], src[1]), dst, level, face, at, (w, h));
    }

    /// Transitions the current target's attachments and returns their views and size.
    #[allow(clippy::type_complexity)]
    fn attachments(
        &mut self,
        barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
    ) -> Result<(Option<vk::ImageView>, Option<vk::ImageView>, (u32, u32)), RenderError> {
        let (color, color_rb, depth) = match self.current {
            RenderTarget::Default => {
                let t = &mut self.target;
                t.color.transition(Range::one(0, 0), Usage::ColorAttachment, barriers);
                t.depth.transition(Range::one(0, 0), Usage::DepthAttachment, barriers);
                let size = (t.width(), t.height());
                return Ok((Some(t.color.view_2d(0, 0)?), Some(t.depth.view_2d(0, 0)?), size));
            }
            RenderTarget::Fbo { color, color_rb, depth } => (color, color_rb, depth),
            RenderTarget::LayeredCube { id, level, size } => {
                return self.layered_attachments(id, level, size, barriers)
            }
            RenderTarget::Paraboloid { id, size } => {
                // Level 0 of the map, with the renderer's own depth image of its size.
                let dims = (size, size);
                if self.elide_depth != Some(dims) {
                    let fmt = Some(self.target.depth_format());
                    self.textures.alloc_renderbuffer(&self.device, &mut self.frames, ELIDE_DEPTH, dims, fmt)?;
                    self.elide_depth = Some(dims);
                }
                (Some((id, 0, 0, dims)), None, Some((ELIDE_DEPTH, dims)))
            }
        };
        let mut size = (u32::MAX, u32::MAX);
        let mut attach = |tex: Option<&mut textures::TexImage>, level: u32, layer: u32, usage: Usage| {
            let t = tex?;
            if level >= t.image.desc().levels {
                return None;
            }
            t.image.transition(Range::one(level, layer), usage, barriers);
            let (w, h) = t.image.level_extent(level);
            size = (size.0.min(w), size.1.min(h));
            t.image.view_2d(level, layer).ok()
        };
        let cv = match (color, color_rb) {
            (Some((id, face, level, _)), _) => attach(self.textures.get_mut(id), level, face, Usage::ColorAttachment),
            (None, Some((id, _))) => attach(self.textures.get_mut(id), 0, 0, Usage::ColorAttachment),
            _ => None,
        };
        let dv = depth.and_then(|(id, _)| attach(self.textures.get_mut(id), 0, 0, Usage::DepthAttachment));
        if size.0 == u32::MAX {
            size = (0, 0);
        }
        Ok((cv, dv, size))
    }

    /// A 2D-array view over the six faces of a cube level plus a matching layered depth image.
    #[allow(clippy::type_complexity)]
    fn layered_attachments(
        &mut self,
        id: u64,
        level: u32,
        size: u32,
        barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
    ) -> Result<(Option<vk::ImageView>, Option<vk::ImageView>, (u32, u32)), RenderError> {
        let Some(tex) = self.textures.get_mut(id) else { return Ok((None, None, (0, 0))) };
        if level >= tex.image.desc().levels || tex.image.desc().layers != 6 {
            return Ok((None, None, (0, 0)));
        }
        let faces = Range { base_level: level, levels: 1, base_layer: 0, layers: 6 };
        tex.image.transition(faces, Usage::ColorAttachment, barriers);
        let key = ViewKey {
            ty: vk::ImageViewType::TYPE_2D_ARRAY,
            base_level: level,
            levels: 1,
            base_layer: 0,
            layers: 6,
            swizzle: [vk::ComponentSwizzle::IDENTITY; 4],
        };
        let cv = tex.image.view(key)?;
        let stale = self.layered_depth.as_ref().is_none_or(|d| d.desc().width != size);
        if stale {
            let desc = ffvk_vk::ImageDesc {
                format: self.target.depth_format(),
                width: size,
                height: size,
                levels: 1,
                layers: 6,
                cube: false,
                usage: vk::ImageUsageFlags::DEPTH_STENCIL_ATTACHMENT,
            };
            let fresh = ffvk_vk::Image::new(&self.device, "layered depth", desc)?;
            if let Some(old) = self.layered_depth.replace(fresh) {
                self.frames.retire(old);
            }
        }
        let Some(depth) = self.layered_depth.as_mut() else { return Ok((Some(cv), None, (size, size))) };
        depth.transition(
            Range { base_level: 0, levels: 1, base_layer: 0, layers: 6 },
            Usage::DepthAttachment,
            barriers,
        );
        let dv = depth.view(ViewKey { base_level: 0, ..key })?;
        Ok((Some(cv), Some(dv), (size, size)))
    }

    fn draw_pixels(
        &mut self,
        rec: &Recorder,
        (x, y): (i32, i32),
        (w, h): (u32, u32),
        data: &[u8],
    ) -> Result<(), RenderError> {
        let fb = (self.target.width(), self.target.height());
        let r = rect(x, y, w as i32, h as i32, fb);
        if r.extent.width == 0 || r.extent.height == 0 {
            return Ok(());
        }
        let (dx, dy) = ((r.offset.x - x) as usize, (r.offset.y - y) as usize);
        let mut clipped = Vec::with_capacity((r.extent.width * r.extent.height * 4) as usize);
        for row in 0..r.extent.height as usize {
            let start = ((row + dy) * w as usize + dx) * 4;
            clipped.extend_from_slice(&data[start..start + r.extent.width as usize * 4]);
        }
        let slot = self.frames.slot();
        let at = self.rings[slot].staging.push(&self.device, &mut self.frames, &clipped, 16)?;
        let mut b = Vec::new();
        self.target.color.transition(Range::one(0, 0), Usage::TransferDst, &mut b);
        rec.barriers(&b);
        let buf = self.rings[slot].staging.buffer();
        let extent = (r.extent.width, r.extent.height);
        rec.copy_buffer_to_image(buf, at, &self.target.color, 0, 0, (r.offset.x, r.offset.y), extent);
        Ok(())
    }

    /// Whether the current target has a depth attachment.
    fn has_depth(&mut self) -> bool {
        match self.current {
            RenderTarget::Default | RenderTarget::LayeredCube { .. } | RenderTarget::Paraboloid { .. } => true,
            RenderTarget::Fbo { depth, .. } => depth.is_some_and(|(id, _)| self.textures.get_mut(id).is_some()),
        }
    }

    fn render_segment(&mut self, rec: &Recorder, cmds: &[Cmd], vbase: u64) -> Result<(), RenderError> {
        // Resolve every distinct draw state first: texture transitions must precede the rendering.
        // Scratch vectors live in the renderer: no allocation per segment in the steady state.
        let mut bound = std::mem::take(&mut self.scratch_bound);
        let mut barriers = std::mem::take(&mut self.scratch_barriers);
        bound.clear();
        barriers.clear();
        let r = self.render_segment_with(rec, cmds, vbase, &mut bound, &mut barriers);
        if r.is_err() {
            // A failure before the barriers were recorded leaves the images' tracked layouts
            // ahead of the command buffer: record them so both agree.
            rec.barriers(&barriers);
        }
        self.scratch_bound = bound;
        self.scratch_barriers = barriers;
        r
    }

    fn render_segment_with(
        &mut self,
        rec: &Recorder,
        cmds: &[Cmd],
        vbase: u64,
        bound: &mut Vec<Bound>,
        barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
    ) -> Result<(), RenderError> {
        let layers = if matches!(self.current, RenderTarget::LayeredCube { .. }) { 6 } else { 1 };
        let has_depth = self.has_depth();
        for c in cmds {
            if let Cmd::Draw { prim, state, .. } = c {
                let ptr = Arc::as_ptr(state);
                if bound.last().is_some_and(|b| b.state == ptr && b.pipeline.prim == *prim) {
                    continue;
                }
                let b = self.bind(state, *prim, has_depth, barriers)?;
                bound.push(b);
            }
        }
        let (color_view, depth_view, fb) = self.attachments(barriers)?;
        rec.barriers(barriers);
        if fb.0 == 0 || fb.1 == 0 || color_view.is_none() {
            // Incomplete framebuffer: GL draws nothing (INVALID_FRAMEBUFFER_OPERATION).
            return Ok(());
        }
        let full = rect(0, 0, fb.0 as i32, fb.1 as i32, fb);

        // A leading unscissored full clear becomes the load operation.
        let (mut load_c, mut load_d, mut skip) = (Load::Keep, Load::Keep, 0);
        if let Some(Cmd::Clear { color, depth, scissor: None, color_mask }) = cmds.first() {
            if color_mask.iter().all(|&m| m) || color.is_none() {
                if let Some(c) = color {
                    load_c = Load::Clear(*c);
                }
                if let Some(d) = depth {
                    load_d = Load::Clear(*d);
                }
                skip = 1;
            }
        }
        let depth_att = depth_view.map(|v| (v, load_d));
        rec.begin_rendering(color_view.map(|v| (v, load_c)), depth_att, full, layers);
        self.stats.renderings += 1;

        let slot = self.frames.slot();
        let mut bi = 0usize;
        let mut current_pipeline: Option<PipelineKey> = None;
        let mut current_state: *const DrawState = std::ptr::null();
        let mut vertex_bound = false;
        let mut i = skip;
        while i < cmds.len() {
            match &cmds[i] {
                Cmd::Clear { color, depth, scissor, color_mask } => {
                    if color.is_some() && !color_mask.iter().all(|&m| m) {
                        log::warn!("ffvk: glClear with a partial colour mask clears all channels");
                    }
                    let r = scissor.map_or(full, |[x, y, w, h]| rect(x, y, w, h, fb));
                    rec.clear_attachments(*color, depth.filter(|_| depth_view.is_some()), r, layers);
                    i += 1;
                }
                Cmd::Draw { prim, first, count, state } => {
                    // Merge the run of draws that share state and follow each other in memory.
                    let (first, mut count) = (*first, *count);
                    let mut j = i + 1;
                    while let Some(Cmd::Draw { prim: p2, first: f2, count: c2, state: s2 }) = cmds.get(j) {
                        if p2 != prim || !Arc::ptr_eq(s2, state) || *f2 != first + count {
                            break;
                        }
                        count += c2;
                        j += 1;
                    }
                    self.stats.gl_draws += (j - i) as u64;
                    let ptr = Arc::as_ptr(state);
                    while bound[bi].state != ptr || bound[bi].pipeline.prim != *prim {
                        bi += 1;
                    }
                    let b = &bound[bi];
                    if current_pipeline != Some(b.pipeline) {
                        let Some(p) = self.pipelines.get(&b.pipeline) else { return Ok(()) };
                        rec.bind_pipeline(p);
                        current_pipeline = Some(b.pipeline);
                    }
                    if current_state != ptr {
                        let [vx, vy, vw, vh] = state.viewport;
                        let [n, f] = state.depth_range;
                        rec.set_viewport(vx as f32, vy as f32, vw as f32, vh as f32, n, f);
                        rec.set_scissor(state.scissor.map_or(full, |[x, y, w, h]| rect(x, y, w, h, fb)));
                        let ubo = self.rings[slot].uniforms.buffer();
                        let size = std::mem::size_of::<ffvk_gl::cmd::DrawUniforms>() as u64;
                        // A fixed array: no allocation per draw.
                        let uniform =
                            DescriptorWrite::Uniform { binding: 0, buffer: ubo, offset: b.uniform_offset, range: size };
                        let mut writes = [uniform; 5];
                        let mut n = 1;
                        for (u, t) in b.textures.iter().enumerate() {
                            if let Some((view, sampler)) = t {
                                writes[n] =
                                    DescriptorWrite::Texture { binding: 1 + u as u32, view: *view, sampler: *sampler };
                                n += 1;
                            }
                        }
                        rec.push_descriptors(&self.layout, &writes[..n]);
                        current_state = ptr;
                    }
                    if !vertex_bound {
                        rec.bind_vertex_buffer(self.rings[slot].vertices.buffer(), vbase);
                        vertex_bound = true;
                    }
                    let scissor_empty = state.scissor.is_some_and(|[_, _, w, h]| w <= 0 || h <= 0);
                    if state.viewport[2] > 0 && state.viewport[3] > 0 && !scissor_empty {
                        rec.draw(count, first, if state.layered { 6 } else { 1 });
                        self.stats.vk_draws += 1;
                    }
                    i = j;
                }
                _ => i += 1,
            }
        }
        rec.end_rendering();
        Ok(())
    }

    /// Resolves one draw state: pipeline (created on first use), uniforms, textures.
    fn bind(
        &mut self,
        state: &DrawState,
        prim: Prim,
        depth: bool,
        barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
    ) -> Result<Bound, RenderError> {
        let key = PipelineKey { shader: shader_key(state, prim), raster: state.raster, prim, depth };
        if !self.pipelines.contains_key(&key) {
            let p = self.create_pipeline(&key)?;
            self.pipelines.insert(key, p);
            self.stats.pipelines += 1;
        }
        let slot = self.frames.slot();
        let align = self.device.caps().ubo_align;
        let bytes = bytemuck::bytes_of(&state.uniforms);
        let uniform_offset = self.rings[slot].uniforms.push(&self.device, &mut self.frames, bytes, align)?;
        let mut tex = [None; 4];
        for (i, u) in state.units.iter().enumerate() {
            if let Some(u) = u {
                tex[i] = self.bind_texture(u, barriers)?;
            }
        }
        Ok(Bound { state, pipeline: key, uniform_offset, textures: tex })
    }

    fn bind_texture(
        &mut self,
        u: &BoundUnit,
        barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
    ) -> Result<Option<(vk::ImageView, vk::Sampler)>, RenderError> {
        self.textures.ensure(&self.device, &mut self.frames, u.id)?;
        let Some(tex) = self.textures.get_mut(u.id) else { return Ok(None) };
        let desc = *tex.image.desc();
        let base = u.levels.base.min(desc.levels - 1);
        let levels = (u.levels.last.min(desc.levels - 1) - base) + 1;
        let layers = desc.layers;
        tex.image.transition(Range { base_level: base, levels, base_layer: 0, layers }, Usage::Sampled, barriers);
        let ty = if tex.target == TexTarget::Cube { vk::ImageViewType::CUBE } else { vk::ImageViewType::TYPE_2D };
        let view = tex.image.view(ViewKey {
            ty,
            base_level: base,
            levels,
            base_layer: 0,
            layers,
            swizzle: [vk::ComponentSwizzle::IDENTITY; 4],
        })?;
        let sd = conv::sampler(u, self.device.caps().max_sampler_lod_bias);
        if !self.samplers.contains_key(&sd) {
            self.samplers.insert(sd, Sampler::new(&self.device, &sd)?);
        }
        let sampler = self.samplers[&sd].handle();
        Ok(Some((view, sampler)))
    }

    fn create_pipeline(&mut self, key: &PipelineKey) -> Result<Pipeline, RenderError> {
        if !self.modules.contains_key(&key.shader) {
            let vs = self.compiler.spirv(Stage::Vertex, &key.shader)?;
            let fs = self.compiler.spirv(Stage::Fragment, &key.shader)?;
            let m = (ShaderModule::new(&self.device, &vs)?, ShaderModule::new(&self.device, &fs)?);
            self.modules.insert(key.shader, m);
        }
        let (vs, fs) = &self.modules[&key.shader];
        let r = &key.raster;
        let caps = self.device.caps();
        let desc = GraphicsDesc {
            topology: conv::topology(key.prim),
            polygon_mode: if key.prim == Prim::Triangles { conv::polygon_mode(r) } else { vk::PolygonMode::FILL },
            cull: if key.prim == Prim::Triangles { conv::cull(r.cull) } else { vk::CullModeFlags::NONE },
            front_face: conv::front_face(r.front_face),
            // GL: without a depth buffer the test always passes; with the test off, depth is
            // not written either.
            depth_test: r.depth_test && key.depth,
            depth_write: r.depth_test && r.depth_mask && key.depth,
            depth_compare: conv::compare(r.depth_func),
            blend: conv::blend(r.blend),
            color_write: conv::color_mask(r.color_mask),
            color_format: crate::target::COLOR_FORMAT,
            depth_format: if key.depth { self.target.depth_format() } else { vk::Format::UNDEFINED },
            stride: std::mem::size_of::<Vertex>() as u32,
            attributes: vertex_attributes(&key.shader),
            provoking_last: caps.provoking_vertex_last,
            negative_one_to_one: caps.depth_clip_control,
            bresenham_lines: caps.bresenham_lines
                && (key.prim == Prim::Lines || (key.prim == Prim::Triangles && r.polygon_mode[0] == gl::LINE)),
        };
        let cache = self.pipeline_cache.as_ref().map(|(c, _)| c);
        Ok(Pipeline::new(&self.device, &self.layout, vs, fs, &desc, cache)?)
    }

    /// Reads a rectangle of the colour buffer (after everything recorded), bottom row first.
    pub(crate) fn read_back(&mut self, [x, y, w, h]: [i32; 4]) -> Result<Vec<u8>, RenderError> {
        let size = (w.max(0) as u64 * h.max(0) as u64 * 4).max(4);
        if self.readback.as_ref().is_none_or(|b| b.size() < size) {
            let b = ffvk_vk::Buffer::new(&self.device, "readback", size, vk::BufferUsageFlags::TRANSFER_DST, true)?;
            if let Some(old) = self.readback.replace(b) {
                self.frames.retire(old);
            }
        }
        let rec = self.frames.recorder()?;
        let mut barriers = Vec::new();
        let src = Self::read_source(&mut self.target, &mut self.textures, self.current, None, None);
        if let (Some((img, level, layer, _)), Some(buf)) = (src, &self.readback) {
            img.transition(Range::one(level, layer), Usage::TransferSrc, &mut barriers);
            rec.barriers(&barriers);
            rec.copy_image_to_buffer(img, level, layer, (x, y), (w as u32, h as u32), buf, 0);
        }
        self.frames.submit(Default::default())?;
        self.stats.submits += 1;
        self.frames.finish()?;
        let n = (w.max(0) * h.max(0) * 4) as usize;
        Ok(self.readback.as_ref().and_then(|b| b.mapped_ref()).map(|m| m[..n].to_vec()).unwrap_or_default())
    }
}
