//! Debug messages in the spirit of KHR_debug: every GL error a context records, and every
//! call ffvk accepts but does not carry out as GL would ("not implemented", "draw skipped"),
//! becomes a [`DebugMessage`] naming the call and, where the error site knows them, the
//! offending argument and the sizes given and needed.
//!
//! Where a message goes, first match wins:
//! 1. the context's callback ([`crate::GlContext::set_debug_callback`]);
//! 2. the `log` crate, when the program installed a logger (errors at `Info`, everything
//!    else at `Warn`);
//! 3. otherwise stderr, the first occurrence of each kind only (a kind is one site in
//!    ffvk's source), so a program that ignores its errors is told once and not flooded.
//!    `FFVK_MESSAGES=0` in the environment or [`set_stderr_messages`]`(false)` turns this
//!    off.

use std::collections::HashSet;
use std::fmt;
use std::panic::Location;
use std::sync::atomic::{AtomicU8, Ordering};
use std::sync::Mutex;

use crate::consts as gl;
use crate::GLenum;

mod tables {
    include!(concat!(env!("OUT_DIR"), "/debug_tables.rs"));
}

/// Who produced a message (KHR_debug's DEBUG_SOURCE_*).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DebugSource {
    /// The GL API: a call's validation or its execution in ffvk.
    Api,
    /// Anything else (the Vulkan backend).
    Other,
}

/// What a message is about (KHR_debug's DEBUG_TYPE_*).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DebugType {
    /// A GL error was recorded (glGetError returns it).
    Error,
    /// The call was accepted but ffvk does not do what GL does (not implemented, draw
    /// skipped): the picture may differ from real GL's.
    UndefinedBehavior,
    /// Correct but slow.
    Performance,
    /// Anything else.
    Other,
}

/// How much it matters (KHR_debug's DEBUG_SEVERITY_*).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum DebugSeverity {
    /// Errors.
    High,
    /// Output that differs from GL's.
    Medium,
    /// Performance and minor issues.
    Low,
    /// Information.
    Notification,
}

/// One debug message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DebugMessage {
    /// Who produced it.
    pub source: DebugSource,
    /// What it is about.
    pub kind: DebugType,
    /// How much it matters.
    pub severity: DebugSeverity,
    /// The GL error code for [`DebugType::Error`], 0 otherwise.
    pub id: u32,
    /// The GL call, e.g. `"glTexImage2D"`, when known.
    pub call: Option<&'static str>,
    /// The whole message, e.g. `"glTexImage2D: GL_INVALID_OPERATION: pixel slice has 100
    /// bytes, 12288 needed"`.
    pub text: String,
}

impl fmt::Display for DebugMessage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

/// A debug-message callback (see [`crate::GlContext::set_debug_callback`]).
pub type DebugCallback = Box<dyn FnMut(&DebugMessage) + Send>;

/// The GL name of an error code (`GL_INVALID_ENUM`, ...); `"unknown error"` otherwise.
pub fn error_name(code: GLenum) -> &'static str {
    match code {
        gl::NO_ERROR => "GL_NO_ERROR",
        gl::INVALID_ENUM => "GL_INVALID_ENUM",
        gl::INVALID_VALUE => "GL_INVALID_VALUE",
        gl::INVALID_OPERATION => "GL_INVALID_OPERATION",
        gl::STACK_OVERFLOW => "GL_STACK_OVERFLOW",
        gl::STACK_UNDERFLOW => "GL_STACK_UNDERFLOW",
        gl::OUT_OF_MEMORY => "GL_OUT_OF_MEMORY",
        gl::INVALID_FRAMEBUFFER_OPERATION => "GL_INVALID_FRAMEBUFFER_OPERATION",
        _ => "unknown error",
    }
}

/// The GL name of an enum value (`0x0DE1` → `"GL_TEXTURE_2D"`), from ffvk's token list.
/// Values shared by several tokens give the first core one (`0` → `"GL_FALSE"`).
pub fn enum_name(value: GLenum) -> Option<&'static str> {
    let t = tables::ENUMS;
    t.binary_search_by_key(&value, |e| e.0).ok().map(|i| t[i].1)
}

/// An enum value for a message: its name and hex value when it has a name (and is not one
/// of the small values many tokens share), the hex value otherwise.
pub fn enum_label(value: GLenum) -> String {
    match enum_name(value) {
        Some(n) if value >= 0x100 => format!("{n} (0x{value:04X})"),
        _ => format!("0x{value:04X}"),
    }
}

