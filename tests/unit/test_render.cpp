// Rendering: shaded spheres with a depth buffer, the cut-away view, colour
// maps, bitmap text and atomic PNG output.
#include <gtest/gtest.h>
#include <png.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/image.hpp"
#include "render/sphere_renderer.hpp"

namespace dustsim::render {
namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kRed{220, 30, 30};
constexpr Rgb kBlue{30, 30, 220};

int brightness(Rgb c) { return c.r + c.g + c.b; }

RenderOptions small_view(int w = 100, int h = 100) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  return o;
}

// A fresh, empty folder for one test's files.
std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("dustsim_render_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(SphereRenderer, SingleSphereIsShadedAndLitFromUpperLeft) {
  const Image img = render_spheres({{0, 0, 0}}, {1.0}, {kRed}, small_view());
  ASSERT_EQ(img.width, 100);
  ASSERT_EQ(img.height, 100);

  const Rgb centre = img.get(50, 50);
  EXPECT_NE(centre, kWhite);
  EXPECT_GT(centre.r, centre.g);  // still red, only shaded
  EXPECT_GT(centre.r, centre.b);
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{0, 0}, {99, 0}, {0, 99}, {99, 99}}) {
    EXPECT_EQ(img.get(x, y), kWhite);
  }

  // With a 5 % margin the sphere spans pixels 5..94: the upper-left part
  // faces the light, the lower-right part faces away.
  EXPECT_GT(brightness(img.get(30, 30)), brightness(img.get(70, 70)) + 60);
  EXPECT_NE(img.get(30, 30), kWhite);
  EXPECT_NE(img.get(70, 70), kWhite);
}

TEST(SphereRenderer, FitsTheViewWithMarginsAndKeepsSpheresRound) {
  // Two unit spheres side by side: the box is 4 x 2 units. In a 300 x 100
  // picture the height limits the scale (90 px / 2 units = 45 px per unit),
  // so the box spans x = 60..240 and y = 5..95.
  const Image img = render_spheres({{-1, 0, 0}, {1, 0, 0}}, {1.0, 1.0}, {kRed, kRed}, small_view(300, 100));
  EXPECT_EQ(img.get(55, 50), kWhite);
  EXPECT_NE(img.get(63, 50), kWhite);
  EXPECT_NE(img.get(237, 50), kWhite);
  EXPECT_EQ(img.get(245, 50), kWhite);
  // Radius 45 px vertically too (round, not stretched), inside the 5 px margins.
  EXPECT_NE(img.get(105, 50 - 42), kWhite);
  EXPECT_EQ(img.get(105, 2), kWhite);
  EXPECT_NE(img.get(105, 50 + 42), kWhite);
  EXPECT_EQ(img.get(105, 97), kWhite);
}

TEST(SphereRenderer, NearerSphereWinsWhereTheyOverlap) {
  // The camera looks along -z, so larger z is nearer.
  const std::vector<Vec3> centres{{-0.5, 0, 0}, {0.5, 0, 5}};
  const Image front_blue = render_spheres(centres, {1.0, 1.0}, {kRed, kBlue}, small_view());
  const Rgb mid = front_blue.get(50, 50);
  EXPECT_GT(mid.b, mid.r);

  // Seen from behind, the red sphere is the nearer one.
  RenderOptions back = small_view();
  back.view_direction = {0, 0, 1};
  const Rgb mid_back = render_spheres(centres, {1.0, 1.0}, {kRed, kBlue}, back).get(50, 50);
  EXPECT_GT(mid_back.r, mid_back.b);
}

TEST(SphereRenderer, CutAwayDropsSpheresInFrontOfThePlane) {
  const std::vector<Vec3> centres{{0, 0, 0}, {0, 0, 5}};
  RenderOptions o = small_view();
  const Rgb whole = render_spheres(centres, {1.0, 1.0}, {kRed, kBlue}, o).get(50, 50);
  EXPECT_GT(whole.b, whole.r);

  o.cut_away = true;
  o.cut_centre = {0, 0, 2.5};
  const Rgb cut = render_spheres(centres, {1.0, 1.0}, {kRed, kBlue}, o).get(50, 50);
  EXPECT_GT(cut.r, cut.b);

  // A plane behind both spheres (farther from the camera) drops them all.
  o.cut_centre = {0, 0, -10};
  const Image none = render_spheres(centres, {1.0, 1.0}, {kRed, kBlue}, o);
  EXPECT_EQ(none.get(50, 50), kWhite);
}

