// Running scenarios: determinism by bytes, and real MP4s checked with ffprobe.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <mujoco/mujoco.h>

#include "session/run.h"
#include "scenario/trace_header.h"
#include "scenario/verdict_overlay.h"
#include "scenario/scenario_file.h"
#include "test_files.h"

using namespace sticky::scenario;
using sticky::session::runScenario;

namespace {
const std::string kDir = std::string(STICKY_SOURCE_DIR) + "/scenarios/";

// Frame n of an MP4, decoded by ffmpeg to RGB bytes (top row first); empty on error.
std::vector<unsigned char> decodeFrame(const std::string& mp4, int n, int w, int h) {
  const std::string cmd = "ffmpeg -v error -i " + mp4 + " -vf 'select=eq(n\\," + std::to_string(n) +
                          ")' -vframes 1 -f rawvideo -pix_fmt rgb24 -";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::vector<unsigned char> rgb(static_cast<size_t>(w) * static_cast<size_t>(h) * 3);
  if (!p || std::fread(rgb.data(), 1, rgb.size(), p.get()) != rgb.size()) rgb.clear();
  return rgb;
}
}  // namespace

TEST_CASE("runs: the same file and seed give byte-identical results and traces", "[scenario][determinism]") {
  for (const char* f : {"cloth/translate.yaml", "cloth/tear.yaml"}) {
    INFO(f);
    const ScenarioDef def = loadScenario(kDir + f, 3);
    RunOptions o;
    o.trace_path = "test_trace_a.jsonl";
    const RunResult a = runScenario(def, o);
    o.trace_path = "test_trace_b.jsonl";
    const RunResult b = runScenario(def, o);
    CHECK(resultsToJson(a, false) == resultsToJson(b, false));
    const std::string ta = slurp("test_trace_a.jsonl"), tb = slurp("test_trace_b.jsonl");
    CHECK(ta.size() > 1000);
    CHECK(ta == tb);
  }
  std::remove("test_trace_a.jsonl");
  std::remove("test_trace_b.jsonl");
}

TEST_CASE("runs: a video has the right frame count and size (ffprobe)", "[scenario][video]") {
  const ScenarioDef def = loadScenario(kDir + "cloth/pinch_lift.yaml");
  RunOptions o;
  o.video_path = "test_scenario_video.mp4";
  o.width = 320;
  o.height = 180;
  o.fps = 10;
  const RunResult r = runScenario(def, o);
  // One frame at t = 0 and one every 1/fps up to the time limit, then the verdict held.
  const int expected = static_cast<int>(def.time_limit_s * o.fps + 1e-9) + 1 + static_cast<int>(kVerdictHoldS * o.fps + 0.5);
  CHECK(r.video_frames == expected);
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=codec_name,width,height,nb_read_frames -of csv=p=0 " + o.video_path;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  REQUIRE(p);
  char line[256] = "";
  REQUIRE(std::fgets(line, sizeof line, p.get()));
  CHECK(std::string(line) == "h264,320,180," + std::to_string(expected) + "\n");
  std::remove(o.video_path.c_str());
}

