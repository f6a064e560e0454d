//! Translation of a command list into Vulkan commands.
//!
//! Clears and draws between two transfer commands form a *segment*, recorded as one
//! dynamic rendering. Before it begins, every texture the segment samples is moved to
//! SHADER_READ_ONLY and the attachments to their attachment layouts (barriers derived from
//! the tracked state). Inside, consecutive draws with the same `Arc<DrawState>`, primitive
//! class and contiguous vertices are merged into one `vkCmdDraw`.

use std::sync::Arc;

use ffvk_gl::cmd::{BoundUnit, Cmd, CommandList, DrawState, Prim, RenderTarget, Vertex, FRAGMENT_UNIFORMS_OFFSET};
use ffvk_gl::texture::TexTarget;
use ffvk_shadergen::MAX_UNITS;
use ffvk_vk::{vk, DescriptorWrite, Load, Range, Recorder, Sampler, Usage, ViewKey};

use crate::keys::{baked_raster, shader_key, Facing, PipelineKey};
use crate::{conv, target, RenderError, Renderer};

/// Backend id of the depth image copy elision renders with (never a GL object's id).
pub(crate) const ELIDE_DEPTH: u64 = u64::MAX;

// The two uniform blocks and every unit's texture go in one push (extra writes would be dropped).
const _: () = assert!(2 * MAX_UNITS + 2 <= ffvk_vk::MAX_PUSH_WRITES);

/// A draw's resolved descriptors.
pub(crate) struct Bound {
    state: *const DrawState,
    pipeline: PipelineKey,
    /// `pipeline` is a general-variant key (`Renderer::uber_pipelines`).
    uber: bool,
    /// Cull mode and front face (dynamic state, out of `pipeline`).
    facing: Facing,
    uniform_offset: u64,
    /// Offset of the fragment stage's block (`DrawUniforms` from `FRAGMENT_UNIFORMS_OFFSET`).
    fragment_offset: u64,
    /// Units' textures, then their polycube indexes (binding = 1 + index).
    textures: [Option<(vk::ImageView, vk::Sampler)>; 2 * MAX_UNITS],
}

/// Where a segment's draw loop stands: the next resolved state, what is bound.
struct DrawCursor {
    bi: usize,
    pipeline: Option<(PipelineKey, bool)>,
    state: *const DrawState,
    /// Cull mode and front face set in this rendering (None: not yet), so that each is set
    /// only where it changes.
    cull: Option<vk::CullModeFlags>,
    front: Option<vk::FrontFace>,
    full: vk::Rect2D,
    fb: (u32, u32),
}

