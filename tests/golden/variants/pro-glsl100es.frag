#version 100
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
precision highp int;
#else
precision mediump float;
precision mediump int;
#endif

struct Hit
{
    float t;
    vec3 normal;
    int material;
    vec2 uv;
    vec3 tangent;
    float scale;
};

struct Ray
{
    vec3 origin;
    vec3 dir;
};

struct Material
{
    vec3 albedo;
    float kind;
    float specular;
    float shininess;
    int _texture;
    int normal_map;
};

struct Pending
{
    Ray ray;
    vec3 coeff;
};

uniform highp sampler2D t_sky;
uniform highp sampler2D t_checker;
uniform highp sampler2D t_earth;
uniform highp sampler2D t_earth_normal;
uniform highp sampler2D t_moon;
uniform highp sampler2D t_moon_normal;
uniform int cfg_color_mode;
uniform vec3 u_eye;
uniform float u_time;
uniform int cfg_shadows;
uniform int cfg_glow;
uniform int cfg_normal_maps;
uniform int cfg_depth;

varying vec3 v_ray;

Ray sb_camera_ray(vec3 canvas_ray)
{
    return Ray(u_eye, normalize(canvas_ray));
}

Hit sb_no_hit()
{
    return Hit(1e+30, vec3(0.0, 1.0, 0.0), -1, vec2(0.0), vec3(1.0, 0.0, 0.0), 0.0);
}

mat4 sb_sphere_group_at(int i)
{
    if (i < 13)
    {
        if (i < 6)
        {
            if (i < 3)
            {
                if (i < 1)
                {
                    return mat4(vec4(0.0, -1.4, -12.0, 1.5), vec4(3.2, -2.0, -10.8, 1.0), vec4(-2.8, -2.0, -10.0, 1.0), vec4(1.6, -2.4, -8.4, 0.6));
                }
                else
                {
                    if (i < 2)
                    {
                        return mat4(vec4(-4.5, -2.2, -14.0, 0.8), vec4(-0.4, -2.5, -7.8, 0.5), vec4(-1.8, -2.6, -7.2, 0.4), vec4(11.5, -4.15, -12.0, 0.35));
                    }
                    else
                    {
                        return mat4(vec4(13.64, -3.975, -10.716, 0.525), vec4(11.409, -4.05, -10.559, 0.45), vec4(13.371, -4.125, -9.017, 0.375), vec4(11.139, -3.95, -9.14, 0.55));
                    }
                }
            }
            else
            {
                if (i < 4)
                {
                    return mat4(vec4(12.892, -4.025, -7.365, 0.475), vec4(10.692, -4.1, -7.767, 0.4), vec4(12.209, -3.925, -5.785, 0.575), vec4(10.078, -4.0, -6.46, 0.5));
                }
                else
                {
                    if (i < 5)
                    {
                        return mat4(vec4(11.334, -4.075, -4.304, 0.425), vec4(9.304, -4.15, -5.24, 0.35), vec4(10.28, -3.975, -2.944, 0.525), vec4(8.383, -4.05, -4.128, 0.45));
                    }
                    else
                    {
                        return mat4(vec4(9.064, -4.125, -1.727, 0.375), vec4(7.33, -3.95, -3.139, 0.55), vec4(7.705, -4.025, -0.672, 0.475), vec4(6.162, -4.1, -2.29, 0.4));
                    }
                }
            }
        }
        else
        {
            if (i < 9)
            {
                if (i < 7)
                {
                    return mat4(vec4(6.225, -3.925, 0.204, 0.575), vec4(4.896, -4.0, -1.594, 0.5), vec4(4.646, -4.075, 0.888, 0.425), vec4(3.554, -4.15, -1.063, 0.35));
                }
                else
                {
                    if (i < 8)
                    {
                        return mat4(vec4(2.994, -3.975, 1.369, 0.525), vec4(2.155, -4.05, -0.704, 0.45), vec4(1.295, -4.125, 1.639, 0.375), vec4(0.722, -3.95, -0.523, 0.55));
                    }
                    else
                    {
                        return mat4(vec4(-0.425, -4.025, 1.693, 0.475), vec4(-0.722, -4.1, -0.523, 0.4), vec4(-2.138, -3.925, 1.532, 0.575), vec4(-2.155, -4.0, -0.704, 0.5));
                    }
                }
            }
            else
            {
                if (i < 11)
                {
                    if (i < 10)
                    {
                        return mat4(vec4(-3.817, -4.075, 1.158, 0.425), vec4(-3.554, -4.15, -1.063, 0.35), vec4(-5.436, -3.975, 0.576, 0.525), vec4(-4.896, -4.05, -1.594, 0.45));
                    }
                    else
                    {
                        return mat4(vec4(-6.969, -4.125, -0.205, 0.375), vec4(-6.162, -3.95, -2.29, 0.55), vec4(-8.392, -4.025, -1.171, 0.475), vec4(-7.33, -4.1, -3.139, 0.4));
                    }
                }
                else
                {
                    if (i < 12)
                    {
                        return mat4(vec4(-9.683, -3.925, -2.309, 0.575), vec4(-8.383, -4.0, -4.128, 0.5), vec4(-10.822, -4.075, -3.599, 0.425), vec4(-9.304, -4.15, -5.24, 0.35));
                    }
                    else
                    {
                        return mat4(vec4(-11.789, -3.975, -5.021, 0.525), vec4(-10.078, -4.05, -6.46, 0.45), vec4(-12.571, -4.125, -6.554, 0.375), vec4(-10.692, -3.95, -7.767, 0.55));
                    }
                }
            }
        }
    }
    else
    {
        if (i < 20)
        {
            if (i < 16)
            {
                if (i < 14)
                {
                    return mat4(vec4(-13.154, -4.025, -8.172, 0.475), vec4(-11.139, -4.1, -9.14, 0.4), vec4(-13.53, -3.925, -9.851, 0.575), vec4(-11.409, -4.0, -10.559, 0.5));
                }
                else
                {
                    if (i < 15)
                    {
                        return mat4(vec4(-13.693, -4.075, -11.564, 0.425), vec4(-11.5, -4.15, -12.0, 0.35), vec4(-13.64, -3.975, -13.284, 0.525), vec4(-11.409, -4.05, -13.441, 0.45));
                    }
                    else
                    {
                        return mat4(vec4(-13.371, -4.125, -14.983, 0.375), vec4(-11.139, -3.95, -14.86, 0.55), vec4(-12.892, -4.025, -16.635, 0.475), vec4(-10.692, -4.1, -16.233, 0.4));
                    }
                }
            }
            else
            {
                if (i < 18)
                {
                    if (i < 17)
                    {
                        return mat4(vec4(-12.209, -3.925, -18.215, 0.575), vec4(-10.078, -4.0, -17.54, 0.5), vec4(-11.334, -4.075, -19.696, 0.425), vec4(-9.304, -4.15, -18.76, 0.35));
                    }
                    else
                    {
                        return mat4(vec4(-10.28, -3.975, -21.056, 0.525), vec4(-8.383, -4.05, -19.872, 0.45), vec4(-9.064, -4.125, -22.273, 0.375), vec4(-7.33, -3.95, -20.861, 0.55));
                    }
                }
                else
                {
                    if (i < 19)
                    {
                        return mat4(vec4(-7.705, -4.025, -23.328, 0.475), vec4(-6.162, -4.1, -21.71, 0.4), vec4(-6.225, -3.925, -24.204, 0.575), vec4(-4.896, -4.0, -22.406, 0.5));
                    }
                    else
                    {
                        return mat4(vec4(-4.646, -4.075, -24.888, 0.425), vec4(-3.554, -4.15, -22.937, 0.35), vec4(-2.994, -3.975, -25.369, 0.525), vec4(-2.155, -4.05, -23.296, 0.45));
                    }
                }
            }
        }
        else
        {
            if (i < 23)
            {
                if (i < 21)
                {
                    return mat4(vec4(-1.295, -4.125, -25.639, 0.375), vec4(-0.722, -3.95, -23.477, 0.55), vec4(0.425, -4.025, -25.693, 0.475), vec4(0.722, -4.1, -23.477, 0.4));
                }
                else
                {
                    if (i < 22)
                    {
                        return mat4(vec4(2.138, -3.925, -25.532, 0.575), vec4(2.155, -4.0, -23.296, 0.5), vec4(3.817, -4.075, -25.158, 0.425), vec4(3.554, -4.15, -22.937, 0.35));
                    }
                    else
                    {
                        return mat4(vec4(5.436, -3.975, -24.576, 0.525), vec4(4.896, -4.05, -22.406, 0.45), vec4(6.969, -4.125, -23.795, 0.375), vec4(6.162, -3.95, -21.71, 0.55));
                    }
                }
            }
            else
            {
                if (i < 25)
                {
                    if (i < 24)
                    {
                        return mat4(vec4(8.392, -4.025, -22.829, 0.475), vec4(7.33, -4.1, -20.861, 0.4), vec4(9.683, -3.925, -21.691, 0.575), vec4(8.383, -4.0, -19.872, 0.5));
                    }
                    else
                    {
                        return mat4(vec4(10.822, -4.075, -20.401, 0.425), vec4(9.304, -4.15, -18.76, 0.35), vec4(11.789, -3.975, -18.979, 0.525), vec4(10.078, -4.05, -17.54, 0.45));
                    }
                }
                else
                {
                    if (i < 26)
                    {
                        return mat4(vec4(12.571, -4.125, -17.446, 0.375), vec4(10.692, -3.95, -16.233, 0.55), vec4(13.154, -4.025, -15.828, 0.475), vec4(11.139, -4.1, -14.86, 0.4));
                    }
                    else
                    {
                        return mat4(vec4(13.53, -3.925, -14.149, 0.575), vec4(11.409, -4.0, -13.441, 0.5), vec4(13.693, -4.075, -12.436, 0.425), vec4(-30.0, 22.0, -72.0, 5.0));
                    }
                }
            }
        }
    }
}

