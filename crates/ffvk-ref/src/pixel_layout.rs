//! Sizes of client pixel rectangles under GL's pixel-store rules (GL 2.1 §3.6.4 / §4.3.2).
//!
//! GL reads (unpack) or writes (pack) client memory through raw pointers, so before any
//! such call the backend must know how many bytes GL will touch: the slices a scene
//! passes are padded up to that size, and read-back buffers are allocated to it.

use ffvk_gl::consts as c;

// Tokens past what ffvk_gl::consts carries (GL 3.0 / extensions that Mesa accepts).
const RG: u32 = 0x8227;
const ABGR_EXT: u32 = 0x8000;
const HALF_FLOAT: u32 = 0x140B;
const DEPTH_STENCIL: u32 = 0x84F9;
const UNSIGNED_INT_24_8: u32 = 0x84FA;
const FLOAT_32_UNSIGNED_INT_24_8_REV: u32 = 0x8DAD;
const UNSIGNED_INT_10F_11F_11F_REV: u32 = 0x8C3B;
const UNSIGNED_INT_5_9_9_9_REV: u32 = 0x8C3E;

/// Largest pixel GL can transfer (RGBA × FLOAT); used when a format/type pair is unknown
/// here so that buffers are never too small for what GL might do with it.
const MAX_GROUP_BYTES: usize = 16;

/// The four pixel-store parameters that shape a 2D client image.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct PixelStore {
    /// PACK/UNPACK_ALIGNMENT (1, 2, 4 or 8).
    pub alignment: i32,
    /// PACK/UNPACK_ROW_LENGTH (0 = the image width).
    pub row_length: i32,
    /// PACK/UNPACK_SKIP_ROWS.
    pub skip_rows: i32,
    /// PACK/UNPACK_SKIP_PIXELS.
    pub skip_pixels: i32,
}

/// How large one pixel group is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Group {
    /// Whole bytes per pixel (`element` = bytes of one component or packed element).
    Bytes { element: usize, group: usize },
    /// GL_BITMAP: one bit per pixel.
    Bit,
}

fn components(format: u32) -> Option<usize> {
    Some(match format {
        c::COLOR_INDEX
        | c::STENCIL_INDEX
        | c::DEPTH_COMPONENT
        | c::RED
        | c::GREEN
        | c::BLUE
        | c::ALPHA
        | c::LUMINANCE
        | DEPTH_STENCIL => 1,
        c::LUMINANCE_ALPHA | RG => 2,
        c::RGB | c::BGR => 3,
        c::RGBA | c::BGRA | ABGR_EXT => 4,
        _ => return None,
    })
}

fn group(format: u32, ty: u32) -> Option<Group> {
    let packed = |bytes: usize| Group::Bytes { element: bytes, group: bytes };
    Some(match ty {
        c::BITMAP => Group::Bit,
        c::UNSIGNED_BYTE_3_3_2 | c::UNSIGNED_BYTE_2_3_3_REV => packed(1),
        c::UNSIGNED_SHORT_5_6_5
        | c::UNSIGNED_SHORT_5_6_5_REV
        | c::UNSIGNED_SHORT_4_4_4_4
        | c::UNSIGNED_SHORT_4_4_4_4_REV
        | c::UNSIGNED_SHORT_5_5_5_1
        | c::UNSIGNED_SHORT_1_5_5_5_REV => packed(2),
        c::UNSIGNED_INT_8_8_8_8
        | c::UNSIGNED_INT_8_8_8_8_REV
        | c::UNSIGNED_INT_10_10_10_2
        | c::UNSIGNED_INT_2_10_10_10_REV
        | UNSIGNED_INT_24_8
        | UNSIGNED_INT_10F_11F_11F_REV
        | UNSIGNED_INT_5_9_9_9_REV => packed(4),
        FLOAT_32_UNSIGNED_INT_24_8_REV => packed(8),
        _ => {
            let element = match ty {
                c::UNSIGNED_BYTE | c::BYTE => 1,
                c::UNSIGNED_SHORT | c::SHORT | HALF_FLOAT => 2,
                c::UNSIGNED_INT | c::INT | c::FLOAT => 4,
                _ => return None,
            };
            Group::Bytes { element, group: element * components(format)? }
        }
    })
}

