#include "scene/textures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <numbers>
#include <utility>
#include <vector>

namespace sb {
namespace {

using glm::dvec3;
constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------------
// Hashing and noise. Everything below is plain integer and IEEE double arithmetic, so results do
// not depend on the C library's random generators.

// "lowbias32" by Chris Wellons: a cheap 32-bit integer hash with good avalanche.
std::uint32_t mix32(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

// One mix over a linear combination is enough for noise lattices and far cheaper than nesting.
std::uint32_t hash3(int x, int y, int z, std::uint32_t seed) {
  const std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343U ^
                          static_cast<std::uint32_t>(y) * 0xd8163841U ^
                          static_cast<std::uint32_t>(z) * 0xcb1ab31fU ^ seed * 0x9e3779b9U;
  return mix32(h);
}

// Uniform in [0, 1) from the top 24 bits, which are exactly representable.
double unit(std::uint32_t h) {
  return static_cast<double>(h >> 8) * (1.0 / 16777216.0);
}

// Successive independent values for one cell.
double unit_n(std::uint32_t h, std::uint32_t n) {
  return unit(mix32(h + n * 0x632be5abU));
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

double lerp(double a, double b, double t) {
  return a + (b - a) * t;
}
dvec3 mix(const dvec3& a, const dvec3& b, double t) {
  return a + (b - a) * t;
}

// Lattice periods for tileable noise; 0 means the axis does not wrap.
struct Period {
  int x = 0;
  int y = 0;
  int z = 0;
};

int wrap(int i, int period) {
  if (period <= 0) return i;
  const int m = i % period;
  return m < 0 ? m + period : m;
}

// std::floor is a library call on baseline x86-64; this is exact for |x| < 2^31.
int fast_floor(double x) {
  const int i = static_cast<int>(x);
  return x < i ? i - 1 : i;
}

// Perlin's improved-noise gradients: the 12 cube edge directions (4 repeated to make 16), which
// avoid the axis-aligned artefacts of random gradients. A table lookup keeps the loop branchless.
struct Gradient {
  double x = 0;
  double y = 0;
  double z = 0;
};
constexpr std::array<Gradient, 16> kGradients{{{1, 1, 0},
                                               {-1, 1, 0},
                                               {1, -1, 0},
                                               {-1, -1, 0},
                                               {1, 0, 1},
                                               {-1, 0, 1},
                                               {1, 0, -1},
                                               {-1, 0, -1},
                                               {0, 1, 1},
                                               {0, -1, 1},
                                               {0, 1, -1},
                                               {0, -1, -1},
                                               {1, 1, 0},
                                               {-1, 1, 0},
                                               {0, -1, 1},
                                               {0, -1, -1}}};

double grad_dot(std::uint32_t h, double x, double y, double z) {
  const Gradient& g = kGradients[h >> 28];
  return g.x * x + g.y * y + g.z * z;
}

double fade(double t) {
  return t * t * t * (t * (t * 6 - 15) + 10);
}

// 3D gradient noise in roughly [-1, 1]. The lattice hash is hash3, split per axis so the eight
// corners share the multiplications.
double gradient_noise(const dvec3& p, std::uint32_t seed, const Period& period = {}) {
  const int ix = fast_floor(p.x);
  const int iy = fast_floor(p.y);
  const int iz = fast_floor(p.z);
  const double fx = p.x - ix;
  const double fy = p.y - iy;
  const double fz = p.z - iz;
  const std::uint32_t hx[2] = {static_cast<std::uint32_t>(wrap(ix, period.x)) * 0x8da6b343U,
                               static_cast<std::uint32_t>(wrap(ix + 1, period.x)) * 0x8da6b343U};
  const std::uint32_t hy[2] = {static_cast<std::uint32_t>(wrap(iy, period.y)) * 0xd8163841U,
                               static_cast<std::uint32_t>(wrap(iy + 1, period.y)) * 0xd8163841U};
  const std::uint32_t s = seed * 0x9e3779b9U;
  const std::uint32_t hz[2] = {
      (static_cast<std::uint32_t>(wrap(iz, period.z)) * 0xcb1ab31fU) ^ s,
      (static_cast<std::uint32_t>(wrap(iz + 1, period.z)) * 0xcb1ab31fU) ^ s};
  const auto corner = [&](int dx, int dy, int dz) {
    return grad_dot(mix32(hx[dx] ^ hy[dy] ^ hz[dz]), fx - dx, fy - dy, fz - dz);
  };
  const double u = fade(fx);
  const double v = fade(fy);
  const double w = fade(fz);
  const double x00 = lerp(corner(0, 0, 0), corner(1, 0, 0), u);
  const double x10 = lerp(corner(0, 1, 0), corner(1, 1, 0), u);
  const double x01 = lerp(corner(0, 0, 1), corner(1, 0, 1), u);
  const double x11 = lerp(corner(0, 1, 1), corner(1, 1, 1), u);
  return lerp(lerp(x00, x10, v), lerp(x01, x11, v), w);
}

// Octaves are shifted off the lattice: gradient noise is zero at lattice points, and with an exact
// lacunarity of 2 all octaves would otherwise vanish together there. Shifts keep tiling intact.
dvec3 octave_shift(int octave) {
  return dvec3(0.3183, 0.5774, 0.7071) * static_cast<double>(octave + 1);
}

Period doubled(const Period& p) {
  return {p.x * 2, p.y * 2, p.z * 2};
}

// Plain sums signed noise; Ridged sums 1-|noise| for sharp crests (mountain ranges); Turbulent
// sums |noise|, the classic input for marble veins.
enum class Octaves { Plain, Ridged, Turbulent };

double shape(double n, Octaves style) {
  switch (style) {
    case Octaves::Ridged:
      return 1 - std::abs(n);
    case Octaves::Turbulent:
      return std::abs(n);
    case Octaves::Plain:
      break;
  }
  return n;
}

double fbm(dvec3 p, int octaves, std::uint32_t seed, Period period = {},
           Octaves style = Octaves::Plain) {
  double sum = 0;
  double amplitude = 0.5;
  for (int o = 0; o < octaves; ++o) {
    const double n =
        gradient_noise(p + octave_shift(o), seed + static_cast<std::uint32_t>(o), period);
    sum += amplitude * shape(n, style);
    p *= 2.0;
    period = doubled(period);
    amplitude *= 0.5;
  }
  return sum;
}

// ---------------------------------------------------------------------------------------------
// Pixel plumbing.

Image blank_image(int width, int height) {
  Image image;
  if (width < 1 || height < 1) return image;
  image.width = width;
  image.height = height;
  image.rgba.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 255);
  return image;
}

std::uint8_t to_byte(double value) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
}

// `dither` (in 0..255 units, about +-0.5) breaks up banding in the dark sky gradients.
void put_rgb(Image* image, std::size_t index, const dvec3& rgb, double dither = 0) {
  std::uint8_t* px = &image->rgba[index * 4];
  const double d = dither / 255.0;
  px[0] = to_byte(rgb.x + d);
  px[1] = to_byte(rgb.y + d);
  px[2] = to_byte(rgb.z + d);
}

double dither_at(std::size_t index) {
  return unit(mix32(static_cast<std::uint32_t>(index) ^ 0xd17e5u)) - 0.5;
}

Image image_from_colours(int width, int height, const std::vector<dvec3>& rgb, bool dither) {
  Image image = blank_image(width, height);
  for (std::size_t i = 0; i < rgb.size() && !image.rgba.empty(); ++i) {
    put_rgb(&image, i, rgb[i], dither ? dither_at(i) : 0);
  }
  return image;
}

// Per-row and per-column trigonometry of the equirectangular pixel centres (see textures.h).
struct SphereGrid {
  int width = 0;
  int height = 0;
  std::vector<double> cos_phi, sin_phi, cos_theta, sin_theta;

