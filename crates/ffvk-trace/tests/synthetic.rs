//! Decoder tests on hand-built traces: every value type, every supported
//! version, and broken inputs (truncation, corruption, forged lengths).

mod common;

use std::io::Write;

use common::{read_all, snappy, Rng, Stream};
use ffvk_trace::{Compression, Error, Limits, Space, TraceReader, Value};

const TEX_2D: (&str, i64) = ("GL_TEXTURE_2D", 0x0de1);
const VERSION: (&str, i64) = ("GL_VERSION", 0x1f02);

/// A version-6 stream using every feature; see `rich_trace_decodes` for
/// what it contains.
fn rich_stream() -> Vec<u8> {
    let mut s = Stream::new(6, &[("process.name", "/usr/bin/test"), ("gl.vendor", "x")]);
    // 0: glClearColor, complete.
    s.enter(0, 0, Some(("glClearColor", &["red", "green", "blue", "alpha"])));
    s.arg(0).v_float(0.25).arg(1).v_float(0.5).arg(2).v_float(0.75).arg(3).v_float(1.0);
    s.end().leave(0).end();
    // 1: glTexImage2D with an enum signature and a blob.
    s.enter(0, 1, Some(("glTexImage2D", &["target", "pixels"])));
    s.arg(0).v_enum(7, Some(&[TEX_2D, VERSION, ("NEG", -3)]), 0x0de1);
    s.arg(1).v_blob(&[0xab; 64]).end();
    s.leave(1).end();
    // 2: glGenTextures on thread 1, left open across call 3.
    s.enter(1, 2, Some(("glGenTextures", &["n", "textures"])));
    s.arg(0).v_uint(2).end();
    // 3: glGetString: follow-on enum signature, string return.
    s.enter(0, 3, Some(("glGetString", &["name"])));
    s.arg(0).v_enum(7, None, 0x1f02).end();
    s.leave(3).ret().v_string(b"4.5 \"compat\"").end();
    // 2 completes: output array.
    s.leave(2).arg(1).v_array(2).v_uint(1).v_uint(2).end();
    // 4: glClear: bitmask, fake flag, backtrace (two frames, one repeated).
    s.enter(0, 4, Some(("glClear", &["mask"])));
    s.arg(0).v_bitmask(3, Some(&[("GL_DEPTH_BUFFER_BIT", 0x100), ("GL_COLOR_BUFFER_BIT", 0x4000)]), 0x4100);
    s.byte(0x05).uint(1); // CALL_FLAGS fake
    s.byte(0x04).uint(2); // CALL_BACKTRACE, 2 frames
    s.uint(9).byte(0x01).string(b"libfoo.so").byte(0x04).uint(42).byte(0x05).uint(0x1234).byte(0x00);
    s.uint(9); // same frame again: id only
    s.end().leave(4).end();
    // 5: everything else.
    s.enter(0, 5, Some(("misc", &["s", "w", "r", "p", "n", "d", "b", "i", "unused"])));
    s.arg(0).v_struct(1, Some(("Point", &["x", "y"]))).v_sint(-7).v_uint(8);
    s.arg(1).v_wstring("wide");
    s.arg(2).byte(0x0e).v_string(b"human").v_uint(99);
    s.arg(3).v_pointer(0xdead_beef);
    s.arg(4).v_null();
    s.arg(5).v_double(-2.5);
    s.arg(6).v_bool(true);
    s.arg(7).v_sint(i64::MIN);
    s.end();
    s.leave(5).ret().v_sint(-5).end();
    // Leave for a call that never entered: skipped.
    s.leave(1000).arg(0).v_uint(1).end();
    // 6: follow-on glClearColor signature; the leave never comes.
    s.enter(0, 0, None);
    s.arg(0).v_float(1.0).end();
    s.bytes
}

