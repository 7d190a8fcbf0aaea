// The video writer given hostile paths and a dying encoder (issue 14, item 8): ffmpeg
// runs through posix_spawn with no shell; a path starting with '-' is a file, not an
// option; an encoder that fails is an exception we report, never a SIGPIPE death.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "render/video_writer.h"
#include "touch/input_error.h"

using namespace sticky;

TEST_CASE("video hostile 8: a missing folder is a usage error before anything runs", "[render][video][hostile]") {
  CHECK_THROWS_AS(render::checkVideoPath("/missing/x.mp4"), InputError);
  CHECK_THROWS_AS(render::checkVideoPath("/tmp"), InputError);  // a folder
  CHECK_NOTHROW(render::checkVideoPath("/tmp/sticky_ok.mp4"));
  try {
    render::checkVideoPath("/missing/x.mp4");
  } catch (const InputError& e) {
    CHECK(e.field() == "--video");
  }
}

TEST_CASE("video hostile 8: ffmpeg failing on /dev/full is an error, not SIGPIPE", "[render][video][hostile]") {
  // On main the first write after ffmpeg died killed the process (rc 141).
  render::VideoSettings vs;
  vs.width = 64, vs.height = 64, vs.fps = 10;
  std::vector<std::uint8_t> rgb(64 * 64 * 3, 128);
  bool failed = false;
  try {
    render::VideoWriter w("/dev/full", vs);
    for (int k = 0; k < 2000; ++k) w.write(rgb.data());
    w.close();
  } catch (const std::runtime_error& e) {
    failed = std::string(e.what()).find("ffmpeg") != std::string::npos;
  }
  CHECK(failed);
}

TEST_CASE("video hostile 8: a path starting with '-' is written as a file", "[render][video][hostile]") {
  // On main ffmpeg read "-x.mp4" as an option.
  char dir_template[] = "/tmp/sticky_video_XXXXXX";
  REQUIRE(mkdtemp(dir_template));
  const std::string dir = dir_template;
  char cwd[4096];
  REQUIRE(getcwd(cwd, sizeof cwd));
  REQUIRE(chdir(dir.c_str()) == 0);
  render::VideoSettings vs;
  vs.width = 64, vs.height = 64, vs.fps = 10;
  std::vector<std::uint8_t> rgb(64 * 64 * 3, 200);
  {
    render::VideoWriter w("-x.mp4", vs);
    for (int k = 0; k < 5; ++k) w.write(rgb.data());
    CHECK_NOTHROW(w.close());
  }
  struct stat st {};
  CHECK(stat("-x.mp4", &st) == 0);
  CHECK(st.st_size > 0);
  std::remove("-x.mp4");
  REQUIRE(chdir(cwd) == 0);
  rmdir(dir.c_str());
}