  std::size_t size() const { return static_cast<std::size_t>(width) * height; }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
  dvec3 direction(int x, int y) const {
    return {sin_theta[y] * cos_phi[x], cos_theta[y], sin_theta[y] * sin_phi[x]};
  }
};

SphereGrid make_grid(int width, int height) {
  SphereGrid g;
  g.width = width;
  g.height = height;
  for (int x = 0; x < width; ++x) {
    const double phi = 2 * kPi * ((x + 0.5) / width - 0.5);
    g.cos_phi.push_back(std::cos(phi));
    g.sin_phi.push_back(std::sin(phi));
  }
  for (int y = 0; y < height; ++y) {
    const double theta = kPi * (y + 0.5) / height;
    g.cos_theta.push_back(std::cos(theta));
    g.sin_theta.push_back(std::sin(theta));
  }
  return g;
}

// Evaluates `f(direction)` at every pixel centre, row by row.
template <class F>
auto sample_sphere(const SphereGrid& g, F&& f) {
  std::vector<decltype(f(dvec3()))> values;
  values.reserve(g.size());
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) values.push_back(f(g.direction(x, y)));
  }
  return values;
}

int ceil_int(double x) {
  return -fast_floor(-x);
}

// Calls f(index, pixel_direction) for every pixel centre within `angle` (radians) of the unit
// vector `dir`: the exact bounding rows, and per row the exact longitude span of the cap, so
// small features (stars, craters) are drawn without visiting the whole image.
template <class F>
void for_each_pixel_near(const SphereGrid& g, const dvec3& dir, double angle, F&& f) {
  const double theta = std::acos(std::clamp(dir.y, -1.0, 1.0));
  const double phi = std::atan2(dir.z, dir.x);
  const int y0 = std::max(0, ceil_int((theta - angle) / kPi * g.height - 0.5));
  const int y1 = std::min(g.height - 1, fast_floor((theta + angle) / kPi * g.height - 0.5));
  const bool has_pole = theta - angle <= 0 || theta + angle >= kPi;
  const double ratio = std::sin(angle) / std::sin(theta);
  const double span = has_pole || ratio >= 1 ? kPi : std::asin(ratio);
  const double xc = (phi / (2 * kPi) + 0.5) * g.width - 0.5;
  int x0 = ceil_int(xc - span / (2 * kPi) * g.width);
  int x1 = fast_floor(xc + span / (2 * kPi) * g.width);
  if (x1 - x0 + 1 >= g.width) {  // the cap covers whole rows; visit each pixel once
    x0 = 0;
    x1 = g.width - 1;
  }
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const int xx = wrap(x, g.width);
      f(g.index(xx, y), g.direction(xx, y));
    }
  }
}

