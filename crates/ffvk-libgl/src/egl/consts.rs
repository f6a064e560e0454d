//! EGL token values (EGL 1.5 and the extensions used), as in Khronos' egl.h.
#![allow(missing_docs)]

pub const FALSE: u32 = 0;
pub const TRUE: u32 = 1;
pub const NONE: i32 = 0x3038;
pub const SUCCESS: i32 = 0x3000;
pub const NOT_INITIALIZED: i32 = 0x3001;
pub const BAD_ALLOC: i32 = 0x3003;
pub const BAD_ATTRIBUTE: i32 = 0x3004;
pub const BAD_CONFIG: i32 = 0x3005;
pub const BAD_CONTEXT: i32 = 0x3006;
pub const BAD_DISPLAY: i32 = 0x3008;
pub const BAD_MATCH: i32 = 0x3009;
pub const BAD_NATIVE_WINDOW: i32 = 0x300B;
pub const BAD_PARAMETER: i32 = 0x300C;
pub const BAD_SURFACE: i32 = 0x300D;
pub const BUFFER_SIZE: i32 = 0x3020;
pub const ALPHA_SIZE: i32 = 0x3021;
pub const BLUE_SIZE: i32 = 0x3022;
pub const GREEN_SIZE: i32 = 0x3023;
pub const RED_SIZE: i32 = 0x3024;
pub const DEPTH_SIZE: i32 = 0x3025;
pub const STENCIL_SIZE: i32 = 0x3026;
pub const CONFIG_CAVEAT: i32 = 0x3027;
pub const CONFIG_ID: i32 = 0x3028;
pub const MAX_PBUFFER_HEIGHT: i32 = 0x302A;
pub const MAX_PBUFFER_PIXELS: i32 = 0x302B;
pub const MAX_PBUFFER_WIDTH: i32 = 0x302C;
pub const NATIVE_RENDERABLE: i32 = 0x302D;
pub const SAMPLES: i32 = 0x3031;
pub const SAMPLE_BUFFERS: i32 = 0x3032;
pub const SURFACE_TYPE: i32 = 0x3033;
pub const COLOR_BUFFER_TYPE: i32 = 0x303F;
pub const RENDERABLE_TYPE: i32 = 0x3040;
pub const CONFORMANT: i32 = 0x3042;
pub const RGB_BUFFER: i32 = 0x308E;
pub const PBUFFER_BIT: i32 = 0x0001;
pub const OPENGL_BIT: i32 = 0x0008;
pub const HEIGHT: i32 = 0x3056;
pub const WIDTH: i32 = 0x3057;
pub const VENDOR: i32 = 0x3053;
pub const VERSION: i32 = 0x3054;
pub const EXTENSIONS: i32 = 0x3055;
pub const CLIENT_APIS: i32 = 0x308D;
pub const DRAW: i32 = 0x3059;
pub const CONTEXT_CLIENT_TYPE: i32 = 0x3097;
pub const CONTEXT_MAJOR_VERSION: i32 = 0x3098;
pub const CONTEXT_MINOR_VERSION: i32 = 0x30FB;
pub const CONTEXT_OPENGL_PROFILE_MASK: i32 = 0x30FD;
pub const CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT: i64 = 0x2;
pub const CONTEXT_FLAGS_KHR: i32 = 0x30FC;
pub const OPENGL_ES_API: u32 = 0x30A0;
pub const OPENGL_API: u32 = 0x30A2;
pub const PLATFORM_SURFACELESS_MESA: u32 = 0x31DD;
/// EGL_WINDOW_BIT.
pub const WINDOW_BIT: i32 = 0x0004;
/// EGL_PLATFORM_X11_KHR (= _EXT).
pub const PLATFORM_X11: u32 = 0x31D5;
/// EGL_NATIVE_VISUAL_ID.
pub const NATIVE_VISUAL_ID: i32 = 0x302E;
/// EGL_LARGEST_PBUFFER.
pub const LARGEST_PBUFFER: i32 = 0x3058;
/// EGL_RENDER_BUFFER (surface and context attribute).
pub const RENDER_BUFFER: i32 = 0x3086;
/// EGL_BACK_BUFFER.
pub const BACK_BUFFER: i32 = 0x3084;
/// EGL_TEXTURE_FORMAT, EGL_TEXTURE_TARGET, EGL_MIPMAP_TEXTURE (pbuffers bound as textures).
pub const TEXTURE_FORMAT: i32 = 0x3080;
pub const TEXTURE_TARGET: i32 = 0x3081;
pub const MIPMAP_TEXTURE: i32 = 0x3082;
/// EGL_NO_TEXTURE.
pub const NO_TEXTURE: i32 = 0x305C;
/// EGL_READ.
pub const READ: i32 = 0x305A;
