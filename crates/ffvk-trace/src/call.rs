//! Decoded calls.

use std::ops::{BitOr, BitOrAssign};
use std::sync::Arc;

use crate::value::{FunctionSig, StackFrame, Value};

/// Per-call flags.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Hash)]
pub struct CallFlags(u32);

impl CallFlags {
    /// No flags.
    pub const NONE: CallFlags = CallFlags(0);
    /// The call was not made by the application but synthesised by the
    /// tracer (e.g. to record state it needs for replay).
    pub const FAKE: CallFlags = CallFlags(1 << 0);
    /// The trace ended before the call's leave event, so output arguments and
    /// the return value may be missing (typically the call that crashed).
    pub const INCOMPLETE: CallFlags = CallFlags(1 << 1);

    /// Raw bits.
    pub fn bits(self) -> u32 {
        self.0
    }

    /// Whether all flags in `other` are set.
    pub fn contains(self, other: CallFlags) -> bool {
        self.0 & other.0 == other.0
    }

    /// Shorthand for `contains(CallFlags::FAKE)`.
    pub fn is_fake(self) -> bool {
        self.contains(CallFlags::FAKE)
    }

    /// Shorthand for `contains(CallFlags::INCOMPLETE)`.
    pub fn is_incomplete(self) -> bool {
        self.contains(CallFlags::INCOMPLETE)
    }
}

impl BitOr for CallFlags {
    type Output = CallFlags;
    fn bitor(self, rhs: CallFlags) -> CallFlags {
        CallFlags(self.0 | rhs.0)
    }
}

impl BitOrAssign for CallFlags {
    fn bitor_assign(&mut self, rhs: CallFlags) {
        self.0 |= rhs.0;
    }
}

/// One argument of a call.
#[derive(Debug, Clone, PartialEq)]
pub struct Arg {
    /// Argument name from the function signature (`argN` for an index the
    /// signature does not name).
    pub name: Arc<str>,
    /// The value, `None` when the trace never recorded it (output arguments
    /// of an incomplete call, or arguments the tracer skipped).
    pub value: Option<Value>,
}

/// One traced call: enter and leave events merged.
#[derive(Debug, Clone, PartialEq)]
pub struct Call {
    /// Call number (calls are numbered from 0 in enter order).
    pub no: u32,
    /// Number of the thread that made the call.
    pub thread: u32,
    /// Function name (same as `sig.name`).
    pub name: Arc<str>,
    /// Signature of the function.
    pub sig: Arc<FunctionSig>,
    /// Arguments by position; at least as many as the signature names.
    pub args: Vec<Arg>,
    /// Return value, if the function returns one and the call completed.
    pub ret: Option<Value>,
    /// Flags.
    pub flags: CallFlags,
    /// Stack backtrace, innermost frame first, when the tracer recorded one.
    pub backtrace: Option<Vec<Arc<StackFrame>>>,
}

impl Call {
    pub(crate) fn new(no: u32, thread: u32, sig: Arc<FunctionSig>) -> Self {
        let args = sig.arg_names.iter().map(|name| Arg { name: name.clone(), value: None }).collect();
        Call { no, thread, name: sig.name.clone(), sig, args, ret: None, flags: CallFlags::NONE, backtrace: None }
    }

    /// Value of argument `index`, if recorded.
    pub fn arg(&self, index: usize) -> Option<&Value> {
        self.args.get(index)?.value.as_ref()
    }

    /// Value of the argument called `name`, if recorded.
    pub fn arg_named(&self, name: &str) -> Option<&Value> {
        self.args.iter().find(|a| &*a.name == name)?.value.as_ref()
    }
}
