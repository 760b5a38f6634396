#include "smooth/steepest_ascent.h"

#include <algorithm>
#include <cmath>

namespace hexref {

namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

// The affine combination (weights summing to 1) of the vectors `set` nearest the origin: the solution of
// [G 1; 1^T 0] [a; mu] = [0; 1] with G their Gram matrix (Gaussian elimination, partial pivoting). False when the
// system is singular (the vectors affinely dependent).
bool affine_nearest(const std::vector<std::vector<double>>& gram, const std::vector<size_t>& set,
                    std::vector<double>& weights) {
  const size_t n = set.size(), m = n + 1;
  std::vector<std::vector<double>> a(m, std::vector<double>(m + 1, 0.0));
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) a[i][j] = gram[set[i]][set[j]];
    a[i][n] = 1;
    a[n][i] = 1;
  }
  a[n][m] = 1;
  double scale = 0;
  for (size_t i = 0; i < n; ++i) scale = std::max(scale, std::abs(a[i][i]));
  for (size_t c = 0; c < m; ++c) {
    size_t pivot = c;
    for (size_t r = c + 1; r < m; ++r)
      if (std::abs(a[r][c]) > std::abs(a[pivot][c])) pivot = r;
    if (!(std::abs(a[pivot][c]) > 1e-14 * std::max(scale, 1.0))) return false;
    std::swap(a[c], a[pivot]);
    for (size_t r = 0; r < m; ++r) {
      if (r == c) continue;
      const double f = a[r][c] / a[c][c];
      for (size_t k = c; k <= m; ++k) a[r][k] -= f * a[c][k];
    }
  }
  weights.resize(n);
  for (size_t i = 0; i < n; ++i) weights[i] = a[i][m] / a[i][i];
  return true;
}

}  // namespace

// Wolfe's minimum-norm-point algorithm (1976): a corral `set` with positive weights; add the vector most opposed
// to the current point, then walk towards the corral's affine nearest point, dropping vectors whose weight
// reaches zero, until the affine nearest point has positive weights.
std::vector<double> shortest_in_hull(const std::vector<std::vector<double>>& g) {
  if (g.empty()) return {};
  const size_t k = g.size(), dim = g[0].size();
  std::vector<std::vector<double>> gram(k, std::vector<double>(k));
  double largest = 0;
  for (size_t i = 0; i < k; ++i)
    for (size_t j = 0; j <= i; ++j) gram[i][j] = gram[j][i] = dot(g[i], g[j]), largest = std::max(largest, gram[i][i]);
  const double tolerance = 1e-12 * std::max(largest, 1e-300);
  size_t first = 0;
  for (size_t i = 1; i < k; ++i)
    if (gram[i][i] < gram[first][first]) first = i;
  std::vector<size_t> set = {first};
  std::vector<double> lambda = {1};
  auto point_dot = [&](size_t j) {  // x . g_j with x = sum lambda_i g_i
    double s = 0;
    for (size_t i = 0; i < set.size(); ++i) s += lambda[i] * gram[set[i]][j];
    return s;
  };
  for (size_t major = 0; major < 4 * k + 10; ++major) {
    double xx = 0;
    for (size_t i = 0; i < set.size(); ++i) xx += lambda[i] * point_dot(set[i]);
    size_t j = 0;
    double lowest = INFINITY;
    for (size_t i = 0; i < k; ++i) {
      const double s = point_dot(i);
      if (s < lowest) lowest = s, j = i;
    }
    if (xx - lowest <= tolerance || std::find(set.begin(), set.end(), j) != set.end()) break;
    set.push_back(j);
    lambda.push_back(0);
    for (size_t minor = 0; minor < k + 2; ++minor) {
      std::vector<double> alpha;
      if (!affine_nearest(gram, set, alpha)) break;
      if (std::all_of(alpha.begin(), alpha.end(), [](double a) { return a > 1e-15; })) {
        lambda = alpha;
        break;
      }
      double theta = 1;
      for (size_t i = 0; i < set.size(); ++i)
        if (alpha[i] <= 1e-15) theta = std::min(theta, lambda[i] / (lambda[i] - alpha[i]));
      std::vector<size_t> kept_set;
      std::vector<double> kept_lambda;
      for (size_t i = 0; i < set.size(); ++i) {
        const double l = lambda[i] + theta * (alpha[i] - lambda[i]);
        if (l > 1e-15) kept_set.push_back(set[i]), kept_lambda.push_back(l);
      }
      double sum = 0;
      for (double l : kept_lambda) sum += l;
      for (double& l : kept_lambda) l /= sum;
      set = kept_set;
      lambda = kept_lambda;
    }
  }
  std::vector<double> x(dim, 0.0);
  for (size_t i = 0; i < set.size(); ++i)
    for (size_t c = 0; c < dim; ++c) x[c] += lambda[i] * g[set[i]][c];
  return x;
}

}  // namespace hexref
