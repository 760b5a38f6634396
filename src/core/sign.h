// Sign: the result of every exact predicate. A tri-state, never a bool, because "on" is possible.
#pragma once
#include <cstdint>

namespace hexref {

enum class Sign : int8_t { Negative = -1, Zero = 0, Positive = 1 };

constexpr Sign operator-(Sign s) { return static_cast<Sign>(-static_cast<int8_t>(s)); }
constexpr Sign sign_of_int(int v) { return v < 0 ? Sign::Negative : (v > 0 ? Sign::Positive : Sign::Zero); }
constexpr Sign operator*(Sign a, Sign b) {
  return static_cast<Sign>(static_cast<int8_t>(a) * static_cast<int8_t>(b));
}

}  // namespace hexref
