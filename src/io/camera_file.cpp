#include "auvplan/io/camera_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "io/document.hpp"
#include "io/yaml_reader.hpp"

namespace auvplan::io {

namespace {

/// OpenCV writes "%YAML:1.0" where YAML has "%YAML 1.0"; the line is blanked (not removed, so
/// every line keeps its number in messages). The !!opencv-matrix tags are valid YAML.
std::string without_opencv_directive(std::string text) {
  if (text.rfind("%YAML:", 0) == 0) text.replace(0, text.find('\n'), "");
  return text;
}

class CameraFile {
 public:
  CameraFile(const std::string& text, const std::string& name)
      : name_(name), root_(detail::parse_yaml(without_opencv_directive(text), name)) {
    if (!root_.IsMap()) fail(root_, "", "expected a mapping of calibration keys");
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key,
                         const std::string& what) const {
    const YAML::Mark m = at.Mark();
    throw ConfigError({LocatedIssue{name_, m.is_null() ? 0 : m.line + 1,
                                    m.is_null() ? 0 : m.column + 1, key, what}});
  }

  YAML::Node node(const std::string& key) const { return root_[key]; }

  double number(const YAML::Node& n, const std::string& key) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(n, key, "expected a finite number");
    return v;
  }

  /// A whole number in [1, 65536] (image sizes, matrix shapes).
  int count(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (v != std::floor(v) || v < 1 || v > 65536) fail(n, key, "expected an integer in [1, 65536]");
    return static_cast<int>(v);
  }

  int integer(const std::string& key) const {
    const YAML::Node n = node(key);
    if (!n) fail(root_, key, "is missing; expected the image size in pixels");
    return count(n, key);
  }

  /// The `data` of the !!opencv-matrix at `key`, checked against its rows x cols (a vector in
  /// either orientation); empty when absent and not required.
  std::vector<double> matrix(const std::string& key, bool required) const {
    const YAML::Node n = node(key);
    if (!n) {
      if (required) fail(root_, key, "is missing; expected an !!opencv-matrix");
      return {};
    }
    if (!n.IsMap() || !n["rows"] || !n["cols"] || !n["data"] || !n["data"].IsSequence())
      fail(n, key, "expected an !!opencv-matrix (rows, cols, dt, data)");
    const int rows = count(n["rows"], key + ".rows"), cols = count(n["cols"], key + ".cols");
    const YAML::Node data = n["data"];
    if (static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols) != data.size())
      fail(data, key + ".data",
           "has " + std::to_string(data.size()) + " numbers; rows x cols is " +
               std::to_string(rows) + " x " + std::to_string(cols));
    std::vector<double> out;
    for (std::size_t i = 0; i < data.size(); ++i)
      out.push_back(number(data[i], key + ".data[" + std::to_string(i) + "]"));
    return out;
  }

  /// The number at `key`, or `fallback` when absent.
  double number_or(const std::string& key, double fallback) const {
    const YAML::Node n = node(key);
    return n ? number(n, key) : fallback;
  }

 private:
  std::string name_;
  YAML::Node root_;
};

void read_intrinsics(const CameraFile& file, vision::CameraIntrinsics& k) {
  k.width = file.integer("image_width");
  k.height = file.integer("image_height");
  const std::vector<double> km = file.matrix("camera_matrix", true);
  const YAML::Node at = file.node("camera_matrix");
  if (km.size() != 9) file.fail(at, "camera_matrix", "expected 3 x 3 numbers");
  const double fx = km[0], fy = km[4];
  if (!(std::abs(fx - fy) <= 1e-3 * std::abs(fx)))
    file.fail(at, "camera_matrix",
              "has fx = " + std::to_string(fx) + " and fy = " + std::to_string(fy) +
                  "; expected square pixels (fx = fy to 1e-3)");
  if (km[1] != 0.0) file.fail(at, "camera_matrix", "has a skew term; expected 0");
  k.f_px = fx;
  k.cx = km[2];
  k.cy = km[5];
  const std::vector<double> d = file.matrix("distortion_coefficients", false);
  if (d.empty()) return;
  const YAML::Node dat = file.node("distortion_coefficients");
  // auvplan's lens model is k1, k2, p1, p2 (vision/camera_intrinsics.hpp); a k3 of 0 is fine.
  if (d.size() != 4 && d.size() != 5)
    file.fail(dat, "distortion_coefficients",
              "has " + std::to_string(d.size()) +
                  " coefficients; expected 4 or 5 (k1, k2, p1, p2[, k3 = 0])");
  if (d.size() == 5 && d[4] != 0.0)
    file.fail(dat, "distortion_coefficients",
              "has k3 = " + std::to_string(d[4]) + "; auvplan's lens model has no k3, expected 0");
  k.k1 = d[0], k.k2 = d[1], k.p1 = d[2], k.p2 = d[3];
}

}  // namespace

vision::StereoRigParams parse_camera_file(const std::string& text, const std::string& name,
                                          const vision::StereoRigParams& base) {
  const CameraFile file(text, name);
  vision::StereoRigParams rig = base;
  read_intrinsics(file, rig.intrinsics);
  rig.baseline_h = file.number_or("baseline_h", rig.baseline_h);
  rig.baseline_v = file.number_or("baseline_v", rig.baseline_v);
  const Issues issues = vision::validate(rig);
  if (!issues.empty()) throw ConfigError(name + ": " + format_issues(issues));
  return rig;
}

vision::StereoRigParams load_camera_file(const std::string& path,
                                         const vision::StereoRigParams& base) {
  return parse_camera_file(detail::read_text_file(path), path, base);
}

}  // namespace auvplan::io
