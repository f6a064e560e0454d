//! Header and event decoding, pairing enter and leave events into calls.

use std::collections::VecDeque;
use std::fs::File;
use std::io::{BufReader, Read};
use std::path::Path;
use std::sync::Arc;

use crate::call::{Arg, Call, CallFlags};
use crate::container::{Compression, Container};
use crate::error::{Error, Location, Result, Space};
use crate::parser::Parser;
use crate::pending::Pending;
use crate::stream::Stream;
use crate::value::FunctionSig;
use crate::Limits;

/// Newest trace format version this reader understands (apitrace 11 writes 6).
pub const MAX_VERSION: u32 = 6;

const EVENT_ENTER: u8 = 0x00;
const EVENT_LEAVE: u8 = 0x01;

const CALL_END: u8 = 0x00;
const CALL_ARG: u8 = 0x01;
const CALL_RET: u8 = 0x02;
const CALL_THREAD: u8 = 0x03;
const CALL_BACKTRACE: u8 = 0x04;
const CALL_FLAGS: u8 = 0x05;

/// Signature ids below this keep a recycled call ([`TraceReader::recycle`]).
const SPARE_IDS: u64 = 1 << 14;

/// Bit of the `CALL_FLAGS` detail marking tracer-generated calls.
const TRACE_FLAG_FAKE: u64 = 1 << 0;

/// What the reader does next.
enum State {
    /// Decoding events.
    Events,
    /// The stream ended (or failed): hand out the calls still waiting for
    /// their leave event, then the deferred error, if any.
    Draining(Option<Error>),
    /// Nothing more to yield.
    Done,
}

/// Streaming reader of an apitrace `.trace` file.
///
/// Iterating yields one [`Call`] per leave event (in leave order, which for
/// multi-threaded traces may differ from call-number order).  Calls whose
/// leave event never arrives are yielded, flagged
/// [`CallFlags::INCOMPLETE`], when the stream ends, or earlier, oldest
/// first, once more than [`Limits::max_pending_calls`] are open.  If the
/// stream is truncated or corrupt, the pending calls are yielded first and
/// the error last; the iterator then ends.
pub struct TraceReader {
    parser: Parser,
    semantic_version: u32,
    properties: Vec<(String, String)>,
    /// Entered calls waiting for their leave event, by call number, with
    /// the bytes each has taken of its budget.
    pending: Pending,
    /// Calls ready to be handed out before the next event is decoded
    /// (pending calls flushed as incomplete).
    ready: VecDeque<Box<Call>>,
    /// Bytes the pending calls take together.
    pending_bytes: u64,
    /// Number of calls handed out incomplete before the end of the trace.
    flushed: u64,
    next_call_no: u32,
    state: State,
    /// Stand-in signature for leave events of unknown calls.
    unknown_sig: Arc<FunctionSig>,
    /// Calls handed back by [`TraceReader::recycle`], by signature id (ids below
    /// [`SPARE_IDS`]), values emptied: the next call of that function reuses the whole
    /// call, its argument vector, names and signature, without touching a reference count
    /// (a signature id keeps its signature for the whole trace).
    spare: Vec<Option<Box<Call>>>,
    /// The call [`TraceReader::next_call_ref`] handed out last: recycled on the next call.
    out: Option<Box<Call>>,
}

impl TraceReader {
    /// Open a trace file with default [`Limits`].
    pub fn open(path: impl AsRef<Path>) -> Result<Self> {
        Self::open_with_limits(path, Limits::default())
    }

    /// Open a trace file with explicit limits.
    pub fn open_with_limits(path: impl AsRef<Path>, limits: Limits) -> Result<Self> {
        let io_err = |source| Error::Io { at: Location { call: None, offset: 0, space: Space::File }, source };
        let file = File::open(path.as_ref()).map_err(io_err)?;
        let len = file.metadata().map_err(io_err)?.len();
        Self::new(Box::new(BufReader::new(file)), Some(len), limits)
    }