// Nearest and farthest |coordinate| over lattice cell i, which spans [i, i + 1] / frequency.
double axis_nearest(int i, double frequency) {
  return i >= 0 ? i / frequency : (i + 1 < 0 ? -(i + 1) / frequency : 0.0);
}
double axis_farthest(int i, double frequency) {
  return std::max(std::abs(i), std::abs(i + 1)) / frequency;
}

// Calls f(ix, iy, iz) once for every lattice cell (size 1 / frequency) that may contain points at
// a distance in [r_in, r_out] from the origin. Per (x, y) column the z extent is solved
// directly, so thin shells cost about their surface rather than the whole cube.
template <class F>
void for_each_shell_cell(double frequency, double r_in, double r_out, F&& f) {
  const int n = ceil_int(r_out * frequency) + 1;
  for (int ix = -n; ix < n; ++ix) {
    for (int iy = -n; iy < n; ++iy) {
      const double nx = axis_nearest(ix, frequency);
      const double ny = axis_nearest(iy, frequency);
      const double fx = axis_farthest(ix, frequency);
      const double fy = axis_farthest(iy, frequency);
      const double near_xy = nx * nx + ny * ny;
      if (near_xy > r_out * r_out) continue;
      const double z_hi = std::sqrt(r_out * r_out - near_xy);
      const double z_lo = std::sqrt(std::max(0.0, r_in * r_in - (fx * fx + fy * fy)));
      const int k_lo = fast_floor(z_lo * frequency);
      const int k_hi = fast_floor(z_hi * frequency);
      for (int iz = k_lo; iz <= k_hi; ++iz) f(ix, iy, iz);
      // Mirror range below zero; when it reaches zero, cell 0 was already visited above.
      const int m_hi = std::min(fast_floor(-z_lo * frequency), -1);
      for (int iz = fast_floor(-z_hi * frequency); iz <= m_hi; ++iz) f(ix, iy, iz);
    }
  }
}

// Tangent-space normal from central differences of a height field given in sphere-radius units.
// Differences are divided by the true arc length between pixel centres (east-west spacing shrinks
// with sin(theta)), so slopes are physical and there is no pinching at the poles.
dvec3 normal_at(const std::vector<double>& h, const SphereGrid& g, int x, int y) {
  const int w = g.width;
  const int yn = std::max(y - 1, 0);
  const int ys = std::min(y + 1, g.height - 1);
  const double du_arc = 2 * (2 * kPi / w) * std::max(g.sin_theta[y], 1e-6);
  const double dh_east = (h[g.index((x + 1) % w, y)] - h[g.index((x + w - 1) % w, y)]) / du_arc;
  const double dv_arc = std::max(ys - yn, 1) * (kPi / g.height);
  const double dh_north = (h[g.index(x, yn)] - h[g.index(x, ys)]) / dv_arc;
  return glm::normalize(dvec3(-dh_east, -dh_north, 1.0));
}

