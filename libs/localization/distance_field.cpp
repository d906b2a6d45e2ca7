#include "localization/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cairn::localization {
namespace {

// The lower envelope of parabolas: out[q] = min_p (q - p)^2 + f[p], for one row or column.
void transform1d(const std::vector<double>& f, std::vector<double>* out, std::vector<int>* v, std::vector<double>* z) {
  const int n = static_cast<int>(f.size());
  const double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  (*v)[0] = 0;
  (*z)[0] = -inf;
  (*z)[1] = inf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == inf) continue;
    while (true) {
      const int p = (*v)[k];
      if (f[p] == inf) {
        // Nothing finite on the envelope yet: q replaces it.
        (*v)[k] = q;
        break;
      }
      const double s = ((f[q] + q * q) - (f[p] + p * p)) / (2.0 * (q - p));
      if (s <= (*z)[k]) {
        if (k == 0) {
          (*v)[0] = q;
          break;
        }
        --k;
        continue;
      }
      ++k;
      (*v)[k] = q;
      (*z)[k] = s;
      break;
    }
    (*z)[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while ((*z)[k + 1] < q) ++k;
    const int p = (*v)[k];
    (*out)[q] = f[p] == inf ? inf : (q - p) * static_cast<double>(q - p) + f[p];
  }
}

}  // namespace

DistanceField::DistanceField(const LocalizationMap& map, double max_distance_m)
    : width_(map.width), height_(map.height), max_distance_m_(max_distance_m) {
  const double inf = std::numeric_limits<double>::infinity();
  const size_t n = static_cast<size_t>(width_) * static_cast<size_t>(height_);
  std::vector<double> squared(n, inf);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      if (map.occupied(x, y)) squared[static_cast<size_t>(y) * width_ + x] = 0.0;
    }
  }
  const int longest = std::max(width_, height_);
  std::vector<double> f, out;
  std::vector<int> v(static_cast<size_t>(longest) + 1);
  std::vector<double> z(static_cast<size_t>(longest) + 2);
  f.resize(static_cast<size_t>(height_));
  out.resize(static_cast<size_t>(height_));
  for (int x = 0; x < width_; ++x) {
    for (int y = 0; y < height_; ++y) f[y] = squared[static_cast<size_t>(y) * width_ + x];
    transform1d(f, &out, &v, &z);
    for (int y = 0; y < height_; ++y) squared[static_cast<size_t>(y) * width_ + x] = out[y];
  }
  f.resize(static_cast<size_t>(width_));
  out.resize(static_cast<size_t>(width_));
  for (int y = 0; y < height_; ++y) {
    std::copy_n(squared.begin() + static_cast<long>(y) * width_, width_, f.begin());
    transform1d(f, &out, &v, &z);
    std::copy(out.begin(), out.end(), squared.begin() + static_cast<long>(y) * width_);
  }
  distances_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double d = std::sqrt(squared[i]) * map.resolution_m;
    distances_[i] = static_cast<float>(std::min(d, max_distance_m_));
  }
}

}  // namespace cairn::localization
