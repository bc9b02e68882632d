// Parameter transfer functions t' = f(t) (thesis §5.4, eq. 5.22-5.25; transitions E4, E5,
// D12, D13): monotone piecewise-linear functions of [0, 1] onto [0, 1] with f(0) = 0 and
// f(1) = 1. f is always increasing (D12): descending order comes from (5.15), and a PTF
// drawn for ascending order becomes the descending one by the point reflection
// 1 - f(1 - t). The automatic PTF inverts the CDF of the level counts in the order of
// departure, so that with the optimal delay each voxel gets the same share of t.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace voltra::anim {

class Ptf {
 public:
  static Ptf identity();
  // Editable points (t, t'): at least two, t and t' strictly increasing, from (0, 0) to
  // (1, 1); fails naming the point at fault.
  static Ptf fromPoints(std::vector<glm::dvec2> points);
  // D13: knots (C_p / N, p / Q), p = 0..Q, C_p the counts before departure position p after
  // blending with the uniform share beta: (1 - beta) count + beta N / Q. beta = 0 lets empty
  // levels make equal t-knots (a jump of t', right-continuous); beta > 0 keeps f strictly
  // increasing. No voxels: the identity.
  static Ptf fromCounts(std::span<const uint64_t> countsInDepartureOrder, double uniformShare);

  double operator()(double t) const;
  // The smallest t with f(t) >= t' (f is increasing).
  double inverse(double tPrime) const;
  // (5.25) as D12 reads it: g(t) = 1 - f(1 - t).
  Ptf reflected() const;
  bool isIdentity() const;
  const std::vector<glm::dvec2>& knots() const { return knots_; }

 private:
  explicit Ptf(std::vector<glm::dvec2> knots) : knots_(std::move(knots)) {}
  std::vector<glm::dvec2> knots_;  // t non-decreasing, t' strictly increasing
};

}  // namespace voltra::anim