vec3 sb_ray_point(vec3 f, vec3 dir, float s)
{
    float as = abs(s);
    float _2683 = 0.0;
    if (as < 2048.0)
    {
        _2683 = 1.0;
    }
    else
    {
        float _2690 = 0.0;
        if (as < 32768.0)
        {
            _2690 = 16.0;
        }
        else
        {
            _2690 = (as < 524288.0) ? 256.0 : 4096.0;
        }
        _2683 = _2690;
    }
    float q = _2683;
    float s_hi = floor(s / q) * q;
    vec3 d_hi = floor(dir * 4096.0) * 0.00024414062;
    return (f + (d_hi * s_hi)) + (((dir - d_hi) * s_hi) + (dir * (s - s_hi)));
}

float sb_sphere_roots(vec3 f, vec3 perp, float b, float r2, float t_min)
{
    float disc = r2 - dot(perp, perp);
    float t = 1e+30;
    if (disc >= 0.0)
    {
        float c = dot(f, f) - r2;
        float q = b + (((b >= 0.0) ? 1.0 : (-1.0)) * sqrt(disc));
        float _2764 = 0.0;
        if (q != 0.0)
        {
            _2764 = c / q;
        }
        else
        {
            _2764 = 0.0;
        }
        float t0 = _2764;
        float t1 = q;
        float near_t = min(t0, t1);
        float far_t = max(t0, t1);
        float _2785 = 0.0;
        if (near_t > t_min)
        {
            _2785 = near_t;
        }
        else
        {
            _2785 = (far_t > t_min) ? far_t : 1e+30;
        }
        t = _2785;
    }
    return t;
}

float sb_hit_sphere(Ray ray, vec4 sphere, float t_min)
{
    vec3 f = ray.origin - sphere.xyz;
    float b = -dot(f, ray.dir);
    return sb_sphere_roots(f, sb_ray_point(f, ray.dir, b), b, sphere.w * sphere.w, t_min);
}

bool sb_nearer(float t, float best_t, float origin_scale)
{
    return t < (best_t - (3.8146973e-06 * max(best_t, origin_scale)));
}

void sb_record(inout Hit hit, float t, vec3 normal, int material, vec2 uv, vec3 tangent)
{
    hit.t = t;
    hit.normal = normal;
    hit.material = material;
    hit.uv = uv;
    hit.tangent = tangent;
    hit.scale = 0.0;
}

void sb_record_sphere(inout Hit hit, Ray ray, float t, vec4 sphere, int material)
{
    sb_record(hit, t, ((ray.origin + (ray.dir * t)) - sphere.xyz) / vec3(sphere.w), material, vec2(-1.0), vec3(0.0));
    hit.scale = sphere.w;
}

