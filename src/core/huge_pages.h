// Transparent huge pages for large arrays: a fresh array's first touch faults 4 KiB pages one by one, which for
// the 100+ MB of `hexref check` on a level-8 mesh (the mesh, its face table) cost a quarter of the run. Where the
// kernel leaves huge pages to madvise (Debian's default), asking for them makes those faults 2 MiB each.
// A hint only: without Linux or THP nothing changes, and no result depends on it.
#pragma once
#include <cstddef>
#include <vector>

namespace hexref {

void advise_huge_pages(const void* data, size_t bytes);  // the whole 2 MiB pages inside [data, data + bytes)

// v.resize(n) for an array not touched yet, its storage advised first (capacity for n, then the hint, then the
// value-initialisation that touches it).
template <class T>
void resize_huge(std::vector<T>& v, size_t n) {
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
  v.resize(n);
}

}  // namespace hexref
