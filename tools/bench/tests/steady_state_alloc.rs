//! Steady-state frames allocate nothing: every scene on ffvk, a counting global allocator,
//! zero heap allocations per frame after warm-up. Each scene runs under the validation
//! layer (mandatory) and ends with a clean, liveness-checked teardown.
//!
//! Only allocations made on the thread that renders are counted (lavapipe's worker threads
//! allocate with C malloc, which this allocator does not see anyway). With
//! `FFVK_BENCH_ALLOC_BT=N` (and `FFVK_BENCH_ALLOC_SCENES=a` to pick scenes) the first N counted allocations of the measured frames print a
//! backtrace (run in a debug build for useful frames).

use ffvk::Gl;
use ffvk_bench::scenes::{Scene, SceneId, H, W};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCS: AtomicUsize = AtomicUsize::new(0);
static BYTES: AtomicUsize = AtomicUsize::new(0);
static BACKTRACES: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static IN_HOOK: Cell<bool> = const { Cell::new(false) };
}

fn note(size: usize) {
    let counting = COUNTING.try_with(Cell::get).unwrap_or(false);
    if !counting || IN_HOOK.try_with(Cell::get).unwrap_or(true) {
        return;
    }
    ALLOCS.fetch_add(1, Ordering::Relaxed);
    BYTES.fetch_add(size, Ordering::Relaxed);
    if BACKTRACES.load(Ordering::Relaxed) > 0 {
        BACKTRACES.fetch_sub(1, Ordering::Relaxed);
        IN_HOOK.with(|h| h.set(true));
        eprintln!("allocation of {size} bytes:\n{}", std::backtrace::Backtrace::force_capture());
        IN_HOOK.with(|h| h.set(false));
    }
}

// SAFETY: forwards to the system allocator unchanged; the bookkeeping neither allocates
// (thread-locals with const initialisers, atomics) nor touches the returned memory,
// except while printing a backtrace, which is guarded against re-entry.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note(layout.size());
        // SAFETY: same contract as ours.
        unsafe { System.alloc(layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note(layout.size());
        // SAFETY: same contract as ours.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note(new_size);
        // SAFETY: same contract as ours.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as ours.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Allocations (count, bytes) of each of `frames` frames after `warmup` frames.
fn per_frame(g: &mut ffvk::Context, scene: SceneId, warmup: u32, frames: u32) -> Vec<(usize, usize)> {
    let mut s = Scene::new(g, scene);
    for _ in 0..warmup {
        s.frame_ffvk(g).expect("frame");
        g.finish();
    }
    let bt = std::env::var("FFVK_BENCH_ALLOC_BT").ok().and_then(|v| v.parse().ok()).unwrap_or(0);
    BACKTRACES.store(bt, Ordering::Relaxed);
    let mut out = Vec::new();
    for _ in 0..frames {
        ALLOCS.store(0, Ordering::Relaxed);
        BYTES.store(0, Ordering::Relaxed);
        COUNTING.with(|c| c.set(true));
        s.frame_ffvk(g).expect("frame");
        g.finish();
        COUNTING.with(|c| c.set(false));
        out.push((ALLOCS.load(Ordering::Relaxed), BYTES.load(Ordering::Relaxed)));
    }
    BACKTRACES.store(0, Ordering::Relaxed);
    out
}

/// The target: scene (a) in all three forms and scene (b) allocate nothing per frame.
#[test]
fn steady_state_frames_allocate_nothing() {
    check(&[SceneId::A, SceneId::ANative, SceneId::AFbo, SceneId::B]);
}

/// Every scene (passes: all seven allocate nothing per steady frame since the fixes listed
/// in docs/PERFORMANCE.md, "Steady-state allocations").
#[test]
fn every_scene_allocates_nothing() {
    check(&SceneId::ALL);
}

fn check(scenes: &[SceneId]) {
    let mut report = Vec::new();
    // FFVK_BENCH_ALLOC_SCENES=a,a-native restricts the scenes (to aim the backtraces).
    let only = std::env::var("FFVK_BENCH_ALLOC_SCENES").unwrap_or_default();
    let mut checked = 0;
    for &scene in scenes {
        if !only.is_empty() && !only.split(',').any(|o| o == scene.letter()) {
            continue;
        }
        checked += 1;
        // Under validation (mandatory; the layer allocates through libc, not the counted
        // Rust allocator), with a liveness-checked teardown and a clean log.
        let (mut g, log) = ffvk_tests::validated_context(W, H);
        let counts = per_frame(&mut g, scene, 3, 3);
        assert_eq!(g.get_error(), ffvk::gl::NO_ERROR, "scene {}", scene.letter());
        ffvk_tests::teardown(g, &log);
        eprintln!("scene {}: (allocations, bytes) per steady frame: {counts:?}", scene.letter());
        if counts.iter().any(|&(n, _)| n > 0) {
            report.push(format!("scene {}: {counts:?}", scene.letter()));
        }
    }
    assert!(checked > 0, "FFVK_BENCH_ALLOC_SCENES={only:?} matches none of {scenes:?}");
    assert!(report.is_empty(), "steady-state frames allocate: {}", report.join("; "));
}
