#version 460
#include "broken_include.glsl"
layout(location = 0) out vec4 color;
void main() { color = broken(); }
