#pragma once
// Renders a CloudScene without a window: the `render` command, screenshots at a chosen size, and
// the render tests. Needs an X display on Debian's VTK 9.1 (Xvfb in tests and CI).

#include <cstdint>
#include <string>
#include <vector>

#include "ui/render/CloudScene.h"

namespace lidarscope::ui {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;    ///< rows bottom to top (VTK's order), 3 bytes per pixel
  std::vector<std::uint8_t> alpha;  ///< one byte per pixel, 0 transparent; empty: opaque
};

/// Renders `scene` at width x height (multisampling off, so images repeat exactly). Transparent:
/// the background left out (alpha 0), the legends' blended text edges partly transparent, for
/// figures laid over other backgrounds. Throws std::runtime_error, naming the display, when no X
/// display opens (VTK would abort).
RgbImage renderOffscreen(CloudScene& scene, int width, int height, bool transparent = false);

struct OrbitTiming {
  double frameSeconds = 0.0;   ///< median frame while the camera orbits (the drawn points kept)
  double refineSeconds = 0.0;  ///< median selection, upload and frame at rest; 0: nothing to select
};
/// Interaction cost: renders `scene` once (upload), then `frames` times while orbiting the camera
/// by 5 degrees a frame, in one offscreen window; then as often, a step and the view's level of
/// detail refined for it (when the scene draws through a hierarchy).
OrbitTiming orbitTiming(CloudScene& scene, int width, int height, int frames);
/// Writes a PNG (RGBA when the image has alpha) atomically (temporary + rename). Throws
/// core::IoError.
void writePng(const RgbImage& image, const std::string& path);
/// Reads a PNG into RGB. Throws core::IoError.
RgbImage readPng(const std::string& path);

}  // namespace lidarscope::ui
