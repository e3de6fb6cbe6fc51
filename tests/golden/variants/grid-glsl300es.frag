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

struct Pending
{
    Ray ray;
    vec3 coeff;
};

uniform highp sampler2D sb_data;
uniform vec3 u_eye;
uniform int cfg_shadows;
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
    vec3 a = abs(dir);
    int order = (dir.z < 0.0) ? 5 : 4;
    bool _1304 = a.x >= a.y;
    bool _1312 = false;
    if (_1304)
    {
        _1312 = a.x >= a.z;
    }
    else
    {
        _1312 = _1304;
    }
    if (_1312)
    {
        order = int(dir.x < 0.0);
    }
    else
    {
        if (a.y >= a.z)
        {
            order = (dir.y < 0.0) ? 3 : 2;
        }
    }
    return order * 311;
}

vec4 sb_data_at(int i)
{
    float f = float(i);
    float y = floor(f / 1024.0);
    return texture(sb_data, vec2(((f - (y * 1024.0)) + 0.5) / 1024.0, (y + 0.5) / 8.0));
}

mat3 sb_bvh_node_at(int i)
{
    int k = 340 + (2 * i);
    vec4 a = sb_data_at(k);
    vec4 b = sb_data_at(k + 1);
    return mat3(vec3(a.xyz), vec3(b.xyz), vec3(vec3(a.w, b.w, 0.0)));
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
    return sb_data_at(4072 + i);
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
    return sb_data_at(0 + i);
}

vec4 sb_bvh_sphere(int kind, int row)
{
    vec4 s = vec4(0.0);
    if (kind <= 2)
    {
        s = sb_sphere_at(row);
    }
    return s;
}

vec3 sb_ray_point(vec3 f, vec3 dir, float s)
{
    float as = abs(s);
    float _589 = 0.0;
    if (as < 2048.0)
    {
        _589 = 1.0;
    }
    else
    {
        float _596 = 0.0;
        if (as < 32768.0)
        {
            _596 = 16.0;
        }
        else
        {
            _596 = (as < 524288.0) ? 256.0 : 4096.0;
        }
        _589 = _596;
    }
    float q = _589;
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
        float _670 = 0.0;
        if (q != 0.0)
        {
            _670 = c / q;
        }
        else
        {
            _670 = 0.0;
        }
        float t0 = _670;
        float t1 = q;
        float near_t = min(t0, t1);
        float far_t = max(t0, t1);
        float _691 = 0.0;
        if (near_t > t_min)
        {
            _691 = near_t;
        }
        else
        {
            _691 = (far_t > t_min) ? far_t : 1e+30;
        }
        t = _691;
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
    bool _1479 = t < (hit_t - margin);
    bool _1495 = false;
    if (!_1479)
    {
        _1495 = ((t <= (hit_t + margin)) && (t < 1e+30)) && (key < hit_key);
    }
    else
    {
        _1495 = _1479;
    }
    return _1495;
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

mat3 sb_tri_at(int i)
{
    int k = 292 + (3 * i);
    int param = k;
    int param_1 = k + 1;
    int param_2 = k + 2;
    return mat3(vec3(sb_data_at(param).xyz), vec3(sb_data_at(param_1).xyz), vec3(sb_data_at(param_2).xyz));
}

vec3 sb_permute(vec3 v, int kz)
{
    vec3 _809 = vec3(0.0);
    if (kz == 0)
    {
        _809 = v.yzx;
    }
    else
    {
        vec3 _817 = vec3(0.0);
        if (kz == 1)
        {
            _817 = v.zxy;
        }
        else
        {
            _817 = v;
        }
        _809 = _817;
    }
    return _809;
}

float sb_edge(vec2 p, vec2 q)
{
    bool _833 = p.x > q.x;
    bool _850 = false;
    if (!_833)
    {
        bool _841 = p.x == q.x;
        bool _849 = false;
        if (_841)
        {
            _849 = p.y > q.y;
        }
        else
        {
            _849 = _841;
        }
        _850 = _849;
    }
    else
    {
        _850 = _833;
    }
    bool swap = _850;
    vec2 lo = swap ? q : p;
    vec2 hi = swap ? p : q;
    float e = (lo.x * hi.y) - (lo.y * hi.x);
    float _877 = 0.0;
    if (swap)
    {
        _877 = -e;
    }
    else
    {
        _877 = e;
    }
    return _877;
}

float sb_hit_triangle(Ray ray, vec3 v0, vec3 e1, vec3 e2, float t_min)
{
    vec3 ad = abs(ray.dir);
    int _897 = 0;
    if (ad.x > ad.y)
    {
        _897 = (ad.x > ad.z) ? 0 : 2;
    }
    else
    {
        _897 = (ad.y > ad.z) ? 1 : 2;
    }
    int kz = _897;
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
    bool _1032 = ((u < 0.0) || (v < 0.0)) || (w < 0.0);
    bool _1043 = false;
    if (_1032)
    {
        _1043 = ((u > 0.0) || (v > 0.0)) || (w > 0.0);
    }
    else
    {
        _1043 = _1032;
    }
    bool outside = _1043;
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
    for (int k = 0; k < 1; k++)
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
            if (leaf.kind == 6)
            {
                mat3 tri = sb_tri_at(row);
                float t_1 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0);
                if (sb_bvh_closer(t_1, key, c.hit.t, c.key, origin_scale))
                {
                    Hit param_30 = c.hit;
                    sb_record(param_30, t_1, normalize(cross(tri[1], tri[2])), 0, vec2(0.0), normalize(tri[1]));
                    c.hit = param_30;
                    sb_bvh_take(c, key, leaf.kind, row);
                }
            }
        }
    }
}

