//! The replay loop: read calls, route them to the window-system layer or
//! the GL dispatch tables, take snapshots, and fill the report.

use std::sync::atomic::{AtomicU32, Ordering};
use std::time::Instant;

use ffvk_trace::{Call, TraceReader};

use crate::args::{Args, ReplayError};
use crate::callset::{CallKind, CallSet};
use crate::cli::Options;
use crate::contexts::{Contexts, WsOutcome};
use crate::dispatch::{self, immediate, Outcome};
use crate::report::{Mismatch, QueryMismatch, Report};
use crate::{drawable, snapshot};

/// Size used when neither `--size` nor the trace says (glretrace's default window).
pub const FALLBACK_SIZE: (u32, u32) = (1024, 768);

/// Number of the call being replayed (for reporting a panic inside ffvk).
pub static CURRENT_CALL: AtomicU32 = AtomicU32::new(u32::MAX);

/// Why a replay stopped early.
#[derive(Debug)]
pub enum Failure {
    /// Could not set up (no Vulkan device, unwritable snapshot path): exit 1.
    Setup(String),
    /// The trace is unreadable, corrupt or inconsistent: exit 2.
    Trace(String),
}

/// Calls glretrace's `draw` keyword covers.
fn is_draw(base: &str) -> bool {
    matches!(
        base,
        "glEnd"
            | "glDrawArrays"
            | "glDrawElements"
            | "glDrawRangeElements"
            | "glCallList"
            | "glCallLists"
            | "glDrawPixels"
            | "glClear"
    ) || base.starts_with("glRect")
}

/// A reader error, with the last complete call added when the error lies
/// between calls (the container layer cannot know the call number).
fn trace_error(e: &ffvk_trace::Error, last: Option<u32>) -> String {
    match (e.location(), last) {
        (Some(l), _) if l.call.is_some() => e.to_string(),
        (Some(_), Some(no)) => format!("{e}; the last complete call was {no}"),
        (Some(_), None) => format!("{e}; no call could be read"),
        (None, _) => e.to_string(),
    }
}

/// What a function signature's calls are, decided once per signature (the
/// name tests are too slow to repeat on every call of a large trace).
#[derive(Clone, Copy)]
enum Route {
    /// EGL/GLX and frame markers: [`Contexts::window_call`].
    Window,
    /// Not GL (apitrace's own fake calls).
    NotGl,
    /// A GL call: the length of its suffix-free name, its snapshot kind, the
    /// dispatch area that took it last ([`dispatch::gl_call_hinted`]) and, for
    /// the per-vertex attribute calls, their parsed form (replayed without
    /// going through the name tables).
    Gl { base_len: usize, kind: CallKind, area: Option<u8>, attr: Option<immediate::Form> },
}

impl Route {
    fn of(name: &str) -> Route {
        if name.starts_with("egl") || name.starts_with("glX") || name == "glFrameTerminatorGREMEDY" {
            return Route::Window;
        }
        if !name.starts_with("gl") {
            return Route::NotGl;
        }
        let base = dispatch::base_name(name);
        let kind = CallKind { frame: false, draw: is_draw(base), fbo: base == "glBindFramebuffer" };
        Route::Gl { base_len: base.len(), kind, area: None, attr: immediate::form_of(base) }
    }
}

/// Signature ids below this have their route cached (apitrace numbers them densely).
const ROUTED_IDS: u64 = 1 << 14;

struct Replayer<'o> {
    /// Routes by function signature id (ids are the same in every pass).
    routes: Vec<Option<Route>>,
    opts: &'o Options,
    /// Where snapshots go: the call set and the file prefix.
    snapshots: Option<(CallSet, String)>,
    contexts: Contexts,
    report: Report,
    first_pass: bool,
    /// Calls the trace never left (the reader hands them out incomplete).
    incomplete: u64,
}

/// Replays the trace `opts` names.
pub fn run(opts: &Options) -> Result<Report, Failure> {
    // Opening first gives a clear error for a missing or non-trace file
    // before anything else happens.
    TraceReader::open(&opts.trace)
        .map_err(|e| Failure::Trace(format!("{}: {}", opts.trace.display(), trace_error(&e, None))))?;
    let size = opts.size.or_else(|| drawable::scan(&opts.trace)).unwrap_or(FALLBACK_SIZE);
    let snapshots = match (&opts.callset, &opts.prefix) {
        _ if opts.benchmark => None,
        (None, None) => None,
        (set, prefix) => Some((set.clone().unwrap_or_else(CallSet::frames), prefix.clone().unwrap_or_default())),
    };
    let mut r = Replayer {
        routes: Vec::new(),
        opts,
        snapshots,
        contexts: Contexts::new(size, opts.validation),
        report: Report { size, ..Report::default() },
        first_pass: true,
        incomplete: 0,
    };
    let started = Instant::now();
    let outcome = r.passes();
    r.contexts.finish_all();
    let secs = (started.elapsed().saturating_sub(r.contexts.setup_time)).as_secs_f64();
    if r.contexts.used_implicit {
        eprintln!("note: GL calls with no context current were replayed on an implicit {}x{} context", size.0, size.1);
    }
    let frames = r.report.frames;
    let fps = if secs > 0.0 { frames as f64 / secs } else { 0.0 };
    let mut report = r.report;
    report.validated = r.contexts.validated;
    report.validation = r.contexts.close();
    outcome?;
    // glretrace's closing line, which scripts parse.
    println!("Rendered {frames} frames in {secs:.6} secs, average of {fps:.4} fps");
    Ok(report)
}

