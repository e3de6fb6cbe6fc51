#version 330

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

const vec4 _315[8] = vec4[](vec4(0.0, -1.226179, -10.510105, 0.14175831), vec4(2.9202867, -1.8251791, -9.8559675, 0.095782876), vec4(-2.5352356, -1.8108827, -9.054413, 0.104433805), vec4(1.4919094, -2.2378643, -7.832525, 0.07245116), vec4(-4.257887, -2.0816338, -13.246759, 0.05686222), vec4(-0.37561157, -2.3475723, -7.3244257, 0.064929925), vec4(-1.7084417, -2.467749, -6.833767, 0.053591706), vec4(-28.149136, 20.642698, -67.55792, 0.065752104));
const int _332[8] = int[](1, 4, 3, 6, 8, 0, 10, 9);
const vec4 _351[2] = vec4[](vec4(0.0, -0.8, -12.0, 0.4), vec4(4.8, -1.5, -14.5, 0.8));
const vec4 _364[2] = vec4[](vec4(2.6, 0.0, 0.0, 0.31415927), vec4(0.0, 0.0, 0.0, 1.5707964));
const vec4 _375[2] = vec4[](vec4(0.0, 0.0, -2.6, 0.0), vec4(0.0, 0.6, 0.0, 0.0));
const int _385[2] = int[](7, 5);
const vec4 _398[1] = vec4[](vec4(0.0, -3.0, -12.0, 9.0));
const vec3 _409[1] = vec3[](vec3(0.0, 1.0, 0.0));
const int _419[1] = int[](2);
const mat3 _437[2] = mat3[](mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 0.0, 0.0), vec3(9.0, 5.0, 0.0)), mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 5.0, 0.0), vec3(0.0, 5.0, 0.0)));
const int _446[2] = int[](6, 6);
const vec4 _481[11] = vec4[](vec4(0.15, 0.3, 0.85, 0.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(0.5, 0.55, 0.6, 0.0), vec4(0.96, 0.98, 1.0, 2.0), vec4(1.0, 1.0, 1.0, 3.0), vec4(0.15, 0.7, 0.2, 0.0), vec4(0.9, 0.9, 0.92, 1.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(0.85, 0.15, 0.12, 0.0), vec4(1.0, 0.92, 0.65, 4.0), vec4(0.9, 0.9, 0.9, 0.0));
const vec4 _504[11] = vec4[](vec4(0.5, 30.0, 1.5, 0.0), vec4(0.25, 40.0, 1.5, 0.0), vec4(0.1, 30.0, 1.5, 0.0), vec4(0.9, 80.0, 1.5, 0.0), vec4(0.8, 60.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.6, 30.0, 1.5, 0.0), vec4(0.05, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0), vec4(0.5, 30.0, 1.5, 0.0));
const vec4 _518[11] = vec4[](vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, 0.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(0.143, 0.374, 1.442, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, 2.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0), vec4(1.0, 1.0, 1.0, -1.0));
const vec4 _532[11] = vec4[](vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, 1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(3.983, 2.385, 1.603, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, 3.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0), vec4(0.0, 0.0, 0.0, -1.0));
const vec4 _590[1] = vec4[](vec4(-30.0, 22.0, -72.0, 5.0));
const vec4 _599[1] = vec4[](vec4(1.0, 0.65, 0.25, 14.0));

struct Pending
{
    Ray ray;
    vec3 coeff;
    int level;
};

uniform sampler2D t_sky;
uniform sampler2D t_earth;
uniform sampler2D t_earth_normal;
uniform sampler2D t_moon;
uniform sampler2D t_moon_normal;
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
    return _315[i];
}

vec3 sb_sphere_arm(vec4 row)
{
    return row.xyz * (-row.w);
}

vec3 sb_ray_point(vec3 f, vec3 dir, float s)
{
    float as = abs(s);
    float _802 = 0.0;
    if (as < 2048.0)
    {
        _802 = 1.0;
    }
    else
    {
        float _809 = 0.0;
        if (as < 32768.0)
        {
            _809 = 16.0;
        }
        else
        {
            _809 = (as < 524288.0) ? 256.0 : 4096.0;
        }
        _802 = _809;
    }
    float q = _802;
    float s_hi = floor(s / q) * q;
    vec3 d_hi = floor(dir * 4096.0) * 0.00024414062;
    return (f + (d_hi * s_hi)) + (((dir - d_hi) * s_hi) + (dir * (s - s_hi)));
}

float sb_sphere_roots(vec3 perp, float b, float r2, float c, float t_min)
{
    float _860 = 0.0;
    if ((b * b) < r2)
    {
        _860 = (b * b) - c;
    }
    else
    {
        _860 = r2 - dot(perp, perp);
    }
    float disc = _860;
    float t = 1e+30;
    if (disc >= 0.0)
    {
        float q = b + (((b >= 0.0) ? 1.0 : (-1.0)) * sqrt(disc));
        float _892 = 0.0;
        if (q != 0.0)
        {
            _892 = c / q;
        }
        else
        {
            _892 = 0.0;
        }
        float t0 = _892;
        float t1 = q;
        float near_t = min(t0, t1);
        float far_t = max(t0, t1);
        float _913 = 0.0;
        if (near_t > t_min)
        {
            _913 = near_t;
        }
        else
        {
            _913 = (far_t > t_min) ? far_t : 1e+30;
        }
        t = _913;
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
    return _332[i];
}

vec4 sb_moving_base_at(int i)
{
    return _351[i];
}

vec4 sb_moving_u_at(int i)
{
    return _364[i];
}

vec4 sb_moving_v_at(int i)
{
    return _375[i];
}

vec4 sb_sphere_row(vec3 centre, float radius)
{
    float lc = length(centre);
    float eps = radius * 9.094947e-13;
    float s = lc - radius;
    float _717 = 0.0;
    if (abs(s) < eps)
    {
        _717 = -eps;
    }
    else
    {
        _717 = s;
    }
    s = _717;
    vec3 _728 = vec3(0.0);
    if (lc > 0.0)
    {
        _728 = centre / vec3(lc);
    }
    else
    {
        _728 = vec3(0.0, 1.0, 0.0);
    }
    vec3 e = _728;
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
    return _385[i];
}

vec3 sb_disc_n_at(int i)
{
    return _409[i];
}

vec4 sb_disc_at(int i)
{
    return _398[i];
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

int sb_disc_mat_at(int i)
{
    return _419[i];
}

mat3 sb_tri_at(int i)
{
    return _437[i];
}

vec3 sb_permute(vec3 v, int kz)
{
    vec3 _1102 = vec3(0.0);
    if (kz == 0)
    {
        _1102 = v.yzx;
    }
    else
    {
        vec3 _1110 = vec3(0.0);
        if (kz == 1)
        {
            _1110 = v.zxy;
        }
        else
        {
            _1110 = v;
        }
        _1102 = _1110;
    }
    return _1102;
}

float sb_edge(vec2 p, vec2 q)
{
    bool _1127 = p.x > q.x;
    bool _1144 = false;
    if (!_1127)
    {
        bool _1135 = p.x == q.x;
        bool _1143 = false;
        if (_1135)
        {
            _1143 = p.y > q.y;
        }
        else
        {
            _1143 = _1135;
        }
        _1144 = _1143;
    }
    else
    {
        _1144 = _1127;
    }
    bool swap = _1144;
    vec2 lo = swap ? q : p;
    vec2 hi = swap ? p : q;
    float e = (lo.x * hi.y) - (lo.y * hi.x);
    float _1171 = 0.0;
    if (swap)
    {
        _1171 = -e;
    }
    else
    {
        _1171 = e;
    }
    return _1171;
}

float sb_hit_triangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min)
{
    vec3 ad = abs(ray.dir);
    int _1191 = 0;
    if (ad.x > ad.y)
    {
        _1191 = (ad.x > ad.z) ? 0 : 2;
    }
    else
    {
        _1191 = (ad.y > ad.z) ? 1 : 2;
    }
    int kz = _1191;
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
    bool _1326 = ((u < 0.0) || (v < 0.0)) || (w < 0.0);
    bool _1337 = false;
    if (_1326)
    {
        _1337 = ((u > 0.0) || (v > 0.0)) || (w > 0.0);
    }
    else
    {
        _1337 = _1326;
    }
    bool outside = _1337;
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
    return _446[i];
}

vec2 sb_direction_uv(vec3 d)
{
    return vec2(0.5 + (atan(d.z, d.x) / 6.2831855), acos(clamp(d.y, -1.0, 1.0)) / 3.1415927);
}

vec3 sb_sphere_tangent(vec3 n)
{
    vec3 t = vec3(-n.z, 0.0, n.x);
    float len2 = dot(t, t);
    vec3 _1534 = vec3(0.0);
    if (len2 > 1e-12)
    {
        _1534 = t * inversesqrt(len2);
    }
    else
    {
        _1534 = vec3(1.0, 0.0, 0.0);
    }
    return _1534;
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
    for (int i = 0; i < 8; i++)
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
        vec3 n = sb_disc_n_at(i_2);
        float t_2 = sb_hit_disc(ray, sb_disc_at(i_2), n, t_min);
        if (sb_nearer(t_2, hit.t, origin_scale))
        {
            sb_record(hit, t_2, n, sb_disc_mat_at(i_2), vec2(0.0), vec3(1.0, 0.0, 0.0));
        }
    }
    int tri_hit = -1;
    for (int i_3 = 0; i_3 < 2; i_3++)
    {
        mat3 tri = sb_tri_at(i_3);
        float t_3 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], t_min);
        if (sb_nearer(t_3, hit.t, origin_scale))
        {
            sb_record(hit, t_3, normalize(cross(tri[1], tri[2])), 0, vec2(0.0), normalize(tri[1]));
            tri_hit = i_3;
        }
    }
    if (tri_hit >= 0)
    {
        hit.material = sb_tri_mat_at(tri_hit);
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
    return _590[i];
}

