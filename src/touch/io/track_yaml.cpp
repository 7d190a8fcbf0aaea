#include "touch/io/track_yaml.h"

#include <stdexcept>

namespace sticky::touch {

using namespace sticky::yamlread;

TrackDef trackFromYaml(const Ctx& c, const YAML::Node& n) {
  checkKeys(c, n, {"rate_hz", "tilt_alpha", "source", "touches", "tilt"});
  TrackDef def;
  if (n["rate_hz"]) def.rate_hz = numberIn(c / "rate_hz", n["rate_hz"], 1, 10000);
  if (n["tilt_alpha"]) def.tilt_alpha = numberIn(c / "tilt_alpha", n["tilt_alpha"], 1e-6, 1);
  if (n["source"]) def.source = string(c / "source", n["source"]);
  if (n["touches"]) {
    const YAML::Node list = sequence(c / "touches", n["touches"]);
    for (size_t i = 0; i < list.size(); ++i) {
      const Ctx ci = (c / "touches")[i];
      const YAML::Node tn = list[i];
      checkKeys(ci, tn, {"id", "area", "ellipse", "keys"});
      TrackTouch tt;
      tt.id = static_cast<std::int32_t>(tn["id"] ? integer(ci / "id", tn["id"]) : long(i + 1));
      for (size_t j = 0; j < i; ++j)
        if (def.touches[j].id == tt.id) fail(ci / "id", tn["id"], "duplicate touch id");
      if (tn["area"]) tt.area = numberIn(ci / "area", tn["area"], 0, 1);
      if (tn["ellipse"]) {  // [width, height, angle_deg]: a 2Dblb contact ellipse, pad units
        const YAML::Node e = tn["ellipse"];
        if (!e.IsSequence() || e.size() != 3) fail(ci / "ellipse", e, "expected [width, height, angle_deg]");
        def.ellipse[tt.id] = {numberIn((ci / "ellipse")[0], e[0], 1e-6, 1), numberIn((ci / "ellipse")[1], e[1], 1e-6, 1),
                              numberIn((ci / "ellipse")[2], e[2], -360, 360) * M_PI / 180};
      }
      const YAML::Node keys = sequence(ci / "keys", tn["keys"]);
      if (keys.size() == 0) fail(ci / "keys", tn["keys"], "needs at least one key");
      for (size_t k = 0; k < keys.size(); ++k) {
        const Ctx ck = (ci / "keys")[k];
        const YAML::Node kn = keys[k];
        if (!kn.IsSequence() || kn.size() != 3) fail(ck, kn, "expected [t, u, v]");
        TrackKey key;
        key.t_s = numberIn(ck / "t", kn[0], 0, 1e6);
        key.u = numberIn(ck / "u", kn[1], 0, 1);
        key.v = numberIn(ck / "v", kn[2], 0, 1);
        if (k > 0 && !(key.t_s > tt.keys.back().t_s)) fail(ck / "t", kn[0], "times must increase");
        tt.keys.push_back(key);
      }
      def.touches.push_back(std::move(tt));
    }
  }
  if (n["tilt"]) {
    const YAML::Node list = sequence(c / "tilt", n["tilt"]);
    for (size_t k = 0; k < list.size(); ++k) {
      const Ctx ck = (c / "tilt")[k];
      const YAML::Node kn = list[k];
      if (!kn.IsSequence() || kn.size() != 2) fail(ck, kn, "expected [t, pitch]");
      TiltKey key;
      key.t_s = numberIn(ck / "t", kn[0], 0, 1e6);
      key.pitch_rad = numberIn(ck / "pitch", kn[1], -3.14159265358979, 3.14159265358979);
      if (k > 0 && !(key.t_s > def.tilt.back().t_s)) fail(ck / "t", kn[0], "times must increase");
      def.tilt.push_back(key);
    }
  }
  validateTrack(def);  // everything above already checked; kept as the single definition
  return def;
}

TrackDef loadTrackFile(const std::string& path) {
  return trackFromYaml(Ctx{path, ""}, loadFile(path));
}

}  // namespace sticky::touch
