//! GLSL → SPIR-V through shaderc (glslang), with `#include` resolved from the `glsl/`
//! sources and SPIR-V cached per stage by that stage's half of the key.
//!
//! The sources are embedded at build time (`include_str!`) so binaries need no files at
//! run time; `FFVK_GLSL_DIR` overrides them from disk for shader development.

use std::collections::HashMap;

use std::sync::Arc;

use crate::key::{fragment_defines, vertex_defines, FragmentKey, ShaderKey, VertexKey};

/// The GLSL sources shipped with ffvk: (include name, text).
const SOURCES: &[(&str, &str)] = &[
    ("ff.vert", include_str!("../glsl/ff.vert")),
    ("ff.frag", include_str!("../glsl/ff.frag")),
    ("common.glsl", include_str!("../glsl/common.glsl")),
    ("texgen_unit.glsl", include_str!("../glsl/texgen_unit.glsl")),
    ("texsample_unit.glsl", include_str!("../glsl/texsample_unit.glsl")),
    ("texenv_unit.glsl", include_str!("../glsl/texenv_unit.glsl")),
    ("combine.glsl", include_str!("../glsl/combine.glsl")),
    ("lighting.glsl", include_str!("../glsl/lighting.glsl")),
    ("light_one.glsl", include_str!("../glsl/light_one.glsl")),
    ("polycube.glsl", include_str!("../glsl/polycube.glsl")),
    ("accum.vert", include_str!("../glsl/accum.vert")),
    ("accum.frag", include_str!("../glsl/accum.frag")),
];

/// FNV-1a hashes of the generator's own code, which decides the SPIR-V as much as the GLSL
/// does (defines, `#include` resolution, compile options). Computed by rustc from the text
/// it compiles (one constant per file: const evaluation has a step budget); the text itself
/// is not kept in the binary.
const GENERATOR: [u64; 4] = [GEN_LIB, GEN_COMPILE, GEN_KEY, GEN_UBER];
const GEN_LIB: u64 = fnv1a(FNV_OFFSET, include_bytes!("lib.rs"));
const GEN_COMPILE: u64 = fnv1a(FNV_OFFSET, include_bytes!("compile.rs"));
const GEN_KEY: u64 = fnv1a(FNV_OFFSET, include_bytes!("key.rs"));
const GEN_UBER: u64 = fnv1a(FNV_OFFSET, include_bytes!("uber.rs"));

const FNV_OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

/// FNV-1a (64 bits) of `bytes`, continuing from `h`.
const fn fnv1a(mut h: u64, bytes: &[u8]) -> u64 {
    let mut i = 0;
    while i < bytes.len() {
        h = (h ^ bytes[i] as u64).wrapping_mul(0x0100_0000_01b3);
        i += 1;
    }
    h
}

/// The hash of a generator and a source table: (name, NUL, text, NUL) of every source.
fn hash_sources(generator: &[u64], sources: &[(&str, &str)]) -> u64 {
    let h = generator.iter().fold(FNV_OFFSET, |h, g| fnv1a(h, &g.to_le_bytes()));
    sources
        .iter()
        .fold(h, |h, (name, text)| fnv1a(fnv1a(fnv1a(fnv1a(h, name.as_bytes()), &[0]), text.as_bytes()), &[0]))
}

/// A hash of everything that decides the SPIR-V for a list of defines: the embedded GLSL
/// sources and the generator's code, as compiled into this binary (stable across builds
/// and platforms). On-disk SPIR-V caches key by it. It is computed from the embedded text
/// itself, not from a build script's view of the source tree: when the two disagreed (a
/// stale build of this crate beside a fresh hash), old SPIR-V could be saved under the new
/// sources' key, and a later correct build would still read it (issue #20).
pub fn sources_hash() -> u64 {
    static HASH: std::sync::OnceLock<u64> = std::sync::OnceLock::new();
    *HASH.get_or_init(|| hash_sources(&GENERATOR, SOURCES))
}

