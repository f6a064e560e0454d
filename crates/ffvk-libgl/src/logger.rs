//! Prints ffvk's `log` warnings (its "reported once" path, validation messages) to stderr:
//! a C program has no Rust logger of its own. `FFVK_GL_ERRORS=1` adds every GL error ffvk
//! records, with its reason (the `Info` level), to find why a program fails.

struct Stderr;

/// The level printed: `Info` (GL errors too) with FFVK_GL_ERRORS=1, else `Warn`.
fn level() -> log::LevelFilter {
    match std::env::var_os("FFVK_GL_ERRORS") {
        Some(v) if v == "1" => log::LevelFilter::Info,
        _ => log::LevelFilter::Warn,
    }
}

impl log::Log for Stderr {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= log::max_level()
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            eprintln!("ffvk-libgl: {}: {}", r.level(), r.args());
        }
    }
    fn flush(&self) {}
}

static LOGGER: Stderr = Stderr;

/// Installs the stderr logger unless the process already has one.
pub fn install() {
    if log::set_logger(&LOGGER).is_ok() {
        log::set_max_level(level());
    }
}