TEST(SphereRenderer, ViewDirectionAndUpOrientTheScreen) {
  // Looking along -y with z up, screen right is cross(-y, z) = -x: a sphere
  // at +x appears on the left, one at +z on top.
  RenderOptions o = small_view();
  o.view_direction = {0, -1, 0};
  o.up = {0, 0, 1};
  const Rgb green{30, 200, 30};
  const Image img =
      render_spheres({{3, 0, 0}, {0, 0, 3}, {0, 0, 0}}, {1.0, 1.0, 1.0}, {kRed, kBlue, green}, o);
  // The box is 5 x 5 units, 18 px per unit: the centres land at these pixels.
  const Rgb at_plus_x = img.get(23, 77), at_plus_z = img.get(77, 23), at_origin = img.get(77, 77);
  EXPECT_GT(at_plus_x.r, at_plus_x.b);
  EXPECT_GT(at_plus_z.b, at_plus_z.r);
  EXPECT_GT(at_origin.g, at_origin.r);
  EXPECT_EQ(img.get(23, 23), kWhite);
}

TEST(SphereRenderer, TinySpheresStillPaintAPixel) {
  // Two spheres far apart compared with their size: each is far below a pixel.
  const Image img = render_spheres({{0, 0, 0}, {1000, 0, 0}}, {0.01, 0.01}, {kRed, kBlue}, small_view());
  int red = 0, blue = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const Rgb c = img.get(x, y);
      if (c == kWhite) continue;
      (c.r > c.b ? red : blue) += 1;
    }
  }
  EXPECT_GE(red, 1);
  EXPECT_GE(blue, 1);
}

TEST(SphereRenderer, EmptyInputGivesBackgroundAndRightPanelWidens) {
  RenderOptions o = small_view(40, 30);
  o.background = {10, 20, 30};
  o.right_panel = 25;
  const Image img = render_spheres({}, {}, {}, o);
  EXPECT_EQ(img.width, 65);
  EXPECT_EQ(img.height, 30);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) ASSERT_EQ(img.get(x, y), o.background);
  }

  // With spheres, the panel stays background.
  const Image with = render_spheres({{0, 0, 0}}, {1.0}, {kRed}, o);
  EXPECT_NE(with.get(20, 15), o.background);
  for (int y = 0; y < with.height; ++y) {
    for (int x = 40; x < with.width; ++x) ASSERT_EQ(with.get(x, y), o.background);
  }
}

TEST(SphereRenderer, InvalidInputThrows) {
  const RenderOptions o = small_view();
  EXPECT_THROW(render_spheres({{0, 0, 0}}, {1.0, 2.0}, {kRed}, o), std::invalid_argument);
  EXPECT_THROW(render_spheres({{0, 0, 0}}, {1.0}, {}, o), std::invalid_argument);
  EXPECT_THROW(render_spheres({{0, 0, 0}}, {-1.0}, {kRed}, o), std::invalid_argument);
  EXPECT_THROW(render_spheres({{0, std::nan(""), 0}}, {1.0}, {kRed}, o), std::invalid_argument);

  RenderOptions parallel = o;
  parallel.up = {0, 0, 2};
  EXPECT_THROW(render_spheres({{0, 0, 0}}, {1.0}, {kRed}, parallel), std::invalid_argument);
  RenderOptions zero_view = o;
  zero_view.view_direction = {0, 0, 0};
  EXPECT_THROW(render_spheres({{0, 0, 0}}, {1.0}, {kRed}, zero_view), std::invalid_argument);
  RenderOptions bad_margin = o;
  bad_margin.margin = 0.5;
  EXPECT_THROW(render_spheres({{0, 0, 0}}, {1.0}, {kRed}, bad_margin), std::invalid_argument);
}

