//! Hashes what determines the SPIR-V ffvk generates (the GLSL sources and the shader
//! generator's own code) into `FFVK_SHADER_SOURCES_HASH`, part of every on-disk SPIR-V
//! cache key: a changed shader source can never be answered from an old cache entry.

use std::path::{Path, PathBuf};

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            files(&p, out);
        } else {
            out.push(p);
        }
    }
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut list = Vec::new();
    for dir in ["glsl", "crates/ffvk-shadergen/src"] {
        let d = root.join(dir);
        println!("cargo:rerun-if-changed={}", d.display());
        files(&d, &mut list);
    }
    list.sort();
    // FNV-1a over (relative name, contents) of every file.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for p in &list {
        let name = p.strip_prefix(&root).unwrap_or(p).to_string_lossy().into_owned();
        for b in name.bytes().chain([0]).chain(std::fs::read(p).unwrap_or_default()) {
            h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }
    println!("cargo:rustc-env=FFVK_SHADER_SOURCES_HASH={h:016x}");
}
