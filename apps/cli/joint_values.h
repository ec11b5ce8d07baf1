#pragma once
// Joint angles given by a user or read from a file, checked against the arm before use.

#include <string>
#include <vector>

#include "mpm/lattice/lattice.h"

namespace mpm::cli {

/// Beyond this (about 160,000 turns) a double keeps too few bits below the radian to say
/// where a wrapping joint points, and the lattice's index arithmetic leaves its range: such a
/// value is a mistake, not an angle.
constexpr double kMaxAngle = 1e6;

/// A joint value moved farther than this (radians) to reach the lattice gets a warning.
constexpr double kSnapWarning = 1e-6;

/// A joint that snapping moved by more than kSnapWarning: from where to where (radians).
struct Snap {
  std::size_t joint;
  double from, to;
};

/// The lattice configuration nearest to `q`, and in `moved` every joint it moved by more
/// than kSnapWarning. Throws std::invalid_argument as Lattice::nearestIndex does.
LatticeConfig snapToLattice(const Lattice& lattice, const std::vector<double>& q,
                            std::vector<Snap>& moved);

/// What is wrong with `q` as a configuration of `joints` ("" if nothing): a value that is not
/// finite, outside a limited joint's range (with `slack` radians of rounding allowed), or
/// beyond kMaxAngle. Joints are numbered from 1 and named, as in "joint 2 ('elbow')".
std::string jointValuesProblem(const std::vector<double>& q, const std::vector<JointRange>& joints,
                               double slack);

}  // namespace mpm::cli