pub(crate) fn rect(x: i32, y: i32, w: i32, h: i32, fb: (u32, u32)) -> vk::Rect2D {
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
        // Swap in what the compile thread finished since the last flush.
        self.take_finished();
        let fresh = !self.frames.is_recording();
        // Buffers of display-list geometry no list holds any more.
        self.list_buffers.sweep(&mut self.frames);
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
            self.stats.frame_vertex_bytes += bytes.len() as u64;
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
            let r = if matches!(list.cmds[i], Cmd::Clear { .. } | Cmd::Draw { .. } | Cmd::DrawList { .. }) {
                let end = list.cmds[i..]
                    .iter()
                    .position(|c| !matches!(c, Cmd::Clear { .. } | Cmd::Draw { .. } | Cmd::DrawList { .. }))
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
                    Ok(None) if self.draws_both() => {
                        let r = self.render_segment_both(&rec, &list.cmds[i..end], vbase);
                        i = end;
                        r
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

    /// Whether the current target has a depth and a stencil attachment.
    pub(crate) fn has_depth_stencil(&mut self) -> [bool; 2] {
        match self.current {
            RenderTarget::Default => [true, self.target.has_stencil()],
            RenderTarget::LayeredCube { .. } | RenderTarget::Paraboloid { .. } => [true, false],
            RenderTarget::Fbo { depth, aspects, .. } => {
                let live = depth.is_some_and(|(id, _)| self.textures.get_mut(id).is_some());
                aspects.map(|a| a && live)
            }
        }
    }

    /// Format of the current target's depth/stencil image (`UNDEFINED` without one): what
    /// the pipelines that render into it are built for.
    pub(crate) fn depth_stencil_format(&mut self) -> vk::Format {
        match self.current {
            // A stencil-less window's depth image is depth-only (`Target::with_formats`).
            RenderTarget::Default => self.target.depth.desc().format,
            RenderTarget::LayeredCube { .. } | RenderTarget::Paraboloid { .. } => self.target.depth_format(),
            RenderTarget::Fbo { depth, .. } => depth
                .and_then(|(id, _)| self.textures.get_mut(id))
                .map_or(vk::Format::UNDEFINED, |t| t.image.desc().format),
        }
    }

    pub(crate) fn render_segment(&mut self, rec: &Recorder, cmds: &[Cmd], vbase: u64) -> Result<(), RenderError> {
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
        let aspects = self.has_depth_stencil();
        let ds_format = self.depth_stencil_format();
        for c in cmds {
            if let Some((prim, state)) = c.draw_parts() {
                let ptr = Arc::as_ptr(state);
                if bound.last().is_some_and(|b| b.state == ptr && b.pipeline.prim == prim) {
                    continue;
                }
                let b = self.bind(state, prim, aspects, ds_format, barriers)?;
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

        // A leading clear of the whole framebuffer (no scissor, or one that contains it)
        // becomes the load operation: what zink makes of a glClear at the start of a pass
        // (lavapipe then clears in its binned fast path).
        let (mut load_c, mut load_d, mut load_s, mut skip) = (Load::Keep, Load::Keep, Load::Keep, 0);
        // Consecutive ones (glClear(COLOR) then glClear(DEPTH)) all do: the last value of
        // each buffer wins, as when they run one after the other.
        while let Some(Cmd::Clear { color, depth, stencil, scissor, color_mask }) = cmds.get(skip) {
            let whole = scissor.is_none_or(|[x, y, w, h]| rect(x, y, w, h, fb) == full);
            if !whole || !(color_mask.iter().all(|&m| m) || color.is_none()) {
                break;
            }
            if let Some(c) = color {
                load_c = Load::Clear(*c);
            }
            if let Some(d) = depth {
                load_d = Load::Clear(*d);
            }
            if let Some(s) = stencil {
                load_s = Load::Clear(*s);
            }
            skip += 1;
        }
        // The copy elision's depth image keeps no stencil values: clearing its stencil with
        // the depth makes the clear a plain fill (a depth-only clear of a combined image
        // preserves the stencil bits of every pixel, a read-modify-write in lavapipe).
        let scratch_depth = matches!(self.current, RenderTarget::Fbo { depth: Some((ELIDE_DEPTH, _)), .. });
        if scratch_depth && matches!(load_d, Load::Clear(_)) {
            load_s = Load::Clear(0);
        }
        let depth_att = depth_view.filter(|_| aspects[0]).map(|v| (v, load_d));
        let stencil_att = depth_view.filter(|_| aspects[1]).map(|v| (v, load_s));
        // An active occlusion query counts this rendering in a slot of its own (queries.rs).
        let query = self.query_slot_for_rendering(rec)?;
        rec.begin_rendering(color_view.map(|v| (v, load_c)), depth_att, stencil_att, full, layers);
        self.query_in_rendering(rec, query, true);
        self.stats.renderings += 1;

        let slot = self.frames.slot();
        let mut cur = DrawCursor { bi: 0, pipeline: None, state: std::ptr::null(), cull: None, front: None, full, fb };
        let mut vertex_bound = false;
        let mut i = skip;
        while i < cmds.len() {
            match &cmds[i] {
                Cmd::Clear { color, depth, stencil, scissor, color_mask } => {
                    if color.is_some() && !color_mask.iter().all(|&m| m) {
                        log::warn!("ffvk: glClear with a partial colour mask clears all channels");
                    }
                    let r = scissor.map_or(full, |[x, y, w, h]| rect(x, y, w, h, fb));
                    let depth = depth.filter(|_| depth_att.is_some());
                    rec.clear_attachments(*color, depth, stencil.filter(|_| stencil_att.is_some()), r, layers);
                    self.stats.attachment_clears += 1;
                    i += 1;
                }
                Cmd::Draw { prim, first, count, state } => {
                    // Merge the run of draws that share state and follow each other in memory.
                    let (first, mut count) = (*first, *count);
                    let mut j = i + 1;
                    while let Some(Cmd::Draw { prim: p2, first: f2, count: c2, state: s2 }) = cmds.get(j) {
                        if p2 != prim || *prim == Prim::LineStrip || !Arc::ptr_eq(s2, state) || *f2 != first + count {
                            break;
                        }
                        count += c2;
                        j += 1;
                    }
                    self.stats.gl_draws += (j - i) as u64;
                    if !self.bind_draw(rec, &mut cur, bound, *prim, state) {
                        return Ok(());
                    }
                    if !vertex_bound {
                        rec.bind_vertex_buffer(self.rings[slot].vertices.buffer(), vbase);
                        vertex_bound = true;
                    }
                    if Self::visible(state) {
                        let (first_instance, instances) = state.instances();
                        rec.draw_instances(count, first, first_instance, instances);
                        self.stats.vk_draws += 1;
                    }
                    i = j;
                }
                Cmd::DrawList { prim, geometry, state } => {
                    self.stats.gl_draws += 1;
                    self.stats.list_draws += 1;
                    if !self.bind_draw(rec, &mut cur, bound, *prim, state) {
                        return Ok(());
                    }
                    let (buffer, index_offset, uploaded) = match self.list_buffers.locate(&self.device, geometry) {
                        Ok(b) => b,
                        Err(e) => {
                            // Out of memory for this geometry: only this draw is lost.
                            log::error!("ffvk: display-list vertices: {e}");
                            i += 1;
                            continue;
                        }
                    };
                    self.stats.list_vertex_bytes += uploaded;
                    rec.bind_vertex_buffer(buffer, 0);
                    rec.bind_index_buffer_u32(buffer, index_offset);
                    // The next ring draw binds the ring again.
                    vertex_bound = false;
                    if Self::visible(state) {
                        let (first_instance, instances) = state.instances();
                        rec.draw_indexed_instances(geometry.indices.len() as u32, 0, first_instance, instances);
                        self.stats.vk_draws += 1;
                    }
                    i += 1;
                }
                _ => i += 1,
            }
        }
        self.query_in_rendering(rec, query, false);
        rec.end_rendering();
        Ok(())
    }

    /// Whether a draw with `state` reaches any pixel (an empty viewport or scissor draws nothing).
    fn visible(state: &DrawState) -> bool {
        let scissor_empty = state.scissor.is_some_and(|[_, _, w, h]| w <= 0 || h <= 0);
        state.viewport[2] > 0 && state.viewport[3] > 0 && !scissor_empty
    }

    /// Binds the pipeline and, when the state changed, the dynamic state and descriptors of
    /// the next draw (`bound` was resolved in the same order); false when its pipeline is missing.
    fn bind_draw(
        &mut self,
        rec: &Recorder,
        cur: &mut DrawCursor,
        bound: &[Bound],
        prim: Prim,
        state: &Arc<DrawState>,
    ) -> bool {
        let ptr = Arc::as_ptr(state);
        while bound[cur.bi].state != ptr || bound[cur.bi].pipeline.prim != prim {
            cur.bi += 1;
        }
        let b = &bound[cur.bi];
        if cur.pipeline != Some((b.pipeline, b.uber)) {
            let table = if b.uber { &self.uber_pipelines } else { &self.pipelines };
            let Some(p) = table.get(&b.pipeline) else { return false };
            rec.bind_pipeline(p);
            cur.pipeline = Some((b.pipeline, b.uber));
        }
        // Per draw, not per state: one state draws triangles (culled) and lines (never).
        if cur.cull != Some(b.facing.cull) {
            rec.set_cull_mode(b.facing.cull);
            cur.cull = Some(b.facing.cull);
        }
        if cur.front != Some(b.facing.front) {
            rec.set_front_face(b.facing.front);
            cur.front = Some(b.facing.front);
        }
        if cur.state != ptr {
            let (full, fb) = (cur.full, cur.fb);
            let [vx, vy, vw, vh] = state.viewport;
            let [n, f] = state.depth_range;
            rec.set_viewport(vx as f32, vy as f32, vw as f32, vh as f32, n, f);
            rec.set_scissor(state.scissor.map_or(full, |[x, y, w, h]| rect(x, y, w, h, fb)));
            rec.set_stencil(state.stencil_dynamic);
            rec.set_line_width(state.line_width);
            rec.set_line_stipple(state.line_stipple.0, state.line_stipple.1);
            let ubo = self.rings[self.frames.slot()].uniforms.buffer();
            let size = std::mem::size_of::<ffvk_gl::cmd::DrawUniforms>() as u64;
            let fragment_size = size - FRAGMENT_UNIFORMS_OFFSET as u64;
            // A fixed array: no allocation per draw.
            let uniform = DescriptorWrite::Uniform { binding: 0, buffer: ubo, offset: b.uniform_offset, range: size };
            let mut writes = [uniform; 2 * MAX_UNITS + 2];
            writes[1] = DescriptorWrite::Uniform {
                binding: ffvk_shadergen::FRAGMENT_UNIFORM_BINDING,
                buffer: ubo,
                offset: b.fragment_offset,
                range: fragment_size,
            };
            let mut n = 2;
            for (u, t) in b.textures.iter().enumerate() {
                if let Some((view, sampler)) = t {
                    writes[n] = DescriptorWrite::Texture { binding: 1 + u as u32, view: *view, sampler: *sampler };
                    n += 1;
                }
            }
            rec.push_descriptors(&self.layout, &writes[..n]);
            cur.state = ptr;
        }
        true
    }

    /// Resolves one draw state: pipeline (created on first use), uniforms, textures.
    fn bind(
        &mut self,
        state: &DrawState,
        prim: Prim,
        [depth, stencil]: [bool; 2],
        ds_format: vk::Format,
        barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
    ) -> Result<Bound, RenderError> {
        let mut raster = state.raster;
        if !stencil {
            // GL: without a stencil buffer the test always passes and nothing is written.
            raster.stencil = None;
        }
        if !self.device.caps().logic_op {
            raster.logic_op = None;
        }
        let facing = Facing::of(&raster, prim);
        let raster = baked_raster(raster);
        // The window's framebuffer has its own colour format, a 16-bit texture's its own.
        let color_format = self.color_attachment_format();
        let ds_format = if depth || stencil { ds_format } else { vk::Format::UNDEFINED };
        let key =
            PipelineKey { shader: shader_key(state, prim), raster, prim, depth, stencil, color_format, ds_format };
        let (pipeline, uber) = self.pipeline_for(key)?;
        let slot = self.frames.slot();
        let align = self.device.caps().ubo_align;
        let general;
        let uniforms = if uber {
            // The general variant reads the key's covered fields from the block.
            self.stats.uber_binds += 1;
            let mut u = state.uniforms;
            u.uber = ffvk_shadergen::uber_words(&key.shader);
            general = u;
            &general
        } else {
            &state.uniforms
        };
        let bytes = bytemuck::bytes_of(uniforms);
        let rings = &mut self.rings[slot];
        let uniform_offset = rings.uniforms.push(&self.device, &mut self.frames, bytes, align)?;
        let fragment = &bytes[FRAGMENT_UNIFORMS_OFFSET..];
        let fragment_offset = rings.push_fragment(&self.device, &mut self.frames, fragment, align)?;
        let mut tex = [None; 2 * MAX_UNITS];
        for (i, u) in state.units.iter().enumerate() {
            if let Some(u) = u {
                tex[i] = self.bind_texture(u, barriers)?;
                if u.polycube.is_some() {
                    tex[MAX_UNITS + i] = self.bind_polycube_index(u.id, barriers)?;
                }
            }
        }
        Ok(Bound { state, pipeline, uber, facing, uniform_offset, fragment_offset, textures: tex })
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
        let ty = match tex.target {
            TexTarget::CubeMap => vk::ImageViewType::CUBE,
            TexTarget::Tex3D => vk::ImageViewType::TYPE_3D,
            TexTarget::Tex1D | TexTarget::Tex2D | TexTarget::Rect => vk::ImageViewType::TYPE_2D,
        };
        // A depth texture samples its depth aspect as (d, d, d, d), the texel ffvk-gl's unit
        // expands as DEPTH_TEXTURE_MODE and compares under ARB_shadow.
        let depth_only = tex.image.has_depth();
        let swizzle = if depth_only { [vk::ComponentSwizzle::R; 4] } else { [vk::ComponentSwizzle::IDENTITY; 4] };
        // An sRGB chain is sampled through its sRGB view: texels decode to linear before
        // filtering, as llvmpipe does per texel (GL 2.1 §3.8.15).
        let srgb = tex.image.is_srgb_viewable();
        let key = ViewKey { ty, base_level: base, levels, base_layer: 0, layers, swizzle, depth_only, srgb };
        let view = tex.image.view(key)?;
        let mut sd = conv::sampler(u, self.device.caps().max_sampler_lod_bias);
        let format = tex.image.desc().format;
        if depth_only && !self.device.format_supports(format, vk::FormatFeatureFlags::SAMPLED_IMAGE_FILTER_LINEAR) {
            // The device filters no depth format linearly: texels are sampled nearest (the
            // comparison's percentage-closer blend is the shader's own, unaffected).
            let linear = sd.mag == vk::Filter::LINEAR
                || sd.min == vk::Filter::LINEAR
                || sd.mipmap == vk::SamplerMipmapMode::LINEAR;
            if linear && !u.params.depth.compare && !self.warned_depth_linear {
                self.warned_depth_linear = true;
                log::warn!("ffvk: {format:?} has no linear filtering here: a LINEAR depth texture is sampled NEAREST");
            }
            (sd.mag, sd.min, sd.mipmap) = (vk::Filter::NEAREST, vk::Filter::NEAREST, vk::SamplerMipmapMode::NEAREST);
        }
        if !self.samplers.contains_key(&sd) {
            self.samplers.insert(sd, Sampler::new(&self.device, &sd)?);
        }
        let sampler = self.samplers[&sd].handle();
        Ok(Some((view, sampler)))
    }

    /// The polycube index of texture `id` (integer texels, read with texelFetch).
    fn bind_polycube_index(
        &mut self,
        id: u64,
        barriers: &mut Vec<vk::ImageMemoryBarrier2<'static>>,
    ) -> Result<Option<(vk::ImageView, vk::Sampler)>, RenderError> {
        let Some(index) = self.textures.polycube_index(id) else { return Ok(None) };
        index.transition(Range::one(0, 0), Usage::Sampled, barriers);
        let view = index.view_2d(0, 0)?;
        // texelFetch ignores the sampler; integer formats need a nearest one to be valid.
        let sd = ffvk_vk::SamplerDesc {
            mag: vk::Filter::NEAREST,
            min: vk::Filter::NEAREST,
            mipmap: vk::SamplerMipmapMode::NEAREST,
            address: [vk::SamplerAddressMode::CLAMP_TO_EDGE; 3],
            lod_bias: 0,
            min_lod: 0,
            max_lod: 0,
            border: None,
            non_seamless: false,
        };
        if !self.samplers.contains_key(&sd) {
            self.samplers.insert(sd, Sampler::new(&self.device, &sd)?);
        }
        Ok(Some((view, self.samplers[&sd].handle())))
    }

    /// Reads a rectangle of the colour buffer (after everything recorded), bottom row first,
    /// as RGBA8 (a 16-bit colour image's values rounded to 8 bits as Mesa rounds them;
    /// ffvk-gl reads such an image at 16 bits through `read_texture` where it can).
    pub(crate) fn read_back(&mut self, [x, y, w, h]: [i32; 4]) -> Result<Vec<u8>, RenderError> {
        let target = crate::drawables::read_target(&mut self.target, &mut self.drawables);
        let src = Self::read_source(target, &mut self.textures, self.current, None, None, false);
        // GL's RGBA order whatever the image's (a window's framebuffer may be BGRA).
        let format = src.as_ref().map_or(vk::Format::UNDEFINED, |(img, ..)| img.desc().format);
        let texel = if format == crate::textures::WIDE_FORMAT { 8 } else { 4 };
        let n = w.max(0) as usize * h.max(0) as usize * texel;
        self.ensure_readback(n)?;
        let rec = self.frames.recorder()?;
        let mut barriers = Vec::new();
        let target = crate::drawables::read_target(&mut self.target, &mut self.drawables);
        let src = Self::read_source(target, &mut self.textures, self.current, None, None, false);
        if let (Some((img, level, layer, _)), Some(buf)) = (src, &self.readback) {
            img.transition(Range::one(level, layer), Usage::TransferSrc, &mut barriers);
            rec.barriers(&barriers);
            rec.copy_image_to_buffer(img, level, layer, (x, y), (w as u32, h as u32), buf, 0);
        }
        self.frames.submit(Default::default())?;
        self.stats.submits += 1;
        self.frames.finish()?;
        let mapped = self.readback.as_ref().and_then(|b| b.mapped_ref()).map(|m| &m[..n]).unwrap_or_default();
        let mut pixels = if texel == 8 {
            let words = |c: &[u8]| [0, 1, 2, 3].map(|i| u16::from_le_bytes([c[2 * i], c[2 * i + 1]]));
            mapped.chunks_exact(8).flat_map(|c| ffvk_gl::wide::narrow8(words(c))).collect()
        } else {
            mapped.to_vec()
        };
        target::swap_red_blue(format, &mut pixels);
        Ok(pixels)
    }
}
