// @file svg.cpp: the plots of the report: per model, time per impact against error over the hard
// cases (log-log); for the scaling families, time per impact and generation time against the
// size N (linear N, log time).
#include <algorithm>

#include "report.hpp"

namespace impactgen_report {

namespace {

constexpr double kWidth = 940, kHeight = 500;
constexpr double kLeft = 80, kRight = 560, kTop = 50, kBottom = 440;

// text with &, < and > escaped for SVG
std::string xml_escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    if (ch == '&')
      out += "&amp;";
    else if (ch == '<')
      out += "&lt;";
    else if (ch == '>')
      out += "&gt;";
    else
      out += ch;
  }
  return out;
}

// A line segment as SVG.
std::string line(double x1, double y1, double x2, double y2, const std::string& stroke,
                 const std::string& extra = "") {
  return format("<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\"%s/>\n", x1, y1,
                x2, y2, stroke.c_str(), extra.c_str());
}

// The plotting area: x decades or a linear range, y decades.
struct Frame {
  bool log_x = true;
  double x0 = 0, x1 = 1;  // decades (log_x) or values
  int dy0 = 0, dy1 = 1;   // decades

  double X(double x) const {
    const double v = log_x ? std::log10(x) : x;
    return kLeft + (v - x0) / (x1 - x0) * (kRight - kLeft);
  }
  // values <= 0 are drawn on the bottom axis
  double Y(double y) const {
    const double l = y > 0 ? std::log10(y) : dy0;
    return kBottom - (l - dy0) / (dy1 - dy0) * (kBottom - kTop);
  }
};

// the decades [floor(log10 lo), ceil(log10 hi)], at least one
std::pair<int, int> decades(double lo, double hi) {
  const int d0 = static_cast<int>(std::floor(std::log10(lo)));
  return {d0, std::max(d0 + 1, static_cast<int>(std::ceil(std::log10(hi))))};
}

// the opening of an SVG document with its white background and title
std::string svg_open(const std::string& title) {
  std::string s = format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
      "viewBox=\"0 0 %.0f %.0f\" font-family=\"sans-serif\" font-size=\"12\">\n",
      kWidth, kHeight, kWidth, kHeight);
  s += format("<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", kWidth,
              kHeight);
  s += format("<text x=\"%.1f\" y=\"24\" font-size=\"15\" text-anchor=\"middle\">%s</text>\n",
              (kLeft + kRight) / 2, xml_escape(title).c_str());
  return s;
}

// 10^d as SVG text at (x, y)
std::string power_label(double x, double y, int d, const char* anchor) {
  return format(
      "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\">10<tspan dy=\"-6\" "
      "font-size=\"9\">%d</tspan></text>\n",
      x, y, anchor, d);
}

// the grid, ticks and tick labels of both axes, the frame and the axis titles
std::string axes(const Frame& f, const std::string& x_title, const std::string& y_title) {
  std::string s;
  if (f.log_x) {
    for (int d = static_cast<int>(f.x0); d <= static_cast<int>(f.x1); ++d) {
      const double x = f.X(std::pow(10.0, d));
      s += line(x, kTop, x, kBottom, "#dddddd") + line(x, kBottom, x, kBottom + 6, "black");
      s += power_label(x, kBottom + 20, d, "middle");
      for (int m = 2; m < 10 && d < f.x1; ++m) {
        const double xm = f.X(m * std::pow(10.0, d));
        s += line(xm, kBottom, xm, kBottom + 3, "black");
      }
    }
  } else {
    for (int v = static_cast<int>(std::ceil(f.x0)); v <= static_cast<int>(f.x1); ++v) {
      const double x = f.X(v);
      s += line(x, kTop, x, kBottom, "#dddddd") + line(x, kBottom, x, kBottom + 6, "black");
      s += format("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%d</text>\n", x, kBottom + 20,
                  v);
    }
  }
  const int y_step = (f.dy1 - f.dy0) > 12 ? 2 : 1;
  for (int d = f.dy0; d <= f.dy1; ++d) {
    const double y = f.Y(std::pow(10.0, d));
    s += line(kLeft, y, kRight, y, "#dddddd") + line(kLeft - 6, y, kLeft, y, "black");
    if ((d - f.dy0) % y_step == 0) s += power_label(kLeft - 9, y + 4, d, "end");
  }
  s += format(
      "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
      "stroke=\"black\"/>\n",
      kLeft, kTop, kRight - kLeft, kBottom - kTop);
  s += format("<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%s</text>\n",
              (kLeft + kRight) / 2, kBottom + 42, xml_escape(x_title).c_str());
  s += format(
      "<text x=\"20\" y=\"%.1f\" text-anchor=\"middle\" transform=\"rotate(-90 20 %.1f)\">%s"
      "</text>\n",
      (kTop + kBottom) / 2, (kTop + kBottom) / 2, xml_escape(y_title).c_str());
  return s;
}

