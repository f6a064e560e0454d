//! Shared test setup.

use std::sync::Once;

/// Gives the EGL/Mesa loaders a runtime dir (they warn without one). Runs once per
/// process, before the first context, so no other thread reads the environment meanwhile.
pub fn setup() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
            let dir = std::env::temp_dir().join(format!("ffvk-ref-xdg-{}", std::process::id()));
            let _ = std::fs::create_dir_all(&dir);
            std::env::set_var("XDG_RUNTIME_DIR", dir);
        }
    });
}
