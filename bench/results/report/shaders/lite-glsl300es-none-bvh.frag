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

struct BvhLeaf
{
    int kind;
    int count;
    int first;
    vec4 keys;
};

struct BvhClosest
{
    Hit hit;
    float key;
    int kind;
    int row;
};

const vec4 _373[8] = vec4[](vec4(-30.0, 22.0, -72.0, 5.0), vec4(-4.5, -2.2, -14.0, 0.8), vec4(1.6, -2.4, -8.4, 0.6), vec4(-0.4, -2.5, -7.8, 0.5), vec4(-1.8, -2.6, -7.2, 0.4), vec4(3.2, -2.0, -10.8, 1.0), vec4(-2.8, -2.0, -10.0, 1.0), vec4(0.0, -1.4, -12.0, 1.5));
const int _390[8] = int[](9, 8, 6, 0, 10, 4, 3, 1);
const vec4 _406[2] = vec4[](vec4(4.8, -1.5, -14.5, 0.8), vec4(0.0, -0.8, -12.0, 0.4));
const vec4 _419[2] = vec4[](vec4(0.0, 0.0, 0.0, 1.5707964), vec4(2.6, 0.0, 0.0, 0.31415927));
const vec4 _428[2] = vec4[](vec4(0.0, 0.6, 0.0, 0.0), vec4(0.0, 0.0, -2.6, 0.0));
const int _438[2] = int[](5, 7);
const vec4 _451[1] = vec4[](vec4(0.0, -3.0, -12.0, 9.0));
const vec3 _461[1] = vec3[](vec3(0.0, 1.0, 0.0));
const int _471[1] = int[](2);
const mat3 _487[2] = mat3[](mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 0.0, 0.0), vec3(9.0, 5.0, 0.0)), mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 5.0, 0.0), vec3(0.0, 5.0, 0.0)));
const int _495[2] = int[](6, 6);
const mat3 _628[17] = mat3[](mat3(vec3(-35.00132, -3.0003529, -77.00133), vec3(9.000354, 27.00132, -2.9996471), vec3(17.0, 0.0, 0.0)), mat3(vec3(-35.00132, 16.99868, -77.00133), vec3(-24.99868, 27.00132, -66.99867), vec3(0.0, 17.0, 0.0)), mat3(vec3(-9.000354, -3.0003529, -21.000355), vec3(9.000354, 2.000288, -2.9996471), vec3(17.0, 0.0, 0.0)), mat3(vec3(-9.000354, -3.0003529, -21.000355), vec3(9.000354, -2.9996471, -2.9996471), vec3(0.0, 105.0, 0.0)), mat3(vec3(-5.300246, -3.000288, -18.00029), vec3(5.600247, 2.000288, -6.7998695), vec3(17.0, 0.0, 0.0)), mat3(vec3(-5.300246, -3.000288, -18.00029), vec3(5.600247, 2.000288, -13.199754), vec3(10.0, 0.0, 0.0)), mat3(vec3(-5.300246, -3.0002453, -15.300247), vec3(5.600247, -0.09975366, -13.199754), vec3(9.0, 0.0, 0.0)), mat3(vec3(-5.300246, -3.0002453, -14.800246), vec3(-3.6997545, -1.3997546, -13.199754), vec3(1.0, 137.0, 0.0)), mat3(vec3(3.9997535, -2.9002466, -15.300247), vec3(5.600247, -0.09975366, -13.699753), vec3(0.0, 217.0, 0.0)), mat3(vec3(-4.5002885, -3.000288, -18.00029), vec3(4.5002885, 2.000288, -17.99971), vec3(0.0, 306.0, 0.0)), mat3(vec3(-3.8001847, -3.00019, -15.0002365), vec3(4.20019, 0.10021294, -6.7998695), vec3(17.0, 0.0, 0.0)), mat3(vec3(-2.2001305, -3.0001469, -9.000148), vec3(2.200147, -1.7998533, -6.7998695), vec3(2.0, 331.0, 0.0)), mat3(vec3(-3.8001847, -3.00019, -15.0002365), vec3(4.20019, 0.10021294, -8.9997635), vec3(17.0, 0.0, 0.0)), mat3(vec3(-3.8001847, -3.00019, -11.800191), vec3(4.20019, -0.99981016, -8.999815), vec3(5.0, 394.0, 0.0)), mat3(vec3(-3.0002353, -2.9002132, -15.0002365), vec3(3.0002353, 0.10021294, -8.9997635), vec3(17.0, 0.0, 0.0)), mat3(vec3(-1.500213, -2.9002132, -13.500214), vec3(1.500213, 0.10021294, -10.499786), vec3(7.0, 457.0, 0.0)), mat3(vec3(-3.0002353, -1.2002352, -15.0002365), vec3(3.0002353, -0.39976484, -8.9997635), vec3(1.0, 537.0, 0.0)));
const vec4 _653[9] = vec4[](vec4(7.0, 0.0, 0.0, 0.0), vec4(10.0, 0.0, 0.0, 0.0), vec4(4.0, 0.0, 0.0, 0.0), vec4(9.0, 0.0, 0.0, 0.0), vec4(11.0, 12.0, 0.0, 0.0), vec4(3.0, 5.0, 6.0, 0.0), vec4(1.0, 2.0, 0.0, 0.0), vec4(0.0), vec4(8.0, 0.0, 0.0, 0.0));
const vec4 _685[11] = vec4[](vec4(0.15, 0.3, 0.85, 0.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(0.5, 0.55, 0.6, 0.0), vec4(0.96, 0.98, 1.0, 2.0), vec4(1.0, 1.0, 1.0, 3.0), vec4(0.15, 0.7, 0.2, 0.0), vec4(0.9, 0.9, 0.92, 1.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(0.85, 0.15, 0.12, 0.0), vec4(1.0, 0.92, 0.65, 4.0), vec4(0.9, 0.9, 0.9, 0.0));
const vec4 _707[11] = vec4[](vec4(0.5, 30.0, 1.5, 0.0), vec4(0.25, 40.0, 1.5, 0.0), vec4(0.1, 30.0, 1.5, 0.0), vec4(0.9, 80.0, 1.5, 0.0), vec4(0.8, 60.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.6, 30.0, 1.5, 0.0), vec4(0.05, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0));
const vec4 _721[11] = vec4[](vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(0.143, 0.374, 1.442, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, 2.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0));
const vec4 _735[11] = vec4[](vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, 1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(3.983, 2.385, 1.603, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, 3.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0));
const vec4 _785[1] = vec4[](vec4(-30.0, 22.0, -72.0, 5.0));
const vec4 _794[1] = vec4[](vec4(1.0, 0.65, 0.25, 14.0));

struct Pending
{
    Ray ray;
    vec3 coeff;
    int level;
};

uniform highp sampler2D t_sky;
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

vec3 sb_bvh_inverse(vec3 dir)
{
    vec3 s = vec3((dir.x < 0.0) ? (-1.0) : 1.0, (dir.y < 0.0) ? (-1.0) : 1.0, (dir.z < 0.0) ? (-1.0) : 1.0);
    return s / max(abs(dir), vec3(1e-30));
}

int sb_bvh_order(vec3 dir)
{
    return 0;
}

mat3 sb_bvh_node_at(int i)
{
    return _628[i];
}

float sb_bvh_margin(float hit_t, float origin_scale)
{
    return 3.8146973e-06 * max(hit_t, origin_scale);
}

bool sb_bvh_box_hit(Ray ray, vec3 inv, mat3 node, float max_t)
{
    vec3 a = (node[0] - ray.origin) * inv;
    vec3 b = (node[1] - ray.origin) * inv;
    vec3 near = min(a, b);
    vec3 far = max(a, b);
    float t0 = max(max(near.x, near.y), near.z);
    float t1 = min(min(far.x, far.y), far.z);
    return ((t0 <= t1) && (t1 >= 0.0)) && (t0 <= max_t);
}

vec4 sb_bvh_keys_at(int i)
{
    return _653[i];
}

BvhLeaf sb_bvh_leaf(mat3 node)
{
    int code = int(node[2].y);
    int leaf = code / 64;
    int rest = code - (64 * leaf);
    int kind = rest / 8;
    return BvhLeaf(kind, rest - (8 * kind), int(node[2].x), sb_bvh_keys_at(leaf));
}

vec4 sb_sphere_at(int i)
{
    return _373[i];
}

vec4 sb_moving_base_at(int i)
{
    return _406[i];
}

vec4 sb_moving_u_at(int i)
{
    return _419[i];
}

vec4 sb_moving_v_at(int i)
{
    return _428[i];
}

vec4 sb_moving_sphere(int i)
{
    vec4 base = sb_moving_base_at(i);
    vec4 u = sb_moving_u_at(i);
    vec4 v = sb_moving_v_at(i);
    float angle = (u.w * u_time) + v.w;
    return vec4((base.xyz + (u.xyz * cos(angle))) + (v.xyz * sin(angle)), base.w);
}

vec4 sb_bvh_sphere(int kind, int row)
{
    vec4 s = vec4(0.0);
    if (kind <= 2)
    {
        s = sb_sphere_at(row);
    }
    if (kind >= 3)
    {
        s = sb_moving_sphere(row);
    }
    return s;
}

vec3 sb_ray_point(vec3 f, vec3 dir, float s)
{
    float as = abs(s);
    float _936 = 0.0;
    if (as < 2048.0)
    {
        _936 = 1.0;
    }
    else
    {
        float _943 = 0.0;
        if (as < 32768.0)
        {
            _943 = 16.0;
        }
        else
        {
            _943 = (as < 524288.0) ? 256.0 : 4096.0;
        }
        _936 = _943;
    }
    float q = _936;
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
        float _1017 = 0.0;
        if (q != 0.0)
        {
            _1017 = c / q;
        }
        else
        {
            _1017 = 0.0;
        }
        float t0 = _1017;
        float t1 = q;
        float near_t = min(t0, t1);
        float far_t = max(t0, t1);
        float _1038 = 0.0;
        if (near_t > t_min)
        {
            _1038 = near_t;
        }
        else
        {
            _1038 = (far_t > t_min) ? far_t : 1e+30;
        }
        t = _1038;
    }
    return t;
}

float sb_hit_sphere(Ray ray, vec4 sphere, float t_min)
{
    vec3 f = ray.origin - sphere.xyz;
    float b = -dot(f, ray.dir);
    return sb_sphere_roots(f, sb_ray_point(f, ray.dir, b), b, sphere.w * sphere.w, t_min);
}

bool sb_bvh_closer(float t, float key, float hit_t, float hit_key, float origin_scale)
{
    float margin = sb_bvh_margin(hit_t, origin_scale);
    bool _1928 = t < (hit_t - margin);
    bool _1944 = false;
    if (!_1928)
    {
        _1944 = ((t <= (hit_t + margin)) && (t < 1e+30)) && (key < hit_key);
    }
    else
    {
        _1944 = _1928;
    }
    return _1944;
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

void sb_bvh_take(inout BvhClosest c, float key, int kind, int row)
{
    c.key = key;
    c.kind = kind;
    c.row = row;
}

vec3 sb_disc_n_at(int i)
{
    return _461[i];
}

vec4 sb_disc_at(int i)
{
    return _451[i];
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

mat3 sb_tri_at(int i)
{
    return _487[i];
}

vec3 sb_permute(vec3 v, int kz)
{
    vec3 _1202 = vec3(0.0);
    if (kz == 0)
    {
        _1202 = v.yzx;
    }
    else
    {
        vec3 _1210 = vec3(0.0);
        if (kz == 1)
        {
            _1210 = v.zxy;
        }
        else
        {
            _1210 = v;
        }
        _1202 = _1210;
    }
    return _1202;
}

float sb_edge(vec2 p, vec2 q)
{
    bool _1226 = p.x > q.x;
    bool _1243 = false;
    if (!_1226)
    {
        bool _1234 = p.x == q.x;
        bool _1242 = false;
        if (_1234)
        {
            _1242 = p.y > q.y;
        }
        else
        {
            _1242 = _1234;
        }
        _1243 = _1242;
    }
    else
    {
        _1243 = _1226;
    }
    bool swap = _1243;
    vec2 lo = swap ? q : p;
    vec2 hi = swap ? p : q;
    float e = (lo.x * hi.y) - (lo.y * hi.x);
    float _1270 = 0.0;
    if (swap)
    {
        _1270 = -e;
    }
    else
    {
        _1270 = e;
    }
    return _1270;
}

float sb_hit_triangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min)
{
    vec3 ad = abs(ray.dir);
    int _1290 = 0;
    if (ad.x > ad.y)
    {
        _1290 = (ad.x > ad.z) ? 0 : 2;
    }
    else
    {
        _1290 = (ad.y > ad.z) ? 1 : 2;
    }
    int kz = _1290;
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
    bool _1425 = ((u < 0.0) || (v < 0.0)) || (w < 0.0);
    bool _1436 = false;
    if (_1425)
    {
        _1436 = ((u > 0.0) || (v > 0.0)) || (w > 0.0);
    }
    else
    {
        _1436 = _1425;
    }
    bool outside = _1436;
    float det = (u + v) + w;
    if ((!outside) && (det != 0.0))
    {
        float tt = ((((u * a.z) + (v * b.z)) + (w * c.z)) * sz) / det;
        t = (tt > t_min) ? tt : 1e+30;
    }
    return t;
}

void sb_bvh_test_leaf(Ray ray, BvhLeaf leaf, float origin_scale, inout BvhClosest c)
{
    for (int k = 0; k < 4; k++)
    {
        if (k < leaf.count)
        {
            int row = leaf.first + k;
            float key = leaf.keys[k];
            if (leaf.kind <= 4)
            {
                vec4 sphere = sb_bvh_sphere(leaf.kind, row);
                float t = sb_hit_sphere(ray, sphere, 0.0);
                if (sb_bvh_closer(t, key, c.hit.t, c.key, origin_scale))
                {
                    Hit param_10 = c.hit;
                    sb_record_sphere(param_10, ray, t, sphere, 0);
                    c.hit = param_10;
                    sb_bvh_take(c, key, leaf.kind, row);
                }
            }
            if (leaf.kind == 5)
            {
                vec3 n = sb_disc_n_at(row);
                float t_1 = sb_hit_disc(ray, sb_disc_at(row), n, 0.0);
                if (sb_bvh_closer(t_1, key, c.hit.t, c.key, origin_scale))
                {
                    Hit param_30 = c.hit;
                    sb_record(param_30, t_1, n, 0, vec2(0.0), vec3(1.0, 0.0, 0.0));
                    c.hit = param_30;
                    sb_bvh_take(c, key, leaf.kind, row);
                }
            }
            if (leaf.kind == 6)
            {
                mat3 tri = sb_tri_at(row);
                float t_2 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0);
                if (sb_bvh_closer(t_2, key, c.hit.t, c.key, origin_scale))
                {
                    Hit param_51 = c.hit;
                    sb_record(param_51, t_2, normalize(cross(tri[1], tri[2])), 0, vec2(0.0), normalize(tri[1]));
                    c.hit = param_51;
                    sb_bvh_take(c, key, leaf.kind, row);
                }
            }
        }
    }
}

int sb_bvh_next(int node, mat3 n, bool hit)
{
    bool _1899 = false;
    if (!hit)
    {
        _1899 = n[2].y != 0.0;
    }
    else
    {
        _1899 = hit;
    }
    int _1900 = 0;
    if (_1899)
    {
        _1900 = node + 1;
    }
    else
    {
        _1900 = int(n[2].x);
    }
    return _1900;
}

int sb_sphere_mat_at(int i)
{
    return _390[i];
}

int sb_moving_mat_at(int i)
{
    return _438[i];
}

int sb_disc_mat_at(int i)
{
    return _471[i];
}

int sb_tri_mat_at(int i)
{
    return _495[i];
}

int sb_bvh_material(int kind, int row)
{
    int m = 0;
    if ((kind == 1) || (kind == 2))
    {
        m = sb_sphere_mat_at(row);
    }
    if ((kind == 3) || (kind == 4))
    {
        m = sb_moving_mat_at(row);
    }
    if (kind == 5)
    {
        m = sb_disc_mat_at(row);
    }
    if (kind == 6)
    {
        m = sb_tri_mat_at(row);
    }
    return m;
}

vec2 sb_direction_uv(vec3 d)
{
    return vec2(0.5 + (atan(d.z, d.x) / 6.2831855), acos(clamp(d.y, -1.0, 1.0)) / 3.1415927);
}

vec3 sb_sphere_tangent(vec3 n)
{
    vec3 t = vec3(-n.z, 0.0, n.x);
    float len2 = dot(t, t);
    vec3 _1633 = vec3(0.0);
    if (len2 > 1e-12)
    {
        _1633 = t * inversesqrt(len2);
    }
    else
    {
        _1633 = vec3(1.0, 0.0, 0.0);
    }
    return _1633;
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
    BvhClosest c = BvhClosest(sb_no_hit(), 0.0, 0, 0);
    vec3 inv = sb_bvh_inverse(ray.dir);
    vec3 ao = abs(ray.origin);
    float origin_scale = max(ao.x, max(ao.y, ao.z));
    int base = sb_bvh_order(ray.dir);
    int node = 0;
    for (int _step = 0; _step < 17; _step++)
    {
        if (node >= 17)
        {
            break;
        }
        mat3 n = sb_bvh_node_at(base + node);
        bool hit = sb_bvh_box_hit(ray, inv, n, c.hit.t + sb_bvh_margin(c.hit.t, origin_scale));
        bool _2292 = false;
        if (hit)
        {
            _2292 = n[2].y != 0.0;
        }
        else
        {
            _2292 = hit;
        }
        if (_2292)
        {
            sb_bvh_test_leaf(ray, sb_bvh_leaf(n), origin_scale, c);
        }
        node = sb_bvh_next(node, n, hit);
    }
    if (c.kind > 0)
    {
        c.hit.material = sb_bvh_material(c.kind, c.row);
    }
    Hit param_19 = c.hit;
    sb_finish_hit(param_19);
    c.hit = param_19;
    return c.hit;
}

bool sb_on(int live)
{
    return live != 0;
}

vec4 sb_glow_sphere_at(int i)
{
    return _785[i];
}

vec4 sb_glow_color_at(int i)
{
    return _794[i];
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
        bool _2678 = t_close > 0.0;
        bool _2687 = false;
        if (_2678)
        {
            _2687 = t_close < (hit_t + sphere.w);
        }
        else
        {
            _2687 = _2678;
        }
        if (_2687)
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
    return _685[i];
}

vec4 sb_mat_spec_at(int i)
{
    return _707[i];
}

vec4 sb_mat_n_at(int i)
{
    return _721[i];
}

vec4 sb_mat_k_at(int i)
{
    return _735[i];
}

Material sb_material(int id)
{
    Material m = Material(vec3(0.0), 0.0, 0.0, 1.0, 1.0, vec3(1.0), vec3(0.0), -1, -1);
    if ((id >= 0) && (id < 11))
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
        c = texture(t_earth, uv).xyz;
    }
    if (slot == 1)
    {
        c = texture(t_earth_normal, uv).xyz;
    }
    if (slot == 2)
    {
        c = texture(t_moon, uv).xyz;
    }
    if (slot == 3)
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
    return p + (n * max(0.0001, 3.8146973e-06 * max(max(m.x, max(m.y, m.z)), scale)));
}

