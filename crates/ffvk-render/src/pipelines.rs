//! Pipelines on first use. A draw whose pipeline exists uses it. Otherwise, when the
//! general (uber) variant covers its key (`ffvk_shadergen::uber_structure`) and the general
//! pipeline of its structure and raster state exists, the draw uses that and the
//! specialised pipeline is queued on the compile thread (`worker`), to be swapped in at a
//! later flush. Else the specialised pipeline is compiled here, synchronously, and the
//! general one is queued so that the next new combination of the same structure finds it.
//!
//! The counters (`Stats::pipelines`, `vertex_shaders`, `fragment_shaders`) count
//! specialised pipelines and modules when they are asked for — compiled here or queued —
//! so they do not depend on the worker's timing.

use std::sync::Arc;

use ffvk_gl::cmd::{Prim, Vertex};
use ffvk_shadergen::{
    fragment_defines, uber_fragment_defines, uber_structure, uber_uses_attribute, uber_vertex_defines, vertex_defines,
    Stage, MAX_UNITS,
};
use ffvk_vk::{vk, GraphicsDesc, Pipeline, ShaderModule, VertexAttribute};

use crate::keys::PipelineKey;
use crate::worker::{Done, Job, ModuleSource, UberMode, Worker};
use crate::{conv, RenderError, Renderer};

fn vertex_attributes(uses: &dyn Fn(u32) -> bool) -> Vec<VertexAttribute> {
    use std::mem::offset_of;
    let f4 = vk::Format::R32G32B32A32_SFLOAT;
    let at = |o: usize| o as u32;
    let mut a = vec![
        VertexAttribute { location: 0, format: f4, offset: at(offset_of!(Vertex, position)) },
        VertexAttribute { location: 1, format: vk::Format::R32G32B32_SFLOAT, offset: at(offset_of!(Vertex, normal)) },
        VertexAttribute { location: 2, format: f4, offset: at(offset_of!(Vertex, color)) },
    ];
    for i in 0..MAX_UNITS as u32 {
        let offset = at(offset_of!(Vertex, tex)) + 16 * i;
        a.push(VertexAttribute { location: 3 + i, format: f4, offset });
    }
    use ffvk_gl::key::{FOG_COORD_LOCATION, SECONDARY_LOCATION};
    let (f3, f1) = (vk::Format::R32G32B32_SFLOAT, vk::Format::R32_SFLOAT);
    a.push(VertexAttribute { location: SECONDARY_LOCATION, format: f3, offset: at(offset_of!(Vertex, secondary)) });
    a.push(VertexAttribute { location: FOG_COORD_LOCATION, format: f1, offset: at(offset_of!(Vertex, fog_coord)) });
    // Bind only what the shader reads: unread attributes draw a validation warning.
    a.retain(|v| uses(v.location));
    a
}

impl Renderer {
    /// The pipeline a draw with `key` uses now: the key in its table, and whether that is
    /// the general table.
    pub(crate) fn pipeline_for(&mut self, key: PipelineKey) -> Result<(PipelineKey, bool), RenderError> {
        if self.pipelines.contains_key(&key) {
            return Ok((key, false));
        }
        let general = match self.uber_mode {
            UberMode::Off => None,
            UberMode::Hybrid | UberMode::Force => {
                uber_structure(&key.shader).map(|shader| PipelineKey { shader, ..key })
            }
        };
        if let Some(gk) = general {
            if self.uber_pipelines.contains_key(&gk) {
                if self.uber_mode == UberMode::Force || self.queue_specialised(&key) {
                    return Ok((gk, true));
                }
            } else if self.uber_mode == UberMode::Force {
                let p = self.create_uber_pipeline(&gk)?;
                self.uber_pipelines.insert(gk, p);
                return Ok((gk, true));
            } else {
                self.queue_uber(&gk);
            }
        }
        let p = self.create_pipeline(&key)?;
        self.pipelines.insert(key, p);
        self.stats.pipelines += 1;
        Ok((key, false))
    }

