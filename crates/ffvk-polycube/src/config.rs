//! Vertex configurations: which of the 8 octants (unit cubes) around a lattice vertex are
//! inside the polycube, and the canonical configuration plus rotation the look-up uses.

use crate::rotation::{octant_sign, Rotation};
use glam::IVec3;
use std::sync::OnceLock;

/// The canonical configurations the look-up projects onto, named after the surface around
/// the vertex (in quarter facelets, one per pair of face-adjacent octants that differ).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Class {
    /// 4 quarter facelets in one plane (canonical mask 0x0F: inside is z < 0).
    Flat = 0,
    /// 2 + 2 quarter facelets meeting at a right angle along an edge (canonical mask 0x03:
    /// inside is y < 0 and z < 0); convex or, complemented, concave.
    Crease = 1,
    /// 3 quarter facelets around a cube corner (canonical mask 0x01: the octant x, y, z < 0);
    /// convex or, complemented, concave.
    Corner = 2,
    /// 5 quarter facelets, cone angle 450° (canonical mask 0x07: z < 0 except x > 0, y > 0).
    Saddle = 3,
    /// 6 quarter facelets (540°): the octant (−,−,−) and its three face neighbours
    /// (canonical mask 0x17).
    Tripod = 4,
    /// 6 quarter facelets (540°): a chain of four cubes turning +x, +y, +z (canonical mask
    /// 0x8B: octants 0, 1, 3, 7).
    TwistRight = 5,
    /// The mirror image of [`Class::TwistRight`], which no rotation reaches: +x, +z, +y
    /// (canonical mask 0xA3: octants 0, 1, 5, 7).
    TwistLeft = 6,
}

impl Class {
    /// All classes, in the order of their discriminants (the index volume's code).
    pub const ALL: [Class; 7] =
        [Class::Flat, Class::Crease, Class::Corner, Class::Saddle, Class::Tripod, Class::TwistRight, Class::TwistLeft];

    /// The canonical inside mask.
    pub fn canonical_mask(self) -> u8 {
        match self {
            Class::Flat => 0x0F,
            Class::Crease => 0x03,
            Class::Corner => 0x01,
            Class::Saddle => 0x07,
            Class::Tripod => 0x17,
            Class::TwistRight => 0x8B,
            Class::TwistLeft => 0xA3,
        }
    }

    /// Number of S×S tiles the cell's unrolled patch occupies (laid out along u).
    pub fn patch_tiles(self) -> u32 {
        match self {
            Class::Saddle | Class::Tripod | Class::TwistRight | Class::TwistLeft => 2,
            _ => 1,
        }
    }

    /// The class with index `i`.
    pub fn from_index(i: u8) -> Option<Class> {
        Class::ALL.get(i as usize).copied()
    }
}

/// A supported configuration of a lattice vertex: `mask == rotation.apply_mask(class mask)`,
/// or its complement when `complement` (same surface, inside and outside swapped).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Config {
    /// The canonical configuration.
    pub class: Class,
    /// Maps the canonical frame to the cell frame.
    pub rotation: Rotation,
    /// Whether the inside is the complement of the rotated canonical inside.
    pub complement: bool,
}

/// Why a vertex configuration cannot be handled by the look-up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unsupported {
    /// The surface around the vertex is not a single disc (cubes touching only along an edge
    /// or at the vertex).
    NonManifold,
}

/// What a lattice vertex is for the look-up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VertexKind {
    /// All 8 octants inside or all outside: no surface in this cell.
    NoSurface,
    /// A configuration the look-up handles.
    Supported(Config),
    /// A configuration it does not.
    Unsupported(Unsupported),
}

/// A quarter facelet around the vertex: it lies in the plane `axis = 0` and covers the
/// quadrant of the two other axes given by `quadrant` (the component on `axis` is 0, the
/// others ±1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Quarter {
    /// Normal axis (0 = x, 1 = y, 2 = z).
    pub axis: usize,
    /// Direction from the vertex to the quarter's centre, doubled (components 0 or ±1).
    pub quadrant: IVec3,
}

/// The quarter facelets of an inside mask: one per pair of octants differing in one axis
/// whose inside states differ.
pub fn quarters(mask: u8) -> Vec<Quarter> {
    let mut out = Vec::new();
    for axis in 0..3 {
        for o in 0..8u8 {
            // Each pair once: from the octant on the negative side of `axis`.
            if o >> axis & 1 == 1 {
                continue;
            }
            let p = o | 1 << axis;
            if (mask >> o & 1) != (mask >> p & 1) {
                let mut q = octant_sign(o);
                q[axis] = 0;
                out.push(Quarter { axis, quadrant: q });
            }
        }
    }
    out
}