int sb_sphere_mat_at(int i)
{
    if (i < 54)
    {
        if (i < 27)
        {
            if (i < 13)
            {
                if (i < 6)
                {
                    if (i < 3)
                    {
                        if (i == 0)
                        {
                            return 2;
                        }
                        if (i == 1)
                        {
                            return 5;
                        }
                        return 4;
                    }
                    if (i == 3)
                    {
                        return 7;
                    }
                    if (i == 4)
                    {
                        return 11;
                    }
                    return 0;
                }
                if (i < 9)
                {
                    if (i == 6)
                    {
                        return 13;
                    }
                    if (i == 7)
                    {
                        return 11;
                    }
                    return 5;
                }
                if (i == 9)
                {
                    return 7;
                }
                if (i == 10)
                {
                    return 10;
                }
                if (i == 11)
                {
                    return 14;
                }
                return 13;
            }
            if (i < 20)
            {
                if (i < 16)
                {
                    if (i == 13)
                    {
                        return 0;
                    }
                    if (i == 14)
                    {
                        return 6;
                    }
                    return 11;
                }
                if (i == 16)
                {
                    return 5;
                }
                if (i == 17)
                {
                    return 7;
                }
                if (i == 18)
                {
                    return 10;
                }
                return 14;
            }
            if (i < 23)
            {
                if (i == 20)
                {
                    return 13;
                }
                if (i == 21)
                {
                    return 0;
                }
                return 6;
            }
            if (i == 23)
            {
                return 11;
            }
            if (i == 24)
            {
                return 5;
            }
            if (i == 25)
            {
                return 7;
            }
            return 10;
        }
        if (i < 40)
        {
            if (i < 33)
            {
                if (i < 30)
                {
                    if (i == 27)
                    {
                        return 14;
                    }
                    if (i == 28)
                    {
                        return 13;
                    }
                    return 0;
                }
                if (i == 30)
                {
                    return 6;
                }
                if (i == 31)
                {
                    return 11;
                }
                return 5;
            }
            if (i < 36)
            {
                if (i == 33)
                {
                    return 7;
                }
                if (i == 34)
                {
                    return 10;
                }
                return 14;
            }
            if (i == 36)
            {
                return 13;
            }
            if (i == 37)
            {
                return 0;
            }
            if (i == 38)
            {
                return 6;
            }
            return 11;
        }
        if (i < 47)
        {
            if (i < 43)
            {
                if (i == 40)
                {
                    return 5;
                }
                if (i == 41)
                {
                    return 7;
                }
                return 10;
            }
            if (i == 43)
            {
                return 14;
            }
            if (i == 44)
            {
                return 13;
            }
            if (i == 45)
            {
                return 0;
            }
            return 6;
        }
        if (i < 50)
        {
            if (i == 47)
            {
                return 11;
            }
            if (i == 48)
            {
                return 5;
            }
            return 7;
        }
        if (i == 50)
        {
            return 10;
        }
        if (i == 51)
        {
            return 14;
        }
        if (i == 52)
        {
            return 13;
        }
        return 0;
    }
    if (i < 81)
    {
        if (i < 67)
        {
            if (i < 60)
            {
                if (i < 57)
                {
                    if (i == 54)
                    {
                        return 6;
                    }
                    if (i == 55)
                    {
                        return 11;
                    }
                    return 5;
                }
                if (i == 57)
                {
                    return 7;
                }
                if (i == 58)
                {
                    return 10;
                }
                return 14;
            }
            if (i < 63)
            {
                if (i == 60)
                {
                    return 13;
                }
                if (i == 61)
                {
                    return 0;
                }
                return 6;
            }
            if (i == 63)
            {
                return 11;
            }
            if (i == 64)
            {
                return 5;
            }
            if (i == 65)
            {
                return 7;
            }
            return 10;
        }
        if (i < 74)
        {
            if (i < 70)
            {
                if (i == 67)
                {
                    return 14;
                }
                if (i == 68)
                {
                    return 13;
                }
                return 0;
            }
            if (i == 70)
            {
                return 6;
            }
            if (i == 71)
            {
                return 11;
            }
            if (i == 72)
            {
                return 5;
            }
            return 7;
        }
        if (i < 77)
        {
            if (i == 74)
            {
                return 10;
            }
            if (i == 75)
            {
                return 14;
            }
            return 13;
        }
        if (i == 77)
        {
            return 0;
        }
        if (i == 78)
        {
            return 6;
        }
        if (i == 79)
        {
            return 11;
        }
        return 5;
    }
    if (i < 94)
    {
        if (i < 87)
        {
            if (i < 84)
            {
                if (i == 81)
                {
                    return 7;
                }
                if (i == 82)
                {
                    return 10;
                }
                return 14;
            }
            if (i == 84)
            {
                return 13;
            }
            if (i == 85)
            {
                return 0;
            }
            return 6;
        }
        if (i < 90)
        {
            if (i == 87)
            {
                return 11;
            }
            if (i == 88)
            {
                return 5;
            }
            return 7;
        }
        if (i == 90)
        {
            return 10;
        }
        if (i == 91)
        {
            return 14;
        }
        if (i == 92)
        {
            return 13;
        }
        return 0;
    }
    if (i < 101)
    {
        if (i < 97)
        {
            if (i == 94)
            {
                return 6;
            }
            if (i == 95)
            {
                return 11;
            }
            return 5;
        }
        if (i == 97)
        {
            return 7;
        }
        if (i == 98)
        {
            return 10;
        }
        if (i == 99)
        {
            return 14;
        }
        return 13;
    }
    if (i < 104)
    {
        if (i == 101)
        {
            return 0;
        }
        if (i == 102)
        {
            return 6;
        }
        return 11;
    }
    if (i == 104)
    {
        return 5;
    }
    if (i == 105)
    {
        return 7;
    }
    if (i == 106)
    {
        return 10;
    }
    return 12;
}

vec4 sb_moving_base_at(int i)
{
    if (i == 0)
    {
        return vec4(0.0, -0.8, -12.0, 0.4);
    }
    return vec4(4.8, -1.5, -14.5, 0.8);
}

vec4 sb_moving_u_at(int i)
{
    if (i == 0)
    {
        return vec4(2.6, 0.0, 0.0, 0.31415927);
    }
    return vec4(0.0, 0.0, 0.0, 1.5707964);
}

vec4 sb_moving_v_at(int i)
{
    if (i == 0)
    {
        return vec4(0.0, 0.0, -2.6, 0.0);
    }
    return vec4(0.0, 0.6, 0.0, 0.0);
}

vec4 sb_sphere_row(vec3 centre, float radius)
{
    return vec4(centre, radius);
}

vec4 sb_moving_sphere(int i)
{
    vec4 base = sb_moving_base_at(i);
    vec4 u = sb_moving_u_at(i);
    vec4 v = sb_moving_v_at(i);
    float angle = (u.w * u_time) + v.w;
    return sb_sphere_row((base.xyz + (u.xyz * cos(angle))) + (v.xyz * sin(angle)), base.w);
}

int sb_moving_mat_at(int i)
{
    if (i == 0)
    {
        return 8;
    }
    return 6;
}

vec4 sb_plane_at(int i)
{
    return vec4(0.0, 1.0, 0.0, -4.5);
}

float sb_hit_plane(Ray ray, vec4 plane, float t_min)
{
    float denom = dot(plane.xyz, ray.dir);
    float t = 1e+30;
    if (abs(denom) > 1e-12)
    {
        float tp = (plane.w - dot(plane.xyz, ray.origin)) / denom;
        t = (tp > t_min) ? tp : 1e+30;
    }
    return t;
}

vec4 sb_plane_u_at(int i)
{
    return vec4(0.0, 0.0, 0.25, 3.0);
}

vec4 sb_plane_v_at(int i)
{
    return vec4(0.25, 0.0, 0.0, 0.0);
}

int sb_plane_mat_at(int i)
{
    return 1;
}

vec3 sb_disc_n_at(int i)
{
    return vec3(0.0, 1.0, 0.0);
}

vec4 sb_disc_at(int i)
{
    return vec4(0.0, -3.0, -12.0, 9.0);
}

float sb_hit_disc(Ray ray, vec4 centre_radius, vec3 normal, float t_min)
{
    float t = sb_hit_plane(ray, vec4(normal, dot(normal, centre_radius.xyz)), t_min);
    if (t < 1e+30)
    {
        vec3 q = (ray.origin - centre_radius.xyz) + (ray.dir * t);
        t = (dot(q, q) <= (centre_radius.w * centre_radius.w)) ? t : 1e+30;
    }
    return t;
}

int sb_disc_mat_at(int i)
{
    return 3;
}

mat3 sb_tri_at(int i)
{
    if (i < 7)
    {
        if (i < 3)
        {
            if (i == 0)
            {
                return mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 0.0, 0.0), vec3(9.0, 5.0, 0.0));
            }
            if (i == 1)
            {
                return mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 5.0, 0.0), vec3(0.0, 5.0, 0.0));
            }
            return mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 2.6, 0.0), vec3(2.6, 2.6, 0.0));
        }
        if (i == 3)
        {
            return mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 2.6, 0.0), vec3(2.6, 0.0, 0.0));
        }
        if (i == 4)
        {
            return mat3(vec3(-7.8, -2.7, -11.7), vec3(2.6, 0.0, 0.0), vec3(2.6, 2.6, 0.0));
        }
        if (i == 5)
        {
            return mat3(vec3(-7.8, -2.7, -11.7), vec3(2.6, 2.6, 0.0), vec3(0.0, 2.6, 0.0));
        }
        return mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 0.0, 0.0), vec3(2.6, 0.0, 2.6));
    }
    if (i < 10)
    {
        if (i == 7)
        {
            return mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 0.0, 2.6), vec3(0.0, 0.0, 2.6));
        }
        if (i == 8)
        {
            return mat3(vec3(-7.8, -0.1, -14.3), vec3(0.0, 0.0, 2.6), vec3(2.6, 0.0, 2.6));
        }
        return mat3(vec3(-7.8, -0.1, -14.3), vec3(2.6, 0.0, 2.6), vec3(2.6, 0.0, 0.0));
    }
    if (i == 10)
    {
        return mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 0.0, 2.6), vec3(0.0, 2.6, 2.6));
    }
    if (i == 11)
    {
        return mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 2.6, 2.6), vec3(0.0, 2.6, 0.0));
    }
    if (i == 12)
    {
        return mat3(vec3(-5.2, -2.7, -14.3), vec3(0.0, 2.6, 0.0), vec3(0.0, 2.6, 2.6));
    }
    return mat3(vec3(-5.2, -2.7, -14.3), vec3(0.0, 2.6, 2.6), vec3(0.0, 0.0, 2.6));
}

