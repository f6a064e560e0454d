//! ffvk's PolyCube-Maps texture (Tarini et al. 2004; `docs/POLYCUBE.md`), an extension,
//! not GL: a 2D texture object (the tile atlas, with its levels and sampler state as GL
//! sets them) gets a per-cell index volume with [`crate::Gl::polycube_image`]. A unit whose
//! resolved 2D texture carries an index samples it through the polycube look-up at the
//! unit's (s, t, r) / q — after texgen and the texture matrix, before the environment —
//! with `textureGrad` from the derivatives of that 3D coordinate.

use crate::cmd::Cmd;
use crate::consts as gl;
use crate::context::GlContext;
use crate::texture::TexTarget;
use crate::Backend;

/// Number of cell configuration classes (flat, crease, corner, saddle, tripod, two
/// twisted chains); an index texel's 4th channel is class + 1.
pub const CLASSES: u32 = 7;

/// Most cells along one side of an index volume.
pub const MAX_CELLS: u32 = 256;

/// An index volume as [`crate::Gl::polycube_image`] takes it.
#[derive(Clone, Copy, Debug)]
pub struct PolycubeIndex<'a> {
    /// Cell of texel (0, 0, 0) (cell = floor of the 3D texture coordinate).
    pub origin: [i32; 3],
    /// Size in cells (each 1..=[`MAX_CELLS`]).
    pub dims: [u32; 3],
    /// Per cell, x fastest: `[tile slot x, tile slot y, rotation code, class + 1]`, all 0
    /// for cells without surface (`ffvk_polycube::IndexVolume::texels`).
    pub texels: &'a [[u16; 4]],
    /// Tile size S in texels.
    pub tile: u32,
    /// Gutter G around every tile in texels.
    pub gutter: u32,
    /// The 2004 program's level of detail: the atlas is sampled with the implicit
    /// derivatives of the 2D atlas address (which jump at cell borders), not with
    /// gradients of the 3D coordinate. For comparisons (`docs/POLYCUBE.md`); `false` is
    /// the better choice otherwise.
    pub implicit_lod: bool,
}

/// Bit of [`PolycubeParams::classes`] (and of the shader key's polycube byte) that selects
/// the implicit level of detail of [`PolycubeIndex::implicit_lod`].
pub const IMPLICIT_LOD_BIT: u8 = 0x80;

/// What a texture object keeps of its index (the texels went to the backend).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PolycubeParams {
    /// Cell of the first index texel.
    pub origin: [i32; 3],
    /// Size in cells.
    pub dims: [u32; 3],
    /// Tile size.
    pub tile: u32,
    /// Gutter.
    pub gutter: u32,
    /// Bit `c` set when some cell has class `c`: only those projections enter the shader;
    /// [`IMPLICIT_LOD_BIT`] set for [`PolycubeIndex::implicit_lod`].
    pub classes: u8,
}

impl PolycubeParams {
    /// The two uniform vectors of a unit: (origin, S), (dims, G).
    pub fn uniforms(&self) -> [[f32; 4]; 2] {
        let [ox, oy, oz] = self.origin.map(|v| v as f32);
        let [dx, dy, dz] = self.dims.map(|v| v as f32);
        [[ox, oy, oz, self.tile as f32], [dx, dy, dz, self.gutter as f32]]
    }
}

/// `Gl::polycube_image`: attaches (or with `None` detaches) an index volume to the 2D
/// texture bound to the active unit. Executed at once, also while a display list is
/// compiled (it is object state, like glTexImage2D's data, but not a GL command).
pub(crate) fn polycube_image<B: Backend>(ctx: &mut GlContext<B>, index: Option<&PolycubeIndex<'_>>) {
    if ctx.in_begin() {
        return;
    }
    let params = match index {
        None => None,
        Some(ix) => match validate(ix) {
            Ok(p) => Some(p),
            Err(why) => {
                ctx.set_error_why(gl::INVALID_VALUE, format_args!("ffvk polycube_image: {why}"));
                return;
            }
        },
    };
    let Some(obj) = crate::texcalls::active_object(ctx, TexTarget::Tex2D) else {
        ctx.set_error_why(gl::INVALID_OPERATION, format_args!("ffvk polycube_image: no 2D texture object bound"));
        return;
    };
    let id = obj.id;
    obj.polycube = params;
    if let (Some(ix), Some(p)) = (index, params) {
        let data = ix.texels.iter().flatten().flat_map(|v| v.to_le_bytes()).collect();
        let size = (p.dims[0], p.dims[1] * p.dims[2]);
        ctx.list.cmds.push(Cmd::PolycubeIndex { id, size, data });
    }
    ctx.dirty();
}