#[test]
fn rich_trace_decodes() {
    let file = snappy(&rich_stream(), 1 << 20);
    let mut reader = TraceReader::from_bytes(file).unwrap();
    assert_eq!(reader.version(), 6);
    assert_eq!(reader.semantic_version(), 6);
    assert_eq!(reader.compression(), Compression::Snappy);
    assert_eq!(reader.property("process.name"), Some("/usr/bin/test"));
    assert_eq!(reader.properties().len(), 2);

    let calls: Vec<_> = reader.by_ref().collect::<Result<_, _>>().unwrap();
    let nos: Vec<u32> = calls.iter().map(|c| c.no).collect();
    assert_eq!(nos, [0, 1, 3, 2, 4, 5, 6], "yielded in leave order, incomplete last");

    let c = &calls[0];
    assert_eq!(&*c.name, "glClearColor");
    assert_eq!(c.arg_named("green").and_then(Value::as_f64), Some(0.5));
    assert!(c.ret.is_none());
    assert_eq!(c.to_string(), "0 glClearColor(red = 0.25, green = 0.5, blue = 0.75, alpha = 1)");

    let c = &calls[1];
    assert_eq!(c.arg(0).and_then(Value::as_enum_name), Some("GL_TEXTURE_2D"));
    assert_eq!(c.arg(0).and_then(Value::as_i64), Some(0x0de1));
    assert_eq!(c.arg(1).and_then(Value::as_blob).map(<[u8]>::len), Some(64));

    let c = &calls[2];
    assert_eq!(c.arg(0).and_then(Value::as_enum_name), Some("GL_VERSION"));
    assert_eq!(c.ret.as_ref().and_then(Value::as_str), Some("4.5 \"compat\""));
    assert_eq!(c.to_string(), r#"3 glGetString(name = GL_VERSION) = "4.5 \"compat\"""#);

    let c = &calls[3];
    assert_eq!(c.thread, 1);
    let tex: Vec<u64> = c.arg(1).and_then(Value::as_array).unwrap().iter().filter_map(Value::as_u64).collect();
    assert_eq!(tex, [1, 2]);
    assert_eq!(c.to_string(), "2 glGenTextures(n = 2, textures = {1, 2})");

    let c = &calls[4];
    assert!(c.flags.is_fake() && !c.flags.is_incomplete());
    let frames = c.backtrace.as_ref().expect("backtrace");
    assert_eq!(frames.len(), 2);
    assert_eq!(frames[0], frames[1]);
    assert_eq!(frames[0].module.as_deref(), Some("libfoo.so"));
    assert_eq!((frames[0].line, frames[0].offset), (Some(42), Some(0x1234)));
    assert_eq!(
        c.to_string(),
        "4 glClear(mask = GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT) // fake\nBacktrace:\nlibfoo.so+0x1234\nlibfoo.so+0x1234"
    );

    let c = &calls[5];
    assert_eq!(c.arg(0).and_then(|v| v.member("x")).and_then(Value::as_i64), Some(-7));
    assert_eq!(c.arg(1), Some(&Value::WString("wide".chars().map(u32::from).collect())));
    assert_eq!(c.arg(2).and_then(Value::as_str), Some("human"));
    assert_eq!(c.arg(2).and_then(Value::as_u64), Some(99));
    assert_eq!(c.arg(3).and_then(Value::as_pointer), Some(0xdead_beef));
    assert!(c.arg(4).is_some_and(Value::is_null));
    assert_eq!(c.arg(5).and_then(Value::as_f64), Some(-2.5));
    assert_eq!(c.arg(6).and_then(Value::as_bool), Some(true));
    assert_eq!(c.arg(7).and_then(Value::as_i64), Some(i64::MIN));
    assert_eq!(c.args.len(), 9);
    assert!(c.arg(8).is_none());
    assert_eq!(c.ret.as_ref().and_then(Value::as_i64), Some(-5));
    assert_eq!(
        c.to_string(),
        "5 misc(s = {x = -7, y = 8}, w = L\"wide\", r = \"human\", p = 0xdeadbeef, n = NULL, \
         d = -2.5, b = true, i = -9223372036854775808, unused = ?) = -5"
    );

    let c = &calls[6];
    assert!(c.flags.is_incomplete());
    assert_eq!(&*c.name, "glClearColor");
    assert_eq!(c.to_string(), "6 glClearColor(red = 1, green = ?, blue = ?, alpha = ?) // incomplete");
}

#[test]
fn chunking_and_gzip_do_not_change_the_result() {
    let stream = rich_stream();
    let (reference, err) = read_all(snappy(&stream, 1 << 20));
    assert!(err.is_none());
    for chunk in [1, 2, 7, 100, 4096] {
        let (calls, err) = read_all(snappy(&stream, chunk));
        assert!(err.is_none(), "chunk {chunk}: {err:?}");
        assert_eq!(calls, reference, "chunk {chunk}");
    }
    // Empty chunks are legal.
    let mut file = snappy(&stream, 1 << 20);
    let empty = snap::raw::Encoder::new().compress_vec(&[]).unwrap();
    file.extend_from_slice(&(empty.len() as u32).to_le_bytes());
    file.extend_from_slice(&empty);
    assert_eq!(read_all(file).0, reference);

    // gzip, as two concatenated members.
    let mut gz = Vec::new();
    for half in [&stream[..100], &stream[100..]] {
        let mut e = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::default());
        e.write_all(half).unwrap();
        gz.extend(e.finish().unwrap());
    }
    let reader = TraceReader::from_bytes(gz.clone()).unwrap();
    assert_eq!(reader.compression(), Compression::Gzip);
    let (calls, err) = read_all(gz.clone());
    assert!(err.is_none(), "{err:?}");
    assert_eq!(calls, reference);
    // Truncated gzip is a clean error.
    let (_, err) = read_all(gz[..gz.len() - 5].to_vec());
    assert!(matches!(err, Some(Error::Truncated { .. })), "{err:?}");
}

