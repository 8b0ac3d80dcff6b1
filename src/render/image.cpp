#include "render/image.hpp"

#include <png.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include <fmt/core.h>

namespace dustsim::render {

Image::Image(int w, int h, Rgb background) : width(w), height(h) {
  if (w < 1 || h < 1) {
    throw std::invalid_argument(fmt::format("Image: size {}x{}: both must be at least 1", w, h));
  }
  rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = background.r;
    rgb[i + 1] = background.g;
    rgb[i + 2] = background.b;
  }
}

void Image::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * 3;
  rgb[i] = c.r;
  rgb[i + 1] = c.g;
  rgb[i + 2] = c.b;
}

Rgb Image::get(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) {
    throw std::out_of_range(fmt::format("Image::get({}, {}) outside {}x{}", x, y, width, height));
  }
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

// ---------------------------------------------------------------- PNG output

namespace {

// Removes a temporary left by a failed write, but only if it is a plain file
// (a folder of that name is someone else's).
void remove_temporary(const std::string& tmp) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(tmp, ec)) std::filesystem::remove(tmp, ec);
}

}  // namespace

void write_png(const Image& image, const std::string& path) {
  const std::string tmp = path + ".tmp";
  if (image.width < 1 || image.height < 1 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3) {
    throw std::runtime_error(fmt::format("write_png: cannot write '{}': the image's pixel buffer "
                                         "does not match its size {}x{}",
                                         path, image.width, image.height));
  }

  // libpng's simplified API reports errors through the struct, so no setjmp
  // crosses C++ frames; on failure it closes and removes the file itself.
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const int ok = png_image_write_to_file(&png, tmp.c_str(), 0, image.rgb.data(), 0, nullptr);
  const std::string png_message = png.message;
  png_image_free(&png);
  if (!ok) {
    remove_temporary(tmp);
    throw std::runtime_error(fmt::format("write_png: cannot write '{}': {}", tmp, png_message));
  }

  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    remove_temporary(tmp);
    throw std::runtime_error(fmt::format("write_png: cannot rename '{}' to '{}': {}", tmp, path, reason));
  }
}

// --------------------------------------------------------------- colour maps

namespace {

std::uint8_t to_byte(double v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
}

}  // namespace

Rgb viridis(double t) {
  // Matplotlib's viridis (van der Walt & Smith) at t = k / 16, k = 0..16.
  static constexpr std::array<std::array<double, 3>, 17> table{{
      {0.267004, 0.004874, 0.329415}, {0.282327, 0.094955, 0.417331}, {0.278826, 0.175490, 0.483397},
      {0.258965, 0.251537, 0.524736}, {0.229739, 0.322361, 0.545706}, {0.199430, 0.387607, 0.554642},
      {0.172719, 0.448791, 0.557885}, {0.149039, 0.508051, 0.557250}, {0.127568, 0.566949, 0.550556},
      {0.120081, 0.622161, 0.534946}, {0.153894, 0.680203, 0.504172}, {0.239374, 0.735588, 0.455688},
      {0.360741, 0.785964, 0.387814}, {0.506271, 0.828786, 0.300362}, {0.668054, 0.861999, 0.196293},
      {0.835270, 0.886029, 0.102646}, {0.993248, 0.906157, 0.143936},
  }};
  if (std::isnan(t)) t = 0.0;
  const double s = std::clamp(t, 0.0, 1.0) * (table.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(s), table.size() - 2);
  const double f = s - static_cast<double>(k);
  const auto& a = table[k];
  const auto& b = table[k + 1];
  return {to_byte(255.0 * (a[0] + f * (b[0] - a[0]))), to_byte(255.0 * (a[1] + f * (b[1] - a[1]))),
          to_byte(255.0 * (a[2] + f * (b[2] - a[2])))};
}

Rgb category_colour(int k) {
  static constexpr std::array<Rgb, 10> tab10{{{31, 119, 180},
                                              {255, 127, 14},
                                              {44, 160, 44},
                                              {214, 39, 40},
                                              {148, 103, 189},
                                              {140, 86, 75},
                                              {227, 119, 194},
                                              {127, 127, 127},
                                              {188, 189, 34},
                                              {23, 190, 207}}};
  const int n = static_cast<int>(tab10.size());
  return tab10[static_cast<std::size_t>(((k % n) + n) % n)];
}

