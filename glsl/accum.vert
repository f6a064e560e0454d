// The accumulation buffer's passes (ffvk-render accum.rs): one triangle over the target,
// the operation's value in the vertex colour.
#version 410
#extension GL_ARB_shading_language_420pack : require

layout(location = 0) in vec4 a_position;
layout(location = 1) in vec4 a_value;

layout(location = 0) flat out vec4 v_value;

void main() {
    gl_Position = a_position;
    v_value = a_value;
}
