#version 100
precision mediump float;
precision mediump int;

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
    return Hit(16384.0, vec3(0.0, 1.0, 0.0), -1, vec2(0.0), vec3(1.0, 0.0, 0.0), 0.0);
}

mat4 sb_sphere_group_at(int i)
{
    if (i < 1)
    {
        return mat4(vec4(0.0, -1.4, -12.0, 1.5), vec4(3.2, -2.0, -10.8, 1.0), vec4(-2.8, -2.0, -10.0, 1.0), vec4(1.6, -2.4, -8.4, 0.6));
    }
    else
    {
        return mat4(vec4(-4.5, -2.2, -14.0, 0.8), vec4(-0.4, -2.5, -7.8, 0.5), vec4(-1.8, -2.6, -7.2, 0.4), vec4(-30.0, 22.0, -72.0, 5.0));
    }
}

vec3 sb_ray_point(vec3 f, vec3 dir, float s)
{
    float as = abs(s);
    float _903 = 0.0;
    if (as < 2048.0)
    {
        _903 = 1.0;
    }
    else
    {
        float _910 = 0.0;
        if (as < 32768.0)
        {
            _910 = 16.0;
        }
        else
        {
            _910 = (as < 524288.0) ? 256.0 : 4096.0;
        }
        _903 = _910;
    }
    float q = _903;
    float s_hi = floor(s / q) * q;
    vec3 d_hi = floor(dir * 4096.0) * 0.00024414062;
    return (f + (d_hi * s_hi)) + (((dir - d_hi) * s_hi) + (dir * (s - s_hi)));
}

float sb_sphere_roots(vec3 f, vec3 perp, float b, float r2, float t_min)
{
    float disc = r2 - dot(perp, perp);
    float t = 16384.0;
    if (disc >= 0.0)
    {
        float c = dot(f, f) - r2;
        float q = b + (((b >= 0.0) ? 1.0 : (-1.0)) * sqrt(disc));
        float _984 = 0.0;
        if (q != 0.0)
        {
            _984 = c / q;
        }
        else
        {
            _984 = 0.0;
        }
        float t0 = _984;
        float t1 = q;
        float near_t = min(t0, t1);
        float far_t = max(t0, t1);
        float _1005 = 0.0;
        if (near_t > t_min)
        {
            _1005 = near_t;
        }
        else
        {
            _1005 = (far_t > t_min) ? far_t : 16384.0;
        }
        t = _1005;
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
    return t < (best_t - (0.0078125 * max(best_t, origin_scale)));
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
    if (i < 4)
    {
        if (i == 0)
        {
            return 1;
        }
        if (i == 1)
        {
            return 4;
        }
        if (i == 2)
        {
            return 3;
        }
        return 6;
    }
    if (i == 4)
    {
        return 8;
    }
    if (i == 5)
    {
        return 0;
    }
    if (i == 6)
    {
        return 10;
    }
    return 9;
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
        return 7;
    }
    return 5;
}

vec3 sb_disc_n_at(int i)
{
    return vec3(0.0, 1.0, 0.0);
}

vec4 sb_disc_at(int i)
{
    return vec4(0.0, -3.0, -12.0, 9.0);
}

float sb_hit_plane(Ray ray, vec4 plane, float t_min)
{
    float denom = dot(plane.xyz, ray.dir);
    float t = 16384.0;
    if (abs(denom) > 1e-12)
    {
        float tp = (plane.w - dot(plane.xyz, ray.origin)) / denom;
        t = (tp > t_min) ? tp : 16384.0;
    }
    return t;
}

float sb_hit_disc(Ray ray, vec4 centre_radius, vec3 normal, float t_min)
{
    float t = sb_hit_plane(ray, vec4(normal, dot(normal, centre_radius.xyz)), t_min);
    if (t < 16384.0)
    {
        vec3 q = (ray.origin - centre_radius.xyz) + (ray.dir * t);
        t = (dot(q, q) <= (centre_radius.w * centre_radius.w)) ? t : 16384.0;
    }
    return t;
}

int sb_disc_mat_at(int i)
{
    return 2;
}

mat3 sb_tri_at(int i)
{
    if (i == 0)
    {
        return mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 0.0, 0.0), vec3(9.0, 5.0, 0.0));
    }
    return mat3(vec3(-4.5, -3.0, -18.0), vec3(9.0, 5.0, 0.0), vec3(0.0, 5.0, 0.0));
}

vec3 sb_permute(vec3 v, int kz)
{
    vec3 _1169 = vec3(0.0);
    if (kz == 0)
    {
        _1169 = v.yzx;
    }
    else
    {
        vec3 _1177 = vec3(0.0);
        if (kz == 1)
        {
            _1177 = v.zxy;
        }
        else
        {
            _1177 = v;
        }
        _1169 = _1177;
    }
    return _1169;
}