vec3 sb_permute(vec3 v, int kz)
{
    vec3 _2948 = vec3(0.0);
    if (kz == 0)
    {
        _2948 = v.yzx;
    }
    else
    {
        vec3 _2956 = vec3(0.0);
        if (kz == 1)
        {
            _2956 = v.zxy;
        }
        else
        {
            _2956 = v;
        }
        _2948 = _2956;
    }
    return _2948;
}

float sb_edge(vec2 p, vec2 q)
{
    bool _2972 = p.x > q.x;
    bool _2989 = false;
    if (!_2972)
    {
        bool _2980 = p.x == q.x;
        bool _2988 = false;
        if (_2980)
        {
            _2988 = p.y > q.y;
        }
        else
        {
            _2988 = _2980;
        }
        _2989 = _2988;
    }
    else
    {
        _2989 = _2972;
    }
    bool swap = _2989;
    vec2 lo = swap ? q : p;
    vec2 hi = swap ? p : q;
    float e = (lo.x * hi.y) - (lo.y * hi.x);
    float _3016 = 0.0;
    if (swap)
    {
        _3016 = -e;
    }
    else
    {
        _3016 = e;
    }
    return _3016;
}

float sb_hit_triangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min)
{
    vec3 ad = abs(ray.dir);
    int _3036 = 0;
    if (ad.x > ad.y)
    {
        _3036 = (ad.x > ad.z) ? 0 : 2;
    }
    else
    {
        _3036 = (ad.y > ad.z) ? 1 : 2;
    }
    int kz = _3036;
    vec3 d = sb_permute(ray.dir, kz);
    vec3 a = sb_permute(v0 - ray.origin, kz);
    vec3 b = a + sb_permute(e1, kz);
    vec3 c = a + sb_permute(e2, kz);
    if (d.z < 0.0)
    {
        d = d.yxz;
        a = a.yxz;
        b = b.yxz;
        c = c.yxz;
    }
    float sx = d.x / d.z;
    float sy = d.y / d.z;
    float sz = 1.0 / d.z;
    vec2 a2 = a.xy - (vec2(sx, sy) * a.z);
    vec2 b2 = b.xy - (vec2(sx, sy) * b.z);
    vec2 c2 = c.xy - (vec2(sx, sy) * c.z);
    float u = sb_edge(c2, b2);
    float v = sb_edge(a2, c2);
    float w = sb_edge(b2, a2);
    float t = 1e+30;
    bool _3171 = ((u < 0.0) || (v < 0.0)) || (w < 0.0);
    bool _3182 = false;
    if (_3171)
    {
        _3182 = ((u > 0.0) || (v > 0.0)) || (w > 0.0);
    }
    else
    {
        _3182 = _3171;
    }
    bool outside = _3182;
    float det = (u + v) + w;
    if ((!outside) && (det != 0.0))
    {
        float tt = ((((u * a.z) + (v * b.z)) + (w * c.z)) * sz) / det;
        t = (tt > t_min) ? tt : 1e+30;
    }
    return t;
}

int sb_tri_mat_at(int i)
{
    if (i < 7)
    {
        if (i < 3)
        {
            if (i == 0)
            {
                return 7;
            }
            if (i == 1)
            {
                return 7;
            }
            return 4;
        }
        if (i == 3)
        {
            return 4;
        }
        if (i == 4)
        {
            return 4;
        }
        if (i == 5)
        {
            return 4;
        }
        return 4;
    }
    if (i < 10)
    {
        if (i == 7)
        {
            return 4;
        }
        if (i == 8)
        {
            return 4;
        }
        return 4;
    }
    if (i == 10)
    {
        return 4;
    }
    if (i == 11)
    {
        return 4;
    }
    if (i == 12)
    {
        return 4;
    }
    return 4;
}

vec3 sb_torus_centre_at(int i)
{
    return vec3(-6.5, -1.4, -13.0);
}

mat3 sb_torus_frame_at(int i)
{
    return mat3(vec3(0.0, -0.19611613, 0.9805807), vec3(0.9593508, -0.2767358, -0.055347163), vec3(0.28221625, 0.94072086, 0.18814418));
}

vec2 sb_torus_radii_at(int i)
{
    return vec2(0.8, 0.28);
}

vec4 sb_torus_roots(vec3 ro, vec3 rd, float big_r, float small_r)
{
    float po = 1.0;
    float big_r2 = big_r * big_r;
    float small_r2 = small_r * small_r;
    float m = dot(ro, ro);
    float n = dot(ro, rd);
    float k = ((m - small_r2) - big_r2) * 0.5;
    float k3 = n;
    float k2 = ((n * n) + ((big_r2 * rd.z) * rd.z)) + k;
    float k1 = (k * n) + ((big_r2 * ro.z) * rd.z);
    float k0 = ((k * k) + ((big_r2 * ro.z) * ro.z)) - (big_r2 * small_r2);
    if (abs((k3 * ((k3 * k3) - k2)) + k1) < 0.01)
    {
        po = -1.0;
        float tmp = k1;
        k1 = k3;
        k3 = tmp;
        k0 = 1.0 / k0;
        k1 *= k0;
        k2 *= k0;
        k3 *= k0;
    }
    float c2 = ((2.0 * k2) - ((3.0 * k3) * k3)) / 3.0;
    float c1 = 2.0 * ((k3 * ((k3 * k3) - k2)) + k1);
    float c0 = ((k3 * ((k3 * ((((-3.0) * k3) * k3) + (4.0 * k2))) - (8.0 * k1))) + (4.0 * k0)) / 3.0;
    float qq = (c2 * c2) + c0;
    float rr = (((3.0 * c0) * c2) - ((c2 * c2) * c2)) - (c1 * c1);
    float h = (rr * rr) - ((qq * qq) * qq);
    float z = 0.0;
    if (h < 0.0)
    {
        float sq = sqrt(qq);
        z = (2.0 * sq) * cos(acos(clamp(rr / (sq * qq), -1.0, 1.0)) / 3.0);
    }
    else
    {
        float sq_1 = pow(sqrt(h) + abs(rr), 0.33333334);
        z = ((rr >= 0.0) ? 1.0 : (-1.0)) * abs(sq_1 + (qq / sq_1));
    }
    z = c2 - z;
    float d1 = z - (3.0 * c2);
    float d2 = (z * z) - (3.0 * c0);
    vec4 roots = vec4(1e+30);
    bool valid = true;
    if (abs(d1) < 0.0001)
    {
        valid = d2 >= 0.0;
        d2 = sqrt(max(d2, 0.0));
    }
    else
    {
        valid = d1 >= 0.0;
        d1 = sqrt(max(d1, 0.0) * 0.5);
        float _2504 = 0.0;
        if (d1 != 0.0)
        {
            _2504 = c1 / d1;
        }
        else
        {
            _2504 = 0.0;
        }
        d2 = _2504;
    }
    if (valid)
    {
        float h1 = ((d1 * d1) - z) + d2;
        if (h1 > 0.0)
        {
            h1 = sqrt(h1);
            vec2 _2541 = vec2(((-d1) - h1) - k3, ((-d1) + h1) - k3);
            roots.x = _2541.x;
            roots.y = _2541.y;
        }
        float h2 = ((d1 * d1) - z) - d2;
        if (h2 > 0.0)
        {
            h2 = sqrt(h2);
            vec2 _2570 = vec2((d1 - h2) - k3, (d1 + h2) - k3);
            roots.z = _2570.x;
            roots.w = _2570.y;
        }
        if (po < 0.0)
        {
            float _2583 = 0.0;
            if (roots.x < 1e+30)
            {
                _2583 = 2.0 / roots.x;
            }
            else
            {
                _2583 = 1e+30;
            }
            float _2594 = 0.0;
            if (roots.y < 1e+30)
            {
                _2594 = 2.0 / roots.y;
            }
            else
            {
                _2594 = 1e+30;
            }
            float _2605 = 0.0;
            if (roots.z < 1e+30)
            {
                _2605 = 2.0 / roots.z;
            }
            else
            {
                _2605 = 1e+30;
            }
            float _2616 = 0.0;
            if (roots.w < 1e+30)
            {
                _2616 = 2.0 / roots.w;
            }
            else
            {
                _2616 = 1e+30;
            }
            roots = vec4(_2583, _2594, _2605, _2616);
        }
    }
    return roots;
}

