// The report's conclusions and its two human-readable forms, computed from results.json alone
// (so that what the page and the table say is exactly what the data says).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace sb {

// Adds "headline" (which variant to ship per platform and scene, with its cost against the
// raw master of the same run) and "targets" (each target met or missed, with numbers).
void add_report_conclusions(nlohmann::json& doc);

std::string report_markdown(const nlohmann::json& doc);

// A self-contained page: inline CSS and SVG plots, thumbnails from img/ beside it, no script.
std::string report_html(const nlohmann::json& doc);

}  // namespace sb
