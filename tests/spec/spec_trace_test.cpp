// Spec traceability: every row of spec/README.md's step table whose status is "done" names at least one test
// (`Suite.Name`, `Suite.*` or a glob such as `IoSurface*`), and every test it names exists in the build (the
// names `ctest -N` lists: every gtest of every unit, property and golden executable, as gtest_discover_tests
// registered them; value-parameterized tests match with their instance prefix and parameter suffix).
#include <gtest/gtest.h>
#include <fnmatch.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "support/test_support.h"

namespace hexref {
namespace {

std::vector<std::string> registered_tests() {
  const std::string cmd = std::string("'") + HEXREF_CTEST + "' --test-dir '" + HEXREF_BUILD_DIR + "' -N 2>/dev/null";
  std::vector<std::string> names;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return names;
  char line[4096];
  const std::regex re(R"(^\s*Test\s+#\d+:\s+(\S+))");
  while (std::fgets(line, sizeof line, p)) {
    std::cmatch m;
    if (std::regex_search(line, m, re)) names.push_back(m[1]);
  }
  ::pclose(p);
  return names;
}

bool exists(const std::string& pattern, const std::vector<std::string>& names) {
  for (const auto& n : names)
    for (const std::string& pat : {pattern, "*/" + pattern, pattern + "/*", "*/" + pattern + "/*"})
      if (::fnmatch(pat.c_str(), n.c_str(), 0) == 0) return true;
  return false;
}

struct Row {
  std::string step, status, tests;
};

std::vector<Row> step_rows() {
  std::ifstream in(testing::source_dir() / "spec" / "README.md");
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| S", 0) != 0) continue;
    std::vector<std::string> cols;
    std::stringstream ss(line.substr(1));
    for (std::string c; std::getline(ss, c, '|');) cols.push_back(c);
    if (cols.size() < 5) continue;
    auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(' '));
      s.erase(s.find_last_not_of(' ') + 1);
      return s;
    };
    rows.push_back({trim(cols[0]), trim(cols[2]), cols[4]});
  }
  return rows;
}

TEST(SpecTrace, EveryDoneStepNamesExistingTests) {
  const auto names = registered_tests();
  ASSERT_GT(names.size(), 50u) << "ctest -N listed too few tests: is the whole build done?";
  const auto rows = step_rows();
  ASSERT_GT(rows.size(), 30u) << "spec/README.md step table not found";
  const std::regex token("`([^`]+)`");
  int done = 0;
  for (const Row& r : rows) {
    if (r.status.rfind("done", 0) != 0) continue;
    ++done;
    int named = 0;
    for (std::sregex_iterator it(r.tests.begin(), r.tests.end(), token), end; it != end; ++it) {
      const std::string t = (*it)[1];
      ++named;
      EXPECT_TRUE(exists(t, names)) << r.step << " names test `" << t << "`, which no test executable has";
    }
    EXPECT_GT(named, 0) << r.step << " is done but names no test";
  }
  EXPECT_GT(done, 10);
}

TEST(SpecTrace, AMissingTestIsNoticed) {
  const std::vector<std::string> names = {"Orient.Flips", "Cases/Golden.MatchesExpected/torus"};
  EXPECT_TRUE(exists("Orient.*", names));
  EXPECT_TRUE(exists("Golden.MatchesExpected", names));
  EXPECT_FALSE(exists("Orient.Nothing", names));
  EXPECT_FALSE(exists("Pipeline.*", names));
}

}  // namespace
}  // namespace hexref
