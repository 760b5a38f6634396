// FlatMap: an open-addressing hash map (linear probing, power-of-two capacity, load <= 1/2) for the
// builders' many small-key lookups, in place of node-based std::unordered_map (one allocation per entry,
// about 3x the memory). Insert-only; there is no iteration, so nothing can depend on the table's layout.
// One key value, given at construction, marks empty slots and must never be inserted.
// Arithmetic: none (integer hashing).
#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace hexref {

// splitmix64's finaliser: a cheap full-avalanche mix.
inline uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

template <class Key, class Value, class Hash>
class FlatMap {
 public:
  explicit FlatMap(Key empty) : empty_(empty) {}

  size_t size() const { return size_; }
  void clear() {
    slots_.clear();
    size_ = 0;
    mask_ = 0;
  }
  void reserve(size_t n) {
    size_t cap = 16;
    while (cap < 2 * n) cap *= 2;
    if (cap > slots_.size()) rehash(cap);
  }
  // The value of `key`, inserting `value` when absent; second is true when inserted.
  std::pair<Value*, bool> try_emplace(const Key& key, const Value& value) {
    if (2 * (size_ + 1) > slots_.size()) rehash(slots_.empty() ? 16 : 2 * slots_.size());
    for (size_t i = Hash{}(key) & mask_;; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.key == key) return {&s.value, false};
      if (s.key == empty_) {
        s.key = key;
        s.value = value;
        ++size_;
        return {&s.value, true};
      }
    }
  }
  const Value* find(const Key& key) const {
    if (slots_.empty()) return nullptr;
    for (size_t i = Hash{}(key) & mask_;; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.key == key) return &s.value;
      if (s.key == empty_) return nullptr;
    }
  }
  Value* find(const Key& key) { return const_cast<Value*>(std::as_const(*this).find(key)); }
  Value& operator[](const Key& key) { return *try_emplace(key, Value{}).first; }

 private:
  struct Slot {
    Key key;
    Value value;
  };
  void rehash(size_t cap) {
    std::vector<Slot> old(cap, Slot{empty_, Value{}});
    old.swap(slots_);
    mask_ = cap - 1;
    for (const Slot& s : old)
      if (!(s.key == empty_))
        for (size_t i = Hash{}(s.key) & mask_;; i = (i + 1) & mask_)
          if (slots_[i].key == empty_) {
            slots_[i] = s;
            break;
          }
  }
  Key empty_;
  std::vector<Slot> slots_;
  size_t size_ = 0;
  size_t mask_ = 0;
};

struct Hash64 {
  size_t operator()(uint64_t k) const { return mix64(k); }
};
struct HashPair64 {
  size_t operator()(const std::pair<uint64_t, uint64_t>& k) const { return mix64(k.first ^ mix64(k.second)); }
};

}  // namespace hexref
