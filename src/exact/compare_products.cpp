#include "exact/compare_products.h"

#include <gmpxx.h>

#include <cmath>

namespace hexref::exact {

Sign compare_abs_products(double a, double b, double c, double d) {
  const double p = std::fabs(a * b), q = std::fabs(c * d);
  // Each product carries at most half an ulp of relative error; a gap above 4 ulps is certain.
  const double gap = std::fabs(p - q), scale = std::fmax(p, q) * 0x1p-50;
  if (gap > scale && std::isfinite(gap) && scale > 0x1p-900) return p > q ? Sign::Positive : Sign::Negative;
  const mpq_class ep = abs(mpq_class(a) * mpq_class(b)), eq = abs(mpq_class(c) * mpq_class(d));
  return sign_of_int(cmp(ep, eq));
}

}  // namespace hexref::exact