/// Handing every call back (`TraceReader::recycle`, the replayer's loop: the next call
/// reuses its argument vector) yields the same calls as dropping them.
#[test]
fn recycled_calls_decode_the_same() {
    let stream = rich_stream();
    let (reference, err) = read_all(snappy(&stream, 1 << 20));
    assert!(err.is_none());
    let mut reader = TraceReader::from_bytes(snappy(&stream, 7)).unwrap();
    let mut calls = Vec::new();
    while let Some(c) = reader.next_call().unwrap() {
        calls.push(c.clone());
        reader.recycle(c);
    }
    assert_eq!(calls, reference);
}

/// A call number past 32 bits is corrupt, located at the varint that holds it (the
/// error is built after the read, from the value's length).
#[test]
fn call_numbers_past_32_bits_are_located() {
    let mut s = Stream::new(6, &[]);
    s.enter(0, 0, Some(("glFlush", &[]))).end();
    let at = s.bytes.len() as u64 + 1; // after the leave event's type byte
    s.leave(1 << 33).end();
    let (calls, err) = read_all(snappy(&s.bytes, 5));
    assert_eq!(calls.len(), 1, "the open call is handed out incomplete");
    match err {
        Some(Error::Corrupt { at: loc, what }) => {
            assert_eq!(loc.offset, at, "{what}");
            assert!(what.contains("does not fit 32 bits"), "{what}");
        }
        other => panic!("{other:?}"),
    }
}

/// Lent calls (`TraceReader::next_call_ref`, the replayer's loop: each is recycled when
/// the next is read) are the calls `next_call` gives, incomplete ones and a truncated
/// stream's error included.
#[test]
fn lent_calls_decode_the_same() {
    let stream = rich_stream();
    let whole = snappy(&stream, 7);
    for file in [whole.clone(), whole[..whole.len() - 3].to_vec()] {
        let (reference, ref_err) = read_all(file.clone());
        let mut reader = TraceReader::from_bytes(file).unwrap();
        let mut calls = Vec::new();
        let err = loop {
            match reader.next_call_ref() {
                Ok(Some(c)) => calls.push(c.clone()),
                Ok(None) => break None,
                Err(e) => break Some(e),
            }
        };
        assert_eq!(calls, reference);
        assert_eq!(err.map(|e| e.to_string()), ref_err.map(|e| e.to_string()));
        // After the end (or the error), nothing more.
        assert!(reader.next_call_ref().unwrap().is_none());
    }
}

