//! The per-cell look-up: central projection of a texture coordinate onto the quarter
//! facelets of its cell, and their unrolling into a patch of tiles.
//!
//! Everything is computed in the canonical frame of the cell's [`Class`]: local cell
//! coordinates `s = tc - (cell + 0.5)` lie in `[-0.5, 0.5]³` with the lattice vertex at the
//! origin; `s' = R⁻¹ s` for the cell's rotation `R`.
//!
//! Continuity across cells comes from one rule for every cell face the surface crosses: on
//! that face the projection depends only on the 4 cubes around the lattice edge through the
//! face's centre. Where those form a flat edge the projection is orthogonal onto it; where
//! they form a convex or concave corner it is central from the centre of the lone cube (a
//! corner of the cell face). Flat, crease and corner cells have a single centre (plane at
//! infinity, cube edge line, cube centre) that obeys this rule on all their faces; the
//! saddle blends the face rules (see [`blend_project`]).

use crate::config::{quarters, Class};
use crate::polycube::Polycube;
use glam::{IVec3, Vec2, Vec3};
use std::sync::OnceLock;

/// How one quarter facelet of a canonical configuration is unrolled: patch coordinates
/// (in tiles) are `origin + (u·q, v·q)` for a point `q` on the quarter.
#[derive(Clone, Copy, Debug)]
pub struct QuarterMap {
    /// Normal axis of the quarter's plane.
    pub axis: usize,
    /// Direction from the vertex to the quarter's centre, doubled (0 on `axis`, ±1 else).
    pub quadrant: IVec3,
    /// 3D direction of the patch's u axis on this quarter.
    pub u: Vec3,
    /// 3D direction of the patch's v axis on this quarter.
    pub v: Vec3,
    /// Patch coordinates of the vertex as seen from this quarter.
    pub origin: Vec2,
}

const fn qm(axis: usize, quadrant: [i32; 3], u: [f32; 3], v: [f32; 3], o: [f32; 2]) -> QuarterMap {
    QuarterMap {
        axis,
        quadrant: IVec3::new(quadrant[0], quadrant[1], quadrant[2]),
        u: Vec3::new(u[0], u[1], u[2]),
        v: Vec3::new(v[0], v[1], v[2]),
        origin: Vec2::new(o[0], o[1]),
    }
}

const X: [f32; 3] = [1.0, 0.0, 0.0];
const Y: [f32; 3] = [0.0, 1.0, 0.0];
const NEG_Z: [f32; 3] = [0.0, 0.0, -1.0];
const NEG_X: [f32; 3] = [-1.0, 0.0, 0.0];
const C: [f32; 2] = [0.5, 0.5];
const T1: [f32; 2] = [1.5, 0.5];

// Flat: the square around the vertex as one tile.
const FLAT: [QuarterMap; 4] =
    [qm(2, [-1, -1, 0], X, Y, C), qm(2, [1, -1, 0], X, Y, C), qm(2, [-1, 1, 0], X, Y, C), qm(2, [1, 1, 0], X, Y, C)];
// Crease: floor z = 0 (y < 0) and wall y = 0 (z < 0) unfolded about the x axis into one tile.
const CREASE: [QuarterMap; 4] = [
    qm(2, [-1, -1, 0], X, Y, C),
    qm(2, [1, -1, 0], X, Y, C),
    qm(1, [-1, 0, -1], X, NEG_Z, C),
    qm(1, [1, 0, -1], X, NEG_Z, C),
];
// Corner: three quarters unfolded around the vertex (270°), the fourth quadrant unused.
const CORNER: [QuarterMap; 3] =
    [qm(2, [-1, -1, 0], X, Y, C), qm(1, [-1, 0, -1], X, NEG_Z, C), qm(0, [0, -1, -1], NEG_Z, Y, C)];
// Saddle (450°): the tear a 450° cone needs is put next to unused quadrants, never between
// two used ones (bilinear filtering would mix unrelated texels): tile 0 holds the floor L
// (270°, like a corner), tile 1 the two walls unfolded about their shared edge (-z ray).
const SADDLE: [QuarterMap; 5] = [
    qm(2, [-1, -1, 0], X, Y, C),
    qm(2, [1, -1, 0], X, Y, C),
    qm(2, [-1, 1, 0], X, Y, C),
    qm(1, [1, 0, -1], NEG_Z, NEG_X, T1),
    qm(0, [0, 1, -1], NEG_Z, Y, T1),
];