TEST_CASE("runs: teleop trace tips are MuJoCo's sites for the trace's qpos in the saved scene",
          "[scenario][teleop]") {
  ScenarioDef def = loadScenario(kDir + "teleop/gather_push_book.yaml");
  def.time_limit_s = 1.5;  // enough for the fingers to come down
  RunOptions o;
  o.trace_path = "test_teleop_trace.jsonl";
  o.save_scene_path = "test_teleop_scene.xml";
  const RunResult r = runScenario(def, o);
  CHECK(r.mujoco_warnings == 0);  // the physics never hit a MuJoCo limit
  char err[1000] = "";
  mjModel* m = mj_loadXML(o.save_scene_path.c_str(), nullptr, err, sizeof err);
  REQUIRE(m);
  mjData* d = mj_makeData(m);
  // The saved scene opens posed: a "start" keyframe, and the scenario's camera as the free camera.
  REQUIRE(m->nkey == 1);
  CHECK(std::string(mj_id2name(m, mjOBJ_KEY, 0)) == "start");
  for (int k = 0; k < 3; ++k) CHECK(m->stat.center[k] == Approx(def.camera.lookat[static_cast<size_t>(k)]));
  CHECK(1.5 * m->stat.extent == Approx(def.camera.distance));
  CHECK(m->vis.global.azimuth == Approx(def.camera.azimuth_deg));
  std::vector<double> key(m->key_qpos, m->key_qpos + m->nq);
  std::ifstream in(o.trace_path);
  std::string line;
  int lines = 0;
  double worst = 0, key_to_first_step = 0;
  // The header names every qpos entry by the saved scene's joints.
  REQUIRE(std::getline(in, line));
  const auto header = nlohmann::json::parse(line);
  CHECK(header.at("header") == "sticky trace");
  const auto names = header.at("qpos").get<std::vector<std::string>>();
  REQUIRE(static_cast<int>(names.size()) == m->nq);
  CHECK(names == qposNames(m));
  CHECK(std::find(names.begin(), names.end(), "joint0") == names.end());  // every joint has its name
  while (std::getline(in, line)) {
    CHECK(line.rfind("{\"t\":", 0) == 0);  // a step line starts with its time
    const auto j = nlohmann::json::parse(line);
    const auto q = j.at("qpos").get<std::vector<double>>();
    REQUIRE(static_cast<int>(q.size()) == m->nq);
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = q[static_cast<size_t>(i)];
    if (lines == 0)
      for (int i = 0; i < m->nq; ++i)
        key_to_first_step = std::max(key_to_first_step, std::fabs(q[static_cast<size_t>(i)] - key[static_cast<size_t>(i)]));
    mj_kinematics(m, d);
    for (const auto& [finger, p] : j.at("tips").items()) {
      static const std::map<std::string, std::string> kSite = {
          {"thumb", "rh_thtip"}, {"index", "rh_fftip"}, {"middle", "rh_mftip"}, {"ring", "rh_rftip"}, {"little", "rh_lftip"}};
      const int site = mj_name2id(m, mjOBJ_SITE, kSite.at(finger).c_str());
      REQUIRE(site >= 0);
      for (int k = 0; k < 3; ++k) worst = std::max(worst, std::fabs(d->site_xpos[3 * site + k] - p[static_cast<size_t>(k)].get<double>()));
    }
    ++lines;
  }
  CHECK(lines == 75);  // one per 50 Hz control step
  CHECK(key_to_first_step < 0.05);  // one 20 ms control step from the key's pose (rad, m)
  CHECK(worst < 1e-9);  // the same computation on the same numbers, through a text file
  mj_deleteData(d);
  mj_deleteModel(m);
  std::remove(o.trace_path.c_str());
  std::remove(o.save_scene_path.c_str());
}

TEST_CASE("runs: teleop trace lines mark the refused IK steps that refused_fraction counts", "[scenario][teleop]") {
  // fold_towel seed 0 has refused steps (its fingertips press toward targets under the
  // table top). Each trace line with ik_refused is one of them; the results' fraction and
  // longest run are those of the marked lines.
  ScenarioDef def = loadScenario(kDir + "teleop/fold_towel.yaml", 0);
  Criterion longest_refused;
  longest_refused.measure = "longest_refused_s";
  longest_refused.max = 1e9;
  longest_refused.name = "longest_refused_s";
  def.criteria.push_back(longest_refused);
  RunOptions o;
  o.trace_path = "test_refused_trace.jsonl";
  const RunResult r = runScenario(def, o);
  std::ifstream in(o.trace_path);
  std::string line;
  REQUIRE(std::getline(in, line));  // the header
  int lines = 0, marked = 0, run = 0, longest = 0;
  double t_first = 0, dt = 0;  // the control step, from the trace's first two lines
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    if (lines == 0) t_first = j["t"].get<double>();
    if (lines == 1) dt = j["t"].get<double>() - t_first;
    ++lines;
    if (j.contains("ik_refused")) {
      CHECK(j["ik_refused"] == true);
      ++marked;
      longest = std::max(longest, ++run);
    } else {
      run = 0;
    }
  }
  std::remove(o.trace_path.c_str());
  REQUIRE(r.refused_fraction.has_value());
  REQUIRE(marked > 0);
  CHECK(*r.refused_fraction == Approx(static_cast<double>(marked) / lines));
  const auto c = std::find_if(r.criteria.begin(), r.criteria.end(),
                              [](const CriterionResult& x) { return x.name == "longest_refused_s"; });
  REQUIRE(c != r.criteria.end());
  REQUIRE(dt > 0);
  CHECK(c->value == Approx(longest * dt));
}

TEST_CASE("runs: a cloth scenario's saved scene is its backdrop, with the camera, and says so", "[scenario][cloth]") {
  const ScenarioDef def = loadScenario(kDir + "cloth/drape.yaml");
  RunOptions o;
  o.save_scene_path = "test_cloth_scene.xml";
  runScenario(def, o);
  std::ifstream in(o.save_scene_path);
  std::stringstream text;
  text << in.rdbuf();
  CHECK_THAT(text.str(), Catch::Contains("not a MuJoCo body"));
  char err[1000] = "";
  mjModel* m = mj_loadXML(o.save_scene_path.c_str(), nullptr, err, sizeof err);
  REQUIRE(m);
  CHECK(m->ngeom >= 2);  // the floor and the scene's sphere
  CHECK(m->stat.center[0] == Approx(def.camera.lookat[0]));
  mj_deleteModel(m);
  std::remove(o.save_scene_path.c_str());
}