// a point marker: a circle, or a square (float); filled or hollow
std::string marker(const std::string& color, bool square, double x, double y, bool filled) {
  const std::string fill = filled ? color : "white";
  if (square)
    return format(
        "<rect x=\"%.1f\" y=\"%.1f\" width=\"9\" height=\"9\" fill=\"%s\" stroke=\"%s\" "
        "stroke-width=\"1.5\"/>\n",
        x - 4.5, y - 4.5, fill.c_str(), color.c_str());
  return format(
      "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"5\" fill=\"%s\" stroke=\"%s\" stroke-width=\"1.5\"/>\n",
      x, y, fill.c_str(), color.c_str());
}

// a legend line right of the plot: a marker and its text
std::string legend_entry(double y, const std::string& color, bool square, bool filled,
                         const std::string& text) {
  const double x = kRight + 24;
  return marker(color, square, x, y, filled) +
         format("<text x=\"%.1f\" y=\"%.1f\">%s</text>\n", x + 12, y + 4, xml_escape(text).c_str());
}

// the color of a method: the strategies from a palette in their order, then fixed ones
std::string color_of(const Timings& t, const std::string& method) {
  static const char* const palette[] = {"#1b9e77", "#d95f02", "#1f78b4", "#b15928", "#6a3d9a"};
  static const std::map<std::string, std::string> fixed = {{"generic_qr_fixed", "#7570b3"},
                                                           {"generic_qr_dynamic", "#e7298a"},
                                                           {"dense_kkt_lu", "#66a61e"},
                                                           {"dense_kkt_partial_lu", "#a6761d"},
                                                           {"sympy", "#e6ab02"},
                                                           {"generic_lemke", "#e7298a"}};
  for (std::size_t i = 0; i < t.strategies.size(); ++i)
    if (method == "generated_" + t.strategies[i]) return palette[i % std::size(palette)];
  const auto it = fixed.find(method);
  return it == fixed.end() ? "#444444" : it->second;
}

// One method's point of the time-against-error plot.
struct PlotPoint {
  std::string label;
  std::string color;
  bool square = false;  // float (circle: double)
  double ns = kNaN, median = kNaN, worst = kNaN;
};

// the points of every method and scalar with hard-case errors and a time
std::vector<PlotPoint> error_points(const Report& r, const std::string& model) {
  std::vector<PlotPoint> points;
  for (const std::string scalar : {"double", "float"})
    for (const MethodInfo& m : methods(r.models)) {
      const ErrorStats* s = r.find_stats(model, m.key, scalar);
      const double ns = r.models.impact_ns(model, m.key, scalar);
      if (s == nullptr || s->errors.empty() || !std::isfinite(ns)) continue;
      std::string label = m.label + " (" + scalar + ")";
      if (s->not_ok > 0) label += format(", %d of %d not ok", s->not_ok, s->cases);
      points.push_back(
          {label, color_of(r.models, m.key), scalar == "float", ns, s->median(), s->worst()});
    }
  return points;
}

// One line of a scaling plot: a value per size.
struct Series {
  std::string label, color;
  bool dashed = false;
  std::vector<std::pair<double, double>> points;  // (N, value), value > 0
};