/// The unrolling of each quarter facelet of a canonical configuration.
pub fn quarter_maps(class: Class) -> &'static [QuarterMap] {
    static SIX: OnceLock<[Vec<QuarterMap>; 3]> = OnceLock::new();
    let six = || {
        SIX.get_or_init(|| [Class::Tripod, Class::TwistRight, Class::TwistLeft].map(|c| unroll_six(c.canonical_mask())))
    };
    match class {
        Class::Flat => &FLAT,
        Class::Crease => &CREASE,
        Class::Corner => &CORNER,
        Class::Saddle => &SADDLE,
        Class::Tripod => &six()[0],
        Class::TwistRight => &six()[1],
        Class::TwistLeft => &six()[2],
    }
}

/// Unrolls a 6-quarter (540°) configuration into two tiles of three consecutive quarters
/// each (270°, like a corner), so both tears lie next to the tiles' unused quadrants.
/// Walking around the vertex counter-clockwise seen from outside, each tile maps its four
/// rays to +u, +v, −u, −v in turn.
fn unroll_six(mask: u8) -> Vec<QuarterMap> {
    let qs = quarters(mask);
    // Per quarter: its two rays ordered so that r1 × r2 is the outward normal.
    let rays: Vec<(IVec3, IVec3)> = qs
        .iter()
        .map(|q| {
            let (b, c) = ((q.axis + 1) % 3, (q.axis + 2) % 3);
            let (mut r1, mut r2) = (IVec3::ZERO, IVec3::ZERO);
            r1[b] = q.quadrant[b];
            r2[c] = q.quadrant[c];
            let mut neg = q.quadrant;
            neg[q.axis] = -1;
            let mut n = IVec3::ZERO;
            n[q.axis] = if mask >> crate::rotation::octant_of(neg) & 1 == 1 { 1 } else { -1 };
            if r1.cross(r2) == n {
                (r1, r2)
            } else {
                (r2, r1)
            }
        })
        .collect();
    let mut cycle = vec![0usize];
    while cycle.len() < qs.len() {
        let last = rays[*cycle.last().unwrap_or(&0)].1;
        match (0..qs.len()).find(|&j| rays[j].0 == last && !cycle.contains(&j)) {
            Some(j) => cycle.push(j),
            None => break,
        }
    }
    let images = [Vec2::X, Vec2::Y, Vec2::NEG_X, Vec2::NEG_Y];
    let mut out = Vec::new();
    for (k, &qi) in cycle.iter().enumerate() {
        let (tile, j) = (k / 3, k % 3);
        let (r1, r2) = rays[qi];
        let (i1, i2) = (images[j], images[j + 1]);
        let (r1, r2) = (r1.as_vec3(), r2.as_vec3());
        out.push(QuarterMap {
            axis: qs[qi].axis,
            quadrant: qs[qi].quadrant,
            u: r1 * i1.x + r2 * i2.x,
            v: r1 * i1.y + r2 * i2.y,
            origin: Vec2::new(tile as f32 + 0.5, 0.5),
        });
    }
    out
}

impl QuarterMap {
    /// L∞ distance of `q` (its two in-plane coordinates) from this quarter's square.
    fn distance(&self, q: Vec3) -> f32 {
        (0..3)
            .filter(|&a| a != self.axis)
            .map(|a| {
                let t = q[a] * self.quadrant[a] as f32;
                (-t).max(t - 0.5).max(0.0)
            })
            .fold(0.0, f32::max)
    }

    /// Patch coordinates of a point on the quarter.
    pub fn unroll(&self, q: Vec3) -> Vec2 {
        self.origin + Vec2::new(self.u.dot(q), self.v.dot(q))
    }

    /// Patch coordinates of the quarter's centre.
    pub fn centre_uv(&self) -> Vec2 {
        self.unroll(self.quadrant.as_vec3() * 0.25)
    }

    /// The point on the quarter's plane with patch coordinates `uv`.
    pub fn roll(&self, uv: Vec2) -> Vec3 {
        self.u * (uv.x - self.origin.x) + self.v * (uv.y - self.origin.y)
    }
}

/// The quarter of `class` in plane `axis` nearest to `q`.
fn nearest_quarter(class: Class, axis: usize, q: Vec3) -> Option<usize> {
    quarter_maps(class)
        .iter()
        .enumerate()
        .filter(|(_, m)| m.axis == axis)
        .min_by(|a, b| a.1.distance(q).total_cmp(&b.1.distance(q)))
        .map(|(i, _)| i)
}

/// Index of the largest component (first on ties).
fn argmax(d: Vec3) -> usize {
    if d.x >= d.y && d.x >= d.z {
        0
    } else if d.y >= d.z {
        1
    } else {
        2
    }
}