int sb_bvh_next(int node, mat3 n, bool hit)
{
    bool _1450 = false;
    if (!hit)
    {
        _1450 = n[2].y != 0.0;
    }
    else
    {
        _1450 = hit;
    }
    int _1451 = 0;
    if (_1450)
    {
        _1451 = node + 1;
    }
    else
    {
        _1451 = int(n[2].x);
    }
    return _1451;
}

vec4 sb_plane_at(int i)
{
    return sb_data_at(288 + i);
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
    return sb_data_at(289 + i);
}

vec4 sb_plane_v_at(int i)
{
    return sb_data_at(290 + i);
}

int sb_plane_mat_at(int i)
{
    return int(sb_data_at(291 + i).x);
}

int sb_sphere_mat_at(int i)
{
    return int(sb_data_at(144 + i).x);
}

int sb_tri_mat_at(int i)
{
    return int(sb_data_at(328 + i).x);
}

int sb_bvh_material(int kind, int row)
{
    int m = 0;
    if ((kind == 1) || (kind == 2))
    {
        m = sb_sphere_mat_at(row);
    }
    if (kind == 6)
    {
        m = sb_tri_mat_at(row);
    }
    return m;
}

void sb_finish_hit(Hit hit)
{
}

Hit sb_find_closest(Ray ray)
{
    BvhClosest c = BvhClosest(sb_no_hit(), 0.0, 0, 0);
    vec3 inv = sb_bvh_inverse(ray.dir);
    vec3 ao = abs(ray.origin);
    float origin_scale = max(ao.x, max(ao.y, ao.z));
    int base = sb_bvh_order(ray.dir);
    int node = 0;
    for (int _step = 0; _step < 311; _step++)
    {
        if (node >= 311)
        {
            break;
        }
        mat3 n = sb_bvh_node_at(base + node);
        bool hit = sb_bvh_box_hit(ray, inv, n, c.hit.t + sb_bvh_margin(c.hit.t, origin_scale));
        bool _1760 = false;
        if (hit)
        {
            _1760 = n[2].y != 0.0;
        }
        else
        {
            _1760 = hit;
        }
        if (_1760)
        {
            sb_bvh_test_leaf(ray, sb_bvh_leaf(n), origin_scale, c);
        }
        node = sb_bvh_next(node, n, hit);
    }
    for (int i = 0; i < 1; i++)
    {
        vec4 plane = sb_plane_at(i);
        float t = sb_hit_plane(ray, plane, 0.0);
        float key = float(144 + i);
        if (sb_bvh_closer(t, key, c.hit.t, c.key, origin_scale))
        {
            vec3 p = ray.origin + (ray.dir * t);
            vec4 pu = sb_plane_u_at(i);
            vec4 pv = sb_plane_v_at(i);
            vec2 uv = vec2(dot(p, pu.xyz) + pu.w, dot(p, pv.xyz) + pv.w);
            int param_28 = i;
            Hit param_29 = c.hit;
            float param_30 = t;
            vec3 param_31 = plane.xyz;
            int param_32 = sb_plane_mat_at(param_28);
            vec2 param_33 = uv;
            vec3 param_34 = normalize(pu.xyz);
            sb_record(param_29, param_30, param_31, param_32, param_33, param_34);
            c.hit = param_29;
            sb_bvh_take(c, key, 0, 0);
        }
    }
    if (c.kind > 0)
    {
        c.hit.material = sb_bvh_material(c.kind, c.row);
    }
    Hit param_41 = c.hit;
    sb_finish_hit(param_41);
    c.hit = param_41;
    return c.hit;
}

