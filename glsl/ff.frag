#version 410
#extension GL_ARB_shading_language_420pack : require
// Fixed-function fragment stage: texture units with the lowered texture environment
// (GL 2.1 §3.8.13, tables 3.20-3.22), colour sum and the alpha test (§4.1.4).
// The fragment stage reads only its own block (common.glsl).
#define FRAGMENT_BLOCK 1
#include "common.glsl"
#include "combine.glsl"
// TARGET_1D samples a 2D image of height 1 at t = 0.5 (see texsample_unit.glsl); TARGET_3D a
// sampler3D; TARGET_RECT a sampler2D at texel coordinates divided by its size.

// GL_TEXTURE_SWIZZLE: each component of the result from r, g, b, a (codes 0-3), zero (4) or
// one (5) of the expanded texel, 3 bits per component (U_SWZ, ffvk-shadergen key.rs).
float swz1(vec4 t, uint c) {
    return c < 4u ? t[c] : (c == 4u ? 0.0 : 1.0);
}
// ARB_shadow: 1.0 where r passes the comparison (code 1 + NEVER..ALWAYS, table 3.27) with
// the texel's depth d, else 0.0.
float shadow_cmp(float r, float d, int code) {
    bool pass = code == 1 ? false
              : code == 2 ? r < d
              : code == 3 ? r == d
              : code == 4 ? r <= d
              : code == 5 ? r > d
              : code == 6 ? r != d
              : code == 7 ? r >= d
              : true;
    return pass ? 1.0 : 0.0;
}

vec4 swz(vec4 t, uint code) {
    return vec4(swz1(t, code & 7u), swz1(t, (code >> 3) & 7u), swz1(t, (code >> 6) & 7u), swz1(t, (code >> 9) & 7u));
}

#if FLAT
#define SHADING flat
#else
#define SHADING smooth
#endif
layout(location = 0) SHADING in vec4 v_color;
#if TWO_SIDE_COLOR
layout(location = 1) SHADING in vec4 v_color_back;
#endif
#if SEPARATE_SPECULAR_COLOR
layout(location = 2) SHADING in vec4 v_spec;
#if TWO_SIDE_COLOR
layout(location = 3) SHADING in vec4 v_spec_back;
#endif
#endif
#if U0_TARGET != TARGET_NONE
layout(location = 4) in vec4 v_tex0;
#endif
#if U1_TARGET != TARGET_NONE
layout(location = 5) in vec4 v_tex1;
#endif
#if U2_TARGET != TARGET_NONE
layout(location = 6) in vec4 v_tex2;
#endif
#if U3_TARGET != TARGET_NONE
layout(location = 7) in vec4 v_tex3;
#endif
// Units 4-7 start at location 10 (8 and 9 stay free for other varyings).
#if U4_TARGET != TARGET_NONE
layout(location = 10) in vec4 v_tex4;
#endif
#if U5_TARGET != TARGET_NONE
layout(location = 11) in vec4 v_tex5;
#endif
#if U6_TARGET != TARGET_NONE
layout(location = 12) in vec4 v_tex6;
#endif
#if U7_TARGET != TARGET_NONE
layout(location = 13) in vec4 v_tex7;
#endif

#if FOG_VARYING
layout(location = 15) in float v_fog;
#endif

#if POINT_SMOOTH
layout(location = 8) flat in vec3 v_point;
#endif

layout(location = 0) out vec4 o_color;

