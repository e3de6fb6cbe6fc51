// Deterministic procedural textures for the demo scenes, so the repository needs no downloaded
// assets and golden images do not depend on where a texture came from. Generation uses only
// integer hashing and our own gradient noise (no libc rand, no <random> distributions), so the
// same call gives the same bytes on every machine built with IEEE doubles and no -ffast-math.
#pragma once

#include <optional>
#include <string_view>

#include "core/image.h"

namespace sb {

enum class TextureKind { Earth, EarthNormal, Moon, MoonNormal, Sky, Checker, Marble };

// Names: "earth", "earth_normal", "moon", "moon_normal", "sky", "checker", "marble".
std::optional<TextureKind> texture_kind_from_name(std::string_view name);
std::string_view texture_kind_name(TextureKind kind);

// Equirectangular mapping used by Earth, EarthNormal, Moon, MoonNormal and Sky; the shader must
// replicate it exactly. For a unit direction d (object space for planets, world space for sky):
//   u = 0.5 + atan2(d.z, d.x) / (2*pi)
//   v = acos(clamp(d.y, -1, 1)) / pi
// so v = 0 is +Y (the north pole) and image row 0 is v = 0. The inverse, used to generate each
// pixel at its centre (u = (x + 0.5) / width, v = (y + 0.5) / height), is
//   phi = 2*pi*(u - 0.5), theta = pi*v,
//   d = (sin(theta)*cos(phi), cos(theta), sin(theta)*sin(phi)).
struct Direction {
  double x = 0;
  double y = 1;
  double z = 0;
};
struct TexCoord {
  double u = 0;
  double v = 0;
};
TexCoord direction_to_uv(const Direction& d);
Direction uv_to_direction(const TexCoord& uv);

// Normal maps (EarthNormal, MoonNormal) are tangent-space, stored linearly (use a UNORM, not an
// sRGB, texture format): RGB = 0.5 + 0.5*n with n.z pointing out of the surface. The tangent
// frame at unit direction N = d is
//   T = normalize(vec3(-d.z, 0, d.x))  (towards increasing u),
//   B = cross(T, N)                    (towards the north pole = towards image row 0),
// and the perturbed normal is normalize(n.x*T + n.y*B + n.z*N) ("OpenGL", green-up convention).
// T is undefined exactly at the poles, where the maps are flat anyway.
//
// Colour textures (Earth, Moon, Sky, Checker, Marble) are sRGB-encoded. Alpha is always 255.
// Checker and Marble tile seamlessly in both directions; the equirectangular maps wrap in u.
// A width or height below 1 gives an empty image.
Image generate_texture(TextureKind kind, int width, int height);

}  // namespace sb
