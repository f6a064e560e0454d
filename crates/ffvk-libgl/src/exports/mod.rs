//! The exported GL entry points, one module per area. Each is one line of a table; the
//! macros below turn a line into a `#[no_mangle] extern "C"` function that runs its body
//! on the current context (see [`crate::current::with_ctx`]) and into an entry of the
//! module's name → address table for the get-proc-address calls.

mod arrays;
mod buffers;
mod convolution;
mod eval;
mod immediate;
mod pixels;
pub(crate) mod select;
mod state;
mod statemore;
mod texture;
mod transform;

pub(crate) use statemore::SavedClient;

/// Defines exports `name(args) [-> ret = fallback] => |ctx| body;` and `fn $procs()`.
macro_rules! exports {
    ($procs:ident; $( $name:ident ( $($arg:ident : $ty:ty),* ) $(-> $ret:ty = $fb:expr)? => |$c:ident| $body:expr ;)*) => {
        $(
            #[no_mangle]
            #[doc = concat!("C entry point `", stringify!($name), "`.")]
            pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
                crate::current::with_ctx(stringify!($name), $crate::exports::fallback!($($fb)?), |$c: &mut crate::Ctx| $body)
            }
        )*
        /// This module's exports by name.
        pub fn $procs() -> Vec<(&'static str, usize)> {
            vec![$((stringify!($name), $name as *const () as usize)),*]
        }
    };
}

/// The value a call returns without a current context: `()` or the given one.
macro_rules! fallback {
    () => {
        ()
    };
    ($e:expr) => {
        $e
    };
}

/// Scalar and vector (`…v`) forms of an attribute call: `glColor3ub glColor3ubv: u8 [r, g, b]
/// => |ctx, v| body;` where `v[i]` are the components as f64.
macro_rules! forms {
    ($procs:ident; $( $s:ident $v:ident : $t:ty [$($a:ident),+] => |$c:ident, $x:ident| $body:expr ;)*) => {
        $(
            #[no_mangle]
            #[doc = concat!("C entry point `", stringify!($s), "`.")]
            pub unsafe extern "C" fn $s($($a: $t),+) {
                let $x = [$(f64::from($a)),+];
                crate::current::with_ctx(stringify!($s), (), |$c: &mut crate::Ctx| $body)
            }
            #[no_mangle]
            #[doc = concat!("C entry point `", stringify!($v), "`.")]
            pub unsafe extern "C" fn $v(p: *const $t) {
                let n = [$(stringify!($a)),+].len();
                // SAFETY: the vector form reads as many components as the scalar form takes.
                let Some(v) = (unsafe { crate::ffi::read(p, n) }) else {
                    return crate::exports::null_pointer(stringify!($v));
                };
                let $x: Vec<f64> = v.into_iter().map(f64::from).collect();
                crate::current::with_ctx(stringify!($v), (), |$c: &mut crate::Ctx| $body)
            }
        )*
        /// This module's exports by name.
        pub fn $procs() -> Vec<(&'static str, usize)> {
            vec![$((stringify!($s), $s as *const () as usize), (stringify!($v), $v as *const () as usize)),*]
        }
    };
}

pub(crate) use {exports, fallback, forms};

/// A NULL where GL requires memory: recorded as GL_INVALID_VALUE and reported (real GL
/// would crash; the program learns which call it was).
pub fn null_pointer(name: &str) {
    crate::current::report_once(&format!("{name}: NULL pointer, GL_INVALID_VALUE recorded"));
    crate::current::with_ctx(name, (), |c| c.record(ffvk::gl::INVALID_VALUE));
}

/// A module's name → address table.
type Table = fn() -> Vec<(&'static str, usize)>;

/// Every GL export by name.
pub fn procs() -> Vec<(&'static str, usize)> {
    let tables: [Table; 18] = [
        convolution::procs,
        statemore::procs,
        statemore::procs_index,
        statemore::procs_imaging_tables,
        state::procs,
        state::procs_light,
        transform::procs,
        immediate::procs,
        immediate::procs_tex,
        immediate::procs_secondary,
        immediate::procs_other,
        arrays::procs,
        buffers::procs,
        texture::procs,
        pixels::procs,
        eval::procs,
        select::procs,
        crate::stubs::procs,
    ];
    tables.iter().flat_map(|t| t()).collect()
}

/// Components GL reads from the `…v` parameter forms, by pname.
pub fn param_count(pname: u32) -> usize {
    use ffvk::gl;
    match pname {
        gl::AMBIENT | gl::DIFFUSE | gl::SPECULAR | gl::POSITION | gl::EMISSION | gl::AMBIENT_AND_DIFFUSE => 4,
        gl::LIGHT_MODEL_AMBIENT | gl::TEXTURE_BORDER_COLOR | gl::TEXTURE_ENV_COLOR => 4,
        gl::OBJECT_PLANE | gl::EYE_PLANE => 4,
        gl::FOG_COLOR => 4,
        gl::SPOT_DIRECTION | gl::COLOR_INDEXES => 3,
        ffvk_gl::points::POINT_DISTANCE_ATTENUATION => 3,
        ffvk_gl::texswizzle::TEXTURE_SWIZZLE_RGBA => 4,
        _ => 1,
    }
}
