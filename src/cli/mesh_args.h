// The arguments of `hexref mesh`: its option table, the checks of its outputs before any work, and the options of
// the run (pipeline/mesh_run.h) as the user chose them.
#pragma once
#include <vector>

#include "cli/args.h"
#include "io/hex_mesh_io.h"
#include "pipeline/mesh_run.h"

namespace hexref::cli {

const std::vector<OptionSpec>& mesh_option_specs();

// -o (required), --report, --picture: their formats and folders, none named twice; returns the .msh version.
HexWriteOptions checked_outputs(const Args& args);

// Every option of the run, parsed and range-checked (check_mesh_options). Not --domain and --margin (read after the
// input, as before) and nothing with side effects (the time limit is armed and the threads capped by cmd_mesh).
MeshRunOptions mesh_run_options(const Args& args);

}  // namespace hexref::cli