float sb_hit_sphere_shadow(Ray ray, vec4 sphere, float t_min)
{
    vec3 f = ray.origin - sphere.xyz;
    float b = -dot(f, ray.dir);
    return sb_sphere_roots(f, f + (ray.dir * b), b, sphere.w * sphere.w, t_min);
}

bool sb_bvh_leaf_blocks(Ray ray, BvhLeaf leaf, float max_t)
{
    bool blocked = false;
    for (int k = 0; k < 4; k++)
    {
        if (k < leaf.count)
        {
            int row = leaf.first + k;
            if (leaf.kind == 1)
            {
                bool _2379 = false;
                if (!blocked)
                {
                    int param = row;
                    Ray param_1 = ray;
                    vec4 param_2 = sb_sphere_at(param);
                    float param_3 = 0.0;
                    _2379 = sb_hit_sphere_shadow(param_1, param_2, param_3) < max_t;
                }
                else
                {
                    _2379 = blocked;
                }
                blocked = _2379;
            }
            if (leaf.kind == 3)
            {
                bool _2399 = false;
                if (!blocked)
                {
                    int param_4 = row;
                    Ray param_5 = ray;
                    vec4 param_6 = sb_moving_sphere(param_4);
                    float param_7 = 0.0;
                    _2399 = sb_hit_sphere_shadow(param_5, param_6, param_7) < max_t;
                }
                else
                {
                    _2399 = blocked;
                }
                blocked = _2399;
            }
            if (leaf.kind == 5)
            {
                bool _2423 = false;
                if (!blocked)
                {
                    int param_8 = row;
                    int param_9 = row;
                    Ray param_10 = ray;
                    vec4 param_11 = sb_disc_at(param_8);
                    vec3 param_12 = sb_disc_n_at(param_9);
                    float param_13 = 0.0;
                    _2423 = sb_hit_disc(param_10, param_11, param_12, param_13) < max_t;
                }
                else
                {
                    _2423 = blocked;
                }
                blocked = _2423;
            }
            if (leaf.kind == 6)
            {
                mat3 tri = sb_tri_at(row);
                bool _2452 = false;
                if (!blocked)
                {
                    _2452 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0) < max_t;
                }
                else
                {
                    _2452 = blocked;
                }
                blocked = _2452;
            }
        }
    }
    return blocked;
}

