//! GLX: only glXGetProcAddress[ARB] so far. The window-system calls are exported so GLX
//! programs load, and fail the way a GLX without a usable visual fails (NULL / False)
//! after a report naming the call: presentation on X11 windows is not implemented yet.

use std::ffi::{c_char, c_void};

/// GLX entry point: GL, EGL and GLX functions by name.
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddress(name: *const c_char) -> *const c_void {
    // SAFETY: GLX's contract: a NUL-terminated name.
    unsafe { crate::procs::lookup_c(name) }
}

/// GLX entry point (ARB form).
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddressARB(name: *const c_char) -> *const c_void {
    // SAFETY: as glXGetProcAddress.
    unsafe { crate::procs::lookup_c(name) }
}

macro_rules! missing {
    ($($name:ident)*) => {
        $(
            #[no_mangle]
            #[doc = concat!("GLX `", stringify!($name), "`: not implemented, returns NULL/False.")]
            pub extern "C" fn $name() -> usize {
                crate::current::report_once(concat!(
                    stringify!($name), ": GLX is not implemented by ffvk-libgl yet (use EGL pbuffer/surfaceless)"
                ));
                0
            }
        )*
        /// This module's exports by name.
        pub fn procs() -> Vec<(&'static str, usize)> {
            let mut v: Vec<(&'static str, usize)> = vec![$((stringify!($name), $name as *const () as usize)),*];
            v.push(("glXGetProcAddress", glXGetProcAddress as *const () as usize));
            v.push(("glXGetProcAddressARB", glXGetProcAddressARB as *const () as usize));
            v
        }
    };
}

missing! {
    glXChooseVisual glXCreateContext glXDestroyContext glXMakeCurrent glXSwapBuffers
    glXQueryExtension glXQueryVersion glXQueryExtensionsString glXGetConfig glXChooseFBConfig
    glXGetFBConfigAttrib glXGetVisualFromFBConfig glXCreateNewContext glXMakeContextCurrent
    glXGetCurrentContext glXGetCurrentDrawable glXGetCurrentDisplay glXIsDirect glXWaitGL glXWaitX
    glXQueryServerString glXGetClientString glXCreateWindow glXDestroyWindow glXGetFBConfigs
    glXSwapIntervalEXT glXSwapIntervalMESA glXSwapIntervalSGI glXCreateContextAttribsARB
}