/// Projects canonical cell coordinates `s` onto the canonical configuration's surface:
/// returns the quarter (index into [`quarter_maps`]) and the surface point.
pub fn canonical_project(class: Class, s: Vec3) -> Option<(usize, Vec3)> {
    const EPS: f32 = 1e-7;
    let (axis, q) = match class {
        // Orthogonal (centre at infinity below the plane).
        Class::Flat => (2, Vec3::new(s.x, s.y, 0.0)),
        // Central from the edge line y = z = -0.5 (the centre line of the two cubes).
        Class::Crease => {
            let d = Vec2::new(s.y + 0.5, s.z + 0.5);
            let m = d.x.max(d.y);
            if m.is_nan() || m <= EPS {
                return None;
            }
            let p = d * (0.5 / m) - Vec2::splat(0.5);
            if d.x >= d.y {
                (1, Vec3::new(s.x, 0.0, p.y))
            } else {
                (2, Vec3::new(s.x, p.x, 0.0))
            }
        }
        // Central from the cube centre (-0.5, -0.5, -0.5): a cube map of that cube.
        Class::Corner => {
            let d = s + Vec3::splat(0.5);
            let a = argmax(d);
            if d[a].is_nan() || d[a] <= EPS {
                return None;
            }
            let mut q = d * (0.5 / d[a]) - Vec3::splat(0.5);
            q[a] = 0.0;
            (a, q)
        }
        Class::Saddle | Class::Tripod | Class::TwistRight | Class::TwistLeft => return blend_project(class, s),
    };
    nearest_quarter(class, axis, q).map(|i| (i, q))
}

/// What a cell face prescribes for the projection on it (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
enum FaceRule {
    /// The surface does not cross this face.
    Free,
    /// Flat edge: project along `dir` (the surface normal there, pointing outside).
    Flat(Vec3),
    /// Corner edge: central from `centre`; `sign` +1 when the lone cube is inside (the
    /// direction `p - centre` then points outside), else -1.
    Central(Vec3, f32),
}

/// The rule for the face `axis = side · 0.5` of a cell with canonical inside mask `mask`.
fn face_rule(mask: u8, axis: usize, side: i32) -> FaceRule {
    let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut inside = Vec::new();
    let mut outside = Vec::new();
    for o in 0..8u8 {
        let s = crate::rotation::octant_sign(o);
        if s[axis] != side {
            continue;
        }
        if mask >> o & 1 == 1 {
            inside.push(s);
        } else {
            outside.push(s);
        }
    }
    match inside.len() {
        2 => {
            // The two inside cubes share their sign on b (or c): the plane b = 0 separates
            // them from the outside ones, and outside lies towards the other sign.
            let (n, s) = if inside[0][b] == inside[1][b] { (b, inside[0][b]) } else { (c, inside[0][c]) };
            let mut dir = Vec3::ZERO;
            dir[n] = -s as f32;
            FaceRule::Flat(dir)
        }
        1 | 3 => {
            let (lone, sign) = if inside.len() == 1 { (inside[0], 1.0) } else { (outside[0], -1.0) };
            let mut centre = lone.as_vec3() * 0.5;
            centre[axis] = side as f32 * 0.5;
            FaceRule::Central(centre, sign)
        }
        _ => FaceRule::Free,
    }
}

/// The face rule of `face_rule` as a shader table entry: `xyz` = direction (`w` = 1) or
/// centre (`w` = 2: direction `s − centre`; `w` = 3: `centre − s`); `w` = 0: free.
pub(crate) fn face_rule_vec4(mask: u8, axis: usize, side: i32) -> [f32; 4] {
    match face_rule(mask, axis, side) {
        FaceRule::Free => [0.0; 4],
        FaceRule::Flat(d) => [d.x, d.y, d.z, 1.0],
        FaceRule::Central(c, sign) => [c.x, c.y, c.z, if sign > 0.0 { 2.0 } else { 3.0 }],
    }
}

