// Fuzz target: planner lists ("lattice-wastar:weight=2,rrtconnect:range=0.5";
// mpm::apps::parsePlannerList and makePlanner). Any text is either a list of planners made
// with their parameters set, or a UsageError naming the bad item: nothing else escapes.

#include <ompl/util/Console.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "bench/planner_specs.h"
#include "cli/arguments.h"
#include "mpm/bridge/state_space.h"
#include "mpm/mujoco/scene.h"

namespace {

// A 2-link planar arm without obstacles: planners are only made, never run.
constexpr const char* kArm = R"(<mujoco><worldbody>
  <body name="link1" pos="0 0 0.1"><joint name="joint1" type="hinge" axis="0 0 1"/>
    <geom type="capsule" fromto="0 0 0 1 0 0" size="0.05"/>
    <body name="link2" pos="1 0 0"><joint name="joint2" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 1 0 0" size="0.05"/><site name="ee" pos="1 0 0"/>
    </body></body></worldbody></mujoco>)";

const ompl::base::SpaceInformationPtr& spaceInformation() {
  static const ompl::base::SpaceInformationPtr si = [] {
    // OMPL warns about every rejected value; thousands of inputs a second would drown the log.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    return mpm::bridge::makeSpaceInformation(
        mpm::mujoco::Scene::load(mpm::mujoco::SceneSource::fromString(kArm)));
  }();
  return si;
}

// OMPL's PRM family reserves room for k neighbours as soon as k is set, and OMPL reads k
// as unsigned int, truncating larger values (99999999999999 becomes 276447231, 2.2 GB at
// once). That is OMPL's to handle (docs/RELIABILITY.md); the fuzzer keeps k small so that
// it spends its time on mpm's parsing.
bool asksOmplForGigabytes(const mpm::apps::PlannerSpec& spec) {
  auto k = spec.params.find("max_nearest_neighbors");
  return k != spec.params.end() && k->second.size() > 5;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<mpm::apps::PlannerSpec> specs;
  try {
    specs = mpm::apps::parsePlannerList(text);
  } catch (const mpm::cli::UsageError&) {
    return 0;
  }
  for (const auto& spec : specs) {
    if (asksOmplForGigabytes(spec)) continue;
    try {
      mpm::apps::makePlanner(spec, spaceInformation());
    } catch (const mpm::cli::UsageError&) {
    }
  }
  return 0;
}
