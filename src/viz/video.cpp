#include "auvplan/viz/video.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/videoio.hpp>
#include <span>

#include "auvplan/core/angles.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/core/validate.hpp"
#include "auvplan/viz/figures.hpp"
#include "viz/cv_adapter.hpp"
#include "viz/episode_data.hpp"
#include "viz/plot_impl.hpp"
#include "viz/scene_draw.hpp"

namespace auvplan::viz {

using detail::Range;

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string with_extension(const std::string& path, const std::string& ext) {
  return std::filesystem::path(path).replace_extension(ext).string();
}

// Removes the temporary unless released (the file was renamed into place).
struct TempGuard {
  std::string path;
  bool armed = false;
  ~TempGuard() {
    if (armed) std::remove(path.c_str());
  }
};

struct Attempt {
  int api;
  const char* fourcc;
  std::string target;  // final path
};

std::string format_value(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::span<const double> head(const std::vector<double>& v, std::size_t count) {
  return {v.data(), count};
}

}  // namespace

int video_frame_count(int steps, int stride) noexcept {
  if (steps <= 0) return 0;
  const int s = std::max(1, stride);
  return (steps - 1) / s + 1 + ((steps - 1) % s != 0 ? 1 : 0);
}

VideoResult write_episode_video(const std::string& path, const SceneView& scene,
                                const EpisodeView& ep, const HeatMap* heat,
                                const VideoOptions& options) {
  const std::string what = "write_episode_video(" + path + ")";
  // Inputs.
  Issues issues;
  const IssueSink sink(issues);
  sink.include("scene", validate(scene));
  sink.include("episode", validate(ep));
  if (heat) sink.include("heat", validate(*heat));
  if (!(options.fps > 0.0 && options.fps <= 240.0))
    issues.push_back({"options.fps", "must be in (0, 240], got " + std::to_string(options.fps)});
  if (options.stride < 1)
    issues.push_back({"options.stride", "must be >= 1, got " + std::to_string(options.stride)});
  if (options.width % 2 != 0 || options.height % 2 != 0)
    issues.push_back({"options.width", "width and height must be even for the codecs, got " +
                                           std::to_string(options.width) + " x " +
                                           std::to_string(options.height)});
  const std::string ext = lower_extension(path);
  if (ext != ".mp4" && ext != ".avi")
    issues.push_back({"path", "must end in .mp4 or .avi, got '" + path + "'"});
  detail::throw_if(issues, what);
  detail::check_size(what, "options.width", options.width, 320, 4096);
  detail::check_size(what, "options.height", options.height, 240, 4096);
  const detail::EpisodeData d = detail::episode_data(scene, ep);
  const std::size_t n = ep.t.size();

  // Background: title band, top view left, side view and SNR (or pose) panel right.
  const int W = options.width, H = options.height, band = 40;
  const int wl = std::min(
      W - 300, static_cast<int>(std::lround((H - band) * 1.0 + (heat ? Panel::kColorbarSlot : 0))));
  Canvas background(W, H);
  Panel top = background.add_panel(detail::top_view_spec(scene, PixelRect{0, band, wl, H - band},
                                                         "top", "top view", heat ? 1 : 0));
  if (heat) {
    double lo = 0, hi = 1;
    detail::heat_range(*heat, lo, hi);
    top.heatmap(heat->x0, heat->x1, heat->y0, heat->y1, heat->values, Colormap::viridis, lo, hi,
                0.65);
    background.colorbar(top.colorbar_slot(0), Colormap::viridis, lo, hi, heat->label, 0.35);
  }
  detail::Labels labels;
  detail::reserve_start_target_top(top, scene, labels);
  detail::draw_obstacles_top(top, scene, false, labels);
  detail::draw_buoys_top(top, scene, false, labels);
  detail::draw_start_target_top(top, scene);
  const int hr = (H - band) / 2;
  Panel side = background.add_panel(
      detail::side_view_spec(scene, PixelRect{wl, band, W - wl, hr}, "side", "side view (x-z)"));
  detail::draw_scene_side(side, scene);

  const bool snr = ep.snr_db.cols() > 0;
  Range r;
  if (snr) {
    for (Eigen::Index j = 0; j < ep.snr_db.cols(); ++j)
      r.add(std::span<const double>(ep.snr_db.col(j).data(), n));
    r.add(ep.snr_threshold_db);
  } else {
    r.add(ep.x);
    r.add(ep.y);
    r.add(ep.z);
  }
  PanelSpec ts;
  ts.id = snr ? "snr" : "state";
  ts.title = snr ? "SNR per buoy" : "position";
  ts.cell = PixelRect{wl, band + hr, W - wl, H - band - hr};
  ts.x.title = "t [s]";
  ts.x.lo = ep.t.front();
  ts.x.hi = ep.t.back();
  ts.x.nice = false;
  ts.y.title = snr ? "SNR [dB]" : "x, y, z [m]";
  ts.y.lo = r.low(0.0);
  ts.y.hi = r.high(1.0);
  Panel series = background.add_panel(ts);
  // The whole series faint; each frame draws the part up to now on top.
  const auto series_column = [&](Eigen::Index j) -> std::vector<double> {
    if (snr) return std::vector<double>(ep.snr_db.col(j).data(), ep.snr_db.col(j).data() + n);
    return j == 0 ? ep.x : j == 1 ? ep.y : ep.z;
  };
  const Eigen::Index lines = snr ? ep.snr_db.cols() : 3;
  std::vector<std::vector<double>> cols;
  std::vector<LegendEntry> legend;
  for (Eigen::Index j = 0; j < lines; ++j) {
    cols.push_back(series_column(j));
    LineStyle faint;
    faint.color = lighten(categorical(static_cast<int>(j)), 0.7);
    series.polyline(ep.t, cols.back(), faint);
    LegendEntry e;
    e.label = snr ? d.buoy_names[static_cast<std::size_t>(j)]
                  : std::string(j == 0   ? "x"
                                : j == 1 ? "y"
                                         : "z");
    e.color = categorical(static_cast<int>(j));
    legend.push_back(e);
  }
  if (snr && std::isfinite(ep.snr_threshold_db)) {
    series.hline(ep.snr_threshold_db, LineStyle{detail::kThresholdColor, 1, LineDash::dashed});
    legend.push_back(LegendEntry{"SNR_th", detail::kThresholdColor, LegendKind::line,
                                 LineDash::dashed, Marker::circle, 1, 1.0});
  }
  series.legend(legend, Corner::best);
  const std::string title = options.title.empty() ? ep.name : options.title;

  // Writer: the first codec that opens, under a temporary name with the right extension.
  std::vector<Attempt> attempts;
  if (ext == ".mp4") {
    attempts.push_back({cv::CAP_FFMPEG, "mp4v", path});
    attempts.push_back({cv::CAP_OPENCV_MJPEG, "MJPG", with_extension(path, ".avi")});
  } else {
    attempts.push_back({cv::CAP_OPENCV_MJPEG, "MJPG", path});
    attempts.push_back({cv::CAP_FFMPEG, "MJPG", path});
  }
  cv::VideoWriter writer;
  TempGuard guard;
  const Attempt* used = nullptr;
  for (const Attempt& a : attempts) {
    const std::string tmp = detail::temporary_path(a.target, lower_extension(a.target));
    bool ok = false;
    try {
      ok = writer.open(tmp, a.api,
                       cv::VideoWriter::fourcc(a.fourcc[0], a.fourcc[1], a.fourcc[2], a.fourcc[3]),
                       options.fps, cv::Size(W, H), true);
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (ok) {
      guard.path = tmp;
      guard.armed = true;
      used = &a;
      break;
    }
    std::remove(tmp.c_str());
  }
  if (!used)
    throw IoError(path + ": cannot open a video writer there (tried " +
                  std::string(ext == ".mp4" ? "mp4v in .mp4 through FFmpeg and MJPG in .avi"
                                            : "MJPG in .avi") +
                  "); check that the directory exists and is writable");

  // Frames: steps 0, stride, 2 stride, ... and the last step.
  std::vector<std::size_t> steps;
  for (std::size_t k = 0; k < n; k += static_cast<std::size_t>(options.stride)) steps.push_back(k);
  if (steps.back() != n - 1) steps.push_back(n - 1);
  for (std::size_t k : steps) {
    Canvas frame = background;
    Panel ftop = frame.panel(0), fside = frame.panel(1), fseries = frame.panel(2);
    const std::size_t m = k + 1;
    LineStyle path_style;
    path_style.color = detail::kPathColor;
    path_style.width = 2;
    ftop.polyline(head(ep.x, m), head(ep.y, m), path_style);
    fside.polyline(head(ep.x, m), head(ep.z, m), path_style);
    detail::draw_vehicle_top(ftop, ep.x[k], ep.y[k], ep.psi[k], 20, detail::kVehicleColor);
    detail::draw_vehicle_side(fside, ep.x[k], ep.z[k], ep.psi[k], 16, detail::kVehicleColor);
    for (Eigen::Index j = 0; j < lines; ++j) {
      LineStyle s;
      s.color = categorical(static_cast<int>(j));
      s.width = 2;
      fseries.polyline(head(ep.t, m), head(cols[static_cast<std::size_t>(j)], m), s);
    }
    LineStyle cursor;
    cursor.color = Color{90, 90, 90};
    fseries.vline(ep.t[k], cursor);
    // Title band: name, time, step and the quantities the paper watches.
    const double smax = d.snr_max.empty() ? std::numeric_limits<double>::quiet_NaN() : d.snr_max[k];
    double cmin = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < ep.clearance.cols(); ++j)
      if (std::isfinite(ep.clearance(static_cast<Eigen::Index>(k), j)))
        cmin = std::min(cmin, ep.clearance(static_cast<Eigen::Index>(k), j));
    std::string info =
        (title.empty() ? "" : title + "   ") + "t = " + format_value(ep.t[k], 2) + " s   step " +
        std::to_string(k + 1) + "/" + std::to_string(n) + "   SNR_max = " + format_value(smax, 1) +
        " dB   min clearance = " + format_value(cmin, 2) + " m   psi = " +
        format_value(std::isfinite(ep.psi[k]) ? rad_to_deg(ep.psi[k]) : ep.psi[k], 0) + " deg";
    frame.text(14, 26, info, TextStyle{Color{30, 30, 30}, 0.55, 1, HAlign::left, VAlign::bottom});
    writer.write(detail::CanvasAccess::mat(frame));
  }
  writer.release();

  // Commit: a non-empty file renamed into place.
  std::error_code ec;
  const auto size = std::filesystem::file_size(guard.path, ec);
  if (ec || size == 0) throw IoError(path + ": the video writer produced no data");
  detail::commit_temporary(guard.path, used->target);
  guard.armed = false;
  return VideoResult{used->target, used->fourcc, static_cast<int>(steps.size()), W, H};
}

VideoInfo probe_video(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw IoError(path + ": no such video file");
  // The backends our writer uses first; CAP_ANY would also try GStreamer, which
  // is slow to fail and logs to stderr.
  cv::VideoCapture cap;
  bool ok = false;
  for (int api : {cv::CAP_FFMPEG, cv::CAP_OPENCV_MJPEG}) {
    try {
      ok = cap.open(path, api);
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (ok && cap.isOpened()) break;
  }
  if (!ok || !cap.isOpened()) throw IoError(path + ": cannot open the video for reading");
  VideoInfo info;
  info.fps = cap.get(cv::CAP_PROP_FPS);
  cv::Mat frame;
  while (cap.read(frame)) {
    if (info.frames == 0) {
      info.width = frame.cols;
      info.height = frame.rows;
    }
    ++info.frames;
  }
  return info;
}

}  // namespace auvplan::viz