Image normal_map(const SphereGrid& g, const std::vector<double>& heights) {
  Image image = blank_image(g.width, g.height);
  if (image.rgba.empty()) return image;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      put_rgb(&image, g.index(x, y), normal_at(heights, g, x, y) * 0.5 + 0.5);
    }
  }
  return image;
}

// ---------------------------------------------------------------------------------------------
// Earth.

constexpr double kSeaLevel = 0.075;    // fbm offset; about 30% of the sphere ends up as land
constexpr double kEarthRelief = 0.05;  // land height per fbm unit, sphere radii; exaggerated

// A low-frequency domain warp: it stretches the continents into irregular shapes instead of
// round noise blobs, and the clouds reuse it as their swirl to save noise evaluations.
dvec3 earth_warp(const dvec3& p) {
  return {gradient_noise(p * 1.1 + dvec3(7.1, 2.3, 5.9), 101),
          gradient_noise(p * 1.1 + dvec3(1.7, 9.2, 3.3), 102),
          gradient_noise(p * 1.1 + dvec3(4.4, 6.6, 8.1), 103)};
}

// Signed elevation in fbm units: > 0 land, < 0 sea.
double earth_elevation(const dvec3& p, const dvec3& warp) {
  const double continents = fbm(p * 1.3 + warp * 0.8, 6, 104) - kSeaLevel;
  if (continents <= 0) return continents;
  const double ridges = fbm(p * 3.5, 4, 105, {}, Octaves::Ridged) - 0.55;  // mountain ranges
  return continents + std::max(ridges, 0.0) * smoothstep(0.0, 0.12, continents) * 0.8;
}

double earth_height(const dvec3& p) {
  return std::max(earth_elevation(p, earth_warp(p)), 0.0) * kEarthRelief;
}

dvec3 ocean_colour(double elevation) {
  const dvec3 deep(0.02, 0.08, 0.24);
  const dvec3 shallow(0.05, 0.25, 0.45);
  const dvec3 coast(0.10, 0.42, 0.55);
  const dvec3 c = mix(deep, shallow, smoothstep(-0.14, -0.01, elevation) * 0.8);
  return mix(c, coast, smoothstep(-0.02, 0.0, elevation) * 0.6);
}

// Moisture by latitude (wet tropics, dry subtropics, moist temperate belt), wetter near coasts,
// with broad noise so the climate zones do not read as stripes.
double earth_moisture(const dvec3& p, double lat, double elevation) {
  const double band = 0.95 * (1 - smoothstep(0.18, 0.42, lat)) + 0.8 * smoothstep(0.45, 0.65, lat);
  const double coast = 0.3 * (1 - smoothstep(0.0, 0.15, elevation));
  return band + coast + 1.1 * fbm(p * 1.8 + dvec3(3.1, 8.7, 1.3), 3, 106);
}

dvec3 land_colour(const dvec3& p, double elevation) {
  const double lat = std::abs(p.y);
  const double moisture = earth_moisture(p, lat, elevation);
  const dvec3 desert(0.80, 0.68, 0.46);
  const dvec3 steppe(0.58, 0.55, 0.32);
  const dvec3 grass(0.26, 0.45, 0.16);
  const dvec3 forest(0.08, 0.28, 0.09);
  dvec3 c = mix(desert, steppe, smoothstep(0.0, 0.25, moisture));
  c = mix(c, grass, smoothstep(0.25, 0.5, moisture));
  c = mix(c, forest, smoothstep(0.6, 0.95, moisture));
  c *= 1 + 0.12 * gradient_noise(p * 40.0, 111);  // fine mottling so land is not flat paint
  const double cold = lat + elevation * 0.5;
  c = mix(c, dvec3(0.45, 0.43, 0.36), smoothstep(0.8, 0.9, cold));             // tundra
  c = mix(c, dvec3(0.45, 0.38, 0.31), smoothstep(0.3, 0.5, elevation) * 0.7);  // bare rock
  return mix(c, dvec3(0.93, 0.94, 0.96), smoothstep(0.93, 0.97, cold));        // snow
}

// Cloud cover is denser in the tropics and the storm belts and sparse over the subtropics.
double earth_clouds(const dvec3& p, const dvec3& warp) {
  const double lat = std::abs(p.y);
  const double belts = 0.06 * (1 - smoothstep(0.0, 0.2, lat)) - 0.1 * smoothstep(0.25, 0.45, lat) +
                       0.12 * smoothstep(0.55, 0.8, lat);
  const dvec3 swirl(warp.z, 0, -warp.x);  // a rotated copy looks unrelated to the coasts
  const double n = fbm(p * 3.2 + swirl * 0.8, 4, 109) + belts;
  return smoothstep(0.15, 0.42, n) * 0.85;
}