bool sb_occluded(Ray ray, float max_t)
{
    bool blocked = false;
    vec3 inv = sb_bvh_inverse(ray.dir);
    int base = sb_bvh_order(ray.dir);
    int node = 0;
    for (int _step = 0; _step < 17; _step++)
    {
        if (blocked || (node >= 17))
        {
            break;
        }
        mat3 n = sb_bvh_node_at(base + node);
        bool hit = sb_bvh_box_hit(ray, inv, n, max_t);
        bool _2507 = false;
        if (hit)
        {
            _2507 = n[2].y != 0.0;
        }
        else
        {
            _2507 = hit;
        }
        if (_2507)
        {
            blocked = sb_bvh_leaf_blocks(ray, sb_bvh_leaf(n), max_t);
        }
        node = sb_bvh_next(node, n, hit);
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
    bvec3 _2550 = bvec3(m.kind == 0.0);
    vec3 diffuse_weight = vec3(_2550.x ? albedo.x : vec3(0.0).x, _2550.y ? albedo.y : vec3(0.0).y, _2550.z ? albedo.z : vec3(0.0).z);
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
            bool _2591 = sb_on(cfg_shadows);
            bool _2610 = false;
            if (_2591)
            {
                _2610 = sb_occluded(Ray(sb_offset_origin(p, n, ray.origin, scale), l), dist);
            }
            else
            {
                _2610 = _2591;
            }
            if (_2610)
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
    vec3 _2819 = vec3(0.0);
    float _2930 = 0.0;
    float _2962 = 0.0;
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
                _2819 = hit.normal;
            }
            else
            {
                _2819 = -hit.normal;
            }
            vec3 n = _2819;
            vec3 albedo = m.albedo;
            if (m._texture >= 0)
            {
                albedo *= sb_sample_texture(m._texture, hit.uv);
            }
            bool _2849 = sb_on(cfg_normal_maps);
            bool _2855 = false;
            if (_2849)
            {
                _2855 = m.normal_map >= 0;
            }
            else
            {
                _2855 = _2849;
            }
            if (_2855)
            {
                n = sb_apply_normal_map(n, hit.tangent, sb_sample_texture(m.normal_map, hit.uv));
            }
            color += (coeff * sb_shade(ray, p, n, hit.scale, m, albedo));
            float cos_i = clamp(-dot(ray.dir, n), 0.0, 1.0);
            bool _2900 = level < cfg_depth;
            bool _2906 = false;
            if (_2900)
            {
                _2906 = m.kind != 0.0;
            }
            else
            {
                _2906 = _2900;
            }
            bool _2912 = false;
            if (_2906)
            {
                _2912 = m.kind != 4.0;
            }
            else
            {
                _2912 = _2906;
            }
            if (_2912)
            {
                alive = true;
                level++;
                vec3 reflected = reflect(ray.dir, n);
                if (m.kind == 2.0)
                {
                    if (entering)
                    {
                        _2930 = 1.0 / m.ior;
                    }
                    else
                    {
                        _2930 = m.ior;
                    }
                    float eta = _2930;
                    vec3 refracted = refract(ray.dir, n, eta);
                    if (dot(refracted, refracted) > 0.0)
                    {
                        float f0 = (m.ior - 1.0) / (m.ior + 1.0);
                        if (entering)
                        {
                            _2962 = cos_i;
                        }
                        else
                        {
                            _2962 = clamp(-dot(normalize(refracted), n), 0.0, 1.0);
                        }
                        vec3 fresnel = sb_fresnel_schlick(_2962, vec3(f0 * f0));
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

