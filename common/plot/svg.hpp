#pragma once
// A small writer of standalone SVG 1.1 documents (xmlns set, no external references):
// lines, polylines, paths, circles, rectangles, polygons, text and groups, all in pixel
// coordinates (origin top left, y down). Map data to pixels with plot::Axes (axes.hpp).
// Text and attribute values are XML-escaped; numbers are written with at most 2 decimals.
#include <string>
#include <utility>
#include <vector>

namespace tcf::plot {

/// A point in pixel coordinates (x right, y down).
struct Px {
  double x = 0.0;
  double y = 0.0;
};

/// Presentation of a drawn element. Colours are SVG colour strings ("#1f77b4", "none").
struct Style {
  Style(std::string stroke_colour = "none", std::string fill_colour = "none", double width_px = 1.0,
        std::string dash_array = "", double opacity_01 = 1.0)
      : stroke(std::move(stroke_colour)),
        fill(std::move(fill_colour)),
        stroke_width_px(width_px),
        dash(std::move(dash_array)),
        opacity(opacity_01) {}
  std::string stroke;      ///< outline colour
  std::string fill;        ///< fill colour
  double stroke_width_px;  ///< outline width, >= 0
  std::string dash;        ///< stroke-dasharray, e.g. "4 2"; empty: solid
  double opacity;          ///< in [0, 1]
};

/// Extra attributes (class, id, data-*) attached to an element, written in order.
using Attrs = std::vector<std::pair<std::string, std::string>>;

enum class Anchor { kStart, kMiddle, kEnd };

/// Presentation of text.
struct TextStyle {
  TextStyle(double size = 12.0, std::string colour = "#222", Anchor text_anchor = Anchor::kStart,
            bool is_bold = false, double rotation_deg = 0.0)
      : size_px(size),
        fill(std::move(colour)),
        anchor(text_anchor),
        bold(is_bold),
        rotate_deg(rotation_deg) {}
  double size_px;     ///< font size, > 0
  std::string fill;   ///< text colour
  Anchor anchor;      ///< which end of the text sits at the anchor point
  bool bold;          ///< bold weight
  double rotate_deg;  ///< rotation about the anchor point, clockwise
};

/// Escapes &, <, >, " and ' for XML text and attribute values.
std::string xml_escape(const std::string& text);

/// A number as SVG writes it: fixed, at most `decimals` decimals, trailing zeros dropped.
std::string format_number(double value, int decimals = 2);

class SvgDocument {
 public:
  /// A width x height pixel canvas with a white background; `title` becomes <title>.
  SvgDocument(double width_px, double height_px, const std::string& title = "");

  double width_px() const { return width_px_; }
  double height_px() const { return height_px_; }

  void line(Px a, Px b, const Style& style, const Attrs& attrs = {});
  void polyline(const std::vector<Px>& points, const Style& style, const Attrs& attrs = {});
  /// A <path> through `points` ("M ... L ..."), closed with Z when `closed`.
  void path(const std::vector<Px>& points, const Style& style, const Attrs& attrs = {},
            bool closed = false);
  void polygon(const std::vector<Px>& points, const Style& style, const Attrs& attrs = {});
  void circle(Px centre, double radius_px, const Style& style, const Attrs& attrs = {});
  void rect(Px top_left, double width_px, double height_px, const Style& style,
            const Attrs& attrs = {});
  void text(Px anchor, const std::string& text, const TextStyle& style, const Attrs& attrs = {});
  /// A straight arrow from a to b with a filled head of `head_px` length at b.
  void arrow(Px a, Px b, const std::string& colour, double width_px, double head_px,
             const Attrs& attrs = {});

  /// Opens a <g> (with attrs); every element until end_group() goes inside it.
  void begin_group(const Attrs& attrs);
  void end_group();

  /// The whole document (XML declaration, <svg> root with xmlns and version 1.1).
  std::string str() const;
  /// Writes str() to `path`; throws tcf::InputError naming the file if it cannot.
  void save(const std::string& path) const;

 private:
  void element(const std::string& name, const std::string& geometry, const Style* style,
               const Attrs& attrs, const std::string& content = "");

  double width_px_;
  double height_px_;
  std::string title_;
  std::string body_;
  int open_groups_ = 0;
};

}  // namespace tcf::plot