// Sea ice and the Antarctic sheet; noise breaks up the otherwise perfectly round edge.
double earth_ice(const dvec3& p) {
  const double lat = std::abs(p.y);
  if (lat < 0.9) return 0;
  return smoothstep(0.945, 0.965, lat + 0.03 * gradient_noise(p * 9.0, 110));
}

dvec3 earth_colour(const dvec3& p) {
  const dvec3 warp = earth_warp(p);
  const double elevation = earth_elevation(p, warp);
  dvec3 c = elevation > 0 ? land_colour(p, elevation) : ocean_colour(elevation);
  c = mix(c, dvec3(0.90, 0.93, 0.97), earth_ice(p));
  return mix(c, dvec3(0.97, 0.97, 0.98), earth_clouds(p, warp));
}

Image earth_texture(int width, int height) {
  const SphereGrid g = make_grid(width, height);
  return image_from_colours(width, height, sample_sphere(g, earth_colour), false);
}

Image earth_normal_texture(int width, int height) {
  const SphereGrid g = make_grid(width, height);
  return normal_map(g, sample_sphere(g, earth_height));
}

// ---------------------------------------------------------------------------------------------
// Moon. The base surface (maria, mottling) is evaluated per pixel; craters are enumerated once
// from a 3D lattice and drawn into the pixels they cover, which is far cheaper than searching
// neighbouring cells at every pixel.

struct MoonSample {
  double height = 0;  // sphere radii
  double albedo = 0;  // sRGB grey level
};

// Maria: dark, smooth, low-lying lava plains.
double moon_mare(const dvec3& p) {
  return smoothstep(0.0, 0.2, fbm(p * 1.4 + dvec3(1.3, 5.1, 2.9), 4, 201));
}

// Only the layer being generated is evaluated: each costs a few octaves of noise per pixel.
enum class MoonLayer { Albedo, Height };

MoonSample moon_base(const dvec3& p, MoonLayer layer) {
  const double mare = moon_mare(p);
  MoonSample s;
  if (layer == MoonLayer::Albedo) {
    s.albedo = lerp(0.66, 0.38, mare) * (1 + 0.1 * fbm(p * 9.0, 3, 202));
  } else {
    s.height = -0.004 * mare + 0.0015 * fbm(p * 20.0, 3, 203);
  }
  return s;
}

struct Crater {
  dvec3 centre{0.0};   // 3D lattice point near the sphere, not on it
  double delta = 0;    // |centre| - 1
  double radius = 0;   // of the circle where the crater's ball cuts the sphere
  bool fresh = false;  // young craters keep a bright ejecta blanket
};

// Craters come in octaves of size; each lattice cell of a level holds at most one. Hashing 3D
// cells keeps the density uniform over the sphere. Maria are younger and so less cratered.
struct CraterLevel {
  double frequency = 0;
  double probability = 0;
};
// Frequencies step by about 1.55 rather than 2 so the lattices of different levels do not align.
constexpr std::array<CraterLevel, 10> kCraterLevels{{{2, 0.3},
                                                     {3, 0.4},
                                                     {4.6, 0.5},
                                                     {7.1, 0.55},
                                                     {11, 0.6},
                                                     {17, 0.7},
                                                     {26, 0.75},
                                                     {40, 0.8},
                                                     {62, 0.85},
                                                     {96, 0.9}}};

// A ball centred off the sphere by delta cuts it in a circle of radius sqrt(r^2 - delta^2),
// which spreads the sizes within a level naturally.
bool crater_from_cell(int ix, int iy, int iz, const CraterLevel& level, std::uint32_t seed,
                      Crater* crater) {
  const std::uint32_t h = hash3(ix, iy, iz, seed);
  if (unit(h) >= level.probability) return false;
  const dvec3 jitter(unit_n(h, 1), unit_n(h, 2), unit_n(h, 3));
  const dvec3 centre = (dvec3(ix, iy, iz) + jitter) / level.frequency;
  const double ball = (0.33 / level.frequency) * (0.4 + 0.6 * unit_n(h, 4));
  const double delta = glm::length(centre) - 1;
  if (std::abs(delta) >= ball) return false;
  if (unit_n(h, 6) < 0.6 * moon_mare(centre / (1 + delta))) return false;
  *crater = {centre, delta, std::sqrt(ball * ball - delta * delta), unit_n(h, 5) < 0.06};
  return true;
}

