//! The general ("uber") variant of the templates: the same `glsl/` sources compiled with the
//! *covered* key fields defined as reads of the uniform block's `u.uber` words instead of
//! literals, so that one module pair draws every combination of those fields. The renderer
//! draws with it while the specialised pipeline of a new combination compiles on a worker
//! thread (the approach that ended shader stutter in Dolphin).
//!
//! The templates test covered fields with run-time `if`s (a literal makes them constant for
//! the specialised variant, and the driver removes the dead branches); only *structural*
//! fields — those that declare interface variables or samplers — stay `#if`s, and the
//! general variant is compiled once per structure.
//!
//! Covered (read from `u.uber`): texgen modes and texture matrices per unit; lighting on/off,
//! the light mask, positional and spot masks, the specular term, the local viewer, colour
//! material; NORMALIZE/RESCALE_NORMAL; the lowered texture environment, base-format
//! expansion and GL_TEXTURE_SWIZZLE per unit; the alpha test; the fog mode (fog on or off).
//! Structural (one general variant per value): which units sample which target, legacy
//! GL_CLAMP per coordinate, flat shading, points, two-sided lighting and the separate
//! specular colour (they add varyings); the mirror-clamp coordinates per unit; the point
//! kind (aliased/legacy, distance attenuation); point sprite units and their origin; point smoothing (a varying); the
//! enabled user clip planes (gl_ClipDistance); polygon stipple on/off.
//! Not covered (the draw compiles its specialised pipeline synchronously, as without the
//! general variant): layered cube capture, paraboloid capture, the direct dual-paraboloid
//! look-up, GL_COMBINE on any unit, polycube targets, the unlit colour sum (GL_COLOR_SUM) and
//! fog from the fog coordinate — and every key fact added later until it is classified in [`uber_structure`]
//! (its exhaustive destructuring stops compiling when a field is added).

use crate::key::{
    alpha_code, cm_code, cm_faces, env_a_code, env_rgb_code, expand_code, fog_code, fragment_defines, gen_code,
    swizzle_code, vertex_defines, FragmentKey, FragmentUnitKey, LightKey, ShaderKey, VertexKey, VertexUnitKey,
    MAX_UNITS,
};

/// Number of `uvec4` words in `u.uber` (common.glsl).
pub const UBER_WORDS: usize = 5;

/// The values of `u.uber` for one draw.
pub type UberWords = [[u32; 4]; UBER_WORDS];

