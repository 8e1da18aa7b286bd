// The locality order of arbitrary points (search/locality_order.hpp): a permutation, the same
// key for u and −u, and consecutive points near each other.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "kinsph/search/locality_order.hpp"

using namespace kinsph;

namespace {

std::vector<Eigen::Vector3d> random_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  std::vector<Eigen::Vector3d> p(n);
  for (auto& u : p) u = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  return p;
}

// Distance between u and v as the searches see it: the nearer of v and −v.
double folded_chord(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::min((u - v).norm(), (u + v).norm());
}

double median_step(const std::vector<Eigen::Vector3d>& p, const std::vector<std::uint32_t>& order) {
  std::vector<double> steps;
  for (std::size_t k = 1; k < order.size(); ++k) steps.push_back(folded_chord(p[order[k - 1]], p[order[k]]));
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

}  // namespace

TEST_CASE("the order is a permutation, a function of the points alone") {
  const auto p = random_points(5000, 1);
  const auto order = locality_order(p);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) REQUIRE(sorted[i] == i);
  CHECK(locality_order(p) == order);
  CHECK(locality_order(std::span<const Eigen::Vector3d>{}).empty());
}

// The key as the header defines it, written out plainly: the face of the first axis of the largest
// |component|, the other two coordinates (in cyclic order) over the signed largest, on a 2^15 grid
// of [−1, 1], interleaved bit by bit with the first in the even bits.
std::uint32_t reference_key(const Eigen::Vector3d& u) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(u[k]) > std::abs(u[axis])) axis = k;
  auto cell = [&](double t) {
    const double c = std::floor((t + 1.0) * 0.5 * 32768.0);
    return static_cast<std::uint32_t>(std::clamp(c, 0.0, 32767.0));
  };
  const double fold = (u[axis] < 0.0 ? -1.0 : 1.0) / std::abs(u[axis]);  // as the header's, to the last bit
  const std::uint32_t a = cell(fold * u[(axis + 1) % 3]), b = cell(fold * u[(axis + 2) % 3]);
  std::uint32_t key = static_cast<std::uint32_t>(axis) << 30;
  for (int bit = 0; bit < 15; ++bit) key |= ((a >> bit) & 1u) << (2 * bit) | ((b >> bit) & 1u) << (2 * bit + 1);
  return key;
}

TEST_CASE("the key is the one the header defines") {
  auto p = random_points(20000, 5);
  for (int axis = 0; axis < 3; ++axis) p.push_back(Eigen::Vector3d::Unit(axis)), p.push_back(-Eigen::Vector3d::Unit(axis));
  p.push_back(Eigen::Vector3d(1, 1, 0).normalized()), p.push_back(Eigen::Vector3d(0, -1, 1).normalized());
  p.push_back(Eigen::Vector3d(-1, 1, 1).normalized()), p.push_back(Eigen::Vector3d(1, 0, -1).normalized());
  for (const auto& u : p) REQUIRE(locality_key(u) == reference_key(u));
}

TEST_CASE("the order sorts by key, ties by index (against a comparison sort)") {
  // Duplicates, antipodes and face edges give equal keys: their ties must come out by index.
  auto p = random_points(3000, 4);
  for (std::size_t i = 0; i < 600; ++i) p.push_back(i % 2 ? -p[i] : p[i]);
  for (int axis = 0; axis < 3; ++axis) p.push_back(Eigen::Vector3d::Unit(axis)), p.push_back(-Eigen::Vector3d::Unit(axis));
  std::vector<std::uint32_t> expected(p.size());
  for (std::uint32_t i = 0; i < expected.size(); ++i) expected[i] = i;
  std::sort(expected.begin(), expected.end(), [&](std::uint32_t a, std::uint32_t b) {
    const std::uint32_t ka = locality_key(p[a]), kb = locality_key(p[b]);
    return ka != kb ? ka < kb : a < b;
  });
  CHECK(locality_order(p) == expected);
  const std::vector<Eigen::Vector3d> one{Eigen::Vector3d::UnitZ()};
  CHECK(locality_order(one) == std::vector<std::uint32_t>{0});
  // Every key equal (a point and its antipode, repeated): every digit pass is skipped, the
  // identity stays. Keys that differ only in the face bits (the axes): one pass moves them.
  std::vector<Eigen::Vector3d> same;
  for (int k = 0; k < 40; ++k) same.push_back(k % 2 ? -p[7] : p[7]);
  std::vector<std::uint32_t> identity(same.size());
  for (std::uint32_t i = 0; i < identity.size(); ++i) identity[i] = i;
  CHECK(locality_order(same) == identity);
  const std::vector<Eigen::Vector3d> axes{Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                          -Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY()};
  CHECK(locality_order(axes) == std::vector<std::uint32_t>{2, 1, 4, 0, 3});
}

