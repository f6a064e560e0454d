//! Static environments on the CPU: the six faces of a cube map (loaded from a folder or
//! painted procedurally) and the sphere map made from them.
//!
//! Face images are kept in *upload order*: row 0 is the row glTexImage2D receives first
//! (t = 0). For cube maps that is the conventional top row of posx.png & co., because the
//! cube-map face table (GL 2.1 §3.8.6) runs t *down* the side faces (tc = −r_y on ±X, ±Z).

use std::path::Path;

use glam::{Mat3, Vec3};
use image::RgbImage;

use crate::error::DemoError;

/// File names of the faces in GL order (+X, −X, +Y, −Y, +Z, −Z).
pub const FACE_FILES: [&str; 6] = ["posx.png", "negx.png", "posy.png", "negy.png", "posz.png", "negz.png"];

/// Six square RGB faces in GL order, each in upload order.
#[derive(Clone, Debug)]
pub struct CubeImages {
    /// Edge length.
    pub size: u32,
    /// +X, −X, +Y, −Y, +Z, −Z.
    pub faces: [RgbImage; 6],
}

/// The direction through texel centre (s, t) ∈ [0,1]² of face `face` (GL order): the
/// inverse of the face-selection table (one implementation, shared with the polycube
/// comparison's cube-map bake).
pub use ffvk_polycube::central::cube_direction as face_dir;

/// GL's face selection: (face, s, t) for a direction.
pub fn dir_to_face(d: Vec3) -> (usize, f32, f32) {
    let a = d.abs();
    let (face, sc, tc, ma) = if a.x >= a.y && a.x >= a.z {
        if d.x >= 0.0 {
            (0, -d.z, -d.y, a.x)
        } else {
            (1, d.z, -d.y, a.x)
        }
    } else if a.y >= a.z {
        if d.y >= 0.0 {
            (2, d.x, d.z, a.y)
        } else {
            (3, d.x, -d.z, a.y)
        }
    } else if d.z >= 0.0 {
        (4, d.x, -d.y, a.z)
    } else {
        (5, -d.x, -d.y, a.z)
    };
    let ma = ma.max(1e-12);
    (face, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0))
}

/// The built-in environment: sky gradient with a sun, a checkered ground, and a coloured
/// marker on each horizontal axis (+X red, −X cyan, +Z blue, −Z yellow) so orientation
/// mistakes are visible at a glance.
pub fn env_color(d: Vec3) -> [u8; 3] {
    let d = d.normalize_or(Vec3::Y);
    let markers = [
        (Vec3::X, [220, 40, 40]),
        (Vec3::NEG_X, [40, 210, 210]),
        (Vec3::Z, [40, 60, 230]),
        (Vec3::NEG_Z, [230, 210, 40]),
    ];
    for (axis, c) in markers {
        if d.dot(axis) > 0.995 {
            return c;
        }
    }
    let sun = Vec3::new(0.4, 0.6, -0.7).normalize();
    if d.dot(sun) > 0.995 {
        return [255, 250, 220];
    }
    let mix = |a: [f32; 3], b: [f32; 3], k: f32| -> [u8; 3] {
        let k = k.clamp(0.0, 1.0);
        [0, 1, 2].map(|i| ((a[i] + (b[i] - a[i]) * k) * 255.0).round() as u8)
    };
    if d.y >= 0.0 {
        mix([0.78, 0.86, 0.98], [0.12, 0.3, 0.75], d.y.powf(0.6))
    } else {
        // Ground plane y = −1: checker of unit tiles, fading into haze at the horizon.
        let p = d * (-1.0 / d.y.min(-1e-4));
        let odd = ((p.x.floor() as i64 + p.z.floor() as i64) & 1) == 1;
        let tile = if odd { [0.35, 0.5, 0.3] } else { [0.6, 0.62, 0.55] };
        mix([0.7, 0.75, 0.8], tile, (-d.y * 4.0).min(1.0))
    }
}

impl CubeImages {
    /// Paints the built-in environment at `size`×`size` per face.
    pub fn procedural(size: u32) -> Self {
        let faces = [0, 1, 2, 3, 4, 5].map(|f| {
            RgbImage::from_fn(size, size, |x, y| {
                let (s, t) = ((x as f32 + 0.5) / size as f32, (y as f32 + 0.5) / size as f32);
                image::Rgb(env_color(face_dir(f, s, t)))
            })
        });
        Self { size, faces }
    }

