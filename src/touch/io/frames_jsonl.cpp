#include "touch/io/frames_jsonl.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "touch/input_error.h"

namespace sticky::touch {

using json = nlohmann::ordered_json;

static json optionalNumber(const std::optional<double>& x) { return x ? json(*x) : json(nullptr); }

std::string frameToJson(const TouchFrame& f) {
  json j;
  j["t"] = f.t_s;
  json touches = json::array();
  for (const Touch& t : f.touches) {
    json o;
    o["id"] = t.id;
    o["source"] = t.source;
    o["u"] = t.u;
    o["v"] = t.v;
    o["du"] = t.du;
    o["dv"] = t.dv;
    o["area"] = optionalNumber(t.area);
    o["uid"] = t.uid;
    if (t.width) o["width"] = *t.width;
    if (t.height) o["height"] = *t.height;
    if (t.angle) o["angle"] = *t.angle;
    touches.push_back(std::move(o));
  }
  j["touches"] = std::move(touches);
  j["tilt"] = optionalNumber(f.tilt_rad);
  // Source names come from the network: bytes that are not UTF-8 become U+FFFD
  // instead of failing the whole session.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

TouchFrame frameFromJson(const std::string& line, const std::string& file, int lineno) {
  std::string field;
  try {
    const json j = json::parse(line);
    TouchFrame f;
    field = "t";
    f.t_s = j.at("t").get<double>();
    field = "touches";
    for (const json& o : j.at("touches")) {
      Touch t;
      field = "touches.id";
      t.id = o.at("id").get<std::int32_t>();
      field = "touches.source";
      t.source = o.at("source").get<std::string>();
      field = "touches.u";
      t.u = o.at("u").get<double>();
      field = "touches.v";
      t.v = o.at("v").get<double>();
      field = "touches.du";
      t.du = o.at("du").get<double>();
      field = "touches.dv";
      t.dv = o.at("dv").get<double>();
      field = "touches.area";
      if (o.contains("area") && !o["area"].is_null()) t.area = o["area"].get<double>();
      field = "touches.uid";
      t.uid = o.value("uid", std::int64_t{0});
      field = "touches.width";
      if (o.contains("width")) t.width = o["width"].get<double>();
      field = "touches.height";
      if (o.contains("height")) t.height = o["height"].get<double>();
      field = "touches.angle";
      if (o.contains("angle")) t.angle = o["angle"].get<double>();
      f.touches.push_back(std::move(t));
    }
    field = "tilt";
    if (!j.at("tilt").is_null()) f.tilt_rad = j["tilt"].get<double>();
    return f;
  } catch (const json::exception& e) {
    throw InputError(file, lineno, field, e.what());
  }
}

std::vector<TouchFrame> readFramesJsonl(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "", "cannot open");
  std::vector<TouchFrame> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty()) out.push_back(frameFromJson(line, path, n));
  }
  return out;
}

FramesWriter::FramesWriter(const std::string& path, std::uint64_t max_bytes) : path_(path), max_bytes_(max_bytes) {
  file_ = std::fopen(path.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot write frames file " + path + ": " + std::strerror(errno));
}

FramesWriter::~FramesWriter() {
  if (file_) std::fclose(file_);
}

void FramesWriter::check(int rc) {
  if ((rc < 0 || std::ferror(file_)) && error_.empty())
    error_ = "cannot write frames file " + path_ + ": " + std::strerror(errno);
}

void FramesWriter::write(const TouchFrame& f) {
  const std::string line = frameToJson(f);
  if (!error_.empty() || bytes_ + line.size() + 1 > max_bytes_) {
    ++dropped_;
    return;
  }
  check(std::fprintf(file_, "%s\n", line.c_str()));
  bytes_ += line.size() + 1;
}

void FramesWriter::flush() {
  if (error_.empty()) check(std::fflush(file_));
}

void FramesWriter::close() {
  if (!file_) return;
  flush();
  if (std::fclose(file_) != 0 && error_.empty())
    error_ = "cannot write frames file " + path_ + ": " + std::strerror(errno);
  file_ = nullptr;
}

}  // namespace sticky::touch
