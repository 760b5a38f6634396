// Overrides TetGen 1.5's inline terminatetetgen(): its own version throws after freeing its pools, and the
// tetgenmesh destructor frees them again while unwinding (a segfault). libtet.so calls it through the PLT, so
// this definition in the executable wins. It only ever runs in the child process of tetrahedralize_domain,
// which it ends with exit status kTetgenExitBase + TetGen's code. This file must not include tetgen.h.
#include <unistd.h>

#include "tet2hex/tetgen_exit.h"

class tetgenmesh;

// Default visibility: the stage libraries are built hidden (src/CMakeLists.txt), and a hidden definition would not
// interpose libtet.so's.
__attribute__((visibility("default"))) void terminatetetgen(tetgenmesh*, int code) { _exit(hexref::kTetgenExitBase + (code & 63)); }

namespace hexref {
int tetgen_exit_base() { return kTetgenExitBase; }
}  // namespace hexref
