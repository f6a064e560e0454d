//! Window-system calls: EGL and GLX contexts, current-context switching and
//! frame boundaries. One ffvk context per traced context, created when the
//! trace first makes it current (so contexts that never render cost nothing).

use std::time::{Duration, Instant};

use ffvk::{ContextExt, MessageLog};
use ffvk_gl::Gl;

use crate::args::{Args, ReplayError, Result};
use crate::dispatch::GlState;

/// Key of the context made up for GL calls that arrive with no context current
/// (a trace that starts mid-program, or one without window-system calls).
const IMPLICIT: u64 = u64::MAX;

/// A traced context and its ffvk stand-in.
#[derive(Default)]
struct Slot {
    ctx: Option<ffvk::Context>,
    st: GlState,
}

/// What a window-system call amounts to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum WsOutcome {
    /// Context bookkeeping done.
    Done,
    /// No effect on rendering (queries, configuration, surfaces).
    Harmless,
    /// A buffer swap: the end of a frame.
    Frame,
    /// Something ffvk cannot reproduce (label for the coverage report).
    Unsupported(String),
}

/// All contexts of the replay.
pub struct Contexts {
    // Programs have a handful of contexts and threads: small vectors
    // searched linearly beat hashing on every call.
    slots: Vec<(u64, Slot)>,
    /// Current context per traced thread (make-current is per thread).
    current: Vec<(u32, u64)>,
    /// Index in `slots` of the context current on `cached.0`, the thread of
    /// the previous GL call (dropped whenever a context is made current,
    /// created or destroyed).
    cached: Option<(u32, usize)>,
    /// Thread of the call being replayed.
    pub thread: u32,
    /// Default framebuffer size of every context.
    pub size: (u32, u32),
    /// `--validation`/`--no-validation`, when given.
    validation: Option<bool>,
    /// Whether the contexts run under the validation layer (known once one exists).
    pub validated: Option<bool>,
    /// Validation logs of every context created (checked after they are dropped).
    logs: Vec<MessageLog>,
    /// Time spent creating ffvk contexts (kept out of benchmark timings).
    pub setup_time: Duration,
    /// Set once a GL call needed the implicit context.
    pub used_implicit: bool,
}

impl Contexts {
    /// No contexts yet; `size` is the default framebuffer size.
    pub fn new(size: (u32, u32), validation: Option<bool>) -> Self {
        Contexts {
            slots: Vec::new(),
            current: Vec::new(),
            cached: None,
            thread: 0,
            size,
            validation,
            validated: None,
            logs: Vec::new(),
            setup_time: Duration::ZERO,
            used_implicit: false,
        }
    }

    /// Handles an EGL/GLX (or frame-marker) call; `None` for other calls.
    pub fn window_call(&mut self, a: &Args) -> Result<Option<WsOutcome>> {
        let name = &*a.call.name;
        // Argument index of the share context, for each creation call.
        let share_arg = match name {
            "eglCreateContext" | "glXCreateContextAttribsARB" | "glXCreateContext" => Some(2),
            "glXCreateNewContext" => Some(3),
            _ => None,
        };
        if let Some(share_arg) = share_arg {
            let Some(handle) = a.ret_handle().filter(|&h| h != 0) else { return Ok(Some(WsOutcome::Done)) };
            self.slot_index(handle);
            if a.handle(share_arg).unwrap_or(0) != 0 {
                // ffvk contexts cannot share objects: the second context will
                // not see the first one's textures and lists.
                return Ok(Some(WsOutcome::Unsupported(format!("{name} (shared objects)"))));
            }
            return Ok(Some(WsOutcome::Done));
        }
        let ctx_arg = match name {
            "eglMakeCurrent" | "glXMakeContextCurrent" => Some(3),
            "glXMakeCurrent" => Some(2),
            _ => None,
        };
        if let Some(ctx_arg) = ctx_arg {
            // A call that failed in the traced program changed nothing.
            if a.call.ret.as_ref().and_then(|v| v.as_bool()) == Some(false) {
                return Ok(Some(WsOutcome::Done));
            }
            let handle = a.handle(ctx_arg)?;
            self.cached = None;
            let thread = self.thread;
            self.current.retain(|(t, _)| *t != thread);
            if handle != 0 {
                self.current.push((thread, handle));
                self.slot_index(handle);
            }
            return Ok(Some(WsOutcome::Done));
        }
        Ok(Some(match name {
            "eglDestroyContext" | "glXDestroyContext" => {
                let handle = a.handle(1)?;
                self.cached = None;
                if let Some(i) = self.slots.iter().position(|(h, _)| *h == handle) {
                    let (_, mut slot) = self.slots.remove(i);
                    if let Some(ctx) = slot.ctx.as_mut() {
                        ctx.finish();
                    }
                }
                self.current.retain(|(_, h)| *h != handle);
                WsOutcome::Done
            }
            "eglSwapBuffers"
            | "eglSwapBuffersWithDamageEXT"
            | "eglSwapBuffersWithDamageKHR"
            | "glXSwapBuffers"
            | "glFrameTerminatorGREMEDY" => WsOutcome::Frame,
            // These create GL content from outside GL.
            "eglBindTexImage"
            | "eglReleaseTexImage"
            | "eglCreateImage"
            | "eglCreateImageKHR"
            | "eglCopyBuffers"
            | "glXUseXFont"
            | "glXBindTexImageEXT"
            | "glXReleaseTexImageEXT"
            | "glXCopyContext" => WsOutcome::Unsupported(name.to_string()),
            _ if name.starts_with("egl") || name.starts_with("glX") => WsOutcome::Harmless,
            _ => return Ok(None),
        }))
    }

