#version 300 es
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
    float ior;
    vec3 n;
    vec3 k;
    int _texture;
    int normal_map;
};

const vec4 _872[108] = vec4[](vec4(0.0, -1.226179, -10.510105, 0.14175831), vec4(2.9202867, -1.8251791, -9.8559675, 0.095782876), vec4(-2.5352356, -1.8108827, -9.054413, 0.104433805), vec4(1.4919094, -2.2378643, -7.832525, 0.07245116), vec4(-4.257887, -2.0816338, -13.246759, 0.05686222), vec4(-0.37561157, -2.3475723, -7.3244257, 0.064929925), vec4(-1.7084417, -2.467749, -6.833767, 0.053591706), vec4(11.265046, -4.0652122, -11.754831, 0.020856872), vec4(13.2375965, -3.8577309, -10.399859, 0.030398505), vec4(11.089405, -3.9365494, -10.263216, 0.02881982), vec4(13.069788, -4.032075, -8.813871, 0.023046449), vec4(10.728944, -3.8045902, -8.803533, 0.038219582), vec4(12.493927, -3.900718, -7.137587, 0.031861335), vec4(10.38291, -3.9814749, -7.542467, 0.029769143), vec4(11.7100115, -3.764583, -5.548564, 0.042612117), vec4(9.678755, -3.841538, -6.204084, 0.041249637), vec4(10.957388, -3.9395938, -4.1609845, 0.034370612), vec4(9.0197525, -4.023213, -5.079912, 0.03151393), vec4(9.806917, -3.7920718, -2.8085182, 0.048239656), vec4(8.012588, -3.871046, -3.9455996, 0.046228845), vec4(8.727703, -3.9719522, -1.662924, 0.038532127), vec4(6.8769503, -3.70586, -2.9449859, 0.06587947), vec4(7.285237, -3.8057206, -0.63538986, 0.057618354), vec4(5.84386, -3.8883197, -2.171769, 0.054440007), vec4(5.7387986, -3.6184394, 0.18806666, 0.08472179), vec4(4.5205455, -3.6932561, -1.4717625, 0.08305515), vec4(4.3297358, -3.797605, 0.8275517, 0.073044695), vec4(3.330529, -3.8890533, -0.9961599, 0.06709772), vec4(2.6894536, -3.5706673, 1.2297468, 0.113237314), vec4(1.946063, -3.657334, -0.63574404, 0.10736395), vec4(1.1899713, -3.7904494, 1.5060719, 0.08826146), vec4(0.6239351, -3.4134953, -0.45196408, 0.15717162), vec4(-0.37898543, -3.589215, 1.5096996, 0.121415146), vec4(-0.6531694, -3.7091339, -0.47314072, 0.10537938), vec4(-1.8778088, -3.4473338, 1.345558, 0.13856104), vec4(-1.9206481, -3.5650082, -0.6274414, 0.12201709), vec4(-3.5325134, -3.771284, 1.0716925, 0.0805338), vec4(-3.330529, -3.8890533, -0.9961599, 0.06709772), vec4(-5.013756, -3.6662397, 0.5312589, 0.084217176), vec4(-4.559679, -3.7717936, -1.4845034, 0.073759735), vec4(-6.646397, -3.9340491, -0.19551031, 0.04853802), vec4(-5.7200904, -3.6667244, -2.125772, 0.07725572), vec4(-7.967064, -3.8211906, -1.1117054, 0.053336628), vec4(-7.002993, -3.9170902, -2.9989624, 0.04669531), vec4(-9.162669, -3.7140841, -2.1849225, 0.05678813), vec4(-7.9706297, -3.8032348, -3.9249384, 0.051736258), vec4(-10.442231, -3.9319987, -3.4727027, 0.03636859), vec4(-9.0197525, -4.023213, -5.079912, 0.03151393), vec4(-11.327672, -3.81945, -4.8245177, 0.04072579), vec4(-9.719132, -3.9057837, -6.2299657, 0.036923822), vec4(-12.251719, -4.0202327, -6.3875403, 0.026060048), vec4(-10.265655, -3.7924929, -7.457289, 0.041531283), vec4(-12.763498, -3.9055102, -7.9293985, 0.030595202), vec4(-10.841581, -3.9905272, -8.895956, 0.027433177), vec4(-13.0774355, -3.7937129, -9.521494, 0.034606516), vec4(-11.0536175, -3.8754027, -10.230095, 0.032150783), vec4(-13.37638, -3.9807746, -11.296608, 0.023670087), vec4(-11.265046, -4.0652122, -11.754831, 0.020856872), vec4(-13.2718315, -3.8677075, -12.925441, 0.027740616), vec4(-11.125185, -3.9492507, -13.106637, 0.025510997), vec4(-13.12642, -4.0495462, -14.708934, 0.018632647), vec4(-10.816332, -3.8355784, -14.4295435, 0.029831605), vec4(-12.60621, -3.9357736, -16.266235, 0.022670584), vec4(-10.476712, -4.017445, -15.906142, 0.020549148), vec4(-11.893865, -3.823689, -17.744839, 0.026495615), vec4(-9.833635, -3.9030106, -17.114702, 0.024849897), vec4(-11.125354, -3.999984, -19.33342, 0.018754076), vec4(-9.151459, -4.0819597, -18.452425, 0.016668487), vec4(-10.052913, -3.8871915, -20.59087, 0.022589156), vec4(-8.211098, -3.9669507, -19.464504, 0.02093531), vec4(-8.924685, -4.0615983, -21.93066, 0.015610096), vec4(-7.150514, -3.8532784, -20.350187, 0.025101135), vec4(-7.5579877, -3.9482026, -22.8829, 0.019451234), vec4(-6.05454, -4.0284996, -21.331398, 0.017748618), vec4(-6.083512, -3.8357885, -23.653866, 0.023257675), vec4(-4.790849, -3.9140925, -21.92479, 0.021948224), vec4(-4.5690007, -4.007464, -24.475525, 0.01685252), vec4(-3.501245, -4.088398, -22.596527, 0.015067508), vec4(-2.9331992, -3.8942776, -24.853819, 0.020728473), vec4(-2.1141572, -3.9732418, -22.85448, 0.019318758), vec4(-1.2763228, -4.065507, -25.26922, 0.014633587), vec4(-0.7053277, -3.858787, -22.934872, 0.023637695), vec4(0.4172385, -3.9514942, -25.223785, 0.01860204), vec4(0.70988756, -4.0312176, -23.083145, 0.017062478), vec4(2.0905719, -3.83793, -24.965612, 0.02268669), vec4(2.1096027, -3.915736, -22.805246, 0.02151931), vec4(3.7540503, -4.0077953, -24.743095, 0.016768502), vec4(3.501245, -4.088398, -22.596527, 0.015067508), vec4(5.324003, -3.8931038, -24.069666, 0.021036213), vec4(4.8013997, -3.971746, -21.973072, 0.019702682), vec4(6.865028, -4.063458, -23.439997, 0.015145197), vec4(6.014073, -3.855175, -21.188822, 0.024596805), vec4(8.23031, -3.94745, -22.38915, 0.019645644), vec4(7.1996207, -4.027073, -20.489944, 0.018109197), vec4(9.451746, -3.8312614, -21.172966, 0.024466788), vec4(8.191918, -3.908824, -19.419039, 0.023325669), vec4(10.625869, -4.0011473, -20.031265, 0.018457862), vec4(9.151459, -4.0819597, -18.452425, 0.016668487), vec4(11.516266, -3.88304, -18.539928, 0.02368252), vec4(9.858175, -3.9616601, -17.157412, 0.022298682), vec4(12.355698, -4.054352, -17.147203, 0.017425327), vec4(10.395526, -3.840472, -15.782882, 0.02851941), vec4(12.856048, -3.9338295, -15.469479, 0.023176033), vec4(10.904724, -4.0137687, -14.547463, 0.0214839), vec4(13.14036, -3.811967, -13.741533, 0.029652182), vec4(11.093456, -3.8893702, -13.069257, 0.028444124), vec4(13.385754, -3.9835644, -12.156959, 0.022953236), vec4(-28.149136, 20.642698, -67.55792, 0.065752104));
const int _892[108] = int[](2, 5, 4, 7, 11, 0, 13, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 14, 13, 0, 6, 11, 5, 7, 10, 12);
const vec4 _911[2] = vec4[](vec4(0.0, -0.8, -12.0, 0.4), vec4(4.8, -1.5, -14.5, 0.8));
const vec4 _924[2] = vec4[](vec4(2.6, 0.0, 0.0, 0.31415927), vec4(0.0, 0.0, 0.0, 1.5707964));
const vec4 _935[2] = vec4[](vec4(0.0, 0.0, -2.6, 0.0), vec4(0.0, 0.6, 0.0, 0.0));
const int _944[2] = int[](8, 6);
const vec4 _957[1] = vec4[](vec4(0.0, 1.0, 0.0, -4.5));
const vec4 _968[1] = vec4[](vec4(0.0, 0.0, 0.25, 3.0));
const vec4 _976[1] = vec4[](vec4(0.25, 0.0, 0.0, 0.0));
const int _985[1] = int[](1);
const vec4 _996[1] = vec4[](vec4(0.0, -3.0, -12.0, 9.0));
const vec3 _1005[1] = vec3[](vec3(0.0, 1.0, 0.0));
const int _1014[1] = int[](3);
const mat3 _1059[14] = mat3[](mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 0.0, 0.0), vec3(9.0, 5.0, 0.0)), mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 5.0, 0.0), vec3(0.0, 5.0, 0.0)), mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 2.6, 0.0), vec3(2.6, 2.6, 0.0)), mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 2.6, 0.0), vec3(2.6, 0.0, 0.0)), mat3(vec3(-7.8, -2.7, -11.7), vec3(2.6, 0.0, 0.0), vec3(2.6, 2.6, 0.0)), mat3(vec3(-7.8, -2.7, -11.7), vec3(2.6, 2.6, 0.0), vec3(0.0, 2.6, 0.0)), mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 0.0, 0.0), vec3(2.6, 0.0, 2.6)), mat3(vec3(-7.8, -2.7, -14.3), vec3(2.6, 0.0, 2.6), vec3(0.0, 0.0, 2.6)), mat3(vec3(-7.8, -0.1, -14.3), vec3(0.0, 0.0, 2.6), vec3(2.6, 0.0, 2.6)), mat3(vec3(-7.8, -0.1, -14.3), vec3(2.6, 0.0, 2.6), vec3(2.6, 0.0, 0.0)), mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 0.0, 2.6), vec3(0.0, 2.6, 2.6)), mat3(vec3(-7.8, -2.7, -14.3), vec3(0.0, 2.6, 2.6), vec3(0.0, 2.6, 0.0)), mat3(vec3(-5.2, -2.7, -14.3), vec3(0.0, 2.6, 0.0), vec3(0.0, 2.6, 2.6)), mat3(vec3(-5.2, -2.7, -14.3), vec3(0.0, 2.6, 2.6), vec3(0.0, 0.0, 2.6)));
const int _1068[14] = int[](7, 7, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4, 4);
const vec3 _1080[1] = vec3[](vec3(-6.5, -1.4, -13.0));
const mat3 _1100[1] = mat3[](mat3(vec3(0.0, -0.19611613, 0.9805807), vec3(0.9593508, -0.2767358, -0.055347163), vec3(0.28221625, 0.94072086, 0.18814418)));
const vec2 _1111[1] = vec2[](vec2(0.8, 0.28));
const int _1120[1] = int[](9);
const vec4 _1161[15] = vec4[](vec4(0.15, 0.3, 0.85, 0.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(0.5, 0.55, 0.6, 0.0), vec4(0.96, 0.98, 1.0, 2.0), vec4(1.0, 1.0, 1.0, 3.0), vec4(0.15, 0.7, 0.2, 0.0), vec4(0.9, 0.9, 0.92, 1.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(0.95, 0.45, 0.1, 0.0), vec4(0.55, 0.2, 0.75, 0.0), vec4(0.85, 0.15, 0.12, 0.0), vec4(1.0, 0.92, 0.65, 4.0), vec4(0.9, 0.9, 0.9, 0.0), vec4(0.9, 0.8, 0.2, 0.0));
const vec4 _1184[15] = vec4[](vec4(0.5, 30.0, 1.5, 0.0), vec4(0.1, 30.0, 1.5, 0.0), vec4(0.25, 40.0, 1.5, 0.0), vec4(0.1, 30.0, 1.5, 0.0), vec4(0.9, 80.0, 1.5, 0.0), vec4(0.8, 60.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.6, 30.0, 1.5, 0.0), vec4(0.05, 30.0, 1.5, 0.0), vec4(0.6, 50.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0));
const vec4 _1198[15] = vec4[](vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(0.143, 0.374, 1.442, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, 3.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0));
const vec4 _1212[15] = vec4[](vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, 2.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(3.983, 2.385, 1.603, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, 4.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0));
const vec4 _1268[1] = vec4[](vec4(-30.0, 22.0, -72.0, 5.0));
const vec4 _1277[1] = vec4[](vec4(1.0, 0.65, 0.25, 14.0));

struct Pending
{
    Ray ray;
    vec3 coeff;
    int level;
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

in vec3 v_ray;
layout(location = 0) out vec4 frag_color;

Ray sb_camera_ray(vec3 canvas_ray)
{
    return Ray(u_eye, normalize(canvas_ray));
}

Hit sb_no_hit()
{
    return Hit(1e+30, vec3(0.0, 1.0, 0.0), -1, vec2(0.0), vec3(1.0, 0.0, 0.0), 0.0);
}

vec4 sb_sphere_at(int i)
{
    return _872[i];
}

vec3 sb_sphere_arm(vec4 row)
{
    return row.xyz * (-row.w);
}

vec3 sb_ray_point(vec3 f, vec3 dir, float s)
{
    float as = abs(s);
    float _1907 = 0.0;
    if (as < 2048.0)
    {
        _1907 = 1.0;
    }
    else
    {
        float _1914 = 0.0;
        if (as < 32768.0)
        {
            _1914 = 16.0;
        }
        else
        {
            _1914 = (as < 524288.0) ? 256.0 : 4096.0;
        }
        _1907 = _1914;
    }
    float q = _1907;
    float s_hi = floor(s / q) * q;
    vec3 d_hi = floor(dir * 4096.0) * 0.00024414062;
    return (f + (d_hi * s_hi)) + (((dir - d_hi) * s_hi) + (dir * (s - s_hi)));
}

float sb_sphere_roots(vec3 perp, float b, float r2, float c, float t_min)
{
    float _1965 = 0.0;
    if ((b * b) < r2)
    {
        _1965 = (b * b) - c;
    }
    else
    {
        _1965 = r2 - dot(perp, perp);
    }
    float disc = _1965;
    float t = 1e+30;
    if (disc >= 0.0)
    {
        float q = b + (((b >= 0.0) ? 1.0 : (-1.0)) * sqrt(disc));
        float _1997 = 0.0;
        if (q != 0.0)
        {
            _1997 = c / q;
        }
        else
        {
            _1997 = 0.0;
        }
        float t0 = _1997;
        float t1 = q;
        float near_t = min(t0, t1);
        float far_t = max(t0, t1);
        float _2018 = 0.0;
        if (near_t > t_min)
        {
            _2018 = near_t;
        }
        else
        {
            _2018 = (far_t > t_min) ? far_t : 1e+30;
        }
        t = _2018;
    }
    return t;
}

float sb_hit_sphere(Ray ray, vec4 sphere, float t_min)
{
    vec3 fp = ray.origin - sphere.xyz;
    vec3 arm = sb_sphere_arm(sphere);
    vec3 f = fp + arm;
    float b = -dot(f, ray.dir);
    float c = dot(fp, fp + (arm * 2.0));
    return sb_sphere_roots(sb_ray_point(f, ray.dir, b), b, dot(arm, arm), c, t_min);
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

float sb_sphere_scale(vec4 row)
{
    return length(row.xyz);
}

void sb_record_sphere(inout Hit hit, Ray ray, float t, vec4 sphere, int material)
{
    vec3 n = normalize(((ray.origin - sphere.xyz) + (ray.dir * t)) + sb_sphere_arm(sphere));
    sb_record(hit, t, n, material, vec2(-1.0), vec3(0.0));
    hit.scale = sb_sphere_scale(sphere);
}

int sb_sphere_mat_at(int i)
{
    return _892[i];
}

vec4 sb_moving_base_at(int i)
{
    return _911[i];
}

vec4 sb_moving_u_at(int i)
{
    return _924[i];
}

vec4 sb_moving_v_at(int i)
{
    return _935[i];
}

vec4 sb_sphere_row(vec3 centre, float radius)
{
    float lc = length(centre);
    float eps = radius * 9.094947e-13;
    float s = lc - radius;
    float _1404 = 0.0;
    if (abs(s) < eps)
    {
        _1404 = -eps;
    }
    else
    {
        _1404 = s;
    }
    s = _1404;
    vec3 _1415 = vec3(0.0);
    if (lc > 0.0)
    {
        _1415 = centre / vec3(lc);
    }
    else
    {
        _1415 = vec3(0.0, 1.0, 0.0);
    }
    vec3 e = _1415;
    return vec4(e * s, radius / s);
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
    return _944[i];
}

vec4 sb_plane_at(int i)
{
    return _957[i];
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
    return _968[i];
}

vec4 sb_plane_v_at(int i)
{
    return _976[i];
}

int sb_plane_mat_at(int i)
{
    return _985[i];
}

vec3 sb_disc_n_at(int i)
{
    return _1005[i];
}

vec4 sb_disc_at(int i)
{
    return _996[i];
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
    return _1014[i];
}

mat3 sb_tri_at(int i)
{
    return _1059[i];
}

vec3 sb_permute(vec3 v, int kz)
{
    vec3 _2207 = vec3(0.0);
    if (kz == 0)
    {
        _2207 = v.yzx;
    }
    else
    {
        vec3 _2215 = vec3(0.0);
        if (kz == 1)
        {
            _2215 = v.zxy;
        }
        else
        {
            _2215 = v;
        }
        _2207 = _2215;
    }
    return _2207;
}

float sb_edge(vec2 p, vec2 q)
{
    bool _2231 = p.x > q.x;
    bool _2248 = false;
    if (!_2231)
    {
        bool _2239 = p.x == q.x;
        bool _2247 = false;
        if (_2239)
        {
            _2247 = p.y > q.y;
        }
        else
        {
            _2247 = _2239;
        }
        _2248 = _2247;
    }
    else
    {
        _2248 = _2231;
    }
    bool swap = _2248;
    vec2 lo = swap ? q : p;
    vec2 hi = swap ? p : q;
    float e = (lo.x * hi.y) - (lo.y * hi.x);
    float _2275 = 0.0;
    if (swap)
    {
        _2275 = -e;
    }
    else
    {
        _2275 = e;
    }
    return _2275;
}

float sb_hit_triangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min)
{
    vec3 ad = abs(ray.dir);
    int _2295 = 0;
    if (ad.x > ad.y)
    {
        _2295 = (ad.x > ad.z) ? 0 : 2;
    }
    else
    {
        _2295 = (ad.y > ad.z) ? 1 : 2;
    }
    int kz = _2295;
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
    bool _2430 = ((u < 0.0) || (v < 0.0)) || (w < 0.0);
    bool _2441 = false;
    if (_2430)
    {
        _2441 = ((u > 0.0) || (v > 0.0)) || (w > 0.0);
    }
    else
    {
        _2441 = _2430;
    }
    bool outside = _2441;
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
    return _1068[i];
}

vec3 sb_torus_centre_at(int i)
{
    return _1080[i];
}

mat3 sb_torus_frame_at(int i)
{
    return _1100[i];
}

vec2 sb_torus_radii_at(int i)
{
    return _1111[i];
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
        float _1729 = 0.0;
        if (d1 != 0.0)
        {
            _1729 = c1 / d1;
        }
        else
        {
            _1729 = 0.0;
        }
        d2 = _1729;
    }
    if (valid)
    {
        float h1 = ((d1 * d1) - z) + d2;
        if (h1 > 0.0)
        {
            h1 = sqrt(h1);
            vec2 _1766 = vec2(((-d1) - h1) - k3, ((-d1) + h1) - k3);
            roots.x = _1766.x;
            roots.y = _1766.y;
        }
        float h2 = ((d1 * d1) - z) - d2;
        if (h2 > 0.0)
        {
            h2 = sqrt(h2);
            vec2 _1795 = vec2((d1 - h2) - k3, (d1 + h2) - k3);
            roots.z = _1795.x;
            roots.w = _1795.y;
        }
        if (po < 0.0)
        {
            float _1807 = 0.0;
            if (roots.x < 1e+30)
            {
                _1807 = 2.0 / roots.x;
            }
            else
            {
                _1807 = 1e+30;
            }
            float _1818 = 0.0;
            if (roots.y < 1e+30)
            {
                _1818 = 2.0 / roots.y;
            }
            else
            {
                _1818 = 1e+30;
            }
            float _1829 = 0.0;
            if (roots.z < 1e+30)
            {
                _1829 = 2.0 / roots.z;
            }
            else
            {
                _1829 = 1e+30;
            }
            float _1840 = 0.0;
            if (roots.w < 1e+30)
            {
                _1840 = 2.0 / roots.w;
            }
            else
            {
                _1840 = 1e+30;
            }
            roots = vec4(_1807, _1818, _1829, _1840);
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
    float _2534 = 0.0;
    if (df != 0.0)
    {
        _2534 = f / df;
    }
    else
    {
        _2534 = 0.0;
    }
    float dt = _2534;
    float _2547 = 0.0;
    if (abs(dt) < (0.1 * small_r))
    {
        _2547 = t - dt;
    }
    else
    {
        _2547 = t;
    }
    return _2547;
}

float sb_torus_take(float best, vec3 ro, vec3 rd, float big_r, float small_r, float t, float t_min)
{
    float tr = t;
    if (t < 1e+30)
    {
        tr = sb_torus_newton(ro, rd, big_r, small_r, t);
        tr = sb_torus_newton(ro, rd, big_r, small_r, tr);
    }
    float _2589 = 0.0;
    if (tr > t_min)
    {
        _2589 = min(best, tr);
    }
    else
    {
        _2589 = best;
    }
    return _2589;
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
        float _2745 = 0.0;
        if (tl < 1e+30)
        {
            _2745 = (tl * big_r) + shift;
        }
        else
        {
            _2745 = 1e+30;
        }
        t = _2745;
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
    return _1120[i];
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
    vec3 _2914 = vec3(0.0);
    if (len2 > 1e-12)
    {
        _2914 = t * inversesqrt(len2);
    }
    else
    {
        _2914 = vec3(1.0, 0.0, 0.0);
    }
    return _2914;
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
    for (int i = 0; i < 108; i++)
    {
        vec4 sphere = sb_sphere_at(i);
        float t = sb_hit_sphere(ray, sphere, t_min);
        if (sb_nearer(t, hit.t, origin_scale))
        {
            sb_record_sphere(hit, ray, t, sphere, 0);
            sphere_hit = i;
        }
    }
    if (sphere_hit >= 0)
    {
        hit.material = sb_sphere_mat_at(sphere_hit);
    }
    for (int i_1 = 0; i_1 < 2; i_1++)
    {
        vec4 sphere_1 = sb_moving_sphere(i_1);
        float t_1 = sb_hit_sphere(ray, sphere_1, t_min);
        if (sb_nearer(t_1, hit.t, origin_scale))
        {
            sb_record_sphere(hit, ray, t_1, sphere_1, sb_moving_mat_at(i_1));
        }
    }
    for (int i_2 = 0; i_2 < 1; i_2++)
    {
        vec4 plane = sb_plane_at(i_2);
        float t_2 = sb_hit_plane(ray, plane, t_min);
        if (sb_nearer(t_2, hit.t, origin_scale))
        {
            vec3 p = ray.origin + (ray.dir * t_2);
            vec4 pu = sb_plane_u_at(i_2);
            vec4 pv = sb_plane_v_at(i_2);
            vec2 uv = vec2(dot(p, pu.xyz) + pu.w, dot(p, pv.xyz) + pv.w);
            sb_record(hit, t_2, plane.xyz, sb_plane_mat_at(i_2), uv, normalize(pu.xyz));
        }
    }
    for (int i_3 = 0; i_3 < 1; i_3++)
    {
        vec3 n = sb_disc_n_at(i_3);
        float t_3 = sb_hit_disc(ray, sb_disc_at(i_3), n, t_min);
        if (sb_nearer(t_3, hit.t, origin_scale))
        {
            sb_record(hit, t_3, n, sb_disc_mat_at(i_3), vec2(0.0), vec3(1.0, 0.0, 0.0));
        }
    }
    int tri_hit = -1;
    for (int i_4 = 0; i_4 < 14; i_4++)
    {
        mat3 tri = sb_tri_at(i_4);
        float t_4 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], t_min);
        if (sb_nearer(t_4, hit.t, origin_scale))
        {
            sb_record(hit, t_4, normalize(cross(tri[1], tri[2])), 0, vec2(0.0), normalize(tri[1]));
            tri_hit = i_4;
        }
    }
    if (tri_hit >= 0)
    {
        hit.material = sb_tri_mat_at(tri_hit);
    }
    for (int i_5 = 0; i_5 < 1; i_5++)
    {
        vec3 centre = sb_torus_centre_at(i_5);
        mat3 frame = sb_torus_frame_at(i_5);
        vec2 radii = sb_torus_radii_at(i_5);
        float t_5 = sb_hit_torus(ray, centre, frame, radii.x, radii.y, t_min);
        if (sb_nearer(t_5, hit.t, origin_scale))
        {
            vec3 n_1 = sb_torus_normal(ray.origin + (ray.dir * t_5), centre, frame, radii.x, radii.y);
            sb_record(hit, t_5, n_1, sb_torus_mat_at(i_5), vec2(0.0), vec3(1.0, 0.0, 0.0));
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
    return _1268[i];
}

vec4 sb_glow_color_at(int i)
{
    return _1277[i];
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
        bool _3815 = t_close > 0.0;
        bool _3824 = false;
        if (_3815)
        {
            _3824 = t_close < (hit_t + sphere.w);
        }
        else
        {
            _3824 = _3815;
        }
        if (_3824)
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
    return texture(t_sky, uv).xyz;
}

vec3 sb_background(vec3 dir)
{
    return sb_sample_sky(sb_direction_uv(dir));
}

vec4 sb_mat_albedo_at(int i)
{
    return _1161[i];
}

vec4 sb_mat_spec_at(int i)
{
    return _1184[i];
}

vec4 sb_mat_n_at(int i)
{
    return _1198[i];
}

vec4 sb_mat_k_at(int i)
{
    return _1212[i];
}

Material sb_material(int id)
{
    Material m = Material(vec3(0.0), 0.0, 0.0, 1.0, 1.0, vec3(1.0), vec3(0.0), -1, -1);
    if ((id >= 0) && (id < 15))
    {
        vec4 albedo = sb_mat_albedo_at(id);
        vec4 spec = sb_mat_spec_at(id);
        vec4 n = sb_mat_n_at(id);
        vec4 k = sb_mat_k_at(id);
        m = Material(albedo.xyz, albedo.w, spec.x, spec.y, spec.z, n.xyz, k.xyz, int(n.w), int(k.w));
    }
    return m;
}

vec3 sb_sample_texture(int slot, vec2 uv)
{
    vec3 c = vec3(1.0);
    if (slot == 0)
    {
        c = texture(t_checker, uv).xyz;
    }
    if (slot == 1)
    {
        c = texture(t_earth, uv).xyz;
    }
    if (slot == 2)
    {
        c = texture(t_earth_normal, uv).xyz;
    }
    if (slot == 3)
    {
        c = texture(t_moon, uv).xyz;
    }
    if (slot == 4)
    {
        c = texture(t_moon_normal, uv).xyz;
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

vec3 sb_offset_origin(vec3 p, vec3 n, vec3 from, float scale)
{
    vec3 m = max(abs(p), abs(from));
    return p + (n * max(1e-30, 3.8146973e-06 * max(max(m.x, max(m.y, m.z)), scale)));
}

float sb_hit_sphere_shadow(Ray ray, vec4 sphere, float t_min)
{
    vec3 fp = ray.origin - sphere.xyz;
    vec3 arm = sb_sphere_arm(sphere);
    vec3 f = fp + arm;
    float b = -dot(f, ray.dir);
    return sb_sphere_roots(f + (ray.dir * b), b, dot(arm, arm), dot(fp, fp + (arm * 2.0)), t_min);
}

bool sb_occluded(Ray ray, float max_t)
{
    bool blocked = false;
    for (int i = 0; i < 107; i++)
    {
        bool _3510 = false;
        if (!blocked)
        {
            int param = i;
            Ray param_1 = ray;
            vec4 param_2 = sb_sphere_at(param);
            float param_3 = 0.0;
            _3510 = sb_hit_sphere_shadow(param_1, param_2, param_3) < max_t;
        }
        else
        {
            _3510 = blocked;
        }
        blocked = _3510;
    }
    for (int i_1 = 0; i_1 < 2; i_1++)
    {
        bool _3535 = false;
        if (!blocked)
        {
            int param_4 = i_1;
            Ray param_5 = ray;
            vec4 param_6 = sb_moving_sphere(param_4);
            float param_7 = 0.0;
            _3535 = sb_hit_sphere_shadow(param_5, param_6, param_7) < max_t;
        }
        else
        {
            _3535 = blocked;
        }
        blocked = _3535;
    }
    for (int i_2 = 0; i_2 < 1; i_2++)
    {
        bool _3560 = false;
        if (!blocked)
        {
            int param_8 = i_2;
            Ray param_9 = ray;
            vec4 param_10 = sb_plane_at(param_8);
            float param_11 = 0.0;
            _3560 = sb_hit_plane(param_9, param_10, param_11) < max_t;
        }
        else
        {
            _3560 = blocked;
        }
        blocked = _3560;
    }
    for (int i_3 = 0; i_3 < 1; i_3++)
    {
        bool _3589 = false;
        if (!blocked)
        {
            int param_12 = i_3;
            int param_13 = i_3;
            Ray param_14 = ray;
            vec4 param_15 = sb_disc_at(param_12);
            vec3 param_16 = sb_disc_n_at(param_13);
            float param_17 = 0.0;
            _3589 = sb_hit_disc(param_14, param_15, param_16, param_17) < max_t;
        }
        else
        {
            _3589 = blocked;
        }
        blocked = _3589;
    }
    for (int i_4 = 0; i_4 < 14; i_4++)
    {
        mat3 tri = sb_tri_at(i_4);
        bool _3623 = false;
        if (!blocked)
        {
            _3623 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0) < max_t;
        }
        else
        {
            _3623 = blocked;
        }
        blocked = _3623;
    }
    for (int i_5 = 0; i_5 < 1; i_5++)
    {
        vec2 radii = sb_torus_radii_at(i_5);
        bool _3662 = false;
        if (!blocked)
        {
            int param_25 = i_5;
            int param_26 = i_5;
            Ray param_27 = ray;
            vec3 param_28 = sb_torus_centre_at(param_25);
            mat3 param_29 = sb_torus_frame_at(param_26);
            float param_30 = radii.x;
            float param_31 = radii.y;
            float param_32 = 0.0;
            _3662 = sb_hit_torus(param_27, param_28, param_29, param_30, param_31, param_32) < max_t;
        }
        else
        {
            _3662 = blocked;
        }
        blocked = _3662;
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

vec3 sb_shade(Ray ray, vec3 p, vec3 n, float scale, Material m, vec3 albedo)
{
    if (m.kind == 4.0)
    {
        return albedo;
    }
    bvec3 _3687 = bvec3(m.kind == 0.0);
    vec3 diffuse_weight = vec3(_3687.x ? albedo.x : vec3(0.0).x, _3687.y ? albedo.y : vec3(0.0).y, _3687.z ? albedo.z : vec3(0.0).z);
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
            bool _3728 = sb_on(cfg_shadows);
            bool _3747 = false;
            if (_3728)
            {
                _3747 = sb_occluded(Ray(sb_offset_origin(p, n, ray.origin, scale), l), dist);
            }
            else
            {
                _3747 = _3728;
            }
            if (_3747)
            {
                visible = 0.0;
            }
            vec3 h = normalize(l - ray.dir);
            float spec = m.specular * pow(max(dot(n, h), 0.0), m.shininess);
            color += ((sb_light_color(i) * visible) * ((diffuse_weight * ndl) + vec3(spec)));
        }
    }
    return color;
}

vec3 sb_fresnel_schlick(float cos_theta, vec3 f0)
{
    float m = clamp(1.0 - cos_theta, 0.0, 1.0);
    float m2 = m * m;
    return f0 + ((vec3(1.0) - f0) * ((m2 * m2) * m));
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
    Pending stack[8] = Pending[](Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0), 0), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0), 0), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0), 0), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0), 0), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0), 0), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0), 0), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0), 0), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0), 0));
    for (int i = 0; i < 8; i++)
    {
        stack[i] = Pending(Ray(vec3(0.0), vec3(0.0, 0.0, 1.0)), vec3(0.0), 0);
    }
    int stack_size = 0;
    vec3 _3957 = vec3(0.0);
    float _4067 = 0.0;
    float _4099 = 0.0;
    for (int _step = 0; _step < 255; _step++)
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
                _3957 = hit.normal;
            }
            else
            {
                _3957 = -hit.normal;
            }
            vec3 n = _3957;
            vec3 albedo = m.albedo;
            if (m._texture >= 0)
            {
                albedo *= sb_sample_texture(m._texture, hit.uv);
            }
            bool _3987 = sb_on(cfg_normal_maps);
            bool _3993 = false;
            if (_3987)
            {
                _3993 = m.normal_map >= 0;
            }
            else
            {
                _3993 = _3987;
            }
            if (_3993)
            {
                n = sb_apply_normal_map(n, hit.tangent, sb_sample_texture(m.normal_map, hit.uv));
            }
            color += (coeff * sb_shade(ray, p, n, hit.scale, m, albedo));
            float cos_i = clamp(-dot(ray.dir, n), 0.0, 1.0);
            bool _4038 = level < cfg_depth;
            bool _4044 = false;
            if (_4038)
            {
                _4044 = m.kind != 0.0;
            }
            else
            {
                _4044 = _4038;
            }
            bool _4050 = false;
            if (_4044)
            {
                _4050 = m.kind != 4.0;
            }
            else
            {
                _4050 = _4044;
            }
            if (_4050)
            {
                alive = true;
                level++;
                vec3 reflected = reflect(ray.dir, n);
                if (m.kind == 2.0)
                {
                    if (entering)
                    {
                        _4067 = 1.0 / m.ior;
                    }
                    else
                    {
                        _4067 = m.ior;
                    }
                    float eta = _4067;
                    vec3 refracted = refract(ray.dir, n, eta);
                    if (dot(refracted, refracted) > 0.0)
                    {
                        float f0 = (m.ior - 1.0) / (m.ior + 1.0);
                        if (entering)
                        {
                            _4099 = cos_i;
                        }
                        else
                        {
                            _4099 = clamp(-dot(normalize(refracted), n), 0.0, 1.0);
                        }
                        vec3 fresnel = sb_fresnel_schlick(_4099, vec3(f0 * f0));
                        Pending next = Pending(Ray(sb_offset_origin(p, -n, ray.origin, hit.scale), normalize(refracted)), (coeff * (vec3(1.0) - fresnel)) * albedo, level);
                        for (int i_1 = 0; i_1 < 8; i_1++)
                        {
                            if (i_1 == stack_size)
                            {
                                stack[i_1] = next;
                            }
                        }
                        stack_size++;
                        coeff *= fresnel;
                    }
                }
                if (m.kind == 1.0)
                {
                    coeff *= sb_fresnel_schlick(cos_i, albedo);
                }
                if (m.kind == 3.0)
                {
                    coeff *= sb_fresnel_conductor(cos_i, m.n, m.k);
                }
                ray = Ray(sb_offset_origin(p, n, ray.origin, hit.scale), normalize(reflected));
            }
        }
        if (!alive)
        {
            if (stack_size == 0)
            {
                break;
            }
            stack_size--;
            for (int i_2 = 0; i_2 < 8; i_2++)
            {
                if (i_2 == stack_size)
                {
                    ray = stack[i_2].ray;
                    coeff = stack[i_2].coeff;
                    level = stack[i_2].level;
                }
            }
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
    frag_color = vec4(sb_apply_color_mode(clamp(color, vec3(0.0), vec3(1.0))), 1.0);
}

