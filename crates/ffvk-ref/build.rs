//! Generates the GL bindings used by the reference backend.
//!
//! The `gl` crate on crates.io only covers the core profile; the judge needs the legacy
//! fixed-function entry points, so we generate GL 2.1 *compatibility* bindings ourselves.
//! ARB/EXT_framebuffer_object give us the off-screen framebuffer (there is no window).

use gl_generator::{Api, Fallbacks, Profile, Registry, StructGenerator};
use std::env;
use std::path::Path;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let out_dir = env::var("OUT_DIR").expect("cargo sets OUT_DIR for build scripts");
    let path = Path::new(&out_dir).join("gl_bindings.rs");
    let mut code = Vec::new();
    // StructGenerator (not GlobalGenerator): function pointers live in a value owned by each
    // RefGl, so nothing process-global needs to be initialised or kept in sync.
    Registry::new(
        Api::Gl,
        (2, 1),
        Profile::Compatibility,
        Fallbacks::All,
        // ARB_imaging: only to call the imaging subset's entry points and measure Mesa's
        // answer (llvmpipe does not expose the extension).
        // The other extensions: the Mesa entry points ffvk's extension calls are judged by.
        [
            "GL_ARB_framebuffer_object",
            "GL_EXT_framebuffer_object",
            "GL_ARB_imaging",
            "GL_ARB_map_buffer_range",
            "GL_ARB_texture_storage",
            "GL_ARB_sampler_objects",
            "GL_IBM_multimode_draw_arrays",
            "GL_EXT_stencil_two_side",
            "GL_ATI_separate_stencil",
            "GL_ARB_provoking_vertex",
        ],
    )
    .write_bindings(StructGenerator, &mut code)
    .expect("generating GL bindings");
    // The generator's doc example is an `ignore` doctest that fails under
    // `cargo test -- --include-ignored`; render it as plain text instead.
    let code = String::from_utf8(code).expect("generated bindings are UTF-8").replace("~~~ignore", "~~~text");
    std::fs::write(&path, code).expect("OUT_DIR is writable");
}
