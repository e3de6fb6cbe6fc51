// `report --field DIR...`: field records (devtools/selftest.h, the web page, `serve --collect`)
// merged into per-renderer tables, one per scene (rows: renderers; columns: the scene's
// variants; cells: compile + link, first frame, frame, error against the build's references,
// failure), and which variant to ship on each renderer by those records.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostics.h"

namespace sb {

// A variant "matches" on a host when no view has more than this share of its pixels over
// 2/255 from the reference; the ship choice is the fastest variant that matches.
inline constexpr double kFieldMatchShare = 0.01;

// Reads every *.json record in each directory (or each file named), checks each
// (check_field_record), and merges them: {"records": N, "renderers": [{"label", "records",
// "scenes": {scene: {variant: cell}}}], "ship": [...]}. A record that is not valid is an error
// naming the file.
std::optional<nlohmann::json> merge_field_records(const std::vector<std::filesystem::path>& dirs,
                                                  Diagnostics& diags);

// The "## Field records" section: the ship table and one table per scene.
std::string field_markdown(const nlohmann::json& field);

// One scene's points for the error-against-frame-time plot: (frame ms, RMSE 0..255, label).
struct FieldPoint {
  double frame_ms = 0, rmse = 0;
  std::string label;
};
std::vector<FieldPoint> field_points(const nlohmann::json& field, const std::string& scene);
std::vector<std::string> field_scenes(const nlohmann::json& field);

}  // namespace sb
