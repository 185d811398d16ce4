// DESIGN.md's dependency direction: app -> sim -> controllers, app -> render -> recording.
// Only sim/ may include Box2D; controllers/ and render/ never do.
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

const std::regex kBox2dInclude(R"(#\s*include\s*[<"]box2d)");
// render/ may read sim/recording.hpp (plain data) and sim/errors.hpp (header-only error types,
// so render's failures map to the app's exit codes) and nothing else of sim/.
const std::regex kSimIncludeOtherThanData(R"(#\s*include\s*"sim/(?!(recording|errors)\.hpp"))");

}  // namespace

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

TEST(Layering, TheCheckSeesAnInclude) {
  // Guards the guard: the pattern must match what sim/ really writes.
  EXPECT_TRUE(std::regex_search(std::string("#include <box2d/box2d.h>"), kBox2dInclude));
  EXPECT_TRUE(
      std::regex_search(std::string("#include \"sim/scenario.hpp\""), kSimIncludeOtherThanData));
  EXPECT_TRUE(std::regex_search(std::string("#include \"sim/recording_extras.hpp\""),
                                kSimIncludeOtherThanData));
  EXPECT_FALSE(
      std::regex_search(std::string("#include \"sim/recording.hpp\""), kSimIncludeOtherThanData));
  EXPECT_FALSE(
      std::regex_search(std::string("#include \"sim/errors.hpp\""), kSimIncludeOtherThanData));
}