float sb_edge(vec2 p, vec2 q)
{
    bool _1194 = p.x > q.x;
    bool _1211 = false;
    if (!_1194)
    {
        bool _1202 = p.x == q.x;
        bool _1210 = false;
        if (_1202)
        {
            _1210 = p.y > q.y;
        }
        else
        {
            _1210 = _1202;
        }
        _1211 = _1210;
    }
    else
    {
        _1211 = _1194;
    }
    bool swap = _1211;
    vec2 lo = swap ? q : p;
    vec2 hi = swap ? p : q;
    float e = (lo.x * hi.y) - (lo.y * hi.x);
    float _1238 = 0.0;
    if (swap)
    {
        _1238 = -e;
    }
    else
    {
        _1238 = e;
    }
    return _1238;
}

float sb_hit_triangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min)
{
    vec3 ad = abs(ray.dir);
    int _1258 = 0;
    if (ad.x > ad.y)
    {
        _1258 = (ad.x > ad.z) ? 0 : 2;
    }
    else
    {
        _1258 = (ad.y > ad.z) ? 1 : 2;
    }
    int kz = _1258;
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
    float t = 16384.0;
    bool _1393 = ((u < 0.0) || (v < 0.0)) || (w < 0.0);
    bool _1404 = false;
    if (_1393)
    {
        _1404 = ((u > 0.0) || (v > 0.0)) || (w > 0.0);
    }
    else
    {
        _1404 = _1393;
    }
    bool outside = _1404;
    float det = (u + v) + w;
    if ((!outside) && (det != 0.0))
    {
        float tt = ((((u * a.z) + (v * b.z)) + (w * c.z)) * sz) / det;
        t = (tt > t_min) ? tt : 16384.0;
    }
    return t;
}

int sb_tri_mat_at(int i)
{
    if (i == 0)
    {
        return 6;
    }
    return 6;
}

vec2 sb_direction_uv(vec3 d)
{
    return vec2(0.5 + (atan(d.z, d.x) / 6.2831855), acos(clamp(d.y, -1.0, 1.0)) / 3.1415927);
}

vec3 sb_sphere_tangent(vec3 n)
{
    vec3 t = vec3(-n.z, 0.0, n.x);
    float len2 = dot(t, t);
    vec3 _1638 = vec3(0.0);
    if (len2 > 1e-12)
    {
        _1638 = t * inversesqrt(len2);
    }
    else
    {
        _1638 = vec3(1.0, 0.0, 0.0);
    }
    return _1638;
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
    for (int g = 0; g < 2; g++)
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
        vec3 n = sb_disc_n_at(i_1);
        float t_2 = sb_hit_disc(ray, sb_disc_at(i_1), n, t_min);
        if (sb_nearer(t_2, hit.t, origin_scale))
        {
            sb_record(hit, t_2, n, sb_disc_mat_at(i_1), vec2(0.0), vec3(1.0, 0.0, 0.0));
        }
    }
    int tri_hit = -1;
    for (int i_2 = 0; i_2 < 2; i_2++)
    {
        mat3 tri = sb_tri_at(i_2);
        float t_3 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], t_min);
        if (sb_nearer(t_3, hit.t, origin_scale))
        {
            sb_record(hit, t_3, normalize(cross(tri[1], tri[2])), 0, vec2(0.0), normalize(tri[1]));
            tri_hit = i_2;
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
        bool _2332 = t_close > 0.0;
        bool _2341 = false;
        if (_2332)
        {
            _2341 = t_close < (hit_t + sphere.w);
        }
        else
        {
            _2341 = _2332;
        }
        if (_2341)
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
    return (id >= 0) && (id < 11);
}

vec4 sb_mat_albedo_at(int i)
{
    if (i < 5)
    {
        if (i < 2)
        {
            if (i == 0)
            {
                return vec4(0.15, 0.3, 0.85, 0.0);
            }
            return vec4(1.0, 1.0, 1.0, 0.0);
        }
        if (i == 2)
        {
            return vec4(0.5, 0.55, 0.6, 0.0);
        }
        if (i == 3)
        {
            return vec4(0.96, 0.98, 1.0, 2.0);
        }
        return vec4(1.0, 1.0, 1.0, 3.0);
    }
    if (i < 8)
    {
        if (i == 5)
        {
            return vec4(0.15, 0.7, 0.2, 0.0);
        }
        if (i == 6)
        {
            return vec4(0.9, 0.9, 0.92, 1.0);
        }
        return vec4(1.0, 1.0, 1.0, 0.0);
    }
    if (i == 8)
    {
        return vec4(0.85, 0.15, 0.12, 0.0);
    }
    if (i == 9)
    {
        return vec4(1.0, 0.92, 0.65, 4.0);
    }
    return vec4(0.9, 0.9, 0.9, 0.0);
}

