#pragma once
// Inline MJCF of small spatial arms for goal and kinematics tests: a yaw-pitch-pitch arm
// (goalArm3, 3 joints; unlike yaw_pitch_arm.h's picture arm its site is turned) and one
// with a wrist (goalArm5: yaw, pitch, pitch, roll, pitch), links of
// radius 0.03 rising from a base at z = 0.1, site "ee" off the last axis so that its
// orientation depends on every joint. Obstacles: any geoms (spatialSphere).

#include <sstream>
#include <string>

namespace mpm::test {

inline std::string spatialSphere(const std::string& name, double x, double y, double z, double r) {
  std::ostringstream s;
  s.precision(17);
  s << "<geom name=\"" << name << "\" type=\"sphere\" size=\"" << r << "\" pos=\"" << x << " " << y
    << " " << z << "\"/>";
  return s.str();
}

/// 3 joints: yaw about z (unlimited), then two pitches about y (limited to +-150 degrees).
inline std::string goalArm3(const std::string& obstacles = "") {
  std::ostringstream xml;
  xml << "<mujoco model=\"ypp\"><compiler angle=\"degree\"/><worldbody>" << obstacles
      << "<body name=\"base\" pos=\"0 0 0.1\">"
      << "<joint name=\"yaw\" type=\"hinge\" axis=\"0 0 1\" limited=\"false\"/>"
      << "<geom name=\"column\" type=\"capsule\" size=\"0.03\" fromto=\"0 0 0 0 0 0.2\"/>"
      << "<body name=\"upper\" pos=\"0 0 0.2\">"
      << "<joint name=\"shoulder\" type=\"hinge\" axis=\"0 1 0\" limited=\"true\" "
         "range=\"-150 150\"/>"
      << "<geom name=\"upper_geom\" type=\"capsule\" size=\"0.03\" fromto=\"0 0 0 0.3 0 0\"/>"
      << "<body name=\"fore\" pos=\"0.3 0 0\">"
      << "<joint name=\"elbow\" type=\"hinge\" axis=\"0 1 0\" limited=\"true\" "
         "range=\"-150 150\"/>"
      << "<geom name=\"fore_geom\" type=\"capsule\" size=\"0.03\" fromto=\"0 0 0 0.25 0 0\"/>"
      << "<site name=\"ee\" pos=\"0.25 0 0.02\" quat=\"0.9659258 0 0.2588190 0\"/>"
      << "</body></body></body></worldbody></mujoco>";
  return xml.str();
}

/// 5 joints: the arm above with a roll about the forearm (x) and a wrist pitch.
inline std::string goalArm5(const std::string& obstacles = "") {
  std::ostringstream xml;
  xml << "<mujoco model=\"wrist\"><compiler angle=\"degree\"/><worldbody>" << obstacles
      << "<body name=\"base\" pos=\"0 0 0.1\">"
      << "<joint name=\"yaw\" type=\"hinge\" axis=\"0 0 1\" limited=\"false\"/>"
      << "<geom name=\"column\" type=\"capsule\" size=\"0.03\" fromto=\"0 0 0 0 0 0.2\"/>"
      << "<body name=\"upper\" pos=\"0 0 0.2\">"
      << "<joint name=\"shoulder\" type=\"hinge\" axis=\"0 1 0\" limited=\"true\" "
         "range=\"-120 120\"/>"
      << "<geom name=\"upper_geom\" type=\"capsule\" size=\"0.03\" fromto=\"0 0 0 0.3 0 0\"/>"
      << "<body name=\"fore\" pos=\"0.3 0 0\">"
      << "<joint name=\"elbow\" type=\"hinge\" axis=\"0 1 0\" limited=\"true\" "
         "range=\"-150 150\"/>"
      << "<geom name=\"fore_geom\" type=\"capsule\" size=\"0.03\" fromto=\"0 0 0 0.2 0 0\"/>"
      << "<body name=\"roll_link\" pos=\"0.2 0 0\">"
      << "<joint name=\"roll\" type=\"hinge\" axis=\"1 0 0\" limited=\"false\"/>"
      << "<geom name=\"roll_geom\" type=\"capsule\" size=\"0.025\" fromto=\"0 0 0 0.06 0 0\"/>"
      << "<body name=\"hand\" pos=\"0.06 0 0\">"
      << "<joint name=\"wrist\" type=\"hinge\" axis=\"0 1 0\" limited=\"true\" "
         "range=\"-120 120\"/>"
      << "<geom name=\"hand_geom\" type=\"capsule\" size=\"0.02\" fromto=\"0 0 0 0.08 0 0\"/>"
      << "<site name=\"ee\" pos=\"0.08 0.02 0.01\" quat=\"0.8 0.2 0.4 0.4\"/>"
      << "</body></body></body></body></body></worldbody></mujoco>";
  return xml.str();
}

}  // namespace mpm::test
