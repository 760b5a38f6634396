// End-to-end runs of `hexref mesh` on real files: the run, its report and its outputs.
#pragma once
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace hexref::testing {

struct MeshRun {
  CommandResult result;
  nlohmann::json report;  // empty when the run wrote none
};

// hexref mesh <inputs> -o <out> --report <out>.json --quiet <extra>
inline MeshRun mesh_run(const std::vector<std::string>& inputs, const std::filesystem::path& out,
                        const std::vector<std::string>& extra) {
  const std::filesystem::path report = out.string() + ".json";
  std::vector<std::string> args = {"mesh"};
  args.insert(args.end(), inputs.begin(), inputs.end());
  for (const std::string& a : {std::string("-o"), out.string(), std::string("--report"), report.string(), std::string("--quiet")})
    args.push_back(a);
  args.insert(args.end(), extra.begin(), extra.end());
  MeshRun run{run_hexref(args), {}};
  if (std::filesystem::exists(report)) {
    try {
      run.report = nlohmann::json::parse(read_text(report));
    } catch (const std::exception& e) {
      ADD_FAILURE() << "report is not JSON: " << e.what();
    }
  }
  return run;
}

// Writes a bundled example with `hexref example`.
inline std::filesystem::path example_file(const std::filesystem::path& dir, const std::string& name) {
  const std::filesystem::path f = dir / (name + ".off");
  const CommandResult r = run_hexref({"example", name, "-o", f.string()});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return f;
}

// Every invariant of spec/invariants.md is in the report (`--check full`), holds, and checked something
// (I-HANG has nothing to check without hanging nodes).
inline void expect_all_invariants_ok(const nlohmann::json& report) {
  ASSERT_TRUE(report.contains("invariants"));
  std::set<std::string> ids;
  for (const auto& inv : report["invariants"]) {
    const std::string id = inv["id"].get<std::string>();
    ids.insert(id);
    EXPECT_TRUE(inv["ok"].get<bool>()) << inv.dump(2);
    if (id != "I-HANG" || report["mesh"]["hanging_nodes"].get<int64_t>() > 0)
      EXPECT_GT(inv["checked"].get<int64_t>(), 0) << id;
  }
  EXPECT_EQ(ids, (std::set<std::string>{"I-HEX8", "I-JAC", "I-LAB", "I-VOL", "I-HANG", "I-IFACE", "I-DUP", "I-UNREF",
                                        "I-CONF"}));
}

}  // namespace hexref::testing
