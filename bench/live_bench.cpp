// Live suite: `sticky live` in a window on a private Xvfb, fed TUIO touches over
// loopback, as an operator's device would feed it; quiet, and beside one busy
// competing process (a shell spinning `while :; do :; done`). For the cloth and the
// teleop scene it reads the session's --stats and gives, per (scene, load):
//   latency  packet arrival on the socket -> the present of the first picture of a
//            state stepped after it (time_us = p50; error = p95, ms)
//   physics  step start after its due time (time_us = p50; error = 1 - real-time
//            factor, where the factor is steps x dt / wall time)
//   display  frames presented per second (time_us = the mean frame interval)
// The touches start kWarmupS after the window's first picture, so the quality steps
// the window takes at its start (quality.h) are behind it. Slow (~1 min): not in --quick.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "bench/bench.h"
#include "touch/tuio/tuio_writer.h"

extern char** environ;

namespace sticky::bench {

namespace {

constexpr double kWarmupS = 4;      // after the first picture, before the touches
constexpr double kTouchS = 10;      // touches sent for this long
constexpr double kTouchHz = 60;     // an iPad tracker's frame rate

bool exists(const std::string& p) {
  struct stat st;
  return ::stat(p.c_str(), &st) == 0;
}
std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
void sleepS(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

// A child process (stdout and stderr to /dev/null or a file), ended at destruction.
struct Proc {
  pid_t pid = -1;
  Proc(const std::vector<std::string>& argv, const std::string& extra_env, const std::string& err = "/dev/null") {
    std::vector<char*> av, ev;
    for (const auto& a : argv) av.push_back(const_cast<char*>(a.c_str()));
    av.push_back(nullptr);
    for (char** e = environ; *e; ++e)
      if (std::string(*e).rfind("DISPLAY=", 0) != 0) ev.push_back(*e);
    ev.push_back(const_cast<char*>(extra_env.c_str()));
    ev.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawnp(&pid, av[0], &fa, nullptr, av.data(), ev.data()) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&fa);
    if (pid < 0) throw std::runtime_error("cannot start " + argv[0]);
  }
  int wait() {
    int st = 0;
    if (pid > 0 && ::waitpid(pid, &st, 0) == pid) pid = -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128;
  }
  ~Proc() {
    if (pid > 0) ::kill(pid, SIGKILL), ::waitpid(pid, nullptr, 0);
  }
};

struct Measured {
  nlohmann::json stats;
  bool ok = false;
};

// One session: `sticky live --app app` on display `display` while touches circle the
// pad's middle (down 1.5 s, up 0.5 s); with `busy`, one spinning process beside it.
Measured session(const std::string& display, const std::string& app, bool busy, const std::string& dir) {
  const std::string stats = dir + "/" + app + (busy ? "_busy" : "_quiet") + ".json";
  const std::string info = dir + "/info_" + app + (busy ? "_busy" : "_quiet") + ".json";
  std::remove(stats.c_str());
  std::remove(info.c_str());
  const int port = 30000 + static_cast<int>(::getpid() % 20000);
  std::unique_ptr<Proc> spinner;
  if (busy) spinner = std::make_unique<Proc>(std::vector<std::string>{"sh", "-c", "while :; do :; done"}, "DISPLAY=");
  const double duration = kWarmupS + kTouchS + 1;
  char exe[4096] = {};
  if (::readlink("/proc/self/exe", exe, sizeof exe - 1) <= 0) return Measured{};
  Proc live({exe, "live", "--app", app, "--port", std::to_string(port), "--duration",
             std::to_string(duration + 20), "--stats", stats, "--info", info},
            "DISPLAY=" + display, dir + "/" + app + "_stderr.txt");
  Measured m;
  const auto t_start = std::chrono::steady_clock::now();
  while (!exists(info) && std::chrono::steady_clock::now() - t_start < std::chrono::seconds(30)) sleepS(0.05);
  if (!exists(info)) return m;
  sleepS(kWarmupS);
  touch::tuio::TuioSender tx(port);
  const int n = static_cast<int>(kTouchS * kTouchHz);
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
    const double t = k / kTouchHz, phase = std::fmod(t, 2.0);
    std::vector<touch::tuio::CursorOut> cur;
    if (phase < 1.5) {
      touch::tuio::CursorOut c;
      c.id = 1 + static_cast<int>(t / 2);
      c.x = static_cast<float>(0.5 + 0.15 * std::cos(2 * t));
      c.y = static_cast<float>(0.5 + 0.15 * std::sin(2 * t));
      cur.push_back(c);
    }
    tx.sendFrame("bench", k + 1, cur);
    std::this_thread::sleep_until(t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double>((k + 1) / kTouchHz)));
  }
  tx.sendFrame("bench", n + 1, {});
  sleepS(1);
  ::kill(live.pid, SIGTERM);
  if (live.wait() != 0 || !exists(stats)) return m;
  m.stats = nlohmann::json::parse(slurp(stats));
  m.ok = true;
  return m;
}

