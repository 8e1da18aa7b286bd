#include "core/spectral/banded_lu.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/errors.hpp"

namespace kinsph::spectral {

BandedLU::BandedLU(int n, int kl, int ku) : n_(n), kl_(kl), ku_(ku) {
  if (n < 1) throw_invalid("n", n, "an integer >= 1");
  if (kl < 0 || kl >= std::max(n, 1)) throw_invalid("kl", kl, "0 <= kl < n");
  if (ku < 0 || ku >= std::max(n, 1)) throw_invalid("ku", ku, "0 <= ku < n");
  width_ = static_cast<std::size_t>(2 * kl + ku + 1);
  band_.assign(static_cast<std::size_t>(n) * width_, 0.0);
  pivot_.assign(static_cast<std::size_t>(n), 0);
}

void BandedLU::set_zero() { std::fill(band_.begin(), band_.end(), 0.0); }

bool BandedLU::factorize() {
  const int fill = kl_ + ku_;
  for (int k = 0; k < n_; ++k) {
    const int last_row = std::min(n_ - 1, k + kl_);
    const int last_col = std::min(n_ - 1, k + fill);
    int p = k;
    double best = std::abs(at(k, k));
    for (int r = k + 1; r <= last_row; ++r) {
      const double v = std::abs(at(r, k));
      if (v > best) {
        best = v;
        p = r;
      }
    }
    pivot_[static_cast<std::size_t>(k)] = p;
    if (best == 0.0) return false;
    if (p != k)
      for (int j = k; j <= last_col; ++j) std::swap((*this)(k, j), (*this)(p, j));
    const double inv = 1.0 / at(k, k);
    const double* pivot_row = &band_[static_cast<std::size_t>(k) * width_ + kl_];  // column k
    for (int r = k + 1; r <= last_row; ++r) {
      double* row = &band_[static_cast<std::size_t>(r) * width_ + (k - r + kl_)];  // column k of row r
      const double factor = row[0] * inv;
      row[0] = factor;
      if (factor == 0.0) continue;
      for (int j = 1; j <= last_col - k; ++j) row[j] -= factor * pivot_row[j];
    }
  }
  return true;
}

void BandedLU::solve_in_place(double* b) const {
  for (int k = 0; k < n_; ++k) {
    const int p = pivot_[static_cast<std::size_t>(k)];
    if (p != k) std::swap(b[k], b[p]);
    const double bk = b[k];
    if (bk == 0.0) continue;
    const int last_row = std::min(n_ - 1, k + kl_);
    for (int r = k + 1; r <= last_row; ++r) b[r] -= at(r, k) * bk;
  }
  const int fill = kl_ + ku_;
  for (int k = n_ - 1; k >= 0; --k) {
    const int last_col = std::min(n_ - 1, k + fill);
    const double* row = &band_[static_cast<std::size_t>(k) * width_ + kl_];
    double sum = b[k];
    for (int j = 1; j <= last_col - k; ++j) sum -= row[j] * b[k + j];
    b[k] = sum / row[0];
  }
}

}  // namespace kinsph::spectral
