#include "cli/joint_values.h"

#include <cmath>
#include <sstream>

namespace mpm::cli {

std::string jointValuesProblem(const std::vector<double>& q, const std::vector<JointRange>& joints,
                               double slack) {
  std::ostringstream msg;
  if (q.size() != joints.size()) {
    msg << q.size() << " values given, the arm has " << joints.size() << " joints";
    return msg.str();
  }
  for (std::size_t i = 0; i < q.size(); ++i) {
    const JointRange& j = joints[i];
    msg << "joint " << i + 1;
    if (!j.name.empty()) msg << " ('" << j.name << "')";
    msg << " value " << q[i];
    if (!std::isfinite(q[i])) {
      msg << " is not a finite angle";
    } else if (!j.wraps && (q[i] < j.lower - slack || q[i] > j.upper + slack)) {
      msg << " rad is outside its range [" << j.lower << ", " << j.upper << "]";
    } else if (std::abs(q[i]) > kMaxAngle) {
      msg << " rad is beyond +-" << kMaxAngle << " rad, not an angle";
    } else {
      msg.str("");
      continue;
    }
    return msg.str();
  }
  return "";
}

LatticeConfig snapToLattice(const Lattice& lattice, const std::vector<double>& q,
                            std::vector<Snap>& moved) {
  LatticeConfig c(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) {
    double snap = 0.0;
    c[i] = lattice.nearestIndex(i, q[i], &snap);
    if (snap > kSnapWarning) moved.push_back({i, q[i], lattice.toRadians(i, c[i])});
  }
  return c;
}

}  // namespace mpm::cli
