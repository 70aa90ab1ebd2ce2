#include "auvplan/perception/detect.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "auvplan/core/validate.hpp"

namespace auvplan::perception {

namespace {

/// The value at rank (count + 1) / 2 of a 256-bin histogram: the lower median.
int histogram_median(const std::array<int, 256>& hist, int count) {
  const int half = (count + 1) / 2;
  int seen = 0;
  for (int b = 0; b < 256; ++b)
    if ((seen += hist[static_cast<std::size_t>(b)]) >= half) return b;
  return 255;
}

/// Per pixel, the largest departure of a channel from its row's median (grey levels).
cv::Mat row_departures(const cv::Mat& bgr) {
  cv::Mat dev(bgr.rows, bgr.cols, CV_8UC1);
  for (int r = 0; r < bgr.rows; ++r) {
    std::array<std::array<int, 256>, 3> hist{};
    const std::uint8_t* row = bgr.ptr<std::uint8_t>(r);
    for (int c = 0; c < bgr.cols; ++c)
      for (int ch = 0; ch < 3; ++ch) ++hist[static_cast<std::size_t>(ch)][row[3 * c + ch]];
    std::array<int, 3> median{};
    for (std::size_t ch = 0; ch < 3; ++ch) median[ch] = histogram_median(hist[ch], bgr.cols);
    std::uint8_t* out = dev.ptr<std::uint8_t>(r);
    for (int c = 0; c < bgr.cols; ++c) {
      int d = 0;
      for (int ch = 0; ch < 3; ++ch)
        d = std::max(d, std::abs(row[3 * c + ch] - median[static_cast<std::size_t>(ch)]));
      out[c] = static_cast<std::uint8_t>(d);
    }
  }
  return dev;
}

/// The threshold of the file comment: max(min_contrast, noise_factor * 1.4826 * median
/// departure), the median departure being the picture's median absolute deviation.
double departure_threshold(const cv::Mat& dev, const DetectorParams& p) {
  std::array<int, 256> hist{};
  for (int r = 0; r < dev.rows; ++r)
    for (int c = 0; c < dev.cols; ++c) ++hist[dev.at<std::uint8_t>(r, c)];
  const double sigma = 1.4826 * histogram_median(hist, dev.rows * dev.cols);
  return std::max(p.min_contrast, p.noise_factor * sigma);
}

/// Mean of the pixel centres on the blob's first and last column and row.
struct Extremes {
  int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
  double lo_sum = 0.0, hi_sum = 0.0;
  int lo_count = 0, hi_count = 0;

