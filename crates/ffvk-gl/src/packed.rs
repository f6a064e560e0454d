//! GL 1.2's packed pixel types (GL 2.1 §3.6.4, tables 3.8–3.11): UNSIGNED_BYTE_3_3_2 …
//! UNSIGNED_INT_2_10_10_10_REV, one element per pixel whose bit fields are the format's
//! components — the first component in the most significant field, or in the least
//! significant one for the _REV types. Unpacked for glTexImage/glTexSubImage/glDrawPixels,
//! packed for glReadPixels (`pixels.rs` calls these).

use crate::consts as gl;
use crate::GLenum;

/// A packed type's element size in bytes, its field widths (first component first) and
/// whether the first component sits in the least significant bits (the _REV types).
pub(crate) fn layout(ty: GLenum) -> Option<(usize, &'static [u32], bool)> {
    Some(match ty {
        0x8032 => (1, &[3, 3, 2], false),       // UNSIGNED_BYTE_3_3_2
        0x8362 => (1, &[3, 3, 2], true),        // UNSIGNED_BYTE_2_3_3_REV
        0x8363 => (2, &[5, 6, 5], false),       // UNSIGNED_SHORT_5_6_5
        0x8364 => (2, &[5, 6, 5], true),        // UNSIGNED_SHORT_5_6_5_REV
        0x8033 => (2, &[4, 4, 4, 4], false),    // UNSIGNED_SHORT_4_4_4_4
        0x8365 => (2, &[4, 4, 4, 4], true),     // UNSIGNED_SHORT_4_4_4_4_REV
        0x8034 => (2, &[5, 5, 5, 1], false),    // UNSIGNED_SHORT_5_5_5_1
        0x8366 => (2, &[5, 5, 5, 1], true),     // UNSIGNED_SHORT_1_5_5_5_REV
        0x8035 => (4, &[8, 8, 8, 8], false),    // UNSIGNED_INT_8_8_8_8
        0x8367 => (4, &[8, 8, 8, 8], true),     // UNSIGNED_INT_8_8_8_8_REV
        0x8036 => (4, &[10, 10, 10, 2], false), // UNSIGNED_INT_10_10_10_2
        0x8368 => (4, &[10, 10, 10, 2], true),  // UNSIGNED_INT_2_10_10_10_REV
        _ => return None,
    })
}

/// Whether `ty` is one of the packed types.
pub fn is_packed(ty: GLenum) -> bool {
    layout(ty).is_some()
}

/// The element size of a packed type paired with `format`: None when `ty` is not packed;
/// `Some(Err(INVALID_OPERATION))` for a pairing GL forbids (three fields need RGB, four
/// need RGBA or BGRA, as Mesa checks).
pub fn element_size(format: GLenum, ty: GLenum) -> Option<Result<usize, GLenum>> {
    let (bytes, fields, _) = layout(ty)?;
    let ok = match fields.len() {
        3 => format == gl::RGB,
        _ => matches!(format, gl::RGBA | gl::BGRA | crate::pixels::ABGR),
    };
    Some(if ok { Ok(bytes) } else { Err(gl::INVALID_OPERATION) })
}

/// The element at `at` (native byte order; missing bytes read as 0).
fn read(data: &[u8], at: usize, bytes: usize) -> u32 {
    let b = |i: usize| data.get(at + i).copied().unwrap_or(0);
    match bytes {
        1 => u32::from(b(0)),
        2 => u32::from(u16::from_ne_bytes([b(0), b(1)])),
        _ => u32::from_ne_bytes([b(0), b(1), b(2), b(3)]),
    }
}

/// The fields' shifts, first component first.
fn shifts(bytes: usize, fields: &[u32], rev: bool) -> Vec<u32> {
    let mut at = if rev { 0 } else { 8 * bytes as u32 };
    fields
        .iter()
        .map(|&n| {
            if rev {
                at += n;
                at - n
            } else {
                at -= n;
                at
            }
        })
        .collect()
}