float sb_torus_newton(vec3 ro, vec3 rd, float big_r, float small_r, float t)
{
    vec3 p = ro + (rd * t);
    float big_r2 = big_r * big_r;
    float k = (dot(p, p) + big_r2) - (small_r * small_r);
    float f = (k * k) - ((4.0 * big_r2) * dot(p.xy, p.xy));
    float df = ((4.0 * k) * dot(p, rd)) - ((8.0 * big_r2) * dot(p.xy, rd.xy));
    float _3275 = 0.0;
    if (df != 0.0)
    {
        _3275 = f / df;
    }
    else
    {
        _3275 = 0.0;
    }
    float dt = _3275;
    float _3288 = 0.0;
    if (abs(dt) < (0.1 * small_r))
    {
        _3288 = t - dt;
    }
    else
    {
        _3288 = t;
    }
    return _3288;
}

float sb_torus_take(float best, vec3 ro, vec3 rd, float big_r, float small_r, float t, float t_min)
{
    float tr = t;
    if (t < 1e+30)
    {
        tr = sb_torus_newton(ro, rd, big_r, small_r, t);
        tr = sb_torus_newton(ro, rd, big_r, small_r, tr);
    }
    float _3330 = 0.0;
    if (tr > t_min)
    {
        _3330 = min(best, tr);
    }
    else
    {
        _3330 = best;
    }
    return _3330;
}

float sb_hit_torus(Ray ray, vec3 centre, mat3 frame, float big_r, float small_r, float t_min)
{
    vec3 f = ray.origin - centre;
    float bound = big_r + (2.0 * small_r);
    float b = dot(f, ray.dir);
    vec3 perp = f - (ray.dir * b);
    float disc = (bound * bound) - dot(perp, perp);
    float t = 1e+30;
    if (disc > 0.0)
    {
        float sq = sqrt(disc);
        float shift = (-b) - sq;
        float inv_r = 1.0 / big_r;
        float s = small_r * inv_r;
        vec3 ro = (sb_ray_point(f, ray.dir, shift) * frame) * inv_r;
        vec3 rd = ray.dir * frame;
        vec4 roots = sb_torus_roots(ro, rd, 1.0, s);
        float tl_min = (t_min - shift) * inv_r;
        float tl = sb_torus_take(1e+30, ro, rd, 1.0, s, roots.x, tl_min);
        tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.y, tl_min);
        tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.z, tl_min);
        tl = sb_torus_take(tl, ro, rd, 1.0, s, roots.w, tl_min);
        float _3486 = 0.0;
        if (tl < 1e+30)
        {
            _3486 = (tl * big_r) + shift;
        }
        else
        {
            _3486 = 1e+30;
        }
        t = _3486;
    }
    return t;
}

vec3 sb_torus_normal(vec3 p_world, vec3 centre, mat3 frame, float big_r, float small_r)
{
    float inv_r = 1.0 / big_r;
    vec3 p = ((p_world - centre) * frame) * inv_r;
    float s = small_r * inv_r;
    vec3 n = p * (vec3(dot(p, p) - (s * s)) - vec3(1.0, 1.0, -1.0));
    return normalize(frame * n);
}

int sb_torus_mat_at(int i)
{
    return 9;
}

float sb_torus_scale(vec2 radii)
{
    return min(32.0 * (radii.x + radii.y), 1024.0 * radii.y);
}

vec2 sb_direction_uv(vec3 d)
{
    return vec2(0.5 + (atan(d.z, d.x) / 6.2831855), acos(clamp(d.y, -1.0, 1.0)) / 3.1415927);
}

vec3 sb_sphere_tangent(vec3 n)
{
    vec3 t = vec3(-n.z, 0.0, n.x);
    float len2 = dot(t, t);
    vec3 _3691 = vec3(0.0);
    if (len2 > 1e-12)
    {
        _3691 = t * inversesqrt(len2);
    }
    else
    {
        _3691 = vec3(1.0, 0.0, 0.0);
    }
    return _3691;
}

void sb_finish_hit(inout Hit hit)
{
    if (all(equal(hit.tangent, vec3(0.0))))
    {
        hit.uv = sb_direction_uv(hit.normal);
        hit.tangent = sb_sphere_tangent(hit.normal);
    }
}

Hit sb_find_closest(Ray ray)
{
    Hit hit = sb_no_hit();
    float t_min = 0.0;
    vec3 ao = abs(ray.origin);
    float origin_scale = max(ao.x, max(ao.y, ao.z));
    int sphere_hit = -1;
    for (int g = 0; g < 27; g++)
    {
        mat4 group = sb_sphere_group_at(g);
        for (int k = 0; k < 4; k++)
        {
            float t = sb_hit_sphere(ray, group[k], t_min);
            if (sb_nearer(t, hit.t, origin_scale))
            {
                sb_record_sphere(hit, ray, t, group[k], 0);
                sphere_hit = (4 * g) + k;
            }
        }
    }
    if (sphere_hit >= 0)
    {
        hit.material = sb_sphere_mat_at(sphere_hit);
    }
    for (int i = 0; i < 2; i++)
    {
        vec4 sphere = sb_moving_sphere(i);
        float t_1 = sb_hit_sphere(ray, sphere, t_min);
        if (sb_nearer(t_1, hit.t, origin_scale))
        {
            sb_record_sphere(hit, ray, t_1, sphere, sb_moving_mat_at(i));
        }
    }
    for (int i_1 = 0; i_1 < 1; i_1++)
    {
        vec4 plane = sb_plane_at(i_1);
        float t_2 = sb_hit_plane(ray, plane, t_min);
        if (sb_nearer(t_2, hit.t, origin_scale))
        {
            vec3 p = ray.origin + (ray.dir * t_2);
            vec4 pu = sb_plane_u_at(i_1);
            vec4 pv = sb_plane_v_at(i_1);
            vec2 uv = vec2(dot(p, pu.xyz) + pu.w, dot(p, pv.xyz) + pv.w);
            sb_record(hit, t_2, plane.xyz, sb_plane_mat_at(i_1), uv, normalize(pu.xyz));
        }
    }
    for (int i_2 = 0; i_2 < 1; i_2++)
    {
        vec3 n = sb_disc_n_at(i_2);
        float t_3 = sb_hit_disc(ray, sb_disc_at(i_2), n, t_min);
        if (sb_nearer(t_3, hit.t, origin_scale))
        {
            sb_record(hit, t_3, n, sb_disc_mat_at(i_2), vec2(0.0), vec3(1.0, 0.0, 0.0));
        }
    }
    int tri_hit = -1;
    for (int i_3 = 0; i_3 < 14; i_3++)
    {
        mat3 tri = sb_tri_at(i_3);
        float t_4 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], t_min);
        if (sb_nearer(t_4, hit.t, origin_scale))
        {
            sb_record(hit, t_4, normalize(cross(tri[1], tri[2])), 0, vec2(0.0), normalize(tri[1]));
            tri_hit = i_3;
        }
    }
    if (tri_hit >= 0)
    {
        hit.material = sb_tri_mat_at(tri_hit);
    }
    for (int i_4 = 0; i_4 < 1; i_4++)
    {
        vec3 centre = sb_torus_centre_at(i_4);
        mat3 frame = sb_torus_frame_at(i_4);
        vec2 radii = sb_torus_radii_at(i_4);
        float t_5 = sb_hit_torus(ray, centre, frame, radii.x, radii.y, t_min);
        if (sb_nearer(t_5, hit.t, origin_scale))
        {
            vec3 n_1 = sb_torus_normal(ray.origin + (ray.dir * t_5), centre, frame, radii.x, radii.y);
            sb_record(hit, t_5, n_1, sb_torus_mat_at(i_4), vec2(0.0), vec3(1.0, 0.0, 0.0));
            hit.scale = sb_torus_scale(radii);
        }
    }
    sb_finish_hit(hit);
    return hit;
}

