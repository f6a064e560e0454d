//! GLSL → SPIR-V with the system's libshaderc (glslang), as ffvk uses it: a compiler that
//! may be shared between threads, per-compilation options (Vulkan target, optimisation
//! level, macros, an `#include` resolver) and SPIR-V words or glslang's message back.
//!
//! The build script links Debian's static archives (`libshaderc-dev`, `glslang-dev`,
//! `spirv-tools`) or stops with one error line naming the missing packages; `build.rs`
//! says why this is not the `shaderc` crate. `SHADERC_LIB_DIR` points it at another
//! directory with the same archives.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::NonNull;

mod ffi;

/// Why a compilation did not produce SPIR-V.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Error {
    /// libshaderc returned no compiler or options object (out of memory).
    NoCompiler,
    /// A file or entry-point name holds a NUL byte.
    Name(String),
    /// glslang rejected the source: its message, `file:line: error: …` lines.
    Compile(String),
}

// By hand rather than thiserror: this crate has no dependencies, so the missing-package
// check (its build script) is the first thing a fresh build runs and reports.
impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NoCompiler => write!(f, "shaderc (glslang) could not be initialised"),
            Self::Name(name) => write!(f, "name {name:?} holds a NUL byte"),
            Self::Compile(msg) => write!(f, "compilation error: {msg}"),
        }
    }
}

impl std::error::Error for Error {}

/// The stage a source is compiled as.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ShaderKind {
    /// A vertex shader.
    Vertex,
    /// A fragment shader.
    Fragment,
    /// A compute shader.
    Compute,
}

impl ShaderKind {
    /// `shaderc_shader_kind`.
    fn raw(self) -> c_int {
        match self {
            Self::Vertex => 0,
            Self::Fragment => 1,
            Self::Compute => 2,
        }
    }
}

/// The Vulkan version the SPIR-V targets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VulkanVersion {
    /// Vulkan 1.0 (SPIR-V 1.0).
    V1_0,
    /// Vulkan 1.1.
    V1_1,
    /// Vulkan 1.2.
    V1_2,
    /// Vulkan 1.3.
    V1_3,
}

impl VulkanVersion {
    /// `shaderc_env_version_vulkan_1_*`: Vulkan's own version encoding.
    fn raw(self) -> u32 {
        let minor = match self {
            Self::V1_0 => 0,
            Self::V1_1 => 1,
            Self::V1_2 => 2,
            Self::V1_3 => 3,
        };
        (1 << 22) | (minor << 12)
    }
}

/// spirv-opt passes run on the result.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Optimization {
    /// None: the module is glslang's output as is.
    Zero,
    /// Towards small code.
    Size,
    /// Towards fast code.
    Performance,
}

/// A compiled module.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Output {
    /// The SPIR-V words.
    pub words: Vec<u32>,
    /// glslang's warnings (empty when there were none).
    pub warnings: String,
}

/// Resolves an `#include "name"`: (resolved name, text), or a message.
type Resolver = dyn Fn(&str) -> Result<(String, String), String>;

/// A compiler; compilations on one compiler may run on several threads at once
/// (libshaderc's guarantee for `shaderc_compile_into_spv`).
pub struct Compiler {
    raw: NonNull<c_void>,
}

// SAFETY: libshaderc documents shaderc_compile_into_spv as safe to call from several threads
// on one compiler without synchronisation, and the compiler has no thread affinity.
unsafe impl Send for Compiler {}
// SAFETY: as above; `&Compiler` only gives access to `compile`.
unsafe impl Sync for Compiler {}

impl Compiler {
    /// A new compiler.
    pub fn new() -> Result<Self, Error> {
        // SAFETY: no arguments; a null return is handled.
        let raw = unsafe { ffi::shaderc_compiler_initialize() };
        NonNull::new(raw).map(|raw| Self { raw }).ok_or(Error::NoCompiler)
    }

    /// Compiles `source` (GLSL) as `kind`; `file` names it in messages and is the
    /// requesting name of its `#include`s.
    pub fn compile(
        &self,
        source: &str,
        kind: ShaderKind,
        file: &str,
        entry_point: &str,
        options: &Options,
    ) -> Result<Output, Error> {
        let file_c = CString::new(file).map_err(|_| Error::Name(file.into()))?;
        let entry_c = CString::new(entry_point).map_err(|_| Error::Name(entry_point.into()))?;
        // SAFETY: the compiler and options are live objects owned by `self` and `options`;
        // the source is passed with its length, the names are NUL-terminated and outlive the
        // call; the include callbacks' user data (`options.resolver`) lives as long as
        // `options`, which the borrow keeps alive for the call.
        let result = unsafe {
            ffi::shaderc_compile_into_spv(
                self.raw.as_ptr(),
                source.as_ptr().cast(),
                source.len(),
                kind.raw(),
                file_c.as_ptr(),
                entry_c.as_ptr(),
                options.raw.as_ptr(),
            )
        };
        let result = CompileResult(NonNull::new(result).ok_or(Error::NoCompiler)?);
        result.output()
    }
}