#if U0_TARGET == TARGET_2D || U0_TARGET == TARGET_1D || U0_TARGET == TARGET_RECT
layout(set = 0, binding = 1) uniform sampler2D tex0;
#elif U0_TARGET == TARGET_CUBE
layout(set = 0, binding = 1) uniform samplerCube tex0;
#elif U0_TARGET == TARGET_3D
layout(set = 0, binding = 1) uniform sampler3D tex0;
#endif
#if U1_TARGET == TARGET_2D || U1_TARGET == TARGET_1D || U1_TARGET == TARGET_RECT
layout(set = 0, binding = 2) uniform sampler2D tex1;
#elif U1_TARGET == TARGET_CUBE
layout(set = 0, binding = 2) uniform samplerCube tex1;
#elif U1_TARGET == TARGET_3D
layout(set = 0, binding = 2) uniform sampler3D tex1;
#endif
#if U2_TARGET == TARGET_2D || U2_TARGET == TARGET_1D || U2_TARGET == TARGET_RECT
layout(set = 0, binding = 3) uniform sampler2D tex2;
#elif U2_TARGET == TARGET_CUBE
layout(set = 0, binding = 3) uniform samplerCube tex2;
#elif U2_TARGET == TARGET_3D
layout(set = 0, binding = 3) uniform sampler3D tex2;
#endif
#if U3_TARGET == TARGET_2D || U3_TARGET == TARGET_1D || U3_TARGET == TARGET_RECT
layout(set = 0, binding = 4) uniform sampler2D tex3;
#elif U3_TARGET == TARGET_CUBE
layout(set = 0, binding = 4) uniform samplerCube tex3;
#elif U3_TARGET == TARGET_3D
layout(set = 0, binding = 4) uniform sampler3D tex3;
#endif
#if U4_TARGET == TARGET_2D || U4_TARGET == TARGET_1D || U4_TARGET == TARGET_RECT
layout(set = 0, binding = 5) uniform sampler2D tex4;
#elif U4_TARGET == TARGET_CUBE
layout(set = 0, binding = 5) uniform samplerCube tex4;
#elif U4_TARGET == TARGET_3D
layout(set = 0, binding = 5) uniform sampler3D tex4;
#endif
#if U5_TARGET == TARGET_2D || U5_TARGET == TARGET_1D || U5_TARGET == TARGET_RECT
layout(set = 0, binding = 6) uniform sampler2D tex5;
#elif U5_TARGET == TARGET_CUBE
layout(set = 0, binding = 6) uniform samplerCube tex5;
#elif U5_TARGET == TARGET_3D
layout(set = 0, binding = 6) uniform sampler3D tex5;
#endif
#if U6_TARGET == TARGET_2D || U6_TARGET == TARGET_1D || U6_TARGET == TARGET_RECT
layout(set = 0, binding = 7) uniform sampler2D tex6;
#elif U6_TARGET == TARGET_CUBE
layout(set = 0, binding = 7) uniform samplerCube tex6;
#elif U6_TARGET == TARGET_3D
layout(set = 0, binding = 7) uniform sampler3D tex6;
#endif
#if U7_TARGET == TARGET_2D || U7_TARGET == TARGET_1D || U7_TARGET == TARGET_RECT
layout(set = 0, binding = 8) uniform sampler2D tex7;
#elif U7_TARGET == TARGET_CUBE
layout(set = 0, binding = 8) uniform samplerCube tex7;
#elif U7_TARGET == TARGET_3D
layout(set = 0, binding = 8) uniform sampler3D tex7;
#endif

// ffvk's polycube units (a 2D texture with a polycube index): the index at binding 9 + unit;
// only the cell classes some unit's index uses are compiled (PC_CLASSES).
#if PC_CLASSES != 0
#include "polycube.glsl"
#endif
#if U0_POLYCUBE != 0
layout(set = 0, binding = 9) uniform usampler2D pcidx0;
#endif
#if U1_POLYCUBE != 0
layout(set = 0, binding = 10) uniform usampler2D pcidx1;
#endif
#if U2_POLYCUBE != 0
layout(set = 0, binding = 11) uniform usampler2D pcidx2;
#endif
#if U3_POLYCUBE != 0
layout(set = 0, binding = 12) uniform usampler2D pcidx3;
#endif
#if U4_POLYCUBE != 0
layout(set = 0, binding = 13) uniform usampler2D pcidx4;
#endif
#if U5_POLYCUBE != 0
layout(set = 0, binding = 14) uniform usampler2D pcidx5;
#endif
#if U6_POLYCUBE != 0
layout(set = 0, binding = 15) uniform usampler2D pcidx6;
#endif
#if U7_POLYCUBE != 0
layout(set = 0, binding = 16) uniform usampler2D pcidx7;
#endif