bool sb_on(int live)
{
    return live != 0;
}

vec4 sb_glow_sphere_at(int i)
{
    return vec4(-30.0, 22.0, -72.0, 5.0);
}

vec4 sb_glow_color_at(int i)
{
    return vec4(1.0, 0.65, 0.25, 14.0);
}

vec3 sb_glow(Ray ray, float hit_t)
{
    vec3 glow = vec3(0.0);
    for (int i = 0; i < 1; i++)
    {
        vec4 sphere = sb_glow_sphere_at(i);
        vec4 color = sb_glow_color_at(i);
        vec3 to_centre = sphere.xyz - ray.origin;
        float t_close = dot(to_centre, ray.dir);
        bool _4618 = t_close > 0.0;
        bool _4627 = false;
        if (_4618)
        {
            _4627 = t_close < (hit_t + sphere.w);
        }
        else
        {
            _4627 = _4618;
        }
        if (_4627)
        {
            vec3 perp = to_centre - (ray.dir * t_close);
            float d = max(length(perp) - sphere.w, 0.0);
            float x = clamp(1.0 - (d / color.w), 0.0, 1.0);
            glow += (color.xyz * ((x * x) * x));
        }
    }
    return glow;
}

vec3 sb_sample_sky(vec2 uv)
{
    return texture2D(t_sky, uv).xyz;
}

vec3 sb_background(vec3 dir)
{
    return sb_sample_sky(sb_direction_uv(dir));
}

bool sb_material_known(int id)
{
    return (id >= 0) && (id < 15);
}

vec4 sb_mat_albedo_at(int i)
{
    if (i < 7)
    {
        if (i < 3)
        {
            if (i == 0)
            {
                return vec4(0.15, 0.3, 0.85, 0.0);
            }
            if (i == 1)
            {
                return vec4(1.0, 1.0, 1.0, 0.0);
            }
            return vec4(1.0, 1.0, 1.0, 0.0);
        }
        if (i == 3)
        {
            return vec4(0.5, 0.55, 0.6, 0.0);
        }
        if (i == 4)
        {
            return vec4(0.96, 0.98, 1.0, 2.0);
        }
        if (i == 5)
        {
            return vec4(1.0, 1.0, 1.0, 3.0);
        }
        return vec4(0.15, 0.7, 0.2, 0.0);
    }
    if (i < 11)
    {
        if (i == 7)
        {
            return vec4(0.9, 0.9, 0.92, 1.0);
        }
        if (i == 8)
        {
            return vec4(1.0, 1.0, 1.0, 0.0);
        }
        if (i == 9)
        {
            return vec4(0.95, 0.45, 0.1, 0.0);
        }
        return vec4(0.55, 0.2, 0.75, 0.0);
    }
    if (i == 11)
    {
        return vec4(0.85, 0.15, 0.12, 0.0);
    }
    if (i == 12)
    {
        return vec4(1.0, 0.92, 0.65, 4.0);
    }
    if (i == 13)
    {
        return vec4(0.9, 0.9, 0.9, 0.0);
    }
    return vec4(0.9, 0.8, 0.2, 0.0);
}

vec4 sb_mat_spec_at(int i)
{
    if (i < 7)
    {
        if (i < 3)
        {
            if (i == 0)
            {
                return vec4(0.5, 30.0, 1.5, 0.0);
            }
            if (i == 1)
            {
                return vec4(0.1, 30.0, 1.5, 0.0);
            }
            return vec4(0.25, 40.0, 1.5, 0.0);
        }
        if (i == 3)
        {
            return vec4(0.1, 30.0, 1.5, 0.0);
        }
        if (i == 4)
        {
            return vec4(0.9, 80.0, 1.5, 0.0);
        }
        if (i == 5)
        {
            return vec4(0.8, 60.0, 1.5, 0.0);
        }
        return vec4(0.5, 30.0, 1.5, 0.0);
    }
    if (i < 11)
    {
        if (i == 7)
        {
            return vec4(0.6, 30.0, 1.5, 0.0);
        }
        if (i == 8)
        {
            return vec4(0.05, 30.0, 1.5, 0.0);
        }
        if (i == 9)
        {
            return vec4(0.6, 50.0, 1.5, 0.0);
        }
        return vec4(0.5, 30.0, 1.5, 0.0);
    }
    if (i == 11)
    {
        return vec4(0.5, 30.0, 1.5, 0.0);
    }
    if (i == 12)
    {
        return vec4(0.5, 30.0, 1.5, 0.0);
    }
    if (i == 13)
    {
        return vec4(0.5, 30.0, 1.5, 0.0);
    }
    return vec4(0.5, 30.0, 1.5, 0.0);
}

vec4 sb_mat_n_at(int i)
{
    if (i < 7)
    {
        if (i < 3)
        {
            if (i == 0)
            {
                return vec4(1.0, 1.0, 1.0, -1.0);
            }
            if (i == 1)
            {
                return vec4(1.0, 1.0, 1.0, 0.0);
            }
            return vec4(1.0);
        }
        if (i == 3)
        {
            return vec4(1.0, 1.0, 1.0, -1.0);
        }
        if (i == 4)
        {
            return vec4(1.0, 1.0, 1.0, -1.0);
        }
        if (i == 5)
        {
            return vec4(0.143, 0.374, 1.442, -1.0);
        }
        return vec4(1.0, 1.0, 1.0, -1.0);
    }
    if (i < 11)
    {
        if (i == 7)
        {
            return vec4(1.0, 1.0, 1.0, -1.0);
        }
        if (i == 8)
        {
            return vec4(1.0, 1.0, 1.0, 3.0);
        }
        if (i == 9)
        {
            return vec4(1.0, 1.0, 1.0, -1.0);
        }
        return vec4(1.0, 1.0, 1.0, -1.0);
    }
    if (i == 11)
    {
        return vec4(1.0, 1.0, 1.0, -1.0);
    }
    if (i == 12)
    {
        return vec4(1.0, 1.0, 1.0, -1.0);
    }
    if (i == 13)
    {
        return vec4(1.0, 1.0, 1.0, -1.0);
    }
    return vec4(1.0, 1.0, 1.0, -1.0);
}

vec4 sb_mat_k_at(int i)
{
    if (i < 7)
    {
        if (i < 3)
        {
            if (i == 0)
            {
                return vec4(0.0, 0.0, 0.0, -1.0);
            }
            if (i == 1)
            {
                return vec4(0.0, 0.0, 0.0, -1.0);
            }
            return vec4(0.0, 0.0, 0.0, 2.0);
        }
        if (i == 3)
        {
            return vec4(0.0, 0.0, 0.0, -1.0);
        }
        if (i == 4)
        {
            return vec4(0.0, 0.0, 0.0, -1.0);
        }
        if (i == 5)
        {
            return vec4(3.983, 2.385, 1.603, -1.0);
        }
        return vec4(0.0, 0.0, 0.0, -1.0);
    }
    if (i < 11)
    {
        if (i == 7)
        {
            return vec4(0.0, 0.0, 0.0, -1.0);
        }
        if (i == 8)
        {
            return vec4(0.0, 0.0, 0.0, 4.0);
        }
        if (i == 9)
        {
            return vec4(0.0, 0.0, 0.0, -1.0);
        }
        return vec4(0.0, 0.0, 0.0, -1.0);
    }
    if (i == 11)
    {
        return vec4(0.0, 0.0, 0.0, -1.0);
    }
    if (i == 12)
    {
        return vec4(0.0, 0.0, 0.0, -1.0);
    }
    if (i == 13)
    {
        return vec4(0.0, 0.0, 0.0, -1.0);
    }
    return vec4(0.0, 0.0, 0.0, -1.0);
}

