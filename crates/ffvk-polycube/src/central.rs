//! The single cube map of the comparisons (docs/POLYCUBE.md): every vertex's texture
//! coordinate is its position minus the centroid, so a fragment's cube-map direction is
//! the direction of its surface point seen from the centroid. Baking inverts that: each
//! cube texel's direction is cast from the centroid and the texel takes the mesh's value
//! where the ray leaves the mesh (its farthest hit). On star-shaped meshes that is the one
//! point of that direction; elsewhere several surface points share a direction (the
//! folds) and all but the outermost show the wrong value.

use glam::Vec3;

/// The direction (not normalized) of cube face `face` (GL order +X, −X, +Y, −Y, +Z, −Z) at
/// face coordinates `s, t` in [0, 1] (the GL cube-map selection table, inverted).
pub fn cube_direction(face: usize, s: f32, t: f32) -> Vec3 {
    let (sc, tc) = (2.0 * s - 1.0, 2.0 * t - 1.0);
    match face {
        0 => Vec3::new(1.0, -tc, -sc),
        1 => Vec3::new(-1.0, -tc, sc),
        2 => Vec3::new(sc, 1.0, tc),
        3 => Vec3::new(sc, -1.0, -tc),
        4 => Vec3::new(sc, -tc, 1.0),
        _ => Vec3::new(-sc, -tc, -1.0),
    }
}

/// Ray–triangle intersection (Möller–Trumbore, both sides): the ray parameter `t > 0` and
/// the barycentrics of corners 1 and 2.
pub fn ray_triangle(origin: Vec3, dir: Vec3, tri: [Vec3; 3]) -> Option<(f32, f32, f32)> {
    let (e1, e2) = (tri[1] - tri[0], tri[2] - tri[0]);
    let p = dir.cross(e2);
    let det = e1.dot(p);
    if det.abs() < 1e-12 {
        return None;
    }
    let s = origin - tri[0];
    let u = s.dot(p) / det;
    if !(0.0..=1.0).contains(&u) {
        return None;
    }
    let q = s.cross(e1);
    let v = dir.dot(q) / det;
    if v < 0.0 || u + v > 1.0 {
        return None;
    }
    let t = e2.dot(q) / det;
    (t > 0.0).then_some((t, u, v))
}

/// The area-weighted centroid of a closed mesh's surface.
pub fn surface_centroid(positions: &[Vec3], triangles: &[[u32; 3]]) -> Vec3 {
    let (mut acc, mut area) = (Vec3::ZERO, 0.0);
    for t in triangles {
        let [a, b, c] = t.map(|v| positions[v as usize]);
        let w = (b - a).cross(c - a).length();
        acc += (a + b + c) / 3.0 * w;
        area += w;
    }
    if area > 0.0 {
        acc / area
    } else {
        Vec3::ZERO
    }
}

/// A cube map baked by central projection: six `size`² faces (row-major, row 0 at t = 0),
/// and the texels whose ray hit the mesh (the sampled ones; a centroid outside the solid,
/// e.g. in a torus's hole, leaves whole cones of directions without surface).
#[derive(Clone, Debug)]
pub struct CentralCube {
    /// Face edge in texels.
    pub size: u32,
    /// The six faces.
    pub faces: [Vec<[f32; 4]>; 6],
    /// Texels whose direction meets the mesh.
    pub hit_texels: usize,
}

impl CentralCube {
    /// Sampled ÷ allocated texels.
    pub fn texel_use(&self) -> f64 {
        self.hit_texels as f64 / (6 * self.size * self.size) as f64
    }
}

