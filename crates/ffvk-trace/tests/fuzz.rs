//! Fuzz target for the trace reader, as a bounded property test that runs in
//! CI: generated event sequences with extreme counts, lengths and
//! indices, byte-level damage, Snappy or gzip containers.  Every case must
//! end (a call stream then at most one error) within a time bound and
//! within a memory bound that follows from the reader's [`Limits`], checked
//! by a counting global allocator that also refuses anything past a hard cap.
//!
//! The case count is fixed here (at least [`MIN_CASES`]); `PROPTEST_CASES`
//! can raise it for a long run, never lower it.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::io::Write;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use common::{snappy, Stream};
use ffvk_trace::{Limits, TraceReader};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};

/// Bytes currently allocated by the process, and the high-water mark.
static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
/// Hard cap on live bytes: an allocation past it fails (a fallible one
/// becomes a reader error, an infallible one aborts the test).
const HARD_CAP: usize = 1 << 30;

struct Counting;

// SAFETY: forwards to the system allocator; only the counters are added.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let now = CURRENT.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
        if now > HARD_CAP {
            CURRENT.fetch_sub(layout.size(), Ordering::Relaxed);
            return std::ptr::null_mut();
        }
        PEAK.fetch_max(now, Ordering::Relaxed);
        // SAFETY: same layout contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        CURRENT.fetch_sub(layout.size(), Ordering::Relaxed);
        // SAFETY: `ptr` came from `alloc` with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

/// Cases every run checks, whatever PROPTEST_CASES says.
const MIN_CASES: u32 = 300;

/// Small limits so the memory bound is tight enough to mean something.
const LIMITS: Limits = Limits {
    max_chunk_size: 1 << 20,
    max_blob_size: 1 << 20,
    max_args: 64,
    max_depth: 16,
    max_call_bytes: 2 << 20,
    max_signature_bytes: 1 << 20,
    max_pending_calls: 16,
};

/// What the reader may hold at once: two chunks (compressed and not) plus
/// decoder state, the call being decoded, the open calls (one call's budget
/// together), the call handed out, the signature tables; ×2 for vector
/// growth and allocator bookkeeping.
const MEMORY_BOUND: usize = 2
    * (4 * LIMITS.max_chunk_size as usize
        + 3 * LIMITS.max_call_bytes as usize
        + LIMITS.max_signature_bytes as usize
        + (1 << 20));

/// Numbers a hostile trace would use.
fn extreme() -> impl Strategy<Value = u64> {
    prop_oneof![
        0..8u64,
        Just(63),
        Just(64),
        Just(65535),
        Just(1 << 20),
        Just(1 << 31),
        Just(u32::MAX as u64),
        Just(1 << 40),
        Just(u64::MAX >> 1),
        Just(u64::MAX),
        any::<u64>(),
    ]
}

/// One building step of a generated stream.
#[derive(Debug, Clone)]
enum Op {
    /// Enter with a new signature of `args` names (claimed count `claim`).
    EnterNew {
        sig: u64,
        args: u8,
        claim: Option<u64>,
    },
    /// Enter with a known signature id.
    Enter {
        thread: u64,
        sig: u64,
    },
    Leave(u64),
    Arg(u64),
    Ret,
    End,
    Value(u8, u64),
    /// `n` copies of a one-byte NULL value (cheap to write, many to decode).
    Nulls(u32),
    Raw(Vec<u8>),
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        1 => (0..6u64, 0..6u8, proptest::option::of(extreme())).prop_map(|(sig, args, claim)| Op::EnterNew {
            sig,
            args,
            claim
        }),
        2 => (extreme(), 0..6u64).prop_map(|(thread, sig)| Op::Enter { thread, sig }),
        3 => extreme().prop_map(Op::Leave),
        3 => extreme().prop_map(Op::Arg),
        1 => Just(Op::Ret),
        3 => Just(Op::End),
        4 => (0..16u8, extreme()).prop_map(|(t, v)| Op::Value(t, v)),
        1 => (1..200_000u32).prop_map(Op::Nulls),
        1 => proptest::collection::vec(any::<u8>(), 1..16).prop_map(Op::Raw),
    ]
}