// a plot of several series against N, log y
std::string line_plot(const std::string& title, const std::string& y_title,
                      const std::vector<Series>& series) {
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = 0;
  for (const Series& s : series)
    for (const auto& [x, y] : s.points) {
      x_lo = std::min(x_lo, x);
      x_hi = std::max(x_hi, x);
      y_lo = std::min(y_lo, y);
      y_hi = std::max(y_hi, y);
    }
  if (!(y_hi > 0)) return "";
  Frame f;
  f.log_x = false;
  f.x0 = x_lo - 0.5;
  f.x1 = x_hi + 0.5;
  std::tie(f.dy0, f.dy1) = decades(y_lo, y_hi);
  std::string svg = svg_open(title) + axes(f, "N", y_title);
  double ly = kTop + 6;
  for (const Series& s : series) {
    if (s.points.empty()) continue;
    std::string path;
    for (const auto& [x, y] : s.points)
      path += format("%s%.1f,%.1f", path.empty() ? "" : " ", f.X(x), f.Y(y));
    svg += format("<polyline points=\"%s\" fill=\"none\" stroke=\"%s\" stroke-width=\"1.5\"%s/>\n",
                  path.c_str(), s.color.c_str(), s.dashed ? " stroke-dasharray=\"6,4\"" : "");
    for (const auto& [x, y] : s.points) svg += marker(s.color, s.dashed, f.X(x), f.Y(y), true);
    svg += legend_entry(ly, s.color, s.dashed, true, s.label);
    ly += 20;
  }
  return svg + "</svg>\n";
}

// one series of a family: the benchmark `name(model)`'s time (or counter) at every size
template <class Value>
Series family_series(const std::string& label, const std::string& color, bool dashed,
                     const std::vector<ScalingSize>& sizes, Value&& value) {
  Series s{label, color, dashed, {}};
  for (const ScalingSize& size : sizes) {
    const double v = value(size.model);
    if (v > 0 && std::isfinite(v)) s.points.emplace_back(size.size, v);
  }
  return s;
}

// time per impact of the one-contact routines of a family against N
std::string family_time_plot(const Report& r, const std::string& family,
                             const std::vector<ScalingSize>& sizes) {
  const Timings& t = r.scaling;
  std::vector<Series> series;
  for (const MethodInfo& m : methods(t)) {
    if (m.key.rfind("generated_", 0) != 0 && m.key != "generic_qr_dynamic" && m.key != "sympy")
      continue;
    series.push_back(family_series(
        m.label, color_of(t, m.key), false, sizes,
        [&](const std::string& model) { return t.impact_ns(model, m.key, "double"); }));
  }
  return line_plot(family + ": time per impact (first contact) against N",
                   format("ns per impact (median of %d repetitions)", t.bench.repetitions), series);
}

// time per impact of the cradles' impact sets against N (dashed: the generic Lemke path)
std::string set_time_plot(const Report& r, const std::string& family,
                          const std::vector<ScalingSize>& sizes) {
  const Timings& t = r.scaling;
  std::vector<Series> series;
  auto set_ns = [&](const std::string& model, const std::string& method) {
    const auto& sets = t.models.at(model).sets;
    return sets.empty() ? kNaN
                        : t.bench.ns("set/" + model + "/" + sets[0] + "/" + method + "/double");
  };
  for (const std::string& strategy : t.strategies)
    series.push_back(family_series(
        "generated, " + strategy, color_of(t, "generated_" + strategy), false, sizes,
        [&](const std::string& model) { return set_ns(model, "generated_" + strategy); }));
  series.push_back(
      family_series("multi_contact_impact (Lemke)", color_of(t, "generic_lemke"), true, sizes,
                    [&](const std::string& model) { return set_ns(model, "generic_lemke"); }));
  return line_plot(family + ": time per impact of the impact set against N",
                   "ns per impact (all contacts closing at once)", series);
}

