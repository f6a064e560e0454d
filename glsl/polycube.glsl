// PolyCube-Maps look-up for the GPU (Tarini et al. 2004), the same projection as
// crates/ffvk-polycube/src/project.rs (keep the two in step; tests/ compile this file).
//
// Inputs:
//   index  usampler3D (R16G16B16A16_UINT), one texel per cell, cell = floor(tc) - origin:
//          (slot x, slot y, rotation code, class + 1); class 0 = no surface.
//          Rotation code: perm p in bits 0-2, signs in bits 3-5; row r of R holds +-1 in
//          column PC_PERMS[p][r], negative when sign bit r is set. R maps the canonical
//          frame of the class to the cell frame.
//   atlas  sampler2D of S x S tiles, each with a G texel gutter (pitch S + 2G); a cell's
//          patch starts at tile slot (slot x, slot y), a second tile (saddle) follows in x.
//
// Derivatives come from the continuous 3D coordinate (dFdx/dFdy of tc, taken before any
// branch) projected onto the hit facelet, so the LOD does not spike where the 2D address
// jumps at cell borders.

const int PC_PERMS[18] = int[18](0, 1, 2, 0, 2, 1, 1, 0, 2, 1, 2, 0, 2, 0, 1, 2, 1, 0);
const uint PC_FLAT = 1u;
const uint PC_CREASE = 2u;
const uint PC_CORNER = 3u;
const uint PC_SADDLE = 4u;

// Canonical -> cell frame: (R q)[r] = sign_r q[perm[r]].
vec3 pc_rot(uint code, vec3 q) {
    int p = int(code & 7u) * 3;
    vec3 o;
    for (int r = 0; r < 3; ++r) {
        float s = ((code >> (3u + uint(r))) & 1u) == 1u ? -1.0 : 1.0;
        o[r] = s * q[PC_PERMS[p + r]];
    }
    return o;
}

// Cell -> canonical frame (R transposed): out[perm[r]] = sign_r s[r].
vec3 pc_rot_inv(uint code, vec3 s) {
    int p = int(code & 7u) * 3;
    vec3 o;
    for (int r = 0; r < 3; ++r) {
        float sg = ((code >> (3u + uint(r))) & 1u) == 1u ? -1.0 : 1.0;
        o[PC_PERMS[p + r]] = sg * s[r];
    }
    return o;
}

// Result of the canonical projection: patch coordinates (tiles) and the canonical 3D
// directions of the patch's u and v axes on the hit quarter.
struct PcPatch {
    bool hit;
    vec2 uv;
    vec3 du;
    vec3 dv;
};

PcPatch pc_patch(vec3 q, vec3 du, vec3 dv, vec2 origin) {
    return PcPatch(true, origin + vec2(dot(du, q), dot(dv, q)), du, dv);
}

// Saddle: blend the rules of the five faces the surface crosses (weights 1/distance^2),
// then cast the line through s along the blended direction onto the five quarters.
PcPatch pc_saddle(vec3 s) {
    const vec3 X = vec3(1.0, 0.0, 0.0);
    const vec3 Y = vec3(0.0, 1.0, 0.0);
    const vec3 Z = vec3(0.0, 0.0, 1.0);
    vec3 d = vec3(0.0);
    // x = -0.5 and y = -0.5: flat edges, orthogonal onto the floor.
    d += Z / max(pow(0.5 + s.x, 2.0), 1e-12);
    d += Z / max(pow(0.5 + s.y, 2.0), 1e-12);
    // x = +0.5: convex corner, central from (0.5, -0.5, -0.5).
    vec3 a = s - vec3(0.5, -0.5, -0.5);
    if (dot(a, a) > 1e-18) d += normalize(a) / max(pow(0.5 - s.x, 2.0), 1e-12);
    // y = +0.5: convex corner, central from (-0.5, 0.5, -0.5).
    vec3 b = s - vec3(-0.5, 0.5, -0.5);
    if (dot(b, b) > 1e-18) d += normalize(b) / max(pow(0.5 - s.y, 2.0), 1e-12);
    // z = -0.5: concave corner, central from the lone outside cube (0.5, 0.5, -0.5).
    vec3 c = vec3(0.5, 0.5, -0.5) - s;
    if (dot(c, c) > 1e-18) d += normalize(c) / max(pow(0.5 + s.z, 2.0), 1e-12);

    const float TOL = 1e-5;
    PcPatch best = PcPatch(false, vec2(0.0), X, Y);
    float bt = 1e30;
    // Floor z = 0 without the notch quadrant x > 0, y > 0 (tile 0).
    if (abs(d.z) > 1e-9) {
        float t = -s.z / d.z;
        vec3 h = s + d * t;
        h.z = 0.0;
        if (all(lessThanEqual(abs(h.xy), vec2(0.5 + TOL))) && min(h.x, h.y) <= TOL) {
            bt = abs(t);
            best = pc_patch(h, X, Y, vec2(0.5));
        }
    }
    // Wall y = 0 (x > 0, z < 0), tile 1.
    if (abs(d.y) > 1e-9) {
        float t = -s.y / d.y;
        vec3 h = s + d * t;
        h.y = 0.0;
        if (h.x >= -TOL && h.x <= 0.5 + TOL && h.z <= TOL && h.z >= -0.5 - TOL && abs(t) < bt) {
            bt = abs(t);
            best = pc_patch(h, -Z, -X, vec2(1.5, 0.5));
        }
    }
    // Wall x = 0 (y > 0, z < 0), tile 1.
    if (abs(d.x) > 1e-9) {
        float t = -s.x / d.x;
        vec3 h = s + d * t;
        h.x = 0.0;
        if (h.y >= -TOL && h.y <= 0.5 + TOL && h.z <= TOL && h.z >= -0.5 - TOL && abs(t) < bt) {
            best = pc_patch(h, -Z, Y, vec2(1.5, 0.5));
        }
    }
    return best;
}

