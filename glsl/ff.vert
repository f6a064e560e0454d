#version 410
#extension GL_ARB_shading_language_420pack : require
#if LAYERED
// gl_Layer from the vertex stage: all six cube faces in one instanced draw.
#extension GL_ARB_shader_viewport_layer_array : require
#endif
// Fixed-function vertex stage: transform, per-vertex lighting (GL 2.1 §2.14.1),
// texgen (§2.11.4) and texture matrices. Specialised per ShaderKey by #defines.
#include "common.glsl"

// Inputs exist only where the key uses them; ffvk-render binds the same set
// (ShaderKey::uses_attribute).
layout(location = 0) in vec4 a_position;
#if NEEDS_NORMAL
layout(location = 1) in vec3 a_normal;
#endif
layout(location = 2) in vec4 a_color;
#if U0_USES_TEXCOORD
layout(location = 3) in vec4 a_tex0;
#endif
#if U1_USES_TEXCOORD
layout(location = 4) in vec4 a_tex1;
#endif
#if U2_USES_TEXCOORD
layout(location = 5) in vec4 a_tex2;
#endif
#if U3_USES_TEXCOORD
layout(location = 6) in vec4 a_tex3;
#endif
#if U4_USES_TEXCOORD
layout(location = 7) in vec4 a_tex4;
#endif
#if U5_USES_TEXCOORD
layout(location = 8) in vec4 a_tex5;
#endif
#if U6_USES_TEXCOORD
layout(location = 9) in vec4 a_tex6;
#endif
#if U7_USES_TEXCOORD
layout(location = 10) in vec4 a_tex7;
#endif
#if COLOR_SUM
// GL 1.4 secondary colour (unlit GL_COLOR_SUM) and fog coordinate.
layout(location = 11) in vec3 a_secondary;
#endif
#if FOG_COORD
layout(location = 12) in float a_fog_coord;
#endif

#if FLAT
#define SHADING flat
#else
#define SHADING smooth
#endif
// Outputs exist only where the fragment stage reads them (the validation layer warns
// about unconsumed interface variables).
layout(location = 0) SHADING out vec4 v_color;
#if TWO_SIDE_COLOR
layout(location = 1) SHADING out vec4 v_color_back;
#endif
#if SEPARATE_SPECULAR_COLOR
layout(location = 2) SHADING out vec4 v_spec;
#if TWO_SIDE_COLOR
layout(location = 3) SHADING out vec4 v_spec_back;
#endif
#endif
#if U0_ENABLED
layout(location = 4) out vec4 v_tex0;
#endif
#if U1_ENABLED
layout(location = 5) out vec4 v_tex1;
#endif
#if U2_ENABLED
layout(location = 6) out vec4 v_tex2;
#endif
#if U3_ENABLED
layout(location = 7) out vec4 v_tex3;
#endif
// Units 4-7 start at location 10 (8 and 9 stay free for other varyings).
#if U4_ENABLED
layout(location = 10) out vec4 v_tex4;
#endif
#if U5_ENABLED
layout(location = 11) out vec4 v_tex5;
#endif
#if U6_ENABLED
layout(location = 12) out vec4 v_tex6;
#endif
#if U7_ENABLED
layout(location = 13) out vec4 v_tex7;
#endif

#if FOG
// Fog distance (GL 2.1 §3.10, FRAGMENT_DEPTH): |z| in eye space, as Mesa computes it, or
// NV_fog_distance's radial or signed eye-plane distance (FOG_DISTANCE).
layout(location = 15) out float v_fog;
#endif

#if POINT_SMOOTH
// Antialiased points: the window-space centre (x, y) and the circle's radius (ff.frag).
layout(location = 8) flat out vec3 v_point;
#endif

#if CLIP_MASK
// User clip planes (GL 2.1 §2.12): plane · eye position, kept where ≥ 0.
out float gl_ClipDistance[8];
#endif

