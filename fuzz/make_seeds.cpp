// hexref_fuzz_seeds OUTDIR: the seed corpora of every fuzz target (fuzz/seeds.h), for tools/fuzz.
#include <cstdio>
#include <exception>

#include "fuzz/seeds.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: hexref_fuzz_seeds OUTDIR\n");
    return 2;
  }
  try {
    hexref::fuzz::make_seeds(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hexref_fuzz_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