/// A leave event right after its call's enter is decoded in the same step (the reader's
/// fast path); a leave of another open call there, a leave split from its enter by a chunk
/// boundary, and damage in such a leave's details take the general path or end as it does:
/// every chunking gives the same calls and the same error.
#[test]
fn a_leave_right_after_its_enter_decodes_like_any_other() {
    let mut s = Stream::new(6, &[]);
    // 0: the common case.
    s.enter(0, 0, Some(("glVertex2f", &["x", "y"])));
    s.arg(0).v_float(1.0).arg(1).v_float(2.0).end().leave(0).end();
    // 1 stays open while 2 enters; 1 leaves right after 2's enter, then 2.
    s.enter(0, 1, Some(("glGenTextures", &["n", "textures"])));
    s.arg(0).v_uint(1).end();
    s.enter(0, 0, None);
    s.arg(0).v_float(3.0).arg(1).v_float(4.0).end();
    s.leave(1).arg(1).v_array(1).v_uint(7).end();
    s.leave(2).end();
    // 3: its leave right after the enter carries an unknown detail.
    s.enter(0, 0, None);
    s.arg(0).v_float(5.0).arg(1).v_float(6.0).end();
    s.leave(3).byte(0x7f);
    let (reference, ref_err) = read_all(snappy(&s.bytes, 1));
    let nos: Vec<u32> = reference.iter().map(|c| c.no).collect();
    assert_eq!(nos, [0, 1, 2, 3]);
    assert_eq!(reference[1].arg(1), Some(&Value::Array(vec![Value::UInt(7)])));
    assert_eq!(reference[2].arg(1), Some(&Value::Float(4.0)));
    assert!(!reference[2].flags.is_incomplete() && reference[3].flags.is_incomplete());
    assert_eq!(reference[3].arg(0), Some(&Value::Float(5.0)));
    let ref_err = ref_err.map(|e| e.to_string());
    assert!(ref_err.as_deref().is_some_and(|e| e.contains("unknown call detail 0x7f")), "{ref_err:?}");
    for chunk in [2, 3, 5, 7, 1 << 20] {
        let (calls, err) = read_all(snappy(&s.bytes, chunk));
        assert_eq!(calls, reference, "chunk {chunk}");
        assert_eq!(err.map(|e| e.to_string()), ref_err, "chunk {chunk}");
    }
}

/// The reader reuses a handed-back call whole (signature, name, argument slots): a call
/// its consumer changed, or one of another reader's signatures, must still come back as
/// the trace says.
#[test]
fn recycled_calls_survive_what_the_consumer_did() {
    let stream = rich_stream();
    let (reference, err) = read_all(snappy(&stream, 1 << 20));
    assert!(err.is_none());
    // Another trace whose signature 0 is another function.
    let mut o = Stream::new(6, &[]);
    o.enter(0, 0, Some(("glOther", &["z"]))).end().leave(0).end();
    for i in 1..20 {
        o.enter(0, 0, None).end().leave(i).end();
    }
    let mut other = TraceReader::from_bytes(snappy(&o.bytes, 1 << 20)).unwrap();
    let mut reader = TraceReader::from_bytes(snappy(&stream, 7)).unwrap();
    let mut calls = Vec::new();
    while let Some(mut c) = reader.next_call().unwrap() {
        calls.push(c.clone());
        // A renamed call, with a return value, flags and a backtrace left on it.
        c.name = "renamed".into();
        c.ret = Some(ffvk_trace::Value::UInt(7));
        c.flags |= ffvk_trace::CallFlags::FAKE;
        c.backtrace = Some(Vec::new());
        reader.recycle(c);
        // Another reader's call of signature id 0: not this reader's signature 0.
        if let Some(o) = other.next_call().unwrap() {
            reader.recycle(o);
        }
    }
    assert_eq!(calls, reference);
}

