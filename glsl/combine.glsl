// GL_COMBINE (GL 2.1 §3.8.13, tables 3.23-3.24; ARB_texture_env_crossbar, DOT3,
// ATI_texture_env_combine3 and NV_texture_env_combine4). The functions, sources and
// operands are codes from the key (U<i>_CMB_KEY), so after inlining each call folds to the
// selected terms.

// Every unit's expanded texel; zero for a unit that is off (as Mesa's dummy texel), which
// is what a crossbar source naming such a unit reads.
vec4 tx[8];

vec4 cmb_src(int s, vec4 t, vec4 prev, vec4 prim, vec4 cc) {
    if (s == CMB_SRC_TEXTURE) return t;
    if (s == CMB_SRC_CONSTANT) return cc;
    if (s == CMB_SRC_PRIMARY_COLOR) return prim;
    if (s == CMB_SRC_PREVIOUS) return prev;
    if (s == CMB_SRC_ZERO) return vec4(0.0);
    if (s == CMB_SRC_ONE) return vec4(1.0);
    return tx[clamp(s - CMB_SRC_TEXTURE0, 0, 7)];
}

vec3 cmb_rgb_arg(int s, int op, vec4 t, vec4 prev, vec4 prim, vec4 cc) {
    vec4 v = cmb_src(s, t, prev, prim, cc);
    if (op == CMB_OP_SRC_COLOR) return v.rgb;
    if (op == CMB_OP_ONE_MINUS_SRC_COLOR) return 1.0 - v.rgb;
    if (op == CMB_OP_SRC_ALPHA) return v.aaa;
    return vec3(1.0 - v.a);
}

float cmb_a_arg(int s, int op, vec4 t, vec4 prev, vec4 prim, vec4 cc) {
    float v = cmb_src(s, t, prev, prim, cc).a;
    return op == CMB_OP_SRC_ALPHA ? v : 1.0 - v;
}

vec3 cmb_func(int f, vec3 a0, vec3 a1, vec3 a2, vec3 a3, bool four) {
    if (f == CMB_REPLACE) return a0;
    if (f == CMB_MODULATE) return a0 * a1;
    // NV_texture_env_combine4 (TEXTURE_ENV_MODE COMBINE4_NV): sums of two products.
    if (four && f == CMB_ADD) return a0 * a1 + a2 * a3;
    if (four && f == CMB_ADD_SIGNED) return a0 * a1 + a2 * a3 - 0.5;
    if (f == CMB_ADD) return a0 + a1;
    if (f == CMB_ADD_SIGNED) return a0 + a1 - 0.5;
    if (f == CMB_INTERPOLATE) return a0 * a2 + a1 * (1.0 - a2);
    if (f == CMB_SUBTRACT) return a0 - a1;
    if (f == CMB_MODULATE_ADD_ATI) return a0 * a2 + a1;
    if (f == CMB_MODULATE_SIGNED_ADD_ATI) return a0 * a2 + a1 - 0.5;
    if (f == CMB_MODULATE_SUBTRACT_ATI) return a0 * a2 - a1;
    // The DOT3 functions.
    return vec3(4.0 * dot(a0 - 0.5, a1 - 0.5));
}

float cmb_func(int f, float a0, float a1, float a2, float a3, bool four) {
    return cmb_func(f, vec3(a0), vec3(a1), vec3(a2), vec3(a3), four).x;
}

// One unit's combiner on the previous colour: RGB and alpha apart, scaled, then clamped
// (DOT3_RGBA writes its dot product to alpha too, scaled by ALPHA_SCALE, as Mesa does).
// Unread arguments are ZERO in the key, so they fold away.
vec4 cmb_apply(vec4 t, vec4 prev, vec4 prim, vec4 cc, int frgb, int fa, int s0, int s1, int s2, int s3,
               int o0, int o1, int o2, int o3, int sa0, int sa1, int sa2, int sa3, int oa0, int oa1, int oa2,
               int oa3, int rgb_shift, int a_shift, int four) {
    vec3 rgb = cmb_func(frgb, cmb_rgb_arg(s0, o0, t, prev, prim, cc), cmb_rgb_arg(s1, o1, t, prev, prim, cc),
                        cmb_rgb_arg(s2, o2, t, prev, prim, cc), cmb_rgb_arg(s3, o3, t, prev, prim, cc), four != 0);
    float a = cmb_func(fa, cmb_a_arg(sa0, oa0, t, prev, prim, cc), cmb_a_arg(sa1, oa1, t, prev, prim, cc),
                       cmb_a_arg(sa2, oa2, t, prev, prim, cc), cmb_a_arg(sa3, oa3, t, prev, prim, cc), four != 0);
    if (frgb == CMB_DOT3_RGBA || frgb == CMB_DOT3_RGBA_EXT) a = rgb.r;
    return clamp(vec4(rgb * float(1 << rgb_shift), a * float(1 << a_shift)), 0.0, 1.0);
}
