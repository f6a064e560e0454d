//! Prints GL_RENDERER/GL_VERSION for a driver: `cargo run -p ffvk-ref --example renderer [llvmpipe|softpipe|zink]`.

use ffvk_ref::{Driver, RefGl};

fn main() {
    let driver = match std::env::args().nth(1).as_deref() {
        Some("softpipe") => Some(Driver::Softpipe),
        Some("zink") => Some(Driver::Zink),
        Some("llvmpipe") => Some(Driver::Llvmpipe),
        _ => None,
    };
    let result = match driver {
        Some(d) => RefGl::new_with_driver(64, 64, d),
        None => RefGl::new(64, 64),
    };
    match result {
        Ok(gl) => println!("{}\n{}", gl.renderer(), gl.version()),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
