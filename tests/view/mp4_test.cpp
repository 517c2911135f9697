// The MP4 (the GIF's frames encoded by ffmpeg): an ISO media file that ffprobe, an independent
// reader, finds to be H.264 at the size asked for, with one frame per GIF image and as long as
// the run lasts at `speed`; nothing is left beside it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

#include "hoplab/view/animation.hpp"
#include "view_support.hpp"

namespace hoplab {
namespace {

// ffprobe's "key=value" lines for the first video stream of `path`.
std::string probe(const std::string& path) {
  const std::string command =
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,nb_read_frames:format=duration -of default=nw=1 '" +
      path + "'";
  std::FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return "";
  std::string out;
  std::array<char, 256> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  pclose(pipe);
  return out;
}

std::string field(const std::string& probed, const std::string& key) {
  std::istringstream lines(probed);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind(key + "=", 0) == 0) return line.substr(key.size() + 1);
  return "";
}

TEST(Mp4Animation, H264AtTheSizeAskedWithAFramePerImageForTheRunsDuration) {
  const test::ScratchFolder scratch("mp4");
  const std::filesystem::path& folder = scratch.path();
  AnimationOptions options;
  options.fps = 20;
  options.speed = 0.5;
  options.width = 480;
  options.height = 240;
  const std::string path = (folder / "run.mp4").string();
  write_animation(test::leg_input(), options, path);
  const std::string bytes = test::read_file(path);
  ASSERT_GT(bytes.size(), 12u);
  EXPECT_EQ(bytes.substr(4, 4), "ftyp");  // an ISO base media file
  const std::string probed = probe(path);
  EXPECT_EQ(field(probed, "codec_name"), "h264") << probed;
  EXPECT_EQ(field(probed, "width"), "480");
  EXPECT_EQ(field(probed, "height"), "240");
  const auto& t = test::leg_run().trace.column("t");
  // A frame every 1/20 s shown, 0.025 s of the run at half speed (as the GIF).
  const int frames = static_cast<int>(std::floor((t.back() - t.front()) / 0.025 + 1e-9)) + 1;
  EXPECT_EQ(std::stoi(field(probed, "nb_read_frames")), frames);
  EXPECT_NEAR(std::stod(field(probed, "duration")), frames / 20.0, 0.06);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(folder),
                          std::filesystem::directory_iterator()),
            1)
      << "no temporary left next to the MP4";
}

}  // namespace
}  // namespace hoplab
