#include "teleop/registration.h"

namespace sticky::teleop {

void updateRegistration(Registration& r, const touch::TouchFrame& frame) {
  for (auto& uid : r.uid)
    if (uid != Registration::kFree && !frame.find(uid)) uid = Registration::kFree;
  for (const touch::Touch& t : frame.touches) {
    if (fingerOfTouch(r, t.uid) >= 0) continue;
    for (auto& uid : r.uid)
      if (uid == Registration::kFree) {
        uid = t.uid;
        break;
      }
  }
}

int fingerOfTouch(const Registration& r, std::int64_t uid) {
  for (int f = 0; f < kFingers; ++f)
    if (r.uid[static_cast<size_t>(f)] == uid) return f;
  return -1;
}

}  // namespace sticky::teleop
