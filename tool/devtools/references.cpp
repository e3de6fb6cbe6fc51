#include "devtools/references.h"

#include <nlohmann/json.hpp>
#include <set>

#include "build/manifest.h"
#include "core/fsutil.h"
#include "core/image.h"
#include "pipeline/bake.h"
#include "render/render.h"

namespace sb {
namespace {

namespace fs = std::filesystem;

struct Reference {
  std::string scene, view, path;
  Image image;
};

// The scene's views in the manifest's order of names: the default camera, then "views".
std::vector<CameraView> scene_views(const Scene& scene) {
  std::vector<CameraView> views{scene.camera};
  views.insert(views.end(), scene.views.begin(), scene.views.end());
  return views;
}

// One scene's references, rendered from its raw master in one OSMesa context.
bool render_scene(const Scene& scene, std::vector<Reference>* out, Diagnostics& diags) {
  auto baked = bake_scene(scene, BakeOptions{default_shader_dir()}, diags);
  if (!baked) return false;
  RenderRequest request;
  request.scene = &scene;
  request.vertex = baked->vertex;
  request.fragment = baked->fragment;
  request.width = kReferenceWidth;
  request.height = kReferenceHeight;
  request.data = baked->data.empty() ? nullptr : &baked->data;
  const std::vector<CameraView> views = scene_views(scene);
  std::vector<FrameSpec> frames;
  for (const CameraView& v : views) frames.push_back({v, {}, 0.0});
  auto images = render_frames(request, frames, sbrt::HostKind::Osmesa, diags);
  if (!images) return false;
  for (std::size_t i = 0; i < views.size(); ++i) {
    out->push_back({scene.name, views[i].name,
                    "references/" + scene.name + "-" + views[i].name + ".png",
                    std::move((*images)[i])});
  }
  return true;
}

}  // namespace

bool add_reference_images(const std::vector<VariantRequest>& requests, const fs::path& dir,
                          const fs::path& manifest, Diagnostics& diags) {
  std::set<std::string> done;
  std::vector<Reference> refs;
  for (const VariantRequest& r : requests) {
    if (!done.insert(r.scene_file).second) continue;
    auto scene = load_scene(r.scene_file, diags);
    if (!scene || !render_scene(*scene, &refs, diags)) return false;
  }
  std::string error;
  auto text = read_file(manifest, &error);
  if (!text) {
    diags.error(SourceLoc{manifest.string(), 0, 0}, error);
    return false;
  }
  nlohmann::json doc = nlohmann::json::parse(*text);
  nlohmann::json listing = nlohmann::json::array();
  if (!make_output_dir(dir / "references", &error)) {
    diags.error(SourceLoc{(dir / "references").string(), 0, 0}, error);
    return false;
  }
  for (const Reference& ref : refs) {
    std::optional<std::string> png;
    if (!write_png_atomic(dir / ref.path, ref.image, &error) ||
        !(png = read_file(dir / ref.path, &error))) {
      diags.error(SourceLoc{(dir / ref.path).string(), 0, 0}, error);
      return false;
    }
    listing.push_back({{"scene", ref.scene},
                       {"view", ref.view},
                       {"width", kReferenceWidth},
                       {"height", kReferenceHeight},
                       {"path", ref.path},
                       {"sha256", sha256_hex(*png)},
                       {"bytes", png->size()}});
  }
  doc["references"] = std::move(listing);
  if (!write_file_atomic(manifest, doc.dump(2) + "\n", &error)) {
    diags.error(SourceLoc{manifest.string(), 0, 0}, error);
    return false;
  }
  return true;
}

}  // namespace sb
