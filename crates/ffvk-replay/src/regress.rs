//! Regression tests: legal calls a trace of a
//! real program may hold, replayed through the dispatch tables on a context
//! whose backend executes nothing (the GL error model is all in the facade),
//! with GL's answer for each glGetError (GL 2.1 spec, as Mesa does it).

use std::sync::Arc;

use ffvk_gl::{consts as gl, Gl as _, GlContext, NullBackend};
use ffvk_trace::{Arg, Call, CallFlags, FunctionSig, Value};

use crate::args::Args;
use crate::dispatch::{gl_call, GlState, Outcome};
use crate::snapshot::{self, Skip};

fn call(name: &str, values: Vec<Value>) -> Call {
    let names: Vec<Arc<str>> = (0..values.len()).map(|i| Arc::from(format!("a{i}"))).collect();
    let sig = Arc::new(FunctionSig { id: 0, name: name.into(), arg_names: names.clone() });
    Call {
        no: 7,
        thread: 0,
        name: sig.name.clone(),
        args: names.into_iter().zip(values).map(|(name, v)| Arg { name, value: Some(v) }).collect(),
        sig,
        ret: Some(Value::UInt(0)),
        flags: CallFlags::NONE,
        backtrace: None,
    }
}

fn u(v: u32) -> Value {
    Value::UInt(u64::from(v))
}

fn i(v: i32) -> Value {
    if v < 0 {
        Value::SInt(i64::from(v))
    } else {
        Value::UInt(v as u64)
    }
}

struct Replay {
    g: GlContext<NullBackend>,
    st: GlState,
}

impl Replay {
    fn new() -> Self {
        // The window size the trace recorded equals the context's (NullBackend: 16x16), as
        // when ffvk-replay creates the context from the trace.
        let st = GlState { default_size: (16, 16), ..GlState::default() };
        Replay { g: GlContext::new(NullBackend), st }
    }

    fn run(&mut self, name: &str, values: Vec<Value>) -> Outcome {
        let c = call(name, values);
        gl_call(name, &Args::new(&c), &mut self.g, &mut self.st).unwrap_or_else(|e| panic!("{name}: {e}"))
    }

    /// What the trace's next glGetError gets from the replay.
    fn error(&mut self) -> u32 {
        match self.run("glGetError", vec![]) {
            Outcome::ErrorCheck { ours, .. } => ours,
            other => panic!("{other:?}"),
        }
    }

    fn snapshot(&mut self) -> Result<image::RgbImage, Skip> {
        snapshot::capture(&mut self.g, &mut self.st, (16, 16))
    }
}

/// Item 7: a read reaching far outside the framebuffer is legal (GL reads
/// what is inside, no error) and must not allocate 40 GB.
#[test]
fn huge_read_pixels_reads_what_is_inside() {
    let mut r = Replay::new();
    let args = vec![i(0), i(0), i(100_000), i(100_000), u(gl::RGBA), u(gl::UNSIGNED_BYTE)];
    assert_eq!(r.run("glReadPixels", args), Outcome::Done);
    assert_eq!(r.error(), gl::NO_ERROR);
    let args = vec![i(-5), i(i32::MAX), i(i32::MAX), i(i32::MAX), u(gl::RGBA), u(gl::UNSIGNED_BYTE)];
    assert_eq!(r.run("glReadPixels", args), Outcome::Done);
    assert_eq!(r.error(), gl::NO_ERROR);
    // The sign of the size still reaches GL.
    let args = vec![i(0), i(0), i(-1), i(100_000), u(gl::RGBA), u(gl::UNSIGNED_BYTE)];
    r.run("glReadPixels", args);
    assert_eq!(r.error(), gl::INVALID_VALUE);
}

