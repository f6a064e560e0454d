// Per-draw uniform blocks (std140). `DrawUniforms` in crates/ffvk-gl/src/cmd.rs matches the
// `Draw` block field for field (a test in ffvk-shadergen parses these blocks and compares
// std140 offsets with the Rust struct's). The vertex stage reads all of it (binding 0); the
// fragment stage reads only its tail, from `env_color` on, as the `DrawFragment` block at
// binding 17 (1 + 2 x 8 units: after the textures and polycube indexes), pushed on its
// own so that new matrices, lights or materials leave the fragment stage's constants equal.
#ifdef FRAGMENT_BLOCK
layout(std140, set = 0, binding = 17) uniform DrawFragment {
    vec4 env_color[8];
    vec4 fog_color;          // GL_FOG_COLOR (clamped)
    vec4 fog_params;         // density, start, end, 1 / (end - start)
    vec4 alpha_ref;          // x alpha-test reference
    vec4 polycube[16];       // polycube units: [2u] index origin, tile; [2u + 1] dims, gutter
    uvec4 stipple[8];        // polygon stipple: row y is stipple[y / 4][y % 4], bit x drawn
    uvec4 uber[5];           // key fields of the general variant (ffvk-shadergen uber.rs)
} u;
#else
layout(std140, set = 0, binding = 0) uniform Draw {
    mat4 mvp;
    mat4 modelview;
    mat4 normal_matrix;      // inverse transpose of the modelview (upper 3x3 used)
    mat4 texmat[8];
    vec4 obj_plane[32];      // [unit * 4 + coord], coord = s, t, r, q
    vec4 eye_plane[32];      // already multiplied by the inverse modelview of glTexGen time
    vec4 light_ambient[8];
    vec4 light_diffuse[8];
    vec4 light_specular[8];
    vec4 light_position[8];  // eye space
    vec4 light_spot[8];      // xyz: eye-space direction, w: cos(cutoff), -2 for cutoff 180
    vec4 light_atten[8];     // constant, linear, quadratic, spot exponent
    vec4 mat_emission[2];    // [0] front, [1] back
    vec4 mat_ambient[2];
    vec4 mat_diffuse[2];
    vec4 mat_specular[2];
    vec4 mat_shininess;      // x front, y back
    vec4 scene_ambient;      // GL_LIGHT_MODEL_AMBIENT
    mat4 face_vp[6];         // layered cube capture: projection x face view, per layer
    vec4 dp;                 // paraboloid capture: near, far
    vec4 clip_plane[8];      // user clip planes, eye space
    vec4 point_atten;        // GL_POINT_DISTANCE_ATTENUATION a, b, c
    vec4 point_clamp;        // point size min, max
    vec4 viewport;           // x, y, width, height
    vec4 misc;               // y rescale-normal factor, z point size
    vec4 env_color[8];       // from here on: the fragment stage's block
    vec4 fog_color;
    vec4 fog_params;
    vec4 alpha_ref;
    vec4 polycube[16];
    uvec4 stipple[8];
    uvec4 uber[5];
} u;
#endif

// The named codes key fields are compared with (TARGET_*, GEN_*, ENV_RGB_*, ENV_A_*,
// EXPAND_*, ALPHA_*, CM_*, PARABOLOID_*, FOG_*) are defined by ffvk-shadergen from the Rust
// enums (`codes()` in crates/ffvk-shadergen/src/key.rs), never written here.