vec3 sb_background(vec3 dir)
{
    return vec3(0.6, 0.75, 0.9);
}

bool sb_material_known(int id)
{
    return (id >= 0) && (id < 6);
}

vec4 sb_mat_albedo_at(int i)
{
    return sb_data_at(4228 + i);
}

vec4 sb_mat_spec_at(int i)
{
    return sb_data_at(4234 + i);
}

vec4 sb_mat_n_at(int i)
{
    return sb_data_at(4240 + i);
}

vec4 sb_mat_k_at(int i)
{
    return sb_data_at(4246 + i);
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
        v = vec3(2.0, 10.0, -1.0);
    }
    if (i == 1)
    {
        v = vec3(-18.0, 7.0, -5.0);
    }
    return v;
}

bool sb_on(int live)
{
    return live != 0;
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
    for (int k = 0; k < 1; k++)
    {
        if (k < leaf.count)
        {
            int row = leaf.first + k;
            if (leaf.kind == 1)
            {
                bool _1948 = false;
                if (!blocked)
                {
                    int param = row;
                    Ray param_1 = ray;
                    vec4 param_2 = sb_sphere_at(param);
                    float param_3 = 0.0;
                    _1948 = sb_hit_sphere_shadow(param_1, param_2, param_3) < max_t;
                }
                else
                {
                    _1948 = blocked;
                }
                blocked = _1948;
            }
            if (leaf.kind == 6)
            {
                mat3 tri = sb_tri_at(row);
                bool _1977 = false;
                if (!blocked)
                {
                    _1977 = sb_hit_triangle(ray, tri[0], tri[1], tri[2], 0.0) < max_t;
                }
                else
                {
                    _1977 = blocked;
                }
                blocked = _1977;
            }
        }
    }
    return blocked;
}

bool sb_occluded(Ray ray, float max_t)
{
    bool blocked = false;
    for (int i = 0; i < 1; i++)
    {
        bool _2006 = false;
        if (!blocked)
        {
            int param = i;
            Ray param_1 = ray;
            vec4 param_2 = sb_plane_at(param);
            float param_3 = 0.0;
            _2006 = sb_hit_plane(param_1, param_2, param_3) < max_t;
        }
        else
        {
            _2006 = blocked;
        }
        blocked = _2006;
    }
    vec3 inv = sb_bvh_inverse(ray.dir);
    int base = sb_bvh_order(ray.dir);
    int node = 0;
    for (int _step = 0; _step < 311; _step++)
    {
        if (blocked || (node >= 311))
        {
            break;
        }
        mat3 n = sb_bvh_node_at(base + node);
        bool hit = sb_bvh_box_hit(ray, inv, n, max_t);
        bool _2057 = false;
        if (hit)
        {
            _2057 = n[2].y != 0.0;
        }
        else
        {
            _2057 = hit;
        }
        if (_2057)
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
        v = vec3(0.8);
    }
    if (i == 1)
    {
        v = vec3(0.35, 0.3, 0.25);
    }
    return v;
}

