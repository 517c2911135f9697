// The animated GIF (gnuplot's gif terminal): read back block by block, it has the image size
// asked for, one image per frame at the frame rate, and as many frames as the run lasts at
// `speed`; the script draws the leg at the scene's joints.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>

#include "hoplab/view/animation.hpp"
#include "view_support.hpp"

namespace hoplab {
namespace {

struct GifInfo {
  int width = 0, height = 0;
  int images = 0;
  std::vector<int> delays;  // 1/100 s, from each graphic control extension
  bool trailer = false;
};

// Walks the GIF89a block structure (header, screen descriptor, colour tables, extensions and
// images with their data sub-blocks, trailer).
GifInfo read_gif(const std::string& bytes) {
  GifInfo info;
  auto u8 = [&](std::size_t i) { return static_cast<std::uint8_t>(bytes.at(i)); };
  auto u16 = [&](std::size_t i) { return u8(i) | (u8(i + 1) << 8); };
  auto skip_sub_blocks = [&](std::size_t i) {
    while (u8(i) != 0) i += u8(i) + 1;
    return i + 1;
  };
  if (bytes.compare(0, 6, "GIF89a") != 0) return info;
  info.width = u16(6);
  info.height = u16(8);
  std::size_t i = 13;
  if (u8(10) & 0x80) i += 3 * (1u << ((u8(10) & 7) + 1));
  while (i < bytes.size()) {
    const std::uint8_t kind = u8(i);
    if (kind == 0x3B) {
      info.trailer = true;
      break;
    }
    if (kind == 0x21) {
      if (u8(i + 1) == 0xF9) info.delays.push_back(u16(i + 4));
      i = skip_sub_blocks(i + 2);
    } else if (kind == 0x2C) {
      ++info.images;
      const std::uint8_t packed = u8(i + 9);
      i += 10;
      if (packed & 0x80) i += 3 * (1u << ((packed & 7) + 1));
      i = skip_sub_blocks(i + 1);  // after the LZW minimum code size
    } else {
      break;  // not a GIF block: leave trailer false
    }
  }
  return info;
}

TEST(GifAnimation, OneImagePerFrameAtTheFrameRate) {
  const test::ScratchFolder scratch("gif");
  const std::filesystem::path& folder = scratch.path();
  AnimationOptions options;
  options.fps = 20;
  options.speed = 0.5;
  options.width = 480;
  options.height = 240;
  const std::string path = (folder / "run.gif").string();
  write_animation(test::leg_input(), options, path);
  const GifInfo gif = read_gif(test::read_file(path));
  ASSERT_TRUE(gif.trailer);
  EXPECT_EQ(gif.width, 480);
  EXPECT_EQ(gif.height, 240);
  const auto& t = test::leg_run().trace.column("t");
  // A frame every 5/100 s shown, 0.025 s of the run at half speed.
  const int expected = static_cast<int>(std::floor((t.back() - t.front()) / 0.025 + 1e-9)) + 1;
  EXPECT_EQ(gif.images, expected);
  ASSERT_FALSE(gif.delays.empty());
  for (int delay : gif.delays) EXPECT_EQ(delay, 5);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder),
                          std::filesystem::directory_iterator()),
            1)
      << "no temporary left next to the GIF";
}

TEST(GifAnimation, TheScriptDrawsTheLegAtTheScenesJoints) {
  const RunScene scene = build_run_scene(test::leg_input(), {1.0 / 30, 100});
  const std::string script = gif_script(scene, {}, "out.gif");
  // The first frame's inline data follow its plot command: the ghost (a point, when there is
  // one), the body box (5 points), the spring (2) and the leg: hip, knee, foot.
  const SceneFrame& f = scene.frames.front();
  const std::size_t data = script.find('\n', script.find("plot $ground")) + 1;
  const std::vector<double> got =
      test::numbers(script.substr(data, script.find("set xrange", data) - data));
  const std::size_t leg_at = (f.reference ? 2 : 0) + 10 + 4;
  const std::vector<double> want{f.hip.x, f.hip.y, f.knee.x, f.knee.y, f.foot.x, f.foot.y};
  ASSERT_GE(got.size(), leg_at + want.size());
  for (std::size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(got[leg_at + k], want[k], 1e-5);
}

}  // namespace
}  // namespace hoplab
