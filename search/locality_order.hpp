#pragma once
// An order of arbitrary unit vectors in which consecutive ones are near each other, as a search's
// build makes store neighbours near: the point sums (kernels/density_sum.hpp) take the points in
// that order, in groups that share one pass over their candidates.
//
// Key: u and −u are folded together (the searches bin them so: both have the same candidates),
// onto the face of the cube map of the axis of the largest |component| (the first such axis on a
// tie), made positive; on that face the other two coordinates (in cyclic order) over the largest,
// in [−1, 1], on a 2^15 grid, interleaved bit by bit (Morton order, the first in the even bits),
// so that points in one small square of the face are consecutive at every scale. Ties go by
// index: the order is a function of the points alone.
#include <Eigen/Dense>
#include <cstdint>
#include <span>
#include <vector>

namespace kinsph {

/// The indices 0…n−1 of `points` (unit vectors) in locality order. InvalidArgument("points")
/// for more than 2³² − 1 points.
std::vector<std::uint32_t> locality_order(std::span<const Eigen::Vector3d> points);

/// The same order, in buffers kept from one call to the next: a caller that orders points every
/// step (the SPH driver's merged sources) allocates and clears nothing after the first.
class LocalityOrder {
 public:
  /// locality_order(points); valid until the next call.
  std::span<const std::uint32_t> sort(std::span<const Eigen::Vector3d> points);

 private:
  std::vector<std::uint32_t> key_, order_, key_next_, order_next_;
};

/// The key of one point: face (0, 1, 2) in bits 30–31, the Morton code of its face coordinates below.
std::uint32_t locality_key(const Eigen::Vector3d& u) noexcept;

}  // namespace kinsph
