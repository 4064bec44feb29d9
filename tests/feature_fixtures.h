#pragma once
// A feature record as features() writes one, for tests of what is built from records (the
// script `fishbone features --fish` writes, its trial's fallbacks) without detecting anything.

#include "geom/features/features.h"

namespace fishbone::test {

// A straight 90-degree crease from (0, 0, 0) to (1, 0, 0), half-width 0.1, spacing 0.03, both
// ends free.
inline geom::Feature straight_crease_record() {
  geom::Feature crease;
  crease.kind = geom::FeatureKind::crease;
  crease.points = {{0, 0, 0}, {1, 0, 0}};
  crease.to_corners = crease.points;
  crease.length = 1;
  crease.angle = 90;
  crease.width = 0.1;
  crease.spacing = 0.03;
  return crease;
}

}  // namespace fishbone::test