/// Item 7: NULL pixels with bad arguments get GL's error, not a stopped replay.
#[test]
fn tex_sub_image_with_null_pixels_gets_gls_checks() {
    let mut r = Replay::new();
    let sub = |x: i32, y: i32, w: i32, h: i32| {
        vec![u(gl::TEXTURE_2D), i(0), i(x), i(y), i(w), i(h), u(gl::RGBA), u(gl::UNSIGNED_BYTE), Value::Null]
    };
    r.run("glTexSubImage2D", sub(0, 0, -4, -4));
    assert_eq!(r.error(), gl::INVALID_VALUE, "negative size");
    r.run("glBindTexture", vec![u(gl::TEXTURE_2D), u(5)]);
    let image = vec![
        u(gl::TEXTURE_2D),
        i(0),
        i(gl::RGBA as i32),
        i(4),
        i(4),
        i(0),
        u(gl::RGBA),
        u(gl::UNSIGNED_BYTE),
        Value::Null,
    ];
    r.run("glTexImage2D", image);
    assert_eq!(r.error(), gl::NO_ERROR);
    r.run("glTexSubImage2D", sub(3, 3, 2, 2));
    assert_eq!(r.error(), gl::INVALID_VALUE, "past the image");
    r.run("glTexSubImage2D", sub(1, 1, 2, 2));
    assert_eq!(r.error(), gl::NO_ERROR, "valid: Mesa stores nothing from NULL");
    r.run("glTexSubImage2D", sub(i32::MAX, 0, i32::MAX, 1));
    assert_eq!(r.error(), gl::INVALID_VALUE);
}

/// Item 9: glDrawPixels with NULL pixels and a format/type GL rejects.
#[test]
fn draw_pixels_with_null_pixels_gets_gls_checks() {
    let mut r = Replay::new();
    r.run("glDrawPixels", vec![i(4), i(4), u(gl::RED), u(0x8032 /* UNSIGNED_BYTE_3_3_2 */), Value::Null]);
    assert_eq!(r.error(), gl::INVALID_OPERATION);
    r.run("glDrawPixels", vec![i(4), i(-1), u(gl::RGBA), u(gl::UNSIGNED_BYTE), Value::Null]);
    assert_eq!(r.error(), gl::INVALID_VALUE);
    r.run("glDrawPixels", vec![i(4), i(4), u(gl::RGBA), u(gl::UNSIGNED_BYTE), Value::Null]);
    assert_eq!(r.error(), gl::NO_ERROR);
}

/// Item 9: negative counts of every Gen/Delete reach GL's check.
#[test]
fn negative_delete_counts_are_invalid_value() {
    let mut r = Replay::new();
    for name in ["glDeleteTextures", "glDeleteFramebuffers", "glDeleteRenderbuffers"] {
        r.run(name, vec![i(-1), Value::Null]);
        assert_eq!(r.error(), gl::INVALID_VALUE, "{name}");
    }
    for name in ["glGenTextures", "glGenFramebuffers", "glGenRenderbuffers"] {
        r.run(name, vec![i(-1), Value::Null]);
        assert_eq!(r.error(), gl::INVALID_VALUE, "{name}");
    }
    r.run("glDeleteLists", vec![u(1), i(-1)]);
    assert_eq!(r.error(), gl::INVALID_VALUE, "glDeleteLists");
    // n = 0 and a short name array are fine.
    r.run("glDeleteTextures", vec![i(0), Value::Null]);
    assert_eq!(r.error(), gl::NO_ERROR);
}

/// Item 9: glDrawElements' own checks, which index conversion used to drop.
#[test]
fn draw_elements_checks_count_mode_and_type() {
    let mut r = Replay::new();
    let idx = Value::Blob([0f32, 1.0, 2.0].iter().flat_map(|f| f.to_ne_bytes()).collect());
    r.run("glDrawElements", vec![u(gl::TRIANGLES), i(3), u(gl::FLOAT), idx.clone()]);
    assert_eq!(r.error(), gl::INVALID_ENUM, "GL_FLOAT indices");
    r.run("glDrawElements", vec![u(gl::TRIANGLES), i(-1), u(gl::UNSIGNED_BYTE), Value::Null]);
    assert_eq!(r.error(), gl::INVALID_VALUE, "negative count");
    r.run("glDrawElements", vec![u(0x1234), i(3), u(gl::FLOAT), idx]);
    assert_eq!(r.error(), gl::INVALID_ENUM, "bad mode");
    let bytes = Value::Blob(vec![0, 1, 2]);
    r.run("glDrawRangeElements", vec![u(gl::TRIANGLES), u(2), u(1), i(3), u(gl::UNSIGNED_BYTE), bytes.clone()]);
    assert_eq!(r.error(), gl::INVALID_VALUE, "end < start");
    r.run("glDrawElements", vec![u(gl::TRIANGLES), i(3), u(gl::UNSIGNED_BYTE), bytes]);
    assert_eq!(r.error(), gl::NO_ERROR);
    r.run("glBegin", vec![u(gl::TRIANGLES)]);
    r.run("glDrawElements", vec![u(gl::TRIANGLES), i(3), u(gl::FLOAT), Value::Null]);
    r.run("glEnd", vec![]);
    assert_eq!(r.error(), gl::INVALID_OPERATION, "inside Begin/End");
}