  void add(int key, double other) {
    if (key < lo) lo = key, lo_sum = 0.0, lo_count = 0;
    if (key == lo) lo_sum += other, ++lo_count;
    if (key > hi) hi = key, hi_sum = 0.0, hi_count = 0;
    if (key == hi) hi_sum += other, ++hi_count;
  }
};

Detection describe_blob(const cv::Mat& labels, int id, const cv::Rect& box, const cv::Mat& bgr) {
  Detection d;
  Vec2 sum = Vec2::Zero();
  Vec3 colour = Vec3::Zero();
  Extremes columns, rows;
  for (int r = box.y; r < box.y + box.height; ++r)
    for (int c = box.x; c < box.x + box.width; ++c) {
      if (labels.at<int>(r, c) != id) continue;
      sum += Vec2(c + 0.5, r + 0.5);
      const cv::Vec3b& v = bgr.at<cv::Vec3b>(r, c);
      colour += Vec3(v[2], v[1], v[0]);
      ++d.area_px;
      columns.add(c, r + 0.5);
      rows.add(r, c + 0.5);
    }
  d.centre = sum / d.area_px;
  d.mean_rgb = colour / d.area_px;
  d.left = Vec2(columns.lo + 0.5, columns.lo_sum / columns.lo_count);
  d.right = Vec2(columns.hi + 0.5, columns.hi_sum / columns.hi_count);
  d.top = Vec2(rows.lo_sum / rows.lo_count, rows.lo + 0.5);
  d.bottom = Vec2(rows.hi_sum / rows.hi_count, rows.hi + 0.5);
  return d;
}

double along(vision::StereoPair pair, const Vec2& v) {
  return pair == vision::StereoPair::horizontal ? v.x() : v.y();
}
double across(vision::StereoPair pair, const Vec2& v) {
  return pair == vision::StereoPair::horizontal ? v.y() : v.x();
}
/// The blob's extent across the baseline, px.
double extent_across(vision::StereoPair pair, const Detection& d) {
  return pair == vision::StereoPair::horizontal ? d.bottom.y() - d.top.y()
                                                : d.right.x() - d.left.x();
}

MatchedObstacle measure(const vision::StereoRig& rig, vision::StereoPair pair, int i, int j,
                        const Detection& a, const Detection& b) {
  const auto angles = [&](const Vec2& pa, const Vec2& pb) {
    return pair == vision::StereoPair::horizontal
               ? vision::horizontal_angles(rig.intrinsics(), pa, pb)
               : vision::vertical_angles(rig.intrinsics(), pa, pb);
  };
  MatchedObstacle m;
  m.first = i;
  m.second = j;
  m.angles = angles(a.centre, b.centre);
  m.theta = std::numbers::pi - m.angles.first - m.angles.second;
  for (const auto& [pa, pb] :
       {std::pair{a.centre, b.centre}, std::pair{a.left, b.left}, std::pair{a.right, b.right},
        std::pair{a.top, b.top}, std::pair{a.bottom, b.bottom}})
    m.theta_windowed =
        std::max(m.theta_windowed, vision::windowed_parallax(angles(pa, pb), rig.window(pair)));
  return m;
}

/// blobs(pixel) = k + 1 for the pixels of the k-th detection in the returned order, else 0.
void write_blob_labels(const cv::Mat& components, const std::vector<int>& ids,
                       const std::vector<std::size_t>& order, LabelImage& blobs) {
  int largest = 0;
  for (int id : ids) largest = std::max(largest, id);
  std::vector<std::uint16_t> rank(static_cast<std::size_t>(largest) + 1, 0);
  constexpr std::size_t kMaxLabelled = 65535;
  for (std::size_t k = 0; k < order.size() && k < kMaxLabelled; ++k)
    rank[static_cast<std::size_t>(ids[order[k]])] = static_cast<std::uint16_t>(k + 1);
  blobs.width = components.cols;
  blobs.height = components.rows;
  blobs.ids.assign(static_cast<std::size_t>(components.cols) * components.rows, 0);
  for (int r = 0; r < components.rows; ++r)
    for (int c = 0; c < components.cols; ++c) {
      const int id = components.at<int>(r, c);
      if (id > 0 && id <= largest)
        blobs.ids[static_cast<std::size_t>(r) * components.cols + c] =
            rank[static_cast<std::size_t>(id)];
    }
}

}  // namespace

Issues validate(const DetectorParams& p) {
  Issues issues;
  IssueSink sink(issues);
  sink.in_range("min_contrast", p.min_contrast, 1.0, 255.0);
  sink.in_range("noise_factor", p.noise_factor, 0.0, 100.0);
  sink.in_range("min_area_px", p.min_area_px, 1.0, 1e8);
  return issues;
}

Issues validate(const MatchParams& p) {
  Issues issues;
  IssueSink(issues).in_range("epipolar_tolerance_px", p.epipolar_tolerance_px, 0.0, 1e4);
  return issues;
}

std::vector<Detection> detect_obstacles(const Image& image, const DetectorParams& p,
                                        LabelImage* blobs) {
  if (Issues issues = validate(p); !issues.empty())
    throw ConfigError("perception: " + format_issues(issues));
  require_nonempty(image, "detect_obstacles");
  // The Mat header shares the buffer; nothing below writes to it.
  const cv::Mat bgr(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.bgr.data()));
  const cv::Mat dev = row_departures(bgr);
  cv::Mat mask;
  cv::threshold(dev, mask, departure_threshold(dev, p), 255, cv::THRESH_BINARY);
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<Detection> out;
  std::vector<int> ids;
  for (int id = 1; id < n; ++id) {
    if (stats.at<int>(id, cv::CC_STAT_AREA) < p.min_area_px) continue;
    const cv::Rect box(stats.at<int>(id, cv::CC_STAT_LEFT), stats.at<int>(id, cv::CC_STAT_TOP),
                       stats.at<int>(id, cv::CC_STAT_WIDTH), stats.at<int>(id, cv::CC_STAT_HEIGHT));
    out.push_back(describe_blob(labels, id, box, bgr));
    ids.push_back(id);
  }
  std::vector<std::size_t> order(out.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return out[a].area_px > out[b].area_px; });
  std::vector<Detection> sorted;
  sorted.reserve(out.size());
  for (std::size_t k : order) sorted.push_back(out[k]);
  if (blobs) write_blob_labels(labels, ids, order, *blobs);
  return sorted;
}