    /// Takes back what the compile thread finished; whether there was anything.
    pub(crate) fn take_finished(&mut self) -> bool {
        let mut any = false;
        while let Some(d) = self.worker.as_mut().and_then(Worker::try_take) {
            self.integrate(d);
            any = true;
        }
        any
    }

    /// Files a finished job: its modules, its SPIR-V in the disk cache, its pipeline.
    pub(crate) fn integrate(&mut self, d: Done) {
        let (vk_, fk) = (d.key.shader.vs, d.key.shader.fs);
        for (stage, m) in [(Stage::Vertex, d.vs), (Stage::Fragment, d.fs)] {
            let Some(m) = m else { continue };
            if let (Some((name, words)), Some(cache)) = (&m.compiled, self.disk_cache.as_mut()) {
                cache.put_spirv(name, words);
            }
            match (stage, d.uber) {
                (Stage::Vertex, false) => self.vs_modules.entry(vk_).or_insert(m.module),
                (Stage::Fragment, false) => self.fs_modules.entry(fk).or_insert(m.module),
                (Stage::Vertex, true) => self.uber_vs_modules.entry(vk_).or_insert(m.module),
                (Stage::Fragment, true) => self.uber_fs_modules.entry(fk).or_insert(m.module),
            };
        }
        if !d.uber {
            self.pending_vs.remove(&vk_);
            self.pending_fs.remove(&fk);
        }
        match (d.pipeline, d.uber) {
            (Ok(p), true) => {
                self.uber_pipelines.insert(d.key, p);
            }
            (Ok(p), false) => {
                self.pipelines.insert(d.key, p);
                self.stats.async_pipelines += 1;
            }
            (Err(e), uber) => {
                // The draw compiles it synchronously next time, reporting the error there.
                log::warn!("ffvk: background pipeline compile failed ({e}); compiling on first use");
                if uber {
                    self.uber_mode = UberMode::Off;
                } else {
                    self.uber_failed.insert(d.key);
                }
            }
        }
    }

    /// The compile thread, started on first use (None if it cannot start).
    fn worker(&mut self) -> Option<&mut Worker> {
        if self.worker.is_none() {
            match Worker::new(&self.device, &self.layout) {
                Ok(w) => self.worker = Some(w),
                Err(e) => {
                    log::warn!("ffvk: no pipeline compile thread ({e}); pipelines compile on first use");
                    self.uber_mode = UberMode::Off;
                }
            }
        }
        self.worker.as_mut()
    }

    fn source(
        &mut self,
        stage: Stage,
        defines: Vec<(String, String)>,
        ready: Option<&Arc<ShaderModule>>,
    ) -> ModuleSource {
        if let Some(m) = ready {
            return ModuleSource::Ready(m.clone());
        }
        let cache_key = crate::disk_cache::spirv_key(stage, &defines);
        if let Some(words) = self.disk_cache.as_mut().and_then(|c| c.spirv(&cache_key)) {
            return ModuleSource::Spirv(words.into());
        }
        ModuleSource::Compile { defines, cache_key }
    }

    /// Queues the specialised pipeline of `key`; false when it must be compiled here.
    fn queue_specialised(&mut self, key: &PipelineKey) -> bool {
        if self.uber_failed.contains(key) || self.worker().is_none() {
            return false;
        }
        if self.worker.as_ref().is_some_and(|w| w.pending.contains(&(*key, false))) {
            return true;
        }
        let (vk_, fk) = (key.shader.vs, key.shader.fs);
        if !self.vs_modules.contains_key(&vk_) && self.pending_vs.insert(vk_) {
            self.stats.vertex_shaders += 1;
        }
        if !self.fs_modules.contains_key(&fk) && self.pending_fs.insert(fk) {
            self.stats.fragment_shaders += 1;
        }
        self.stats.pipelines += 1;
        let vs_ready = self.vs_modules.get(&vk_).cloned();
        let fs_ready = self.fs_modules.get(&fk).cloned();
        let vs = self.source(Stage::Vertex, vertex_defines(&vk_), vs_ready.as_ref());
        let fs = self.source(Stage::Fragment, fragment_defines(&fk), fs_ready.as_ref());
        let shader = key.shader;
        let desc = self.graphics_desc(key, &|l| shader.uses_attribute(l));
        if let Some(w) = self.worker.as_mut() {
            w.send(Job { key: *key, uber: false, vs, fs, desc });
        }
        true
    }