fn validate(ix: &PolycubeIndex<'_>) -> Result<PolycubeParams, String> {
    if ix.dims.iter().any(|&d| d == 0 || d > MAX_CELLS) {
        return Err(format!("dims {:?} outside 1..={MAX_CELLS}", ix.dims));
    }
    let cells = ix.dims.iter().map(|&d| d as usize).product::<usize>();
    if ix.texels.len() != cells {
        return Err(format!("{} texels for {cells} cells", ix.texels.len()));
    }
    if ix.tile == 0 || ix.tile > 4096 || ix.gutter > ix.tile {
        return Err(format!("tile {} / gutter {}", ix.tile, ix.gutter));
    }
    let mut classes = 0u8;
    for t in ix.texels {
        match u32::from(t[3]) {
            0 => {}
            c if c <= CLASSES && t[2] < 64 => classes |= 1 << (c - 1),
            _ => return Err(format!("bad index texel {t:?} (class + 1 in 0..={CLASSES}, code < 64)")),
        }
    }
    if ix.origin.iter().zip(ix.dims).any(|(&o, d)| o.checked_add(d as i32).is_none()) {
        return Err(format!("origin {:?} overflows", ix.origin));
    }
    if ix.implicit_lod {
        classes |= IMPLICIT_LOD_BIT;
    }
    Ok(PolycubeParams { origin: ix.origin, dims: ix.dims, tile: ix.tile, gutter: ix.gutter, classes })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn index(texels: &[[u16; 4]], dims: [u32; 3]) -> PolycubeIndex<'_> {
        PolycubeIndex { origin: [-1, 0, 2], dims, texels, tile: 16, gutter: 2, implicit_lod: false }
    }

    #[test]
    fn classes_are_the_ones_the_index_uses() {
        let texels = [[0, 0, 0, 0], [1, 0, 5, 1], [2, 0, 9, 3], [3, 0, 0, 7]];
        let p = validate(&index(&texels, [2, 2, 1])).expect("valid");
        assert_eq!(p.classes, 0b100_0101);
        assert_eq!(p.uniforms(), [[-1.0, 0.0, 2.0, 16.0], [2.0, 2.0, 1.0, 2.0]]);
        let implicit = validate(&PolycubeIndex { implicit_lod: true, ..index(&texels, [2, 2, 1]) }).expect("valid");
        assert_eq!(implicit.classes, 0b100_0101 | IMPLICIT_LOD_BIT);
    }

    #[test]
    fn malformed_indexes_are_rejected() {
        let one = [[0u16, 0, 0, 1]];
        assert!(validate(&index(&one, [1, 1, 2])).is_err(), "texel count");
        assert!(validate(&index(&one, [0, 1, 1])).is_err(), "empty dims");
        assert!(validate(&index(&[[0, 0, 0, 8]], [1, 1, 1])).is_err(), "class 8");
        assert!(validate(&index(&[[0, 0, 64, 1]], [1, 1, 1])).is_err(), "rotation code 64");
        let bad_tile = PolycubeIndex { tile: 0, ..index(&one, [1, 1, 1]) };
        assert!(validate(&bad_tile).is_err(), "tile 0");
        let overflow = PolycubeIndex { origin: [i32::MAX, 0, 0], ..index(&one, [1, 1, 1]) };
        assert!(validate(&overflow).is_err(), "origin overflow");
    }
}
