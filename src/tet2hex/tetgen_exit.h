// The exit status of the TetGen child process when TetGen reports an error: kTetgenExitBase + TetGen's code
// (1 out of memory, 2 internal error, 3 self-intersection, 4 small feature, 5 close facets, 10 input error).
#pragma once

namespace hexref {
inline constexpr int kTetgenExitBase = 64;
// Referencing this pulls tetgen_exit.o (and with it the terminatetetgen override) out of the static library.
int tetgen_exit_base();
}  // namespace hexref