/// Bakes `value(triangle, barycentrics)` at each texel direction's farthest mesh hit from
/// `centre`; texels whose ray misses get `background`.
pub fn bake_cube(
    positions: &[Vec3],
    triangles: &[[u32; 3]],
    centre: Vec3,
    size: u32,
    value: impl Fn(usize, Vec3) -> [f32; 4],
    background: [f32; 4],
) -> CentralCube {
    // Each triangle's angular cone seen from the centre, so a ray tests only the
    // triangles whose cone it lies in.
    let cones: Vec<(Vec3, f32)> = triangles
        .iter()
        .map(|t| {
            let d = t.map(|v| (positions[v as usize] - centre).normalize_or_zero());
            let axis = (d[0] + d[1] + d[2]).normalize_or_zero();
            let cos = d.iter().map(|x| x.dot(axis)).fold(1.0f32, f32::min);
            // Slightly wider than the corners' cone: a triangle near the centre bulges
            // beyond it, and the corner directions alone can miss edge hits by rounding.
            (axis, if axis == Vec3::ZERO { -1.0 } else { (cos - 1e-3).max(-1.0) })
        })
        .collect();
    let mut hit_texels = 0;
    let faces = std::array::from_fn(|face| {
        let mut img = Vec::with_capacity((size * size) as usize);
        for y in 0..size {
            for x in 0..size {
                let dir =
                    cube_direction(face, (x as f32 + 0.5) / size as f32, (y as f32 + 0.5) / size as f32).normalize();
                let mut best: Option<(f32, usize, Vec3)> = None;
                for (i, t) in triangles.iter().enumerate() {
                    let (axis, cos) = cones[i];
                    if dir.dot(axis) < cos {
                        continue;
                    }
                    let tri = t.map(|v| positions[v as usize]);
                    if let Some((d, u, v)) = ray_triangle(centre, dir, tri) {
                        if best.is_none_or(|(b, _, _)| d > b) {
                            best = Some((d, i, Vec3::new(1.0 - u - v, u, v)));
                        }
                    }
                }
                img.push(match best {
                    Some((_, i, b)) => {
                        hit_texels += 1;
                        value(i, b)
                    }
                    None => background,
                });
            }
        }
        img
    });
    CentralCube { size, faces, hit_texels }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_directions_follow_the_gl_selection_table() {
        // The major axis of each face, and s growing along the table's sc.
        for face in 0..6 {
            let d = cube_direction(face, 0.5, 0.5);
            let axis = face / 2;
            assert_eq!(d[axis], if face % 2 == 0 { 1.0 } else { -1.0 });
        }
        assert_eq!(cube_direction(0, 1.0, 0.5), Vec3::new(1.0, 0.0, -1.0));
        assert_eq!(cube_direction(4, 0.5, 1.0), Vec3::new(0.0, -1.0, 1.0));
    }

    #[test]
    fn a_sphere_seen_from_its_centre_fills_the_cube() {
        let m = crate::shapes::sphere(1.0, 8, 16);
        let c = surface_centroid(&m.positions, &m.triangles);
        assert!(c.length() < 1e-4, "centroid {c}");
        let pos = |t: usize, b: Vec3| {
            let [p, q, r] = m.triangles[t].map(|v| m.positions[v as usize]);
            p * b.x + q * b.y + r * b.z
        };
        let cube = bake_cube(&m.positions, &m.triangles, c, 8, |t, b| pos(t, b).extend(1.0).to_array(), [0.0; 4]);
        assert_eq!(cube.hit_texels, 6 * 64);
        for (face, img) in cube.faces.iter().enumerate() {
            for (i, v) in img.iter().enumerate() {
                let (x, y) = ((i % 8) as f32 + 0.5, (i / 8) as f32 + 0.5);
                let dir = cube_direction(face, x / 8.0, y / 8.0).normalize();
                let p = Vec3::new(v[0], v[1], v[2]);
                assert!(p.normalize().dot(dir) > 0.9999 && p.length() > 0.9, "face {face} texel {i}: {p}");
            }
        }
    }

    #[test]
    fn a_torus_seen_from_its_hole_misses_the_poles() {
        let m = crate::shapes::torus(1.0, 0.4, 24, 12);
        let c = surface_centroid(&m.positions, &m.triangles);
        let cube = bake_cube(&m.positions, &m.triangles, c, 8, |_, _| [1.0; 4], [0.0; 4]);
        assert!(cube.texel_use() > 0.3 && cube.texel_use() < 0.8, "{}", cube.texel_use());
    }
}