/// True if the quarters form a single cycle around the vertex (a disc).
#[cfg(test)]
fn is_disc(qs: &[Quarter]) -> bool {
    if qs.is_empty() {
        return false;
    }
    // Quarters meet along the 6 half-axes; each half-axis needs 0 or 2 of them.
    let rays = |q: &Quarter| {
        let mut r = Vec::new();
        for a in 0..3 {
            if q.quadrant[a] != 0 {
                let mut v = IVec3::ZERO;
                v[a] = q.quadrant[a];
                r.push(v);
            }
        }
        r
    };
    let mut count = std::collections::HashMap::new();
    for q in qs {
        for r in rays(q) {
            *count.entry(r).or_insert(0) += 1;
        }
    }
    if count.values().any(|&c| c != 2) {
        return false;
    }
    // Walk the cycle from the first quarter; it must visit all of them.
    let mut seen = vec![false; qs.len()];
    let mut stack = vec![0];
    seen[0] = true;
    while let Some(i) = stack.pop() {
        for (j, q) in qs.iter().enumerate() {
            if !seen[j] && rays(q).iter().any(|r| rays(&qs[i]).contains(r)) {
                seen[j] = true;
                stack.push(j);
            }
        }
    }
    seen.iter().all(|&s| s)
}

fn classify_uncached(mask: u8) -> VertexKind {
    if mask == 0 || mask == 0xFF {
        return VertexKind::NoSurface;
    }
    for class in Class::ALL {
        for rotation in Rotation::all() {
            let m = rotation.apply_mask(class.canonical_mask());
            if m == mask || m == !mask {
                return VertexKind::Supported(Config { class, rotation: *rotation, complement: m != mask });
            }
        }
    }
    // Every manifold configuration is one of the classes (tested), so the rest is not.
    VertexKind::Unsupported(Unsupported::NonManifold)
}

/// Classifies an inside mask (bit `x + 2y + 4z` set when the octant on those sides of the
/// vertex is inside; a set bit means the positive side of that axis).
pub fn classify(mask: u8) -> VertexKind {
    static TABLE: OnceLock<[VertexKind; 256]> = OnceLock::new();
    TABLE.get_or_init(|| std::array::from_fn(|m| classify_uncached(m as u8)))[mask as usize]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_quarter_counts() {
        let counts: Vec<usize> = Class::ALL.iter().map(|c| quarters(c.canonical_mask()).len()).collect();
        assert_eq!(counts, [4, 4, 3, 5, 6, 6, 6]);
        for c in Class::ALL {
            assert!(is_disc(&quarters(c.canonical_mask())));
        }
    }

    #[test]
    fn classification_covers_all_masks() {
        let mut per_class = [0usize; 7];
        let mut non_manifold = 0;
        for m in 0..=255u8 {
            match classify(m) {
                VertexKind::NoSurface => assert!(m == 0 || m == 255),
                VertexKind::Supported(c) => {
                    per_class[c.class as usize] += 1;
                    let r = c.rotation.apply_mask(c.class.canonical_mask());
                    assert_eq!(if c.complement { !r } else { r }, m);
                    assert_eq!(quarters(m), quarters(m)); // deterministic
                    assert_eq!(quarters(m).len(), quarters(c.class.canonical_mask()).len());
                }
                VertexKind::Unsupported(Unsupported::NonManifold) => {
                    non_manifold += 1;
                    assert!(!is_disc(&quarters(m)));
                }
            }
        }
        // Flat: 6 half-spaces; crease: 12 edges × 2; corner: 8 × 2; saddle: 24 × 2; the
        // tripod: 8 (its complement is a tripod again); the twisted chains: 12 per
        // chirality (complements included).
        assert_eq!(per_class, [6, 24, 16, 48, 8, 12, 12]);
        assert_eq!(non_manifold, 256 - 2 - 126);
    }

    #[test]
    fn diagonal_cubes_are_non_manifold() {
        assert_eq!(classify(0b1000_0001), VertexKind::Unsupported(Unsupported::NonManifold));
        assert_eq!(classify(0b0000_1001), VertexKind::Unsupported(Unsupported::NonManifold));
        assert!(matches!(classify(0b0001_0111), VertexKind::Supported(c) if c.class == Class::Tripod));
    }
}
