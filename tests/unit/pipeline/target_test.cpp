// The target table is the one list of targets: the stages read its traits, and the places
// outside C++ that must list the targets too (the CMake function's default, the manifest
// schema's enum) are checked against it here, so adding a row without them fails.
#include "pipeline/target.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "core/fsutil.h"

namespace {

using namespace sb;
namespace fs = std::filesystem;

std::vector<std::string> table_names() {
  std::vector<std::string> names;
  for (Target t : all_targets()) names.push_back(target_info(t).name);
  return names;
}

std::string read_source(const char* path) {
  std::string error;
  auto text = read_file(fs::path(SB_SOURCE_DIR) / path, &error);
  EXPECT_TRUE(text) << error;
  return text.value_or("");
}

TEST(TargetTable, EveryTargetIsOneRowFoundByItsName) {
  for (Target t : all_targets()) {
    const TargetInfo& info = target_info(t);
    EXPECT_EQ(info.target, t) << info.name << ": the rows must follow the enum's order";
    EXPECT_EQ(target_from_name(info.name), t) << info.name;
  }
  EXPECT_FALSE(target_from_name("glsl450"));
  EXPECT_EQ(target_names_text(), "glsl120, glsl330, glsl100es or glsl300es");
}

TEST(TargetTable, CmakeFunctionDefaultsToEveryTarget) {
  std::string text = read_source("cmake/ShaderbakeFunctions.cmake");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(set\(SB_KNOWN_TARGETS ([^)]*)\))")))
      << "cmake/ShaderbakeFunctions.cmake lists the targets in set(SB_KNOWN_TARGETS ...)";
  std::istringstream in(m[1].str());
  std::vector<std::string> listed;
  for (std::string name; in >> name;) listed.push_back(name);
  EXPECT_EQ(listed, table_names());
  // The default and the check both use that list.
  EXPECT_NE(text.find("set(SB_TARGETS ${SB_KNOWN_TARGETS})"), std::string::npos);
  EXPECT_NE(text.find("IN_LIST SB_KNOWN_TARGETS"), std::string::npos);
}

TEST(TargetTable, ManifestSchemaEnumsTheTargets) {
  auto schema = nlohmann::json::parse(read_source("schema/manifest.schema.json"), nullptr, false);
  ASSERT_FALSE(schema.is_discarded());
  const auto& variant = schema["$defs"]["variant"]["properties"];
  EXPECT_EQ(variant["target"]["enum"].get<std::vector<std::string>>(), table_names());
  std::vector<std::string> apis = variant["host"]["properties"]["api"]["enum"];
  for (Target t : all_targets()) {
    EXPECT_NE(std::find(apis.begin(), apis.end(), target_info(t).api), apis.end())
        << target_info(t).name << ": host.api " << target_info(t).api << " is not in the schema";
  }
}

}  // namespace