    /// Read a trace from any byte source (e.g. an in-memory buffer).
    /// `file_len`, when known, lets forged chunk lengths be rejected early.
    pub fn from_reader<R: Read + Send + 'static>(reader: R, file_len: Option<u64>, limits: Limits) -> Result<Self> {
        Self::new(Box::new(reader), file_len, limits)
    }

    /// Read a trace held in memory.
    pub fn from_bytes(bytes: Vec<u8>) -> Result<Self> {
        let len = bytes.len() as u64;
        Self::from_reader(std::io::Cursor::new(bytes), Some(len), Limits::default())
    }

    fn new(file: Box<dyn Read + Send>, file_len: Option<u64>, limits: Limits) -> Result<Self> {
        let container = Container::new(file, file_len, &limits)?;
        let mut parser = Parser::new(Stream::new(container), limits);

        let version = parser.stream.uint("trace version")?;
        let unknown = |semantic| Error::UnknownVersion { version, semantic, max: MAX_VERSION };
        let version32 = u32::try_from(version).ok().filter(|v| *v <= MAX_VERSION).ok_or_else(|| unknown(None))?;
        parser.version = version32;

        let mut semantic_version = version32;
        let mut properties = Vec::new();
        if version32 >= 6 {
            let semantic = parser.stream.uint("semantic version")?;
            // The semantic version can lag behind (a newer writer emitting
            // an older meaning), never lead.
            semantic_version =
                u32::try_from(semantic).ok().filter(|s| *s <= version32).ok_or_else(|| unknown(Some(semantic)))?;
            loop {
                let name = parser.sig_bytes("property name")?;
                if name.is_empty() {
                    break;
                }
                let value = parser.sig_bytes("property value")?;
                properties
                    .push((String::from_utf8_lossy(&name).into_owned(), String::from_utf8_lossy(&value).into_owned()));
            }
        }

        Ok(TraceReader {
            parser,
            semantic_version,
            properties,
            pending: Pending::default(),
            ready: VecDeque::new(),
            pending_bytes: 0,
            flushed: 0,
            next_call_no: 0,
            state: State::Events,
            unknown_sig: Arc::new(FunctionSig { id: u64::MAX, name: Arc::from("<unknown>"), arg_names: Vec::new() }),
            spare: Vec::new(),
            out: None,
        })
    }

    /// Trace format version (0 to [`MAX_VERSION`]).
    pub fn version(&self) -> u32 {
        self.parser.version
    }

    /// Semantic version: how calls should be interpreted (equal to
    /// [`version`](Self::version) before version 6).
    pub fn semantic_version(&self) -> u32 {
        self.semantic_version
    }

    /// Header properties (version 6+), e.g. `process.name`, in trace order.
    pub fn properties(&self) -> &[(String, String)] {
        &self.properties
    }

    /// Value of a header property.
    pub fn property(&self, name: &str) -> Option<&str> {
        self.properties.iter().find(|(n, _)| n == name).map(|(_, v)| v.as_str())
    }

    /// Container compression.
    pub fn compression(&self) -> Compression {
        self.parser.stream.container().compression()
    }

    /// Current offset in the decompressed stream (for progress reporting).
    pub fn stream_offset(&self) -> u64 {
        self.parser.stream.offset()
    }

    /// Number of calls handed out as incomplete before the end of the trace
    /// because too many calls were waiting for their leave event.
    pub fn flushed_incomplete(&self) -> u64 {
        self.flushed
    }

    /// The next complete (or, at the end, incomplete) call; `Ok(None)` at
    /// the end of the trace.  After an error, returns `Ok(None)`.
    pub fn next_call(&mut self) -> Result<Option<Call>> {
        Ok(self.next_boxed()?.map(|c| *c))
    }

    /// [`next_call`](Self::next_call) lent rather than given: the call stays in the
    /// reader and is recycled ([`recycle`](Self::recycle)) when the next one is asked
    /// for, so a loop over a trace moves no call and allocates nothing per call in the
    /// steady state (the replayer's loop).
    pub fn next_call_ref(&mut self) -> Result<Option<&Call>> {
        if let Some(c) = self.out.take() {
            self.recycle_boxed(c);
        }
        self.out = self.next_boxed()?;
        Ok(self.out.as_deref())
    }

    fn next_boxed(&mut self) -> Result<Option<Box<Call>>> {
        loop {
            if let Some(call) = self.ready.pop_front() {
                return Ok(Some(call));
            }
            match &mut self.state {
                State::Done => return Ok(None),
                State::Draining(err) => {
                    if let Some((_, (mut call, used))) = self.pending.pop_first() {
                        self.pending_bytes -= used;
                        call.flags |= CallFlags::INCOMPLETE;
                        return Ok(Some(call));
                    }
                    let err = err.take();
                    self.state = State::Done;
                    return match err {
                        Some(e) => Err(e),
                        None => Ok(None),
                    };
                }
                State::Events => match self.event() {
                    Ok(Some(call)) => return Ok(Some(call)),
                    Ok(None) => {}
                    Err(e) => self.state = State::Draining(Some(e)),
                },
            }
        }
    }

    /// Hands a call back once its consumer is done with it: the next call of the same
    /// function reuses it (argument vector, names and signature), so a loop that recycles
    /// every call allocates and reference-counts nothing per call in the steady state.
    /// Optional; dropping calls is fine too.
    pub fn recycle(&mut self, call: Call) {
        self.recycle_boxed(Box::new(call))
    }

    fn recycle_boxed(&mut self, mut call: Box<Call>) {
        let id = call.sig.id;
        // Only signatures of a modest size and a dense id are kept (one call each), and
        // only calls of the reader's own signatures (a caller could hand back any call):
        // the next call of that id must get that signature.
        let ours = self.parser.functions.get(&id).is_some_and(|s| Arc::ptr_eq(s, &call.sig));
        if id >= SPARE_IDS || call.args.len() != call.sig.arg_names.len() || call.args.len() > 64 || !ours {
            return;
        }
        // The values go now (a blob must not stay alive until the next call of its
        // function); the names stay for that call.
        for a in &mut call.args {
            a.value = None;
        }
        call.ret = None;
        call.backtrace = None;
        call.flags = CallFlags::NONE;
        if !Arc::ptr_eq(&call.name, &call.sig.name) {
            call.name = call.sig.name.clone();
        }
        let i = id as usize;
        if self.spare.len() <= i {
            self.spare.resize_with(i + 1, || None);
        }
        self.spare[i] = Some(call);
    }

    /// A new call of the signature `id` (just read): a recycled call of that signature
    /// when one waits (values empty), else a fresh one of the signature, read from the
    /// stream on its first use.
    fn new_call(&mut self, no: u32, thread: u32, id: u64) -> Result<Box<Call>> {
        if let Some(mut call) = self.spare.get_mut(id as usize).and_then(Option::take) {
            call.no = no;
            call.thread = thread;
            return Ok(call);
        }
        let sig = self.parser.function_sig_of(id)?;
        Ok(Box::new(Call::new(no, thread, sig)))
    }

    /// Decode one event; returns a call when a leave event completes one.
    fn event(&mut self) -> Result<Option<Box<Call>>> {
        self.parser.stream.call = None;
        let at = self.parser.stream.loc();
        let Some(kind) = self.parser.stream.try_byte()? else {
            self.state = State::Draining(None);
            return Ok(None);
        };
        match kind {
            EVENT_ENTER => {
                let thread = if self.parser.version >= 4 { self.parser.stream.uint32("thread number")? } else { 0 };
                let no = self.next_call_no;
                self.parser.stream.call = Some(no);
                self.next_call_no =
                    no.checked_add(1).ok_or_else(|| self.parser.stream.corrupt("more than 2^32 calls"))?;
                let id = self.parser.stream.uint("function signature id")?;
                let call = self.new_call(no, thread, id)?;
                self.parser.call_budget = self.parser.limits.max_call_bytes;
                let slots = call.args.len() as u64 * std::mem::size_of::<Arg>() as u64;
                self.parser.charge_call(slots + std::mem::size_of::<Call>() as u64)?;
                // Decoded where it waits for its leave event: no move of the call.
                let entry = self.pending.insert(no, (call, 0));
                if let Err(e) = details(&mut self.parser, &mut entry.0, true) {
                    // A call that fails while entering is not handed out.
                    self.pending.remove(no);
                    return Err(e);
                }
                let used = self.parser.limits.max_call_bytes - self.parser.call_budget;
                entry.1 = used;
                self.pending_bytes += used;
                self.flush_pending();
                // Nearly always (one thread, no nesting) the call's leave event comes
                // next: decoded now, the call skips a round through the event loop and
                // the lookup of its pending slot. Same steps and errors as EVENT_LEAVE.
                if self.pending.is_last(no) && self.parser.stream.take_tagged_uint(EVENT_LEAVE, u64::from(no)) {
                    return self.leave(no).map(Some);
                }
                Ok(None)
            }
            EVENT_LEAVE => {
                let no = self.parser.stream.uint32("call number")?;
                self.parser.stream.call = Some(no);
                match self.pending.get_mut(no) {
                    Some(_) => self.leave(no).map(Some),
                    None => {
                        // apitrace tolerates this too (it happens when a trace
                        // is cut between an enter and its leave, or after the
                        // call was flushed as incomplete); decode and drop the
                        // details.
                        log::warn!("trace: leave event for unknown call {no}");
                        self.parser.call_budget = self.parser.limits.max_call_bytes;
                        let mut dummy = Call::new(no, 0, self.unknown_sig.clone());
                        details(&mut self.parser, &mut dummy, false)?;
                        Ok(None)
                    }
                }
            }
            other => Err(Error::Corrupt { at, what: format!("unknown event type 0x{other:02x}") }),
        }
    }

    /// The details of the leave event of call `no` (waiting in `pending`; its number
    /// read), and the call, now complete, out of its slot.
    fn leave(&mut self, no: u32) -> Result<Box<Call>> {
        let (call, used) = self.pending.get_mut(no).expect("the caller found the call waiting");
        self.parser.call_budget = self.parser.limits.max_call_bytes.saturating_sub(*used);
        // On an error the call keeps waiting with what the enter event
        // recorded: it is handed out as incomplete before the error.
        details(&mut self.parser, call, true)?;
        let (call, used) = self.pending.remove(no).expect("the call just decoded waits");
        self.pending_bytes -= used;
        Ok(call)
    }

    /// Hands out the oldest open calls while more than
    /// [`Limits::max_pending_calls`] wait for their leave event, or while
    /// they take more than one call's budget together: apitrace only leaves
    /// a call open when the program died inside it, so a trace with many
    /// open calls is damaged, and keeping them all would let it hold memory
    /// to the end.
    fn flush_pending(&mut self) {
        let limits = self.parser.limits;
        while self.pending.len() > limits.max_pending_calls as usize || self.pending_bytes > limits.max_call_bytes {
            let Some((no, (mut call, used))) = self.pending.pop_first() else { break };
            self.pending_bytes -= used;
            if self.flushed == 0 {
                log::warn!(
                    "trace: call {no} ({}) still has no leave event with {} calls open; handing it out incomplete",
                    call.name,
                    self.pending.len() + 1
                );
            }
            self.flushed += 1;
            call.flags |= CallFlags::INCOMPLETE;
            self.ready.push_back(call);
        }
    }
}

