//! `ffvk-replay`: replays an apitrace trace of a legacy OpenGL program
//! through ffvk, glretrace-style, and reports what ffvk could not replay.
//!
//! Exit status: 0 success, 1 usage or set-up error, 2 unreadable or corrupt
//! trace, 3 checks failed (`--strict`: unsupported calls, glGetError
//! or query mismatches; `--validation`: validation-layer messages).

mod args;
mod callset;
mod cli;
mod contexts;
#[cfg(test)]
mod coverage;
mod dispatch;
mod drawable;
mod names;
#[cfg(test)]
mod regress;
mod replay;
mod report;
mod snapshot;

use std::process::ExitCode;
use std::sync::atomic::Ordering;
use std::sync::{Arc, Mutex};

fn main() -> ExitCode {
    let opts = match cli::parse(std::env::args().skip(1)) {
        Ok(o) => o,
        Err(cli::CliError::Help) => {
            println!("{}", cli::USAGE);
            return ExitCode::SUCCESS;
        }
        Err(cli::CliError::Usage(msg)) => {
            eprintln!("ffvk-replay: {msg}\n\n{}", cli::USAGE);
            return ExitCode::from(1);
        }
    };

    only_the_chosen_driver();
    ffvk_vk::keep_freed_memory();

    // A panic inside ffvk on hostile input must still end as a clean error
    // naming the call: keep the message, print it our way.
    let panic_msg = Arc::new(Mutex::new(None::<String>));
    let slot = panic_msg.clone();
    std::panic::set_hook(Box::new(move |info| {
        if let Ok(mut m) = slot.lock() {
            *m = Some(info.to_string());
        }
    }));
    let result = std::panic::catch_unwind(|| replay::run(&opts));
    let _ = std::panic::take_hook();

    let mut report = match result {
        Ok(Ok(report)) => report,
        Ok(Err(replay::Failure::Setup(msg))) => {
            eprintln!("ffvk-replay: {msg}");
            return ExitCode::from(1);
        }
        Ok(Err(replay::Failure::Trace(msg))) => {
            eprintln!("ffvk-replay: error: {msg}");
            return ExitCode::from(2);
        }
        Err(_) => {
            let no = replay::CURRENT_CALL.load(Ordering::Relaxed);
            let msg = panic_msg.lock().ok().and_then(|m| m.clone()).unwrap_or_default();
            eprintln!("ffvk-replay: error: internal failure while replaying call {no}: {msg}");
            return ExitCode::from(2);
        }
    };

    report.finish();
    let _ = report.print(&mut std::io::stderr());
    if let Some(path) = &opts.report {
        let text = serde_json::to_string_pretty(&report.to_json()).unwrap_or_default();
        if let Err(e) = std::fs::write(path, text + "\n") {
            eprintln!("ffvk-replay: cannot write {}: {e}", path.display());
            return ExitCode::from(1);
        }
    }
    let strict_failed = opts.strict
        && (!report.unsupported.is_empty() || !report.mismatches.is_empty() || report.query_mismatch_count > 0);
    if strict_failed {
        eprintln!("ffvk-replay: --strict: unsupported calls, glGetError or query mismatches (see above)");
    }
    if strict_failed || !report.validation.is_empty() {
        return ExitCode::from(3);
    }
    ExitCode::SUCCESS
}

/// With the default device (lavapipe) and no driver selection of the user's own, points the
/// Vulkan loader at lavapipe's manifest only: loading every installed driver (Intel, Radeon,
/// …) to enumerate devices ffvk will not pick was a third of a warm start's time to first
/// frame. (`VK_DRIVER_FILES`, not `VK_LOADER_DRIVERS_SELECT`: the latter makes the loader
/// warn about every driver it skips.) Done here, in the replayer's own process, not in the
/// libraries (a program linking ffvk-libgl keeps its environment).
fn only_the_chosen_driver() {
    let user_chose = ["VK_ICD_FILENAMES", "VK_DRIVER_FILES", "VK_LOADER_DRIVERS_SELECT", "VK_LOADER_DRIVERS_DISABLE"]
        .iter()
        .any(|v| std::env::var_os(v).is_some());
    if user_chose || ffvk::DeviceChoice::from_env() != ffvk::DeviceChoice::Lavapipe {
        return;
    }
    let data_dirs = std::env::var("XDG_DATA_DIRS").unwrap_or_else(|_| "/usr/local/share:/usr/share".into());
    let dirs = ["/etc".to_string()].into_iter().chain(data_dirs.split(':').map(str::to_string));
    let manifest = dirs
        .filter_map(|d| std::fs::read_dir(std::path::Path::new(&d).join("vulkan/icd.d")).ok())
        .flat_map(|entries| entries.flatten().map(|e| e.path()))
        .find(|p| {
            // This architecture's manifest only (a multiarch system also has i686's).
            let n = p.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
            n.starts_with("lvp_icd") && (n.contains(std::env::consts::ARCH) || n == "lvp_icd.json")
        });
    if let Some(m) = manifest {
        // Single-threaded here: nothing else reads the environment yet.
        std::env::set_var("VK_DRIVER_FILES", m);
    }
}
