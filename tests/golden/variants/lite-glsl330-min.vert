#version 330
uniform vec3 u_forward;
uniform float u_focal;
uniform vec3 u_right;
uniform float u_aspect;
uniform vec3 u_up;
out vec3 v_ray;
layout(location=0)in vec2 a_pos;
void main(){v_ray=((u_forward*u_focal)+(u_right*(u_aspect*a_pos.x)))+(u_up*a_pos.y);gl_Position=vec4(a_pos,0.,1.);}