vec4 sb_mat_spec_at(int i)
{
    if (i < 5)
    {
        if (i < 2)
        {
            if (i == 0)
            {
                return vec4(0.5, 30.0, 1.5, 0.0);
            }
            return vec4(0.25, 40.0, 1.5, 0.0);
        }
        if (i == 2)
        {
            return vec4(0.1, 30.0, 1.5, 0.0);
        }
        if (i == 3)
        {
            return vec4(0.9, 80.0, 1.5, 0.0);
        }
        return vec4(0.8, 60.0, 1.5, 0.0);
    }
    if (i < 8)
    {
        if (i == 5)
        {
            return vec4(0.5, 30.0, 1.5, 0.0);
        }
        if (i == 6)
        {
            return vec4(0.6, 30.0, 1.5, 0.0);
        }
        return vec4(0.05, 30.0, 1.5, 0.0);
    }
    if (i == 8)
    {
        return vec4(0.5, 30.0, 1.5, 0.0);
    }
    if (i == 9)
    {
        return vec4(0.5, 30.0, 1.5, 0.0);
    }
    return vec4(0.5, 30.0, 1.5, 0.0);
}

vec4 sb_mat_n_at(int i)
{
    if (i < 5)
    {
        if (i < 2)
        {
            if (i == 0)
            {
                return vec4(1.0, 1.0, 1.0, -1.0);
            }
            return vec4(1.0, 1.0, 1.0, 0.0);
        }
        if (i == 2)
        {
            return vec4(1.0, 1.0, 1.0, -1.0);
        }
        if (i == 3)
        {
            return vec4(1.0, 1.0, 1.0, -1.0);
        }
        return vec4(0.143, 0.374, 1.442, -1.0);
    }
    if (i < 8)
    {
        if (i == 5)
        {
            return vec4(1.0, 1.0, 1.0, -1.0);
        }
        if (i == 6)
        {
            return vec4(1.0, 1.0, 1.0, -1.0);
        }
        return vec4(1.0, 1.0, 1.0, 2.0);
    }
    if (i == 8)
    {
        return vec4(1.0, 1.0, 1.0, -1.0);
    }
    if (i == 9)
    {
        return vec4(1.0, 1.0, 1.0, -1.0);
    }
    return vec4(1.0, 1.0, 1.0, -1.0);
}