    /// Queues the general pipeline of a structure key (once).
    fn queue_uber(&mut self, gk: &PipelineKey) {
        match self.worker() {
            Some(w) if !w.pending.contains(&(*gk, true)) => {}
            _ => return,
        }
        let vs_ready = self.uber_vs_modules.get(&gk.shader.vs).cloned();
        let fs_ready = self.uber_fs_modules.get(&gk.shader.fs).cloned();
        let vs = self.source(Stage::Vertex, uber_vertex_defines(&gk.shader), vs_ready.as_ref());
        let fs = self.source(Stage::Fragment, uber_fragment_defines(&gk.shader), fs_ready.as_ref());
        let shader = gk.shader;
        let desc = self.graphics_desc(gk, &|l| uber_uses_attribute(&shader, l));
        if let Some(w) = self.worker.as_mut() {
            w.send(Job { key: *gk, uber: true, vs, fs, desc });
        }
    }

    /// The general pipeline of a structure key, compiled here (`UberMode::Force`).
    fn create_uber_pipeline(&mut self, gk: &PipelineKey) -> Result<Pipeline, RenderError> {
        let s = gk.shader;
        if !self.uber_vs_modules.contains_key(&s.vs) {
            let d = uber_vertex_defines(&s);
            let words = self.spirv(Stage::Vertex, &d, |c| c.compile("ff.vert", Stage::Vertex, &d).map(Into::into))?;
            self.uber_vs_modules.insert(s.vs, Arc::new(ShaderModule::new(&self.device, &words)?));
        }
        if !self.uber_fs_modules.contains_key(&s.fs) {
            let d = uber_fragment_defines(&s);
            let words =
                self.spirv(Stage::Fragment, &d, |c| c.compile("ff.frag", Stage::Fragment, &d).map(Into::into))?;
            self.uber_fs_modules.insert(s.fs, Arc::new(ShaderModule::new(&self.device, &words)?));
        }
        let desc = self.graphics_desc(gk, &|l| uber_uses_attribute(&s, l));
        let (vs, fs) = (&self.uber_vs_modules[&s.vs], &self.uber_fs_modules[&s.fs]);
        Ok(Pipeline::new(&self.device, &self.layout, vs, fs, &desc, self.pipeline_cache.as_ref())?)
    }

    /// The specialised pipeline of `key`, compiled on this thread.
    fn create_pipeline(&mut self, key: &PipelineKey) -> Result<Pipeline, RenderError> {
        if !self.vs_modules.contains_key(&key.shader.vs) {
            let vk_key = key.shader.vs;
            let defines = ffvk_shadergen::vertex_defines(&vk_key);
            let vs = self.spirv(Stage::Vertex, &defines, |c| c.vertex_spirv(&vk_key))?;
            let t = std::time::Instant::now();
            self.vs_modules.insert(key.shader.vs, Arc::new(ShaderModule::new(&self.device, &vs)?));
            self.stats.module_ns += t.elapsed().as_nanos() as u64;
            if !self.pending_vs.contains(&key.shader.vs) {
                self.stats.vertex_shaders += 1;
            }
        }
        if !self.fs_modules.contains_key(&key.shader.fs) {
            let fk = key.shader.fs;
            let defines = ffvk_shadergen::fragment_defines(&fk);
            let fs = self.spirv(Stage::Fragment, &defines, |c| c.fragment_spirv(&fk))?;
            let t = std::time::Instant::now();
            self.fs_modules.insert(key.shader.fs, Arc::new(ShaderModule::new(&self.device, &fs)?));
            self.stats.module_ns += t.elapsed().as_nanos() as u64;
            if !self.pending_fs.contains(&key.shader.fs) {
                self.stats.fragment_shaders += 1;
            }
        }
        let (vs, fs) = (&self.vs_modules[&key.shader.vs], &self.fs_modules[&key.shader.fs]);
        let shader = key.shader;
        let desc = self.graphics_desc(key, &|l| shader.uses_attribute(l));
        let cache = self.pipeline_cache.as_ref();
        let t = std::time::Instant::now();
        let p = Pipeline::new(&self.device, &self.layout, vs, fs, &desc, cache)?;
        self.stats.pipeline_ns += t.elapsed().as_nanos() as u64;
        Ok(p)
    }

