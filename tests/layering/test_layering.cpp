// The dependency direction of the layers (cmake/SwarmboxLayers.cmake): each folder includes only
// its own layer and the layers its CMakeLists.txt names, and third-party headers stay in their one
// folder (Box2D in sim/physics/box2d, yaml-cpp in sim/scenario, GL and stb in render, CLI11 in
// app). The build runs cmake/check_layers.cmake; these tests run it too, and check the check.
#include <unistd.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace {

std::vector<std::string> files_including(const std::string& folder, const std::regex& pattern) {
  std::vector<std::string> hits;
  for (const auto& entry :
       fs::recursive_directory_iterator(fs::path(SWARMBOX_SOURCE_DIR) / folder)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line))
      if (std::regex_search(line, pattern)) hits.push_back(entry.path().string() + ": " + line);
  }
  return hits;
}

struct CheckResult {
  int status = 0;
  std::string output;
};

/// Runs cmake/check_layers.cmake over `source_dir` with the build's layer table.
CheckResult check_layers(const fs::path& source_dir) {
  const std::string command =
      "cmake -DTABLE=" SWARMBOX_BINARY_DIR "/layers.txt -DSOURCE_DIR=" + source_dir.string() +
      " -P " SWARMBOX_SOURCE_DIR "/cmake/check_layers.cmake 2>&1";
  CheckResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) result.output += buffer;
  result.status = pclose(pipe);
  return result;
}

/// A scratch source tree holding one file, named by the process (ctest runs each test in a
/// process of its own, two at a time: an unseeded std::rand() gave every process the same name,
/// so one test could remove the tree another was checking).
fs::path tree_with(const std::string& file, const std::string& text) {
  const fs::path root =
      fs::temp_directory_path() / ("swarmbox-layering-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories((root / file).parent_path());
  std::ofstream(root / file) << text;
  return root;
}

const std::regex kBox2dInclude(R"(#\s*include\s*[<"]box2d)");
// render/ may read sim/recording/ (plain data) and sim/base/ (errors, text) and nothing else of
// sim/.
const std::regex kSimIncludeOtherThanData(R"(#\s*include\s*"sim/(?!(recording|base)/))");

}  // namespace

TEST(Layering, TheTreeKeepsItsLayers) {
  const CheckResult result = check_layers(SWARMBOX_SOURCE_DIR);
  EXPECT_EQ(result.status, 0) << result.output;
}

TEST(Layering, TheCheckRefusesAnIncludeOfALayerNotNamed) {
  // sweep/ uses run/, which uses physics/; sweep may not reach physics itself.
  const fs::path root =
      tree_with("sim/sweep/sneaky.cpp", "#include \"sim/physics/backend.hpp\"\nint x;\n");
  const CheckResult result = check_layers(root);
  EXPECT_NE(result.status, 0);
  EXPECT_NE(result.output.find("sim/sweep/sneaky.cpp: includes sim/physics/backend.hpp"),
            std::string::npos)
      << result.output;
  fs::remove_all(root);
}

TEST(Layering, TheCheckRefusesAnUpwardInclude) {
  const fs::path root = tree_with("sim/geometry/up.hpp", "#include \"sim/run/simulation.hpp\"\n");
  const CheckResult result = check_layers(root);
  EXPECT_NE(result.status, 0);
  EXPECT_NE(result.output.find("sim/geometry/up.hpp"), std::string::npos) << result.output;
  fs::remove_all(root);
}

TEST(Layering, TheCheckRefusesBox2dOutsideItsFolder) {
  const fs::path root = tree_with("sim/run/physics_leak.cpp", "#include <box2d/box2d.h>\n");
  const CheckResult result = check_layers(root);
  EXPECT_NE(result.status, 0);
  EXPECT_NE(result.output.find("only sim/physics/box2d/ may use"), std::string::npos)
      << result.output;
  fs::remove_all(root);
}

TEST(Layering, TheCheckAcceptsAnAllowedInclude) {
  const fs::path root =
      tree_with("sim/physics/box2d/ok.cpp",
                "#include <box2d/box2d.h>\n#include \"sim/scenario/scenario.hpp\"\n");
  const CheckResult result = check_layers(root);
  EXPECT_EQ(result.status, 0) << result.output;
  fs::remove_all(root);
}

TEST(Layering, ControllersNeverIncludeBox2d) {
  EXPECT_EQ(files_including("controllers", kBox2dInclude), std::vector<std::string>{});
}

TEST(Layering, RenderNeverIncludesBox2d) {
  EXPECT_EQ(files_including("render", kBox2dInclude), std::vector<std::string>{});
}

TEST(Layering, ControllersNeverIncludeSimOrRender) {
  const std::regex upward(R"(#\s*include\s*"(sim|render|app)/)");
  EXPECT_EQ(files_including("controllers", upward), std::vector<std::string>{});
}

TEST(Layering, RenderNeverIncludesThePhysicsSide) {
  EXPECT_EQ(files_including("render", kSimIncludeOtherThanData), std::vector<std::string>{});
}

TEST(Layering, TheRegexSeesAnInclude) {
  // Guards the guard: the pattern must match what sim/ really writes.
  EXPECT_TRUE(std::regex_search(std::string("#include <box2d/box2d.h>"), kBox2dInclude));
  EXPECT_TRUE(std::regex_search(std::string("#include \"sim/scenario/scenario.hpp\""),
                                kSimIncludeOtherThanData));
  EXPECT_TRUE(std::regex_search(std::string("#include \"sim/recordings/x.hpp\""),
                                kSimIncludeOtherThanData));
  EXPECT_FALSE(std::regex_search(std::string("#include \"sim/recording/recording.hpp\""),
                                 kSimIncludeOtherThanData));
  EXPECT_FALSE(
      std::regex_search(std::string("#include \"sim/base/errors.hpp\""), kSimIncludeOtherThanData));
}