vec3 sb_shade(vec3 dir, vec3 p, vec3 n, vec3 above, Material m, vec3 albedo)
{
    if (m.kind == 4.0)
    {
        return albedo;
    }
    bvec3 _2101 = bvec3(m.kind == 0.0);
    vec3 diffuse_weight = vec3(_2101.x ? albedo.x : vec3(0.0).x, _2101.y ? albedo.y : vec3(0.0).y, _2101.z ? albedo.z : vec3(0.0).z);
    vec3 color = vec3(0.1) * diffuse_weight;
    for (int i = 0; i < 2; i++)
    {
        vec3 to_light = sb_light_pos(i) - p;
        float dist = length(to_light);
        vec3 l = to_light / vec3(dist);
        float ndl = dot(n, l);
        if (ndl > 0.0)
        {
            float visible = 1.0;
            bool _2143 = sb_on(cfg_shadows);
            bool _2153 = false;
            if (_2143)
            {
                _2153 = sb_occluded(Ray(above, l), dist);
            }
            else
            {
                _2153 = _2143;
            }
            if (_2153)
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
    float _1132 = 0.0;
    if (sb_material_known(param))
    {
        _1132 = sb_mat_spec_at(id).z;
    }
    else
    {
        _1132 = 1.0;
    }
    return _1132;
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
    for (int k = 1; k < 9; k++)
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
    vec3 _1146 = vec3(0.0);
    if (sb_material_known(param))
    {
        _1146 = sb_mat_n_at(id).xyz;
    }
    else
    {
        _1146 = vec3(1.0);
    }
    return _1146;
}

vec3 sb_metal_k(int id)
{
    int param = id;
    vec3 _1161 = vec3(0.0);
    if (sb_material_known(param))
    {
        _1161 = sb_mat_k_at(id).xyz;
    }
    else
    {
        _1161 = vec3(0.0);
    }
    return _1161;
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
    Pending stack[7] = Pending[](Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)), Pending(Ray(vec3(0.0), vec3(0.0)), vec3(0.0)));
    for (int i = 0; i < 7; i++)
    {
        stack[i] = Pending(Ray(vec3(0.0), vec3(0.0, 0.0, 1.0)), vec3(0.0));
    }
    int stack_size = 0;
    int pending_levels = 0;
    vec3 _2293 = vec3(0.0);
    float _2383 = 0.0;
    float _2411 = 0.0;
    for (int _step = 0; _step < 255; _step++)
    {
        bool alive = false;
        Hit hit = sb_find_closest(ray);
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
                _2293 = hit.normal;
            }
            else
            {
                _2293 = -hit.normal;
            }
            vec3 n = _2293;
            vec3 albedo = m.albedo;
            float lift = sb_offset_length(p, ray.origin, hit.scale);
            color += (coeff * sb_shade(ray.dir, p, n, p + (n * lift), m, albedo));
            float cos_i = clamp(-dot(ray.dir, n), 0.0, 1.0);
            bool _2348 = level < cfg_depth;
            bool _2354 = false;
            if (_2348)
            {
                _2354 = m.kind != 0.0;
            }
            else
            {
                _2354 = _2348;
            }
            bool _2360 = false;
            if (_2354)
            {
                _2360 = m.kind != 4.0;
            }
            else
            {
                _2360 = _2354;
            }
            if (_2360)
            {
                alive = true;
                level++;
                vec3 reflected = reflect(ray.dir, n);
                if (m.kind == 2.0)
                {
                    float ior = sb_ior(hit.material);
                    if (entering)
                    {
                        _2383 = 1.0 / ior;
                    }
                    else
                    {
                        _2383 = ior;
                    }
                    float eta = _2383;
                    vec3 refracted = refract(ray.dir, n, eta);
                    if (dot(refracted, refracted) > 0.0)
                    {
                        float f0 = (ior - 1.0) / (ior + 1.0);
                        if (entering)
                        {
                            _2411 = cos_i;
                        }
                        else
                        {
                            _2411 = clamp(-dot(normalize(refracted), n), 0.0, 1.0);
                        }
                        vec3 fresnel = sb_fresnel_schlick(_2411, vec3(f0 * f0));
                        Pending next = Pending(Ray(p + ((-n) * lift), normalize(refracted)), (coeff * (vec3(1.0) - fresnel)) * albedo);
                        for (int i_1 = 0; i_1 < 7; i_1++)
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
                    int param_18 = hit.material;
                    int param_19 = hit.material;
                    float param_20 = cos_i;
                    vec3 param_21 = sb_metal_n(param_18);
                    vec3 param_22 = sb_metal_k(param_19);
                    coeff *= sb_fresnel_conductor(param_20, param_21, param_22);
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
            for (int i_2 = 0; i_2 < 7; i_2++)
            {
                if (i_2 == stack_size)
                {
                    ray = stack[i_2].ray;
                    coeff = stack[i_2].coeff;
                }
            }
            int top_bit = 0;
            for (int k = 2; k < 9; k++)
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
    return c;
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

