//! EXT/ARB_texture_swizzle: GL_TEXTURE_SWIZZLE_R/G/B/A/RGBA of a texture object. The texel
//! is swizzled after its base format's expansion (GL 3.3 §3.8.14, as Mesa does), in the
//! generated GLSL (`U_SWZ` in `glsl/texsample_unit.glsl`).

use crate::consts as gl;
use crate::enums::Swizzle;
use crate::GLenum;

/// GL_TEXTURE_SWIZZLE_R.
pub const TEXTURE_SWIZZLE_R: GLenum = 0x8E42;
/// GL_TEXTURE_SWIZZLE_A.
pub const TEXTURE_SWIZZLE_A: GLenum = 0x8E45;
/// GL_TEXTURE_SWIZZLE_RGBA.
pub const TEXTURE_SWIZZLE_RGBA: GLenum = 0x8E46;

/// glTexParameter of one swizzle pname (`p` the values as given, `int` a scalar integer
/// call's value): the error Mesa records for a value that is not a swizzle source
/// (INVALID_ENUM, nothing changed), else None.
pub(crate) fn set(swizzle: &mut [Swizzle; 4], pname: GLenum, p: &[f32], int: Option<i32>) -> Option<GLenum> {
    let value = |i: usize| match (i, int) {
        (0, Some(v)) => Swizzle::try_from(v as u32).ok(),
        _ => p.get(i).and_then(|&f| Swizzle::try_from(f as i64 as u32).ok()),
    };
    if pname == TEXTURE_SWIZZLE_RGBA {
        let Some(all) = (0..4).map(value).collect::<Option<Vec<Swizzle>>>() else { return Some(gl::INVALID_ENUM) };
        swizzle.copy_from_slice(&all);
        return None;
    }
    match value(0) {
        Some(s) => {
            swizzle[(pname - TEXTURE_SWIZZLE_R) as usize] = s;
            None
        }
        None => Some(gl::INVALID_ENUM),
    }
}

/// glGetTexParameter of one swizzle pname (four values for GL_TEXTURE_SWIZZLE_RGBA).
pub(crate) fn get(swizzle: &[Swizzle; 4], pname: GLenum) -> Vec<i32> {
    match pname {
        TEXTURE_SWIZZLE_RGBA => swizzle.iter().map(|s| s.gl() as i32).collect(),
        _ => vec![swizzle[(pname - TEXTURE_SWIZZLE_R).min(3) as usize].gl() as i32],
    }
}

/// The swizzle of a unit's texel for the shader key: None for GL's identity.
pub fn key(swizzle: [Swizzle; 4]) -> Option<[Swizzle; 4]> {
    (swizzle != Swizzle::IDENTITY).then_some(swizzle)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rgba_is_all_or_nothing() {
        let mut s = Swizzle::IDENTITY;
        assert_eq!(set(&mut s, TEXTURE_SWIZZLE_RGBA, &[6404.0, 0.0, 1.0, 1234.0], None), Some(gl::INVALID_ENUM));
        assert_eq!(s, Swizzle::IDENTITY, "a bad fourth value changes nothing");
        assert_eq!(set(&mut s, TEXTURE_SWIZZLE_A, &[0.0], Some(gl::RED as i32)), None);
        assert_eq!(s[3], Swizzle::Red);
        assert_eq!(set(&mut s, TEXTURE_SWIZZLE_R, &[0.0], Some(7)), Some(gl::INVALID_ENUM));
        assert_eq!(get(&s, TEXTURE_SWIZZLE_RGBA), vec![0x1903, 0x1904, 0x1905, 0x1903]);
    }
}
