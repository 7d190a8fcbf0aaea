// The cloth application's modes and their one set of names: scenario files (`mode:`),
// the live status line and videos all use these.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace sticky::cloth {

enum class ClothMode : std::uint8_t {
  Create,      // a single closed stroke draws a rectangular cloth (§2.2.1)
  Manipulate,  // touches are sticky fingers (§2.2.2)
  Pin,         // a tap pushes a pin through the cloth (§2.2.4)
  DeletePin,   // a tap on a pin removes it
  // Beyond the thesis (its ch. 4 future work):
  Cut,         // a single swipe cuts the cloth under it (cut.h)
  Stitch,      // a single swipe sews the cloth edges either side of it together
  Smooth,      // touches are non-sticky fingers: they press the cloth down and slide
               // over it with friction (ColliderKind::Pusher)
};

// The mode's name: create, manipulate, pin, delete_pin, cut, stitch, smooth.
const char* clothModeName(ClothMode m);
// The mode of that name, or nothing.
std::optional<ClothMode> clothModeFromName(std::string_view name);
// Every name, ", "-separated, in the enum's order (for error messages).
std::string clothModeNames();

}  // namespace sticky::cloth
