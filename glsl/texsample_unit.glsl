// One texture unit's texel: sample the unit's target and expand it per base format into
// tx[UI] (read by this unit's environment and by GL_COMBINE's crossbar).
// Included by ff.frag once per unit with UI, U_TARGET, U_CLAMP, U_EXPAND, U_SAMPLER, U_TC
// (the unit's coordinate varying), U_POLYCUBE and U_PCIDX (its polycube index sampler).
#if (SPRITE_UNITS & (1 << UI)) != 0
// GL_COORD_REPLACE: the point sprite coordinate (s, t, 0, 1) replaces the unit's.
#undef U_TC
#define U_TC vec4(sprite_coord, 0.0, 1.0)
#endif
#if U_TARGET == TARGET_2D && U_POLYCUBE != 0
    // PolyCube-Maps: (s, t, r) / q projected onto the polycube, the atlas sampled there with
    // gradients of that 3D coordinate (glsl/polycube.glsl).
#if (U_POLYCUBE & 128) != 0
    // The 2004 program's implicit level of detail (a comparison variant).
    t = polycube_sample_implicit(U_PCIDX, ivec3(u.polycube[2 * UI].xyz), ivec3(u.polycube[2 * UI + 1].xyz),
                                 U_SAMPLER, U_TC.xyz / U_TC.w, u.polycube[2 * UI].w, u.polycube[2 * UI + 1].w);
#else
    t = polycube_sample(U_PCIDX, ivec3(u.polycube[2 * UI].xyz), ivec3(u.polycube[2 * UI + 1].xyz), U_SAMPLER,
                        U_TC.xyz / U_TC.w, u.polycube[2 * UI].w, u.polycube[2 * UI + 1].w);
#endif
#elif U_TARGET == TARGET_2D || U_TARGET == TARGET_1D || U_TARGET == TARGET_3D || U_TARGET == TARGET_RECT
    {
        // Legacy GL_CLAMP on the projected coordinate: MIRROR_CLAMP*_EXT mirror it once
        // first (bits 4-6 for s, t, r), GL_CLAMP saturates it (bits 0-2); the LOD comes from
        // the unclamped coordinate (as Mesa's nir_lower_tex saturate_src does).
        vec4 tc = U_TC;
        vec3 str = tc.xyz / tc.w;
#if U_TARGET == TARGET_RECT
        // A rectangle is addressed in texels (ARB_texture_rectangle): normalised by its
        // size, GL_CLAMP's [0, w] becomes [0, 1] and the filters see the same texels.
        str.xy /= vec2(textureSize(U_SAMPLER, 0));
#endif
        vec3 cstr = str;
#if (U_CLAMP & 16) != 0
        cstr.x = abs(cstr.x);
#endif
#if (U_CLAMP & 32) != 0
        cstr.y = abs(cstr.y);
#endif
#if (U_CLAMP & 64) != 0
        cstr.z = abs(cstr.z);
#endif
#if (U_CLAMP & 1) != 0
        cstr.x = clamp(cstr.x, 0.0, 1.0);
#endif
#if (U_CLAMP & 2) != 0
        cstr.y = clamp(cstr.y, 0.0, 1.0);
#endif
#if (U_CLAMP & 4) != 0
        cstr.z = clamp(cstr.z, 0.0, 1.0);
#endif
#if U_TARGET == TARGET_1D
        // A 1D texture is a 2D image of height 1, read at its row's centre: no filter or
        // wrap in t reaches another row, and the LOD comes from s alone (GL 2.1 §3.8.8).
        t = textureGrad(U_SAMPLER, vec2(cstr.x, 0.5), vec2(dFdx(str.x), 0.0), vec2(dFdy(str.x), 0.0));
#elif U_CLAMP == 0 && U_TARGET == TARGET_RECT
        t = texture(U_SAMPLER, str.xy);
#elif U_CLAMP == 0
        t = textureProj(U_SAMPLER, tc);
#elif U_TARGET == TARGET_2D || U_TARGET == TARGET_RECT
        t = textureGrad(U_SAMPLER, cstr.xy, dFdx(str.xy), dFdy(str.xy));
#else
        t = textureGrad(U_SAMPLER, cstr, dFdx(str), dFdy(str));
#endif
#if U_SHADOW != 0 && U_TARGET != TARGET_3D
        {
            // ARB_shadow: the depth texture's texel compared with r (clamped to [0, 1] as
            // for fixed-point depth), then expanded as DEPTH_TEXTURE_MODE like the depth.
            float rr = clamp(str.z, 0.0, 1.0);
#if (U_SHADOW & 16) != 0
            // LINEAR: each of the four texels compared, the results weighted bilinearly
            // (what llvmpipe and Mesa's GL do: percentage-closer filtering).
#if U_TARGET == TARGET_1D
            vec2 gc = vec2(cstr.x, 0.5);
#else
            vec2 gc = cstr.xy;
#endif
            vec2 sz = vec2(textureSize(U_SAMPLER, 0));
            vec2 f = fract(gc * sz - 0.5);
            vec4 g = textureGather(U_SAMPLER, gc, 0);
            int fc = U_SHADOW & 15;
            vec4 c = vec4(shadow_cmp(rr, g.x, fc), shadow_cmp(rr, g.y, fc), shadow_cmp(rr, g.z, fc),
                          shadow_cmp(rr, g.w, fc));
#if U_TARGET == TARGET_1D
            t = vec4(mix(c.w, c.z, f.x));
#else
            t = vec4(mix(mix(c.w, c.z, f.x), mix(c.x, c.y, f.x), f.y));
#endif
#else
            t = vec4(shadow_cmp(rr, t.r, U_SHADOW & 15));
#endif
        }
#endif
    }