/// The same two calls in each older layout.
#[test]
fn older_versions() {
    for version in 0..=5u64 {
        let mut s = Stream::new(version, &[]);
        let enter = |s: &mut Stream, sig: Option<(&str, &[&str])>, id| {
            s.byte(0x00);
            if version >= 4 {
                s.uint(3);
            }
            s.uint(id);
            if let Some((name, args)) = sig {
                s.string(name.as_bytes()).uint(args.len() as u64);
                for a in args {
                    s.string(a.as_bytes());
                }
            }
            if version < 4 {
                s.byte(0x03).uint(3); // CALL_THREAD
            }
        };
        let enum_value = |s: &mut Stream, first: bool| {
            if version >= 3 {
                s.v_enum(1, first.then_some(&[TEX_2D][..]), TEX_2D.1);
            } else {
                // Old single-value signature: id name value, value implied.
                s.byte(0x09).uint(1);
                if first {
                    s.string(TEX_2D.0.as_bytes()).v_sint(TEX_2D.1);
                }
            }
        };
        enter(&mut s, Some(("glEnable", &["cap"])), 0);
        s.arg(0);
        enum_value(&mut s, true);
        s.end().leave(0).end();
        enter(&mut s, None, 0);
        s.arg(0);
        enum_value(&mut s, false);
        s.end().leave(1).end();

        let mut reader = TraceReader::from_bytes(snappy(&s.bytes, 1 << 20)).unwrap();
        assert_eq!(reader.version(), version as u32);
        assert_eq!(reader.semantic_version(), version as u32);
        assert!(reader.properties().is_empty());
        let calls: Vec<_> = reader.by_ref().collect::<Result<_, _>>().unwrap();
        assert_eq!(calls.len(), 2, "version {version}");
        for (i, c) in calls.iter().enumerate() {
            assert_eq!(c.no, i as u32);
            assert_eq!(c.thread, 3, "version {version}");
            assert_eq!(c.to_string(), format!("{i} glEnable(cap = GL_TEXTURE_2D)"));
        }
    }
}

fn open_err(file: Vec<u8>) -> Error {
    match TraceReader::from_bytes(file) {
        Ok(_) => panic!("expected an error"),
        Err(e) => e,
    }
}

#[test]
fn header_errors() {
    let e = open_err(snappy(&Stream::new(7, &[]).bytes, 64));
    assert!(matches!(e, Error::UnknownVersion { version: 7, .. }), "{e}");
    let mut s = Stream::default();
    s.uint(6).uint(7).string(b"");
    let e = open_err(snappy(&s.bytes, 64));
    assert!(matches!(e, Error::UnknownVersion { version: 6, semantic: Some(7), .. }), "{e}");
    let mut s = Stream::default();
    s.uint(u64::MAX);
    let e = open_err(snappy(&s.bytes, 64));
    assert!(matches!(e, Error::UnknownVersion { .. }), "{e}");

    for bad in [&b""[..], b"a", b"PK\x03\x04", b"\x06\x06\x00"] {
        let e = open_err(bad.to_vec());
        assert!(matches!(e, Error::BadMagic { .. }), "{e}");
    }
    let e = open_err(vec![0x28, 0xb5, 0x2f, 0xfd, 0, 0]);
    assert!(matches!(e, Error::UnsupportedCompression("zstd")), "{e}");
    // Magic alone: the header is missing.
    let e = open_err(b"at".to_vec());
    assert!(matches!(e, Error::Truncated { .. }), "{e}");
    // Not a valid snappy chunk.
    let e = open_err(b"at\x03\x00\x00\x00\xff\xff\xff".to_vec());
    assert!(matches!(e, Error::Corrupt { at, .. } if at.space == Space::File), "{e}");
}

