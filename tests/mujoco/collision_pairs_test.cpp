// The geom pairs MuJoCo 2.2.2's mj_collision could test (collision_pairs.h), on a 3-link
// arm with a ball and a crate: every pair of a link with an obstacle and the two links that
// are not parent and child, in MuJoCo's order within a pair; what <pair>, the collision
// modes, the parent filter and disabled contacts change.
#include "collision_pairs.h"

#include <gtest/gtest.h>

#include <string>

#include "mjcf.h"
#include "mpm/mujoco/scene.h"
#include "mujoco_fixture.h"

namespace mpm::mujoco {
namespace {

class CollisionPairs : public test::MujocoTest {
 protected:
  // The arm, with `option` before the world body and a <pair> of link 1 and the ball with
  // margin 0.01.
  void load(const std::string& option = "") {
    std::string xml = test::planarArm(
        3, 0.66, test::sphere("ball", 1.2, 0.5, 0.2) + test::box("crate", -1, 0, 0.2, 0.1));
    xml.replace(xml.find("<worldbody>"), 0, option);
    xml.replace(xml.find("</mujoco>"), 0,
                "<contact><pair geom1=\"link1_geom\" geom2=\"ball\" margin=\"0.01\"/></contact>");
    scene_ = Scene::load(SceneSource::fromString(xml));
    pairs_ = collisionPairs(&scene_->model());
  }
  // The pair of the two geoms, in this order; nullptr if absent.
  const GeomPair* find(const char* name1, const char* name2) const {
    const int g1 = mj_name2id(&scene_->model(), mjOBJ_GEOM, name1);
    const int g2 = mj_name2id(&scene_->model(), mjOBJ_GEOM, name2);
    for (const GeomPair& p : pairs_) {
      if (p.g1 == g1 && p.g2 == g2) return &p;
    }
    return nullptr;
  }
  std::shared_ptr<const Scene> scene_;
  std::vector<GeomPair> pairs_;
};

TEST_F(CollisionPairs, AreThoseMujocosFiltersLetThrough) {
  load();
  ASSERT_EQ(pairs_.size(), 7u);
  for (const char* link : {"link1_geom", "link2_geom", "link3_geom"}) {
    const GeomPair* ball = find("ball", link);    // a sphere before a capsule
    const GeomPair* crate = find(link, "crate");  // a capsule before a box
    ASSERT_NE(ball, nullptr) << link;
    ASSERT_NE(crate, nullptr) << link;
    EXPECT_FALSE(ball->sorted);  // the world body, with geoms, is paired with every body
    EXPECT_EQ(crate->margin, 0.0);
    EXPECT_FALSE(crate->any_margin);
  }
  // Tested as a dynamic pair (margin 0) and as the <pair> (0.01): a contact either way.
  EXPECT_EQ(find("ball", "link1_geom")->margin, 0.01);
  EXPECT_TRUE(find("ball", "link1_geom")->any_margin);
  EXPECT_EQ(find("ball", "link2_geom")->margin, 0.0);
  // Links 1 and 3 only through the sorted broadphase; 1-2 and 2-3 are parent and child.
  ASSERT_NE(find("link1_geom", "link3_geom"), nullptr);
  EXPECT_TRUE(find("link1_geom", "link3_geom")->sorted);
  EXPECT_EQ(find("link1_geom", "link2_geom"), nullptr);
  EXPECT_EQ(find("ball", "crate"), nullptr);  // one body
}

TEST_F(CollisionPairs, FollowTheCollisionModeAndTheFlags) {
  load("<option collision=\"predefined\"/>");
  ASSERT_EQ(pairs_.size(), 1u);
  EXPECT_EQ(find("ball", "link1_geom")->margin, 0.01);
  load("<option collision=\"dynamic\"/>");
  EXPECT_EQ(pairs_.size(), 7u);
  EXPECT_EQ(find("ball", "link1_geom")->margin, 0.0);
  load("<option><flag filterparent=\"disable\"/></option>");
  EXPECT_EQ(pairs_.size(), 9u);
  EXPECT_NE(find("link1_geom", "link2_geom"), nullptr);
  EXPECT_NE(find("link2_geom", "link3_geom"), nullptr);
  load("<option><flag contact=\"disable\"/></option>");
  EXPECT_TRUE(pairs_.empty());
}

}  // namespace
}  // namespace mpm::mujoco