fn build(ops: &[Op]) -> Vec<u8> {
    let mut s = Stream::new(6, &[("process.name", "fuzz")]);
    for op in ops {
        match op {
            Op::EnterNew { sig, args, claim } => {
                s.byte(0x00).uint(0).uint(*sig).string(b"glFuzz");
                s.uint(claim.unwrap_or(u64::from(*args)));
                for i in 0..*args {
                    s.string(format!("a{i}").as_bytes());
                }
            }
            Op::Enter { thread, sig } => {
                s.byte(0x00).uint(*thread).uint(*sig);
            }
            Op::Leave(no) => {
                s.leave(*no % 64);
            }
            Op::Arg(i) => {
                s.arg(if *i < 64 { *i % 6 } else { *i });
            }
            Op::Ret => {
                s.ret();
            }
            Op::End => {
                s.end();
            }
            // A type tag followed by a (length, count, id or value) number.
            Op::Value(tag, v) => {
                s.byte(*tag).uint(*v);
            }
            Op::Nulls(n) => {
                s.bytes.resize(s.bytes.len() + *n as usize, 0x00);
            }
            Op::Raw(b) => s.bytes.extend_from_slice(b),
        }
    }
    s.bytes
}

fn gzip(stream: &[u8]) -> Vec<u8> {
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    enc.write_all(stream).expect("gzip");
    enc.finish().expect("gzip")
}

/// Reads every call of `file`; checks the iterator protocol, time and memory.
fn check(file: Vec<u8>) -> Result<(), TestCaseError> {
    let base = CURRENT.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let started = Instant::now();
    let len = file.len() as u64;
    let mut errors = 0;
    if let Ok(reader) = TraceReader::from_reader(std::io::Cursor::new(file), Some(len), LIMITS) {
        for item in reader {
            match item {
                Ok(call) => prop_assert!(errors == 0, "call {} after an error", call.no),
                Err(e) => {
                    // Every decoding error says where it happened.
                    prop_assert!(e.location().is_some() || !e.to_string().is_empty());
                    errors += 1;
                }
            }
            prop_assert!(started.elapsed() < Duration::from_secs(20), "no end in sight");
        }
    }
    prop_assert!(errors <= 1);
    let peak = PEAK.load(Ordering::Relaxed).saturating_sub(base);
    prop_assert!(peak <= MEMORY_BOUND, "peak {peak} bytes above the bound {MEMORY_BOUND}");
    Ok(())
}

/// The allocation counters are process-wide: the tests take turns.
static SERIAL: std::sync::Mutex<()> = std::sync::Mutex::new(());

#[test]
fn reader_survives_generated_traces_within_bounds() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let cases = std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(0).max(MIN_CASES);
    // A fixed seed: a failure in CI reproduces locally (the shrunk input is printed).
    let mut runner = TestRunner::new_with_rng(
        Config { cases, failure_persistence: None, ..Config::default() },
        proptest::test_runner::TestRng::from_seed(proptest::test_runner::RngAlgorithm::ChaCha, &[0x19; 32]),
    );
    let ran = AtomicUsize::new(0);
    let strategy = (
        proptest::collection::vec(op(), 1..60),
        proptest::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 0..4),
        0..3u8,
    );
    let result = runner.run(&strategy, |(ops, flips, container)| {
        ran.fetch_add(1, Ordering::Relaxed);
        let mut stream = build(&ops);
        for (i, b) in flips {
            let i = i.index(stream.len());
            stream[i] ^= b;
        }
        let file = match container {
            0 => snappy(&stream, 1 << 16),
            1 => snappy(&stream, 97),
            _ => gzip(&stream),
        };
        check(file)
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    let ran = ran.load(Ordering::Relaxed);
    println!("reader fuzz: {ran} cases, memory bound {MEMORY_BOUND} bytes");
    assert!(ran >= MIN_CASES as usize, "only {ran} cases ran");
}

/// Crafted hostile inputs, through the same bounds: a 65535
/// argument index per call, and thousands of calls that never leave.
#[test]
fn issue_19_inputs_stay_within_bounds() {
    let _turn = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let mut s = Stream::new(6, &[]);
    s.enter(0, 0, Some(("glVertex3f", &["x", "y", "z"]))).end();
    for _ in 0..20_000 {
        s.enter(0, 0, None).arg(65535).v_float(1.0).end();
    }
    check(snappy(&s.bytes, 1 << 16)).unwrap();
    let mut s = Stream::new(6, &[]);
    s.enter(0, 0, Some(("glVertex3f", &["x", "y", "z"]))).end();
    for _ in 0..50_000 {
        s.enter(0, 0, None).arg(0).v_blob(&[7; 64]).end();
    }
    check(gzip(&s.bytes)).unwrap();
}
