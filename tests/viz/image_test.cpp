// Images, PNG bytes and the atomic PNG and figure writers.

#include "auvplan/viz/image.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"
#include "auvplan/viz/figures.hpp"
#include "support/files.hpp"

namespace auvplan::viz {
namespace {

namespace fs = std::filesystem;
using test::has_temporary;

Image random_image(int w, int h, std::uint64_t seed) {
  Rng rng(seed);
  Image img;
  img.width = w;
  img.height = h;
  img.bgr.resize(3 * static_cast<std::size_t>(w * h));
  for (auto& b : img.bgr) b = static_cast<std::uint8_t>(rng.below(256));
  return img;
}

std::vector<std::uint8_t> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(Image, AtReadsBgrBytesAsRgb) {
  Image img;
  img.width = 2;
  img.height = 1;
  img.bgr = {1, 2, 3, 30, 20, 10};
  EXPECT_EQ(img.at(0, 0), (Color{3, 2, 1}));
  EXPECT_EQ(img.at(1, 0), (Color{10, 20, 30}));
  EXPECT_TRUE(img.well_formed());
  img.bgr.pop_back();
  EXPECT_FALSE(img.well_formed());
}

TEST(Image, RequireNonemptyNamesTheCallerAndTheSizes) {
  Image short_buffer;
  short_buffer.width = 4;
  short_buffer.height = 3;
  short_buffer.bgr.resize(35);
  try {
    require_nonempty(short_buffer, "caller");
    FAIL() << "a 35-byte buffer for 4 x 3 pixels was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "caller: the image must be non-empty with 3 * width * height bytes; got 4 x 3 and "
              "35 bytes");
  }
  short_buffer.bgr.resize(36);
  EXPECT_NO_THROW(require_nonempty(short_buffer, "caller"));
  LabelImage empty_labels;
  EXPECT_THROW(require_nonempty(empty_labels, "caller"), ConfigError);
  empty_labels.width = 1;
  empty_labels.height = 1;
  empty_labels.ids = {7};
  EXPECT_NO_THROW(require_nonempty(empty_labels, "caller"));
}

TEST(Png, RoundTripIsLosslessAndKeepsTheSize) {
  const Image img = random_image(37, 23, 5);
  const std::vector<std::uint8_t> png = encode_png(img);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png[1], 'P');  // "\x89PNG" signature
  EXPECT_EQ(png[2], 'N');
  const Image back = decode_png(png);
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.bgr, img.bgr);
}

TEST(Png, MalformedInputIsReported) {
  Image bad;
  bad.width = 4;
  bad.height = 4;
  bad.bgr.resize(10);
  EXPECT_THROW(encode_png(bad), ConfigError);
  EXPECT_THROW(encode_png(Image{}), ConfigError);
  EXPECT_THROW(decode_png({1, 2, 3, 4, 5}), IoError);
  EXPECT_THROW(decode_png({}), IoError);
}

TEST(WritePng, WritesTheFileAndLeavesNoTemporary) {
  const fs::path dir = test::scratch_dir("viz", "write_ok");
  const Image img = random_image(16, 9, 6);
  const fs::path target = dir / "figure.png";
  write_png(target.string(), img);
  ASSERT_TRUE(fs::exists(target));
  EXPECT_EQ(decode_png(read_bytes(target)).bgr, img.bgr);
  EXPECT_FALSE(has_temporary(dir));
  // Overwriting replaces the content.
  const Image other = random_image(16, 9, 7);
  write_png(target.string(), other);
  EXPECT_EQ(decode_png(read_bytes(target)).bgr, other.bgr);
  EXPECT_FALSE(has_temporary(dir));
}

// A figure goes out twice: its pixels as the PNG, its SVG document beside it, as written.
TEST(WriteFigure, WritesThePngAndItsSvgTwin) {
  const fs::path dir = test::scratch_dir("viz", "write_figure");
  Figure figure;
  figure.image = random_image(12, 8, 3);
  figure.svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"12\" height=\"8\"/>";
  write_figure((dir / "chart.png").string(), figure);
  EXPECT_EQ(svg_twin((dir / "chart.png").string()), (dir / "chart.svg").string());
  EXPECT_EQ(decode_png(read_bytes(dir / "chart.png")).bgr, figure.image.bgr);
  const std::vector<std::uint8_t> svg = read_bytes(dir / "chart.svg");
  EXPECT_EQ(std::string(svg.begin(), svg.end()), figure.svg);
  EXPECT_FALSE(has_temporary(dir));
}

TEST(WritePng, MissingDirectoryIsAnIoErrorNamingThePath) {
  const fs::path dir = test::scratch_dir("viz", "write_missing");
  const std::string target = (dir / "no_such_dir" / "figure.png").string();
  try {
    write_png(target, random_image(4, 4, 1));
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(target), std::string::npos) << e.what();
  }
  EXPECT_FALSE(has_temporary(dir));
}

TEST(WritePng, FailedRenameRemovesTheTemporary) {
  // The target is a non-empty directory: the temporary is written beside it,
  // then the rename fails and the temporary must go.
  const fs::path dir = test::scratch_dir("viz", "write_rename");
  const fs::path target = dir / "figure.png";
  fs::create_directories(target / "occupied");
  EXPECT_THROW(write_png(target.string(), random_image(4, 4, 2)), IoError);
  EXPECT_FALSE(has_temporary(dir));
  EXPECT_TRUE(fs::is_directory(target));
}

}  // namespace
}  // namespace auvplan::viz
