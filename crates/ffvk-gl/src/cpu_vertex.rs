//! Fixed-function vertex processing on the CPU, for selection and feedback and for
//! glRasterPos: the same formulas as `glsl/ff.vert` (eye and clip position, GL 2.1 §2.14.1
//! lighting, texgen and the texture matrices), evaluated per vertex of a diverted primitive
//! (unit 0's coordinates) or for the raster position (every unit's, `raster_values`).

use glam::{Mat3, Mat4, Vec3, Vec4};

use crate::cmd::Vertex;
use crate::context::{Backend, GlContext};
use crate::enums::{ColorMaterialMode, Face, TexGenMode};
use crate::state::{Lighting, Material, TexUnit, UNITS};

/// A vertex after the vertex stage: what clipping and the feedback tokens need.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct CpuVertex {
    /// Clip coordinates.
    pub clip: Vec4,
    /// Eye coordinates (user clip planes are in eye space).
    pub eye: Vec4,
    /// Front colour (lit when lighting is on, clamped).
    pub front: Vec4,
    /// Back colour (two-sided lighting; the front colour otherwise).
    pub back: Vec4,
    /// Unit 0's texture coordinates after texgen and the texture matrix.
    pub tex: Vec4,
}

impl CpuVertex {
    /// Linear interpolation of every value (`t` = 0 gives `self`), as clipping does.
    pub(crate) fn lerp(&self, o: &Self, t: f32) -> Self {
        Self {
            clip: self.clip.lerp(o.clip, t),
            eye: self.eye.lerp(o.eye, t),
            front: self.front.lerp(o.front, t),
            back: self.back.lerp(o.back, t),
            tex: self.tex.lerp(o.tex, t),
        }
    }
}

/// The matrices and derived factors shared by every vertex of a primitive.
pub(crate) struct VertexStage<'a> {
    mv: Mat4,
    proj: Mat4,
    normal: Mat3,
    rescale: Option<f32>,
    normalize: bool,
    lighting: &'a Lighting,
    unit: &'a TexUnit,
    texmat: Mat4,
}

impl<'a> VertexStage<'a> {
    /// The stage of `ctx`'s current state.
    pub(crate) fn new<B: Backend>(ctx: &'a GlContext<B>) -> Self {
        let mv = ctx.transform.modelview.top();
        let inv = mv.inverse();
        let row = Vec3::new(inv.x_axis.z, inv.y_axis.z, inv.z_axis.z);
        let l = &ctx.lighting;
        Self {
            mv,
            proj: ctx.transform.projection.top(),
            normal: Mat3::from_mat4(inv.transpose()),
            rescale: (l.rescale_normal && row.length() > 0.0).then(|| 1.0 / row.length()),
            normalize: l.normalize,
            lighting: l,
            unit: &ctx.textures.units[0],
            texmat: ctx.transform.texture[0].top(),
        }
    }

    /// One vertex through the stage.
    pub(crate) fn run(&self, v: &Vertex) -> CpuVertex {
        let pos = Vec4::from_array(v.position);
        let (eye, n) = self.eye_normal(v);
        let color = Vec4::from_array(v.color);
        let (front, back) = if self.lighting.enabled {
            let mats = &self.lighting.material;
            let front = self.light_side(mats, 0, eye, n, color).0;
            let back = if self.lighting.two_side { self.light_side(mats, 1, eye, -n, color).0 } else { front };
            (front, back)
        } else {
            (color, color)
        };
        let tex = texcoord(self.unit, self.texmat, pos, eye, n, v.tex[0]);
        CpuVertex { clip: self.proj * eye, eye, front, back, tex }
    }

    /// The eye position and the eye normal (normalized or rescaled as GL_NORMALIZE and
    /// GL_RESCALE_NORMAL say) of `v`.
    fn eye_normal(&self, v: &Vertex) -> (Vec4, Vec3) {
        let eye = self.mv * Vec4::from_array(v.position);
        let mut n = self.normal * Vec3::from_array(v.normal);
        if self.normalize {
            n = n.normalize_or_zero();
        } else if let Some(f) = self.rescale {
            n *= f;
        }
        (eye, n)
    }

    /// The lit colours of `v` with the materials `mats` (glMaterial between glBegin and
    /// glEnd, `matdraw.rs`): front primary and secondary, back primary and secondary (the
    /// back pair is the front one without two-sided lighting). The secondary colour is the
    /// specular sum under SEPARATE_SPECULAR_COLOR, zero otherwise (GL 2.1 §2.14.1).
    pub(crate) fn lit(&self, v: &Vertex, mats: &[Material; 2]) -> [(Vec4, Vec3); 2] {
        let (eye, n) = self.eye_normal(v);
        let color = Vec4::from_array(v.color);
        let front = self.light_side(mats, 0, eye, n, color);
        let back = if self.lighting.two_side { self.light_side(mats, 1, eye, -n, color) } else { front };
        [front, back]
    }

    /// The material colour `which` of `side` (0 front, 1 back) of `mats`, or the vertex
    /// colour where GL_COLOR_MATERIAL replaces it.
    fn material(&self, mats: &[Material; 2], side: usize, which: ColorMaterialMode, vcol: Vec4) -> Vec4 {
        let l = self.lighting;
        if l.color_material {
            let face = match l.color_material_face {
                Face::Front => side == 0,
                Face::Back => side == 1,
                Face::FrontAndBack => true,
            };
            let hit = l.color_material_mode == which
                || (l.color_material_mode == ColorMaterialMode::AmbientAndDiffuse
                    && matches!(which, ColorMaterialMode::Ambient | ColorMaterialMode::Diffuse));
            if face && hit {
                return vcol;
            }
        }
        let m = &mats[side];
        match which {
            ColorMaterialMode::Ambient => m.ambient,
            ColorMaterialMode::Diffuse => m.diffuse,
            ColorMaterialMode::Specular => m.specular,
            ColorMaterialMode::Emission | ColorMaterialMode::AmbientAndDiffuse => m.emission,
        }
    }

