#pragma once
// Episode replays as video files: each frame shows the top view and the side
// view with the path so far and the vehicle as an oriented triangle.

#include <string>

#include "auvplan/viz/views.hpp"

namespace auvplan::viz {

/// Options of write_episode_video.
struct VideoOptions {
  double fps = 20.0;  // frames per second of the file, in (0, 240]
  int stride = 1;     // one frame per `stride` steps (the last step always gets one), >= 1
  int width = 1280;   // px, frame width, even, in [320, 4096]
  int height = 720;   // px, frame height, even, in [240, 4096]
  std::string title;  // shown above the views; empty = episode.name
};

/// What was written.
struct VideoResult {
  std::string path;   // the file written: the requested path, or for ".mp4" with the
                      // fallback codec the same path with ".avi"
  std::string codec;  // FourCC used, "mp4v" or "MJPG"
  int frames = 0;     // frames written
  int width = 0;      // px
  int height = 0;     // px
};

/// Writes the episode as a video. The extension of `path` picks the container:
/// ".mp4" tries MPEG-4 Part 2 ('mp4v', through FFmpeg) and falls back to Motion
/// JPEG in ".avi" (OpenCV's built-in writer) when that cannot be opened; ".avi"
/// uses Motion JPEG directly. Frames show steps 0, stride, 2 stride, ... and
/// always the last step (video_frame_count). The file is written under a temporary name
/// ("<path>.tmp.<pid>.<ext>": the writer picks its muxer from the extension)
/// and renamed on success; on failure the temporary is removed. `heat` may be
/// null. Throws ConfigError for invalid views or options (including another
/// extension), IoError naming the path when no codec can write there.
VideoResult write_episode_video(const std::string& path, const SceneView& scene,
                                const EpisodeView& episode, const HeatMap* heat,
                                const VideoOptions& options = {});

/// What a video file holds, as read back by OpenCV.
struct VideoInfo {
  int frames = 0;    // frames decoded (counted by reading them all)
  int width = 0;     // px
  int height = 0;    // px
  double fps = 0.0;  // as stored in the container
};

/// Opens (through FFmpeg, else OpenCV's own MJPEG reader) and decodes a video
/// file; its job is reading that file (replays, tests). Throws IoError naming
/// the path when it does not exist or cannot be opened.
VideoInfo probe_video(const std::string& path);

/// Number of frames write_episode_video makes for n steps at this stride.
int video_frame_count(int steps, int stride) noexcept;

}  // namespace auvplan::viz