/// The `#version` of every template: 410 (with GL_ARB_shading_language_420pack for
/// `binding`), not 450. glslang builds its built-in symbol tables once per process and
/// version, and their size grows with the version: from 450 on it builds them for the
/// ray-tracing, mesh and task stages too, from 420 on for image load/store and atomic
/// counters. A cold one-frame replay of glxgears ran 557 M instructions at 450, 404 M at
/// 440, 370 M at 410 (warm, without shaderc: 160 M). The templates use nothing above 410,
/// and their SPIR-V is the same as at 450 but for `OpSource`'s version and the unwritten
/// `gl_CullDistance` member of the vertex output block (with its array type, when nothing
/// else used it: the ids after it are one less; test `compile.rs::
/// templates_give_the_spirv_of_450`), so no pixel can change.
pub const GLSL_VERSION: u32 = 410;

/// Shader stage.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Stage {
    /// Vertex shader (`ff.vert`).
    Vertex,
    /// Fragment shader (`ff.frag`).
    Fragment,
}

/// A failed compilation: names the file and line and carries the defines used.
#[derive(Debug, thiserror::Error)]
pub enum ShaderError {
    /// shaderc could not be initialised.
    #[error("shaderc (glslang) could not be initialised; install libshaderc-dev glslang-dev")]
    NoCompiler,
    /// A GLSL compile error.
    #[error("GLSL compile error in {file}:{line}: {message}\n--- defines ---\n{defines}")]
    Compile {
        /// File of the first error.
        file: String,
        /// Line of the first error (0 when unknown).
        line: u32,
        /// glslang's message.
        message: String,
        /// The injected defines, one per line.
        defines: String,
    },
}

/// Looks up a GLSL source by include name.
pub fn source(name: &str) -> Option<String> {
    if let Ok(dir) = std::env::var("FFVK_GLSL_DIR") {
        if let Ok(s) = std::fs::read_to_string(std::path::Path::new(&dir).join(name)) {
            return Some(s);
        }
    }
    SOURCES.iter().find(|(n, _)| *n == name).map(|(_, s)| s.to_string())
}

/// Compiles GLSL for keys and caches the SPIR-V per stage by that stage's key half.
pub struct ShaderCompiler {
    compiler: ffvk_shaderc::Compiler,
    vertex: HashMap<VertexKey, Arc<[u32]>>,
    fragment: HashMap<FragmentKey, Arc<[u32]>>,
    /// Compilations done per stage (vertex, fragment).
    compiled: [u64; 2],
}

impl ShaderCompiler {
    /// Creates the compiler.
    pub fn new() -> Result<Self, ShaderError> {
        let compiler = ffvk_shaderc::Compiler::new().map_err(|_| ShaderError::NoCompiler)?;
        Ok(Self { compiler, vertex: HashMap::new(), fragment: HashMap::new(), compiled: [0; 2] })
    }

    /// SPIR-V of `stage` for a program key (cached by that stage's half).
    pub fn spirv(&mut self, stage: Stage, key: &ShaderKey) -> Result<Arc<[u32]>, ShaderError> {
        match stage {
            Stage::Vertex => self.vertex_spirv(&key.vs),
            Stage::Fragment => self.fragment_spirv(&key.fs),
        }
    }

    /// SPIR-V of the vertex shader for a vertex key (cached).
    pub fn vertex_spirv(&mut self, key: &VertexKey) -> Result<Arc<[u32]>, ShaderError> {
        if let Some(s) = self.vertex.get(key) {
            return Ok(s.clone());
        }
        let words: Arc<[u32]> = self.compile("ff.vert", Stage::Vertex, &vertex_defines(key))?.into();
        self.compiled[0] += 1;
        self.vertex.insert(*key, words.clone());
        Ok(words)
    }

    /// SPIR-V of the fragment shader for a fragment key (cached).
    pub fn fragment_spirv(&mut self, key: &FragmentKey) -> Result<Arc<[u32]>, ShaderError> {
        if let Some(s) = self.fragment.get(key) {
            return Ok(s.clone());
        }
        let words: Arc<[u32]> = self.compile("ff.frag", Stage::Fragment, &fragment_defines(key))?.into();
        self.compiled[1] += 1;
        self.fragment.insert(*key, words.clone());
        Ok(words)
    }

    /// Number of cached modules (both stages).
    pub fn cached(&self) -> usize {
        self.vertex.len() + self.fragment.len()
    }

    /// Number of compilations done for `stage` (cache misses).
    pub fn compiled(&self, stage: Stage) -> u64 {
        match stage {
            Stage::Vertex => self.compiled[0],
            Stage::Fragment => self.compiled[1],
        }
    }

