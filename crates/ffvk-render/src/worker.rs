//! Pipeline compilation off the drawing thread. A draw whose pipeline does not exist yet is
//! drawn with the general (uber) variant of its structure (`ffvk_shadergen::uber_structure`)
//! while a worker thread compiles the specialised pipeline (GLSL→SPIR-V, modules,
//! vkCreateGraphicsPipelines); the renderer swaps it in at the start of a later flush.
//! General pipelines themselves are built on the worker too, the first time a structure
//! and raster state is drawn (that draw still compiles its own pipeline synchronously).
//!
//! The worker has its own shaderc compiler and no VkPipelineCache (lavapipe's stores
//! nothing), so it shares no externally synchronised object with the drawing thread; the
//! device and the pipeline layout are only read. Dropping the worker joins the thread;
//! the results still queued are dropped (their Vulkan objects destroyed) before the device.

use std::collections::HashSet;
use std::sync::mpsc::{channel, Receiver, Sender};
use std::sync::Arc;
use std::thread::JoinHandle;

use ffvk_shadergen::{ShaderCompiler, Stage};
use ffvk_vk::{Device, GraphicsDesc, Pipeline, PipelineLayout, ShaderModule};

use crate::keys::PipelineKey;
use crate::RenderError;

/// How draws without a pipeline are drawn (`FFVK_UBER`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UberMode {
    /// Compile every pipeline synchronously on first use (the default, `FFVK_UBER=0`).
    /// On lavapipe the general variant's fragment shader runs several times slower than a
    /// specialised one and every swapped-in pipeline is compiled by llvmpipe at its first
    /// draw anyway (docs/PERFORMANCE.md, "New state combinations"), so hybrid is not the
    /// default there yet.
    Off,
    /// Draw with the general variant while the specialised pipeline compiles on the
    /// worker, then swap (`FFVK_UBER=1`).
    Hybrid,
    /// Draw every covered key with the general variant, never compiling specialised ones
    /// for them (`FFVK_UBER=force`; for tests comparing the two variants).
    Force,
}

impl UberMode {
    /// The mode `FFVK_UBER` asks for (`1`/`hybrid`, `force`; anything else or unset: off).
    pub fn from_env() -> Self {
        match std::env::var("FFVK_UBER").as_deref() {
            Ok("1" | "hybrid") => UberMode::Hybrid,
            Ok("force") => UberMode::Force,
            _ => UberMode::Off,
        }
    }
}

/// Where a stage's module comes from.
pub(crate) enum ModuleSource {
    /// Already created.
    Ready(Arc<ShaderModule>),
    /// SPIR-V known (from the disk cache): only the module is created.
    Spirv(Arc<[u32]>),
    /// GLSL to compile with these definitions; `cache_key` names the result in the disk cache.
    Compile { defines: Vec<(String, String)>, cache_key: String },
}

/// One pipeline to build.
pub(crate) struct Job {
    pub key: PipelineKey,
    /// The general variant (goes to the general pipeline table).
    pub uber: bool,
    pub vs: ModuleSource,
    pub fs: ModuleSource,
    pub desc: GraphicsDesc,
}

/// A stage module the worker made: the module, and the SPIR-V to save under its cache key
/// when it was compiled.
pub(crate) struct NewModule {
    pub module: Arc<ShaderModule>,
    pub compiled: Option<(String, Arc<[u32]>)>,
}

/// A finished job.
pub(crate) struct Done {
    pub key: PipelineKey,
    pub uber: bool,
    pub vs: Option<NewModule>,
    pub fs: Option<NewModule>,
    pub pipeline: Result<Pipeline, RenderError>,
}

/// The worker thread and what is in flight.
pub(crate) struct Worker {
    jobs: Option<Sender<Job>>,
    done: Receiver<Done>,
    thread: Option<JoinHandle<()>>,
    /// (pipeline key, general) of every job sent and not yet taken back.
    pub pending: HashSet<(PipelineKey, bool)>,
}

impl Worker {
    /// Starts the thread.
    pub fn new(device: &Arc<Device>, layout: &Arc<PipelineLayout>) -> std::io::Result<Self> {
        let (jobs, rx) = channel::<Job>();
        let (tx, done) = channel::<Done>();
        let (device, layout) = (device.clone(), layout.clone());
        let thread = std::thread::Builder::new().name("ffvk-pipelines".into()).spawn(move || {
            let mut compiler = None;
            for job in rx {
                let r = build(&device, &layout, &mut compiler, job);
                if tx.send(r).is_err() {
                    break;
                }
            }
        })?;
        Ok(Self { jobs: Some(jobs), done, thread: Some(thread), pending: HashSet::new() })
    }

    /// Queues a job (once per key; the caller checks `pending`).
    pub fn send(&mut self, job: Job) {
        self.pending.insert((job.key, job.uber));
        if let Some(tx) = &self.jobs {
            if tx.send(job).is_err() {
                log::warn!("ffvk: the pipeline worker stopped; pipelines compile on first use");
            }
        }
    }

    /// A finished job, if any (does not wait).
    pub fn try_take(&mut self) -> Option<Done> {
        let d = self.done.try_recv().ok()?;
        self.pending.remove(&(d.key, d.uber));
        Some(d)
    }

    /// Stops the thread after the jobs queued so far and returns their results.
    pub fn finish(&mut self) -> Vec<Done> {
        self.jobs = None;
        if let Some(t) = self.thread.take() {
            if t.join().is_err() {
                log::error!("ffvk: the pipeline worker panicked");
            }
        }
        let mut out = Vec::new();
        while let Some(d) = self.try_take() {
            out.push(d);
        }
        out
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        drop(self.finish());
    }
}

fn module(
    device: &Arc<Device>,
    compiler: &mut Option<ShaderCompiler>,
    stage: Stage,
    src: ModuleSource,
) -> Result<(Arc<ShaderModule>, Option<NewModule>), RenderError> {
    let (words, compiled) = match src {
        ModuleSource::Ready(m) => return Ok((m, None)),
        ModuleSource::Spirv(w) => (w, None),
        ModuleSource::Compile { defines, cache_key } => {
            let c = match compiler {
                Some(c) => c,
                None => compiler.insert(ShaderCompiler::new()?),
            };
            let file = match stage {
                Stage::Vertex => "ff.vert",
                Stage::Fragment => "ff.frag",
            };
            let w: Arc<[u32]> = c.compile(file, stage, &defines)?.into();
            (w.clone(), Some((cache_key, w)))
        }
    };
    let m = Arc::new(ShaderModule::new(device, &words)?);
    Ok((m.clone(), Some(NewModule { module: m, compiled })))
}

fn build(device: &Arc<Device>, layout: &PipelineLayout, compiler: &mut Option<ShaderCompiler>, job: Job) -> Done {
    let Job { key, uber, vs, fs, desc } = job;
    let (mut vs_new, mut fs_new) = (None, None);
    let pipeline = (|| -> Result<Pipeline, RenderError> {
        let (vs, v) = module(device, compiler, Stage::Vertex, vs)?;
        vs_new = v;
        let (fs, f) = module(device, compiler, Stage::Fragment, fs)?;
        fs_new = f;
        Ok(Pipeline::new(device, layout, &vs, &fs, &desc, None)?)
    })();
    Done { key, uber, vs: vs_new, fs: fs_new, pipeline }
}