// Central projection of canonical cell coordinates s (in [-0.5, 0.5]^3) onto the quarter
// facelets of class `cls`, unrolled into the cell's patch.
PcPatch pc_canonical(uint cls, vec3 s) {
    const vec3 X = vec3(1.0, 0.0, 0.0);
    const vec3 Y = vec3(0.0, 1.0, 0.0);
    const vec3 Z = vec3(0.0, 0.0, 1.0);
    if (cls == PC_FLAT) {
        // Orthogonal onto z = 0.
        return pc_patch(vec3(s.xy, 0.0), X, Y, vec2(0.5));
    }
    if (cls == PC_CREASE) {
        // Central from the edge line y = z = -0.5.
        vec2 d = s.yz + 0.5;
        float m = max(d.x, d.y);
        if (m <= 1e-7) return PcPatch(false, vec2(0.0), X, Y);
        vec2 p = d * (0.5 / m) - 0.5;
        if (d.x >= d.y) return pc_patch(vec3(s.x, 0.0, p.y), X, -Z, vec2(0.5));
        return pc_patch(vec3(s.x, p.x, 0.0), X, Y, vec2(0.5));
    }
    if (cls == PC_CORNER) {
        // Central from the cube centre (-0.5, -0.5, -0.5): a cube map.
        vec3 d = s + 0.5;
        float m = max(d.x, max(d.y, d.z));
        if (m <= 1e-7) return PcPatch(false, vec2(0.0), X, Y);
        vec3 q = d * (0.5 / m) - 0.5;
        if (d.x >= d.y && d.x >= d.z) {
            q.x = 0.0;
            return pc_patch(q, -Z, Y, vec2(0.5));
        }
        if (d.y >= d.z) {
            q.y = 0.0;
            return pc_patch(q, X, -Z, vec2(0.5));
        }
        q.z = 0.0;
        return pc_patch(q, X, Y, vec2(0.5));
    }
    if (cls == PC_SADDLE) return pc_saddle(s);
    return PcPatch(false, vec2(0.0), X, Y);
}

// Where texture coordinate tc samples the atlas.
struct PolycubeHit {
    bool hit;
    // Normalized atlas coordinates.
    vec2 uv;
    // Atlas-coordinate gradients for textureGrad.
    vec2 ddx;
    vec2 ddy;
};

// The look-up. dtc_dx/dtc_dy are dFdx(tc)/dFdy(tc), taken by the caller in uniform control
// flow. tile = S, gutter = G in texels.
PolycubeHit polycube_lookup(usampler3D index, ivec3 index_origin, sampler2D atlas, vec3 tc,
                            vec3 dtc_dx, vec3 dtc_dy, float tile, float gutter) {
    PolycubeHit res = PolycubeHit(false, vec2(0.0), vec2(0.0), vec2(0.0));
    ivec3 cell = ivec3(floor(tc));
    ivec3 ic = cell - index_origin;
    if (any(lessThan(ic, ivec3(0))) || any(greaterThanEqual(ic, textureSize(index, 0)))) {
        return res;
    }
    uvec4 e = texelFetch(index, ic, 0);
    if (e.a == 0u) return res;
    vec3 s = pc_rot_inv(e.b, tc - (vec3(cell) + 0.5));
    PcPatch p = pc_canonical(e.a, s);
    if (!p.hit) return res;
    float tiles = e.a == PC_SADDLE ? 2.0 : 1.0;
    float k = clamp(floor(p.uv.x), 0.0, tiles - 1.0);
    vec2 local = p.uv - vec2(k, 0.0);
    float pitch = tile + 2.0 * gutter;
    vec2 size = vec2(textureSize(atlas, 0));
    vec2 texel = (vec2(e.xy) + vec2(k, 0.0)) * pitch + gutter + local * tile;
    res.hit = true;
    res.uv = texel / size;
    // The patch is an isometric unrolling of the facelet: project the 3D derivatives
    // onto the facelet's u and v directions (in the cell frame).
    vec3 du = pc_rot(e.b, p.du);
    vec3 dv = pc_rot(e.b, p.dv);
    res.ddx = vec2(dot(du, dtc_dx), dot(dv, dtc_dx)) * tile / size;
    res.ddy = vec2(dot(du, dtc_dy), dot(dv, dtc_dy)) * tile / size;
    return res;
}

// Samples the polycube-mapped atlas at texture coordinate tc (call in uniform control
// flow: it takes the derivatives of tc). Misses return transparent black.
vec4 polycube_sample(usampler3D index, ivec3 index_origin, sampler2D atlas, vec3 tc,
                     float tile, float gutter) {
    vec3 dx = dFdx(tc);
    vec3 dy = dFdy(tc);
    PolycubeHit h = polycube_lookup(index, index_origin, atlas, tc, dx, dy, tile, gutter);
    if (!h.hit) return vec4(0.0);
    return textureGrad(atlas, h.uv, h.ddx, h.ddy);
}