Material sb_material(int id)
{
    Material m = Material(vec3(0.0), 0.0, 0.0, 1.0, -1, -1);
    if (sb_material_known(id))
    {
        vec4 albedo = sb_mat_albedo_at(id);
        vec4 spec = sb_mat_spec_at(id);
        int param_3 = id;
        int param_4 = id;
        m = Material(albedo.xyz, albedo.w, spec.x, spec.y, int(sb_mat_n_at(param_3).w), int(sb_mat_k_at(param_4).w));
    }
    return m;
}

vec3 sb_sample_texture(int slot, vec2 uv)
{
    vec3 c = vec3(1.0);
    if (slot == 0)
    {
        c = texture2D(t_checker, uv).xyz;
    }
    if (slot == 1)
    {
        c = texture2D(t_earth, uv).xyz;
    }
    if (slot == 2)
    {
        c = texture2D(t_earth_normal, uv).xyz;
    }
    if (slot == 3)
    {
        c = texture2D(t_moon, uv).xyz;
    }
    if (slot == 4)
    {
        c = texture2D(t_moon_normal, uv).xyz;
    }
    return c;
}

vec3 sb_apply_normal_map(vec3 n, vec3 tangent, vec3 encoded)
{
    vec3 m = normalize((encoded * 2.0) - vec3(1.0));
    vec3 t = normalize(tangent - (n * dot(n, tangent)));
    vec3 b = cross(t, n);
    return normalize(((t * m.x) + (b * m.y)) + (n * m.z));
}

float sb_offset_length(vec3 p, vec3 from, float scale)
{
    vec3 m = max(abs(p), abs(from));
    return max(1e-30, 3.8146973e-06 * max(max(m.x, max(m.y, m.z)), scale));
}

vec3 sb_light_pos(int i)
{
    vec3 v = vec3(0.0);
    if (i == 0)
    {
        v = vec3(10.0, 12.0, -2.0);
    }
    if (i == 1)
    {
        v = vec3(-10.0, 9.0, -6.0);
    }
    if (i == 2)
    {
        v = vec3(-30.0, 22.0, -72.0);
    }
    return v;
}

float sb_hit_sphere_shadow(Ray ray, vec4 sphere, float t_min)
{
    vec3 f = ray.origin - sphere.xyz;
    float b = -dot(f, ray.dir);
    return sb_sphere_roots(f, f + (ray.dir * b), b, sphere.w * sphere.w, t_min);
}

bool sb_occluded(Ray ray, float max_t)
{
    bool blocked = false;
    for (int g = 0; g < 27; g++)
    {
        mat4 group = sb_sphere_group_at(g);
        for (int k = 0; k < 4; k++)
        {
            if (((4 * g) + k) < 107)
            {
                bool _4321 = false;
                if (!blocked)
                {
                    _4321 = sb_hit_sphere_shadow(ray, group[k], 0.0) < max_t;
                }
                else
                {
                    _4321 = blocked;
                }
                blocked = _4321;
            }
        }
    }
    for (int i = 0; i < 2; i++)
    {
        bool _4348 = false;
        if (!blocked)
        {
            int param_4 = i;
            Ray param_5 = ray;
            vec4 param_6 = sb_moving_sphere(param_4);
            float param_7 = 0.0;
            _4348 = sb_hit_sphere_shadow(param_5, param_6, param_7) < max_t;
        }
        else
        {
            _4348 = blocked;
        }
        blocked = _4348;
    }
    for (int i_1 = 0; i_1 < 1; i_1++)
    {
        bool _4373 = false;
        if (!blocked)
        {
            int param_8 = i_1;
            Ray param_9 = ray;
            vec4 param_10 = sb_plane_at(param_8);
            float param_11 = 0.0;
            _4373 = sb_hit_plane(param_9, param_10, param_11) < max_t;
        }
        else
        {
            _4373 = blocked;
        }
        blocked = _4373;
    }
    for (int i_2 = 0; i_2 < 1; i_2++)
    {
        bool _4402 = false;
        if (!blocked)
        {
            int param_12 = i_2;
            int param_13 = i_2;
            Ray param_14 = ray;
            vec4 param_15 = sb_disc_at(param_12);
            vec3 param_16 = sb_disc_n_at(param_13);
            float param_17 = 0.0;
            _4402 = sb_hit_disc(param_14, param_15, param_16, param_17) < max_t;
        }
        else
        {
            _4402 = blocked;
        }
        blocked = _4402;
    }
    for (int i_3 = 0; i_3 < 14; i_3++)
    {
        mat3 tri = sb_tri_at(i_3);
        bool _4436 = false;
        if (!blocked)
        {
            _4436 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0) < max_t;
        }
        else
        {
            _4436 = blocked;
        }
        blocked = _4436;
    }
    for (int i_4 = 0; i_4 < 1; i_4++)
    {
        vec2 radii = sb_torus_radii_at(i_4);
        bool _4475 = false;
        if (!blocked)
        {
            int param_25 = i_4;
            int param_26 = i_4;
            Ray param_27 = ray;
            vec3 param_28 = sb_torus_centre_at(param_25);
            mat3 param_29 = sb_torus_frame_at(param_26);
            float param_30 = radii.x;
            float param_31 = radii.y;
            float param_32 = 0.0;
            _4475 = sb_hit_torus(param_27, param_28, param_29, param_30, param_31, param_32) < max_t;
        }
        else
        {
            _4475 = blocked;
        }
        blocked = _4475;
    }
    return blocked;
}

vec3 sb_light_color(int i)
{
    vec3 v = vec3(0.0);
    if (i == 0)
    {
        v = vec3(0.75);
    }
    if (i == 1)
    {
        v = vec3(0.35, 0.3, 0.25);
    }
    if (i == 2)
    {
        v = vec3(0.45, 0.4, 0.3);
    }
    return v;
}

vec3 sb_shade(vec3 dir, vec3 p, vec3 n, vec3 above, Material m, vec3 albedo)
{
    if (m.kind == 4.0)
    {
        return albedo;
    }
    bvec3 _4500 = bvec3(m.kind == 0.0);
    vec3 diffuse_weight = vec3(_4500.x ? albedo.x : vec3(0.0).x, _4500.y ? albedo.y : vec3(0.0).y, _4500.z ? albedo.z : vec3(0.0).z);
    vec3 color = vec3(0.12, 0.12, 0.14) * diffuse_weight;
    for (int i = 0; i < 3; i++)
    {
        vec3 to_light = sb_light_pos(i) - p;
        float dist = length(to_light);
        vec3 l = to_light / vec3(dist);
        float ndl = dot(n, l);
        if (ndl > 0.0)
        {
            float visible = 1.0;
            bool _4541 = sb_on(cfg_shadows);
            bool _4551 = false;
            if (_4541)
            {
                _4551 = sb_occluded(Ray(above, l), dist);
            }
            else
            {
                _4551 = _4541;
            }
            if (_4551)
            {
                visible = 0.0;
            }
            vec3 h = normalize(l - dir);
            float spec = m.specular * pow(max(dot(n, h), 0.0), m.shininess);
            color += ((sb_light_color(i) * visible) * ((diffuse_weight * ndl) + vec3(spec)));
        }
    }
    return color;
}

