// LoopStats: quantiles, the end-of-session line and the --stats file (docs/formats.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "live/live_loop.h"
#include "live/quality.h"

namespace sticky::live {

namespace {
template <class T>
double quantile(const std::vector<T>& x, double q) {
  if (x.empty()) return std::nan("");
  std::vector<T> v = x;
  std::sort(v.begin(), v.end());
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  return static_cast<double>(v[k]);
}
nlohmann::ordered_json numberOrNull(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}
}  // namespace

// q = 1 is the exact largest sample (kept apart from the thinned ones).
double LoopStats::latencyQuantile(double q) const {
  return q >= 1 && !latency_ms.empty() ? latency_ms.max() : quantile(latency_ms.values(), q);
}
double LoopStats::latenessQuantile(double q) const {
  return q >= 1 && !lateness_ms.empty() ? lateness_ms.max() : quantile(lateness_ms.values(), q);
}

std::string LoopStats::summary() const {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "%s %.1f s wall, %.1f s simulated, %llu steps (%llu dropped, real-time factor %.3f, late p95 %.1f ms), "
                "%llu frames rendered (%.1f ms), %llu presented (%.1f fps, %.1f ms), %llu video frames, "
                "latency p50 %.1f ms p95 %.1f ms (%zu), quality %s",
                windowed ? "window" : "headless", wall_s, sim_s, static_cast<unsigned long long>(steps),
                static_cast<unsigned long long>(steps_dropped), realTimeFactor(), latenessQuantile(0.95),
                static_cast<unsigned long long>(frames_rendered), render_ms_mean,
                static_cast<unsigned long long>(frames_presented), presentFps(), present_ms_mean,
                static_cast<unsigned long long>(video_frames), latencyQuantile(0.5), latencyQuantile(0.95),
                static_cast<size_t>(latency_ms.count()), QualityGovernor::levelName(quality_level).c_str());
  return buf;
}

void LoopStats::writeJson(const std::string& path, const LoopSettings& s) const {
  nlohmann::ordered_json j;
  j["windowed"] = windowed;
  j["width"] = width > 0 ? width : s.width;  // the picture's size at the end (after a resize)
  j["height"] = height > 0 ? height : s.height;
  j["wall_s"] = wall_s;
  j["sim_s"] = sim_s;
  j["dt_s"] = dt_s;
  j["steps"] = steps;
  j["steps_dropped"] = steps_dropped;
  j["real_time_factor"] = realTimeFactor();
  j["step_late_p50_ms"] = numberOrNull(latenessQuantile(0.5));
  j["step_late_p95_ms"] = numberOrNull(latenessQuantile(0.95));
  j["step_late_max_ms"] = numberOrNull(latenessQuantile(1.0));
  j["frames_rendered"] = frames_rendered;
  j["frames_presented"] = frames_presented;
  j["present_fps"] = presentFps();
  j["render_ms_mean"] = render_ms_mean;
  j["present_ms_mean"] = present_ms_mean;
  j["present_shared_memory"] = shared_memory;
  j["capture_ms_mean"] = capture_ms_mean;
  j["video_frames"] = video_frames;
  j["video_timing"] = "vfr";  // each frame at the time it was shown (docs/formats.md)
  j["touch_frames"] = touch_frames;
  j["actions"] = actions;
  j["latency_ms"] = latency_ms.values();
  j["latency_count"] = latency_ms.count();    // every sample; latency_ms holds every
  j["latency_stride"] = latency_ms.stride();  // latency_stride-th of them (1 until thinned)
  j["latency_p50_ms"] = numberOrNull(latencyQuantile(0.5));
  j["latency_p95_ms"] = numberOrNull(latencyQuantile(0.95));
  j["latency_wait_p50_ms"] = numberOrNull(quantile(latency_wait_ms.values(), 0.5));
  j["latency_wait_p95_ms"] = numberOrNull(quantile(latency_wait_ms.values(), 0.95));
  j["quality_level"] = quality_level;
  j["quality"] = QualityGovernor::levelName(quality_level);
  j["multisample"] = multisample;
  nlohmann::ordered_json qc = nlohmann::ordered_json::array();
  for (const QualityChange& c : quality_changes)
    qc.push_back({{"t_s", c.t_s}, {"level", c.level}, {"quality", QualityGovernor::levelName(c.level)},
                  {"fps_before", c.fps_before}});
  j["quality_changes"] = qc;
  j["screenshots"] = screenshots;
  std::ofstream out(path);
  out << j.dump() << '\n';
}

}  // namespace sticky::live
