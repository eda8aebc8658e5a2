// render_svg (include/ninety/svg.h): orthographic projection, painter's
// algorithm, flat shading; obtuse triangles red, the others steel blue, back
// faces (seen from behind on open meshes) darker.
#include "ninety/svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <string>

#include "mesh/degrees.h"
#include "ninety/ninety.h"

namespace ninety {
namespace {

struct P3 {
  double x, y, z;
};

P3 sub(P3 a, P3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(P3 a, P3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
P3 cross(P3 a, P3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(P3 a) { return std::sqrt(dot(a, a)); }

// Largest corner angle of a triangle, degrees (180 for a degenerate one).
double largest_angle(P3 a, P3 b, P3 c) {
  const P3 p[3] = {a, b, c};
  double largest = 0;
  for (int i = 0; i < 3; ++i) {
    const P3 u = sub(p[(i + 1) % 3], p[i]), v = sub(p[(i + 2) % 3], p[i]);
    const double nu = norm(u), nv = norm(v);
    if (nu == 0 || nv == 0) return 180;
    const double cosine = std::max(-1.0, std::min(1.0, dot(u, v) / (nu * nv)));
    largest = std::max(largest, std::acos(cosine) * 180 / kPi);
  }
  return largest;
}

double smallest_angle(P3 a, P3 b, P3 c) {
  const P3 p[3] = {a, b, c};
  double smallest = 180;
  for (int i = 0; i < 3; ++i) {
    const P3 u = sub(p[(i + 1) % 3], p[i]), v = sub(p[(i + 2) % 3], p[i]);
    const double nu = norm(u), nv = norm(v);
    if (nu == 0 || nv == 0) return 0;
    const double cosine = std::max(-1.0, std::min(1.0, dot(u, v) / (nu * nv)));
    smallest = std::min(smallest, std::acos(cosine) * 180 / kPi);
  }
  return smallest;
}

// The camera: the up axis becomes screen y, then the azimuth turns about it
// and the elevation tilts toward the viewer (who looks along -z).
struct Camera {
  int up_axis;  // 0, 1, 2
  double ca, sa, ce, se;
  P3 view(const double* p) const {
    // Reorder so that the up axis is y, keeping a right-handed frame.
    P3 q;
    if (up_axis == 1) q = {p[0], p[1], p[2]};
    else if (up_axis == 2) q = {p[1], p[2], p[0]};
    else q = {p[2], p[0], p[1]};
    const P3 r = {ca * q.x + sa * q.z, q.y, -sa * q.x + ca * q.z};       // about y
    return {r.x, ce * r.y - se * r.z, se * r.y + ce * r.z};              // about x
  }
};

std::string fmt(const char* format, double a) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, a);
  return buffer;
}

std::string hex(double r, double g, double b) {
  auto c = [](double v) { return static_cast<int>(std::lround(std::max(0.0, std::min(255.0, v)))); };
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c(r), c(g), c(b));
  return buffer;
}

std::string escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '&') out += "&amp;";
    else if (ch == '<') out += "&lt;";
    else if (ch == '>') out += "&gt;";
    else if (ch == '"') out += "&quot;";
    else out += ch;
  }
  return out;
}

void check_panel(const SvgPanel& panel, std::size_t index) {
  const std::string which = "render_svg: panel " + std::to_string(index) + ": ";
  if (panel.V.size() % 3 != 0) throw Error(which + "V size is not a multiple of 3");
  if (panel.F.size() % 3 != 0) throw Error(which + "F size is not a multiple of 3");
  const std::size_t nv = panel.V.size() / 3;
  for (std::size_t i = 0; i < panel.F.size(); ++i)
    if (panel.F[i] < 0 || static_cast<std::size_t>(panel.F[i]) >= nv)
      throw Error(which + "face " + std::to_string(i / 3) + " refers to vertex " + std::to_string(panel.F[i]) +
                  ", which does not exist (0-based, " + std::to_string(nv) + " vertices)");
  for (double v : panel.V)
    if (!std::isfinite(v)) throw Error(which + "a vertex coordinate is not finite");
}

}  // namespace