#[test]
fn forged_lengths_fail_without_allocating() {
    // 4 GiB chunk length.
    let mut file = b"at".to_vec();
    file.extend_from_slice(&u32::MAX.to_le_bytes());
    file.extend_from_slice(&[0; 16]);
    let e = open_err(file.clone());
    assert!(matches!(e, Error::TooLarge { .. }), "{e}");
    // Under the limit but past the end of the file: rejected from the file size...
    let mut file = b"at".to_vec();
    file.extend_from_slice(&(32u32 << 20).to_le_bytes());
    file.extend_from_slice(&[0; 16]);
    let e = open_err(file.clone());
    assert!(matches!(e, Error::Truncated { .. }), "{e}");
    // ...or, with no known size, by running out of data.
    let e = TraceReader::from_reader(std::io::Cursor::new(file), None, Limits::default()).err().unwrap();
    assert!(matches!(e, Error::Truncated { .. }), "{e}");

    let call_with = |value: &dyn Fn(&mut Stream)| {
        let mut s = Stream::new(6, &[]);
        s.enter(0, 0, Some(("f", &["x"]))).arg(0);
        value(&mut s);
        s.end().leave(0).end();
        read_all(snappy(&s.bytes, 1 << 20))
    };
    // Blob of 2^40 bytes: over the limit.
    let (calls, err) = call_with(&|s| {
        s.byte(0x08).uint(1 << 40);
    });
    assert!(calls.is_empty());
    let err = err.unwrap();
    assert!(matches!(err, Error::TooLarge { at, .. } if at.call == Some(0)), "{err}");
    // 200 MiB string: under the limit, but the data is not there.
    let (_, err) = call_with(&|s| {
        s.byte(0x07).uint(200 << 20);
    });
    assert!(matches!(err, Some(Error::Truncated { .. })), "{err:?}");
    // Array of 2^62 elements.
    let (_, err) = call_with(&|s| {
        s.v_array(1 << 62).v_uint(1);
    });
    assert!(matches!(err, Some(Error::Truncated { .. })), "{err:?}");
    // Wide string of 2^60 units.
    let (_, err) = call_with(&|s| {
        s.byte(0x0f).uint(1 << 60);
    });
    assert!(matches!(err, Some(Error::TooLarge { .. })), "{err:?}");
    // Deep nesting.
    let (_, err) = call_with(&|s| {
        for _ in 0..100_000 {
            s.v_array(1);
        }
        s.v_null();
    });
    assert!(matches!(err, Some(Error::Corrupt { .. })), "{err:?}");
    // Varint overflow.
    let (_, err) = call_with(&|s| {
        s.byte(0x04);
        s.bytes.extend_from_slice(&[0xff; 11]);
    });
    assert!(matches!(err, Some(Error::Corrupt { .. })), "{err:?}");
    // Huge argument index.
    let mut s = Stream::new(6, &[]);
    s.enter(0, 0, Some(("f", &[]))).arg(1 << 40).v_null().end();
    let (_, err) = read_all(snappy(&s.bytes, 1 << 20));
    assert!(matches!(err, Some(Error::Corrupt { .. })), "{err:?}");
}

/// An argument index is checked against the signature, so
/// index 65535 of a one-argument function is an error naming the call and
/// offset, not 65,536 argument slots.
#[test]
fn argument_index_beyond_the_signature_is_corrupt() {
    let mut s = Stream::new(6, &[]);
    s.enter(0, 0, Some(("glFlush", &[]))).end().leave(0).end();
    s.enter(0, 1, Some(("glClearDepth", &["depth"]))).arg(0).v_double(1.0);
    let at = s.bytes.len() as u64;
    s.arg(65535).v_null().end().leave(1).end();
    let (calls, err) = read_all(snappy(&s.bytes, 1 << 20));
    assert_eq!(calls.len(), 1, "call 0 complete; call 1 failed while entering");
    let err = err.expect("an error");
    let msg = err.to_string();
    assert!(msg.contains("argument index 65535 out of range: glClearDepth has 1 arguments"), "{msg}");
    assert!(matches!(err, Error::Corrupt { at: l, .. } if l.call == Some(1) && l.offset == at), "{msg}");
}