impl Drop for Compiler {
    fn drop(&mut self) {
        // SAFETY: `raw` came from shaderc_compiler_initialize and is released once, here.
        unsafe { ffi::shaderc_compiler_release(self.raw.as_ptr()) }
    }
}

/// A `shaderc_compilation_result_t`, released on drop.
struct CompileResult(NonNull<c_void>);

impl CompileResult {
    /// glslang's message (errors, or warnings of a success).
    fn message(&self) -> String {
        // SAFETY: `self.0` is a live result; the message is NUL-terminated and owned by it (or null).
        let msg = unsafe { ffi::shaderc_result_get_error_message(self.0.as_ptr()) };
        if msg.is_null() {
            return String::new();
        }
        // SAFETY: non-null, NUL-terminated, valid until the result is released.
        unsafe { CStr::from_ptr(msg) }.to_string_lossy().into_owned()
    }

    /// The SPIR-V words and warnings, or glslang's message.
    fn output(&self) -> Result<Output, Error> {
        let raw = self.0.as_ptr();
        // SAFETY: `raw` is a live result; the status is a plain getter.
        if unsafe { ffi::shaderc_result_get_compilation_status(raw) } != ffi::STATUS_SUCCESS {
            return Err(Error::Compile(self.message()));
        }
        // SAFETY: `raw` is a live, successful result: `length` bytes at `bytes`.
        let (bytes, len) = unsafe { (ffi::shaderc_result_get_bytes(raw), ffi::shaderc_result_get_length(raw)) };
        if bytes.is_null() || len % 4 != 0 {
            return Err(Error::Compile(format!("SPIR-V of {len} bytes is not whole words")));
        }
        // SAFETY: `len` readable bytes at `bytes` while the result lives (read as bytes: no
        // alignment is promised).
        let slice = unsafe { std::slice::from_raw_parts(bytes.cast::<u8>(), len) };
        let words = slice.chunks_exact(4).map(|w| u32::from_ne_bytes([w[0], w[1], w[2], w[3]])).collect();
        Ok(Output { words, warnings: self.message() })
    }
}

impl Drop for CompileResult {
    fn drop(&mut self) {
        // SAFETY: the result came from shaderc_compile_into_spv and is released once, here.
        unsafe { ffi::shaderc_result_release(self.0.as_ptr()) }
    }
}

/// Options of one or more compilations (not shared between threads).
pub struct Options {
    raw: NonNull<c_void>,
    /// The `#include` resolver; boxed twice so libshaderc holds a thin pointer to it.
    resolver: Option<Box<Box<Resolver>>>,
}

impl Options {
    /// Defaults: Vulkan 1.0 target, no optimisation, no includes.
    pub fn new() -> Result<Self, Error> {
        // SAFETY: no arguments; a null return is handled.
        let raw = unsafe { ffi::shaderc_compile_options_initialize() };
        NonNull::new(raw).map(|raw| Self { raw, resolver: None }).ok_or(Error::NoCompiler)
    }

    /// Targets SPIR-V for Vulkan `version`.
    pub fn set_target_vulkan(&mut self, version: VulkanVersion) {
        // SAFETY: live options; plain enum values.
        unsafe { ffi::shaderc_compile_options_set_target_env(self.raw.as_ptr(), ffi::TARGET_ENV_VULKAN, version.raw()) }
    }

    /// Sets the spirv-opt level.
    pub fn set_optimization(&mut self, level: Optimization) {
        let raw = match level {
            Optimization::Zero => 0,
            Optimization::Size => 1,
            Optimization::Performance => 2,
        };
        // SAFETY: live options; a valid shaderc_optimization_level.
        unsafe { ffi::shaderc_compile_options_set_optimization_level(self.raw.as_ptr(), raw) }
    }

    /// `#define name value` (or `#define name` for `None`) before the source.
    pub fn add_macro(&mut self, name: &str, value: Option<&str>) {
        let value = value.unwrap_or("");
        // SAFETY: live options; both strings are passed with their lengths and libshaderc
        // copies them during the call.
        unsafe {
            ffi::shaderc_compile_options_add_macro_definition(
                self.raw.as_ptr(),
                name.as_ptr().cast(),
                name.len(),
                value.as_ptr().cast(),
                value.len(),
            )
        }
    }

    /// Resolves `#include`s with `resolve(requested name) -> (resolved name, text)`.
    pub fn set_include_resolver(&mut self, resolve: impl Fn(&str) -> Result<(String, String), String> + 'static) {
        let boxed: Box<Box<Resolver>> = Box::new(Box::new(resolve));
        let user = (&*boxed as *const Box<Resolver>).cast_mut().cast::<c_void>();
        // SAFETY: live options; `user` points at the heap box kept in `self.resolver` (moved
        // in below, so it lives as long as the options that hand it to the callbacks).
        unsafe {
            ffi::shaderc_compile_options_set_include_callbacks(
                self.raw.as_ptr(),
                resolve_include,
                release_include,
                user,
            )
        }
        self.resolver = Some(boxed);
    }
}

