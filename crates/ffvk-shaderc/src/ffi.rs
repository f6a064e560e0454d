//! The part of `shaderc/shaderc.h` (libshaderc 2023.x, Debian 12) that ffvk calls.

use std::ffi::{c_char, c_int, c_void};

/// `shaderc_compiler_t`.
pub type Compiler = *mut c_void;
/// `shaderc_compile_options_t`.
pub type Options = *mut c_void;
/// `shaderc_compilation_result_t`.
pub type Result = *mut c_void;

/// `shaderc_include_result`: owned by the includer until its release callback runs.
#[repr(C)]
pub struct IncludeResult {
    /// Resolved name; empty for a failed inclusion.
    pub source_name: *const c_char,
    /// Bytes of `source_name`.
    pub source_name_length: usize,
    /// Text of the included file, or the error message.
    pub content: *const c_char,
    /// Bytes of `content`.
    pub content_length: usize,
    /// The includer's own pointer.
    pub user_data: *mut c_void,
}

/// `shaderc_include_resolve_fn`.
pub type ResolveFn = unsafe extern "C" fn(
    user_data: *mut c_void,
    requested_source: *const c_char,
    kind: c_int,
    requesting_source: *const c_char,
    include_depth: usize,
) -> *mut IncludeResult;
/// `shaderc_include_result_release_fn`.
pub type ReleaseFn = unsafe extern "C" fn(user_data: *mut c_void, result: *mut IncludeResult);

/// `shaderc_target_env_vulkan`.
pub const TARGET_ENV_VULKAN: c_int = 0;
/// `shaderc_compilation_status_success`.
pub const STATUS_SUCCESS: c_int = 0;

extern "C" {
    pub fn shaderc_compiler_initialize() -> Compiler;
    pub fn shaderc_compiler_release(compiler: Compiler);
    pub fn shaderc_compile_options_initialize() -> Options;
    pub fn shaderc_compile_options_release(options: Options);
    pub fn shaderc_compile_options_add_macro_definition(
        options: Options,
        name: *const c_char,
        name_length: usize,
        value: *const c_char,
        value_length: usize,
    );
    pub fn shaderc_compile_options_set_optimization_level(options: Options, level: c_int);
    pub fn shaderc_compile_options_set_target_env(options: Options, target: c_int, version: u32);
    pub fn shaderc_compile_options_set_include_callbacks(
        options: Options,
        resolver: ResolveFn,
        releaser: ReleaseFn,
        user_data: *mut c_void,
    );
    pub fn shaderc_compile_into_spv(
        compiler: Compiler,
        source_text: *const c_char,
        source_text_size: usize,
        shader_kind: c_int,
        input_file_name: *const c_char,
        entry_point_name: *const c_char,
        additional_options: Options,
    ) -> Result;
    pub fn shaderc_result_release(result: Result);
    pub fn shaderc_result_get_length(result: Result) -> usize;
    pub fn shaderc_result_get_compilation_status(result: Result) -> c_int;
    pub fn shaderc_result_get_bytes(result: Result) -> *const c_char;
    pub fn shaderc_result_get_error_message(result: Result) -> *const c_char;
}