std::vector<Crater> make_craters() {
  std::vector<Crater> craters;
  for (std::size_t l = 0; l < kCraterLevels.size(); ++l) {
    const CraterLevel& level = kCraterLevels[l];
    const double reach = 0.33 / level.frequency;
    for_each_shell_cell(level.frequency, 1 - reach, 1 + reach, [&](int ix, int iy, int iz) {
      Crater c;
      if (crater_from_cell(ix, iy, iz, level, 200 + static_cast<std::uint32_t>(l), &c)) {
        craters.push_back(c);
      }
    });
  }
  return craters;
}

// Bowl below the rim, a rim crest at q = 1 fading out by q = 1.5 (q = distance / radius).
// Albedo changes are kept subtle because the normal map does most of the visual work.
void apply_crater(double q, const Crater& c, MoonSample* s) {
  const double depth = 0.22 * c.radius;
  const double rim = 0.05 * c.radius;
  if (q < 1) {
    const double floor_level = rim - depth * (c.radius > 0.03 ? 0.75 : 1.0);  // big: flat floor
    s->height += std::max(rim + depth * (q * q - 1), floor_level);
    s->albedo *= 0.9 + 0.1 * q * q;
  } else {
    s->height += rim * (1 - smoothstep(1.0, 1.5, q));
  }
  s->albedo *= 1 + 0.07 * std::exp(-((q - 1) * (q - 1)) / 0.03);
  if (c.fresh) s->albedo *= 1 + 0.35 * (1 - smoothstep(0.6, 1.5, q));
}

// Distances are measured from the ball's centre with the offset delta removed, so a crater is
// round on the sphere: |p - centre|^2 = delta^2 + 2 (1 + delta)(1 - cos(angle)).
void splat_crater(const Crater& c, const SphereGrid& g, std::vector<MoonSample>* field) {
  const double reach = 1.5 * c.radius;
  const double rho = 1 + c.delta;
  const double angle = std::acos(std::clamp(1 - reach * reach / (2 * rho), -1.0, 1.0));
  for_each_pixel_near(g, c.centre / rho, angle, [&](std::size_t i, const dvec3& p) {
    const double dist2 = glm::dot(p - c.centre, p - c.centre) - c.delta * c.delta;
    const double q = std::sqrt(std::max(dist2, 0.0)) / c.radius;
    if (q < 1.5) apply_crater(q, c, &(*field)[i]);
  });
}

std::vector<MoonSample> moon_field(const SphereGrid& g, MoonLayer layer) {
  std::vector<MoonSample> field =
      sample_sphere(g, [layer](const dvec3& p) { return moon_base(p, layer); });
  for (const Crater& c : make_craters()) splat_crater(c, g, &field);
  return field;
}

Image moon_texture(int width, int height) {
  const SphereGrid g = make_grid(width, height);
  std::vector<dvec3> rgb;
  for (const MoonSample& s : moon_field(g, MoonLayer::Albedo))
    rgb.push_back(dvec3(1.0, 0.98, 0.95) * s.albedo);
  return image_from_colours(width, height, rgb, false);
}

Image moon_normal_texture(int width, int height) {
  const SphereGrid g = make_grid(width, height);
  std::vector<double> heights;
  for (const MoonSample& s : moon_field(g, MoonLayer::Height)) heights.push_back(s.height);
  return normal_map(g, heights);
}

// ---------------------------------------------------------------------------------------------
// Sky.

const dvec3 kGalacticPole = glm::normalize(dvec3(0.25, 0.9, -0.35));

double galactic_band(const dvec3& d) {
  const double b = glm::dot(d, kGalacticPole);
  return std::exp(-(b * b) / (0.22 * 0.22));
}

// Background plus a faint nebula band: magenta and teal clouds with darker dust lanes.
dvec3 nebula_colour(const dvec3& d) {
  const double band = galactic_band(d);
  const dvec3 background = dvec3(0.006, 0.008, 0.022) + dvec3(0.02, 0.02, 0.035) * band;
  if (band < 0.002) return background;
  const double cloud = smoothstep(-0.2, 0.45, fbm(d * 2.6 + dvec3(5.2, 1.1, 3.9), 5, 301));
  const double dust = smoothstep(0.05, 0.3, fbm(d * 4.5 + dvec3(9.4, 2.2, 6.1), 3, 302));
  const double hue = smoothstep(-0.25, 0.25, fbm(d * 1.6 + dvec3(2.5, 7.3, 4.8), 2, 303));
  const dvec3 tint = mix(dvec3(0.55, 0.12, 0.45), dvec3(0.10, 0.35, 0.55), hue);
  return background + tint * (band * cloud * (1 - 0.7 * dust) * 0.4);
}

