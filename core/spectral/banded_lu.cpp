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
  multipliers_.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(kl), 0.0);
  pivot_.assign(static_cast<std::size_t>(n), 0);
  row_end_.assign(static_cast<std::size_t>(n), 0);
}

void BandedLU::set_zero() { std::fill(band_.begin(), band_.end(), 0.0); }

bool BandedLU::factorize() {
  // Rows end at column i + ku until a pivot swap brings a longer row up; tracking that keeps
  // the cost at n·kl·ku when no pivoting is needed (the usual case here) and ≤ n·kl·(kl+ku) always.
  for (int i = 0; i < n_; ++i) row_end_[static_cast<std::size_t>(i)] = std::min(n_ - 1, i + ku_);
  for (int k = 0; k < n_; ++k) {
    const int last_row = std::min(n_ - 1, k + kl_);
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
    if (p != k) {
      const int swap_end = std::max(row_end_[static_cast<std::size_t>(k)], row_end_[static_cast<std::size_t>(p)]);
      for (int j = k; j <= swap_end; ++j) std::swap((*this)(k, j), (*this)(p, j));
      std::swap(row_end_[static_cast<std::size_t>(k)], row_end_[static_cast<std::size_t>(p)]);
    }
    const int last_col = row_end_[static_cast<std::size_t>(k)];
    const double inv = 1.0 / at(k, k);
    const double* pivot_row = &band_[static_cast<std::size_t>(k) * width_ + kl_];  // column k
    double* multipliers = &multipliers_[static_cast<std::size_t>(k) * static_cast<std::size_t>(kl_)];
    for (int r = k + 1; r <= last_row; ++r) {
      double* row = &band_[static_cast<std::size_t>(r) * width_ + (k - r + kl_)];  // column k of row r
      const double factor = row[0] * inv;
      row[0] = factor;
      multipliers[r - k - 1] = factor;
      if (factor == 0.0) continue;
      for (int j = 1; j <= last_col - k; ++j) row[j] -= factor * pivot_row[j];
      int& end = row_end_[static_cast<std::size_t>(r)];
      end = std::max(end, last_col);
    }
  }
  return true;
}

void BandedLU::solve_in_place(double* b) const {
  // Forward: the multipliers of column k are contiguous, so this loop vectorises.
  for (int k = 0; k < n_; ++k) {
    const int p = pivot_[static_cast<std::size_t>(k)];
    if (p != k) std::swap(b[k], b[p]);
    const double bk = b[k];
    if (bk == 0.0) continue;
    const int count = std::min(n_ - 1, k + kl_) - k;
    const double* multipliers = &multipliers_[static_cast<std::size_t>(k) * static_cast<std::size_t>(kl_)];
    double* target = b + k + 1;
    for (int r = 0; r < count; ++r) target[r] -= multipliers[r] * bk;
  }
  // Backward: row dot products with four fixed partial sums (a fixed order: results do not
  // depend on anything but the data).
  for (int k = n_ - 1; k >= 0; --k) {
    const int count = row_end_[static_cast<std::size_t>(k)] - k;
    const double* row = &band_[static_cast<std::size_t>(k) * width_ + kl_] + 1;
    const double* x = b + k + 1;
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    int j = 0;
    for (; j + 4 <= count; j += 4) {
      s0 += row[j] * x[j];
      s1 += row[j + 1] * x[j + 1];
      s2 += row[j + 2] * x[j + 2];
      s3 += row[j + 3] * x[j + 3];
    }
    for (; j < count; ++j) s0 += row[j] * x[j];
    b[k] = (b[k] - ((s0 + s1) + (s2 + s3))) / row[-1];
  }
}

}  // namespace kinsph::spectral
