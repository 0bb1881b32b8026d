#version 460
// The yardstick of the stages' roofline figures (bandwidth.h): a grid-stride copy of vec4s,
// the width of the path state's loads and stores, by as many threads as the device keeps busy.
layout(local_size_x = 256) in;

layout(std430, binding = 0) readonly buffer Source { vec4 source[]; };
layout(std430, binding = 1) writeonly buffer Target { vec4 target[]; };
layout(push_constant) uniform Push { uint count; } pc;

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint i = gl_GlobalInvocationID.x; i < pc.count; i += stride) target[i] = source[i];
}
