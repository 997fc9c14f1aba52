#pragma once
// What Bullet's contact manifolds say about each driven body (an arm, an edge,
// a paddle) at the end of a step: the scan every Bullet world runs after each
// step to find impacts (one event per physical impact: a rising edge of
// `pushing`, released only once every point is kReleaseGap_m apart). Internal
// to the Bullet worlds: it includes Bullet.

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>

namespace wiper::physics {

// A contact is released (and the next one counts as a new impact) only once
// every point is this far apart: no double count from chatter.
inline constexpr double kReleaseGap_m = 1e-5;

struct ArmContact {
  bool pushing = false;  // a penetrating point carried an impulse in this step
  bool near = false;     // some point lies within kReleaseGap_m
  double min_distance_m = std::numeric_limits<double>::infinity();
};

// Fills `contacts` from the dispatcher's manifolds; `index_of(body)` is the
// driven body's index, or -1 for any other body.
template <class IndexOf>
void scan_arm_contacts(btDispatcher& dispatcher, const IndexOf& index_of, std::array<ArmContact, 2>& contacts) {
  contacts.fill(ArmContact{});
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    int arm = index_of(manifold->getBody0());
    if (arm < 0) arm = index_of(manifold->getBody1());
    if (arm < 0) continue;
    ArmContact& contact = contacts[static_cast<std::size_t>(arm)];
    for (int p = 0; p < manifold->getNumContacts(); ++p) {
      const btManifoldPoint& point = manifold->getContactPoint(p);
      const double d = point.getDistance();
      contact.min_distance_m = std::min(contact.min_distance_m, d);
      // m_appliedImpulse is stale on points the solver skipped: require penetration too.
      if (d < 0 && point.getAppliedImpulse() > 0) contact.pushing = true;
      if (d < kReleaseGap_m) contact.near = true;
    }
  }
}

}  // namespace wiper::physics