/// Projection that blends the face rules of all faces the surface crosses (weights
/// `1/distance²`, so each face gets exactly its own rule) into a direction field, then
/// casts the line through `s` along it onto the quarters, taking the nearest hit. Used for
/// the saddle, whose faces prescribe centres that no single point or line satisfies.
pub fn blend_project(class: Class, s: Vec3) -> Option<(usize, Vec3)> {
    let mask = class.canonical_mask();
    let mut dir = Vec3::ZERO;
    let mut on_face = false;
    let mut face_dir = Vec3::ZERO;
    for axis in 0..3 {
        for side in [-1, 1] {
            let d = match face_rule(mask, axis, side) {
                FaceRule::Free => continue,
                FaceRule::Flat(d) => d,
                FaceRule::Central(centre, sign) => (s - centre) * sign,
            };
            let len = d.length();
            if len.is_nan() || len <= 1e-9 {
                continue;
            }
            let delta = (0.5 - side as f32 * s[axis]).max(0.0);
            if delta < 1e-6 {
                on_face = true;
                face_dir += d / len;
            } else {
                dir += d / (len * delta * delta);
            }
        }
    }
    if on_face {
        dir = face_dir;
    }
    let mut best: Option<(f32, usize, Vec3)> = None;
    for (i, m) in quarter_maps(class).iter().enumerate() {
        if dir[m.axis].abs() < 1e-9 {
            if s[m.axis].abs() < 1e-7 && m.distance(s) < 1e-6 {
                best = Some((0.0, i, s.with_axis(m.axis, 0.0)));
            }
            continue;
        }
        let t = -s[m.axis] / dir[m.axis];
        let h = (s + dir * t).with_axis(m.axis, 0.0);
        if m.distance(h) < 1e-5 && !matches!(best, Some((bt, _, _)) if bt.abs() <= t.abs()) {
            best = Some((t, i, h));
        }
    }
    best.map(|(_, i, h)| (i, h))
}

trait WithAxis {
    fn with_axis(self, a: usize, v: f32) -> Self;
}

impl WithAxis for Vec3 {
    fn with_axis(mut self, a: usize, v: f32) -> Vec3 {
        self[a] = v;
        self
    }
}

/// Canonical surface point of patch coordinates `uv` (tiles), if `uv` lies on a quarter.
pub fn canonical_roll(class: Class, uv: Vec2) -> Option<(usize, Vec3)> {
    quarter_maps(class).iter().enumerate().find_map(|(i, m)| {
        let d = (uv - m.centre_uv()).abs();
        (d.x <= 0.25 + 1e-5 && d.y <= 0.25 + 1e-5).then(|| (i, m.roll(uv)))
    })
}

/// A point of a cell's patch: the cell (its lattice vertex) and patch coordinates in tiles
/// (`u` in `[0, tiles]`, `v` in `[0, 1]`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PatchPoint {
    /// The cell, `floor(tc)`.
    pub cell: IVec3,
    /// Patch coordinates in tiles.
    pub uv: Vec2,
}

/// Result of the look-up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Where in the cell's patch the point lands.
    pub patch: PatchPoint,
    /// The projected point on the polycube surface, in texture space.
    pub surface: Vec3,
    /// Distance from the input to `surface`.
    pub distance: f32,
}

/// Centre of cell `c` in texture space (the lattice vertex).
pub fn cell_centre(c: IVec3) -> Vec3 {
    c.as_vec3() + Vec3::splat(0.5)
}

impl Polycube {
    /// The look-up: projects texture coordinate `tc` onto the polycube surface in its cell
    /// `floor(tc)`. `None` when that cell has no surface or an unsupported configuration.
    pub fn project(&self, tc: Vec3) -> Option<Hit> {
        self.project_in_cell(tc.floor().as_ivec3(), tc)
    }

    /// The look-up with the projection of cell `cell` applied to `tc` (which may lie
    /// outside that cell; used for gutters and for fitting far vertices).
    pub fn project_in_cell(&self, cell: IVec3, tc: Vec3) -> Option<Hit> {
        if !tc.is_finite() {
            return None;
        }
        let cfg = self.vertex_config(cell)?;
        let centre = cell_centre(cell);
        let s = cfg.rotation.inverse().apply(tc - centre);
        let (i, q) = canonical_project(cfg.class, s)?;
        let map = &quarter_maps(cfg.class)[i];
        // From outside the cell the central projection can land beyond the quarter, on the
        // plane's continuation, which need not be surface.
        if map.distance(q) > 1e-4 {
            return None;
        }
        let uv = map.unroll(q);
        let surface = cfg.rotation.apply(q) + centre;
        Some(Hit { patch: PatchPoint { cell, uv }, surface, distance: surface.distance(tc) })
    }

    /// The surface point (texture space) of a patch point, `None` off the patch's quarters.
    pub fn unproject(&self, p: PatchPoint) -> Option<Vec3> {
        if !p.uv.is_finite() {
            return None;
        }
        let cfg = self.vertex_config(p.cell)?;
        let (_, q) = canonical_roll(cfg.class, p.uv)?;
        Some(cfg.rotation.apply(q) + cell_centre(p.cell))
    }
}

#[cfg(test)]
pub(crate) mod tests;
