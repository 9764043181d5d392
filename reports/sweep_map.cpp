// SVG of a sweep map. Cells sit on the distinct values in order (exact texts as tick labels), so
// a grid with uneven steps still draws as a regular table of cells.
#include "reports/sweep_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <stdexcept>

namespace singscope {

namespace {

struct Style {
  const char* verdict;
  const char* colour;
};
constexpr std::array<Style, 5> styles{{{"generic", "#2e9d4c"},
                                       {"non-generic", "#d43d2a"},
                                       {"conditional", "#f0a202"},
                                       {"undecided", "#9a9a9a"},
                                       {"degenerate", "#222222"}}};

const char* colour_of(const std::string& verdict) {
  for (const Style& s : styles)
    if (verdict == s.verdict) return s.colour;
  return "#ffffff";
}

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

/// The distinct values of one axis in increasing order, each with its text.
std::vector<std::pair<double, std::string>> distinct(const SweepMap& map, bool x) {
  std::map<std::string, double> by_text;
  for (const auto& p : map.points) by_text.emplace(x ? p.x_text : p.y_text, x ? p.x : p.y);
  std::vector<std::pair<double, std::string>> out;
  for (const auto& [text, value] : by_text) out.emplace_back(value, text);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

bool is_product_grid(const SweepMap& map) {
  std::set<std::pair<std::string, std::string>> pairs;
  for (const auto& p : map.points) pairs.emplace(p.x_text, p.y_text);
  return pairs.size() == map.points.size() &&
         pairs.size() == distinct(map, true).size() * distinct(map, false).size();
}

std::string render_sweep_map_svg(const SweepMap& map) {
  if (map.points.empty()) throw std::invalid_argument("a sweep map needs at least one point");
  const double left = 90, top = 50, plot = 420, legend_width = 190;
  const double width = left + plot + 30 + legend_width, height = top + plot + 80;
  std::string svg = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n",
      width, height);
  svg += fmt::format(
      "<text x=\"{}\" y=\"24\" font-size=\"15\">{}: verdict of each design ({} points)</text>\n",
      left, escape(map.title), map.points.size());
  const auto xs = distinct(map, true), ys = distinct(map, false);
  std::map<std::string, std::size_t> counts;
  for (const auto& p : map.points) ++counts[p.verdict];
  const std::size_t label_step_x = std::max<std::size_t>(1, xs.size() / 12),
                    label_step_y = std::max<std::size_t>(1, ys.size() / 16);
  if (is_product_grid(map)) {
    std::map<std::string, std::size_t> xi, yi;
    for (std::size_t i = 0; i < xs.size(); ++i) xi[xs[i].second] = i;
    for (std::size_t i = 0; i < ys.size(); ++i) yi[ys[i].second] = i;
    const double cw = plot / static_cast<double>(xs.size()),
                 ch = plot / static_cast<double>(ys.size());
    for (const auto& p : map.points) {
      const double x = left + cw * static_cast<double>(xi[p.x_text]);
      const double y = top + plot - ch * static_cast<double>(yi[p.y_text] + 1);
      svg += fmt::format(
          "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\" "
          "stroke=\"white\" stroke-width=\"0.5\"><title>{} = {}, {} = {}: {}</title></rect>\n",
          x, y, cw, ch, colour_of(p.verdict), escape(map.x_name), escape(p.x_text),
          escape(map.y_name), escape(p.y_text), p.verdict);
    }
    for (std::size_t i = 0; i < xs.size(); i += label_step_x)
      svg += fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\">{}</text>\n",
                         left + cw * (static_cast<double>(i) + 0.5), top + plot + 16,
                         escape(xs[i].second));
    for (std::size_t i = 0; i < ys.size(); i += label_step_y)
      svg +=
          fmt::format("<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\">{}</text>\n", left - 6,
                      top + plot - ch * (static_cast<double>(i) + 0.5) + 4, escape(ys[i].second));
  } else {
    const double x0 = xs.front().first, x1 = xs.back().first, y0 = ys.front().first,
                 y1 = ys.back().first;
    const auto px = [&](double v) { return left + (x1 > x0 ? (v - x0) / (x1 - x0) : 0.5) * plot; };
    const auto py = [&](double v) {
      return top + plot - (y1 > y0 ? (v - y0) / (y1 - y0) : 0.5) * plot;
    };
    svg += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n",
        left, top, plot, plot);
    for (const auto& p : map.points)
      svg += fmt::format(
          "<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"4\" fill=\"{}\"><title>{} = {}, {} = {}: "
          "{}</title>"
          "</circle>\n",
          px(p.x), py(p.y), colour_of(p.verdict), escape(map.x_name), escape(p.x_text),
          escape(map.y_name), escape(p.y_text), p.verdict);
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"start\">{}</text>\n", left,
                       top + plot + 16, escape(xs.front().second));
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", left + plot,
                       top + plot + 16, escape(xs.back().second));
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", left - 6,
                       top + plot, escape(ys.front().second));
    svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", left - 6,
                       top + 10, escape(ys.back().second));
  }
  svg += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"14\">{}</text>\n",
                     left + plot / 2, top + plot + 40, escape(map.x_name));
  svg += fmt::format(
      "<text x=\"20\" y=\"{0}\" text-anchor=\"middle\" font-size=\"14\" transform=\"rotate(-90 20 "
      "{0})\">"
      "{1}</text>\n",
      top + plot / 2, escape(map.y_name));
  double ly = top + 10;
  for (const Style& s : styles) {
    const auto it = counts.find(s.verdict);
    const std::size_t n = it == counts.end() ? 0 : it->second;
    svg += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"14\" fill=\"{}\"/>"
        "<text x=\"{}\" y=\"{}\">{} ({})</text>\n",
        left + plot + 30, ly, s.colour, left + plot + 50, ly + 12, s.verdict, n);
    ly += 22;
  }
  return svg + "</svg>\n";
}

}  // namespace singscope
