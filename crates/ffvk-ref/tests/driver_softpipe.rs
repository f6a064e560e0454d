//! Driver selection (its own test binary: the driver environment is process-global).

mod common;

use ffvk_gl::{consts as c, Gl};
use ffvk_ref::{Driver, RefError, RefGl};

#[test]
fn softpipe_selected_and_llvmpipe_refused_meanwhile() {
    common::setup();
    let mut gl = RefGl::new_with_driver(8, 8, Driver::Softpipe).expect("softpipe context");
    assert!(gl.renderer().contains("softpipe"), "{}", gl.renderer());
    gl.clear_color(0.0, 1.0, 0.0, 1.0);
    gl.clear(c::COLOR_BUFFER_BIT);
    assert_eq!(gl.snapshot_rgba().get_pixel(0, 0).0, [0, 255, 0, 255]);
    // The display is already up on softpipe: another driver cannot be had now.
    match RefGl::new_with_driver(8, 8, Driver::Llvmpipe) {
        Err(RefError::WrongDriver { wanted, renderer }) => {
            assert_eq!(wanted, "llvmpipe");
            assert!(renderer.contains("softpipe"));
        }
        Err(e) => panic!("unexpected error: {e}"),
        Ok(_) => panic!("got llvmpipe while the display runs softpipe"),
    }
}