/// Calls that never see their leave event are handed out
/// (incomplete, oldest first) once more than `max_pending_calls` are open,
/// instead of being kept to the end of the trace.
#[test]
fn calls_without_leave_events_do_not_pile_up() {
    let limits = Limits { max_pending_calls: 8, ..Limits::default() };
    let mut s = Stream::new(6, &[]);
    s.enter(0, 0, Some(("glVertex2f", &["x", "y"]))).arg(0).v_float(1.0).arg(1).v_float(2.0).end();
    for _ in 1..10_000 {
        s.enter(0, 0, None).arg(0).v_float(1.0).arg(1).v_float(2.0).end();
    }
    // A late leave for a flushed call is decoded and dropped.
    s.leave(0).end();
    let file = snappy(&s.bytes, 1 << 20);
    let mut reader = TraceReader::from_reader(std::io::Cursor::new(file), None, limits).unwrap();
    // The first call comes out while most of the trace is still unread.
    let first = reader.next_call().unwrap().unwrap();
    assert_eq!(first.no, 0);
    assert!(first.flags.is_incomplete());
    assert!(reader.stream_offset() < 1000, "offset {}", reader.stream_offset());
    let rest: Vec<_> = reader.by_ref().collect::<Result<_, _>>().unwrap();
    assert_eq!(rest.len(), 9_999);
    assert!(rest.iter().all(|c| c.flags.is_incomplete()));
    assert!(rest.windows(2).all(|w| w[0].no < w[1].no), "oldest first");
    assert_eq!(reader.flushed_incomplete(), 10_000 - 8);
}

/// Memory is budgeted by what decodes, not by the bytes in
/// the file: a compressed array of 20 million NULLs (1 byte each) or many
/// signatures exceed the budgets with an error naming the call.
#[test]
fn decoded_size_is_budgeted() {
    let mut s = Stream::new(6, &[]);
    s.enter(0, 0, Some(("glCallLists", &["lists"]))).arg(0).v_array(20_000_000);
    s.bytes.resize(s.bytes.len() + 20_000_000, 0x00);
    s.end().leave(0).end();
    let file = snappy(&s.bytes, 1 << 20);
    assert!(file.len() < 2 << 20, "{}", file.len());
    let (calls, err) = read_all(file);
    assert!(calls.is_empty(), "a call that fails while entering is not handed out");
    let err = err.expect("an error");
    assert!(matches!(err, Error::TooLarge { at, what: "decoded call", .. } if at.call == Some(0)), "{err}");

    let limits = Limits { max_signature_bytes: 1 << 16, ..Limits::default() };
    let mut s = Stream::new(6, &[]);
    for i in 0..10_000u64 {
        s.enter(0, i, Some(("glFunctionWithALongName", &["a", "b", "c"]))).end().leave(i).end();
    }
    let file = snappy(&s.bytes, 1 << 20);
    let reader = TraceReader::from_reader(std::io::Cursor::new(file), None, limits).unwrap();
    let err = reader.filter_map(Result::err).next().expect("an error");
    assert!(matches!(err, Error::TooLarge { what: "signature tables", .. }), "{err}");
}