/// The structure of the general variant that can draw `key`: the key with every covered
/// field reset, so that all keys drawn by one general module pair map to one structure.
/// `None` when the key has a fact the general variant does not interpret.
pub fn uber_structure(key: &ShaderKey) -> Option<ShaderKey> {
    // Exhaustive on purpose: a new key field must be classified here (covered, structural,
    // or not covered) before this compiles.
    let VertexKey {
        units: vs_units,
        light,
        normalize: _,
        rescale_normal: _,
        flat,
        points,
        point_legacy,
        point_atten,
        point_smooth,
        layered,
        paraboloid,
        fog: _,
        clip_planes,
        color_sum,
        fog_coord,
        fog_distance,
    } = key.vs;
    let LightKey {
        enabled: _,
        lights: _,
        two_side,
        local_viewer: _,
        separate_specular,
        color_material: _,
        positional: _,
        spot: _,
        specular: _,
    } = light;
    let FragmentKey {
        units: fs_units,
        alpha_func: _,
        flat: fs_flat,
        two_side_color: _,
        separate_specular_color: _,
        dp_direct,
        fog: _,
        sprite_units,
        sprite_lower_left,
        polygon_stipple,
        point_smooth: fs_point_smooth,
        replicate_red,
    } = key.fs;
    // The unlit colour sum and the fog coordinate add vertex inputs: not covered for now.
    // NV_fog_distance's non-initial modes: not covered for now.
    let fog_distance = fog_distance != ffvk_gl::enums::FogDistanceMode::EyePlaneAbsolute;
    // A replicated output (16-bit LUMINANCE/INTENSITY colour buffers): not covered for now.
    if layered || paraboloid.is_some() || dp_direct || color_sum || fog_coord || fog_distance || replicate_red {
        return None;
    }
    // GL_COMBINE and polycube targets declare their own code paths (crossbar, index samplers):
    // not covered for now.
    if fs_units.iter().any(|u| u.combine.is_some() || u.polycube != 0) {
        return None;
    }
    let mut s = ShaderKey::default();
    for i in 0..MAX_UNITS {
        let VertexUnitKey { enabled, texgen: _, texmat: _ } = vs_units[i];
        let FragmentUnitKey {
            target,
            env_color: _,
            env_alpha: _,
            gl_clamp,
            mirror,
            expand: _,
            combine: _,
            polycube: _,
            swizzle: _,
            shadow,
        } = fs_units[i];
        // ARB_shadow comparisons: not covered for now.
        if shadow != 0 {
            return None;
        }
        s.vs.units[i].enabled = enabled;
        s.fs.units[i].target = target;
        s.fs.units[i].gl_clamp = gl_clamp;
        s.fs.units[i].mirror = mirror;
    }
    s.vs.light.two_side = two_side;
    s.vs.light.separate_specular = separate_specular;
    s.vs.flat = flat;
    s.vs.points = points;
    s.vs.point_legacy = point_legacy;
    s.vs.point_atten = point_atten;
    s.vs.point_smooth = point_smooth;
    s.vs.clip_planes = clip_planes;
    s.fs.sprite_units = sprite_units;
    s.fs.sprite_lower_left = sprite_lower_left;
    s.fs.polygon_stipple = polygon_stipple;
    s.fs.point_smooth = fs_point_smooth;
    s.fs.flat = fs_flat;
    s.fs.two_side_color = two_side;
    s.fs.separate_specular_color = separate_specular;
    Some(s)
}

/// Whether the general variant draws `key` (see [`uber_structure`]).
pub fn uber_covers(key: &ShaderKey) -> bool {
    uber_structure(key).is_some()
}

/// The covered fields of `key`, packed as the general variant's defines read them.
pub fn uber_words(key: &ShaderKey) -> UberWords {
    let mut w = [[0u32; 4]; UBER_WORDS];
    for i in 0..MAX_UNITS {
        let v = &key.vs.units[i];
        let gens = v.texgen.iter().enumerate().fold(0, |m, (c, g)| m | gen_code(*g).1 << (3 * c));
        w[i / 4][i % 4] = gens | (v.texmat as u32) << 12;
        let f = &key.fs.units[i];
        w[2 + i / 4][i % 4] = env_rgb_code(f.env_color).1
            | env_a_code(f.env_alpha).1 << 4
            | expand_code(f.expand).1 << 8
            | swizzle_code(f.swizzle) << 12;
    }
    let l = &key.vs.light;
    w[4][0] = l.enabled as u32 | (l.lights as u32) << 8 | (l.positional as u32) << 16 | (l.spot as u32) << 24;
    w[4][1] = l.local_viewer as u32
        | (l.specular as u32) << 1
        | (key.vs.normalize as u32) << 2
        | (key.vs.rescale_normal as u32) << 3
        | cm_code(l.color_material.map(|(_, m)| m)).1 << 4
        | cm_faces(l.color_material.map(|(f, _)| f)) << 8;
    w[4][2] = alpha_code(key.fs.alpha_func).1 | fog_code(key.fs.fog).1 << 4;
    // w[4][3] stays 0: the run-time index offset of `field`.
    w
}

fn set(d: &mut Vec<(String, String)>, name: &str, value: String) {
    match d.iter_mut().find(|(n, _)| n == name) {
        Some(e) => e.1 = value,
        None => d.push((name.to_string(), value)),
    }
}

