#pragma once
// An 8-bit RGB raster with PNG output, colour maps and the annotations drawn
// on pictures: bitmap text, a viridis colour bar and a category legend.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dustsim::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

constexpr bool operator==(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// Row-major pixels, 3 bytes (r, g, b) each, top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;

  // Throws std::invalid_argument unless w >= 1 and h >= 1.
  Image(int w, int h, Rgb background);

  // Writes are clipped: a pixel outside the image is ignored, so shapes and
  // text may overlap the border.
  void set(int x, int y, Rgb c);
  // Throws std::out_of_range outside the image.
  Rgb get(int x, int y) const;
};

// Writes `path` atomically: the PNG goes to path + ".tmp", which is renamed
// onto `path` only when complete. Throws std::runtime_error naming the path
// and the reason; on failure no file is left under either name.
void write_png(const Image& image, const std::string& path);

// Matplotlib's viridis, interpolated from 17 control points; t is clamped to [0, 1].
Rgb viridis(double t);

// Matplotlib's "tab10" category colours: k = 0 blue, 1 orange, 2 green, 3 red, ...;
// cycles after 10 (negative k counts back from the end).
Rgb category_colour(int k);

// Fills the rectangle [x, x + w) x [y, y + h), clipped to the image.
void fill_rect(Image& image, int x, int y, int w, int h, Rgb colour);

// Built-in 5x7 bitmap font (with 2 rows of descender) for printable ASCII
// letters, digits and . , - + = ( ) / % : _ ; ! ? ' " [ ] < > * |.
// (x, y) is the top-left corner of the first character cell; '\n' starts a new
// line. Any other character is drawn as '?'. Each font pixel becomes a
// scale x scale block.
void draw_text(Image& image, int x, int y, const std::string& text, Rgb colour, int scale = 1);

// Size in pixels of what draw_text paints for `text` (the widest line, and
// all lines including the descender rows of the last).
int text_width(const std::string& text, int scale = 1);
int text_height(const std::string& text, int scale = 1);

// A vertical viridis bar filling [x, x + width) x [y, y + height), vmin at the
// bottom and vmax at the top, with a 1-pixel black frame just outside it, five
// tick labels ("{:.3g}") to its right and `label` above it. Leave about
// text_height("", text_scale) + 4 * text_scale pixels free above the bar and
// 50 * text_scale to its right. Throws std::invalid_argument for a
// non-positive size or a non-finite vmin or vmax.
void draw_colour_bar(Image& image, int x, int y, int width, int height, double vmin, double vmax,
                     const std::string& label, int text_scale = 1);

// One row per entry from (x, y) down: a framed square of the entry's colour
// and its label to the right.
void draw_legend(Image& image, int x, int y, const std::vector<std::pair<std::string, Rgb>>& entries,
                 int text_scale = 1);

}  // namespace dustsim::render
