#include "cloth/cloth_mode.h"

namespace sticky::cloth {

namespace {
constexpr ClothMode kModes[] = {ClothMode::Create, ClothMode::Manipulate, ClothMode::Pin, ClothMode::DeletePin,
                                ClothMode::Cut,    ClothMode::Stitch,     ClothMode::Smooth};
}  // namespace

const char* clothModeName(ClothMode m) {
  switch (m) {
    case ClothMode::Create: return "create";
    case ClothMode::Manipulate: return "manipulate";
    case ClothMode::Pin: return "pin";
    case ClothMode::DeletePin: return "delete_pin";
    case ClothMode::Cut: return "cut";
    case ClothMode::Stitch: return "stitch";
    case ClothMode::Smooth: return "smooth";
  }
  return "?";
}

std::optional<ClothMode> clothModeFromName(std::string_view name) {
  for (const ClothMode m : kModes)
    if (name == clothModeName(m)) return m;
  return std::nullopt;
}

std::string clothModeNames() {
  std::string s;
  for (const ClothMode m : kModes) s += (s.empty() ? "" : ", ") + std::string(clothModeName(m));
  return s;
}

}  // namespace sticky::cloth
