//! glPrioritizeTextures and glAreTexturesResident (GL 2.1 §3.8.12): ffvk keeps every
//! texture resident, so priorities are state only (TEXTURE_PRIORITY, also settable with
//! glTexParameter) and TEXTURE_RESIDENT is always TRUE. Errors as Mesa's.

use crate::consts as gl;
use crate::context::{Backend, GlContext};
use crate::statemore::MoreOp;

/// The first `n` entries of `v` (fewer when the slice is shorter).
fn first<T>(v: &[T], n: i32) -> &[T] {
    &v[..v.len().min(n.max(0) as usize)]
}

/// glPrioritizeTextures: each named object's priority, clamped to [0, 1]; names without
/// an object (and 0) are skipped, as Mesa does.
pub(crate) fn prioritize_textures<B: Backend>(ctx: &mut GlContext<B>, n: i32, textures: &[u32], priorities: &[f32]) {
    if ctx.record(|| {
        let k = first(textures, n).len().min(priorities.len());
        MoreOp::Prioritize(n, textures[..k].to_vec(), priorities[..k].to_vec()).into()
    }) || ctx.in_begin()
    {
        return;
    }
    if n < 0 {
        return ctx.set_error(gl::INVALID_VALUE);
    }
    for (&name, &p) in first(textures, n).iter().zip(priorities) {
        if name == 0 {
            continue;
        }
        if let Some(o) = ctx.textures.objects.get_mut(&name) {
            o.priority = crate::raster::clamp01(p);
        }
    }
}

/// glAreTexturesResident: TRUE (the residences are left as they are) unless a name is 0
/// or names no object (INVALID_VALUE, FALSE). Not compiled into display lists.
pub(crate) fn are_textures_resident<B: Backend>(ctx: &mut GlContext<B>, n: i32, textures: &[u32]) -> bool {
    if ctx.in_begin() {
        return false;
    }
    if n < 0 {
        ctx.set_error(gl::INVALID_VALUE);
        return false;
    }
    // A name glGenTextures returned has an object before it is bound (Mesa; measured).
    if let Some(&bad) = first(textures, n).iter().find(|&&t| t == 0 || !ctx.textures.objects.contains_key(&t)) {
        ctx.set_error_why(gl::INVALID_VALUE, format_args!("texture {bad} is not a texture object"));
        return false;
    }
    true
}
