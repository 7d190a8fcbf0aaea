#include "mj/mj.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace sticky::mj {

ModelPtr loadModelFromString(const std::string& xml, const std::string& name) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0)
    throw std::runtime_error(name + ": cannot create in-memory model file");
  const int i = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char err[1024] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), err, sizeof(err));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(name + ": MuJoCo: " + err);
  if (err[0]) {
    mj_deleteModel(m);
    throw std::runtime_error(name + ": MuJoCo warning: " + err);
  }
  return ModelPtr(m);
}

namespace {
void warningToStderr(const char* msg) { std::fprintf(stderr, "sticky: MuJoCo warning: %s\n", msg); }
}  // namespace

void sendWarningsToStderr() { mju_user_warning = &warningToStderr; }

}  // namespace sticky::mj
