// One texture unit's coordinates: texgen per coordinate, then the texture matrix.
// Included by ff.vert once per unit with UI, U_IN, U_OUT, U_GEN0..3, U_TEXMAT, U_ENABLED and
// U_USES_TEXCOORD defined. The modes are literals in the specialised variant (only the chosen
// formula survives the driver's dead-code removal) and uniform reads in the general one.
#if U_ENABLED
    {
        bool all_gen = U_GEN0 != GEN_OFF && U_GEN1 != GEN_OFF && U_GEN2 != GEN_OFF && U_GEN3 != GEN_OFF;
#if U_USES_TEXCOORD
        tc = all_gen ? vec4(0.0, 0.0, 0.0, 1.0) : U_IN;
#else
        tc = vec4(0.0, 0.0, 0.0, 1.0);
#endif
        if (U_GEN0 == GEN_OBJECT) tc[0] = dot(u.obj_plane[UI * 4 + 0], a_position);
        else if (U_GEN0 == GEN_EYE) tc[0] = dot(u.eye_plane[UI * 4 + 0], eye);
#if NEEDS_NORMAL
        else if (U_GEN0 == GEN_SPHERE) tc[0] = refl.x / sphere_m + 0.5;
        else if (U_GEN0 == GEN_REFLECTION) tc[0] = refl[0];
        else if (U_GEN0 == GEN_NORMAL) tc[0] = n[0];
#endif
        if (U_GEN1 == GEN_OBJECT) tc[1] = dot(u.obj_plane[UI * 4 + 1], a_position);
        else if (U_GEN1 == GEN_EYE) tc[1] = dot(u.eye_plane[UI * 4 + 1], eye);
#if NEEDS_NORMAL
        else if (U_GEN1 == GEN_SPHERE) tc[1] = refl.y / sphere_m + 0.5;
        else if (U_GEN1 == GEN_REFLECTION) tc[1] = refl[1];
        else if (U_GEN1 == GEN_NORMAL) tc[1] = n[1];
#endif
        if (U_GEN2 == GEN_OBJECT) tc[2] = dot(u.obj_plane[UI * 4 + 2], a_position);
        else if (U_GEN2 == GEN_EYE) tc[2] = dot(u.eye_plane[UI * 4 + 2], eye);
#if NEEDS_NORMAL
        else if (U_GEN2 == GEN_REFLECTION) tc[2] = refl[2];
        else if (U_GEN2 == GEN_NORMAL) tc[2] = n[2];
#endif
        if (U_GEN3 == GEN_OBJECT) tc[3] = dot(u.obj_plane[UI * 4 + 3], a_position);
        else if (U_GEN3 == GEN_EYE) tc[3] = dot(u.eye_plane[UI * 4 + 3], eye);
        if (U_TEXMAT != 0) tc = u.texmat[UI] * tc;
        U_OUT = tc;
    }
#endif