/// `call_detail*` up to and including the terminator.  With `keep` false (a leave event
/// of a call not seen) the details are decoded and dropped.  A free function over the
/// parser, so that a call can be decoded where it waits in the reader's pending slot.
fn details(p: &mut Parser, call: &mut Call, keep: bool) -> Result<()> {
    loop {
        let at = p.stream.loc();
        match p.stream.byte("call detail")? {
            CALL_END => return Ok(()),
            CALL_ARG => {
                let index = p.stream.uint("argument index")?;
                if !keep {
                    p.arg_value()?;
                    continue;
                }
                // apitrace's writer numbers arguments by the signature, so
                // an index past it is damage, and storing it would let one
                // byte allocate up to `index` argument slots.
                let Some(arg) = usize::try_from(index).ok().and_then(|i| call.args.get_mut(i)) else {
                    return Err(Error::Corrupt {
                        at,
                        what: format!(
                            "argument index {index} out of range: {} has {} arguments",
                            call.name,
                            call.args.len()
                        ),
                    });
                };
                p.arg_into(&mut arg.value)?;
            }
            CALL_RET => call.ret = Some(p.value(0)?),
            // Before version 4 the thread came as a detail; accept it in
            // any version.
            CALL_THREAD => call.thread = p.stream.uint32("thread number")?,
            CALL_BACKTRACE => call.backtrace = Some(p.backtrace()?),
            CALL_FLAGS => {
                let flags = p.stream.uint("call flags")?;
                if flags & TRACE_FLAG_FAKE != 0 {
                    call.flags |= CallFlags::FAKE;
                }
            }
            other => return Err(Error::Corrupt { at, what: format!("unknown call detail 0x{other:02x}") }),
        }
    }
}

impl Iterator for TraceReader {
    type Item = Result<Call>;

    fn next(&mut self) -> Option<Self::Item> {
        self.next_call().transpose()
    }
}

impl std::iter::FusedIterator for TraceReader {}
