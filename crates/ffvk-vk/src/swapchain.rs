//! Window-system surfaces and swapchains (owned by the cm_demo work; see crates/cm_demo).
