// The smallest Matroska stream FFmpeg reads with a timestamp per frame: one video
// track of uncompressed RGB24 (CodecID V_UNCOMPRESSED, ColourSpace "RGB\x18"), a
// 1 ms time base, one cluster per frame. VideoWriter pipes it to ffmpeg when frames
// carry their own times (a variable-frame-rate video), since raw video has none.
#pragma once

#include <cstdint>
#include <string>

namespace sticky::render::mkv {

// EBML header, Segment of unknown size, Info (TimestampScale 1 ms) and Tracks.
std::string header(int width, int height);
// The bytes before one frame's pixels: a Cluster at t_ms holding one SimpleBlock
// (key frame, track 1) of `frame_bytes` bytes; the pixels follow directly.
std::string framePrefix(std::int64_t t_ms, std::uint64_t frame_bytes);

}  // namespace sticky::render::mkv