TEST_CASE("a LocalityOrder reused across calls gives each point set's own order") {
  // Its buffers carry the last call's keys and order: sizes that grow, shrink and fall to
  // nothing, and points of one key (every pass skipped), must not see them.
  LocalityOrder sorter;
  for (const std::size_t n : {3000u, 700u, 4100u, 0u, 1u, 2500u}) {
    const auto p = random_points(n, 10 + n);
    const std::span<const std::uint32_t> order = sorter.sort(p);
    CHECK(std::vector<std::uint32_t>(order.begin(), order.end()) == locality_order(p));
  }
  const std::vector<Eigen::Vector3d> same(50, Eigen::Vector3d::UnitX());
  const std::span<const std::uint32_t> order = sorter.sort(same);
  for (std::uint32_t i = 0; i < same.size(); ++i) REQUIRE(order[i] == i);
}

TEST_CASE("a zero or non-finite vector gets a key, not undefined behaviour") {
  // The caller checks for unit vectors; the key only has to be defined (the merged sources ask
  // for keys before any check).
  CHECK(locality_key(Eigen::Vector3d::Zero()) == 0u);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(locality_key(Eigen::Vector3d(nan, 0.5, 0.5)) == 0u);
  const std::uint32_t k = locality_key(Eigen::Vector3d(1.0, nan, 0.0));
  CHECK((k >> 30) == 0u);
}

TEST_CASE("u and -u share a key; the axes and coordinates at +-1 stay on their face") {
  for (const auto& u : random_points(1000, 2)) REQUIRE(locality_key(u) == locality_key(-u));
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[axis] = 1.0;
    CHECK((locality_key(e) >> 30) == static_cast<std::uint32_t>(axis));
    CHECK(locality_key(-e) == locality_key(e));
  }
  // On a face edge |u_x| = |u_y|: the first axis of the largest wins, the other coordinate is +-1
  // and must land in the last cell, not past it (bits 30-31 hold the face).
  const Eigen::Vector3d edge = Eigen::Vector3d(1, 1, 0).normalized();
  CHECK((locality_key(edge) >> 30) == 0u);
  CHECK((locality_key(Eigen::Vector3d(1, 1, 1).normalized()) >> 30) == 0u);
}

TEST_CASE("consecutive points are near: the median step is about the points' spacing") {
  // n points folded onto a hemisphere (area 2π) are √(2π/n) apart; a Morton walk of a square's
  // grid steps about one spacing in its median (a quarter of its steps cross to a neighbouring
  // square of twice the size), against ≈ 1.2 between random points of a hemisphere.
  for (std::size_t n : {1000u, 20000u}) {
    CAPTURE(n);
    const auto p = random_points(n, 3 + n);
    const double spacing = std::sqrt(2 * std::numbers::pi / static_cast<double>(n));
    std::vector<std::uint32_t> given(n);
    for (std::uint32_t i = 0; i < n; ++i) given[i] = i;
    const double ordered = median_step(p, locality_order(p)), unordered = median_step(p, given);
    MESSAGE("median step " << ordered << " (spacing " << spacing << ", unordered " << unordered << ")");
    CHECK(ordered < 2.0 * spacing);
    CHECK(unordered > 0.8);
  }
}
