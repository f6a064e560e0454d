// One texture unit's environment on the previous colour p: the legacy functions lowered
// per base format, or GL_COMBINE. Included by ff.frag once per unit with UI, U_TARGET,
// U_ENV_RGB, U_ENV_A, U_CMB and U_CMB_KEY, after every unit's texel is in tx[].
#if U_TARGET != TARGET_NONE
    t = tx[UI];
#if U_CMB
    p = cmb_apply(t, p, prim, u.env_color[UI], U_CMB_KEY);
#else
    {
        vec4 cc = u.env_color[UI];
        vec3 rgb;
        float a;
        if (U_ENV_RGB == ENV_RGB_PREV) rgb = p.rgb;
        else if (U_ENV_RGB == ENV_RGB_TEX) rgb = t.rgb;
        else if (U_ENV_RGB == ENV_RGB_MODULATE) rgb = p.rgb * t.rgb;
        else if (U_ENV_RGB == ENV_RGB_DECAL) rgb = mix(p.rgb, t.rgb, t.a);
        else if (U_ENV_RGB == ENV_RGB_BLEND) rgb = mix(p.rgb, cc.rgb, t.rgb);
        else rgb = min(p.rgb + t.rgb, vec3(1.0));
        if (U_ENV_A == ENV_A_PREV) a = p.a;
        else if (U_ENV_A == ENV_A_TEX) a = t.a;
        else if (U_ENV_A == ENV_A_MODULATE) a = p.a * t.a;
        else if (U_ENV_A == ENV_A_BLEND) a = mix(p.a, cc.a, t.a);
        else a = min(p.a + t.a, 1.0);
        p = vec4(rgb, a);
    }
#endif
#endif