TEST_CASE("runs: MuJoCo warnings go into the results and the verdict", "[scenario]") {
  RunResult r;
  r.scenario = "x";
  r.mujoco_warnings = 3;
  const RunResult back = resultsFromJson(resultsToJson(r));
  CHECK(back.mujoco_warnings == 3);
  CHECK(verdictLine(r).find("[3 MuJoCo warnings") != std::string::npos);
  r.mujoco_warnings = 0;
  CHECK(verdictLine(r).find("MuJoCo") == std::string::npos);
  CHECK(nlohmann::json::parse(resultsToJson(r)).at("mujoco_warnings") == 0);
}

TEST_CASE("runs: a cloth video draws the scripted operator's touches as dots, as replay videos do", "[scenario][video][cloth]") {
  // Two fingers pinch a small cloth and raise it 15 cm: the fingers' disks rise with
  // the cloth while the touches slide up the pad, so the touch dots (white, on the
  // region plane) come out from under the disks and travel +y, seen from the side.
  const std::string yaml = "test_touch_dots." + std::to_string(getpid()) + ".yaml";
  {
    std::ofstream f(yaml);
    f << "name: touch_dots\napp: cloth\ntime_limit: 1.6\n"
         "scene:\n  cloths:\n    - {center: [0, 0], size: [0.12, 0.12], particles: [12, 12]}\n"
         "operator:\n  - wait: 0.3\n  - down: {a: [-0.012, 0.0], b: [0.012, 0.0]}\n  - wait: 0.1\n"
         "  - raise: {fingers: [a, b], dz: 0.15, duration: 1.0}\n  - wait: 0.2\n"
         "success:\n  - {measure: finite, min: 1}\n"
         "camera: {lookat: [0, 0.07, 0.04], distance: 0.6, azimuth: 0, elevation: -45}\n";
  }
  RunOptions o;
  o.video_path = "test_touch_dots." + std::to_string(getpid()) + ".mp4";
  o.width = 640;
  o.height = 360;
  o.fps = 10;
  o.shadows = false;
  runScenario(loadScenario(yaml), o);
  // Frame k is t = k / 10 s: frame 2 before the touch-down, 8 mid-raise, 14 raised.
  const auto before = decodeFrame(o.video_path, 2, o.width, o.height);
  REQUIRE(!before.empty());
  // The dots: pixels near white that were not near white before the touch-down, below
  // the text block at the top left. Their count and mean column.
  const auto dots = [&](int frame) {
    const auto rgb = decodeFrame(o.video_path, frame, o.width, o.height);
    REQUIRE(!rgb.empty());
    const auto white = [](const std::vector<unsigned char>& im, size_t i) {
      return im[i] > 200 && im[i + 1] > 200 && im[i + 2] > 200;
    };
    int n = 0;
    double sum_x = 0;
    for (int y = o.height / 4; y < o.height; ++y)
      for (int x = 0; x < o.width; ++x) {
        const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(o.width) + static_cast<size_t>(x)) * 3;
        if (white(rgb, i) && !white(before, i)) ++n, sum_x += x;
      }
    return std::pair<int, double>{n, n ? sum_x / n : 0.0};
  };
  const auto [n8, x8] = dots(8);
  const auto [n14, x14] = dots(14);
  INFO("white pixels: " << n8 << " at column " << x8 << ", then " << n14 << " at column " << x14);
  // Two 1 cm spheres 0.6 m away cover ~20 pixels at 640x360 (measured 18..21).
  CHECK(n8 >= 8);
  CHECK(n14 >= 8);
  CHECK(n14 < 100);       // dots, not a changed picture
  CHECK(x14 < x8 - 30);   // travelling +y (to the left, seen from -x) with the touches
  // The status block is the live window's and replay's (the cloth session's), under the
  // scenario's name: 14 lines of white names at the top left (scenario, t, mode, lift /
  // top only, finger radius, tear threshold, create, contact, tearing, repulsion,
  // touch plane, touches / fingers, cloths / pins, camera). Counted as bands of rows with text pixels in the names'
  // column (light gray, every channel about 180; the translucent box over the floor is
  // at most about 157), gaps of up to 3 rows (an i's dot) bridged. The run's old block
  // had 3.
  {
    const auto rgb = decodeFrame(o.video_path, 8, o.width, o.height);
    int bands = 0, gap = 99;
    for (int y = 0; y < o.height; ++y) {
      bool bright = false;
      for (int x = 4; x < 125 && !bright; ++x) {
        const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(o.width) + static_cast<size_t>(x)) * 3;
        bright = rgb[i] > 168 && rgb[i + 1] > 168 && rgb[i + 2] > 168;
      }
      if (bright && gap > 3) ++bands;
      gap = bright ? 0 : gap + 1;
    }
    CHECK(bands == 14);
  }
  std::remove(yaml.c_str());
  std::remove(o.video_path.c_str());
}
