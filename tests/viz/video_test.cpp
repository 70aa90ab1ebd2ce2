// Episode videos: frame count, size, codec choice, atomic writing, errors.

#include "auvplan/viz/video.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "auvplan/core/error.hpp"
#include "support/files.hpp"
#include "viz/synthetic.hpp"

namespace auvplan::viz {
namespace {

namespace fs = std::filesystem;
using test::has_temporary;

VideoOptions small(int stride) {
  VideoOptions o;
  o.width = 640;
  o.height = 360;
  o.fps = 10;
  o.stride = stride;
  return o;
}

TEST(VideoFrameCount, StrideAndTheLastStep) {
  EXPECT_EQ(video_frame_count(0, 1), 0);
  EXPECT_EQ(video_frame_count(1, 5), 1);
  EXPECT_EQ(video_frame_count(10, 1), 10);
  EXPECT_EQ(video_frame_count(10, 3), 4);  // 0 3 6 9
  EXPECT_EQ(video_frame_count(11, 3), 5);  // 0 3 6 9 10
  EXPECT_EQ(video_frame_count(23, 5), 6);  // 0 5 10 15 20 22
}

TEST(Video, MjpegAviHasTheRightFramesAndSize) {
  const fs::path dir = test::scratch_dir("viz", "video_avi");
  const SceneView s = test::paper_scene();
  const HeatMap h = test::synthetic_heat(s, 21, 21);
  const EpisodeView e = test::synthetic_episode(s, 23);
  const std::string path = (dir / "episode.avi").string();
  const VideoResult r = write_episode_video(path, s, e, &h, small(5));
  EXPECT_EQ(r.path, path);
  EXPECT_EQ(r.codec, "MJPG");
  EXPECT_EQ(r.frames, 6);
  const VideoInfo info = probe_video(path);
  EXPECT_EQ(info.frames, 6);
  EXPECT_EQ(info.width, 640);
  EXPECT_EQ(info.height, 360);
  // The container stores the frame rate as a rational time base.
  constexpr double kTimebaseTol = 1e-6;
  EXPECT_NEAR(info.fps, 10.0, kTimebaseTol);
  EXPECT_FALSE(has_temporary(dir));
}

TEST(Video, Mp4UsesMp4vOrFallsBackToAvi) {
  const fs::path dir = test::scratch_dir("viz", "video_mp4");
  const SceneView s = test::paper_scene();
  const EpisodeView e = test::synthetic_episode(s, 12);
  const std::string path = (dir / "episode.mp4").string();
  const VideoResult r = write_episode_video(path, s, e, nullptr, small(1));
  // Debian's OpenCV 4.6 with FFmpeg writes mp4v; elsewhere the MJPG fallback is taken.
  if (r.codec == "mp4v")
    EXPECT_EQ(r.path, path);
  else
    EXPECT_EQ(r.path, (dir / "episode.avi").string());
  const VideoInfo info = probe_video(r.path);
  EXPECT_EQ(info.frames, 12);
  EXPECT_EQ(info.width, 640);
  EXPECT_FALSE(has_temporary(dir));
}

TEST(Video, UnwritablePathIsAnIoErrorNamingIt) {
  const fs::path dir = test::scratch_dir("viz", "video_bad");
  const SceneView s = test::paper_scene();
  const EpisodeView e = test::synthetic_episode(s, 5);
  const std::string path = (dir / "missing" / "episode.mp4").string();
  try {
    write_episode_video(path, s, e, nullptr, small(1));
    FAIL() << "expected IoError";
  } catch (const IoError& err) {
    EXPECT_NE(std::string(err.what()).find(path), std::string::npos) << err.what();
  }
  EXPECT_FALSE(has_temporary(dir));
}

TEST(Video, BadInputsAreConfigErrors) {
  const fs::path dir = test::scratch_dir("viz", "video_config");
  const SceneView s = test::paper_scene();
  const EpisodeView e = test::synthetic_episode(s, 5);
  EXPECT_THROW(write_episode_video((dir / "a.gif").string(), s, e, nullptr, small(1)), ConfigError);
  EXPECT_THROW(write_episode_video((dir / "a.avi").string(), s, EpisodeView{}, nullptr, small(1)),
               ConfigError);
  EXPECT_THROW(write_episode_video((dir / "a.avi").string(), s, e, nullptr, small(0)), ConfigError);
  VideoOptions odd = small(1);
  odd.width = 641;
  EXPECT_THROW(write_episode_video((dir / "a.avi").string(), s, e, nullptr, odd), ConfigError);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(Video, ProbingAMissingFileIsAnIoError) {
  EXPECT_THROW(probe_video("/nonexistent/video.mp4"), IoError);
}

}  // namespace
}  // namespace auvplan::viz
