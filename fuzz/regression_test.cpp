// Replays, through the fuzz drivers (fuzz/drivers.h), every committed regression input fuzz/regressions/<target>/*
// (minimised inputs of crashes and hangs the fuzzers found) and the generated seed corpus of every target, in the
// default build (no libFuzzer needed). A crash, a sanitizer report or an exception other than hexref::Error fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "fuzz/drivers.h"
#include "fuzz/seeds.h"
#include "support/test_support.h"

namespace hexref::fuzz {
namespace {

namespace fs = std::filesystem;

struct Target {
  std::function<int(const uint8_t*, size_t)> run;
};

std::map<std::string, Target> targets() {
  std::map<std::string, Target> t;
#define HEXREF_FUZZ_TARGET(name, driver, argument) \
  t[#name] = {[](const uint8_t* d, size_t n) { return driver(d, n, argument); }};
#include "fuzz/targets.def"
#undef HEXREF_FUZZ_TARGET
  return t;
}

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

void replay(const Target& target, const fs::path& file) {
  const std::string bytes = hexref::testing::read_text(file);
  SCOPED_TRACE(file.string());
  EXPECT_EQ(target.run(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
}

TEST(FuzzRegressions, EveryCommittedInputIsHandled) {
  const fs::path root = hexref::testing::source_dir() / "fuzz" / "regressions";
  const auto all = targets();
  for (const auto& e : fs::directory_iterator(root)) {
    if (!e.is_directory()) continue;
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(all.count(name)) << "fuzz/regressions/" << name << " names no target of fuzz/targets.def";
    for (const fs::path& f : files_in(e.path())) replay(all.at(name), f);
  }
}

TEST(FuzzSeeds, EveryTargetHasSeedsAndHandlesThem) {
  const fs::path dir = hexref::testing::scratch_dir("fuzz_seeds");
  make_seeds(dir);
  for (const auto& [name, target] : targets()) {
    const auto seeds = files_in(dir / name);
    EXPECT_GE(seeds.size(), 2u) << "target " << name << " has no seed corpus";
    for (const fs::path& f : seeds) replay(target, f);
  }
}

}  // namespace
}  // namespace hexref::fuzz