void fill_rect(Image& image, int x, int y, int w, int h, Rgb colour) {
  const int x0 = std::max(x, 0), x1 = std::min(x + w, image.width);
  const int y0 = std::max(y, 0), y1 = std::min(y + h, image.height);
  for (int j = y0; j < y1; ++j) {
    for (int i = x0; i < x1; ++i) image.set(i, j, colour);
  }
}

// ---------------------------------------------------------------------- font

namespace {

// Each glyph is 5 columns by up to 9 rows: rows 0-6 hold capitals and digits
// (row 6 is the baseline), lower case has its x-height in rows 2-6, and rows
// 7-8 hold descenders. '#' is ink; missing rows are blank.
constexpr int kGlyphColumns = 5;
constexpr int kGlyphRows = 9;
constexpr int kAdvance = kGlyphColumns + 1;  // one blank column between characters
constexpr int kLineHeight = kGlyphRows + 2;

struct Glyph {
  char c;
  std::array<std::string_view, kGlyphRows> rows;
};

constexpr std::array kFont{
    Glyph{' ', {}},
    Glyph{'0', {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."}},
    Glyph{'1', {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."}},
    Glyph{'2', {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"}},
    Glyph{'3', {"#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."}},
    Glyph{'4', {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."}},
    Glyph{'5', {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."}},
    Glyph{'6', {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."}},
    Glyph{'7', {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."}},
    Glyph{'8', {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."}},
    Glyph{'9', {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."}},
    Glyph{'A', {".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"}},
    Glyph{'B', {"####.", "#...#", "#...#", "####.", "#...#", "#...#", "####."}},
    Glyph{'C', {".###.", "#...#", "#....", "#....", "#....", "#...#", ".###."}},
    Glyph{'D', {"###..", "#..#.", "#...#", "#...#", "#...#", "#..#.", "###.."}},
    Glyph{'E', {"#####", "#....", "#....", "####.", "#....", "#....", "#####"}},
    Glyph{'F', {"#####", "#....", "#....", "####.", "#....", "#....", "#...."}},
    Glyph{'G', {".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####"}},
    Glyph{'H', {"#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"}},
    Glyph{'I', {".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."}},
    Glyph{'J', {"..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."}},
    Glyph{'K', {"#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#"}},
    Glyph{'L', {"#....", "#....", "#....", "#....", "#....", "#....", "#####"}},
    Glyph{'M', {"#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#"}},
    Glyph{'N', {"#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#"}},
    Glyph{'O', {".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."}},
    Glyph{'P', {"####.", "#...#", "#...#", "####.", "#....", "#....", "#...."}},
    Glyph{'Q', {".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#"}},
    Glyph{'R', {"####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"}},
    Glyph{'S', {".####", "#....", "#....", ".###.", "....#", "....#", "####."}},
    Glyph{'T', {"#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."}},
    Glyph{'U', {"#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."}},
    Glyph{'V', {"#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#.."}},
    Glyph{'W', {"#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#."}},
    Glyph{'X', {"#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"}},
    Glyph{'Y', {"#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."}},
    Glyph{'Z', {"#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"}},
    Glyph{'a', {"", "", ".###.", "....#", ".####", "#...#", ".####"}},
    Glyph{'b', {"#....", "#....", "#.##.", "##..#", "#...#", "#...#", "####."}},
    Glyph{'c', {"", "", ".###.", "#....", "#....", "#...#", ".###."}},
    Glyph{'d', {"....#", "....#", ".##.#", "#..##", "#...#", "#...#", ".####"}},
    Glyph{'e', {"", "", ".###.", "#...#", "#####", "#....", ".###."}},
    Glyph{'f', {"..##.", ".#..#", ".#...", "###..", ".#...", ".#...", ".#..."}},
    Glyph{'g', {"", "", ".####", "#...#", "#...#", "#...#", ".####", "....#", ".###."}},
    Glyph{'h', {"#....", "#....", "#.##.", "##..#", "#...#", "#...#", "#...#"}},
    Glyph{'i', {"..#..", "", ".##..", "..#..", "..#..", "..#..", ".###."}},
    Glyph{'j', {"...#.", "", "..##.", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."}},
    Glyph{'k', {"#....", "#....", "#..#.", "#.#..", "##...", "#.#..", "#..#."}},
    Glyph{'l', {".##..", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."}},
    Glyph{'m', {"", "", "##.#.", "#.#.#", "#.#.#", "#.#.#", "#.#.#"}},
    Glyph{'n', {"", "", "#.##.", "##..#", "#...#", "#...#", "#...#"}},
    Glyph{'o', {"", "", ".###.", "#...#", "#...#", "#...#", ".###."}},
    Glyph{'p', {"", "", "####.", "#...#", "#...#", "#...#", "####.", "#....", "#...."}},
    Glyph{'q', {"", "", ".####", "#...#", "#...#", "#...#", ".####", "....#", "....#"}},
    Glyph{'r', {"", "", "#.##.", "##..#", "#....", "#....", "#...."}},
    Glyph{'s', {"", "", ".####", "#....", ".###.", "....#", "####."}},
    Glyph{'t', {".#...", ".#...", "###..", ".#...", ".#...", ".#..#", "..##."}},
    Glyph{'u', {"", "", "#...#", "#...#", "#...#", "#..##", ".##.#"}},
    Glyph{'v', {"", "", "#...#", "#...#", "#...#", ".#.#.", "..#.."}},
    Glyph{'w', {"", "", "#...#", "#...#", "#.#.#", "#.#.#", ".#.#."}},
    Glyph{'x', {"", "", "#...#", ".#.#.", "..#..", ".#.#.", "#...#"}},
    Glyph{'y', {"", "", "#...#", "#...#", "#...#", "#...#", ".####", "....#", ".###."}},
    Glyph{'z', {"", "", "#####", "...#.", "..#..", ".#...", "#####"}},
    Glyph{'.', {"", "", "", "", "", ".##..", ".##.."}},
    Glyph{',', {"", "", "", "", "", ".##..", ".##..", "..#..", ".#..."}},
    Glyph{'-', {"", "", "", "#####"}},
    Glyph{'+', {"", "..#..", "..#..", "#####", "..#..", "..#.."}},
    Glyph{'=', {"", "", "#####", "", "#####"}},
    Glyph{'(', {"...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#."}},
    Glyph{')', {".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#..."}},
    Glyph{'/', {"....#", "...#.", "...#.", "..#..", ".#...", ".#...", "#...."}},
    Glyph{'%', {"##...", "##..#", "...#.", "..#..", ".#...", "#..##", "...##"}},
    Glyph{':', {"", ".##..", ".##..", "", ".##..", ".##.."}},
    Glyph{';', {"", ".##..", ".##..", "", ".##..", ".##..", "..#..", ".#..."}},
    Glyph{'_', {"", "", "", "", "", "", "", "#####"}},
    Glyph{'!', {"..#..", "..#..", "..#..", "..#..", "..#..", "", "..#.."}},
    Glyph{'?', {".###.", "#...#", "....#", "...#.", "..#..", "", "..#.."}},
    Glyph{'\'', {"..#..", "..#..", ".#..."}},
    Glyph{'"', {".#.#.", ".#.#.", ".#.#."}},
    Glyph{'[', {".###.", ".#...", ".#...", ".#...", ".#...", ".#...", ".###."}},
    Glyph{']', {".###.", "...#.", "...#.", "...#.", "...#.", "...#.", ".###."}},
    Glyph{'<', {"", "...##", ".##..", "#....", ".##..", "...##"}},
    Glyph{'>', {"", "##...", "..##.", "....#", "..##.", "##..."}},
    Glyph{'*', {"", "..#..", "#.#.#", ".###.", "#.#.#", "..#.."}},
    Glyph{'|', {"..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."}},
};

// Every row is either blank or exactly kGlyphColumns of '#' and '.'.
constexpr bool font_is_well_formed() {
  for (const Glyph& g : kFont) {
    for (const std::string_view& row : g.rows) {
      if (!row.empty() && row.size() != kGlyphColumns) return false;
      for (char ch : row) {
        if (ch != '#' && ch != '.') return false;
      }
    }
  }
  return true;
}
static_assert(font_is_well_formed(), "a glyph row is not 5 characters of '#' and '.'");

const Glyph& glyph_for(char c) {
  // Index of each ASCII character's glyph in kFont, or of '?' when it has none.
  static const std::array<std::size_t, 128> index = [] {
    std::array<std::size_t, 128> table{};
    std::size_t question = 0;
    for (std::size_t i = 0; i < kFont.size(); ++i) {
      if (kFont[i].c == '?') question = i;
    }
    table.fill(question);
    for (std::size_t i = 0; i < kFont.size(); ++i) table[static_cast<unsigned char>(kFont[i].c)] = i;
    return table;
  }();
  const auto u = static_cast<unsigned char>(c);
  return kFont[u < index.size() ? index[u] : index['?']];
}

// UTF-8 continuation bytes are skipped, so a non-ASCII character takes one cell (as '?').
bool is_continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

}  // namespace

void draw_text(Image& image, int x, int y, const std::string& text, Rgb colour, int scale) {
  scale = std::max(scale, 1);
  int cx = x, cy = y;
  for (char c : text) {
    if (c == '\n') {
      cx = x;
      cy += kLineHeight * scale;
      continue;
    }
    if (is_continuation_byte(c)) continue;
    const Glyph& g = glyph_for(c);
    for (int row = 0; row < kGlyphRows; ++row) {
      const std::string_view bits = g.rows[static_cast<std::size_t>(row)];
      for (int col = 0; col < static_cast<int>(bits.size()); ++col) {
        if (bits[static_cast<std::size_t>(col)] == '#') {
          fill_rect(image, cx + col * scale, cy + row * scale, scale, scale, colour);
        }
      }
    }
    cx += kAdvance * scale;
  }
}

int text_width(const std::string& text, int scale) {
  scale = std::max(scale, 1);
  int widest = 0, current = 0;
  for (char c : text) {
    if (c == '\n') {
      current = 0;
    } else if (!is_continuation_byte(c)) {
      widest = std::max(widest, ++current);
    }
  }
  return widest == 0 ? 0 : (widest * kAdvance - 1) * scale;
}

int text_height(const std::string& text, int scale) {
  scale = std::max(scale, 1);
  const auto lines = static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  return (lines * kLineHeight + kGlyphRows) * scale;
}

// ------------------------------------------------------------- annotations

namespace {

constexpr Rgb kInk{0, 0, 0};

// A 1-pixel frame just outside [x, x + w) x [y, y + h).
void draw_frame(Image& image, int x, int y, int w, int h, Rgb colour) {
  fill_rect(image, x - 1, y - 1, w + 2, 1, colour);
  fill_rect(image, x - 1, y + h, w + 2, 1, colour);
  fill_rect(image, x - 1, y, 1, h, colour);
  fill_rect(image, x + w, y, 1, h, colour);
}

}  // namespace

void draw_colour_bar(Image& image, int x, int y, int width, int height, double vmin, double vmax,
                     const std::string& label, int text_scale) {
  if (width < 1 || height < 1) {
    throw std::invalid_argument(fmt::format("draw_colour_bar: size {}x{}: both must be at least 1", width, height));
  }
  if (!std::isfinite(vmin) || !std::isfinite(vmax)) {
    throw std::invalid_argument(fmt::format("draw_colour_bar: range [{}, {}] must be finite", vmin, vmax));
  }
  const int s = std::max(text_scale, 1);

  // Row j's colour is that of the value at its centre: vmin at the bottom.
  for (int j = 0; j < height; ++j) {
    const double t = 1.0 - (j + 0.5) / height;
    fill_rect(image, x, y + j, width, 1, viridis(t));
  }
  draw_frame(image, x, y, width, height, kInk);

  // Ticks at 0, 1/4, ..., 1 of the range (one tick when the range is empty),
  // each label centred vertically on its tick.
  const int ticks = vmin == vmax ? 1 : 5;
  for (int k = 0; k < ticks; ++k) {
    const double f = ticks == 1 ? 0.5 : k / static_cast<double>(ticks - 1);
    const int ty = y + static_cast<int>(std::lround((1.0 - f) * (height - 1)));
    fill_rect(image, x + width, ty, 4 * s, 1, kInk);
    const double value = ticks == 1 ? vmin : vmin + f * (vmax - vmin);
    draw_text(image, x + width + 6 * s, ty - 3 * s, fmt::format("{:.3g}", value), kInk, s);
  }

  draw_text(image, x, y - text_height("", s) - 4 * s, label, kInk, s);
}

void draw_legend(Image& image, int x, int y, const std::vector<std::pair<std::string, Rgb>>& entries,
                 int text_scale) {
  const int s = std::max(text_scale, 1);
  const int box = 7 * s;  // as tall as a capital letter
  int row_y = y;
  for (const auto& [label, colour] : entries) {
    fill_rect(image, x, row_y, box, box, colour);
    draw_frame(image, x, row_y, box, box, kInk);
    draw_text(image, x + box + 5 * s, row_y, label, kInk, s);
    row_y += kLineHeight * s + 2 * s;
  }
}

}  // namespace dustsim::render