    /// GL 2.1 equation 2.5 for one side: the primary colour (with the specular term
    /// added, as the primary colour has it unless SEPARATE_SPECULAR_COLOR) and the
    /// secondary colour (the specular sum under SEPARATE_SPECULAR_COLOR, else zero).
    fn light_side(&self, mats: &[Material; 2], side: usize, eye: Vec4, n: Vec3, vcol: Vec4) -> (Vec4, Vec3) {
        let l = self.lighting;
        let ambient = self.material(mats, side, ColorMaterialMode::Ambient, vcol);
        let diffuse = self.material(mats, side, ColorMaterialMode::Diffuse, vcol);
        let specular = self.material(mats, side, ColorMaterialMode::Specular, vcol);
        let shininess = mats[side].shininess;
        let mut secondary = Vec3::ZERO;
        let mut c = self.material(mats, side, ColorMaterialMode::Emission, vcol).truncate()
            + ambient.truncate() * l.model_ambient.truncate();
        let to_eye = if l.local_viewer { -(eye.truncate() / eye.w).normalize_or_zero() } else { Vec3::Z };
        for (light, _) in l.lights.iter().zip(l.light_enabled).filter(|(_, on)| *on) {
            let lp = light.position;
            let (vp, att) = if lp.w != 0.0 {
                let d = lp.truncate() / lp.w - eye.truncate() / eye.w;
                let dist = d.length();
                let [k0, k1, k2] = light.attenuation;
                (d / dist, 1.0 / (k0 + k1 * dist + k2 * dist * dist))
            } else {
                (lp.truncate().normalize_or_zero(), 1.0)
            };
            let spot = if light.spot_cutoff != 180.0 {
                let sd = (-vp).dot(light.spot_direction.normalize_or_zero());
                if sd >= light.spot_cutoff.to_radians().cos() {
                    sd.max(0.0).powf(light.spot_exponent)
                } else {
                    0.0
                }
            } else {
                1.0
            };
            let ndl = n.dot(vp).max(0.0);
            let term =
                ambient.truncate() * light.ambient.truncate() + ndl * diffuse.truncate() * light.diffuse.truncate();
            let mut spec = Vec3::ZERO;
            if ndl > 0.0 {
                let h = (vp + to_eye).normalize_or_zero();
                let ndh = n.dot(h).max(0.0);
                let f = if shininess == 0.0 { 1.0 } else { ndh.powf(shininess) };
                spec = f * specular.truncate() * light.specular.truncate();
            }
            if l.separate_specular {
                c += att * spot * term;
                secondary += att * spot * spec;
            } else {
                c += att * spot * (term + spec);
            }
        }
        (c.clamp(Vec3::ZERO, Vec3::ONE).extend(diffuse.w.clamp(0.0, 1.0)), secondary.clamp(Vec3::ZERO, Vec3::ONE))
    }
}

/// The raster values of glRasterPos at object position `p` (GL 2.1 §2.13: the raster
/// position is processed as a vertex is): the front primary colour, lit when lighting is on
/// (the raster position has no back colour, even with two-sided lighting), the current
/// colour clamped otherwise; and every unit's coordinates through its texgen and texture
/// matrix.
pub(crate) fn raster_values<B: Backend>(ctx: &GlContext<B>, p: Vec4) -> ([f32; 4], [[f32; 4]; UNITS]) {
    let stage = VertexStage::new(ctx);
    let v = ctx.vertex_at(p);
    let (eye, n) = stage.eye_normal(&v);
    let color = if ctx.lighting.enabled {
        stage.light_side(&ctx.lighting.material, 0, eye, n, Vec4::from_array(v.color)).0.to_array()
    } else {
        v.color.map(|c| c.clamp(0.0, 1.0))
    };
    let tex = std::array::from_fn(|i| {
        let texmat = ctx.transform.texture[i].top();
        texcoord(&ctx.textures.units[i], texmat, p, eye, n, v.tex[i]).to_array()
    });
    (color, tex)
}

/// One unit's coordinates: texgen per enabled coordinate, then the texture matrix.
fn texcoord(unit: &TexUnit, texmat: Mat4, pos: Vec4, eye: Vec4, n: Vec3, input: [f32; 4]) -> Vec4 {
    let gens = &unit.texgen;
    let all = gens.iter().all(|g| g.enabled);
    let mut tc = if all { Vec4::W } else { Vec4::from_array(input) };
    let eye_dir = eye.truncate().normalize_or_zero();
    let refl = eye_dir - 2.0 * n * n.dot(eye_dir);
    let m = 2.0 * (refl.x * refl.x + refl.y * refl.y + (refl.z + 1.0) * (refl.z + 1.0)).sqrt();
    for (c, g) in gens.iter().enumerate().filter(|(_, g)| g.enabled) {
        tc[c] = match g.mode {
            TexGenMode::ObjectLinear => g.object_plane.dot(pos),
            TexGenMode::EyeLinear => g.eye_plane.dot(eye),
            TexGenMode::SphereMap => refl[c] / m + 0.5,
            TexGenMode::ReflectionMap => refl[c],
            TexGenMode::NormalMap => n[c],
        };
    }
    texmat * tc
}
