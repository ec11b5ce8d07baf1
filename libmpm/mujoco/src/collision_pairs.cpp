#include "collision_pairs.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace mpm::mujoco {
namespace {

// MuJoCo 2.2.2's mj_contactFilter: true if the pair is discarded.
bool filteredOut(const mjModel* m, int g1, int g2, bool filter_parent) {
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) &&
      !(m->geom_contype[g2] & m->geom_conaffinity[g1])) {
    return true;
  }
  const int weld1 = m->body_weldid[m->geom_bodyid[g1]];
  const int weld2 = m->body_weldid[m->geom_bodyid[g2]];
  if (weld1 == weld2) return true;
  const int parent1 = m->body_weldid[m->body_parentid[weld1]];
  const int parent2 = m->body_weldid[m->body_parentid[weld2]];
  return filter_parent && weld1 && weld2 && (weld1 == parent2 || weld2 == parent1);
}

double assignedMargin(const mjModel* m, double margin) {
  return (m->opt.enableflags & mjENBL_OVERRIDE) ? m->opt.o_margin : margin;
}

}  // namespace

std::vector<GeomPair> collisionPairs(const mjModel* m) {
  std::vector<GeomPair> pairs;
  const bool contacts_off =
      (m->opt.disableflags & (mjDSBL_CONSTRAINT | mjDSBL_CONTACT)) != 0 || m->nconmax == 0;
  if (contacts_off) return pairs;
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT);
  // MuJoCo's broadphase pairs a body with every other when it can collide and is the world
  // body with geoms, or is fixed to the world with a plane or height field; it pairs the
  // rest by sweep and prune over bounding boxes sorted in single precision.
  auto pairsWithAll = [&](int b) {
    bool collides = false, flat = false;
    for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
      collides = collides || m->geom_contype[g] || m->geom_conaffinity[g];
      flat = flat || m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD;
    }
    return collides && ((b == 0 && m->body_geomnum[0] > 0) || (m->body_weldid[b] == 0 && flat));
  };
  std::map<std::pair<int, int>, std::size_t> seen;
  auto consider = [&](int g1, int g2, double margin, bool sorted) {
    if (m->geom_type[g1] > m->geom_type[g2]) std::swap(g1, g2);
    if (!mjCOLLISIONFUNC[m->geom_type[g1]][m->geom_type[g2]]) return;
    const double assigned = assignedMargin(m, margin);
    const auto [it, fresh] = seen.insert({{std::min(g1, g2), std::max(g1, g2)}, pairs.size()});
    if (fresh) {
      pairs.push_back({g1, g2, assigned, assigned != 0.0, sorted});
    } else {
      // Tested both ways: a contact either way counts.
      GeomPair& p = pairs[it->second];
      p.margin = std::max(p.margin, assigned);
      p.any_margin = p.any_margin || assigned != 0.0;
      p.sorted = p.sorted && sorted;
    }
  };
  if (m->opt.collision != mjCOL_PAIR) {
    std::set<std::pair<int, int>> excluded;
    for (int e = 0; e < m->nexclude; ++e) {
      const int sig = m->exclude_signature[e];
      excluded.insert({(sig >> 16) - 1, (sig & 0xFFFF) - 1});
    }
    for (int b1 = 0; b1 < m->nbody; ++b1) {
      for (int b2 = b1 + 1; b2 < m->nbody; ++b2) {
        if (excluded.count({b1, b2})) continue;
        for (int i = 0; i < m->body_geomnum[b1]; ++i) {
          for (int k = 0; k < m->body_geomnum[b2]; ++k) {
            const int g1 = m->body_geomadr[b1] + i, g2 = m->body_geomadr[b2] + k;
            if (filteredOut(m, g1, g2, filter_parent)) continue;
            consider(g1, g2, std::max(m->geom_margin[g1], m->geom_margin[g2]),
                     !pairsWithAll(b1) && !pairsWithAll(b2));
          }
        }
      }
    }
  }
  if (m->opt.collision != mjCOL_DYNAMIC) {
    for (int p = 0; p < m->npair; ++p) {
      consider(m->pair_geom1[p], m->pair_geom2[p], m->pair_margin[p], false);
    }
  }
  return pairs;
}

}  // namespace mpm::mujoco