impl Replayer<'_> {
    fn passes(&mut self) -> Result<(), Failure> {
        for pass in 0..=self.opts.loops {
            self.first_pass = pass == 0;
            let mut reader = TraceReader::open(&self.opts.trace)
                .map_err(|e| Failure::Trace(format!("{}: {e}", self.opts.trace.display())))?;
            let mut last = None;
            // The reader's errors name the call and byte offset; one
            // between calls gets the last call read, for orientation.
            // Calls are lent (`next_call_ref`): the reader recycles each when the next is
            // read, so the loop moves and allocates nothing per call.
            while let Some(call) = reader.next_call_ref().map_err(|e| Failure::Trace(trace_error(&e, last)))? {
                last = Some(call.no);
                if call.flags.is_incomplete() && self.first_pass {
                    self.incomplete += 1;
                    if self.incomplete <= 3 {
                        eprintln!(
                            "ffvk-replay: note: call {} {} has no leave event in the trace; replayed from what it entered with",
                            call.no, call.name
                        );
                    }
                }
                CURRENT_CALL.store(call.no, Ordering::Relaxed);
                self.step(call).map_err(|e| match e.call {
                    Some(_) => Failure::Trace(e.to_string()),
                    None => Failure::Setup(e.what),
                })?;
            }
            if self.first_pass && self.incomplete > 3 {
                eprintln!("ffvk-replay: note: {} calls in all have no leave event", self.incomplete);
            }
        }
        Ok(())
    }

    fn snapshot_wanted(&self, no: u32, kind: CallKind) -> bool {
        // No context, nothing to read (glretrace skips these too).
        self.first_pass
            && self.contexts.has_current()
            && self.snapshots.as_ref().is_some_and(|(set, _)| set.contains(no, kind))
    }

    /// Writes the snapshot named after call `no`.
    fn snapshot(&mut self, no: u32) -> Result<(), ReplayError> {
        let size = self.contexts.size;
        let prefix = self.snapshots.as_ref().map(|(_, p)| p.clone()).unwrap_or_default();
        let (g, st) = self.contexts.current()?;
        // A snapshot GL cannot take is skipped with a note; the replay goes on.
        let img = match snapshot::capture(g, st, size) {
            Ok(img) => img,
            Err(e) => {
                eprintln!("ffvk-replay: call {no}: no snapshot: {e}");
                return Ok(());
            }
        };
        let path = snapshot::file_name(&prefix, no);
        img.save(&path)
            .map_err(|e| ReplayError { call: None, what: format!("cannot write {}: {e}", path.display()) })?;
        if !self.opts.benchmark {
            eprintln!("Wrote {}", path.display());
        }
        self.report.snapshots.push(path.display().to_string());
        Ok(())
    }

    fn count(&mut self, f: impl FnOnce(&mut Report)) {
        if self.first_pass {
            f(&mut self.report);
        }
    }

    fn route(&mut self, call: &Call) -> Route {
        let id = call.sig.id;
        if id >= ROUTED_IDS {
            return Route::of(&call.name);
        }
        let i = id as usize;
        if self.routes.len() <= i {
            self.routes.resize(i + 1, None);
        }
        *self.routes[i].get_or_insert_with(|| Route::of(&call.name))
    }

    fn step(&mut self, call: &Call) -> Result<(), ReplayError> {
        self.count(|r| r.calls += 1);
        let a = Args::new(call);
        self.contexts.thread = call.thread;
        let route = self.route(call);
        let (base_len, kind, mut area, attr) = match route {
            Route::Window => return self.window_step(call, &a),
            Route::NotGl => {
                // apitrace's own fake calls: memcpy into mapped buffers is replayed.
                if &*call.name == "memcpy" {
                    let (_, st) = self.contexts.current()?;
                    if crate::dispatch::buffers::memcpy(&a, st)? {
                        self.count(|r| r.replayed += 1);
                        return Ok(());
                    }
                }
                self.count(|r| r.unsupported(call.name.to_string()));
                return Ok(());
            }
            Route::Gl { base_len, kind, area, attr } => (base_len, kind, area, attr),
        };
        let base = &call.name[..base_len];
        let snap = self.snapshot_wanted(call.no, kind);
        if snap && kind.fbo {
            // A render-target switch: glretrace snapshots the old target,
            // under the previous call's number.
            self.snapshot(call.no.saturating_sub(1))?;
        }
        let (g, st) = self.contexts.current()?;
        let out = match attr {
            Some(f) => immediate::attribute(f, &a, g).map(|()| Outcome::Done),
            None => {
                let out = dispatch::gl_call_hinted(base, &mut area, &a, g, st);
                if let Some(Some(Route::Gl { area: cached, .. })) = self.routes.get_mut(call.sig.id as usize) {
                    *cached = area;
                }
                out
            }
        };
        match out? {
            Outcome::Done => self.count(|r| r.replayed += 1),
            Outcome::Harmless => self.count(|r| r.harmless += 1),
            Outcome::Unsupported(label) => self.count(|r| r.unsupported(label)),
            Outcome::QueryCheck(diff) => {
                let check = !self.opts.benchmark;
                self.count(|r| {
                    r.replayed += 1;
                    if check {
                        r.query_checks += 1;
                        if let Some(d) = diff {
                            let m = QueryMismatch {
                                call_no: call.no,
                                call: call.name.to_string(),
                                pname: d.pname,
                                trace: d.trace,
                                ffvk: d.ffvk,
                            };
                            if d.rejected {
                                r.query_rejected(m);
                            } else {
                                r.query_mismatch(m);
                            }
                        }
                    }
                });
            }
            Outcome::ErrorCheck { traced, ours } => {
                let check = !self.opts.benchmark;
                self.count(|r| {
                    r.replayed += 1;
                    if check {
                        r.error_checks += 1;
                        r.error_checked(traced);
                        if traced != ours {
                            r.mismatches.push(Mismatch { call: call.no, traced, ours });
                        }
                    }
                });
            }
        }
        if snap && !kind.fbo {
            self.snapshot(call.no)?;
        }
        Ok(())
    }

    /// An EGL/GLX call or a frame marker.
    fn window_step(&mut self, call: &Call, a: &Args) -> Result<(), ReplayError> {
        let Some(ws) = self.contexts.window_call(a)? else {
            // Route::of and window_call agree on the names; a name neither
            // claims is reported rather than dropped.
            self.count(|r| r.unsupported(call.name.to_string()));
            return Ok(());
        };
        match ws.clone() {
            WsOutcome::Frame => {
                // As glretrace: the frame's snapshot is taken before the
                // swap and carries the swap's call number.
                if self.snapshot_wanted(call.no, CallKind { frame: true, ..CallKind::default() }) {
                    self.snapshot(call.no)?;
                }
                // A swap submits the frame's work, as the real one does:
                // without it every frame of the trace is kept recorded
                // until the end (memory grows with the trace, and the
                // device idles while the calls are decoded).
                if self.contexts.has_current() {
                    let (g, _) = self.contexts.current()?;
                    g.flush();
                }
                self.report.frames += 1;
                self.count(|r| r.replayed += 1);
            }
            WsOutcome::Done => self.count(|r| r.replayed += 1),
            WsOutcome::Harmless => self.count(|r| r.harmless += 1),
            WsOutcome::Unsupported(label) => self.count(|r| r.unsupported(label)),
        }
        if ws != WsOutcome::Frame && self.snapshot_wanted(call.no, CallKind::default()) {
            self.snapshot(call.no)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn routes_follow_the_names() {
        assert!(matches!(Route::of("eglSwapBuffers"), Route::Window));
        assert!(matches!(Route::of("glXMakeCurrent"), Route::Window));
        assert!(matches!(Route::of("glFrameTerminatorGREMEDY"), Route::Window));
        assert!(matches!(Route::of("memcpy"), Route::NotGl));
        let Route::Gl { base_len, kind, area, attr } = Route::of("glBindFramebufferEXT") else { panic!() };
        assert_eq!((base_len, kind.fbo, kind.draw, area, attr), ("glBindFramebuffer".len(), true, false, None, None));
        let Route::Gl { attr, kind, .. } = Route::of("glTexCoord2fv") else { panic!() };
        assert_eq!((attr, kind.draw), (immediate::form_of("glTexCoord2fv"), false));
        assert!(attr.is_some());
        let Route::Gl { kind, .. } = Route::of("glEnd") else { panic!() };
        assert!(kind.draw && !kind.fbo && !kind.frame);
        let Route::Gl { kind, .. } = Route::of("glRectf") else { panic!() };
        assert!(kind.draw);
    }
}
