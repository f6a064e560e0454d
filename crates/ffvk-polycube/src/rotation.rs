//! The 24 proper rotations of the cube as signed permutation matrices.

use glam::{IVec3, Vec3};
use std::sync::OnceLock;

/// A proper rotation of the integer lattice: a signed permutation matrix with determinant +1.
///
/// `m[r][c]` is row `r`, column `c`; it maps the canonical frame of a cell configuration to
/// the cell's own frame (`local = R · canonical`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Rotation {
    m: [[i8; 3]; 3],
}

impl Rotation {
    /// The identity.
    pub const IDENTITY: Rotation = Rotation { m: [[1, 0, 0], [0, 1, 0], [0, 0, 1]] };

    /// All 24 proper rotations; index 0 is the identity. The order is fixed: the index is
    /// what the index volume stores and the GLSL look-up decodes.
    pub fn all() -> &'static [Rotation; 24] {
        static ALL: OnceLock<[Rotation; 24]> = OnceLock::new();
        ALL.get_or_init(|| {
            let mut out = [Rotation::IDENTITY; 24];
            let mut n = 0;
            for p in PERMS {
                for signs in 0..8u8 {
                    let mut m = [[0i8; 3]; 3];
                    for (r, &c) in p.iter().enumerate() {
                        m[r][c] = if signs >> r & 1 == 1 { -1 } else { 1 };
                    }
                    let rot = Rotation { m };
                    if rot.det() == 1 {
                        out[n] = rot;
                        n += 1;
                    }
                }
            }
            debug_assert_eq!(n, 24);
            out
        })
    }

    /// The index of this rotation in [`Rotation::all`].
    pub fn index(&self) -> u8 {
        Rotation::all().iter().position(|r| r == self).unwrap_or(0) as u8
    }

    /// The rotation with index `i` (`None` past 23).
    pub fn from_index(i: u8) -> Option<Rotation> {
        Rotation::all().get(i as usize).copied()
    }

    /// Compact code for shaders: `p | signs << 3`, where row `r` of the matrix holds
    /// `±1` in column `PERMS[p][r]`, negative when bit `r` of `signs` is set.
    pub fn code(&self) -> u8 {
        let cols = self.m.map(|row| row.iter().position(|&v| v != 0).unwrap_or(0));
        let p = PERMS.iter().position(|q| *q == cols).unwrap_or(0) as u8;
        let signs = (0..3).fold(0u8, |s, r| s | u8::from(self.m[r][cols[r]] < 0) << r);
        p | signs << 3
    }

    /// The rotation of a [`Rotation::code`] (`None` if it is not a proper rotation).
    pub fn from_code(code: u8) -> Option<Rotation> {
        let cols = PERMS.get((code & 7) as usize)?;
        let mut m = [[0i8; 3]; 3];
        for (r, &c) in cols.iter().enumerate() {
            m[r][c] = if code >> (3 + r) & 1 == 1 { -1 } else { 1 };
        }
        let rot = Rotation { m };
        (rot.det() == 1 && code < 64).then_some(rot)
    }

    /// The matrix rows.
    pub fn rows(&self) -> [[i8; 3]; 3] {
        self.m
    }

    fn det(&self) -> i32 {
        let m = self.m.map(|r| r.map(i32::from));
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    }

    /// `self · other` (apply `other` first).
    pub fn compose(&self, other: &Rotation) -> Rotation {
        let mut m = [[0i8; 3]; 3];
        for (r, row) in m.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v = (0..3).map(|k| self.m[r][k] * other.m[k][c]).sum();
            }
        }
        Rotation { m }
    }

    /// The inverse (the transpose, rotations being orthogonal).
    pub fn inverse(&self) -> Rotation {
        let mut m = [[0i8; 3]; 3];
        for (r, row) in m.iter_mut().enumerate() {
            for (c, v) in row.iter_mut().enumerate() {
                *v = self.m[c][r];
            }
        }
        Rotation { m }
    }

    /// Applies the rotation to an integer vector.
    pub fn apply_i(&self, v: IVec3) -> IVec3 {
        let a = v.to_array();
        let f = |r: usize| (0..3).map(|k| i32::from(self.m[r][k]) * a[k]).sum::<i32>();
        IVec3::new(f(0), f(1), f(2))
    }

    /// Applies the rotation to a point.
    pub fn apply(&self, v: Vec3) -> Vec3 {
        let a = v.to_array();
        let f = |r: usize| (0..3).map(|k| f32::from(self.m[r][k]) * a[k]).sum::<f32>();
        Vec3::new(f(0), f(1), f(2))
    }

    /// Applies the rotation to an octant mask (bit `x + 2y + 4z`, a set bit for the
    /// positive side of that axis).
    pub fn apply_mask(&self, mask: u8) -> u8 {
        let mut out = 0u8;
        for o in 0..8u8 {
            if mask >> o & 1 == 1 {
                out |= 1 << octant_of(self.apply_i(octant_sign(o)));
            }
        }
        out
    }
}

/// The 6 permutations of the axes, in the order rotation indices and codes use.
pub const PERMS: [[usize; 3]; 6] = [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]];

/// The sign vector (each component ±1) of octant `o`.
pub fn octant_sign(o: u8) -> IVec3 {
    let s = |b: u8| if o >> b & 1 == 1 { 1 } else { -1 };
    IVec3::new(s(0), s(1), s(2))
}

/// The octant of a sign vector (components ±1).
pub fn octant_of(s: IVec3) -> u8 {
    u8::from(s.x > 0) | u8::from(s.y > 0) << 1 | u8::from(s.z > 0) << 2
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn group_has_24_distinct_elements_and_is_closed() {
        let all = Rotation::all();
        let set: HashSet<_> = all.iter().copied().collect();
        assert_eq!(set.len(), 24);
        assert_eq!(all[0], Rotation::IDENTITY);
        for a in all {
            assert_eq!(a.det(), 1);
            assert!(set.contains(&a.inverse()));
            assert_eq!(a.compose(&a.inverse()), Rotation::IDENTITY);
            for b in all {
                assert!(set.contains(&a.compose(b)), "not closed");
            }
        }
        for r in all {
            assert_eq!(Rotation::from_code(r.code()), Some(*r));
        }
        assert_eq!((0..64).filter_map(Rotation::from_code).count(), 24);
        for (i, r) in all.iter().enumerate() {
            assert_eq!(r.index() as usize, i);
            assert_eq!(Rotation::from_index(i as u8), Some(*r));
        }
    }

    #[test]
    fn mask_action_is_a_group_action() {
        let all = Rotation::all();
        for a in all {
            for b in all {
                for mask in [0x01u8, 0x03, 0x07, 0x0F, 0x17, 0x69] {
                    assert_eq!(a.compose(b).apply_mask(mask), a.apply_mask(b.apply_mask(mask)));
                }
            }
            assert_eq!(a.apply_mask(0xFF), 0xFF);
        }
    }
}