    /// Loads posx.png … negz.png from `dir`; all must be square and of one size.
    pub fn load(dir: &Path) -> Result<Self, DemoError> {
        let mut faces = Vec::with_capacity(6);
        for name in FACE_FILES {
            let path = dir.join(name);
            let img = image::open(&path)
                .map_err(|e| DemoError::new(format!("--cubemap: cannot read {}: {e}", path.display())))?
                .to_rgb8();
            if img.width() != img.height() || img.width() == 0 {
                return Err(DemoError::new(format!(
                    "--cubemap: {} is {}x{}, faces must be square",
                    path.display(),
                    img.width(),
                    img.height()
                )));
            }
            if let Some(first) = faces.first().map(|f: &RgbImage| f.width()) {
                if img.width() != first {
                    return Err(DemoError::new(format!(
                        "--cubemap: {} is {} wide, {} was {first}",
                        path.display(),
                        img.width(),
                        FACE_FILES[0]
                    )));
                }
            }
            faces.push(img);
        }
        let size = faces[0].width();
        let faces: [RgbImage; 6] = faces.try_into().map_err(|_| DemoError::new("--cubemap: six faces expected"))?;
        Ok(Self { size, faces })
    }

    /// Nearest-texel look-up in direction `d`.
    pub fn sample(&self, d: Vec3) -> [u8; 3] {
        let (f, s, t) = dir_to_face(d);
        let n = self.size;
        let x = ((s * n as f32) as u32).min(n - 1);
        let y = ((t * n as f32) as u32).min(n - 1);
        self.faces[f].get_pixel(x, y).0
    }

    /// A `size`×`size` sphere map (upload order: row 0 is t = 0) of this environment seen
    /// with the eye-to-world rotation `eye_to_world`: texel (s, t) holds the direction
    /// GL_SPHERE_MAP maps there, r = (2n_z x, 2n_z y, 2n_z² − 1) for the mirror-ball normal
    /// n = (x, y, n_z), x = 2s − 1, y = 2t − 1. Outside the disc the rim colour repeats.
    pub fn sphere_map(&self, size: u32, eye_to_world: Mat3) -> RgbImage {
        RgbImage::from_fn(size, size, |i, j| {
            let x = 2.0 * (i as f32 + 0.5) / size as f32 - 1.0;
            let y = 2.0 * (j as f32 + 0.5) / size as f32 - 1.0;
            let mut xy = glam::Vec2::new(x, y);
            if xy.length_squared() > 0.999 {
                xy = xy.normalize() * 0.9995;
            }
            let nz = (1.0 - xy.length_squared()).max(0.0).sqrt();
            let r = Vec3::new(2.0 * nz * xy.x, 2.0 * nz * xy.y, 2.0 * nz * nz - 1.0);
            image::Rgb(self.sample(eye_to_world * r))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn face_table_round_trips() {
        for f in 0..6 {
            for (s, t) in [(0.2, 0.3), (0.5, 0.5), (0.9, 0.1)] {
                let (g, s2, t2) = dir_to_face(face_dir(f, s, t));
                assert_eq!(g, f);
                assert!((s - s2).abs() < 1e-5 && (t - t2).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn procedural_markers_sit_on_their_faces() {
        let c = CubeImages::procedural(32);
        assert_eq!(c.sample(Vec3::X), [220, 40, 40]);
        assert_eq!(c.sample(Vec3::NEG_Z), [230, 210, 40]);
        // Top row of +X (upload row 0) looks up at the sky, the last row down at the ground.
        let top = c.faces[0].get_pixel(16, 0).0;
        let bottom = c.faces[0].get_pixel(16, 31).0;
        assert!(top[2] > top[0] && bottom[2] <= bottom[1], "{top:?} {bottom:?}");
    }

    #[test]
    fn sphere_map_centre_reflects_back_at_viewer() {
        // Identity eye-to-world: the centre's normal faces the eye, r = +Z (behind the viewer).
        let c = CubeImages::procedural(32);
        let m = c.sphere_map(64, Mat3::IDENTITY);
        assert_eq!(m.get_pixel(32, 32).0, c.sample(Vec3::Z));
    }

    #[test]
    fn bad_cubemap_dir_is_a_clear_error() {
        let e = CubeImages::load(Path::new("/nonexistent/cm")).unwrap_err();
        assert!(e.to_string().contains("posx.png"), "{e}");
    }
}