struct Star {
  dvec3 direction{0.0, 1.0, 0.0};
  dvec3 colour{0.0};    // already scaled by brightness
  double sigma_px = 0;  // Gaussian width in pixels (rows), so stars stay 1-2 px at any size
};

dvec3 star_tint(double t) {
  if (t < 0.25) return mix(dvec3(0.70, 0.80, 1.0), dvec3(1, 1, 1), t / 0.25);
  if (t < 0.7) return mix(dvec3(1, 1, 1), dvec3(1.0, 0.92, 0.75), (t - 0.25) / 0.45);
  return mix(dvec3(1.0, 0.92, 0.75), dvec3(1.0, 0.62, 0.45), (t - 0.7) / 0.3);
}

// Stars are jittered points of a 3D lattice kept inside a spherical shell and projected onto the
// sphere: the density is uniform over directions, unlike a per-(u, v) scatter that would crowd
// at the poles, and the set of stars does not depend on the image size.
constexpr double kStarGrid = 40;  // lattice cells per unit length
constexpr double kStarShellInner = 0.6;

bool star_from_cell(int ix, int iy, int iz, Star* star) {
  const std::uint32_t h = hash3(ix, iy, iz, 310);
  const dvec3 jitter(unit_n(h, 1), unit_n(h, 2), unit_n(h, 3));
  const dvec3 p = (dvec3(ix, iy, iz) + jitter) / kStarGrid;
  const double r = glm::length(p);
  if (r > 1 || r < kStarShellInner) return false;
  const dvec3 d = p / r;
  if (unit(h) >= 0.02 * (1 + 3 * galactic_band(d))) return false;       // the milky way is denser
  const double brightness = 0.05 + 0.95 * std::pow(unit_n(h, 4), 8.0);  // many faint, few bright
  *star = {d, star_tint(unit_n(h, 5)) * brightness, 0.45 + 0.4 * brightness};
  return true;
}

std::vector<Star> make_stars() {
  std::vector<Star> stars;
  for_each_shell_cell(kStarGrid, kStarShellInner, 1.0, [&](int ix, int iy, int iz) {
    Star star;
    if (star_from_cell(ix, iy, iz, &star)) stars.push_back(star);
  });
  return stars;
}

// A Gaussian in angle, so a star stays round on the sphere even where the equirectangular image
// stretches it across many columns near the poles. 3.5 sigma is below half an 8-bit step.
void splat_star(const Star& s, const SphereGrid& g, std::vector<dvec3>* sky) {
  const double sigma = s.sigma_px * kPi / g.height;
  for_each_pixel_near(g, s.direction, 3.5 * sigma, [&](std::size_t i, const dvec3& p) {
    const double chord2 = glm::dot(p - s.direction, p - s.direction);
    (*sky)[i] += s.colour * std::exp(-chord2 / (2 * sigma * sigma));
  });
}

Image sky_texture(int width, int height) {
  const SphereGrid g = make_grid(width, height);
  std::vector<dvec3> sky = sample_sphere(g, nebula_colour);
  for (const Star& star : make_stars()) splat_star(star, g, &sky);
  return image_from_colours(width, height, sky, true);
}

// ---------------------------------------------------------------------------------------------
// Tileable flat textures. Noise periods are whole numbers of lattice cells across the image, so
// the right edge continues into the left and the bottom into the top.

struct TileSpace {
  int px = 0;  // noise lattice cells across the width
  int py = 0;  // and down the height, keeping cells roughly square
};

TileSpace tile_space(int width, int height, int cells_across) {
  const int down =
      static_cast<int>(std::lround(cells_across * static_cast<double>(height) / width));
  return {cells_across, std::max(down, 1)};
}

template <class Shade>
Image render_flat(int width, int height, Shade&& shade) {
  std::vector<dvec3> rgb;
  rgb.reserve(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) rgb.push_back(shade((x + 0.5) / width, (y + 0.5) / height));
  }
  return image_from_colours(width, height, rgb, false);
}

