// Scripted touch tracks from YAML:
//
//   rate_hz: 60          # optional, sampling rate of the simulated pad
//   tilt_alpha: 0.1      # optional, eq. 3.6 filter factor
//   source: script       # optional, the frames' source name
//   touches:
//     - id: 1            # session id reported in frames, unique
//       area: 0.002      # optional contact area (fraction of the pad)
//       ellipse: [0.04, 0.3, 0]  # optional 2Dblb contact ellipse: width, height (pad units), angle (deg, +u towards +v)
//       keys:            # [t, u, v]: seconds, pad coordinates in [0, 1]
//         - [0.0, 0.5, 0.5]
//         - [1.0, 0.7, 0.5]
//   tilt:                # optional: [t, pitch in radians]
//     - [0.0, 0.0]
//     - [2.0, 0.3]
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "touch/io/yaml_read.h"
#include "touch/track.h"

namespace sticky::touch {

// Reads a track from a YAML node (a whole file, or a part of a scenario).
TrackDef trackFromYaml(const yamlread::Ctx& ctx, const YAML::Node& node);
TrackDef loadTrackFile(const std::string& path);

}  // namespace sticky::touch