#include "lighting.glsl"

void main() {
    vec4 eye = u.modelview * a_position;
#if LAYERED
    gl_Position = u.face_vp[gl_InstanceIndex] * eye;
    gl_Layer = gl_InstanceIndex;
#elif PARABOLOID
    // Paraboloid capture (Heidrich-Seidel): the direction d from the centre lands at
    // d.xy / (1 - d.z) in the front map (d.z <= 0) and (d.x, -d.y) / (1 + d.z) in the back
    // map; the other hemisphere is pushed beyond the far plane.
    vec3 pe = eye.xyz / eye.w;
    float len = max(length(pe), 1e-20);
    vec3 d = pe / len;
#if PARABOLOID == PARABOLOID_FRONT
    vec2 xy = d.xy / max(1.0 - d.z, 1e-6);
    bool away = d.z > 0.0;
#else
    vec2 xy = vec2(d.x, -d.y) / max(1.0 + d.z, 1e-6);
    bool away = d.z < 0.0;
#endif
    float z = (len - u.dp.x) / (u.dp.y - u.dp.x) * 2.0 - 1.0;
    gl_Position = vec4(xy, away ? 2.0 : z, 1.0);
#else
    gl_Position = u.mvp * a_position;
#endif
#if POINTS
    // GL 2.1 §3.4: size × sqrt(1 / (a + b·d + c·d²)) with d = |z_eye| (as Mesa's fixed-function
    // vertex program), clamped to POINT_SIZE_MIN/MAX.
    float psize = u.misc.z;
#if POINT_ATTEN
    float pd = abs(eye.z);
    psize *= inversesqrt(max(dot(u.point_atten.xyz, vec3(1.0, pd, pd * pd)), 1e-30));
#endif
    psize = min(max(psize, u.point_clamp.x), u.point_clamp.y);
#if POINT_LEGACY
    // Aliased points: size rounded (llvmpipe rounds halves down), centre at the pixel
    // centre (odd sizes) or corner (even) nearest the vertex, in window coordinates
    // snapped to llvmpipe's 1/256-pixel grid first.
    float pn = max(1.0, ceil(psize - 0.5));
    vec2 half_vp = 0.5 * u.viewport.zw;
    vec2 win = gl_Position.xy / gl_Position.w * half_vp + (u.viewport.xy + half_vp);
    win = round(win * 256.0) / 256.0;
    vec2 centre = mod(pn, 2.0) == 1.0 ? floor(win) + 0.5 : floor(win + 0.5);
    gl_Position.xy = (centre - (u.viewport.xy + half_vp)) / half_vp * gl_Position.w;
    psize = pn;
#endif
#if POINT_SMOOTH
    // GL 2.1 §3.4.2: a circle of diameter = the size around the vertex (at least 2 pixels,
    // as llvmpipe draws it), centred on llvmpipe's 1/256-pixel grid; ff.frag computes the
    // coverage. The square drawn covers the circle with a pixel to spare on every side.
    {
        vec2 half_vp = 0.5 * u.viewport.zw;
        vec2 win = gl_Position.xy / gl_Position.w * half_vp + (u.viewport.xy + half_vp);
        win = round(win * 256.0) / 256.0;
        float radius = 0.5 * max(psize, 2.0);
        v_point = vec3(win, radius);
        psize = 2.0 * ceil(radius) + 2.0;
    }
#endif
    gl_PointSize = psize;
#endif
#if FOG_COORD
    v_fog = abs(a_fog_coord);
#elif FOG && FOG_DISTANCE == FOG_DIST_RADIAL
    v_fog = length(eye.xyz);
#elif FOG && FOG_DISTANCE == FOG_DIST_PLANE
    // The signed eye-plane distance as Mesa takes it: z itself (negative in front of the eye).
    v_fog = eye.z;
#elif FOG
    v_fog = abs(eye.z);
#endif
#if CLIP_MASK
    for (int i = 0; i < 8; i++) {
        gl_ClipDistance[i] = ((CLIP_MASK >> i) & 1) != 0 ? dot(u.clip_plane[i], eye) : 1.0;
    }
#endif

    // Eye-space normal as GL computes it: n·M⁻¹, then NORMALIZE or RESCALE_NORMAL.
#if NEEDS_NORMAL
    vec3 n = mat3(u.normal_matrix) * a_normal;
    // Run-time tests of key fields: constant in the specialised variant (the driver drops
    // the dead branch), read from u.uber in the general one (ffvk-shadergen uber.rs).
    if (NORMALIZE != 0) {
        n = normalize(n);
    } else if (RESCALE_NORMAL != 0) {
        n = n * u.misc.y;
    }
    // Texgen inputs, shared by every unit.
    vec3 eye_dir = normalize(eye.xyz);
    vec3 refl = eye_dir - 2.0 * n * dot(n, eye_dir);
    float sphere_m = 2.0 * sqrt(refl.x * refl.x + refl.y * refl.y + (refl.z + 1.0) * (refl.z + 1.0));
#endif

#if LIGHTING_CODE
    if (LIGHTING != 0) {
        vec4 front, front_spec, back, back_spec;
        light_vertex(eye, n, a_color, front, front_spec, back, back_spec);
        v_color = front;
#if TWO_SIDE_COLOR
        v_color_back = back;
#endif
#if SEPARATE_SPECULAR_COLOR
        v_spec = front_spec;
#if TWO_SIDE_COLOR
        v_spec_back = back_spec;
#endif
#endif
    } else {
        // Only the general variant gets here (it always has the lighting code): unlit, the
        // varyings of two-sided and separate-specular lighting carry what unlit GL draws.
        v_color = a_color;
#if TWO_SIDE_COLOR
        v_color_back = a_color;
#endif
#if SEPARATE_SPECULAR_COLOR
        v_spec = vec4(0.0);
#if TWO_SIDE_COLOR
        v_spec_back = vec4(0.0);
#endif
#endif
    }
#else
    v_color = a_color;
#if COLOR_SUM
    // GL 2.1 §2.14.6: unlit colours are clamped to [0, 1]; the sum reads RGB only.
    v_spec = vec4(clamp(a_secondary, 0.0, 1.0), 0.0);
#endif
#endif

    vec4 tc;
#define UI 0
#define U_IN a_tex0
#define U_OUT v_tex0
#define U_GEN0 U0_GEN0
#define U_GEN1 U0_GEN1
#define U_GEN2 U0_GEN2
#define U_GEN3 U0_GEN3
#define U_TEXMAT U0_TEXMAT
#define U_ENABLED U0_ENABLED
#define U_USES_TEXCOORD U0_USES_TEXCOORD
#include "texgen_unit.glsl"
#undef UI
#undef U_IN
#undef U_OUT
#undef U_GEN0
#undef U_GEN1
#undef U_GEN2
#undef U_GEN3
#undef U_TEXMAT
#undef U_ENABLED
#undef U_USES_TEXCOORD
#define UI 1
#define U_IN a_tex1
#define U_OUT v_tex1
#define U_GEN0 U1_GEN0
#define U_GEN1 U1_GEN1
#define U_GEN2 U1_GEN2
#define U_GEN3 U1_GEN3
#define U_TEXMAT U1_TEXMAT
#define U_ENABLED U1_ENABLED
#define U_USES_TEXCOORD U1_USES_TEXCOORD
#include "texgen_unit.glsl"
#undef UI
#undef U_IN
#undef U_OUT
#undef U_GEN0
#undef U_GEN1
#undef U_GEN2
#undef U_GEN3
#undef U_TEXMAT
#undef U_ENABLED
#undef U_USES_TEXCOORD
#define UI 2
#define U_IN a_tex2
#define U_OUT v_tex2
#define U_GEN0 U2_GEN0
#define U_GEN1 U2_GEN1
#define U_GEN2 U2_GEN2
#define U_GEN3 U2_GEN3
#define U_TEXMAT U2_TEXMAT
#define U_ENABLED U2_ENABLED
#define U_USES_TEXCOORD U2_USES_TEXCOORD
#include "texgen_unit.glsl"
#undef UI
#undef U_IN
#undef U_OUT
#undef U_GEN0
#undef U_GEN1
#undef U_GEN2
#undef U_GEN3
#undef U_TEXMAT
#undef U_ENABLED
#undef U_USES_TEXCOORD
#define UI 3
#define U_IN a_tex3
#define U_OUT v_tex3
#define U_GEN0 U3_GEN0
#define U_GEN1 U3_GEN1
#define U_GEN2 U3_GEN2
#define U_GEN3 U3_GEN3
#define U_TEXMAT U3_TEXMAT
#define U_ENABLED U3_ENABLED
#define U_USES_TEXCOORD U3_USES_TEXCOORD
#include "texgen_unit.glsl"
#undef UI
#undef U_IN
#undef U_OUT
#undef U_GEN0
#undef U_GEN1
#undef U_GEN2
#undef U_GEN3
#undef U_TEXMAT
#undef U_ENABLED
#undef U_USES_TEXCOORD
#define UI 4
#define U_IN a_tex4
#define U_OUT v_tex4
#define U_GEN0 U4_GEN0
#define U_GEN1 U4_GEN1
#define U_GEN2 U4_GEN2
#define U_GEN3 U4_GEN3
#define U_TEXMAT U4_TEXMAT
#define U_ENABLED U4_ENABLED
#define U_USES_TEXCOORD U4_USES_TEXCOORD
#include "texgen_unit.glsl"
#undef UI
#undef U_IN
#undef U_OUT
#undef U_GEN0
#undef U_GEN1
#undef U_GEN2
#undef U_GEN3
#undef U_TEXMAT
#undef U_ENABLED
#undef U_USES_TEXCOORD
#define UI 5
#define U_IN a_tex5
#define U_OUT v_tex5
#define U_GEN0 U5_GEN0
#define U_GEN1 U5_GEN1
#define U_GEN2 U5_GEN2
#define U_GEN3 U5_GEN3
#define U_TEXMAT U5_TEXMAT
#define U_ENABLED U5_ENABLED
#define U_USES_TEXCOORD U5_USES_TEXCOORD
#include "texgen_unit.glsl"
#undef UI
#undef U_IN
#undef U_OUT
#undef U_GEN0
#undef U_GEN1
#undef U_GEN2
#undef U_GEN3
#undef U_TEXMAT
#undef U_ENABLED
#undef U_USES_TEXCOORD
#define UI 6
#define U_IN a_tex6
#define U_OUT v_tex6
#define U_GEN0 U6_GEN0
#define U_GEN1 U6_GEN1
#define U_GEN2 U6_GEN2
#define U_GEN3 U6_GEN3
#define U_TEXMAT U6_TEXMAT
#define U_ENABLED U6_ENABLED
#define U_USES_TEXCOORD U6_USES_TEXCOORD
#include "texgen_unit.glsl"
#undef UI
#undef U_IN
#undef U_OUT
#undef U_GEN0
#undef U_GEN1
#undef U_GEN2
#undef U_GEN3
#undef U_TEXMAT
#undef U_ENABLED
#undef U_USES_TEXCOORD
#define UI 7
#define U_IN a_tex7
#define U_OUT v_tex7
#define U_GEN0 U7_GEN0
#define U_GEN1 U7_GEN1
#define U_GEN2 U7_GEN2
#define U_GEN3 U7_GEN3
#define U_TEXMAT U7_TEXMAT
#define U_ENABLED U7_ENABLED
#define U_USES_TEXCOORD U7_USES_TEXCOORD
#include "texgen_unit.glsl"
}