void main() {
#if POINT_SMOOTH
    // Antialiased points (ff.vert), as llvmpipe (the reference: Mesa's draw-module stage
    // that draws each smooth point as a square of side 2r around the centre c): fragments
    // whose centre is outside the square (left/bottom edges in, right/top out, on the
    // 1/256-pixel grid) or outside the circle (d = |p - c|² / r² > 1) are discarded, and
    // the alpha is scaled by the coverage factor: (1 - d) / (1 - k) where d <= k, 1 in the
    // outer ring, k = (1 - 1/r)² the inner circle's d. Mesa 22.3 scales the inner disc
    // rather than the rim (GL's coverage would fall off towards the rim); the factor
    // exceeds 1 there and the fixed-point attachment clamps the alpha.
    float point_cov;
    {
        vec2 c = v_point.xy;
        float r = v_point.z;
        vec2 lo = round((c - r) * 256.0) / 256.0;
        vec2 hi = round((c + r) * 256.0) / 256.0;
        if (any(lessThan(gl_FragCoord.xy, lo)) || any(greaterThanEqual(gl_FragCoord.xy, hi))) {
            discard;
        }
        vec2 pd = gl_FragCoord.xy - c;
        float d = dot(pd, pd) / (r * r);
        if (d > 1.0) {
            discard;
        }
        float k = (1.0 - 1.0 / r) * (1.0 - 1.0 / r);
        point_cov = d <= k ? (1.0 - d) / (1.0 - k) : 1.0;
    }
#endif
#if POLYGON_STIPPLE
    // GL 2.1 §3.5.2: window (x mod 32, y mod 32) selects the pattern bit (no y flip:
    // gl_FragCoord.y is GL's window y).
    {
        uvec2 sp = uvec2(gl_FragCoord.xy) & 31u;
        if (((u.stipple[sp.y >> 2u][sp.y & 3u] >> sp.x) & 1u) == 0u) {
            discard;
        }
    }
#endif
#if TWO_SIDE_COLOR
    vec4 p = gl_FrontFacing ? v_color : v_color_back;
#else
    vec4 p = v_color;
#endif
    vec4 t;
    // GL_PRIMARY_COLOR of the combiners: the colour before texturing.
    vec4 prim = p;
#if SPRITE_UNITS != 0
    // Vulkan's gl_PointCoord has t = 0 at the lowest framebuffer row, which is GL's bottom
    // (ffvk renders without a y flip); GL's initial origin is UPPER_LEFT.
#if SPRITE_LOWER_LEFT
    vec2 sprite_coord = gl_PointCoord;
#else
    vec2 sprite_coord = vec2(gl_PointCoord.x, 1.0 - gl_PointCoord.y);
#endif
#endif

    // Pass 1: every unit's texel (GL_COMBINE's crossbar reads any unit's).
    for (int i = 0; i < 8; i++) {
        tx[i] = vec4(0.0);
    }
#if !DP_DIRECT
#define UI 0
#define U_TARGET U0_TARGET
#define U_CLAMP U0_CLAMP
#define U_EXPAND U0_EXPAND
#define U_SWZ U0_SWZ
#define U_SHADOW U0_SHADOW
#define U_SAMPLER tex0
#define U_TC v_tex0
#define U_POLYCUBE U0_POLYCUBE
#define U_PCIDX pcidx0
#include "texsample_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_CLAMP
#undef U_EXPAND
#undef U_SWZ
#undef U_SHADOW
#undef U_SAMPLER
#undef U_TC
#undef U_POLYCUBE
#undef U_PCIDX
#define UI 1
#define U_TARGET U1_TARGET
#define U_CLAMP U1_CLAMP
#define U_EXPAND U1_EXPAND
#define U_SWZ U1_SWZ
#define U_SHADOW U1_SHADOW
#define U_SAMPLER tex1
#define U_TC v_tex1
#define U_POLYCUBE U1_POLYCUBE
#define U_PCIDX pcidx1
#include "texsample_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_CLAMP
#undef U_EXPAND
#undef U_SWZ
#undef U_SHADOW
#undef U_SAMPLER
#undef U_TC
#undef U_POLYCUBE
#undef U_PCIDX
#endif
#define UI 2
#define U_TARGET U2_TARGET
#define U_CLAMP U2_CLAMP
#define U_EXPAND U2_EXPAND
#define U_SWZ U2_SWZ
#define U_SHADOW U2_SHADOW
#define U_SAMPLER tex2
#define U_TC v_tex2
#define U_POLYCUBE U2_POLYCUBE
#define U_PCIDX pcidx2
#include "texsample_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_CLAMP
#undef U_EXPAND
#undef U_SWZ
#undef U_SHADOW
#undef U_SAMPLER
#undef U_TC
#undef U_POLYCUBE
#undef U_PCIDX
#define UI 3
#define U_TARGET U3_TARGET
#define U_CLAMP U3_CLAMP
#define U_EXPAND U3_EXPAND
#define U_SWZ U3_SWZ
#define U_SHADOW U3_SHADOW
#define U_SAMPLER tex3
#define U_TC v_tex3
#define U_POLYCUBE U3_POLYCUBE
#define U_PCIDX pcidx3
#include "texsample_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_CLAMP
#undef U_EXPAND
#undef U_SWZ
#undef U_SHADOW
#undef U_SAMPLER
#undef U_TC
#undef U_POLYCUBE
#undef U_PCIDX
#define UI 4
#define U_TARGET U4_TARGET
#define U_CLAMP U4_CLAMP
#define U_EXPAND U4_EXPAND
#define U_SWZ U4_SWZ
#define U_SHADOW U4_SHADOW
#define U_SAMPLER tex4
#define U_TC v_tex4
#define U_POLYCUBE U4_POLYCUBE
#define U_PCIDX pcidx4
#include "texsample_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_CLAMP
#undef U_EXPAND
#undef U_SWZ
#undef U_SHADOW
#undef U_SAMPLER
#undef U_TC
#undef U_POLYCUBE
#undef U_PCIDX
#define UI 5
#define U_TARGET U5_TARGET
#define U_CLAMP U5_CLAMP
#define U_EXPAND U5_EXPAND
#define U_SWZ U5_SWZ
#define U_SHADOW U5_SHADOW
#define U_SAMPLER tex5
#define U_TC v_tex5
#define U_POLYCUBE U5_POLYCUBE
#define U_PCIDX pcidx5
#include "texsample_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_CLAMP
#undef U_EXPAND
#undef U_SWZ
#undef U_SHADOW
#undef U_SAMPLER
#undef U_TC
#undef U_POLYCUBE
#undef U_PCIDX
#define UI 6
#define U_TARGET U6_TARGET
#define U_CLAMP U6_CLAMP
#define U_EXPAND U6_EXPAND
#define U_SWZ U6_SWZ
#define U_SHADOW U6_SHADOW
#define U_SAMPLER tex6
#define U_TC v_tex6
#define U_POLYCUBE U6_POLYCUBE
#define U_PCIDX pcidx6
#include "texsample_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_CLAMP
#undef U_EXPAND
#undef U_SWZ
#undef U_SHADOW
#undef U_SAMPLER
#undef U_TC
#undef U_POLYCUBE
#undef U_PCIDX
#define UI 7
#define U_TARGET U7_TARGET
#define U_CLAMP U7_CLAMP
#define U_EXPAND U7_EXPAND
#define U_SWZ U7_SWZ
#define U_SHADOW U7_SHADOW
#define U_SAMPLER tex7
#define U_TC v_tex7
#define U_POLYCUBE U7_POLYCUBE
#define U_PCIDX pcidx7
#include "texsample_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_CLAMP
#undef U_EXPAND
#undef U_SWZ
#undef U_SHADOW
#undef U_SAMPLER
#undef U_TC
#undef U_POLYCUBE
#undef U_PCIDX
    // Pass 2: the environments, in unit order.
#if DP_DIRECT
    // ffvk's direct dual-paraboloid look-up: the exact paraboloid coordinates of the
    // per-fragment normalised reflection vector (unit 0's coordinates), front map on unit 0
    // for z <= 0, back map on unit 1 otherwise; both are sampled so derivatives stay in
    // uniform control flow.
    {
        vec3 r = normalize(v_tex0.xyz);
        vec2 sf = r.xy / (2.0 * max(1.0 - r.z, 1e-6)) + 0.5;
        vec2 sb = vec2(r.x, -r.y) / (2.0 * max(1.0 + r.z, 1e-6)) + 0.5;
        vec4 tf = texture(tex0, sf);
        vec4 tb = texture(tex1, sb);
        p = vec4(r.z <= 0.0 ? tf.rgb : tb.rgb, p.a);
    }
#else
#define UI 0
#define U_TARGET U0_TARGET
#define U_ENV_RGB U0_ENV_RGB
#define U_ENV_A U0_ENV_A
#define U_CMB U0_CMB
#define U_CMB_KEY U0_CMB_KEY
#include "texenv_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_ENV_RGB
#undef U_ENV_A
#undef U_CMB
#undef U_CMB_KEY
#define UI 1
#define U_TARGET U1_TARGET
#define U_ENV_RGB U1_ENV_RGB
#define U_ENV_A U1_ENV_A
#define U_CMB U1_CMB
#define U_CMB_KEY U1_CMB_KEY
#include "texenv_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_ENV_RGB
#undef U_ENV_A
#undef U_CMB
#undef U_CMB_KEY
#endif
#define UI 2
#define U_TARGET U2_TARGET
#define U_ENV_RGB U2_ENV_RGB
#define U_ENV_A U2_ENV_A
#define U_CMB U2_CMB
#define U_CMB_KEY U2_CMB_KEY
#include "texenv_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_ENV_RGB
#undef U_ENV_A
#undef U_CMB
#undef U_CMB_KEY
#define UI 3
#define U_TARGET U3_TARGET
#define U_ENV_RGB U3_ENV_RGB
#define U_ENV_A U3_ENV_A
#define U_CMB U3_CMB
#define U_CMB_KEY U3_CMB_KEY
#include "texenv_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_ENV_RGB
#undef U_ENV_A
#undef U_CMB
#undef U_CMB_KEY
#define UI 4
#define U_TARGET U4_TARGET
#define U_ENV_RGB U4_ENV_RGB
#define U_ENV_A U4_ENV_A
#define U_CMB U4_CMB
#define U_CMB_KEY U4_CMB_KEY
#include "texenv_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_ENV_RGB
#undef U_ENV_A
#undef U_CMB
#undef U_CMB_KEY
#define UI 5
#define U_TARGET U5_TARGET
#define U_ENV_RGB U5_ENV_RGB
#define U_ENV_A U5_ENV_A
#define U_CMB U5_CMB
#define U_CMB_KEY U5_CMB_KEY
#include "texenv_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_ENV_RGB
#undef U_ENV_A
#undef U_CMB
#undef U_CMB_KEY
#define UI 6
#define U_TARGET U6_TARGET
#define U_ENV_RGB U6_ENV_RGB
#define U_ENV_A U6_ENV_A
#define U_CMB U6_CMB
#define U_CMB_KEY U6_CMB_KEY
#include "texenv_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_ENV_RGB
#undef U_ENV_A
#undef U_CMB
#undef U_CMB_KEY
#define UI 7
#define U_TARGET U7_TARGET
#define U_ENV_RGB U7_ENV_RGB
#define U_ENV_A U7_ENV_A
#define U_CMB U7_CMB
#define U_CMB_KEY U7_CMB_KEY
#include "texenv_unit.glsl"
#undef UI
#undef U_TARGET
#undef U_ENV_RGB
#undef U_ENV_A
#undef U_CMB
#undef U_CMB_KEY

#if SEPARATE_SPECULAR_COLOR
    // Not clamped here: Mesa (the reference) fogs the unclamped sum; the fixed-point
    // colour attachment clamps the result (before blending, too).
#if TWO_SIDE_COLOR
    p.rgb = p.rgb + (gl_FrontFacing ? v_spec.rgb : v_spec_back.rgb);
#else
    p.rgb = p.rgb + v_spec.rgb;
#endif
#endif

    // The fog mode and the alpha test are literals in the specialised variant, uniform
    // reads in the general one (ffvk-shadergen uber.rs).
#if FOG_VARYING
    if (FOG_MODE != FOG_OFF) {
        // Fog after texturing and the colour sum, before the alpha test (GL 2.1 §3.10); RGB only.
        float fog_f;
        if (FOG_MODE == FOG_LINEAR) {
            fog_f = (u.fog_params.z - v_fog) * u.fog_params.w;
        } else if (FOG_MODE == FOG_EXP) {
            fog_f = exp(-u.fog_params.x * v_fog);
        } else {
            float fog_d = u.fog_params.x * v_fog;
            fog_f = exp(-fog_d * fog_d);
        }
        p.rgb = mix(u.fog_color.rgb, p.rgb, clamp(fog_f, 0.0, 1.0));
    }
#endif

#if POINT_SMOOTH
    // The coverage reaches the alpha before the alpha test, as in llvmpipe.
    p.a *= point_cov;
#endif
    if (ALPHA_FUNC != ALPHA_OFF) {
        float ref = u.alpha_ref.x;
        bool pass;
        if (ALPHA_FUNC == ALPHA_NEVER) pass = false;
        else if (ALPHA_FUNC == ALPHA_LESS) pass = p.a < ref;
        else if (ALPHA_FUNC == ALPHA_EQUAL) pass = p.a == ref;
        else if (ALPHA_FUNC == ALPHA_LEQUAL) pass = p.a <= ref;
        else if (ALPHA_FUNC == ALPHA_GREATER) pass = p.a > ref;
        else if (ALPHA_FUNC == ALPHA_NOTEQUAL) pass = p.a != ref;
        else pass = p.a >= ref;
        if (!pass) discard;
    }
#if REPLICATE_RED
    // A LUMINANCE(_ALPHA) colour buffer (`DrawState::replicate_red`): L in red, green and
    // blue, as its texels keep it (alpha stays the fragment's, which blending reads).
    o_color = vec4(p.rrr, p.a);
#else
    o_color = p;
#endif
}