Image checker_texture(int width, int height) {
  const TileSpace tiles = tile_space(width, height, 8);
  const int tiles_y = std::max(2, tiles.py + (tiles.py & 1));  // even, so the pattern tiles
  return render_flat(width, height, [&](double u, double v) {
    const double tu = u * tiles.px;
    const double tv = v * tiles_y;
    const int i = static_cast<int>(tu);
    const int j = static_cast<int>(tv);
    const bool light = ((i + j) & 1) == 0;
    dvec3 c = light ? dvec3(0.80, 0.78, 0.74) : dvec3(0.24, 0.24, 0.27);
    c *= 1 + 0.04 * (unit(hash3(i, j, 0, 401)) - 0.5);  // tiles differ slightly
    const TileSpace n = tile_space(width, height, 6);
    c *= 1 + 0.08 * fbm(dvec3(u * n.px, v * n.py, 0.5), 5, 402, {n.px, n.py, 0});
    const double fu = tu - i;
    const double fv = tv - j;
    const double edge = std::min(std::min(fu, 1 - fu), std::min(fv, 1 - fv));
    return c * (0.86 + 0.14 * smoothstep(0.0, 0.025, edge));  // thin grout lines
  });
}

// Classic turbulence marble: sine bands bent by |noise| octaves. Whole cycles of the bands across
// the tile in u and in v keep the pattern seamless.
Image marble_texture(int width, int height) {
  const TileSpace n = tile_space(width, height, 4);
  const Period period{n.px, n.py, 0};
  return render_flat(width, height, [&](double u, double v) {
    const dvec3 p(u * n.px, v * n.py, 0.5);
    const double bend = fbm(p, 6, 501, period, Octaves::Turbulent);
    const double main = 1 - std::abs(std::sin(kPi * (u * 3 + v * 2) + 5 * bend));
    const dvec3 q = p * 2.0 + dvec3(2.3, 5.1, 0);
    const double bend2 = fbm(q, 5, 502, doubled(period), Octaves::Turbulent);
    const double fine = 1 - std::abs(std::sin(kPi * (u * 6 - v * 4) + 4 * bend2));
    const double mottle = fbm(p * 2.0, 4, 503, doubled(period));
    dvec3 c =
        mix(dvec3(0.95, 0.94, 0.91), dvec3(0.80, 0.80, 0.79), smoothstep(-0.25, 0.35, mottle));
    c = mix(c, dvec3(0.55, 0.57, 0.60), std::pow(fine, 30.0) * 0.5 * smoothstep(0.1, 0.4, bend2));
    c = mix(c, dvec3(0.62, 0.63, 0.65), std::pow(main, 3.0) * 0.35);  // soft halo around veins
    return mix(c, dvec3(0.28, 0.30, 0.34), std::pow(main, 14.0) * 0.85);
  });
}

constexpr std::array<std::pair<TextureKind, std::string_view>, 7> kNames{{
    {TextureKind::Earth, "earth"},
    {TextureKind::EarthNormal, "earth_normal"},
    {TextureKind::Moon, "moon"},
    {TextureKind::MoonNormal, "moon_normal"},
    {TextureKind::Sky, "sky"},
    {TextureKind::Checker, "checker"},
    {TextureKind::Marble, "marble"},
}};

}  // namespace

TexCoord direction_to_uv(const Direction& d) {
  return {0.5 + std::atan2(d.z, d.x) / (2 * kPi), std::acos(std::clamp(d.y, -1.0, 1.0)) / kPi};
}

Direction uv_to_direction(const TexCoord& uv) {
  const double phi = 2 * kPi * (uv.u - 0.5);
  const double theta = kPi * uv.v;
  return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

std::optional<TextureKind> texture_kind_from_name(std::string_view name) {
  for (const auto& [kind, kind_name] : kNames) {
    if (kind_name == name) return kind;
  }
  return std::nullopt;
}

std::string_view texture_kind_name(TextureKind kind) {
  for (const auto& [k, name] : kNames) {
    if (k == kind) return name;
  }
  return "unknown";
}

Image generate_texture(TextureKind kind, int width, int height) {
  if (width < 1 || height < 1) return Image{};
  switch (kind) {
    case TextureKind::Earth:
      return earth_texture(width, height);
    case TextureKind::EarthNormal:
      return earth_normal_texture(width, height);
    case TextureKind::Moon:
      return moon_texture(width, height);
    case TextureKind::MoonNormal:
      return moon_normal_texture(width, height);
    case TextureKind::Sky:
      return sky_texture(width, height);
    case TextureKind::Checker:
      return checker_texture(width, height);
    case TextureKind::Marble:
      return marble_texture(width, height);
  }
  return Image{};
}

}  // namespace sb