/// Item 8: snapshots leave the program's GL error state as it was.
#[test]
fn snapshots_keep_the_programs_error_state() {
    let mut r = Replay::new();
    // Inside Begin/End: skipped, and nothing is recorded.
    r.run("glBegin", vec![u(gl::TRIANGLES)]);
    assert!(matches!(r.snapshot(), Err(Skip::InsideBeginEnd)));
    r.run("glEnd", vec![]);
    assert_eq!(r.error(), gl::NO_ERROR);
    // An incomplete FBO: skipped, no INVALID_FRAMEBUFFER_OPERATION left behind.
    r.run("glBindFramebuffer", vec![u(gl::FRAMEBUFFER), u(3)]);
    assert!(matches!(r.snapshot(), Err(Skip::Incomplete(_))));
    assert_eq!(r.error(), gl::NO_ERROR);
    r.run("glBindFramebuffer", vec![u(gl::FRAMEBUFFER), u(0)]);
    // A pending error survives the snapshot and comes out at the next glGetError...
    r.run("glEnable", vec![u(0xFFFF)]);
    let img = r.snapshot().expect("a snapshot of the default framebuffer");
    assert_eq!(img.dimensions(), (16, 16));
    // ...and, the first error being sticky, a later one is not recorded.
    r.run("glDeleteTextures", vec![i(-1), Value::Null]);
    assert_eq!(r.error(), gl::INVALID_ENUM);
    assert_eq!(r.error(), gl::NO_ERROR);
}

/// Pixel buffer objects: glPolygonStipple's pointer is an offset into the bound unpack
/// buffer; glReadPixels writes into the bound pack buffer at its offset, and one that
/// does not fit is GL's INVALID_OPERATION.
#[test]
fn pixel_buffer_objects_feed_image_calls() {
    let mut r = Replay::new();
    r.run("glGenBuffers", vec![i(1), Value::Array(vec![u(7)])]);
    r.run("glBindBuffer", vec![u(gl::PIXEL_UNPACK_BUFFER), u(7)]);
    let mask: Vec<u8> = (0..256u32).map(|v| (v * 13) as u8).collect();
    r.run("glBufferData", vec![u(gl::PIXEL_UNPACK_BUFFER), i(256), Value::Blob(mask.clone()), u(gl::STREAM_DRAW)]);
    r.run("glPolygonStipple", vec![Value::Pointer(16)]);
    assert_eq!(r.error(), gl::NO_ERROR);
    let mut out = [0u8; 128];
    r.g.get_polygon_stipple(&mut out);
    assert_eq!(&out[..], &mask[16..144], "the stipple is the buffer's bytes from offset 16");
    r.run("glBindBuffer", vec![u(gl::PIXEL_UNPACK_BUFFER), u(0)]);
    r.run("glBindBuffer", vec![u(gl::PIXEL_PACK_BUFFER), u(7)]);
    r.run("glClearColor", vec![Value::Float(1.0), Value::Float(0.0), Value::Float(0.0), Value::Float(1.0)]);
    r.run("glClear", vec![u(gl::COLOR_BUFFER_BIT)]);
    let read = vec![i(0), i(0), i(2), i(1), u(gl::RGBA), u(gl::UNSIGNED_BYTE), Value::Pointer(4)];
    assert_eq!(r.run("glReadPixels", read), Outcome::Done);
    assert_eq!(r.error(), gl::NO_ERROR);
    let got = r.g.get_buffer_sub_data(gl::PIXEL_PACK_BUFFER, 0, 12);
    assert_eq!(got.len(), 12);
    assert_eq!(&got[..4], &mask[..4], "bytes before the offset are kept");
    // NullBackend reads zeros: the pixels at the offset replaced the buffer's bytes.
    assert_eq!(&got[4..12], &[0; 8], "the pixels at the offset");
    // An image that does not fit the buffer from its offset: GL's INVALID_OPERATION, the
    // store unchanged (ARB_pixel_buffer_object; glBufferSubData would say INVALID_VALUE).
    let read = vec![i(0), i(0), i(2), i(1), u(gl::RGBA), u(gl::UNSIGNED_BYTE), Value::Pointer(252)];
    assert_eq!(r.run("glReadPixels", read), Outcome::Done);
    assert_eq!(r.error(), gl::INVALID_OPERATION);
    assert_eq!(r.g.get_buffer_sub_data(gl::PIXEL_PACK_BUFFER, 248, 8), &mask[248..256]);
}
