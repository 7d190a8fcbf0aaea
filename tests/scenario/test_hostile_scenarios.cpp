// Hostile scenario files (issue 14): each is refused while it is read, before
// anything is allocated, with the file, line and field named. Each case names the
// issue item it guards; each was accepted (or crashed, or ate memory) on main ff98d13.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <fstream>
#include <string>

#include "scenario/scenario_file.h"
#include "touch/input_error.h"

using namespace sticky;
using namespace sticky::scenario;

namespace {

std::string writeTemp(const std::string& text) {
  // One file per test process (ctest runs cases as processes, two at a time).
  const std::string name = "/tmp/sticky_hostile_scenario." + std::to_string(getpid()) + ".yaml";
  std::ofstream(name, std::ios::binary) << text;
  return name;
}

const std::string kHead = "name: x\napp: cloth\n";
const std::string kOk = "success:\n  - {measure: finite, min: 1}\n";

// Loads `text`; requires an InputError at `line` whose field starts with `field`.
void requireRefused(const std::string& text, int line, const std::string& field, const Budgets& b = {}) {
  const std::string path = writeTemp(text);
  try {
    loadScenario(path, std::nullopt, b);
    FAIL("accepted");
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.file() == path);
    CHECK(e.line() == line);
    CHECK(e.field().rfind(field, 0) == 0);
    const std::string what = e.what();
    for (char c : what) CHECK_FALSE((static_cast<unsigned char>(c) < 0x20));  // nothing raw reaches a terminal
  }
}

}  // namespace

TEST_CASE("hostile 1/14: a scenario name that is not UTF-8 or holds escapes is refused at its line", "[scenario][hostile]") {
  // On main the run went ahead and its results were lost at the end (JSON threw);
  // an escape sequence reached the terminal in the verdict line.
  requireRefused("name: \"bad\xff\"\napp: cloth\n" + kOk, 1, "");
  requireRefused("name: \"a\\e]0;x\\a\"\napp: cloth\n" + kOk, 1, "name");
}

TEST_CASE("hostile 3: a track that asks for 10^10 samples is refused before sampling", "[scenario][hostile]") {
  // On main it was sampled up front: 6 GB, then bad_alloc.
  requireRefused(kHead + "track:\n  rate_hz: 10000\n  touches:\n    - id: 1\n      keys: [[0, 0.5, 0.5], [1e6, 0.6, 0.5]]\n" + kOk,
                 4, "track");
  // The tilt filter's settling time at alpha = 1e-6 is 14 million samples.
  requireRefused(kHead + "track:\n  tilt_alpha: 1e-6\n  tilt: [[0, 0.1]]\n" + kOk, 4, "track");
}

TEST_CASE("hostile 10: object names cannot reach the file system or a regex", "[scenario][hostile]") {
  const std::string head = "name: x\napp: teleop\nscene:\n  robot: true\n  table: true\n  objects:\n";
  requireRefused(head + "    - {name: ../table}\n" + kOk, 7, "scene.objects[0].name");
  requireRefused(head + "    - {name: \"cup(\"}\n" + kOk, 7, "scene.objects[0].name");
  requireRefused(head + "    - {name: no_such_object}\n" + kOk, 7, "scene.objects[0].name");
}

TEST_CASE("hostile 11: budgets refuse what would eat the machine, each at its line", "[scenario][hostile]") {
  std::string cloths = kHead + "scene:\n  cloths:\n";
  for (int i = 0; i < 40; ++i) cloths += "    - {particles: [512, 512]}\n";
  requireRefused(cloths + kOk, 6, "scene.cloths[1].particles");  // 2 x 512^2 > 300 000
  requireRefused(kHead + "time_limit: 36000\n" + kOk, 3, "time_limit");
  std::string waits = kHead + "operator:\n";
  for (int i = 0; i < 50; ++i) waits += "  - wait: 0.1\n";
  Budgets few;
  few.max_steps = 20;
  requireRefused(waits + kOk, 4, "operator", few);
  // Aliases: each level doubles; 2^24 nodes from a file of a few lines.
  std::string bomb = kHead + "description: x\nrandom:\n  a0: &a0 [1, 2]\n";
  for (int i = 1; i <= 24; ++i)
    bomb += "  a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) + ", *a" +
            std::to_string(i - 1) + "]\n";
  requireRefused(bomb + kOk, 20, "");  // where the expanded count passes 200 000
  Budgets tiny;
  tiny.yaml.max_bytes = 10;
  requireRefused(kHead + kOk, 1, "size", tiny);
}

TEST_CASE("hostile 12: values that pass a type check but break the run are refused", "[scenario][hostile]") {
  const std::string sc = kHead + "scene:\n";
  requireRefused(sc + "  shapes:\n    - {type: sphere, center: [0, 0, 0], radius: 1e300}\n" + kOk, 5, "scene.shapes[0].radius");
  requireRefused(sc + "  cloths:\n    - {mass: 1e300}\n" + kOk, 5, "scene.cloths[0].mass");
  requireRefused(sc + "  cloths:\n    - {mass: 1e-300}\n" + kOk, 5, "scene.cloths[0].mass");
  requireRefused(sc + "  cloths:\n    - {center: [1e300, 0]}\n" + kOk, 5, "scene.cloths[0].center[0]");
  requireRefused(kHead + "success:\n  - {measure: finite, min: 1, cloth: 99999999999}\n", 4, "success[0].cloth");
}

TEST_CASE("hostile 13: keys that are not strings, deep nesting, duplicates and binary are named", "[scenario][hostile]") {
  // On main: "bad conversion", "bad file", the first duplicate silently won, bytes echoed raw.
  requireRefused(kHead + "random:\n  [a, b]: [0, 1]\n" + kOk, 4, "");
  std::string deep = kHead + "description: ";
  deep += std::string(200, '[') + std::string(200, ']');
  requireRefused(deep + "\n" + kOk, 3, "");
  requireRefused(kHead + "time_limit: 2\ntime_limit: 3\n" + kOk, 4, "time_limit");
  requireRefused(kHead + "time_limit: \"\x1b[2J\"\n" + kOk, 3, "time_limit");
}

TEST_CASE("hostile 17: moving or lifting a finger that was never put down is refused", "[scenario][hostile]") {
  requireRefused(kHead + "operator:\n  - move: {to: {a: [0, 0]}, duration: 1}\n" + kOk, 4, "operator[0].move");
  requireRefused(kHead + "operator:\n  - down: {a: [0, 0]}\n  - up: b\n" + kOk, 5, "operator[1].up");
}
