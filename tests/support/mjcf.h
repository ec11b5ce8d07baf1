#pragma once
// Inline MJCF for tests: planar arms like the shipped ones (links of radius 0.05 in the
// plane z = 0.1, hinges about z, base joint unlimited, the others +-180 degrees, site "ee"
// at the tip) with any obstacles, as in MuJoCo's own tests that load models from strings.

#include <sstream>
#include <string>
#include <vector>

namespace mpm::test {

/// `links` links of `length` each and radius `radius`, hinges about z, the base joint
/// unlimited and the others too if `all_unlimited` (else +-180 degrees), site "ee" at the
/// tip.
inline std::string planarLinks(int links, double length, double radius, bool all_unlimited,
                               const std::string& obstacles, const std::string& geom) {
  std::ostringstream xml;
  xml.precision(17);
  xml << "<mujoco model=\"test_arm\"><compiler angle=\"degree\"/><worldbody>" << obstacles;
  for (int i = 1; i <= links; ++i) {
    const bool unlimited = i == 1 || all_unlimited;
    xml << "<body name=\"link" << i << "\" pos=\"" << (i == 1 ? 0.0 : length) << " 0 "
        << (i == 1 ? 0.1 : 0.0) << "\">"
        << "<joint name=\"joint" << i << "\" type=\"hinge\" axis=\"0 0 1\" "
        << (unlimited ? "limited=\"false\"" : "limited=\"true\" range=\"-180 180\"") << "/>"
        << "<geom name=\"link" << i << "_geom\" type=\"" << geom << "\" size=\"" << radius
        << "\" fromto=\"0 0 0 " << length << " 0 0\"/>";
  }
  xml << "<site name=\"ee\" pos=\"" << length << " 0 0\"/>";
  for (int i = 1; i <= links; ++i) xml << "</body>";
  xml << "</worldbody></mujoco>";
  return xml.str();
}

inline std::string planarArm(int links, double length, const std::string& obstacles,
                             const std::string& geom = "capsule") {
  return planarLinks(links, length, 0.05, false, obstacles, geom);
}

/// A planar chain of `links` capsules (radius `radius`, `length` / links long each) about
/// parallel z hinges, all unlimited: the kinematic chains of many links (OMPL's
/// KinematicChain benchmark) as MJCF.
inline std::string planarChain(int links, double length, double radius,
                               const std::string& obstacles = "") {
  return planarLinks(links, length / links, radius, true, obstacles, "capsule");
}

inline std::string sphere(const std::string& name, double x, double y, double r) {
  std::ostringstream s;
  s.precision(17);
  s << "<geom name=\"" << name << "\" type=\"sphere\" size=\"" << r << "\" pos=\"" << x << " " << y
    << " 0\"/>";
  return s.str();
}

inline std::string box(const std::string& name, double x, double y, double hx, double hy) {
  std::ostringstream s;
  s.precision(17);
  s << "<geom name=\"" << name << "\" type=\"box\" size=\"" << hx << " " << hy << " 0.3\" pos=\""
    << x << " " << y << " 0\"/>";
  return s.str();
}

}  // namespace mpm::test