std::string render_svg(const std::vector<SvgPanel>& panels, const SvgOptions& options) {
  if (panels.empty()) throw Error("render_svg: no mesh to draw");
  if (options.panel_width < 16 || options.panel_height < 16 || options.panel_width > 100000 ||
      options.panel_height > 100000)
    throw Error("render_svg: panel size must be 16..100000 pixels");
  const int up = options.up == 'x' ? 0 : options.up == 'y' ? 1 : options.up == 'z' ? 2 : -1;
  if (up < 0) throw Error(std::string("render_svg: up axis must be 'x', 'y' or 'z', not '") + options.up + "'");
  for (std::size_t i = 0; i < panels.size(); ++i) check_panel(panels[i], i);

  const double az = options.azimuth * kPi / 180, el = options.elevation * kPi / 180;
  const Camera camera{up, std::cos(az), std::sin(az), std::cos(el), std::sin(el)};

  // Project everything; a common scale, each panel centred on its own box.
  std::vector<std::vector<P3>> projected(panels.size());
  std::vector<std::array<double, 4>> boxes(panels.size());  // min x, max x, min y, max y
  double extent_x = 0, extent_y = 0;
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const std::size_t nv = panels[k].V.size() / 3;
    projected[k].resize(nv);
    std::array<double, 4> box = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < nv; ++i) {
      projected[k][i] = camera.view(&panels[k].V[3 * i]);
      box[0] = std::min(box[0], projected[k][i].x);
      box[1] = std::max(box[1], projected[k][i].x);
      box[2] = std::min(box[2], projected[k][i].y);
      box[3] = std::max(box[3], projected[k][i].y);
    }
    if (nv == 0) box = {0, 0, 0, 0};
    boxes[k] = box;
    extent_x = std::max(extent_x, box[1] - box[0]);
    extent_y = std::max(extent_y, box[3] - box[2]);
  }
  const double margin = 10;
  const double w = options.panel_width, h = options.panel_height;
  double scale = std::min((w - 2 * margin) / std::max(extent_x, 1e-300), (h - 2 * margin) / std::max(extent_y, 1e-300));
  if (!std::isfinite(scale) || scale <= 0) scale = 1;

  const bool has_text = options.summary || std::any_of(panels.begin(), panels.end(),
                                                       [](const SvgPanel& p) { return !p.caption.empty(); });
  const double title_h = options.title.empty() ? 0 : 30;
  const double text_h = has_text ? 44 : 0;
  const double total_w = w * static_cast<double>(panels.size());
  const double total_h = title_h + h + text_h;

  std::string svg;
  svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt("%.0f", total_w) + "\" height=\"" +
         fmt("%.0f", total_h) + "\" viewBox=\"0 0 " + fmt("%.0f", total_w) + " " + fmt("%.0f", total_h) + "\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  if (!options.title.empty())
    svg += "<text x=\"" + fmt("%.1f", total_w / 2) +
           "\" y=\"21\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"16\">" +
           escape(options.title) + "</text>\n";

  for (std::size_t k = 0; k < panels.size(); ++k) {
    const SvgPanel& panel = panels[k];
    const std::vector<P3>& p = projected[k];
    const std::size_t nf = panel.F.size() / 3;
    const double cx = (boxes[k][0] + boxes[k][1]) / 2, cy = (boxes[k][2] + boxes[k][3]) / 2;
    const double ox = w * static_cast<double>(k) + w / 2, oy = title_h + h / 2;

    // Back to front: the viewer is at +z.
    std::vector<std::size_t> order(nf);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::vector<double> depth(nf);
    std::size_t obtuse = 0;
    std::vector<unsigned char> bad(nf, 0);
    double min_angle = 180, max_angle = 0;
    for (std::size_t t = 0; t < nf; ++t) {
      const P3 a = p[static_cast<std::size_t>(panel.F[3 * t])], b = p[static_cast<std::size_t>(panel.F[3 * t + 1])],
               c = p[static_cast<std::size_t>(panel.F[3 * t + 2])];
      depth[t] = (a.z + b.z + c.z) / 3;
      const double largest = largest_angle(a, b, c);  // rotation keeps angles
      min_angle = std::min(min_angle, smallest_angle(a, b, c));
      max_angle = std::max(max_angle, largest);
      if (largest > options.max_angle + 1e-9) {
        bad[t] = 1;
        ++obtuse;
      }
    }
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return depth[i] < depth[j]; });

    svg += "<g stroke-linejoin=\"round\" stroke-width=\"" + fmt("%.2f", options.edges ? options.edge_width : 0.5) +
           "\">\n";
    for (std::size_t t : order) {
      const P3 a = p[static_cast<std::size_t>(panel.F[3 * t])], b = p[static_cast<std::size_t>(panel.F[3 * t + 1])],
               c = p[static_cast<std::size_t>(panel.F[3 * t + 2])];
      const P3 n = cross(sub(b, a), sub(c, a));
      const double len = norm(n);
      const double facing = len > 0 ? n.z / len : 0;  // > 0: front face
      const double shade = 0.35 + 0.65 * std::fabs(facing);
      const double back = facing < 0 ? 0.6 : 1.0;
      const std::array<double, 3> base = bad[t] ? std::array<double, 3>{235, 45, 35} : std::array<double, 3>{175, 198, 228};
      const std::string fill = hex(base[0] * shade * back, base[1] * shade * back, base[2] * shade * back);
      const std::string stroke = options.edges ? hex(base[0] * shade * back * 0.45, base[1] * shade * back * 0.45,
                                                     base[2] * shade * back * 0.45)
                                               : fill;  // same colour: hides the seams between polygons
      auto X = [&](const P3& q) { return fmt("%.1f", ox + (q.x - cx) * scale); };
      auto Y = [&](const P3& q) { return fmt("%.1f", oy - (q.y - cy) * scale); };
      svg += "<polygon points=\"" + X(a) + "," + Y(a) + " " + X(b) + "," + Y(b) + " " + X(c) + "," + Y(c) +
             "\" fill=\"" + fill + "\" stroke=\"" + stroke + "\"/>\n";
    }
    svg += "</g>\n";

    double text_y = title_h + h + 16;
    if (!panel.caption.empty()) {
      svg += "<text x=\"" + fmt("%.1f", ox) + "\" y=\"" + fmt("%.1f", text_y) +
             "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"14\">" + escape(panel.caption) +
             "</text>\n";
      text_y += 18;
    }
    if (options.summary) {
      std::string line = std::to_string(nf) + " triangles, " + std::to_string(obtuse) + " obtuse (> " +
                         fmt("%g", options.max_angle) + "\xC2\xB0)";
      if (nf > 0) line += ", angles " + fmt("%.3f", min_angle) + "\xE2\x80\x93" + fmt("%.3f", max_angle) + "\xC2\xB0";
      svg += "<text x=\"" + fmt("%.1f", ox) + "\" y=\"" + fmt("%.1f", text_y) +
             "\" text-anchor=\"middle\" font-family=\"sans-serif\" font-size=\"12\" fill=\"" +
             (obtuse > 0 ? "#b02418" : "#333333") + "\">" + escape(line) + "</text>\n";
    }
  }
  svg += "</svg>\n";
  return svg;
}

std::string render_svg(const std::vector<double>& V, const std::vector<std::int32_t>& F, const SvgOptions& options) {
  return render_svg(std::vector<SvgPanel>{SvgPanel{V, F, ""}}, options);
}

}  // namespace ninety
