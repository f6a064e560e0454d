// One texture unit: sample the unit's target, then apply the lowered environment.
// Included by ff.frag once per unit with UI, U_TARGET, U_ENV_RGB, U_ENV_A, U_CLAMP, U_EXPAND,
// U_SAMPLER and U_TC (the unit's coordinate varying).
#if U_TARGET == TARGET_2D
    {
        vec4 tc = U_TC;
#if U_CLAMP != 0
        // Legacy GL_CLAMP: saturate the projected coordinate, but take the LOD from the
        // unclamped one (as Mesa's nir_lower_tex saturate_src does).
        vec2 st = tc.xy / tc.w;
        vec2 cst = st;
#if (U_CLAMP & 1) != 0
        cst.x = clamp(cst.x, 0.0, 1.0);
#endif
#if (U_CLAMP & 2) != 0
        cst.y = clamp(cst.y, 0.0, 1.0);
#endif
        t = textureGrad(U_SAMPLER, cst, dFdx(st), dFdy(st));
#else
        t = textureProj(U_SAMPLER, tc);
#endif
    }
#elif U_TARGET == TARGET_CUBE
    {
        vec3 str = U_TC.xyz;
#if U_CLAMP != 0
        // GL_CLAMP on a cube map acts on the face coordinates, which the (non-seamless)
        // sampler clamps per face; CLAMP_TO_BORDER/EDGE selection is done on the sampler.
#endif
        t = texture(U_SAMPLER, str);
    }
#endif
#if U_TARGET != TARGET_NONE
    // The texel as its base format defines it (GL 2.1 table 3.15). The expansion and the
    // environment are literals in the specialised variant, uniform reads in the general one.
    if (U_EXPAND == EXPAND_RGB) t.a = 1.0;
    else if (U_EXPAND == EXPAND_LUMINANCE) t = vec4(t.rrr, 1.0);
    else if (U_EXPAND == EXPAND_LUMINANCE_ALPHA) t = vec4(t.rrr, t.a);
    else if (U_EXPAND == EXPAND_INTENSITY) t = t.rrrr;
    else if (U_EXPAND == EXPAND_ALPHA) t = vec4(0.0, 0.0, 0.0, t.a);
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