/// The components of the element at `at`, each in [0, 1], first component first (3 or 4).
pub fn unpack(data: &[u8], at: usize, ty: GLenum) -> [f32; 4] {
    let Some((bytes, fields, rev)) = layout(ty) else { return [0.0; 4] };
    let v = read(data, at, bytes);
    let mut out = [0.0; 4];
    for (i, (&n, s)) in fields.iter().zip(shifts(bytes, fields, rev)).enumerate() {
        let max = (1u32 << n) - 1;
        out[i] = ((v >> s) & max) as f32 / max as f32;
    }
    out
}

/// Packs components (first component first, in [0, 1], read from an 8-bit colour buffer)
/// into an element of `ty`, written to `dst` (its element size); false when `ty` is not
/// packed or `dst` is too short.
pub fn pack(c: &[f32], ty: GLenum, dst: &mut [u8]) -> bool {
    let Some((bytes, fields, rev)) = layout(ty) else { return false };
    let Some(dst) = dst.get_mut(..bytes) else { return false };
    let mut v = 0u32;
    for (i, (&n, s)) in fields.iter().zip(shifts(bytes, fields, rev)).enumerate() {
        let max = (1u32 << n) - 1;
        let x = c.get(i).copied().unwrap_or(0.0).clamp(0.0, 1.0);
        // Wider than the 8-bit source: its bits replicated, as Mesa widens unorm values
        // (measured: 204 reads back as 10-bit 819).
        let q = if n > 8 {
            let v8 = (x * 255.0 + 0.5) as u32;
            v8 << (n - 8) | v8 >> (16 - n)
        } else {
            (x * max as f32 + 0.5) as u32
        };
        v |= q.min(max) << s;
    }
    match bytes {
        1 => dst[0] = v as u8,
        2 => dst.copy_from_slice(&(v as u16).to_ne_bytes()),
        _ => dst.copy_from_slice(&v.to_ne_bytes()),
    }
    true
}

/// The client image with the bytes of each element of `ty` reversed, for
/// UNPACK_SWAP_BYTES (`on`); None when nothing changes (off, or one-byte elements).
pub fn swapped(on: bool, data: &[u8], ty: GLenum) -> Option<Vec<u8>> {
    let n = match layout(ty) {
        Some((bytes, _, _)) => bytes,
        None => crate::pixels::type_size(ty)?,
    };
    if !on || n < 2 {
        return None;
    }
    let mut out = data.to_vec();
    for e in out.chunks_exact_mut(n) {
        e.reverse();
    }
    Some(out)
}

/// Reverses the bytes of each element of `ty` in a packed image, for PACK_SWAP_BYTES (`on`).
pub fn swap_in_place(on: bool, data: &mut [u8], ty: GLenum) {
    let n = match layout(ty) {
        Some((bytes, _, _)) => bytes,
        None => crate::pixels::type_size(ty).unwrap_or(1),
    };
    if on && n > 1 {
        data.chunks_exact_mut(n).for_each(<[u8]>::reverse);
    }
}

/// A copy of the client image in the host's byte order: what a display list keeps of a
/// pixel call compiled with UNPACK_SWAP_BYTES `on` (GL unpacks at compile time), replayed
/// with swapping off.
pub fn host_order(on: bool, data: &[u8], ty: GLenum) -> Vec<u8> {
    swapped(on, data, ty).unwrap_or_else(|| data.to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fields_in_gl_order() {
        // 3_3_2: red in the top three bits; 2_3_3_REV: red in the bottom three.
        assert_eq!(unpack(&[0b1110_0000], 0, 0x8032), [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(unpack(&[0b0000_0111], 0, 0x8362), [1.0, 0.0, 0.0, 0.0]);
        // 1_5_5_5_REV: alpha in the top bit.
        assert_eq!(unpack(&0x8000u16.to_ne_bytes(), 0, 0x8366), [0.0, 0.0, 0.0, 1.0]);
        let mut b = [0u8; 4];
        for ty in [0x8035, 0x8367, 0x8036, 0x8368] {
            assert!(pack(&[1.0, 0.0, 1.0, 0.0], ty, &mut b));
            assert_eq!(unpack(&b, 0, ty), [1.0, 0.0, 1.0, 0.0], "{ty:#x}");
        }
        assert_eq!(element_size(gl::RGBA, 0x8032), Some(Err(gl::INVALID_OPERATION)));
        assert_eq!(element_size(gl::BGRA, 0x8033), Some(Ok(2)));
    }
}
