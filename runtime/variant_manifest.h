// A variant directory's manifest.json (written by `shaderbake build`), read and checked before
// anything in it reaches a driver: its structure and types, that every file it names stays
// inside the directory, and that each file's size and sha256 match. schema/manifest.schema.json
// documents the same format.
#ifndef SHADERBAKE_RUNTIME_VARIANT_MANIFEST_H_
#define SHADERBAKE_RUNTIME_VARIANT_MANIFEST_H_

#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sbrt {

struct ManifestFile {
  std::string path;  // relative to the directory, '/'-separated
  std::string sha256;
  std::uint64_t bytes = 0;
};

struct ManifestUniform {
  std::string name, type, role;  // e.g. "u_eye", "vec3", "camera"
};

struct ManifestSampler {
  std::string name;     // sampler uniform, e.g. "t_earth"
  int unit = 0;         // texture unit the runtime binds it to
  std::string texture;  // the scene's texture name, e.g. "earth"
  std::string file;     // PNG relative to the directory, e.g. "textures/earth-1024x512.png"
};

struct ManifestSetting {
  std::string name;  // uniform, e.g. "cfg_depth"
  bool is_bool = false;
  int default_value = 0;            // booleans as 0/1
  int min = 0, max = 0;             // ints: the range (max = min - 1 when the manifest gives none)
  std::vector<std::string> values;  // ints naming choices (colour modes), index = value
};

struct ManifestView {
  std::string name;
  glm::vec3 position{0.0f};
  glm::vec3 target{0.0f, 0.0f, -1.0f};
  float fov_y_deg = 36.87f;
};

// What the host must offer to run a variant.
struct HostRequirement {
  bool es = false;           // "api": "opengl" or "gles"
  int major = 0, minor = 0;  // "version": "3.3"
  int glsl = 0;              // "glsl": as in #version, e.g. 120, 330, 100, 300
  std::vector<std::string> extensions;
  // "highp" (a data texture's addresses need it) is required of an ES host; anything else
  // ("highp when GL_FRAGMENT_PRECISION_HIGH, else mediump", "mediump", "default") is not.
  std::string fragment_precision;
};

struct ManifestVariant {
  std::string name, scene, target;
  HostRequirement host;
  ManifestFile vertex, fragment;
  std::vector<std::pair<std::string, int>> attributes;  // name -> location
  std::vector<ManifestUniform> uniforms;
  std::vector<ManifestSampler> samplers;
  std::vector<ManifestSetting> live_settings;
  std::vector<std::string> features;
  int max_depth = 0;
  std::vector<ManifestView> views;
  double time_period = 0.0;  // the scene's motions repeat after it (s); 0: none, or none found
  glm::dvec3 origin{0.0};  // world position of the scene's (0, 0, 0); views and u_eye are relative
  std::string opt, precision;

  const ManifestSetting* find_setting(const std::string& uniform) const;
  const ManifestView* find_view(const std::string& name) const;
};

struct ManifestTexture {
  ManifestFile file;
  std::string name;  // the generator / scene texture name, "" if absent
  int width = 0, height = 0;
  // "png", or "rgba32f": a data texture, width * height RGBA floats, little-endian, row 0
  // first, sampled nearest (the scene's tables where its geometry is a texture).
  std::string format = "png";
  bool is_data() const { return format == "rgba32f"; }
};

// A reference image (`shaderbake build --references`): the scene's raw master drawn on
// OSMesa (llvmpipe) at one view, a PNG, which a field self-test compares a host's pixels with.
struct ManifestReference {
  ManifestFile file;
  std::string scene, view;
  int width = 0, height = 0;
};

struct VariantManifest {
  std::filesystem::path dir;            // the variant directory
  std::filesystem::path manifest_path;  // dir / "manifest.json"
  int format_version = 0;
  std::string tool_version;
  std::vector<ManifestTexture> textures;
  std::vector<ManifestVariant> variants;
  std::vector<ManifestReference> references;  // none unless built with --references

  const ManifestVariant* find_variant(const std::string& name) const;
  // The scene names in manifest order, without repeats.
  std::vector<std::string> scenes() const;
  const ManifestReference* find_reference(const std::string& scene, const std::string& view) const;
  // The absolute path of a file the manifest names (already checked to stay inside dir).
  std::filesystem::path resolve(const std::string& relative) const { return dir / relative; }
};

struct ManifestCheck {
  // Checking the files' bytes (sha256) reads every texture; tests of the structure alone can
  // skip it, a host about to upload them should not.
  bool verify_hashes = true;
  // The variants' shader files (false: left to check_variant_files, variant by variant, so
  // that a self-test reports a changed shader as that variant's failure).
  bool variant_files = true;
};

// "" when the variant's vertex and fragment files are inside the directory, regular, and of the
// manifest's size and sha256; else one "/files/...: what is wrong" line per problem.
std::string check_variant_files(const VariantManifest& manifest, const ManifestVariant& variant);

// Reads dir/manifest.json. On any problem returns nullopt and appends one line per problem to
// *errors, each "PATH/manifest.json:LINE:COL: error: /json/pointer: what is wrong" at the value
// the pointer names (a missing member: at the object that lacks it); never throws.
std::optional<VariantManifest> load_variant_manifest(const std::filesystem::path& dir,
                                                     std::vector<std::string>* errors,
                                                     const ManifestCheck& check = {});

// The sha256 of a byte string as 64 lowercase hex digits (OpenSSL).
std::string sha256_hex(const void* data, std::size_t size);

}  // namespace sbrt

#endif  // SHADERBAKE_RUNTIME_VARIANT_MANIFEST_H_
