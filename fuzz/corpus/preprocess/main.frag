#version 450
#include "inc.glsl"
#if SB_A && !(SB_B || 0)
float x;
#elif SB_B
#include "sb:scene"
#else
float y;
#endif
#if (SB_A)
#include "../inc.glsl"
#endif