    /// Compiles one file with the given defines (no caching).
    pub fn compile(&self, file: &str, stage: Stage, defines: &[(String, String)]) -> Result<Vec<u32>, ShaderError> {
        let defines_text = defines.iter().map(|(k, v)| format!("#define {k} {v}")).collect::<Vec<_>>().join("\n");
        let fail = |file: String, line: u32, message: String| ShaderError::Compile {
            file,
            line,
            message,
            defines: defines_text.clone(),
        };
        let text = source(file).ok_or_else(|| fail(file.into(), 0, "no such GLSL source".into()))?;
        let mut opts = ffvk_shaderc::Options::new().map_err(|_| ShaderError::NoCompiler)?;
        opts.set_target_vulkan(ffvk_shaderc::VulkanVersion::V1_3);
        // No spirv-opt pass: it would strip unread interface variables, which the
        // validation layer then reports as unconsumed outputs; the driver optimises anyway.
        opts.set_optimization(ffvk_shaderc::Optimization::Zero);
        opts.set_include_resolver(|name| {
            source(name).map(|content| (name.to_string(), content)).ok_or_else(|| format!("cannot include {name}"))
        });
        for (k, v) in defines {
            opts.add_macro(k, Some(v));
        }
        let kind = match stage {
            Stage::Vertex => ffvk_shaderc::ShaderKind::Vertex,
            Stage::Fragment => ffvk_shaderc::ShaderKind::Fragment,
        };
        match self.compiler.compile(&text, kind, file, "main", &opts) {
            Ok(out) => Ok(out.words),
            Err(e) => {
                // glslang's own text ("file:LINE: error: …" lines), not the wrapper's prefix.
                let msg = match e {
                    ffvk_shaderc::Error::Compile(m) => m,
                    other => other.to_string(),
                };
                Err(parse_location(&msg)
                    .map_or_else(|| fail(file.into(), 0, msg.clone()), |(f, l)| fail(f, l, msg.clone())))
            }
        }
    }
}

/// Extracts `file:line` from glslang's "file:LINE: error: ..." message.
fn parse_location(msg: &str) -> Option<(String, u32)> {
    msg.lines().find_map(|l| {
        let mut parts = l.splitn(3, ':');
        let file = parts.next()?.trim().to_string();
        let line = parts.next()?.trim().parse().ok()?;
        parts.next()?.contains("error").then_some((file, line))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sources_hash_follows_every_byte_of_the_table() {
        assert_eq!(sources_hash(), hash_sources(&GENERATOR, SOURCES));
        let base = hash_sources(&GENERATOR, SOURCES);
        // One byte of one source (the edit issue #20's stub made), a renamed source, a
        // source moved between name and text, a dropped source, another generator.
        let mut edited: Vec<(&str, String)> = SOURCES.iter().map(|(n, t)| (*n, t.to_string())).collect();
        let pc = edited.iter_mut().find(|(n, _)| *n == "polycube.glsl").unwrap();
        pc.1 = pc.1.replacen("vec4(0.0)", "vec4(1.0)", 1);
        let table = |v: &[(&str, String)]| {
            hash_sources(&GENERATOR, &v.iter().map(|(n, t)| (*n, t.as_str())).collect::<Vec<_>>())
        };
        assert_ne!(table(&edited), base);
        let mut renamed = SOURCES.to_vec();
        renamed[0].0 = "ff2.vert";
        assert_ne!(hash_sources(&GENERATOR, &renamed), base);
        assert_ne!(hash_sources(&GENERATOR, &[("ab", "c")]), hash_sources(&GENERATOR, &[("a", "bc")]));
        assert_ne!(hash_sources(&GENERATOR, &SOURCES[1..]), base);
        let mut generator = GENERATOR;
        generator[2] ^= 1;
        assert_ne!(hash_sources(&generator, SOURCES), base);
    }

    #[test]
    fn the_generator_hashes_are_of_its_files() {
        assert_eq!(GEN_COMPILE, fnv1a(FNV_OFFSET, include_str!("compile.rs").as_bytes()));
        assert_ne!(GEN_COMPILE, GEN_KEY);
        // A new module of the generator must enter GENERATOR too.
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let mut files: Vec<String> = std::fs::read_dir(dir)
            .expect("src")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        files.sort();
        assert_eq!(files, ["compile.rs", "key.rs", "lib.rs", "uber.rs"], "every file of src/ is hashed");
    }
}
