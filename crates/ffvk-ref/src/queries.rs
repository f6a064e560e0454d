//! How many values `glGet*v` writes for a pname.
//!
//! GL writes through a raw pointer with no length, so the backend always hands it a buffer
//! large enough for any pname ([`QUERY_BUFFER_LEN`], or the list length for the few list
//! queries) and returns the first [`value_count`] values.

use ffvk_gl::consts as c;

const CURRENT_SECONDARY_COLOR: u32 = 0x8459;
const CURRENT_RASTER_SECONDARY_COLOR: u32 = 0x845F;
const POINT_DISTANCE_ATTENUATION: u32 = 0x8129;
const NUM_PROGRAM_BINARY_FORMATS: u32 = 0x87FE;
const PROGRAM_BINARY_FORMATS: u32 = 0x87FF;
const NUM_SHADER_BINARY_FORMATS: u32 = 0x8DF9;
const SHADER_BINARY_FORMATS: u32 = 0x8DF8;

/// Scratch size for a query: more than the 16 values of the largest fixed-size pname.
pub(crate) const QUERY_BUFFER_LEN: usize = 64;

/// For list-valued pnames, the pname that gives the list length.
pub(crate) fn list_length_pname(pname: u32) -> Option<u32> {
    match pname {
        c::COMPRESSED_TEXTURE_FORMATS => Some(c::NUM_COMPRESSED_TEXTURE_FORMATS),
        PROGRAM_BINARY_FORMATS => Some(NUM_PROGRAM_BINARY_FORMATS),
        SHADER_BINARY_FORMATS => Some(NUM_SHADER_BINARY_FORMATS),
        _ => None,
    }
}

/// Number of values GL returns for a fixed-size pname (1 unless listed).
pub(crate) fn value_count(pname: u32) -> usize {
    match pname {
        c::MODELVIEW_MATRIX
        | c::PROJECTION_MATRIX
        | c::TEXTURE_MATRIX
        | c::COLOR_MATRIX
        | c::TRANSPOSE_MODELVIEW_MATRIX
        | c::TRANSPOSE_PROJECTION_MATRIX
        | c::TRANSPOSE_TEXTURE_MATRIX
        | c::TRANSPOSE_COLOR_MATRIX => 16,
        c::VIEWPORT
        | c::SCISSOR_BOX
        | c::COLOR_CLEAR_VALUE
        | c::COLOR_WRITEMASK
        | c::CURRENT_COLOR
        | CURRENT_SECONDARY_COLOR
        | c::CURRENT_TEXTURE_COORDS
        | c::CURRENT_RASTER_POSITION
        | c::CURRENT_RASTER_COLOR
        | CURRENT_RASTER_SECONDARY_COLOR
        | c::CURRENT_RASTER_TEXTURE_COORDS
        | c::FOG_COLOR
        | c::LIGHT_MODEL_AMBIENT
        | c::ACCUM_CLEAR_VALUE
        | c::BLEND_COLOR
        | c::MAP2_GRID_DOMAIN => 4,
        c::CURRENT_NORMAL | POINT_DISTANCE_ATTENUATION => 3,
        c::DEPTH_RANGE
        | c::MAX_VIEWPORT_DIMS
        | c::POLYGON_MODE
        | c::ALIASED_POINT_SIZE_RANGE
        | c::ALIASED_LINE_WIDTH_RANGE
        | c::POINT_SIZE_RANGE
        | c::LINE_WIDTH_RANGE
        | c::MAP1_GRID_DOMAIN
        | c::MAP2_GRID_SEGMENTS => 2,
        _ => 1,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts() {
        assert_eq!(value_count(c::VIEWPORT), 4);
        assert_eq!(value_count(c::MODELVIEW_MATRIX), 16);
        assert_eq!(value_count(c::DEPTH_TEST), 1);
        assert!(value_count(c::TRANSPOSE_COLOR_MATRIX) <= QUERY_BUFFER_LEN);
    }
}
