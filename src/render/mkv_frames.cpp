#include "render/mkv_frames.h"

namespace sticky::render::mkv {

namespace {

// An element ID as written (its length marker is part of the ID).
void putId(std::string& out, std::uint32_t id) {
  for (int shift = 24; shift >= 0; shift -= 8)
    if ((id >> shift) != 0 || shift == 0) out.push_back(static_cast<char>((id >> shift) & 0xFF));
}
// A data size as an 8-byte EBML variable-length integer (0x01 marker).
void putSize(std::string& out, std::uint64_t n) {
  out.push_back(0x01);
  for (int shift = 48; shift >= 0; shift -= 8) out.push_back(static_cast<char>((n >> shift) & 0xFF));
}
void putUint(std::string& out, std::uint32_t id, std::uint64_t v) {
  putId(out, id);
  putSize(out, 8);
  for (int shift = 56; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xFF));
}
void putBytes(std::string& out, std::uint32_t id, const std::string& v) {
  putId(out, id);
  putSize(out, v.size());
  out += v;
}
void putMaster(std::string& out, std::uint32_t id, const std::string& body) { putBytes(out, id, body); }

}  // namespace

std::string header(int width, int height) {
  std::string ebml;
  putUint(ebml, 0x4286, 1);          // EBMLVersion
  putUint(ebml, 0x42F7, 1);          // EBMLReadVersion
  putUint(ebml, 0x42F2, 4);          // EBMLMaxIDLength
  putUint(ebml, 0x42F3, 8);          // EBMLMaxSizeLength
  putBytes(ebml, 0x4282, "matroska");  // DocType
  putUint(ebml, 0x4287, 4);          // DocTypeVersion
  putUint(ebml, 0x4285, 2);          // DocTypeReadVersion
  std::string out;
  putMaster(out, 0x1A45DFA3, ebml);
  putId(out, 0x18538067);            // Segment, size unknown (a stream)
  out += std::string("\x01\xFF\xFF\xFF\xFF\xFF\xFF\xFF", 8);
  std::string info;
  putUint(info, 0x2AD7B1, 1000000);  // TimestampScale: 1 ms
  putBytes(info, 0x4D80, "sticky");  // MuxingApp
  putBytes(info, 0x5741, "sticky");  // WritingApp
  putMaster(out, 0x1549A966, info);
  std::string video;
  putUint(video, 0xB0, static_cast<std::uint64_t>(width));   // PixelWidth
  putUint(video, 0xBA, static_cast<std::uint64_t>(height));  // PixelHeight
  putBytes(video, 0x2EB524, std::string("RGB\x18", 4));      // ColourSpace: FourCC of rgb24
  std::string track;
  putUint(track, 0xD7, 1);           // TrackNumber
  putUint(track, 0x73C5, 1);         // TrackUID
  putUint(track, 0x83, 1);           // TrackType: video
  putBytes(track, 0x86, "V_UNCOMPRESSED");
  putMaster(track, 0xE0, video);
  std::string tracks;
  putMaster(tracks, 0xAE, track);    // TrackEntry
  putMaster(out, 0x1654AE6B, tracks);
  return out;
}

std::string framePrefix(std::int64_t t_ms, std::uint64_t frame_bytes) {
  std::string block;                 // SimpleBlock: track 1, relative time 0, key frame
  block += std::string("\x81\x00\x00\x80", 4);
  std::string cluster_head;
  putUint(cluster_head, 0xE7, static_cast<std::uint64_t>(t_ms < 0 ? 0 : t_ms));  // Timestamp
  putId(cluster_head, 0xA3);
  putSize(cluster_head, block.size() + frame_bytes);
  cluster_head += block;
  std::string out;
  putId(out, 0x1F43B675);            // Cluster
  putSize(out, cluster_head.size() + frame_bytes);
  out += cluster_head;
  return out;
}

}  // namespace sticky::render::mkv