float sb_ior(int id)
{
    int param = id;
    float _3546 = 0.0;
    if (sb_material_known(param))
    {
        _3546 = sb_mat_spec_at(id).z;
    }
    else
    {
        _3546 = 1.0;
    }
    return _3546;
}

vec3 sb_fresnel_schlick(float cos_theta, vec3 f0)
{
    float m = clamp(1.0 - cos_theta, 0.0, 1.0);
    float m2 = m * m;
    return f0 + ((vec3(1.0) - f0) * ((m2 * m2) * m));
}

int sb_level_bit(int level)
{
    int bit = 1;
    for (int k = 1; k < 6; k++)
    {
        if (k <= level)
        {
            bit *= 2;
        }
    }
    return bit;
}

vec3 sb_metal_n(int id)
{
    int param = id;
    vec3 _3560 = vec3(0.0);
    if (sb_material_known(param))
    {
        _3560 = sb_mat_n_at(id).xyz;
    }
    else
    {
        _3560 = vec3(1.0);
    }
    return _3560;
}

vec3 sb_metal_k(int id)
{
    int param = id;
    vec3 _3574 = vec3(0.0);
    if (sb_material_known(param))
    {
        _3574 = sb_mat_k_at(id).xyz;
    }
    else
    {
        _3574 = vec3(0.0);
    }
    return _3574;
}

vec3 sb_fresnel_conductor(float cos_theta, vec3 n, vec3 k)
{
    float c = clamp(cos_theta, 0.0, 1.0);
    float c2 = c * c;
    vec3 nk2 = (n * n) + (k * k);
    vec3 two_nc = (n * 2.0) * c;
    vec3 rs = ((nk2 - two_nc) + vec3(c2)) / ((nk2 + two_nc) + vec3(c2));
    vec3 rp = (((nk2 * c2) - two_nc) + vec3(1.0)) / (((nk2 * c2) + two_nc) + vec3(1.0));
    return (rs + rp) * 0.5;
}

vec3 sb_trace(Ray primary)
{
    vec3 color = vec3(0.0);
    Ray ray = primary;
    vec3 coeff = vec3(1.0);
    int level = 1;
    Pending stack[4];
    stack[0] = Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0));
    stack[1] = Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0));
    stack[2] = Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0));
    stack[3] = Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0));
    for (int i = 0; i < 4; i++)
    {
        stack[i] = Pending(Ray(vec3(0.0), vec3(0.0, 0.0, 1.0)), vec3(0.0));
    }
    int stack_size = 0;
    int pending_levels = 0;
    vec3 _4781 = vec3(0.0);
    float _4910 = 0.0;
    float _4938 = 0.0;
    for (int _step = 0; _step < 31; _step++)
    {
        bool alive = false;
        Hit hit = sb_find_closest(ray);
        if (sb_on(cfg_glow))
        {
            color += (coeff * sb_glow(ray, hit.t));
        }
        if (hit.material < 0)
        {
            color += (coeff * sb_background(ray.dir));
        }
        else
        {
            Material m = sb_material(hit.material);
            vec3 p = ray.origin + (ray.dir * hit.t);
            bool entering = dot(ray.dir, hit.normal) < 0.0;
            if (entering)
            {
                _4781 = hit.normal;
            }
            else
            {
                _4781 = -hit.normal;
            }
            vec3 n = _4781;
            vec3 albedo = m.albedo;
            if (m._texture >= 0)
            {
                albedo *= sb_sample_texture(m._texture, hit.uv);
            }
            bool _4811 = sb_on(cfg_normal_maps);
            bool _4817 = false;
            if (_4811)
            {
                _4817 = m.normal_map >= 0;
            }
            else
            {
                _4817 = _4811;
            }
            if (_4817)
            {
                n = sb_apply_normal_map(n, hit.tangent, sb_sample_texture(m.normal_map, hit.uv));
            }
            float lift = sb_offset_length(p, ray.origin, hit.scale);
            color += (coeff * sb_shade(ray.dir, p, n, p + (n * lift), m, albedo));
            float cos_i = clamp(-dot(ray.dir, n), 0.0, 1.0);
            bool _4876 = level < cfg_depth;
            bool _4882 = false;
            if (_4876)
            {
                _4882 = m.kind != 0.0;
            }
            else
            {
                _4882 = _4876;
            }
            bool _4888 = false;
            if (_4882)
            {
                _4888 = m.kind != 4.0;
            }
            else
            {
                _4888 = _4882;
            }
            if (_4888)
            {
                alive = true;
                level++;
                vec3 reflected = reflect(ray.dir, n);
                if (m.kind == 2.0)
                {
                    float ior = sb_ior(hit.material);
                    if (entering)
                    {
                        _4910 = 1.0 / ior;
                    }
                    else
                    {
                        _4910 = ior;
                    }
                    float eta = _4910;
                    vec3 refracted = refract(ray.dir, n, eta);
                    if (dot(refracted, refracted) > 0.0)
                    {
                        float f0 = (ior - 1.0) / (ior + 1.0);
                        if (entering)
                        {
                            _4938 = cos_i;
                        }
                        else
                        {
                            _4938 = clamp(-dot(normalize(refracted), n), 0.0, 1.0);
                        }
                        vec3 fresnel = sb_fresnel_schlick(_4938, vec3(f0 * f0));
                        Pending next = Pending(Ray(p + ((-n) * lift), normalize(refracted)), (coeff * (vec3(1.0) - fresnel)) * albedo);
                        for (int i_1 = 0; i_1 < 4; i_1++)
                        {
                            if (i_1 == stack_size)
                            {
                                stack[i_1] = next;
                            }
                        }
                        stack_size++;
                        pending_levels += sb_level_bit(level);
                        coeff *= fresnel;
                    }
                }
                if (m.kind == 1.0)
                {
                    coeff *= sb_fresnel_schlick(cos_i, albedo);
                }
                if (m.kind == 3.0)
                {
                    int param_29 = hit.material;
                    int param_30 = hit.material;
                    float param_31 = cos_i;
                    vec3 param_32 = sb_metal_n(param_29);
                    vec3 param_33 = sb_metal_k(param_30);
                    coeff *= sb_fresnel_conductor(param_31, param_32, param_33);
                }
                ray = Ray(p + (n * lift), normalize(reflected));
            }
        }
        if (!alive)
        {
            if (stack_size == 0)
            {
                break;
            }
            stack_size--;
            for (int i_2 = 0; i_2 < 4; i_2++)
            {
                if (i_2 == stack_size)
                {
                    ray = stack[i_2].ray;
                    coeff = stack[i_2].coeff;
                }
            }
            int top_bit = 0;
            for (int k = 2; k < 6; k++)
            {
                int bit = sb_level_bit(k);
                if (pending_levels >= bit)
                {
                    level = k;
                    top_bit = bit;
                }
            }
            pending_levels -= top_bit;
        }
    }
    return color;
}

vec3 sb_apply_color_mode(vec3 c)
{
    vec3 r = c;
    if (cfg_color_mode == 1)
    {
        r = c.zxz;
    }
    if (cfg_color_mode == 2)
    {
        r = c.zxx;
    }
    if (cfg_color_mode == 3)
    {
        r = c.xzz;
    }
    if (cfg_color_mode == 4)
    {
        r = c.yyx;
    }
    return r;
}

void main()
{
    vec3 color = sb_trace(sb_camera_ray(v_ray));
    if (any(notEqual(color, color)))
    {
        discard;
    }
    gl_FragColor = vec4(sb_apply_color_mode(clamp(color, vec3(0.0), vec3(1.0))), 1.0);
}

