// Symbol visibility of the public API: libhexref.so is built with hidden visibility, so that only what these
// headers mark HEXREF_API is exported (CGAL, GMP, TBB and hexref's internals stay inside it). Marked the same way on
// both sides, so that a consumer built with -fvisibility=hidden (a pybind11 module) still binds to the library's.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define HEXREF_API __attribute__((visibility("default")))
#else
#define HEXREF_API
#endif
