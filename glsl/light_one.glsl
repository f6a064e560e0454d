// Light LI's contribution (GL 2.1 eq. 2.5), included by lighting.glsl once per light.
// LIGHT_MASK, POSITIONAL_MASK, SPOT_MASK and SPECULAR come from the shader key: literals in the
// specialised variant (the driver keeps only the enabled lights' code), uniform reads in the
// general one.
// The specialised variant drops a disabled light's block in the preprocessor: its `if` of a
// literal false would be removed by the driver anyway, but glslang compiled it first and
// lavapipe translated it to NIR and optimised it away at every pipeline creation (with one
// light, 7 dead blocks: half the vertex SPIR-V, a fifth of a warm first frame's instructions;
// docs/PERFORMANCE.md). The general variant keeps all eight.
#ifndef UBER
#if ((LIGHT_MASK >> LI) & 1) == 0
#define FF_LIGHT_OFF
#endif
#endif
#ifndef FF_LIGHT_OFF
    if (((LIGHT_MASK >> LI) & 1) != 0) {
        vec4 lp = u.light_position[LI];
        vec3 vp;
        float att;
        if (((POSITIONAL_MASK >> LI) & 1) != 0) {
            vec3 d = lp.xyz / lp.w - eye.xyz / eye.w;
            float dist = length(d);
            vp = d / dist;
            vec3 k = u.light_atten[LI].xyz;
            att = 1.0 / (k.x + k.y * dist + k.z * dist * dist);
        } else {
            vp = normalize(lp.xyz);
            att = 1.0;
        }
        float spot = 1.0;
        if (((SPOT_MASK >> LI) & 1) != 0) {
            float sd = dot(-vp, normalize(u.light_spot[LI].xyz));
            spot = sd >= u.light_spot[LI].w ? pow(max(sd, 0.0), u.light_atten[LI].w) : 0.0;
        }
        float ndl = max(dot(n, vp), 0.0);
        vec3 term = ambient.rgb * u.light_ambient[LI].rgb + ndl * diffuse.rgb * u.light_diffuse[LI].rgb;
        vec3 spec_term = vec3(0.0);
        if (SPECULAR != 0) {
            if (ndl > 0.0) {
                vec3 h = normalize(vp + to_eye);
                float ndh = max(dot(n, h), 0.0);
                float f = shininess == 0.0 ? 1.0 : pow(ndh, shininess);
                spec_term = f * specular.rgb * u.light_specular[LI].rgb;
            }
        }
#if SEPARATE_SPECULAR
        c += att * spot * term;
        s += att * spot * spec_term;
#else
        c += att * spot * (term + spec_term);
#endif
    }
#endif
#undef FF_LIGHT_OFF
