// One libFuzzer binary per line of targets.def: HEXREF_FUZZ_NAME (set by CMake) selects the line.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/drivers.h"

#define HEXREF_STR2(x) #x
#define HEXREF_STR(x) HEXREF_STR2(x)

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace hexref::fuzz;
  constexpr std::string_view target = HEXREF_STR(HEXREF_FUZZ_NAME);
#define HEXREF_FUZZ_TARGET(name, driver, argument) \
  if (target == #name) return driver(data, size, argument);
#include "fuzz/targets.def"
#undef HEXREF_FUZZ_TARGET
  return 0;
}
