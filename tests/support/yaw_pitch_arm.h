#pragma once
// Inline MJCF of a small spatial arm for the 3D pictures: a yaw joint about z on a post,
// then two pitch joints about y (a shoulder and an elbow), links along +x at q = 0, site
// "ee" at the tip; with any obstacles.

#include <string>

namespace mpm::test {

inline std::string yawPitchPitchArm(const std::string& obstacles) {
  return "<mujoco model=\"yaw_pitch_pitch\"><compiler angle=\"degree\"/><worldbody>" + obstacles +
         "<body name=\"base\" pos=\"0 0 0.1\">"
         "<joint name=\"yaw\" type=\"hinge\" axis=\"0 0 1\" limited=\"false\"/>"
         "<geom name=\"post\" type=\"cylinder\" size=\"0.05 0.05\" pos=\"0 0 0.05\"/>"
         "<body name=\"upper\" pos=\"0 0 0.15\">"
         "<joint name=\"shoulder\" type=\"hinge\" axis=\"0 1 0\" limited=\"true\" range=\"-90 "
         "90\"/>"
         "<geom name=\"upper_link\" type=\"capsule\" size=\"0.04\" fromto=\"0 0 0 0.5 0 0\"/>"
         "<body name=\"fore\" pos=\"0.5 0 0\">"
         "<joint name=\"elbow\" type=\"hinge\" axis=\"0 1 0\" limited=\"true\" range=\"-150 150\"/>"
         "<geom name=\"fore_link\" type=\"capsule\" size=\"0.035\" fromto=\"0 0 0 0.4 0 0\"/>"
         "<site name=\"ee\" pos=\"0.4 0 0\"/>"
         "</body></body></body></worldbody></mujoco>";
}

}  // namespace mpm::test
