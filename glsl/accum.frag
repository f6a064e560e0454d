// The accumulation buffer's passes, Mesa's arithmetic (main/accum.c) in its 16-bit units:
// ACCUM_PASS 0 reads the colour buffer (GL_LOAD, GL_ACCUM: trunc(colour × value × 32767),
// added by blending for GL_ACCUM), 1 writes the vertex value (clear, GL_ADD, GL_MULT by
// blending), 2 returns the accumulation × value / 32767 into the colour buffer.
#version 410
#extension GL_ARB_shading_language_420pack : require

layout(location = 0) flat in vec4 v_value;
layout(location = 0) out vec4 o_color;

#if ACCUM_PASS == 1
void main() {
    o_color = v_value;
}
#else
// The colour buffer (pass 0) or the accumulation buffer (pass 2), same size as the target.
layout(set = 0, binding = 1) uniform sampler2D u_source;

void main() {
    vec4 s = texelFetch(u_source, ivec2(gl_FragCoord.xy), 0);
#if ACCUM_PASS == 0
    o_color = trunc(s * v_value.x);
#else
    o_color = s * v_value.x;
#endif
}
#endif