TEST(ColourMaps, ViridisEndpointsAndClamping) {
  EXPECT_EQ(viridis(0.0), (Rgb{68, 1, 84}));
  EXPECT_EQ(viridis(1.0), (Rgb{253, 231, 37}));
  EXPECT_EQ(viridis(-3.0), viridis(0.0));
  EXPECT_EQ(viridis(7.0), viridis(1.0));
  // Midpoint of viridis is a teal near (33, 145, 140).
  const Rgb mid = viridis(0.5);
  EXPECT_NEAR(mid.r, 33, 2);
  EXPECT_NEAR(mid.g, 145, 2);
  EXPECT_NEAR(mid.b, 140, 2);
  // Lightness grows monotonically along the map.
  for (int k = 0; k < 20; ++k) EXPECT_LT(brightness(viridis(k / 20.0)), brightness(viridis((k + 1) / 20.0)));
}

TEST(ColourMaps, CategoryColoursAreDistinctAndCycle) {
  EXPECT_EQ(category_colour(0), (Rgb{31, 119, 180}));
  EXPECT_EQ(category_colour(1), (Rgb{255, 127, 14}));
  for (int a = 0; a < 10; ++a) {
    for (int b = a + 1; b < 10; ++b) EXPECT_NE(category_colour(a), category_colour(b));
  }
  EXPECT_EQ(category_colour(10), category_colour(0));
  EXPECT_EQ(category_colour(-1), category_colour(9));
}

TEST(Image, SetGetAndClipping) {
  Image img(3, 2, kWhite);
  EXPECT_EQ(img.rgb.size(), 18u);
  img.set(2, 1, kRed);
  EXPECT_EQ(img.get(2, 1), kRed);
  EXPECT_EQ(img.rgb[15], kRed.r);  // last pixel, row-major, top row first
  img.set(-1, 0, kRed);
  img.set(3, 0, kRed);
  img.set(0, 2, kRed);
  EXPECT_EQ(img.get(0, 0), kWhite);
  EXPECT_THROW(img.get(3, 0), std::out_of_range);
  EXPECT_THROW(Image(0, 5, kWhite), std::invalid_argument);
}

std::vector<std::uint8_t> read_png_rgb(const std::string& path, int& width, int& height) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str())) throw std::runtime_error(png.message);
  png.format = PNG_FORMAT_RGB;
  std::vector<std::uint8_t> pixels(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr)) throw std::runtime_error(png.message);
  width = static_cast<int>(png.width);
  height = static_cast<int>(png.height);
  return pixels;
}

TEST(Png, WriteThenReadBackGivesTheSamePixels) {
  const auto dir = scratch_dir("png");
  const std::string path = (dir / "spheres.png").string();
  RenderOptions o = small_view(64, 48);
  o.right_panel = 16;
  Image img = render_spheres({{0, 0, 0}, {1, 1, 1}}, {1.0, 0.5}, {kRed, kBlue}, o);
  draw_text(img, 2, 2, "t = 1.5e-06 s", {0, 0, 0});
  write_png(img, path);

  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  int w = 0, h = 0;
  const auto pixels = read_png_rgb(path, w, h);
  EXPECT_EQ(w, img.width);
  EXPECT_EQ(h, img.height);
  EXPECT_EQ(pixels, img.rgb);

  // Overwriting an existing file works too.
  img.set(0, 0, kBlue);
  write_png(img, path);
  EXPECT_EQ(read_png_rgb(path, w, h), img.rgb);
  std::filesystem::remove_all(dir);
}

TEST(Png, FailureThrowsAndLeavesNoFile) {
  const auto dir = scratch_dir("png_fail");
  const std::string path = (dir / "missing_folder" / "out.png").string();
  try {
    write_png(Image(4, 4, kWhite), path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("out.png"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  // The final name is a folder: the rename fails and the temporary is removed.
  const std::string folder = (dir / "taken.png").string();
  std::filesystem::create_directories(std::filesystem::path(folder) / "inside");
  EXPECT_THROW(write_png(Image(4, 4, kWhite), folder), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(folder + ".tmp"));
  std::filesystem::remove_all(dir);
}

TEST(Png, FailedWriteLeavesTheExistingFileIntact) {
  const auto dir = scratch_dir("png_keep");
  const std::string path = (dir / "frame.png").string();
  const Image old_image(5, 3, kRed);
  write_png(old_image, path);

  // A folder in the way of the temporary file makes the next write fail
  // before anything reaches the final name.
  std::filesystem::create_directories(path + ".tmp");
  EXPECT_THROW(write_png(Image(5, 3, kBlue), path), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_directory(path + ".tmp"));
  int w = 0, h = 0;
  EXPECT_EQ(read_png_rgb(path, w, h), old_image.rgb);
  std::filesystem::remove_all(dir);
}

int count_not(const Image& img, Rgb c) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) n += img.get(x, y) == c ? 0 : 1;
  }
  return n;
}

