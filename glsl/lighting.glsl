// GL 1.x per-vertex lighting (GL 2.1 §2.14.1, equation 2.5), front and back colours.

vec4 material(int side, int which, vec4 vertex_color) {
    // which: CM_AMBIENT, CM_DIFFUSE, CM_SPECULAR or CM_EMISSION (COLOR_MATERIAL replaces it)
    if (COLOR_MATERIAL != CM_OFF) {
        bool face = ((COLOR_MATERIAL_FACES >> side) & 1) != 0;
        bool hit = (COLOR_MATERIAL == which)
            || (COLOR_MATERIAL == CM_AMBIENT_AND_DIFFUSE && (which == CM_AMBIENT || which == CM_DIFFUSE));
        if (face && hit) return vertex_color;
    }
    if (which == CM_AMBIENT) return u.mat_ambient[side];
    if (which == CM_DIFFUSE) return u.mat_diffuse[side];
    if (which == CM_SPECULAR) return u.mat_specular[side];
    return u.mat_emission[side];
}

void light_side(int side, vec4 eye, vec3 n, vec4 vcol, out vec4 color, out vec4 spec) {
    vec4 ambient = material(side, CM_AMBIENT, vcol);
    vec4 diffuse = material(side, CM_DIFFUSE, vcol);
    vec4 specular = material(side, CM_SPECULAR, vcol);
    float shininess = side == 0 ? u.mat_shininess.x : u.mat_shininess.y;
    vec3 c = material(side, CM_EMISSION, vcol).rgb + ambient.rgb * u.scene_ambient.rgb;
    vec3 s = vec3(0.0);
    vec3 to_eye = LOCAL_VIEWER != 0 ? -normalize(eye.xyz) : vec3(0.0, 0.0, 1.0);
    // One block per enabled light, specialised by the key (positional, spot, specular):
    // llvmpipe runs every branch of a generic loop on every lane.
#define LI 0
#include "light_one.glsl"
#undef LI
#define LI 1
#include "light_one.glsl"
#undef LI
#define LI 2
#include "light_one.glsl"
#undef LI
#define LI 3
#include "light_one.glsl"
#undef LI
#define LI 4
#include "light_one.glsl"
#undef LI
#define LI 5
#include "light_one.glsl"
#undef LI
#define LI 6
#include "light_one.glsl"
#undef LI
#define LI 7
#include "light_one.glsl"
#undef LI
    color = vec4(clamp(c, 0.0, 1.0), clamp(diffuse.a, 0.0, 1.0));
    spec = vec4(clamp(s, 0.0, 1.0), 0.0);
}

void light_vertex(vec4 eye, vec3 n, vec4 vcol, out vec4 front, out vec4 front_spec, out vec4 back,
                  out vec4 back_spec) {
    light_side(0, eye, n, vcol, front, front_spec);
#if TWO_SIDE
    light_side(1, eye, -n, vcol, back, back_spec);
#else
    back = front;
    back_spec = front_spec;
#endif
}
