// Writes an RGB picture as a PNG file (libpng), for the window's screenshot key.
#pragma once

#include <cstdint>
#include <string>

namespace sticky::live {

// rgb: width·height·3 bytes, top row first. Throws std::runtime_error naming the
// path if the file cannot be written.
void writePng(const std::string& path, const std::uint8_t* rgb, int width, int height);

}  // namespace sticky::live