TEST(Text, DrawsInkAndBlankDrawsNothing) {
  Image blank(80, 20, kWhite);
  draw_text(blank, 1, 1, "   ", {0, 0, 0});
  draw_text(blank, 1, 1, "", {0, 0, 0});
  EXPECT_EQ(count_not(blank, kWhite), 0);

  Image img(80, 20, kWhite);
  draw_text(img, 1, 1, "Ab9", {0, 0, 0});
  const int ink = count_not(img, kWhite);
  EXPECT_GT(ink, 20);
  // Everything lies in the three character cells.
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (x < 1 || x >= 1 + text_width("Ab9") || y < 1 || y >= 1 + text_height("Ab9")) {
        ASSERT_EQ(img.get(x, y), kWhite) << x << "," << y;
      }
    }
  }

  // Scale 2 paints four times the pixels.
  Image big(80, 40, kWhite);
  draw_text(big, 1, 1, "Ab9", {0, 0, 0}, 2);
  EXPECT_EQ(count_not(big, kWhite), 4 * ink);
}

TEST(Text, EveryPromisedCharacterHasItsOwnGlyph) {
  const std::string chars =
      "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz.,-+=()/%:_";
  std::vector<std::vector<std::uint8_t>> seen;
  for (char c : chars) {
    Image img(8, 12, kWhite);
    draw_text(img, 1, 1, std::string(1, c), {0, 0, 0});
    EXPECT_GT(count_not(img, kWhite), 0) << c;
    for (const auto& other : seen) EXPECT_NE(img.rgb, other) << "glyph '" << c << "' repeats another";
    seen.push_back(img.rgb);
  }
  // A character without a glyph is drawn as '?'.
  Image unknown(8, 12, kWhite), question(8, 12, kWhite);
  draw_text(unknown, 1, 1, "~", {0, 0, 0});
  draw_text(question, 1, 1, "?", {0, 0, 0});
  EXPECT_EQ(unknown.rgb, question.rgb);
}

TEST(Text, Measures) {
  EXPECT_EQ(text_width(""), 0);
  EXPECT_EQ(text_width("a"), 5);
  EXPECT_EQ(text_width("ab", 2), 22);
  EXPECT_EQ(text_width("abc\nd"), 17);
  EXPECT_EQ(text_height("x"), 9);
  EXPECT_EQ(text_height("x\ny"), 20);
}

TEST(Annotations, ColourBarRunsFromVminAtTheBottomToVmaxAtTheTop) {
  Image img(120, 140, kWhite);
  draw_colour_bar(img, 10, 20, 12, 100, 0.0, 2.5e-7, "E (J)");
  const Rgb bottom = img.get(15, 119), top = img.get(15, 20);
  EXPECT_NEAR(bottom.r, 68, 3);
  EXPECT_NEAR(bottom.b, 84, 3);
  EXPECT_NEAR(top.r, 253, 5);
  EXPECT_NEAR(top.g, 231, 5);
  EXPECT_EQ(img.get(9, 50), (Rgb{0, 0, 0}));  // frame
  // Tick labels to the right and the label above have ink.
  auto ink_in = [&](int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) n += img.get(x, y) == kWhite ? 0 : 1;
    }
    return n;
  };
  EXPECT_GT(ink_in(28, 10, 120, 130), 50);
  EXPECT_GT(ink_in(10, 0, 28, 18), 10);
  EXPECT_THROW(draw_colour_bar(img, 0, 0, 0, 10, 0, 1, ""), std::invalid_argument);
  EXPECT_THROW(draw_colour_bar(img, 0, 0, 5, 10, 0, std::nan(""), ""), std::invalid_argument);
}

TEST(Annotations, LegendDrawsColouredSquares) {
  Image img(100, 40, kWhite);
  draw_legend(img, 5, 5, {{"target", category_colour(0)}, {"projectile", category_colour(1)}});
  EXPECT_EQ(img.get(8, 8), category_colour(0));
  EXPECT_EQ(img.get(8, 8 + 13), category_colour(1));
  EXPECT_GT(count_not(img, kWhite), 100);
}

}  // namespace
}  // namespace dustsim::render
