// GL 1.x per-vertex lighting (GL 2.1 §2.14.1, equation 2.5), front and back colours.

vec4 material(int side, int which, vec4 vertex_color) {
    // which: 1 ambient, 2 diffuse, 3 specular, 4 emission (COLOR_MATERIAL replaces it)
#if COLOR_MATERIAL
    bool face = ((COLOR_MATERIAL_FACES >> side) & 1) != 0;
    bool hit = (COLOR_MATERIAL == which) || (COLOR_MATERIAL == 5 && (which == 1 || which == 2));
    if (face && hit) return vertex_color;
#endif
    if (which == 1) return u.mat_ambient[side];
    if (which == 2) return u.mat_diffuse[side];
    if (which == 3) return u.mat_specular[side];
    return u.mat_emission[side];
}

void light_side(int side, vec4 eye, vec3 n, vec4 vcol, out vec4 color, out vec4 spec) {
    vec4 ambient = material(side, 1, vcol);
    vec4 diffuse = material(side, 2, vcol);
    vec4 specular = material(side, 3, vcol);
    float shininess = side == 0 ? u.mat_shininess.x : u.mat_shininess.y;
    vec3 c = material(side, 4, vcol).rgb + ambient.rgb * u.scene_ambient.rgb;
    vec3 s = vec3(0.0);
#if LOCAL_VIEWER
    vec3 to_eye = -normalize(eye.xyz);
#else
    vec3 to_eye = vec3(0.0, 0.0, 1.0);
#endif
    for (int i = 0; i < 8; i++) {
        if (((LIGHT_MASK >> i) & 1) == 0) continue;
        vec4 lp = u.light_position[i];
        vec3 vp;
        float att = 1.0;
        if (lp.w != 0.0) {
            vec3 d = lp.xyz / lp.w - eye.xyz / eye.w;
            float dist = length(d);
            vp = d / dist;
            vec3 k = u.light_atten[i].xyz;
            att = 1.0 / (k.x + k.y * dist + k.z * dist * dist);
        } else {
            vp = normalize(lp.xyz);
        }
        float spot = 1.0;
        if (u.light_spot[i].w > -1.5) {
            float sd = dot(-vp, normalize(u.light_spot[i].xyz));
            spot = sd >= u.light_spot[i].w ? pow(max(sd, 0.0), u.light_atten[i].w) : 0.0;
        }
        float ndl = max(dot(n, vp), 0.0);
        vec3 term = ambient.rgb * u.light_ambient[i].rgb + ndl * diffuse.rgb * u.light_diffuse[i].rgb;
        vec3 spec_term = vec3(0.0);
        if (ndl > 0.0) {
            vec3 h = normalize(vp + to_eye);
            float ndh = max(dot(n, h), 0.0);
            float f = shininess == 0.0 ? 1.0 : pow(ndh, shininess);
            spec_term = f * specular.rgb * u.light_specular[i].rgb;
        }
#if SEPARATE_SPECULAR
        c += att * spot * term;
        s += att * spot * spec_term;
#else
        c += att * spot * (term + spec_term);
#endif
    }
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