std::vector<MatchedObstacle> match_pair(const vision::StereoRig& rig, vision::StereoPair pair,
                                        const std::vector<Detection>& first,
                                        const std::vector<Detection>& second,
                                        const MatchParams& p) {
  if (Issues issues = validate(p); !issues.empty())
    throw ConfigError("perception: " + format_issues(issues));
  std::vector<MatchedObstacle> out;
  if (!p.rectified && first.size() == 1 && second.size() == 1) {
    out.push_back(measure(rig, pair, 0, 0, first[0], second[0]));
    return out;
  }
  struct Candidate {
    double cost;
    int i, j;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < first.size(); ++i)
    for (std::size_t j = 0; j < second.size(); ++j) {
      const Detection &a = first[i], &b = second[j];
      if (along(pair, a.centre) - along(pair, b.centre) <= 0.0) continue;
      const double off = std::abs(across(pair, a.centre) - across(pair, b.centre));
      const double slack = 0.5 * std::abs(extent_across(pair, a) - extent_across(pair, b));
      if (p.rectified && off > p.epipolar_tolerance_px + slack) continue;
      // Rows first; colour (grey levels) breaks ties between blobs on one row.
      const double colour = (a.mean_rgb - b.mean_rgb).norm();
      candidates.push_back(
          {(p.rectified ? off : 0.0) + colour / 16.0, static_cast<int>(i), static_cast<int>(j)});
    }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  std::vector<bool> used_first(first.size()), used_second(second.size());
  for (const Candidate& c : candidates) {
    const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
    if (used_first[i] || used_second[j]) continue;
    used_first[i] = used_second[j] = true;
    out.push_back(measure(rig, pair, c.i, c.j, first[i], second[j]));
  }
  std::stable_sort(out.begin(), out.end(), [](const MatchedObstacle& a, const MatchedObstacle& b) {
    return a.first < b.first;
  });
  return out;
}

PairMeasurement measure_pair(const vision::StereoRig& rig, vision::StereoPair pair,
                             const Image& first, const Image& second,
                             const DetectorParams& detector, const MatchParams& match) {
  const bool h = pair == vision::StereoPair::horizontal;
  const vision::CameraIntrinsics& k = rig.intrinsics();
  for (const auto& [image, cam] :
       {std::pair{&first, h ? "A" : "C"}, std::pair{&second, h ? "B" : "D"}})
    if (image->width != k.width || image->height != k.height)
      throw ConfigError("camera " + std::string(cam) + "'s picture is " +
                        std::to_string(image->width) + " x " + std::to_string(image->height) +
                        " px; the camera intrinsics are for " + std::to_string(k.width) + " x " +
                        std::to_string(k.height) + " px");
  PairMeasurement m;
  m.first = detect_obstacles(first, detector);
  m.second = detect_obstacles(second, detector);
  m.matches = match_pair(rig, pair, m.first, m.second, match);
  return m;
}

}  // namespace auvplan::perception