/// `bits` bits of word `w` (index into `u.uber`, component `c`) from bit `shift`, as an int.
/// The index adds `u.uber[4].w`, always 0: lavapipe inlines uniforms read at constant
/// offsets that decide branches and recompiles the shader for every new value (Mesa's
/// `nir_inline_uniforms`), which would make each new combination a compile again; a
/// run-time offset keeps the read a read.
fn field(w: usize, c: usize, shift: u32, bits: u32) -> String {
    let comp = ["x", "y", "z", "w"][c];
    format!("(int((u.uber[{w} + int(u.uber[4].w)].{comp} >> {shift}u) & {}u))", (1u32 << bits) - 1)
}

/// The definitions of `ff.vert` for the general variant of a structure.
pub fn uber_vertex_defines(structure: &ShaderKey) -> Vec<(String, String)> {
    let k = &structure.vs;
    let mut d = vertex_defines(k);
    for i in 0..MAX_UNITS {
        for c in 0..4 {
            set(&mut d, &format!("U{i}_GEN{c}"), field(i / 4, i % 4, 3 * c as u32, 3));
        }
        set(&mut d, &format!("U{i}_TEXMAT"), field(i / 4, i % 4, 12, 1));
        set(&mut d, &format!("U{i}_USES_TEXCOORD"), (k.units[i].enabled as u32).to_string());
    }
    let lit = |b: bool| (b as u32).to_string();
    set(&mut d, "NEEDS_NORMAL", "1".into());
    set(&mut d, "TWO_SIDE_COLOR", lit(k.light.two_side));
    set(&mut d, "SEPARATE_SPECULAR_COLOR", lit(k.light.separate_specular));
    set(&mut d, "LIGHTING_CODE", "1".into());
    set(&mut d, "LIGHTING", field(4, 0, 0, 1));
    set(&mut d, "LIGHT_MASK", field(4, 0, 8, 8));
    set(&mut d, "POSITIONAL_MASK", field(4, 0, 16, 8));
    set(&mut d, "SPOT_MASK", field(4, 0, 24, 8));
    set(&mut d, "LOCAL_VIEWER", field(4, 1, 0, 1));
    set(&mut d, "SPECULAR", field(4, 1, 1, 1));
    set(&mut d, "NORMALIZE", field(4, 1, 2, 1));
    set(&mut d, "RESCALE_NORMAL", field(4, 1, 3, 1));
    set(&mut d, "COLOR_MATERIAL", field(4, 1, 4, 4));
    set(&mut d, "COLOR_MATERIAL_FACES", field(4, 1, 8, 2));
    set(&mut d, "FOG", "1".into());
    set(&mut d, "UBER", "1".into());
    d
}

/// The definitions of `ff.frag` for the general variant of a structure.
pub fn uber_fragment_defines(structure: &ShaderKey) -> Vec<(String, String)> {
    let mut d = fragment_defines(&structure.fs);
    for i in 0..MAX_UNITS {
        set(&mut d, &format!("U{i}_ENV_RGB"), field(2 + i / 4, i % 4, 0, 4));
        set(&mut d, &format!("U{i}_ENV_A"), field(2 + i / 4, i % 4, 4, 4));
        set(&mut d, &format!("U{i}_EXPAND"), field(2 + i / 4, i % 4, 8, 4));
        set(&mut d, &format!("U{i}_SWZ"), field(2 + i / 4, i % 4, 12, 13));
    }
    set(&mut d, "ALPHA_FUNC", field(4, 2, 0, 4));
    set(&mut d, "FOG_MODE", field(4, 2, 4, 4));
    set(&mut d, "FOG_VARYING", "1".into());
    set(&mut d, "UBER", "1".into());
    d
}

/// Whether the general variant of `structure` reads vertex attribute `location`: the
/// position, colour and normal always, each enabled unit's coordinates.
pub fn uber_uses_attribute(structure: &ShaderKey, location: u32) -> bool {
    match location {
        0..=2 => true,
        l => structure.vs.units.get(l as usize - 3).is_some_and(|u| u.enabled),
    }
}
