// Finger registration (thesis §3.3.1): touches are assigned to robot fingers in arrival
// order thumb, index, middle, ring, little. Arrival order is Touch::uid order (uids grow
// with first sighting). A lifted touch frees its finger (which returns to its rest
// posture); a new touch takes the first free finger in that order. Touches beyond five
// are ignored until a finger frees up.
#pragma once

#include <array>
#include <cstdint>

#include "teleop/robot.h"
#include "touch/touch_frame.h"

namespace sticky::teleop {

struct Registration {
  static constexpr std::int64_t kFree = -1;
  std::array<std::int64_t, kFingers> uid{kFree, kFree, kFree, kFree, kFree};  // per finger
};

// Stage 1 of the control step. frame.touches is sorted by uid.
void updateRegistration(Registration& r, const touch::TouchFrame& frame);

// The finger a touch drives, or -1.
int fingerOfTouch(const Registration& r, std::int64_t uid);

}  // namespace sticky::teleop