// generation time against N: every strategy and sympy, one line style per family
std::string generation_plot(const Report& r,
                            const std::map<std::string, std::vector<ScalingSize>>& families) {
  const Timings& t = r.scaling;
  std::vector<Series> series;
  bool dashed = false;
  for (const auto& [family, sizes] : families) {
    for (const std::string& strategy : t.strategies)
      series.push_back(
          family_series(family + ": impactgen " + strategy, color_of(t, "generated_" + strategy),
                        dashed, sizes, [&](const std::string& model) {
                          return t.bench.ns("generate/" + model + "/" + strategy) / 1e6;
                        }));
    series.push_back(family_series(family + ": sympy", color_of(t, "sympy"), dashed, sizes,
                                   [&](const std::string& model) {
                                     const auto rec = r.scaling_sympy.find(model);
                                     return rec == r.scaling_sympy.end() || !rec->second.available
                                                ? kNaN
                                                : rec->second.cpu_seconds * 1e3;
                                   }));
    dashed = !dashed;
  }
  return line_plot("generation time against N", "generation time (ms, CPU)", series);
}

}  // namespace

// time per impact against median and worst error, log-log
std::string svg_model_plot(const Report& r, const std::string& model) {
  const std::vector<PlotPoint> points = error_points(r, model);
  if (points.empty()) return "";
  double x_lo = 1e300, x_hi = 0, y_lo = 1e300, y_hi = 0;
  for (const PlotPoint& p : points) {
    x_lo = std::min(x_lo, p.ns);
    x_hi = std::max(x_hi, p.ns);
    for (double e : {p.median, p.worst})
      if (e > 0) {
        y_lo = std::min(y_lo, e);
        y_hi = std::max(y_hi, e);
      }
  }
  y_lo = std::min(y_lo, unit_roundoff("double"));
  if (!(y_hi > 0)) y_hi = 1;
  Frame f;
  const auto [dx0, dx1] = decades(x_lo, x_hi);
  f.x0 = dx0;
  f.x1 = dx1;
  std::tie(f.dy0, f.dy1) = decades(y_lo, y_hi);
  std::string s = svg_open(model + ": time per impact against error over the hard cases");
  s += axes(f,
            format("time per impact (ns, median of %d repetitions, default parameters)",
                   r.models.bench.repetitions),
            "relative error |v - v_ref|_M / |v0|_M");
  for (const std::string scalar : {"double", "float"}) {  // the unit roundoffs
    const double u = unit_roundoff(scalar);
    if (std::log10(u) < f.dy0 || std::log10(u) > f.dy1) continue;
    s += line(kLeft, f.Y(u), kRight, f.Y(u), "#888888", " stroke-dasharray=\"5,4\"");
    s += format(
        "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\" fill=\"#555555\" "
        "font-size=\"10\">u (%s)</text>\n",
        kRight - 4, f.Y(u) - 4, scalar.c_str());
  }
  // filled = median, hollow = worst, joined by a line
  double ly = kTop + 6;
  for (const PlotPoint& p : points) {
    const double x = f.X(p.ns);
    s += line(x, f.Y(p.median), x, f.Y(p.worst), p.color);
    s += marker(p.color, p.square, x, f.Y(p.worst), false);
    s += marker(p.color, p.square, x, f.Y(p.median), true);
    s += legend_entry(ly, p.color, p.square, true, p.label);
    ly += 20;
  }
  s += legend_entry(ly + 10, "#444444", false, true, "median over the hard cases");
  s += legend_entry(ly + 30, "#444444", false, false, "worst over the hard cases");
  s += format(
      "<text x=\"%.1f\" y=\"%.1f\" font-size=\"10\">circle: double, square: float; ok cases "
      "only</text>\n",
      kRight + 18, ly + 54);
  return s + "</svg>\n";
}

// time and generation time against N for every family
std::vector<NamedSvg> svg_scaling_plots(const Report& r) {
  std::vector<NamedSvg> plots;
  const auto families = scaling_families(r.scaling);
  for (const auto& [family, sizes] : families) {
    plots.push_back({"scaling_" + family + "_time.svg", family + ": time per impact against N",
                     family_time_plot(r, family, sizes)});
    bool has_sets = false;
    for (const ScalingSize& s : sizes) has_sets |= !r.scaling.models.at(s.model).sets.empty();
    if (has_sets)
      plots.push_back({"scaling_" + family + "_set_time.svg",
                       family + ": impact set, time per impact against N",
                       set_time_plot(r, family, sizes)});
  }
  if (!families.empty())
    plots.push_back(
        {"scaling_generation.svg", "generation time against N", generation_plot(r, families)});
  return plots;
}

}  // namespace impactgen_report
