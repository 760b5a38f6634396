// The paper's UNC CT head (../shared/data/volumes/cthead, 256x256x113 big-endian int16) on the paper's grid
// (in-plane pairs averaged: 128x128x113 at 2 mm), skin and skull: valid nested surfaces enclosing the volumes
// the data README measured with VTK. Skips without the shared data. Meshing it is tools/bench (too slow here).
#include <gtest/gtest.h>

#include "pipeline/pipeline_support.h"

namespace hexref::testing {
namespace {

namespace fs = std::filesystem;

TEST(LevelSetMesh, SharedCtheadOnThePapersGridGivesNestedSkinAndSkull) {
  const fs::path mhd = source_dir().parent_path() / "shared" / "data" / "volumes" / "cthead" / "CThead.mhd";
  if (!fs::exists(mhd)) GTEST_SKIP() << "no shared volumes";
  // mc33 (cheaper than tetrahedra; these two surfaces do not cross on this grid).
  const CommandResult r = run_hexref({"info", "--volume", mhd.string(), "--downsample", "2,2,1", "--iso", "699.5",
                                      "--iso", "1399.5", "--keep-largest", "--contour", "mc33", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["level_set"]["dims"], nlohmann::json({128, 128, 113}));
  const auto& skin = j["level_set"]["surfaces"][0];
  const auto& skull = j["level_set"]["surfaces"][1];
  // The README (VTK marching cubes, full grid, largest region): head 3.76 L, skull 0.75 L (mm^3). Read with the
  // wrong byte order the data are noise, and averaging that gives nothing like these.
  EXPECT_NEAR(skin["kept"]["volume"].get<double>(), 3.76e6, 0.08e6);
  EXPECT_NEAR(skull["kept"]["volume"].get<double>(), 0.75e6, 0.04e6);
  // Real CT: extra components (the CT table, noise shells) and handles.
  for (const auto* s : {&skin, &skull}) {
    EXPECT_GT((*s)["extracted"]["components"].get<int>(), 1);
    EXPECT_EQ((*s)["kept"]["components"].get<int>(), 1);
    EXPECT_GT((*s)["kept"]["genus"].get<int>(), 0);
  }
  ASSERT_EQ(j["objects"].size(), 2u);
  EXPECT_EQ(j["objects"][0]["nesting_depth"], 0);
  EXPECT_EQ(j["objects"][1]["nesting_depth"], 1);  // the skull inside the skin
}

}  // namespace
}  // namespace hexref::testing