double num(const nlohmann::json& j, const char* k) { return j.contains(k) && j[k].is_number() ? j[k].get<double>() : std::nan(""); }

}  // namespace

std::vector<Row> runLiveBench(const SuiteOptions& opt) {
  std::vector<Row> rows;
  if (opt.quick) {
    std::fprintf(stderr, "sticky bench: live skipped in --quick (about a minute of live sessions)\n");
    return rows;
  }
  // A private X server on a display number nobody holds.
  std::string display;
  std::unique_ptr<Proc> xvfb;
  for (int d = 150 + static_cast<int>(::getpid() % 100); d < 400 && !xvfb; ++d) {
    if (exists("/tmp/.X" + std::to_string(d) + "-lock") || exists("/tmp/.X11-unix/X" + std::to_string(d))) continue;
    display = ":" + std::to_string(d);
    try {
      xvfb = std::make_unique<Proc>(std::vector<std::string>{"Xvfb", display, "-screen", "0", "1280x720x24", "-nolisten", "tcp"}, "DISPLAY=");
    } catch (const std::exception&) {
      std::fprintf(stderr, "sticky bench: live needs Xvfb (Debian xvfb): skipped\n");
      return rows;
    }
    for (int k = 0; k < 250 && !exists("/tmp/.X11-unix/X" + std::to_string(d)); ++k) sleepS(0.02);
    if (!exists("/tmp/.X11-unix/X" + std::to_string(d))) xvfb.reset();
  }
  if (!xvfb) {
    std::fprintf(stderr, "sticky bench: live: no Xvfb display could be started: skipped\n");
    return rows;
  }
  char tmpl[] = "/tmp/sticky_bench_live_XXXXXX";
  const std::string dir = ::mkdtemp(tmpl) ? tmpl : "/tmp";
  for (const std::string app : {"cloth", "teleop"})
    for (const bool busy : {false, true}) {
      const Measured m = session(display, app, busy, dir);
      const std::string load = busy ? "busy" : "quiet";
      if (!m.ok) {
        std::fprintf(stderr, "sticky bench: live %s %s did not complete (see %s)\n", app.c_str(), load.c_str(), dir.c_str());
        continue;
      }
      const nlohmann::json& s = m.stats;
      char common[256];
      std::snprintf(common, sizeof common, "app=%s load=%s quality=%d fps=%.1f rtf=%.4f dropped=%d", app.c_str(),
                    load.c_str(), s.value("quality_level", -1), num(s, "present_fps"), num(s, "real_time_factor"),
                    s.value("steps_dropped", -1));
      auto add = [&](const std::string& what, double us, double err, const std::string& unit, int iters,
                     const std::string& more) {
        Row r;
        r.suite = "live";
        r.case_name = what;
        r.impl = "sticky";
        r.size = s.value("height", 0);
        r.iterations = iters;
        r.time_us = us;
        r.sim_s = what == "physics" ? num(s, "dt_s") : 0;
        r.error = err;
        r.error_unit = unit;
        r.settings = std::string(common) + more;
        rows.push_back(r);
      };
      char more[160];
      std::snprintf(more, sizeof more, " latency_p95_ms=%.1f", num(s, "latency_p95_ms"));
      add("latency", 1000 * num(s, "latency_p50_ms"), num(s, "latency_p95_ms"), "ms_p95",
          static_cast<int>(s["latency_ms"].size()), more);
      std::snprintf(more, sizeof more, " late_p95_ms=%.2f late_max_ms=%.1f", num(s, "step_late_p95_ms"),
                    num(s, "step_late_max_ms"));
      add("physics", 1000 * num(s, "step_late_p50_ms"), 1 - num(s, "real_time_factor"), "1-rtf",
          s.value("steps", 0), more);
      std::snprintf(more, sizeof more, " render_ms=%.1f", num(s, "render_ms_mean"));
      add("display", 1e6 / num(s, "present_fps"), 0, "none", s.value("frames_presented", 0), more);
    }
  return rows;
}

}  // namespace sticky::bench