/// A glBegin mode for a message (`GL_TRIANGLES`), its hex value when it is none.
pub(crate) fn mode_label(mode: GLenum) -> String {
    const MODES: [&str; 10] = [
        "GL_POINTS",
        "GL_LINES",
        "GL_LINE_LOOP",
        "GL_LINE_STRIP",
        "GL_TRIANGLES",
        "GL_TRIANGLE_STRIP",
        "GL_TRIANGLE_FAN",
        "GL_QUADS",
        "GL_QUAD_STRIP",
        "GL_POLYGON",
    ];
    MODES.get(mode as usize).map_or_else(|| format!("0x{mode:04X}"), |m| m.to_string())
}

/// The GL call that the source line `loc` of this crate belongs to.
pub(crate) fn call_at(loc: &Location<'_>) -> Option<&'static str> {
    let (_, fun, gl_name) = function_at(loc)?;
    if !gl_name.is_empty() {
        return Some(gl_name);
    }
    // Helpers shared by the variants of a call (by function name, so moving them between
    // files keeps their names).
    Some(match fun {
        "set_cap" => "glEnable/glDisable",
        "mult" => "glMultMatrix/glRotate/glTranslate/glScale",
        "push" => "glPushAttrib",
        "pop" => "glPopAttrib",
        "raster_pos" => "glRasterPos",
        "window_pos" => "glWindowPos",
        "bound_fbo" => "glFramebufferTexture2D/glFramebufferRenderbuffer",
        "gen" => "glGenFramebuffers/glGenRenderbuffers",
        "light" => "glLight",
        "light_model" => "glLightModel",
        "material" => "glMaterial",
        "get_tex_level_parameter" => "glGetTexLevelParameter",
        "pixel_store" => "glPixelStore",
        "tex_env" => "glTexEnv",
        "tex_gen" => "glTexGen",
        "tex_parameter" => "glTexParameter",
        "client_state" => "glEnableClientState/glDisableClientState",
        "draw_indexed" => "glDrawArrays/glDrawElements",
        "draw_pixels_image" => "glDrawPixels",
        _ => return None,
    })
}

/// (file, function, GL name or "") for a source location of this crate.
fn function_at(loc: &Location<'_>) -> Option<(&'static str, &'static str, &'static str)> {
    let path = loc.file().replace('\\', "/");
    let rel = match path.rfind("/src/") {
        Some(i) => &path[i + 5..],
        None => path.strip_prefix("src/")?,
    };
    let (file, fns) = tables::FUNCTIONS.iter().find(|(f, _)| *f == rel)?;
    let &(_, fun, gl_name) = fns.iter().take_while(|(l, _, _)| *l <= loc.line()).last()?;
    Some((file, fun, gl_name))
}

/// Where a message without a known call came from, for its text.
fn site(loc: &Location<'_>) -> String {
    let path = loc.file().replace('\\', "/");
    let short = path.rfind("/src/").map_or(path.as_str(), |i| &path[i + 1..]);
    match function_at(loc) {
        Some((_, fun, _)) => format!("ffvk-gl {short}:{} ({fun})", loc.line()),
        None => format!("ffvk-gl {short}:{}", loc.line()),
    }
}

/// Builds the message for an error `code` recorded at `loc`, with optional detail.
pub(crate) fn error_message(code: GLenum, loc: &Location<'_>, detail: Option<fmt::Arguments<'_>>) -> DebugMessage {
    let call = call_at(loc);
    let mut text = match call {
        Some(c) => format!("{c}: {}", error_name(code)),
        None => format!("{} in {}", error_name(code), site(loc)),
    };
    if let Some(d) = detail {
        text.push_str(": ");
        let _ = fmt::write(&mut text, d);
    }
    DebugMessage {
        source: DebugSource::Api,
        kind: DebugType::Error,
        severity: DebugSeverity::High,
        id: code,
        call,
        text,
    }
}

/// Builds a non-error message reported at `loc`.
pub(crate) fn report_message(kind: DebugType, loc: &Location<'_>, what: fmt::Arguments<'_>) -> DebugMessage {
    let call = call_at(loc);
    let what = what.to_string();
    // Messages that already name their call keep their text as it is.
    let text = match call {
        Some(c) if !what.starts_with("gl") => format!("{c}: {what}"),
        _ => what,
    };
    let severity = match kind {
        DebugType::Error => DebugSeverity::High,
        DebugType::UndefinedBehavior => DebugSeverity::Medium,
        DebugType::Performance => DebugSeverity::Low,
        DebugType::Other => DebugSeverity::Notification,
    };
    DebugMessage { source: DebugSource::Api, kind, severity, id: 0, call, text }
}

/// 0 = not decided yet (read FFVK_MESSAGES on first use), 1 = on, 2 = off.
static STDERR: AtomicU8 = AtomicU8::new(0);

/// Turns the once-per-kind stderr messages (used when a context has no callback and the
/// program no logger) on or off for the whole process. The default is on unless the
/// environment has `FFVK_MESSAGES=0`.
pub fn set_stderr_messages(on: bool) {
    STDERR.store(if on { 1 } else { 2 }, Ordering::Relaxed);
}

fn stderr_on() -> bool {
    match STDERR.load(Ordering::Relaxed) {
        0 => {
            let on = !matches!(std::env::var_os("FFVK_MESSAGES"), Some(v) if v == "0");
            set_stderr_messages(on);
            on
        }
        v => v == 1,
    }
}

/// A source site: file, line, column.
type Site = (&'static str, u32, u32);

/// The kinds already printed to stderr: one per source site.
static PRINTED: Mutex<Option<HashSet<Site>>> = Mutex::new(None);

/// Whether the first message of `loc`'s kind is still to be printed (marks it printed).
fn first_of_kind(loc: &Location<'static>) -> bool {
    let Ok(mut set) = PRINTED.lock() else { return false };
    set.get_or_insert_with(HashSet::new).insert((loc.file(), loc.line(), loc.column()))
}

/// A context's message sink.
#[derive(Default)]
pub(crate) struct Messages {
    pub(crate) callback: Option<DebugCallback>,
}

impl Messages {
    /// Whether anyone will see a message of `kind` (so building one is worth it).
    pub(crate) fn wanted(&self, kind: DebugType, loc: &Location<'static>) -> bool {
        if self.callback.is_some() {
            return true;
        }
        match log::max_level() {
            log::LevelFilter::Off => stderr_on() && !printed(loc),
            max => log_level(kind) <= max,
        }
    }

    /// Delivers `m`, produced at `loc`.
    pub(crate) fn deliver(&mut self, m: &DebugMessage, loc: &Location<'static>) {
        if let Some(cb) = &mut self.callback {
            return cb(m);
        }
        if log::max_level() != log::LevelFilter::Off {
            return log::log!(log_level(m.kind), "ffvk: {}", m.text);
        }
        if stderr_on() && first_of_kind(loc) {
            eprintln!("ffvk: {} (further messages of this kind are not printed; FFVK_MESSAGES=0 silences all)", m.text);
        }
    }
}

/// The `log` level of a message type: errors at Info (glGetError reports them already),
/// the rest at Warn.
fn log_level(kind: DebugType) -> log::Level {
    if kind == DebugType::Error {
        log::Level::Info
    } else {
        log::Level::Warn
    }
}

fn printed(loc: &Location<'static>) -> bool {
    PRINTED.lock().map_or(true, |s| s.as_ref().is_some_and(|s| s.contains(&(loc.file(), loc.line(), loc.column()))))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names() {
        assert_eq!(error_name(gl::INVALID_ENUM), "GL_INVALID_ENUM");
        assert_eq!(error_name(0x1234), "unknown error");
        assert_eq!(enum_name(gl::TEXTURE_2D), Some("GL_TEXTURE_2D"));
        assert_eq!(enum_label(gl::TEXTURE_CUBE_MAP), "GL_TEXTURE_CUBE_MAP (0x8513)");
        assert_eq!(enum_label(0xFFFF_0000), "0xFFFF0000");
    }

    #[test]
    fn call_names_come_from_the_source() {
        let tables = tables::FUNCTIONS;
        assert!(tables.iter().any(|(f, _)| *f == "facade.rs"), "facade.rs scanned");
        let all: Vec<_> = tables.iter().flat_map(|(_, v)| v.iter()).collect();
        assert!(all.iter().any(|(_, f, g)| *f == "tex_image_2d" && *g == "glTexImage2D"));
        assert!(all.iter().any(|(_, f, g)| *f == "get_integer_v" && *g == "glGetIntegerv"));
    }
}