vec4 sb_glow_color_at(int i)
{
    return _599[i];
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
        bool _2200 = t_close > 0.0;
        bool _2209 = false;
        if (_2200)
        {
            _2209 = t_close < (hit_t + sphere.w);
        }
        else
        {
            _2209 = _2200;
        }
        if (_2209)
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
    return _481[i];
}

vec4 sb_mat_spec_at(int i)
{
    return _504[i];
}

vec4 sb_mat_n_at(int i)
{
    return _518[i];
}

vec4 sb_mat_k_at(int i)
{
    return _532[i];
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
    for (int i = 0; i < 7; i++)
    {
        bool _1959 = false;
        if (!blocked)
        {
            int param = i;
            Ray param_1 = ray;
            vec4 param_2 = sb_sphere_at(param);
            float param_3 = 0.0;
            _1959 = sb_hit_sphere_shadow(param_1, param_2, param_3) < max_t;
        }
        else
        {
            _1959 = blocked;
        }
        blocked = _1959;
    }
    for (int i_1 = 0; i_1 < 2; i_1++)
    {
        bool _1984 = false;
        if (!blocked)
        {
            int param_4 = i_1;
            Ray param_5 = ray;
            vec4 param_6 = sb_moving_sphere(param_4);
            float param_7 = 0.0;
            _1984 = sb_hit_sphere_shadow(param_5, param_6, param_7) < max_t;
        }
        else
        {
            _1984 = blocked;
        }
        blocked = _1984;
    }
    for (int i_2 = 0; i_2 < 1; i_2++)
    {
        bool _2013 = false;
        if (!blocked)
        {
            int param_8 = i_2;
            int param_9 = i_2;
            Ray param_10 = ray;
            vec4 param_11 = sb_disc_at(param_8);
            vec3 param_12 = sb_disc_n_at(param_9);
            float param_13 = 0.0;
            _2013 = sb_hit_disc(param_10, param_11, param_12, param_13) < max_t;
        }
        else
        {
            _2013 = blocked;
        }
        blocked = _2013;
    }
    for (int i_3 = 0; i_3 < 2; i_3++)
    {
        mat3 tri = sb_tri_at(i_3);
        bool _2047 = false;
        if (!blocked)
        {
            _2047 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0) < max_t;
        }
        else
        {
            _2047 = blocked;
        }
        blocked = _2047;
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
    bvec3 _2072 = bvec3(m.kind == 0.0);
    vec3 diffuse_weight = vec3(_2072.x ? albedo.x : vec3(0.0).x, _2072.y ? albedo.y : vec3(0.0).y, _2072.z ? albedo.z : vec3(0.0).z);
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
            bool _2113 = sb_on(cfg_shadows);
            bool _2132 = false;
            if (_2113)
            {
                _2132 = sb_occluded(Ray(sb_offset_origin(p, n, ray.origin, scale), l), dist);
            }
            else
            {
                _2132 = _2113;
            }
            if (_2132)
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
    vec3 _2341 = vec3(0.0);
    float _2452 = 0.0;
    float _2484 = 0.0;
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
                _2341 = hit.normal;
            }
            else
            {
                _2341 = -hit.normal;
            }
            vec3 n = _2341;
            vec3 albedo = m.albedo;
            if (m._texture >= 0)
            {
                albedo *= sb_sample_texture(m._texture, hit.uv);
            }
            bool _2371 = sb_on(cfg_normal_maps);
            bool _2377 = false;
            if (_2371)
            {
                _2377 = m.normal_map >= 0;
            }
            else
            {
                _2377 = _2371;
            }
            if (_2377)
            {
                n = sb_apply_normal_map(n, hit.tangent, sb_sample_texture(m.normal_map, hit.uv));
            }
            color += (coeff * sb_shade(ray, p, n, hit.scale, m, albedo));
            float cos_i = clamp(-dot(ray.dir, n), 0.0, 1.0);
            bool _2422 = level < cfg_depth;
            bool _2428 = false;
            if (_2422)
            {
                _2428 = m.kind != 0.0;
            }
            else
            {
                _2428 = _2422;
            }
            bool _2434 = false;
            if (_2428)
            {
                _2434 = m.kind != 4.0;
            }
            else
            {
                _2434 = _2428;
            }
            if (_2434)
            {
                alive = true;
                level++;
                vec3 reflected = reflect(ray.dir, n);
                if (m.kind == 2.0)
                {
                    if (entering)
                    {
                        _2452 = 1.0 / m.ior;
                    }
                    else
                    {
                        _2452 = m.ior;
                    }
                    float eta = _2452;
                    vec3 refracted = refract(ray.dir, n, eta);
                    if (dot(refracted, refracted) > 0.0)
                    {
                        float f0 = (m.ior - 1.0) / (m.ior + 1.0);
                        if (entering)
                        {
                            _2484 = cos_i;
                        }
                        else
                        {
                            _2484 = clamp(-dot(normalize(refracted), n), 0.0, 1.0);
                        }
                        vec3 fresnel = sb_fresnel_schlick(_2484, vec3(f0 * f0));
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