    /// SPIR-V of one stage, named in the disk cache by its `defines`: from the cache when it
    /// has it (no shaderc), else from `compile` and saved there.
    pub(crate) fn spirv(
        &mut self,
        stage: Stage,
        defines: &[(String, String)],
        compile: impl FnOnce(&mut ffvk_shadergen::ShaderCompiler) -> Result<Arc<[u32]>, ffvk_shadergen::ShaderError>,
    ) -> Result<Arc<[u32]>, RenderError> {
        let t = std::time::Instant::now();
        let Some(cache) = self.disk_cache.as_mut() else {
            let words = compile(&mut self.compiler)?;
            self.stats.shaderc_ns += t.elapsed().as_nanos() as u64;
            return Ok(words);
        };
        let text = crate::disk_cache::spirv_key(stage, defines);
        if let Some(words) = cache.spirv(&text) {
            return Ok(words.into());
        }
        let t = std::time::Instant::now();
        let words = compile(&mut self.compiler)?;
        self.stats.shaderc_ns += t.elapsed().as_nanos() as u64;
        cache.put_spirv(&text, &words);
        Ok(words)
    }

    /// The fixed state of `key`'s pipeline; `uses` says which vertex attributes its
    /// vertex shader reads.
    fn graphics_desc(&self, key: &PipelineKey, uses: &dyn Fn(u32) -> bool) -> GraphicsDesc {
        let r = &key.raster;
        let caps = self.device.caps();
        let lines = matches!(key.prim, Prim::Lines | Prim::LineStrip)
            || (key.prim == Prim::Triangles && r.polygon_mode[0] == ffvk_gl::enums::PolygonMode::Line);
        GraphicsDesc {
            topology: conv::topology(key.prim),
            polygon_mode: if key.prim == Prim::Triangles { conv::polygon_mode(r) } else { vk::PolygonMode::FILL },
            // GL: without a depth buffer the test always passes; with the test off, depth is
            // not written either.
            depth_test: r.depth_test && key.depth,
            depth_write: r.depth_test && r.depth_mask && key.depth,
            depth_compare: conv::compare(r.depth_func),
            // GL: an enabled logic op replaces blending (GL 2.1 §4.1.10).
            blend: if r.logic_op.is_some() { None } else { conv::blend(r.blend) },
            logic_op: r.logic_op.map(conv::logic_op),
            stencil: conv::stencil(r.stencil),
            stencil_format: if key.stencil { key.ds_format } else { vk::Format::UNDEFINED },
            color_write: conv::color_mask(r.color_mask),
            color_format: key.color_format,
            depth_format: if key.depth { key.ds_format } else { vk::Format::UNDEFINED },
            stride: std::mem::size_of::<Vertex>() as u32,
            attributes: vertex_attributes(uses),
            provoking_last: caps.provoking_vertex_last && !r.provoking_first,
            negative_one_to_one: caps.depth_clip_control,
            // GL offsets polygons only (in the mode its enable names), never line or point
            // primitives.
            depth_bias: if key.prim == Prim::Triangles {
                r.depth_bias.map(|b| conv::depth_bias(b, key.ds_format))
            } else {
                None
            },
            bresenham_lines: caps.bresenham_lines && lines,
            stippled_lines: r.line_stipple && lines,
            smooth_lines: r.line_smooth && lines,
        }
    }
}
