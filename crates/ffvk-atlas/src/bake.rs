//! Baking a signal on the mesh into an atlas texture: each chart triangle is rasterised in
//! texture space, the signal is evaluated at the 3D point interpolated at every covered
//! texel centre, and the charts are dilated into the gutter (as a baker should: bilinear
//! filtering and the protected mip levels then never read the background). Plus the
//! bilinear sample of such a texture, for resampling it into another representation.

use crate::raster;
use crate::Atlas;

/// An atlas texture: `size`² texels, row-major, row 0 at v = 0.
#[derive(Clone, Debug)]
pub struct Baked {
    /// Edge in texels.
    pub size: u32,
    /// Texel values.
    pub texels: Vec<[f32; 4]>,
    /// Texels inside a chart triangle (the sampled ones, before dilation).
    pub covered: usize,
}

impl Baked {
    /// Sampled ÷ allocated texels.
    pub fn texel_use(&self) -> f64 {
        self.covered as f64 / (self.size as f64 * self.size as f64)
    }

    /// Bilinear sample at normalized `uv` (texel centres at `(i + 0.5) / size`, clamped at
    /// the edges), as GL's LINEAR filter on level 0.
    pub fn bilinear(&self, uv: [f64; 2]) -> [f32; 4] {
        let n = self.size as i64;
        let (x, y) = (uv[0] * n as f64 - 0.5, uv[1] * n as f64 - 0.5);
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = ((x - x0) as f32, (y - y0) as f32);
        let at = |i: i64, j: i64| self.texels[(j.clamp(0, n - 1) * n + i.clamp(0, n - 1)) as usize];
        let (i, j) = (x0 as i64, y0 as i64);
        let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1));
        std::array::from_fn(|k| (a[k] * (1.0 - fx) + b[k] * fx) * (1.0 - fy) + (c[k] * (1.0 - fx) + d[k] * fx) * fy)
    }
}

/// Bakes `f` (a function of the 3D point) into `atlas` over `positions` / `triangles`
/// (the mesh the atlas was made for, triangle order as `atlas.corner_uv`), `size`² texels,
/// dilated `padding` texels into the gutter; other texels get `background`.
pub fn bake(
    atlas: &Atlas,
    positions: &[[f64; 3]],
    triangles: &[[u32; 3]],
    size: u32,
    padding: u32,
    f: impl Fn([f64; 3]) -> [f32; 4],
    background: [f32; 4],
) -> Baked {
    let n = size as usize;
    // Labels index `values` (+1; 0 = empty), so the label dilation fills the gutter.
    let mut label = vec![0u32; n * n];
    let mut values: Vec<[f32; 4]> = Vec::new();
    let corner = |t: &[u32; 3], k: usize| positions.get(t[k] as usize).copied();
    for ((t, uv), &chart) in triangles.iter().zip(&atlas.corner_uv).zip(&atlas.face_chart) {
        let (Some(a), Some(b), Some(c)) = (corner(t, 0), corner(t, 1), corner(t, 2)) else { continue };
        if chart == u32::MAX {
            continue; // degenerate: collapsed onto a point, covers nothing
        }
        let p = uv.map(|q| [q[0] * n as f64, q[1] * n as f64]);
        let point = |w: [f64; 3]| std::array::from_fn(|d| a[d] * w[0] + b[d] * w[1] + c[d] * w[2]);
        let e = |a: [f64; 2], b: [f64; 2], q: [f64; 2]| (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
        let area = e(p[0], p[1], p[2]);
        // Barycentrics of texel (x, y)'s centre, clamped into the triangle: a texel the
        // triangle only partly covers (its centre outside) gets the value of a nearby point
        // of the triangle, not of its centroid — bilinear filtering at the chart's border
        // reads these texels.
        let weights = |x: i64, y: i64| -> [f64; 3] {
            if area == 0.0 {
                return [1.0 / 3.0; 3];
            }
            let q = [x as f64 + 0.5, y as f64 + 0.5];
            let w = [e(p[1], p[2], q) / area, e(p[2], p[0], q) / area, e(p[0], p[1], q) / area].map(|v| v.max(0.0));
            let sum = w[0] + w[1] + w[2];
            if sum > 0.0 {
                w.map(|v| v / sum)
            } else {
                [1.0 / 3.0; 3]
            }
        };
        // Conservative coverage first, so slivers whose footprint holds no texel centre
        // leave no holes; a texel keeps the first triangle that covers it until one holds
        // its centre.
        raster::conservative_rows(p, n as i64, n as i64, |y, x0, x1| {
            for x in x0..=x1 {
                if label[y as usize * n + x as usize] == 0 {
                    values.push(f(point(weights(x, y))));
                    label[y as usize * n + x as usize] = values.len() as u32;
                }
            }
        });
        if area == 0.0 {
            continue;
        }
        raster::centres(p, n as i64, n as i64, |x, y| {
            values.push(f(point(weights(x, y))));
            label[y as usize * n + x as usize] = values.len() as u32;
        });
    }
    let covered = label.iter().filter(|&&l| l != 0).count();
    raster::dilate(&mut label, n, n, padding);
    let texels = label.iter().map(|&l| if l == 0 { background } else { values[l as usize - 1] }).collect();
    Baked { size, texels, covered }
}