impl Drop for Options {
    fn drop(&mut self) {
        // SAFETY: `raw` came from shaderc_compile_options_initialize and is released once,
        // here, before the resolver box it points to (a field, dropped after this body).
        unsafe { ffi::shaderc_compile_options_release(self.raw.as_ptr()) }
    }
}

/// An include result and the strings it points into; `raw` first, so a pointer to the
/// struct is a pointer to `raw` (what libshaderc holds and hands back to the releaser).
#[repr(C)]
struct Included {
    raw: ffi::IncludeResult,
    name: String,
    content: String,
}

/// `shaderc_include_resolve_fn`: calls the resolver; never unwinds into C.
unsafe extern "C" fn resolve_include(
    user_data: *mut c_void,
    requested: *const c_char,
    _kind: c_int,
    _requesting: *const c_char,
    _depth: usize,
) -> *mut ffi::IncludeResult {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: libshaderc passes the user data given in set_include_resolver (a live
        // `Box<Resolver>`) and a NUL-terminated requested name.
        let (resolve, name) = unsafe { (&*user_data.cast::<Box<Resolver>>(), CStr::from_ptr(requested)) };
        resolve(&name.to_string_lossy())
    }))
    .unwrap_or_else(|_| Err("include resolver panicked".into()));
    // A failed inclusion: empty name, message as content.
    let (name, content) = outcome.unwrap_or_else(|msg| (String::new(), msg));
    let mut inc = Box::new(Included {
        raw: ffi::IncludeResult {
            source_name: std::ptr::null(),
            source_name_length: 0,
            content: std::ptr::null(),
            content_length: 0,
            user_data: std::ptr::null_mut(),
        },
        name,
        content,
    });
    inc.raw.source_name = inc.name.as_ptr().cast();
    inc.raw.source_name_length = inc.name.len();
    inc.raw.content = inc.content.as_ptr().cast();
    inc.raw.content_length = inc.content.len();
    Box::into_raw(inc).cast()
}

/// `shaderc_include_result_release_fn`: frees what `resolve_include` returned.
unsafe extern "C" fn release_include(_user_data: *mut c_void, result: *mut ffi::IncludeResult) {
    if !result.is_null() {
        // SAFETY: `result` is the pointer `resolve_include` made with Box::into_raw of an
        // `Included` (whose first field it is), released once by libshaderc.
        drop(unsafe { Box::from_raw(result.cast::<Included>()) });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options() -> Options {
        let mut o = Options::new().unwrap();
        o.set_target_vulkan(VulkanVersion::V1_3);
        o.set_optimization(Optimization::Zero);
        o
    }

    #[test]
    fn compiles_with_macros_and_includes() {
        let c = Compiler::new().unwrap();
        let mut o = options();
        o.add_macro("COLOR", Some("vec4(1.0)"));
        o.set_include_resolver(|name| match name {
            "color.glsl" => Ok((name.into(), "vec4 color() { return COLOR; }\n".into())),
            _ => Err(format!("cannot include {name}")),
        });
        let src = "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"color.glsl\"\n\
                   layout(location = 0) out vec4 o;\nvoid main() { o = color(); }\n";
        let out = c.compile(src, ShaderKind::Fragment, "t.frag", "main", &o).unwrap();
        assert_eq!(out.words[0], 0x0723_0203, "SPIR-V magic");
        assert_eq!(out.warnings, "");
    }

    #[test]
    fn reports_errors_with_file_and_line() {
        let c = Compiler::new().unwrap();
        let o = options();
        let err = c.compile("#version 450\nvoid main() { x = 1; }\n", ShaderKind::Vertex, "bad.vert", "main", &o);
        match err {
            Err(Error::Compile(msg)) => assert!(msg.contains("bad.vert:2: error"), "{msg}"),
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn failed_include_is_an_error_not_a_crash() {
        let c = Compiler::new().unwrap();
        let mut o = options();
        o.set_include_resolver(|name| Err(format!("cannot include {name}")));
        let src =
            "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"nope.glsl\"\nvoid main() {}\n";
        let err = c.compile(src, ShaderKind::Compute, "t.comp", "main", &o).unwrap_err();
        assert!(err.to_string().contains("cannot include nope.glsl"), "{err}");
        assert_eq!(c.compile("", ShaderKind::Vertex, "a\0b", "main", &o), Err(Error::Name("a\0b".into())));
    }

    #[test]
    fn one_compiler_on_several_threads() {
        let c = Compiler::new().unwrap();
        std::thread::scope(|s| {
            for _ in 0..3 {
                s.spawn(|| {
                    let o = options();
                    let w = c.compile("#version 450\nvoid main() {}\n", ShaderKind::Vertex, "v", "main", &o).unwrap();
                    assert_eq!(w.words[0], 0x0723_0203);
                });
            }
        });
    }
}
