// The live loop and replay drive a session (session/session.h): these names keep the
// live code's words for it.
#pragma once

#include "session/session.h"

namespace sticky::live {

using LiveScene = session::Session;
using KeyBinding = session::KeyBinding;

}  // namespace sticky::live
