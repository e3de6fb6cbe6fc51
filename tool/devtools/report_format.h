// Reading and formatting results.json, for the report's conclusions and its writers.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace sb {

std::string fmt(double v, int digits = 1);
// "12.3 [11.9–13.0]" from a samples object; "–" when absent.
std::string fmt_ms(const nlohmann::json& samples);
// "×0.42" from j[key]; "–" when absent.
std::string fmt_ratio(const nlohmann::json& j, const char* key);
// "58.2 dB" or "identical" from an image difference; "–" when absent.
std::string fmt_psnr(const nlohmann::json& diff);
// "RMSE 0.123, PSNR 58.2 dB, max 3, >1/255 0.01%"; "–" when absent.
std::string fmt_diff(const nlohmann::json& diff);

const nlohmann::json* find_program(const nlohmann::json& doc, const std::string& id);
// The configuration of a program at the scene's headline point (the first one of its grid).
const nlohmann::json* headline_config(const nlohmann::json& doc, const std::string& program);
// The scenes of the programs, in their order.
std::vector<std::string> scene_names(const nlohmann::json& doc);

}  // namespace sb
