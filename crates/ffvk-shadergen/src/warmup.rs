//! glslang's one-time set-up, started early on a thread of its own.
//!
//! The first compilation of a process builds glslang's built-in symbol tables for the
//! templates' `#version` and target (≈ 160 M instructions at 440, most of shaderc's share of
//! a cold first frame); every later compilation costs a few milliseconds. [`warm_up`] runs
//! that set-up beside instance and device creation, on the machine's other core, instead of
//! in front of the first draw. glslang builds the tables under a process-wide lock, so a
//! compilation that starts meanwhile waits for them rather than building them twice.

use std::sync::{Mutex, MutexGuard, Once};
use std::thread::JoinHandle;

use crate::compile::{shaderc_options, GLSL_VERSION};

static STARTED: Once = Once::new();
static THREAD: Mutex<Option<JoinHandle<()>>> = Mutex::new(None);

fn thread() -> MutexGuard<'static, Option<JoinHandle<()>>> {
    // A panic while holding the lock leaves only an Option behind: still usable.
    THREAD.lock().unwrap_or_else(|e| e.into_inner())
}

/// Starts glslang's set-up for the templates on a thread of its own, once per process
/// (later calls do nothing). Call it as early as a process knows it will compile shaders:
/// before creating the Vulkan instance. [`crate::ShaderCompiler`] waits for it before its
/// first compilation and when dropped, so the thread never outlives the compilers.
pub fn warm_up() {
    STARTED.call_once(|| {
        let spawned = std::thread::Builder::new().name("ffvk-glslang".into()).spawn(|| {
            if let Err(e) = compile_empty() {
                // The real compilations report their own errors; this one only warms up.
                log::debug!("ffvk: glslang warm-up compile failed: {e}");
            }
        });
        match spawned {
            Ok(handle) => *thread() = Some(handle),
            Err(e) => log::debug!("ffvk: no glslang warm-up thread ({e}); the first compile sets glslang up"),
        }
    });
}

/// Waits for the warm-up thread, if one runs.
pub(crate) fn wait() {
    // Taken out of the lock first: joining while holding it would block other waiters.
    let handle = thread().take();
    if let Some(h) = handle {
        if h.join().is_err() {
            log::debug!("ffvk: glslang warm-up thread panicked");
        }
    }
}

/// An empty vertex shader at the templates' version and with their options: what makes
/// glslang build the tables those compilations use.
fn compile_empty() -> Result<(), ffvk_shaderc::Error> {
    let compiler = ffvk_shaderc::Compiler::new()?;
    let options = shaderc_options()?;
    let source = format!("#version {GLSL_VERSION}\nvoid main() {{}}\n");
    compiler.compile(&source, ffvk_shaderc::ShaderKind::Vertex, "warm-up.vert", "main", &options).map(drop)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn warm_up_runs_once_and_compilers_wait_for_it() {
        warm_up();
        warm_up();
        let c = crate::ShaderCompiler::new().expect("shaderc");
        let words = c.compile("ff.vert", crate::Stage::Vertex, &crate::vertex_defines(&Default::default()));
        assert_eq!(words.expect("compiles")[0], 0x0723_0203);
        assert!(thread().is_none(), "the first compilation joined the warm-up thread");
        assert_eq!(compile_empty(), Ok(()));
    }
}