/// Bytes GL touches for a `width`×`height` image, plus the row stride; `None` on overflow.
///
/// Unknown format/type pairs are sized as 16-byte pixels: GL will most likely reject them
/// with INVALID_ENUM, and if it does not, the buffer is still large enough.
fn layout(format: u32, ty: u32, width: i32, height: i32, store: PixelStore) -> Option<Layout> {
    let w = usize::try_from(width.max(0)).ok()?;
    let h = usize::try_from(height.max(0)).ok()?;
    let row_len = if store.row_length > 0 { usize::try_from(store.row_length).ok()? } else { w };
    let skip_rows = usize::try_from(store.skip_rows.max(0)).ok()?;
    let skip_pixels = usize::try_from(store.skip_pixels.max(0)).ok()?;
    // GL only accepts 1, 2, 4 and 8; anything else is an error GL raises itself, so any
    // power of two up to 8 is a safe stand-in here.
    let align = match store.alignment {
        1 | 2 | 4 | 8 => store.alignment as usize,
        _ => 8,
    };
    let group = group(format, ty).unwrap_or(Group::Bytes { element: MAX_GROUP_BYTES, group: MAX_GROUP_BYTES });
    let (stride, last_row) = match group {
        Group::Bit => {
            let stride = row_len.checked_add(8 * align - 1)? / (8 * align) * align;
            (stride, skip_pixels.checked_add(w)?.checked_add(7)? / 8)
        }
        Group::Bytes { element, group } => {
            let raw = group.checked_mul(row_len)?;
            // Rows start on `align` boundaries unless the element is at least that large.
            let stride = if element >= align { raw } else { raw.checked_add(align - 1)? / align * align };
            (stride, skip_pixels.checked_add(w)?.checked_mul(group)?)
        }
    };
    Some(Layout {
        stride,
        touched: if w == 0 || h == 0 { 0 } else { (skip_rows + h - 1).checked_mul(stride)?.checked_add(last_row)? },
        padded: skip_rows.checked_add(h)?.checked_mul(stride)?,
    })
}

/// Result of [`layout`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Layout {
    stride: usize,
    /// Bytes from the start pointer up to the last byte GL reads or writes.
    touched: usize,
    /// `touched` rounded up to whole rows (what a client would allocate).
    padded: usize,
}

/// Bytes GL reads from client memory for an upload (`glTexImage2D` & co).
pub(crate) fn unpack_bytes(format: u32, ty: u32, width: i32, height: i32, store: PixelStore) -> Option<usize> {
    layout(format, ty, width, height, store).map(|l| l.touched)
}

/// Size of the buffer `glReadPixels`/`glGetTexImage` fills: whole rows including the
/// alignment padding of the last one (GL leaves padding bytes untouched; they stay 0).
pub(crate) fn pack_bytes(format: u32, ty: u32, width: i32, height: i32, store: PixelStore) -> Option<usize> {
    layout(format, ty, width, height, store).map(|l| l.padded.max(l.touched))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store(alignment: i32) -> PixelStore {
        PixelStore { alignment, ..Default::default() }
    }

    #[test]
    fn rgb_rows_are_aligned() {
        // 3 px × 3 B = 9 B rows, padded to 12 with alignment 4.
        assert_eq!(pack_bytes(c::RGB, c::UNSIGNED_BYTE, 3, 2, store(4)), Some(24));
        assert_eq!(unpack_bytes(c::RGB, c::UNSIGNED_BYTE, 3, 2, store(4)), Some(21));
        assert_eq!(pack_bytes(c::RGB, c::UNSIGNED_BYTE, 3, 2, store(1)), Some(18));
        assert_eq!(pack_bytes(c::RGBA, c::FLOAT, 2, 2, store(8)), Some(64));
    }

    #[test]
    fn skips_and_row_length() {
        let s = PixelStore { alignment: 1, row_length: 10, skip_rows: 2, skip_pixels: 3 };
        // (2 + 4 - 1) rows of 10 px, then 3 + 5 px of the last row.
        assert_eq!(unpack_bytes(c::LUMINANCE, c::UNSIGNED_BYTE, 5, 4, s), Some(58));
    }

    #[test]
    fn bitmap_and_unknown() {
        assert_eq!(pack_bytes(c::COLOR_INDEX, c::BITMAP, 9, 2, store(1)), Some(4));
        assert_eq!(pack_bytes(0xDEAD, c::UNSIGNED_BYTE, 1, 1, store(1)), Some(16));
        assert_eq!(pack_bytes(c::RGBA, c::UNSIGNED_BYTE, -1, 5, store(4)), Some(0));
        assert_eq!(pack_bytes(c::RGBA, c::FLOAT, i32::MAX, i32::MAX, store(4)), None);
    }
}
