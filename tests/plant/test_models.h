// Cart-pole model descriptions built in code, for plant tests that must not depend on the URDF
// loader: the paper's Table 1 plant, a variant that exercises every frame of the mapping, and the
// Table 1 plant on a finite track.
#pragma once

#include "cartpole/model/model_description.h"

namespace cartpole::test {

// Links: 0 rail (base), 1 cart, 2 pole. M = 0.5 kg, m = 0.2 kg, uniform 1 m rod about +y through
// the cart origin, cart along +x, unbounded rail (limits +-1e6 m), continuous pole joint.
ModelDescription table1_model();

// Links: 0 world (base), 1 rail (welded to world, rotated and tilted so gravity pulls along the
// track), 2 cart, 3 pole. Other masses, a rotated cart and pole joint frame with skew axes, an
// offset pivot, inertial offsets and rotated, non-diagonal inertias.
ModelDescription variant_model();

// table1_model() on a track from -2 m to +2 m.
ModelDescription track_2m_model();

// table1_model() with a revolute pole joint limited to -0.5 .. +0.5 rad.
ModelDescription pole_limited_model();

}  // namespace cartpole::test
