// A small SVG renderer for pictures of meshes with their obtuse triangles
// highlighted: orthographic projection from an azimuth/elevation camera,
// flat Lambert shading, painter's algorithm (triangles sorted back to front
// by mean depth), one <polygon> per triangle. Several meshes can be drawn
// side by side with one common scale, e.g. a mesh before and after remesh().
// Standard library only; V and F as in <ninety/ninety.h>.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ninety {

struct SvgOptions {
  int panel_width = 420;    // pixels per panel
  int panel_height = 420;
  double azimuth = 30;      // degrees, rotation about the up axis
  double elevation = 20;    // degrees, camera above (+) or below (-) the horizon
  char up = 'y';            // the up axis of the mesh: 'x', 'y' or 'z'
  double max_angle = 90;    // triangles with an angle above this (+1e-9) are drawn red
  bool edges = true;        // draw triangle edges
  double edge_width = 0.35; // in pixels
  bool summary = true;      // a line "N triangles, K obtuse (> 90 deg), angles a..b" under each panel
  std::string title;        // over the whole picture; empty: none
};

struct SvgPanel {
  std::vector<double> V;        // n x 3 row-major
  std::vector<std::int32_t> F;  // m x 3 row-major, 0-based
  std::string caption;          // under the panel; empty: none
};

// The SVG document (UTF-8 text). Error for malformed arrays or options.
std::string render_svg(const std::vector<SvgPanel>& panels, const SvgOptions& options = {});
std::string render_svg(const std::vector<double>& V, const std::vector<std::int32_t>& F,
                       const SvgOptions& options = {});

}  // namespace ninety