#[test]
fn corrupt_tags_name_the_call() {
    let base = |s: &mut Stream| {
        s.enter(0, 0, Some(("f", &["x"]))).arg(0).v_uint(1).end().leave(0).end();
        s.enter(0, 0, None);
    };
    type Tail = fn(&mut Stream);
    let cases: [(&str, Tail); 3] = [
        ("unknown call detail", |s| {
            s.byte(0x09);
        }),
        ("unknown value type", |s| {
            s.arg(0).byte(0x10);
        }),
        ("integer", |s| {
            s.arg(0).v_enum(1, Some(&[]), 0).bytes.pop();
            s.bytes.pop();
            s.v_float(1.0);
        }),
    ];
    for (what, tail) in cases {
        let mut s = Stream::new(6, &[]);
        base(&mut s);
        tail(&mut s);
        s.end();
        let (calls, err) = read_all(snappy(&s.bytes, 1 << 20));
        assert_eq!(calls.len(), 1);
        let err = err.unwrap();
        let msg = err.to_string();
        assert!(msg.contains(what) && msg.contains("call 1"), "{msg}");
        assert!(matches!(err, Error::Corrupt { at, .. } if at.call == Some(1) && at.space == Space::Stream));
    }
    // Unknown event between calls.
    let mut s = Stream::new(6, &[]);
    base(&mut s);
    s.end().byte(0x02);
    let (calls, err) = read_all(snappy(&s.bytes, 1 << 20));
    assert_eq!(calls.len(), 2, "the pending call is still handed out");
    assert!(calls[1].flags.is_incomplete());
    assert!(matches!(err, Some(Error::Corrupt { at, .. }) if at.call.is_none()), "{err:?}");
}

/// Complete calls from a damaged trace must be a subset of the intact ones.
fn check_consistent(calls: &[ffvk_trace::Call], reference: &[ffvk_trace::Call]) {
    for c in calls.iter().filter(|c| !c.flags.is_incomplete()) {
        let r = reference.iter().find(|r| r.no == c.no).expect("unknown call number");
        assert_eq!(c, r);
    }
}

#[test]
fn every_prefix_fails_cleanly() {
    let stream = rich_stream();
    let (reference, _) = read_all(snappy(&stream, 1 << 20));

    // File prefixes: with one chunk, every proper prefix is truncated.
    let file = snappy(&stream, 1 << 20);
    for n in 0..file.len() {
        let (calls, err) = read_all(file[..n].to_vec());
        assert!(err.is_some(), "prefix {n}");
        check_consistent(&calls, &reference);
    }
    // Multi-chunk file prefixes: ending on a chunk boundary is a clean end.
    let file = snappy(&stream, 16);
    for n in 0..file.len() {
        let (calls, _) = read_all(file[..n].to_vec());
        check_consistent(&calls, &reference);
    }
    // Stream prefixes: an error unless the cut falls between events.
    let mut clean_ends = 0;
    for n in 1..stream.len() {
        let (calls, err) = read_all(snappy(&stream[..n], 1 << 20));
        check_consistent(&calls, &reference);
        match err {
            None => clean_ends += 1,
            Some(Error::Truncated { at, .. }) => assert!(at.offset <= n as u64),
            Some(e) => panic!("prefix {n}: {e}"),
        }
    }
    assert!(clean_ends >= 10, "{clean_ends}");
}

#[test]
fn random_corruption_never_panics() {
    let stream = rich_stream();
    let file = snappy(&stream, 32);
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    for _ in 0..3000 {
        // Damage the logical stream (reaches the parser)...
        let mut s = stream.clone();
        for _ in 0..1 + rng.below(3) {
            let i = rng.below(s.len());
            s[i] ^= 1 << rng.below(8);
        }
        let (calls, _) = read_all(snappy(&s, 1 << 20));
        assert!(calls.len() < 10_000);
        // ...and the container (reaches snappy).
        let mut f = file.clone();
        let i = rng.below(f.len());
        f[i] = rng.next() as u8;
        // Snappy has no checksum: damaged chunks may decode to other
        // valid-looking data, so only termination is checked.
        let _ = read_all(f);
    }
}

#[test]
fn reader_is_send() {
    fn assert_send<T: Send>() {}
    assert_send::<TraceReader>();
    assert_send::<ffvk_trace::Call>();
    assert_send::<Error>();
}
