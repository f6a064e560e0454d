//! The frame-time benchmark: ffvk against real GL on Mesa (llvmpipe, zink) and a hand-written
//! ash floor, on the same scenes. See `docs/PERFORMANCE.md`.

pub mod chart;
pub mod floor;
pub mod scenes;
pub mod stall;

use ffvk::Gl;
use scenes::{Scene, SceneId, H, W};
use std::time::Instant;

/// What renders a scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Backend {
    /// ffvk (lavapipe), `validation: false`.
    Ffvk,
    /// Mesa GL, llvmpipe.
    Llvmpipe,
    /// Mesa GL on Vulkan (zink over lavapipe).
    Zink,
    /// The hand-written ash program (scene (a) only).
    Floor,
}

impl Backend {
    /// In the order the bench interleaves them.
    pub const ALL: [Backend; 4] = [Backend::Ffvk, Backend::Llvmpipe, Backend::Zink, Backend::Floor];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Ffvk => "ffvk",
            Backend::Llvmpipe => "llvmpipe",
            Backend::Zink => "zink",
            Backend::Floor => "floor",
        }
    }

    /// Parses a command-line name.
    pub fn parse(s: &str) -> Option<Backend> {
        Backend::ALL.into_iter().find(|b| b.name() == s)
    }

    /// Whether this backend has an implementation of `scene`.
    /// The floor is scene (a)'s only (its variants compare against scene (a)'s floor run);
    /// `a-native` is ffvk's own API.
    pub fn supports(self, scene: SceneId) -> bool {
        match scene {
            SceneId::A => true,
            SceneId::ANative => self == Backend::Ffvk,
            _ => self != Backend::Floor,
        }
    }
}

/// A ffvk context for the benchmark: `W`×`H`, no validation.
pub fn ffvk_context() -> Result<ffvk::Context, String> {
    ffvk::create(&ffvk::Options { validation: false, ..ffvk::Options::new(W, H) }).map_err(|e| e.to_string())
}

/// A GL context (boxed) for a GL backend; must be the only driver used by this process.
pub fn gl_context(backend: Backend) -> Result<Box<dyn Gl>, String> {
    let driver = match backend {
        Backend::Ffvk => return ffvk_context().map(|c| Box::new(c) as Box<dyn Gl>),
        Backend::Llvmpipe => ffvk_ref::Driver::Llvmpipe,
        Backend::Zink => ffvk_ref::Driver::Zink,
        Backend::Floor => return Err("the floor is not a GL".into()),
    };
    let g = ffvk_ref::RefGl::new_with_driver(W, H, driver).map_err(|e| e.to_string())?;
    let renderer = g.renderer();
    if !renderer.to_lowercase().starts_with(driver.name()) {
        return Err(format!("asked for {} but GL_RENDERER is {renderer}", driver.name()));
    }
    Ok(Box::new(g))
}

/// One child run: milliseconds per frame over `frames` timed frames after `warmup`.
#[derive(Clone, Debug)]
pub struct Measurement {
    /// Mean wall-clock milliseconds per timed frame (each closed by finish()).
    pub ms_per_frame: f64,
    /// The first (cold) frame, for reference: shader and pipeline compiles happen there.
    pub first_frame_ms: f64,
    /// ffvk only: the renderer's counters per timed frame.
    pub stats: Option<FrameStats>,
}

/// `ffvk::Stats` per frame (differences over the timed frames / frames).
#[derive(Clone, Copy, Debug, Default)]
pub struct FrameStats {
    /// GL draws (glEnd etc.) recorded per frame.
    pub gl_draws: f64,
    /// Vulkan draws issued per frame, after batching.
    pub vk_draws: f64,
    /// Dynamic renderings begun per frame.
    pub renderings: f64,
    /// Queue submissions per frame.
    pub submits: f64,
    /// glCopyTexImage2D calls turned into render-to-texture per frame.
    pub elided_copies: f64,
    /// Pipelines created per frame (0 in steady state).
    pub pipelines: f64,
}

impl FrameStats {
    fn between(a: ffvk::Stats, b: ffvk::Stats, frames: u32) -> FrameStats {
        let n = frames.max(1) as f64;
        let d = |x: u64, y: u64| (y - x) as f64 / n;
        FrameStats {
            gl_draws: d(a.gl_draws, b.gl_draws),
            vk_draws: d(a.vk_draws, b.vk_draws),
            renderings: d(a.renderings, b.renderings),
            submits: d(a.submits, b.submits),
            elided_copies: d(a.elided_copies, b.elided_copies),
            pipelines: d(a.pipelines, b.pipelines),
        }
    }

    /// `key=value` words, as the child prints them.
    pub fn to_words(&self) -> String {
        format!(
            "gl_draws={} vk_draws={} renderings={} submits={} elided_copies={} pipelines={}",
            self.gl_draws, self.vk_draws, self.renderings, self.submits, self.elided_copies, self.pipelines
        )
    }
}

/// Runs `scene` on `backend` in this process: set-up, `warmup` frames, `frames` timed.
pub fn measure(backend: Backend, scene: SceneId, warmup: u32, frames: u32) -> Result<Measurement, String> {
    let timed = |frame: &mut dyn FnMut() -> Result<(), String>| -> Result<Measurement, String> {
        let t = Instant::now();
        frame()?;
        let first_frame_ms = t.elapsed().as_secs_f64() * 1e3;
        for _ in 1..warmup.max(1) {
            frame()?;
        }
        let t = Instant::now();
        steady_frames(frame, frames)?;
        Ok(Measurement {
            ms_per_frame: t.elapsed().as_secs_f64() * 1e3 / frames.max(1) as f64,
            first_frame_ms,
            stats: None,
        })
    };
    if !backend.supports(scene) {
        return Err(format!("{} has no scene {}", backend.name(), scene.letter()));
    }
    match backend {
        Backend::Floor => {
            let mut f = floor::Floor::new(false)?;
            timed(&mut || f.frame())
        }
        Backend::Ffvk => {
            let mut ctx = ffvk_context()?;
            let mut s = Scene::new(&mut ctx, scene);
            ctx.finish();
            let cell = std::cell::RefCell::new(ctx);
            let before = std::cell::Cell::new(None);
            let mut n = 0u32;
            let mut m = timed(&mut || {
                let mut ctx = cell.borrow_mut();
                // The counters at the start of the first timed frame.
                n += 1;
                if n == warmup.max(1) + 1 {
                    before.set(Some(ctx.backend().stats()));
                }
                s.frame_ffvk(&mut ctx)?;
                ctx.finish();
                Ok(())
            })?;
            let after = cell.borrow().backend().stats();
            m.stats = before.get().map(|b| FrameStats::between(b, after, frames));
            Ok(m)
        }
        _ => {
            let mut g = gl_context(backend)?;
            let mut s = Scene::new(&mut *g, scene);
            g.finish();
            timed(&mut || {
                s.frame(&mut *g);
                g.finish();
                Ok(())
            })
        }
    }
}

/// The timed frames, in a function of their own so that a profiler can collect just them
/// (`valgrind --tool=callgrind --toggle-collect=ffvk_bench::steady_frames`).
#[inline(never)]
pub fn steady_frames(frame: &mut dyn FnMut() -> Result<(), String>, frames: u32) -> Result<(), String> {
    for _ in 0..frames {
        frame()?;
    }
    Ok(())
}

/// The median of `v` (NaN when empty).
pub fn median(v: &[f64]) -> f64 {
    let mut v: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}