#elif U_TARGET == TARGET_CUBE
    {
        vec3 str = U_TC.xyz;
#if U_CLAMP != 0
        // GL_CLAMP on a cube map acts on the face coordinates, which the (non-seamless)
        // sampler clamps per face; CLAMP_TO_BORDER/EDGE selection is done on the sampler.
#endif
        // The implicit derivatives passed explicitly (Vulkan defines implicit LOD as these
        // gradients): lavapipe then filters in floating point with a per-pixel LOD, where an
        // implicit LOD with MIN != MAG and no mip-maps (the capture demos' NEAREST/LINEAR
        // cube maps) takes its 8-bit path split into two 4-wide halves, measured 1.6x the
        // cost of the sphere's shader (docs/PERFORMANCE.md, "Cube-map sampling on lavapipe").
        t = textureGrad(U_SAMPLER, str, dFdx(str), dFdy(str));
    }
#endif
#if U_TARGET != TARGET_NONE
    // The texel as its base format defines it (GL 2.1 table 3.15). The expansion is a
    // literal in the specialised variant, a uniform read in the general one.
    if (U_EXPAND == EXPAND_RGB) t.a = 1.0;
    else if (U_EXPAND == EXPAND_LUMINANCE) t = vec4(t.rrr, 1.0);
    else if (U_EXPAND == EXPAND_LUMINANCE_ALPHA) t = vec4(t.rrr, t.a);
    else if (U_EXPAND == EXPAND_INTENSITY) t = t.rrrr;
    else if (U_EXPAND == EXPAND_ALPHA) t = vec4(0.0, 0.0, 0.0, t.a);
    else if (U_EXPAND == EXPAND_RED) t = vec4(t.r, 0.0, 0.0, 1.0);
    else if (U_EXPAND == EXPAND_RG) t = vec4(t.rg, 0.0, 1.0);
    // GL_TEXTURE_SWIZZLE of the expanded texel (0 = identity; swz in ff.frag).
    if (U_SWZ != 0) t = swz(t, uint(U_SWZ));
    tx[UI] = t;
#endif