vec4 sb_mat_k_at(int i)
{
    if (i < 5)
    {
        if (i < 2)
        {
            if (i == 0)
            {
                return vec4(0.0, 0.0, 0.0, -1.0);
            }
            return vec4(0.0, 0.0, 0.0, 1.0);
        }
        if (i == 2)
        {
            return vec4(0.0, 0.0, 0.0, -1.0);
        }
        if (i == 3)
        {
            return vec4(0.0, 0.0, 0.0, -1.0);
        }
        return vec4(3.983, 2.385, 1.603, -1.0);
    }
    if (i < 8)
    {
        if (i == 5)
        {
            return vec4(0.0, 0.0, 0.0, -1.0);
        }
        if (i == 6)
        {
            return vec4(0.0, 0.0, 0.0, -1.0);
        }
        return vec4(0.0, 0.0, 0.0, 3.0);
    }
    if (i == 8)
    {
        return vec4(0.0, 0.0, 0.0, -1.0);
    }
    if (i == 9)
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
        c = texture2D(t_earth, uv).xyz;
    }
    if (slot == 1)
    {
        c = texture2D(t_earth_normal, uv).xyz;
    }
    if (slot == 2)
    {
        c = texture2D(t_moon, uv).xyz;
    }
    if (slot == 3)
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
    return max(0.01, 0.0078125 * max(max(m.x, max(m.y, m.z)), scale));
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
    for (int g = 0; g < 2; g++)
    {
        mat4 group = sb_sphere_group_at(g);
        for (int k = 0; k < 4; k++)
        {
            if (((4 * g) + k) < 7)
            {
                bool _2099 = false;
                if (!blocked)
                {
                    _2099 = sb_hit_sphere_shadow(ray, group[k], 0.0) < max_t;
                }
                else
                {
                    _2099 = blocked;
                }
                blocked = _2099;
            }
        }
    }
    for (int i = 0; i < 2; i++)
    {
        bool _2126 = false;
        if (!blocked)
        {
            int param_4 = i;
            Ray param_5 = ray;
            vec4 param_6 = sb_moving_sphere(param_4);
            float param_7 = 0.0;
            _2126 = sb_hit_sphere_shadow(param_5, param_6, param_7) < max_t;
        }
        else
        {
            _2126 = blocked;
        }
        blocked = _2126;
    }
    for (int i_1 = 0; i_1 < 1; i_1++)
    {
        bool _2155 = false;
        if (!blocked)
        {
            int param_8 = i_1;
            int param_9 = i_1;
            Ray param_10 = ray;
            vec4 param_11 = sb_disc_at(param_8);
            vec3 param_12 = sb_disc_n_at(param_9);
            float param_13 = 0.0;
            _2155 = sb_hit_disc(param_10, param_11, param_12, param_13) < max_t;
        }
        else
        {
            _2155 = blocked;
        }
        blocked = _2155;
    }
    for (int i_2 = 0; i_2 < 2; i_2++)
    {
        mat3 tri = sb_tri_at(i_2);
        bool _2189 = false;
        if (!blocked)
        {
            _2189 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0) < max_t;
        }
        else
        {
            _2189 = blocked;
        }
        blocked = _2189;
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
    bvec3 _2214 = bvec3(m.kind == 0.0);
    vec3 diffuse_weight = vec3(_2214.x ? albedo.x : vec3(0.0).x, _2214.y ? albedo.y : vec3(0.0).y, _2214.z ? albedo.z : vec3(0.0).z);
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
            bool _2255 = sb_on(cfg_shadows);
            bool _2265 = false;
            if (_2255)
            {
                _2265 = sb_occluded(Ray(above, l), dist);
            }
            else
            {
                _2265 = _2255;
            }
            if (_2265)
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
    float _1493 = 0.0;
    if (sb_material_known(param))
    {
        _1493 = sb_mat_spec_at(id).z;
    }
    else
    {
        _1493 = 1.0;
    }
    return _1493;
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
    vec3 _1507 = vec3(0.0);
    if (sb_material_known(param))
    {
        _1507 = sb_mat_n_at(id).xyz;
    }
    else
    {
        _1507 = vec3(1.0);
    }
    return _1507;
}

vec3 sb_metal_k(int id)
{
    int param = id;
    vec3 _1521 = vec3(0.0);
    if (sb_material_known(param))
    {
        _1521 = sb_mat_k_at(id).xyz;
    }
    else
    {
        _1521 = vec3(0.0);
    }
    return _1521;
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
    vec3 _2496 = vec3(0.0);
    float _2626 = 0.0;
    float _2654 = 0.0;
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
                _2496 = hit.normal;
            }
            else
            {
                _2496 = -hit.normal;
            }
            vec3 n = _2496;
            vec3 albedo = m.albedo;
            if (m._texture >= 0)
            {
                albedo *= sb_sample_texture(m._texture, hit.uv);
            }
            bool _2526 = sb_on(cfg_normal_maps);
            bool _2532 = false;
            if (_2526)
            {
                _2532 = m.normal_map >= 0;
            }
            else
            {
                _2532 = _2526;
            }
            if (_2532)
            {
                n = sb_apply_normal_map(n, hit.tangent, sb_sample_texture(m.normal_map, hit.uv));
            }
            float lift = sb_offset_length(p, ray.origin, hit.scale);
            color += (coeff * sb_shade(ray.dir, p, n, p + (n * lift), m, albedo));
            float cos_i = clamp(-dot(ray.dir, n), 0.0, 1.0);
            bool _2591 = level < cfg_depth;
            bool _2597 = false;
            if (_2591)
            {
                _2597 = m.kind != 0.0;
            }
            else
            {
                _2597 = _2591;
            }
            bool _2603 = false;
            if (_2597)
            {
                _2603 = m.kind != 4.0;
            }
            else
            {
                _2603 = _2597;
            }
            if (_2603)
            {
                alive = true;
                level++;
                vec3 reflected = reflect(ray.dir, n);
                if (m.kind == 2.0)
                {
                    float ior = sb_ior(hit.material);
                    if (entering)
                    {
                        _2626 = 1.0 / ior;
                    }
                    else
                    {
                        _2626 = ior;
                    }
                    float eta = _2626;
                    vec3 refracted = refract(ray.dir, n, eta);
                    if (dot(refracted, refracted) > 0.0)
                    {
                        float f0 = (ior - 1.0) / (ior + 1.0);
                        if (entering)
                        {
                            _2654 = cos_i;
                        }
                        else
                        {
                            _2654 = clamp(-dot(normalize(refracted), n), 0.0, 1.0);
                        }
                        vec3 fresnel = sb_fresnel_schlick(_2654, vec3(f0 * f0));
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