    /// The current context, created on first use.
    pub fn current(&mut self) -> Result<(&mut dyn Gl, &mut GlState)> {
        let index = match self.cached {
            Some((thread, i)) if thread == self.thread => i,
            _ => {
                let thread = self.thread;
                let key = match self.current.iter().find(|(t, _)| *t == thread) {
                    Some(&(_, key)) => key,
                    None => {
                        self.used_implicit = true;
                        self.current.push((thread, IMPLICIT));
                        IMPLICIT
                    }
                };
                let i = self.slot_index(key);
                self.cached = Some((thread, i));
                i
            }
        };
        if self.slots[index].1.ctx.is_none() {
            self.create(index)?;
        }
        let slot = &mut self.slots[index].1;
        let Slot { ctx, st } = slot;
        st.default_size = (self.size.0 as i32, self.size.1 as i32);
        let ctx = ctx.as_mut().ok_or_else(|| ReplayError { call: None, what: "no ffvk context".into() })?;
        Ok((ctx as &mut dyn Gl, st))
    }

    /// Creates the context of slot `index`. Out of line and cold: inlined, its locals (the
    /// context's options and creation) gave [`current`](Self::current), which runs for
    /// every call, a frame of several pages, probed page by page on each call.
    #[cold]
    #[inline(never)]
    fn create(&mut self, index: usize) -> Result<()> {
        let slot = &mut self.slots[index].1;
        let started = Instant::now();
        // A flag wins; otherwise Options::new's default stands, which is
        // FFVK_VALIDATION=0/1 or, without it, the build profile (README).
        let mut opts = ffvk::Options::new(self.size.0, self.size.1);
        if let Some(v) = self.validation {
            opts.validation = v;
            opts.require_validation = v;
        }
        if opts.validation && self.validated.is_none() {
            // Messages are recorded for the report and also printed the
            // moment they arrive, so a crash later keeps them.
            ffvk_vk::set_message_echo(true);
            eprintln!("ffvk-replay: running under the Vulkan validation layer (synchronization validation on)");
        }
        self.validated = Some(opts.validation);
        let ctx = ffvk::create(&opts)
            .map_err(|e| ReplayError { call: None, what: format!("cannot create an ffvk context: {e}") })?;
        self.logs.push(ctx.messages());
        slot.ctx = Some(ctx);
        self.setup_time += started.elapsed();

        Ok(())
    }

    /// Whether the current thread has a context current.
    pub fn has_current(&self) -> bool {
        self.current.iter().any(|(t, _)| *t == self.thread)
    }

    /// Index of the slot of context `handle`, made when new.
    fn slot_index(&mut self, handle: u64) -> usize {
        match self.slots.iter().position(|(h, _)| *h == handle) {
            Some(i) => i,
            None => {
                self.slots.push((handle, Slot::default()));
                self.slots.len() - 1
            }
        }
    }

    /// Waits for all contexts' work.
    pub fn finish_all(&mut self) {
        for (_, slot) in &mut self.slots {
            if let Some(ctx) = slot.ctx.as_mut() {
                ctx.finish();
            }
        }
    }

    /// Drops every context, then returns the validation problems they logged
    /// (some, like leaks, are only reported at device destruction).
    pub fn close(mut self) -> Vec<String> {
        self.slots.clear();
        self.logs
            .iter()
            .flat_map(|l| l.problems())
            .map(|m| format!("{:?} {}: {}", m.severity, m.id_name, m.text))
            .collect()
    }
}
