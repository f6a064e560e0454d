// One texture unit's coordinates: texgen per coordinate, then the texture matrix.
// Included by ff.vert once per unit with UI, U_IN, U_OUT, U_GEN0..3, U_TEXMAT, U_ENABLED defined.
// Modes are preprocessor constants, so only the chosen formula is compiled.
#if U_ENABLED
#if U_GEN0 != GEN_OFF && U_GEN1 != GEN_OFF && U_GEN2 != GEN_OFF && U_GEN3 != GEN_OFF
    tc = vec4(0.0, 0.0, 0.0, 1.0);
#else
    tc = U_IN;
#endif
#if U_GEN0 == GEN_OBJECT
    tc[0] = dot(u.obj_plane[UI * 4 + 0], a_position);
#elif U_GEN0 == GEN_EYE
    tc[0] = dot(u.eye_plane[UI * 4 + 0], eye);
#elif U_GEN0 == GEN_SPHERE
    tc[0] = refl.x / sphere_m + 0.5;
#elif U_GEN0 == GEN_REFLECTION
    tc[0] = refl[0];
#elif U_GEN0 == GEN_NORMAL
    tc[0] = n[0];
#endif
#if U_GEN1 == GEN_OBJECT
    tc[1] = dot(u.obj_plane[UI * 4 + 1], a_position);
#elif U_GEN1 == GEN_EYE
    tc[1] = dot(u.eye_plane[UI * 4 + 1], eye);
#elif U_GEN1 == GEN_SPHERE
    tc[1] = refl.y / sphere_m + 0.5;
#elif U_GEN1 == GEN_REFLECTION
    tc[1] = refl[1];
#elif U_GEN1 == GEN_NORMAL
    tc[1] = n[1];
#endif
#if U_GEN2 == GEN_OBJECT
    tc[2] = dot(u.obj_plane[UI * 4 + 2], a_position);
#elif U_GEN2 == GEN_EYE
    tc[2] = dot(u.eye_plane[UI * 4 + 2], eye);
#elif U_GEN2 == GEN_REFLECTION
    tc[2] = refl[2];
#elif U_GEN2 == GEN_NORMAL
    tc[2] = n[2];
#endif
#if U_GEN3 == GEN_OBJECT
    tc[3] = dot(u.obj_plane[UI * 4 + 3], a_position);
#elif U_GEN3 == GEN_EYE
    tc[3] = dot(u.eye_plane[UI * 4 + 3], eye);
#endif
#if U_TEXMAT
    tc = u.texmat[UI] * tc;
#endif
    U_OUT = tc;
#endif
