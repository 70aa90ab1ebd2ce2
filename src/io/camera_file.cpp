#include "auvplan/io/camera_file.hpp"

#include <cmath>
#include <opencv2/core.hpp>

#include "auvplan/core/error.hpp"
#include "io/document.hpp"

namespace auvplan::io {

namespace {

class CameraFile {
 public:
  CameraFile(const std::string& text, const std::string& name) : name_(name) {
    try {
      fs_.open(text,
               cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_AUTO);
    } catch (const cv::Exception& e) {
      // OpenCV's parsers put "(line): what" in the function field of their exception.
      if (e.code == cv::Error::StsParseError && e.func.size() > 1 && e.func[0] == '(') {
        const std::size_t close = e.func.find("): ");
        if (close != std::string::npos)
          fail("line " + e.func.substr(1, close - 1), e.func.substr(close + 3));
      }
      fail("",
           "is not in OpenCV's calibration file layout; expected a first line '%YAML:1.0' "
           "(or OpenCV XML or JSON)");
    }
    if (!fs_.isOpened()) fail("", "cannot be read as an OpenCV calibration file");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(name_ + (key.empty() ? "" : ": " + key) + ": " + what);
  }

  /// The matrix at `key` as one row of doubles; empty when absent and not `required`.
  cv::Mat matrix(const std::string& key, bool required) const {
    const cv::FileNode node = fs_[key];
    if (node.empty()) {
      if (required) fail(key, "is missing; expected an !!opencv-matrix");
      return {};
    }
    cv::Mat m;
    try {
      node >> m;
    } catch (const cv::Exception& e) {
      fail(key, "is not an !!opencv-matrix (" + std::string(e.err) + ")");
    }
    if (m.empty() || m.channels() != 1) fail(key, "is not an !!opencv-matrix of numbers");
    m.convertTo(m, CV_64F);
    return m.reshape(1, 1);
  }

  /// `m` (from matrix(key)) has shape rows x cols, in either orientation for a vector.
  void expect_shape(const std::string& key, const cv::Mat& m, int rows, int cols) const {
    const cv::FileNode node = fs_[key];
    const int r = static_cast<int>(node["rows"]), c = static_cast<int>(node["cols"]);
    if (!((r == rows && c == cols) || (r == cols && c == rows)) ||
        m.total() != static_cast<std::size_t>(rows * cols))
      fail(key, "is " + std::to_string(r) + " x " + std::to_string(c) + "; expected " +
                    std::to_string(rows) + " x " + std::to_string(cols));
  }

  int integer(const std::string& key) const {
    const cv::FileNode node = fs_[key];
    if (!node.isInt())
      fail(key, node.empty() ? "is missing; expected an integer" : "must be an integer");
    return static_cast<int>(node);
  }

  /// The number at `key`, or `fallback` when it is absent.
  double number(const std::string& key, double fallback) const {
    const cv::FileNode node = fs_[key];
    if (node.empty()) return fallback;
    if (!node.isReal() && !node.isInt()) fail(key, "must be a number (m)");
    return static_cast<double>(node);
  }

 private:
  std::string name_;
  cv::FileStorage fs_;
};

}  // namespace

vision::StereoRigParams parse_camera_file(const std::string& text, const std::string& name,
                                          const vision::StereoRigParams& base) {
  const CameraFile file(text, name);
  vision::StereoRigParams rig = base;
  vision::CameraIntrinsics& k = rig.intrinsics;
  k.width = file.integer("image_width");
  k.height = file.integer("image_height");
  const cv::Mat km = file.matrix("camera_matrix", true);
  file.expect_shape("camera_matrix", km, 3, 3);
  const double fx = km.at<double>(0), fy = km.at<double>(4);
  if (!(std::abs(fx - fy) <= 1e-3 * std::abs(fx)))
    file.fail("camera_matrix", "has fx = " + std::to_string(fx) +
                                   " and fy = " + std::to_string(fy) +
                                   "; expected square pixels (fx = fy to 1e-3)");
  if (km.at<double>(1) != 0.0) file.fail("camera_matrix", "has a skew term; expected 0");
  k.f_px = fx;
  k.cx = km.at<double>(2);
  k.cy = km.at<double>(5);
  const cv::Mat d = file.matrix("distortion_coefficients", false);
  if (!d.empty()) {
    // auvplan's lens model is k1, k2, p1, p2 (vision/camera_intrinsics.hpp); a k3 of 0 is fine.
    if (d.total() != 4 && d.total() != 5)
      file.fail("distortion_coefficients",
                "has " + std::to_string(d.total()) +
                    " coefficients; expected 4 or 5 (k1, k2, p1, p2[, k3 = 0])");
    if (d.total() == 5 && d.at<double>(4) != 0.0)
      file.fail("distortion_coefficients", "has k3 = " + std::to_string(d.at<double>(4)) +
                                               "; auvplan's lens model has no k3, expected 0");
    k.k1 = d.at<double>(0), k.k2 = d.at<double>(1), k.p1 = d.at<double>(2), k.p2 = d.at<double>(3);
  }
  rig.baseline_h = file.number("baseline_h", rig.baseline_h);
  rig.baseline_v = file.number("baseline_v", rig.baseline_v);
  const Issues issues = vision::validate(rig);
  if (!issues.empty()) throw ConfigError(name + ": " + format_issues(issues));
  return rig;
}

vision::StereoRigParams load_camera_file(const std::string& path,
                                         const vision::StereoRigParams& base) {
  return parse_camera_file(detail::read_text_file(path), path, base);
}

}  // namespace auvplan::io
