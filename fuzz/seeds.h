// Seed corpora for the fuzz targets: OUTDIR/<target>/ for every target of fuzz/targets.def, generated from the
// bundled example generators at small sizes (the goldens' shapes) through hexref's own writers, plus a few
// hand-written variants the writers do not produce (ascii STL, binary PLY, OBJ polygons). Nothing binary is
// committed: the corpora are made at fuzz or test time.
#pragma once
#include <filesystem>

namespace hexref::fuzz {

void make_seeds(const std::filesystem::path& out);

}  // namespace hexref::fuzz
