#include "common/plot/svg.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>

#include "common/core/error.hpp"

namespace tcf::plot {

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters other than tab / newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += ' ';
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string format_number(double value, int decimals) {
  if (!std::isfinite(value)) return "0";
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

namespace {

std::string style_attributes(const Style& style) {
  std::string out =
      fmt::format(" stroke=\"{}\" fill=\"{}\"", xml_escape(style.stroke), xml_escape(style.fill));
  if (style.stroke != "none") {
    out += fmt::format(" stroke-width=\"{}\"", format_number(style.stroke_width_px));
    out += " stroke-linejoin=\"round\" stroke-linecap=\"round\"";
  }
  if (!style.dash.empty()) out += fmt::format(" stroke-dasharray=\"{}\"", xml_escape(style.dash));
  if (style.opacity < 1.0) out += fmt::format(" opacity=\"{}\"", format_number(style.opacity, 3));
  return out;
}

std::string points_attribute(const std::vector<Px>& points) {
  std::string out;
  for (const Px& p : points) {
    if (!out.empty()) out += ' ';
    out += format_number(p.x) + "," + format_number(p.y);
  }
  return out;
}

}  // namespace

SvgDocument::SvgDocument(double width_px, double height_px, const std::string& title)
    : width_px_(width_px), height_px_(height_px), title_(title) {
  rect({0.0, 0.0}, width_px, height_px, Style{"none", "#ffffff"}, {{"class", "background"}});
}

void SvgDocument::element(const std::string& name, const std::string& geometry, const Style* style,
                          const Attrs& attrs, const std::string& content) {
  std::string out = "<" + name;
  for (const auto& [key, value] : attrs) out += fmt::format(" {}=\"{}\"", key, xml_escape(value));
  out += geometry;
  if (style != nullptr) out += style_attributes(*style);
  if (content.empty()) {
    out += "/>\n";
  } else {
    out += ">" + content + "</" + name + ">\n";
  }
  body_ += out;
}

void SvgDocument::line(Px a, Px b, const Style& style, const Attrs& attrs) {
  element("line",
          fmt::format(" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"", format_number(a.x),
                      format_number(a.y), format_number(b.x), format_number(b.y)),
          &style, attrs);
}

void SvgDocument::polyline(const std::vector<Px>& points, const Style& style, const Attrs& attrs) {
  element("polyline", fmt::format(" points=\"{}\"", points_attribute(points)), &style, attrs);
}

void SvgDocument::path(const std::vector<Px>& points, const Style& style, const Attrs& attrs,
                       bool closed) {
  std::string d;
  for (std::size_t i = 0; i < points.size(); ++i) {
    d += fmt::format("{}{} {} ", i == 0 ? "M" : "L", format_number(points[i].x),
                     format_number(points[i].y));
  }
  if (closed) d += "Z";
  while (!d.empty() && d.back() == ' ') d.pop_back();
  if (d.empty()) d = "M 0 0";
  element("path", fmt::format(" d=\"{}\"", d), &style, attrs);
}

void SvgDocument::polygon(const std::vector<Px>& points, const Style& style, const Attrs& attrs) {
  element("polygon", fmt::format(" points=\"{}\"", points_attribute(points)), &style, attrs);
}

void SvgDocument::circle(Px centre, double radius_px, const Style& style, const Attrs& attrs) {
  element("circle",
          fmt::format(" cx=\"{}\" cy=\"{}\" r=\"{}\"", format_number(centre.x),
                      format_number(centre.y), format_number(radius_px)),
          &style, attrs);
}

void SvgDocument::rect(Px top_left, double width_px, double height_px, const Style& style,
                       const Attrs& attrs) {
  element("rect",
          fmt::format(" x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"", format_number(top_left.x),
                      format_number(top_left.y), format_number(std::max(0.0, width_px)),
                      format_number(std::max(0.0, height_px))),
          &style, attrs);
}

void SvgDocument::text(Px anchor, const std::string& text, const TextStyle& style,
                       const Attrs& attrs) {
  static constexpr const char* kAnchors[] = {"start", "middle", "end"};
  std::string geometry = fmt::format(
      " x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"{}\" fill=\"{}\""
      " text-anchor=\"{}\"",
      format_number(anchor.x), format_number(anchor.y), format_number(style.size_px),
      xml_escape(style.fill), kAnchors[static_cast<int>(style.anchor)]);
  if (style.bold) geometry += " font-weight=\"bold\"";
  if (style.rotate_deg != 0.0) {
    geometry += fmt::format(" transform=\"rotate({} {} {})\"", format_number(style.rotate_deg),
                            format_number(anchor.x), format_number(anchor.y));
  }
  // An empty text element is still written (as <text .../>).
  element("text", geometry, nullptr, attrs, xml_escape(text));
}

void SvgDocument::arrow(Px a, Px b, const std::string& colour, double width_px, double head_px,
                        const Attrs& attrs) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double length = std::hypot(dx, dy);
  begin_group(attrs);
  if (length > 1e-9) {
    const double ux = dx / length;
    const double uy = dy / length;
    const double head = std::min(head_px, length);
    const Px base{b.x - ux * head, b.y - uy * head};
    line(a, base, Style{colour, "none", width_px});
    const double half = head * 0.45;
    polygon({b, {base.x - uy * half, base.y + ux * half}, {base.x + uy * half, base.y - ux * half}},
            Style{"none", colour});
  }
  end_group();
}

void SvgDocument::begin_group(const Attrs& attrs) {
  std::string out = "<g";
  for (const auto& [key, value] : attrs) out += fmt::format(" {}=\"{}\"", key, xml_escape(value));
  body_ += out + ">\n";
  ++open_groups_;
}

void SvgDocument::end_group() {
  if (open_groups_ == 0) return;
  body_ += "</g>\n";
  --open_groups_;
}

std::string SvgDocument::str() const {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\">\n",
      format_number(width_px_), format_number(height_px_));
  if (!title_.empty()) out += "<title>" + xml_escape(title_) + "</title>\n";
  out += body_;
  for (int i = 0; i < open_groups_; ++i) out += "</g>\n";
  out += "</svg>\n";
  return out;
}

void SvgDocument::save(const std::string& path) const {
  std::ofstream file(path, std::ios::binary);
  if (!file) throw InputError(path + ": cannot open for writing");
  file << str();
  if (!file) throw InputError(path + ": write failed");
}

}  // namespace tcf::plot
