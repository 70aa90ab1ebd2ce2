#include "auvplan/perception/detect.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <queue>
#include <tuple>

#include "auvplan/core/validate.hpp"
#include "perception/gradients.hpp"

namespace auvplan::perception {

namespace {

/// The least t in [lo, hi] for which `enough` holds, `enough` being monotone and holding at
/// hi. Searched by galloping out from `guess` and then bisecting, so that a guess within a grey
/// level or two of the answer costs two or three calls instead of eight.
template <typename Enough>
int least_enough(int lo, int hi, int guess, Enough enough) {
  guess = std::clamp(guess, lo, hi);
  if (enough(guess)) {  // at most guess: gallop down
    hi = guess;
    for (int step = 1; hi - step >= lo; step *= 2) {
      if (!enough(hi - step)) {
        lo = hi - step + 1;
        break;
      }
      hi -= step;
    }
  } else {  // above guess: gallop up
    lo = guess + 1;
    for (int step = 1; lo + step - 1 < hi; step *= 2) {
      if (enough(lo + step - 1)) {
        hi = lo + step - 1;
        break;
      }
      lo += step;
    }
  }
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (enough(mid))
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}

/// The most 0/1 terms a 16-bit count holds. Counts of bytes are summed in 16-bit lanes, a
/// block at a time: an int count made the compiler widen every byte to 32 bits, which took
/// most of such a loop's time.
constexpr std::size_t kCountBlock = 65535;

/// How many of the n bytes at v are at most t (0 <= t <= 255).
long count_at_most(const std::uint8_t* __restrict v, std::size_t n, int t) {
  const std::uint8_t limit = static_cast<std::uint8_t>(t);
  long total = 0;
  for (std::size_t start = 0; start < n; start += kCountBlock) {
    const std::size_t end = std::min(n, start + kCountBlock);
    std::uint16_t block = 0;
    for (std::size_t i = start; i < end; ++i) block += v[i] <= limit;
    total += block;
  }
  return total;
}

/// The lower median (rank (count + 1) / 2) of the `count` bytes of the n at v that are at most
/// `cap` (0 <= cap <= 255, count >= 1): the least t with that many bytes at most t. Found by
/// counting from 0 up: the bytes are noise and departures of a few grey levels, so it takes a
/// handful of passes, each much cheaper than a histogram's increment per byte.
int lower_median_at_most(const std::uint8_t* v, std::size_t n, long count, int cap) {
  const long half = (count + 1) / 2;
  return least_enough(0, cap, 0, [&](int t) { return count_at_most(v, n, t) >= half; });
}

using Colour = std::array<int, 3>;

// Times the sensor noise's standard deviation below which a gradient of the smoothed picture is
// not a depth edge: a 5 x 5 Gaussian of sigma 1.2 and a Sobel pair leave noise of about 2.2 s
// in |dx| + |dy|, so 2.5 s keeps the cut off all but a few noise pixels, which the opening
// then removes.
constexpr double kEdgeNoiseFactor = 2.5;
// Rounds of regrowth after the cut: the 5 x 5 blur and the Sobel pair mark up to about 4 px
// across a jump, and growing through 4-neighbours takes up to twice that to fill a corner.
constexpr int kRegrowSteps = 8;
// Parts whose border's jump is under this share of edge_contrast (in grey levels) join: 3 at
// the default, which keeps a sphere lit steeply enough to trip the cut in one piece under
// noise of sigma 3 (tests/perception/detect_test.cpp), where 2 splits it.
constexpr double kJoinShare = 0.3;
// A border pair's jump (border_jumps) on a ramp, in units of the sensor noise's sigma: a step
// fitted with a ramp to about a dozen samples, at the best of about ten splits.
constexpr double kPairNoise = 1.5;

/// The picture's channels (B, G, R) as planes. The row statistics of the background tracking
/// run over one channel's bytes of a row at a time, in loops the compiler vectorises; over the
/// interleaved pixels they went one pixel and one histogram counter at a time. The planes and
/// scratch rows are the thread's own, kept between pictures: one Planes per thread at a time.
class Planes {
 public:
  explicit Planes(const cv::Mat& bgr) : rows_(bgr.rows), cols_(bgr.cols) {
    thread_local std::array<cv::Mat, 3> planes;
    cv::split(bgr, planes.data());
    planes_ = &planes;
    thread_local std::vector<std::uint8_t> scratch;
    scratch.resize(2 * static_cast<std::size_t>(cols_));
    departure_ = scratch.data();
    keep_ = departure_ + cols_;
  }
  int rows() const noexcept { return rows_; }
  int cols() const noexcept { return cols_; }
  const std::uint8_t* row(std::size_t ch, int r) const {
    return (*planes_)[ch].ptr<std::uint8_t>(r);
  }

  /// Per pixel of row r, the largest departure of a channel from `b` (a scratch row that
  /// the next call overwrites).
  const std::uint8_t* departures(int r, const Colour& b) const {
    const std::uint8_t* __restrict p0 = row(0, r);
    const std::uint8_t* __restrict p1 = row(1, r);
    const std::uint8_t* __restrict p2 = row(2, r);
    std::uint8_t* __restrict out = departure_;
    const int b0 = b[0], b1 = b[1], b2 = b[2], cols = cols_;
    for (int c = 0; c < cols; ++c)
      out[c] = static_cast<std::uint8_t>(
          std::max(std::max(std::abs(p0[c] - b0), std::abs(p1[c] - b1)), std::abs(p2[c] - b2)));
    return departure_;
  }

  /// The keep mask that kept_median counts over: 1 where `keep(departure)` holds; the count of
  /// such pixels, counted in 16-bit lanes (kCountBlock).
  /// (Byte stores may alias anything, members included: the loops work on local restrict
  /// pointers and counts, or the compiler reloads them every pixel and does not vectorise.)
  template <typename Keep>
  int keep_where(const std::uint8_t* __restrict departure, Keep keep) const {
    std::uint8_t* __restrict out = keep_;
    int kept = 0;
    for (int start = 0; start < cols_; start += static_cast<int>(kCountBlock)) {
      const int end = std::min(cols_, start + static_cast<int>(kCountBlock));
      std::uint16_t block = 0;
      for (int c = start; c < end; ++c) {
        out[c] = keep(departure[c]) ? 1 : 0;
        block += out[c];
      }
      kept += block;
    }
    return kept;
  }
  void keep_all() const { std::fill_n(keep_, cols_, std::uint8_t{1}); }

  /// The lower median (rank (kept + 1) / 2) of `v` over the kept pixels, known to lie in
  /// [lo, hi]: the least t with at least that many kept values <= t. Searched by galloping
  /// out from `guess` and then bisecting: down a picture a row's median is mostly within a
  /// grey level or two of the row before's, two counts instead of eight.
  int kept_median(const std::uint8_t* v, int kept, int lo, int hi, int guess) const {
    const int half = (kept + 1) / 2;
    return least_enough(lo, hi, guess, [&](int t) { return at_most(v, t) >= half; });
  }

  /// Each channel's kept_median over row r, the kept values known to lie within `reach` of
  /// `centre`'s, the search starting from `guess`'s.
  Colour kept_medians(int r, int kept, const Colour& centre, int reach, const Colour& guess) const {
    Colour m{};
    for (std::size_t ch = 0; ch < 3; ++ch)
      m[ch] = kept_median(row(ch, r), kept, std::max(0, centre[ch] - reach),
                          std::min(255, centre[ch] + reach), guess[ch]);
    return m;
  }

 private:
  /// Counted in 16-bit lanes (kCountBlock).
  int at_most(const std::uint8_t* __restrict v, int t) const {
    const std::uint8_t* __restrict keep = keep_;
    const std::uint8_t limit = static_cast<std::uint8_t>(t);
    int n = 0;
    for (int start = 0; start < cols_; start += static_cast<int>(kCountBlock)) {
      const int end = std::min(cols_, start + static_cast<int>(kCountBlock));
      std::uint16_t block = 0;
      for (int c = start; c < end; ++c) block += keep[c] & (v[c] <= limit);
      n += block;
    }
    return n;
  }

  int rows_, cols_;
  const std::array<cv::Mat, 3>* planes_;
  std::uint8_t* departure_;
  std::uint8_t* keep_;
};

/// The per-channel lower median of row r's pixels, and their departures' lower median from it;
/// the row before's, `previous`, to start the searches from.
std::pair<Colour, int> row_median_and_spread(const Planes& p, int r,
                                             const std::pair<Colour, int>& previous) {
  p.keep_all();
  const Colour m = p.kept_medians(r, p.cols(), Colour{}, 255, previous.first);
  return {m, p.kept_median(p.departures(r, m), p.cols(), 0, 255, previous.second)};
}

/// The per-channel lower median of row r's pixels within `tolerance` of `centre` in every
/// channel, and how many there are; {0, 0, 0} when none.
std::pair<Colour, int> median_near(const Planes& p, int r, const Colour& centre, int tolerance) {
  const int kept =
      p.keep_where(p.departures(r, centre), [&](std::uint8_t d) { return d <= tolerance; });
  if (kept == 0) return {Colour{}, 0};
  return {p.kept_medians(r, kept, centre, tolerance, centre), kept};
}

/// The same for the pixels further than `tolerance` from `centre`.
std::pair<Colour, int> median_beyond(const Planes& p, int r, const Colour& centre, int tolerance) {
  const int kept =
      p.keep_where(p.departures(r, centre), [&](std::uint8_t d) { return d > tolerance; });
  if (kept == 0) return {Colour{}, 0};
  return {p.kept_medians(r, kept, Colour{}, 255, Colour{128, 128, 128}), kept};
}

/// The sensor noise's standard deviation, from the differences of horizontally adjacent pixels
/// (1.4826 MAD / sqrt 2 of the green channel): edges are few among them, so obstacles barely
/// move it.
double neighbour_noise(const Planes& planes) {
  const int cols = planes.cols(), steps = std::max(0, cols - 1);
  const std::size_t n = static_cast<std::size_t>(planes.rows()) * static_cast<std::size_t>(steps);
  thread_local std::vector<std::uint8_t> step;
  step.resize(n);
  for (int r = 0; r < planes.rows(); ++r) {
    const std::uint8_t* __restrict green = planes.row(1, r);
    std::uint8_t* __restrict out = step.data() + static_cast<std::size_t>(r) * steps;
    for (int c = 1; c < cols; ++c)
      out[c - 1] = static_cast<std::uint8_t>(std::abs(green[c] - green[c - 1]));
  }
  const long count = static_cast<long>(n);
  return n > 0 ? 1.4826 * lower_median_at_most(step.data(), n, count, 255) / std::sqrt(2.0) : 0.0;
}

/// The fewest pixels of a row near the last background for a track to hold there: 1/80 of the
/// row, at least 8. A near column can fill all but a sliver of water at the picture's side for
/// many rows; with the 1/20 of before, the tracks lost the water there, took the column for it,
/// and the sliver stood out as a false detection.
int fewest_held(int cols) { return std::max(8, cols / 80); }

struct Track {
  std::vector<Colour> background;
  std::vector<char> held_at;  // per row: the track held there
  std::vector<int> kept_at;   // per row: the pixels near the last background, where it held
  int held = 0;
  long inliers = 0;
  double red_share = 0.0;  // mean over the rows of the background's R / (B + G + R)
  int seed = 0;

  /// Whether the track reached row r going in direction `step` from its seed.
  bool passed(int r, int step) const { return step > 0 ? r > seed : r < seed; }
};

double red_share(const Colour& c) { return c[2] / (c[0] + c[1] + c[2] + 3.0); }

/// A track from row `seed`, up and then down. Where an earlier track, going the same way,
/// came to a row from the same colour, the rest of the way is that track's: a row's result
/// depends only on the row and the colour before it, and tracks meet often (every track that
/// loses the water at a row restarts from the row's own median): over 100 poses of the paper
/// scenario this saved a third of the rows' medians.
Track track_from(const Planes& planes, const std::vector<Colour>& plain, int seed,
                 const Colour& start, int tolerance, const std::vector<Track>& earlier) {
  const int rows = planes.rows(), cols = planes.cols();
  const int min_kept = fewest_held(cols);
  Track t;
  t.seed = seed;
  t.background.resize(static_cast<std::size_t>(rows));
  t.held_at.assign(static_cast<std::size_t>(rows), 0);
  t.kept_at.assign(static_cast<std::size_t>(rows), 0);
  t.background[static_cast<std::size_t>(seed)] = start;
  for (const int step : {-1, 1})
    for (int r = seed + step; r >= 0 && r < rows; r += step) {
      const std::size_t at = static_cast<std::size_t>(r);
      const Colour& before = t.background[at - static_cast<std::size_t>(step)];
      const auto same = std::find_if(earlier.begin(), earlier.end(), [&](const Track& e) {
        return e.passed(r, step) && e.background[at - static_cast<std::size_t>(step)] == before;
      });
      if (same != earlier.end()) {
        for (int q = r; q >= 0 && q < rows; q += step) {
          const std::size_t i = static_cast<std::size_t>(q);
          t.background[i] = same->background[i];
          t.held_at[i] = same->held_at[i];
          t.kept_at[i] = same->kept_at[i];
        }
        break;
      }
      const auto [m, kept] = median_near(planes, r, before, tolerance);
      const bool held = kept >= min_kept;
      // Too little of the row near the last background: the background itself jumped (the
      // horizon in clear water), or an obstacle fills the row; start again from the row.
      t.background[at] = held ? m : plain[at];
      t.held_at[at] = held;
      t.kept_at[at] = held ? kept : 0;
    }
  for (int r = 0; r < rows; ++r) {
    const std::size_t at = static_cast<std::size_t>(r);
    t.held += t.held_at[at];
    t.inliers += t.kept_at[at];
    t.red_share += red_share(t.background[at]) / rows;
  }
  return t;
}

/// Where a track may start: the most uniform row's median, and the top and bottom rows'
/// median and, when enough of the row departs from it, the median of what departs (a near
/// obstacle can cover most of a row, water the rest).
std::vector<std::pair<int, Colour>> track_seeds(const Planes& planes,
                                                const std::vector<Colour>& plain, int uniform,
                                                int tolerance) {
  const int rows = planes.rows(), cols = planes.cols();
  const int min_kept = fewest_held(cols);
  std::vector<std::pair<int, Colour>> seeds = {{uniform, plain[static_cast<std::size_t>(uniform)]}};
  for (const int r : {0, rows - 1}) {
    const Colour& median = plain[static_cast<std::size_t>(r)];
    if (r != uniform) seeds.emplace_back(r, median);
    const auto [rest, kept] = median_beyond(planes, r, median, tolerance);
    if (kept >= min_kept) seeds.emplace_back(r, rest);
  }
  return seeds;
}

/// Each row's background colour. The water (and floor and surface) change smoothly down the
/// picture and not along a row, so the background is tracked from a seed row up and down: a
/// row's background is the median of its pixels within `tolerance` of the neighbouring row's
/// background, or the row's own median when fewer than fewest_held are. Several tracks
/// start (track_seeds), and each row takes the least red of the colours that the tracks which
/// held there hold: water absorbs red fastest, so its veiling light is the least red colour in
/// the picture, while anything at a finite distance keeps some of its own red (the obstacles'
/// albedo, WaterParams). Where no track held, the row takes the background of the least red of
/// the tracks that held on nearly as many rows as any. Before, one track was chosen, by the
/// rows it held on and then by the pixels it explained: a near column spans every row as the
/// water does, and where it covered most of the picture it was taken for the water; and near
/// the horizon the water's colour passes close to a dark column's, so a track could slide from
/// the one onto the other.
std::vector<Colour> tracked_background(const Planes& planes, int tolerance) {
  const int rows = planes.rows();
  std::vector<Colour> plain(static_cast<std::size_t>(rows));
  int uniform = 0, best_spread = std::numeric_limits<int>::max();
  std::pair<Colour, int> row = {Colour{128, 128, 128}, 0};
  for (int r = 0; r < rows; ++r) {
    row = row_median_and_spread(planes, r, row);
    plain[static_cast<std::size_t>(r)] = row.first;
    if (row.second < best_spread) best_spread = row.second, uniform = r;
  }
  std::vector<Track> tracks;
  for (const auto& [seed, start] : track_seeds(planes, plain, uniform, tolerance))
    tracks.push_back(track_from(planes, plain, seed, start, tolerance, tracks));
  int most_held = 0;
  for (const Track& t : tracks) most_held = std::max(most_held, t.held);
  const Track* best = nullptr;
  for (const Track& t : tracks) {
    if (t.held < most_held - rows / 20) continue;
    if (!best || t.red_share < best->red_share ||
        (t.red_share == best->red_share && t.inliers > best->inliers))
      best = &t;
  }
  std::vector<Colour> background = best->background;
  for (std::size_t r = 0; r < background.size(); ++r) {
    const Track* least_red = nullptr;
    for (const Track& t : tracks)
      if (t.held_at[r] &&
          (!least_red || red_share(t.background[r]) < red_share(least_red->background[r])))
        least_red = &t;
    if (least_red) background[r] = least_red->background[r];
  }
  return background;
}

/// The smallest rectangle holding every nonzero pixel of `mask` (empty when there is none).
/// The passes after the mask look only inside it: obstacles seldom fill a picture (their
/// blobs' box is a quarter of it on average over 400 pictures of the paper scenario at random
/// poses), and outside it every label is 0.
cv::Rect occupied(const cv::Mat& mask) {
  thread_local std::vector<std::uint8_t> column_any;
  const int cols = mask.cols;
  column_any.assign(static_cast<std::size_t>(cols), 0);
  int top = -1, bottom = -1;
  for (int r = 0; r < mask.rows; ++r) {
    const std::uint8_t* __restrict m = mask.ptr<std::uint8_t>(r);
    std::uint8_t* __restrict any = column_any.data();
    std::uint8_t row_any = 0;
    for (int c = 0; c < cols; ++c) any[c] |= m[c], row_any |= m[c];
    if (row_any != 0) bottom = r, top = top < 0 ? r : top;
  }
  if (top < 0) return {};
  const auto first = std::find_if(column_any.begin(), column_any.end(), [](auto v) { return v; });
  const auto last = std::find_if(column_any.rbegin(), column_any.rend(), [](auto v) { return v; });
  const int left = static_cast<int>(first - column_any.begin());
  const int right = cols - 1 - static_cast<int>(last - column_any.rbegin());
  return {left, top, right - left + 1, bottom - top + 1};
}

/// `area` grown by `margin` px on each side and its top-left corner moved to even
/// coordinates, within the picture. A picture's own border is the rectangle's border too,
/// so a filter over a rectangle 1 px larger than what it must decide sees what it sees in the
/// whole picture; and connectedComponents scans 2 x 2 blocks, numbering the components in the
/// order their first block comes: on the whole picture's grid of blocks the numbers are the
/// whole picture's.
cv::Rect around(const cv::Rect& area, int margin, const cv::Size& picture) {
  int x = std::max(0, area.x - margin), y = std::max(0, area.y - margin);
  x -= x % 2, y -= y % 2;
  const int right = std::min(picture.width, area.x + area.width + margin);
  const int bottom = std::min(picture.height, area.y + area.height + margin);
  return {x, y, right - x, bottom - y};
}

/// `mask` (within `area`, a rectangle of the picture) without the pixels where the colour
/// jumps: the largest channel's |dx| + |dy| (Sobel) of the smoothed picture above
/// max(edge_contrast, kEdgeNoiseFactor noise sigmas), `noise` the picture's sigma. Two
/// obstacles that overlap in the picture lie at different distances, so the water between them
/// and the camera differs and their colours meet in such a jump; cutting the mask there splits
/// their blobs. The cut is the whole picture's: the Sobel pair reads 1 px round `area`, and
/// the smoothing is of a copy of the picture 3 px round it, whose outer 2 px it alone gets
/// wrong. (OpenCV's bit-exact 5 x 5 Gaussian runs on a continuous matrix; on a sub-matrix of
/// the picture it took another path, and a twentieth of the values differed by 1.)
cv::Mat cut_at_depth_edges(const cv::Mat& mask, const cv::Mat& bgr, const cv::Rect& area,
                           double noise, const DetectorParams& p) {
  // Scratch kept per thread: fresh pictures' worth of buffers each call cost more in page
  // faults than the filtering itself.
  thread_local cv::Mat window, smooth;
  thread_local std::vector<std::int16_t> largest;
  const cv::Rect smoothed = around(area, 3, bgr.size());
  bgr(smoothed).copyTo(window);
  cv::GaussianBlur(window, smooth, {5, 5}, 1.2);
  // |dx| + |dy| of a 3 x 3 Sobel pair on 8-bit channels is at most 2040, and an integer
  // exceeds a real floor exactly when it exceeds the floor's integer part.
  const int cut_at =
      static_cast<int>(std::floor(std::max(p.edge_contrast, kEdgeNoiseFactor * noise)));
  const std::int16_t limit = static_cast<std::int16_t>(std::min(cut_at, 2040));
  cv::Mat cut(area.height, area.width, CV_8UC1);
  largest.resize(static_cast<std::size_t>(area.width));
  const int width = area.width;
  for (int r = 0; r < area.height; ++r) {
    detail::largest_sobel_row(smooth, smoothed, bgr.size(), area, r, largest.data());
    const std::int16_t* __restrict g = largest.data();
    const std::uint8_t* __restrict in = mask.ptr<std::uint8_t>(area.y + r) + area.x;
    std::uint8_t* __restrict out = cut.ptr<std::uint8_t>(r);
    for (int c = 0; c < width; ++c) out[c] = static_cast<std::uint8_t>(in[c] * (g[c] <= limit));
  }
  return cut;
}

/// `steps` rounds of growing each label of `labels` (continuous) into the unlabelled pixels
/// listed in `open` (index and column; a division per pixel and round cost more than the rest)
/// from their 4-neighbours. Each round decides from the previous round's labels, then writes,
/// so the list's order does not matter; it shrinks as pixels are claimed.
void grow_into(cv::Mat& labels, std::vector<int>& open, std::vector<int>& open_col, int steps) {
  thread_local std::vector<int> claim;
  const int cols = labels.cols, last = labels.rows * labels.cols;
  int* const at = labels.ptr<int>(0);
  for (int s = 0; s < steps && !open.empty(); ++s) {
    claim.assign(open.size(), 0);
    for (std::size_t k = 0; k < open.size(); ++k) {
      const int i = open[k], c = open_col[k];
      int id = 0;
      if (c > 0) id = at[i - 1];
      if (id == 0 && c + 1 < cols) id = at[i + 1];
      if (id == 0 && i >= cols) id = at[i - cols];
      if (id == 0 && i + cols < last) id = at[i + cols];
      claim[k] = id;
    }
    std::size_t kept = 0;
    for (std::size_t k = 0; k < open.size(); ++k) {
      if (claim[k] != 0) {
        at[open[k]] = claim[k];
      } else {
        open[kept] = open[k];
        open_col[kept++] = open_col[k];
      }
    }
    if (kept == open.size()) break;
    open.resize(kept);
    open_col.resize(kept);
  }
}

/// Calls visit(k) for each k in [0, width) with marks[k] != 0, in order; `marks` holds width
/// bytes and 8 zeros past them. The marks are read eight at a time, so that the runs without
/// any (nearly all of a row, where the marks are a blob's few rim or border pixels) cost a load
/// and a test each.
template <typename Visit>
void visit_marked(const std::uint8_t* marks, int width, Visit visit) {
  for (int c = 0; c < width; c += 8) {
    std::uint64_t word;
    std::memcpy(&word, marks + c, sizeof word);
    if (word == 0) continue;
    for (int k = c; k < c + 8 && k < width; ++k)
      if (marks[k]) visit(k);
  }
}

/// Pixels the depth-edge cut took from a blob's rim go back to the blob beside them, so the cut
/// separates blobs without shrinking them: `steps` rounds of growing each label into the
/// unlabelled 4-neighbours that `mask` holds. Only those pixels can change: a list of them,
/// instead of `steps` passes over the whole picture. `mask` is 0 outside `area`. The list is
/// found a row at a time: a branch-free pass marks the row's open pixels (visit_marked).
void regrow(cv::Mat& labels, const cv::Mat& mask, const cv::Rect& area, int steps) {
  thread_local std::vector<int> open, open_col;
  thread_local std::vector<std::uint8_t> marks;
  open.clear();
  open_col.clear();
  const int cols = labels.cols, width = area.width;
  marks.assign(static_cast<std::size_t>(width) + 8, 0);  // whole words past the row's end
  for (int r = area.y; r < area.y + area.height; ++r) {
    const int* __restrict row = labels.ptr<int>(r) + area.x;
    const std::uint8_t* __restrict in = mask.ptr<std::uint8_t>(r) + area.x;
    std::uint8_t* __restrict mark = marks.data();
    for (int c = 0; c < width; ++c) mark[c] = (row[c] == 0) & (in[c] != 0);
    visit_marked(mark, width, [&](int k) {
      open.push_back(r * cols + area.x + k);
      open_col.push_back(area.x + k);
    });
  }
  grow_into(labels, open, open_col, steps);
}

/// The colour step where two parts of the mask meet, summed over their touching pairs.
struct Border {
  Vec3 jump = Vec3::Zero();  // grey levels per channel, summed
  int count = 0;             // touching pairs
  double mean() const { return (jump / count).cwiseAbs().maxCoeff(); }
};

/// The border of each pair of parts (a, b), a < b, that touch.
using Borders = std::map<std::pair<int, int>, Border>;

/// How far a pair's line (see border_jumps) reaches into each side, px, and the fewest samples
/// on either side of a step.
constexpr int kReach = 6, kSide = 2;

/// Colours along a border pair's line, one pixel apart.
using Line = std::array<Vec3, 2 * kReach + 2>;

/// The inverse of the normal matrix of fitted_step's fit, by line length n and split s: it
/// depends on neither the colours nor the channel, so a table saves a solve per split. Only
/// what the fit reads is kept: the symmetric inverse's six entries.
struct InverseNormal {
  double a11, a12, a13, a22, a23, a33;  // rows and columns: the design's 1, i, [i >= s]
};

const InverseNormal& inverse_normal(int n, int split) {
  constexpr std::size_t kMax = std::tuple_size_v<Line> + 1;
  static const auto table = [] {
    std::array<std::array<InverseNormal, kMax>, kMax> t{};
    for (int length = 2 * kSide; length < static_cast<int>(kMax); ++length)
      for (int s = kSide; s + kSide <= length; ++s) {
        Mat3 normal = Mat3::Zero();
        for (int i = 0; i < length; ++i) {
          const Vec3 x(1.0, i, i >= s ? 1.0 : 0.0);
          normal += x * x.transpose();
        }
        const Mat3 inv = normal.inverse();
        t[static_cast<std::size_t>(length)][static_cast<std::size_t>(s)] = {
            inv(0, 0), inv(0, 1), inv(0, 2), inv(1, 1), inv(1, 2), inv(2, 2)};
      }
    return t;
  }();
  return table[static_cast<std::size_t>(n)][static_cast<std::size_t>(split)];
}

/// The step along `line` (colours at one-pixel spacing, n of them, n >= 2 kSide), per channel:
/// the least-squares fit of a ramp plus a step, a + g i + h [i >= s], at the split s that fits
/// best over the three channels, and its h. The ramp is a lit obstacle's shading; fitting it
/// with the step keeps a slope from reading as a step and a step from reading as a slope,
/// wherever on the line the step lies.
///
/// With the moments m = (sum x, sum i x, sum of x over [s, n)) of a channel, the fit is A m
/// (A the inverse normal matrix) and what it explains m' A m: the best split explains most
/// over the channels (the residual is the sum of squares less that, and the sum of squares is
/// the same for every split). Only the tail's sum of the moments changes with the split.
Vec3 fitted_step(const Line& line, int n) {
  Vec3 sx = Vec3::Zero(), six = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3& x = line[static_cast<std::size_t>(i)];
    sx += x, six += i * x;
  }
  Vec3 tail_x = sx;
  for (int i = 0; i < kSide; ++i) tail_x -= line[static_cast<std::size_t>(i)];
  double best = -std::numeric_limits<double>::infinity();
  Vec3 step = Vec3::Zero();
  for (int split = kSide; split + kSide <= n; ++split) {
    const InverseNormal& a = inverse_normal(n, split);
    double explained = 0.0;
    for (int ch = 0; ch < 3; ++ch)
      explained += a.a11 * sx(ch) * sx(ch) + 2.0 * a.a12 * sx(ch) * six(ch) +
                   a.a22 * six(ch) * six(ch) +
                   tail_x(ch) * (2.0 * (a.a13 * sx(ch) + a.a23 * six(ch)) + a.a33 * tail_x(ch));
    if (explained > best) {
      best = explained;
      step = a.a13 * sx + a.a23 * six + a.a33 * tail_x;
    }
    tail_x -= line[static_cast<std::size_t>(split)];
  }
  return step;
}

/// The borders between the labelled parts. The touching pixels themselves do not tell a step
/// from a ramp: regrowth meets up to a few pixels off the true edge, so both are often on one
/// side of a step. So each touching pair reads the colour along the line through it, up to
/// kReach px into each side while the pixels are of the two parts, and takes the largest step
/// on it: a step between two obstacles shows there wherever it lies within the reach, with the
/// sign it has along the whole border, while on a ramp the step fitted is noise of either sign
/// and averages out over the border. A pair whose line is shorter than 2 kSide + 1 px counts
/// its touching pixels' difference instead (a sliver has no inside to read).
Borders border_jumps(const cv::Mat& labels, const cv::Mat& bgr, const cv::Rect& area) {
  const auto colour = [&](int r, int c) {
    const cv::Vec3b& v = bgr.at<cv::Vec3b>(r, c);
    return Vec3(v[0], v[1], v[2]);
  };
  const auto label_at = [&](int r, int c) {
    return r >= 0 && r < labels.rows && c >= 0 && c < labels.cols ? labels.at<int>(r, c) : -1;
  };
  Borders borders;
  Line line;
  std::pair<int, int> last_key;
  Border* last = nullptr;  // a map's elements stay where they are
  // p = (r, c) and q = p + (dr, dc) touch; the jump from a's side to b's, a < b.
  const auto touch = [&](int r, int c, int dr, int dc) {
    int a = labels.at<int>(r, c), b = labels.at<int>(r + dr, c + dc);
    if (a == 0 || b == 0 || a == b) return;
    int r0 = r, c0 = c;  // a's touching pixel; a's side lies at -k (dr, dc) from it
    if (a > b) std::swap(a, b), r0 += dr, c0 += dc, dr = -dr, dc = -dc;
    int from = 0, to = 1;  // the line runs over r0 + k dr, k in [from, to]
    while (from > -kReach && label_at(r0 + (from - 1) * dr, c0 + (from - 1) * dc) == a) --from;
    while (to < kReach + 1 && label_at(r0 + (to + 1) * dr, c0 + (to + 1) * dc) == b) ++to;
    const int n = to - from + 1;
    for (int k = from; k <= to; ++k)
      line[static_cast<std::size_t>(k - from)] = colour(r0 + k * dr, c0 + k * dc);
    // line[-from] is a's touching pixel, line[1 - from] b's.
    // Runs of touching pairs share a border: the last one found saves most map lookups.
    if (!last || last_key != std::pair{a, b}) last_key = {a, b}, last = &borders[last_key];
    Border& border = *last;
    border.jump += n > 2 * kSide ? fitted_step(line, n)
                                 : Vec3(line[static_cast<std::size_t>(1 - from)] -
                                        line[static_cast<std::size_t>(-from)]);
    ++border.count;
  };
  // A row at a time, a branch-free pass marks the labelled pixels whose right or lower
  // neighbour differs (visit_marked); the touches come in the order of a plain scan, so each
  // border's sums add up in the same order.
  const int rows = labels.rows, cols = labels.cols, width = area.width;
  thread_local std::vector<std::uint8_t> marks;
  marks.assign(static_cast<std::size_t>(width) + 8, 0);  // whole words past the row's end
  const int inner = std::min(width, cols - 1 - area.x);  // columns with a right neighbour
  for (int r = area.y; r < area.y + area.height; ++r) {
    const int* __restrict row = labels.ptr<int>(r) + area.x;
    const int* __restrict below = labels.ptr<int>(r + 1 < rows ? r + 1 : r) + area.x;
    std::uint8_t* __restrict mark = marks.data();
    for (int c = 0; c < inner; ++c)
      mark[c] = (row[c] != 0) & ((row[c + 1] != row[c]) | (below[c] != row[c]));
    for (int c = inner; c < width; ++c) mark[c] = (row[c] != 0) & (below[c] != row[c]);
    visit_marked(mark, width, [&](int k) {
      const int x = area.x + k;
      if (k < inner && row[k + 1] != row[k]) touch(r, x, 0, 1);
      if (r + 1 < rows && below[k] != row[k]) touch(r, x, 1, 0);
    });
  }
  return borders;
}

/// Joins the parts that the depth-edge cut separated but that meet without a jump in colour:
/// a shading ramp across a lit sphere triggers the cut as a depth edge does, but across its
/// cut line the colour goes on as it came. Parts merge greedily, the border most surely
/// without a jump first (its mean jump plus kConfidence standard errors, `pair_sigma` one
/// pair's noise), while its mean jump is under `tolerance` grey levels in every channel; a
/// merged part's borders are the sums of its parts', so a short border that noise lets pass is
/// judged again on the longer one it becomes. Judging each border alone joins two obstacles
/// through any small piece between them whose short border the noise lets through.
void join_across_ramps(cv::Mat& labels, int n, const cv::Mat& bgr, const cv::Rect& area,
                       double tolerance, double pair_sigma) {
  constexpr double kConfidence = 2.0;
  // adj[x][y]: the border of parts x and y, its jump signed from x's side to y's.
  std::vector<std::map<int, Border>> adj(static_cast<std::size_t>(n));
  for (const auto& [pair, border] : border_jumps(labels, bgr, area)) {
    adj[static_cast<std::size_t>(pair.first)][pair.second] = border;
    adj[static_cast<std::size_t>(pair.second)][pair.first] = {-border.jump, border.count};
  }
  struct Candidate {
    double key;
    int a, b, count;
    bool operator>(const Candidate& o) const {
      return std::tie(key, a, b, count) > std::tie(o.key, o.a, o.b, o.count);
    }
  };
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> queue;
  const auto propose = [&](int a, int b, const Border& border) {
    queue.push({border.mean() + kConfidence * pair_sigma / std::sqrt(border.count), std::min(a, b),
                std::max(a, b), border.count});
  };
  for (int a = 1; a < n; ++a)
    for (const auto& [b, border] : adj[static_cast<std::size_t>(a)])
      if (a < b) propose(a, b, border);
  std::vector<int> parent(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) parent[static_cast<std::size_t>(i)] = i;
  while (!queue.empty()) {
    const Candidate top = queue.top();
    queue.pop();
    auto& of_a = adj[static_cast<std::size_t>(top.a)];
    const auto it = of_a.find(top.b);
    // Stale: a side merged since, or the border grew (a newer candidate holds it).
    if (it == of_a.end() || it->second.count != top.count || it->second.mean() >= tolerance)
      continue;
    int keep = top.a, gone = top.b;  // the part with more neighbours absorbs the other's
    if (adj[static_cast<std::size_t>(keep)].size() < adj[static_cast<std::size_t>(gone)].size())
      std::swap(keep, gone);
    auto& kept = adj[static_cast<std::size_t>(keep)];
    kept.erase(gone);
    for (const auto& [c, border] : adj[static_cast<std::size_t>(gone)]) {
      if (c == keep) continue;
      auto& of_c = adj[static_cast<std::size_t>(c)];
      of_c.erase(gone);
      Border& joined = kept[c];  // from the merged part's side, as `border` is from gone's
      joined.jump += border.jump;
      joined.count += border.count;
      of_c[keep] = {-joined.jump, joined.count};
      propose(keep, c, joined);
    }
    adj[static_cast<std::size_t>(gone)].clear();
    parent[static_cast<std::size_t>(gone)] = keep;
  }
  for (int i = 0; i < n; ++i) {  // each part's final label (parent[0] = 0: no part)
    int root = i;
    while (parent[static_cast<std::size_t>(root)] != root)
      root = parent[static_cast<std::size_t>(root)];
    parent[static_cast<std::size_t>(i)] = root;
  }
  bool joined = false;
  for (int i = 0; i < n; ++i) joined |= parent[static_cast<std::size_t>(i)] != i;
  if (!joined) return;
  const int cols = area.width;  // a local: the stores below could alias the Mat's own
  for (int r = area.y; r < area.y + area.height; ++r) {
    int* __restrict row = labels.ptr<int>(r) + area.x;
    const int* __restrict final_label = parent.data();
    for (int c = 0; c < cols; ++c) row[c] = final_label[row[c]];
  }
}

/// The deepest points of a blob's outline inside its convex hull: per pair of consecutive hull
/// points, the outline point between them farthest from their chord, `depth` px from it,
/// and the outline between them (`from` to `to`, indices into the outline, wrapping).
struct Notch {
  double depth = 0.0;
  int from = 0, to = 0, deepest = 0;
};

std::vector<Notch> notches(const std::vector<cv::Point>& outline) {
  std::vector<int> hull;
  cv::convexHull(outline, hull, false, false);
  std::sort(hull.begin(), hull.end());
  std::vector<Notch> out;
  const int n = static_cast<int>(outline.size());
  for (std::size_t h = 0; h < hull.size() && hull.size() >= 3; ++h) {
    const int a = hull[h], b = hull[(h + 1) % hull.size()];
    const Vec2 pa(outline[static_cast<std::size_t>(a)].x, outline[static_cast<std::size_t>(a)].y);
    const Vec2 pb(outline[static_cast<std::size_t>(b)].x, outline[static_cast<std::size_t>(b)].y);
    const Vec2 chord = pb - pa;
    const double length = chord.norm();
    if (length == 0.0) continue;
    const Vec2 normal = Vec2(-chord.y(), chord.x()) / length;
    Notch notch{0.0, a, b, a};
    const int end = b > a ? b : b + n;  // the last pair wraps round the outline's start
    for (int step = a + 1; step < end; ++step) {
      const int i = step < n ? step : step - n;
      const cv::Point& q = outline[static_cast<std::size_t>(i)];
      const double d = std::abs(normal.dot(Vec2(q.x, q.y) - pa));
      if (d > notch.depth) notch.depth = d, notch.deepest = i;
    }
    out.push_back(notch);
  }
  return out;
}

/// Whether the outline leaves the notch's deepest point q along a vertical side at least
/// `side_px` long (within a pixel of one column): the side's column and the way a cut goes on
/// from q continuing it (-1 up, +1 down the picture). A column's wall is vertical in every
/// camera (the vehicle neither rolls nor pitches), and where a nearer column hides part of
/// another, their boundary is the nearer one's side.
std::optional<std::pair<int, int>> vertical_side(const std::vector<cv::Point>& outline,
                                                 const Notch& notch, double side_px) {
  const int n = static_cast<int>(outline.size());
  const cv::Point& q = outline[static_cast<std::size_t>(notch.deepest)];
  for (const int way : {1, -1}) {
    cv::Point p = q;
    bool straight = true;
    for (int k = 1; k < n && straight && std::abs(p.y - q.y) < side_px; ++k) {
      p = outline[static_cast<std::size_t>(((notch.deepest + way * k) % n + n) % n)];
      straight = std::abs(p.x - q.x) <= 1;
    }
    if (straight && std::abs(p.y - q.y) >= side_px) return std::pair{p.x, p.y > q.y ? -1 : 1};
  }
  return std::nullopt;
}

/// A cut from a lone notch: where it starts and its direction. Along a vertical side the
/// outline leaves the notch along (vertical_side), from one pixel into the side: at the
/// deepest point the two obstacles' pixels meet diagonally, and a cut from there would leave
/// them 8-connected. Otherwise from the deepest point straight on from the notch's chord
/// (between two overlapping discs that is the line through both crossings of their outlines).
std::pair<cv::Point, Vec2> lone_cut(const std::vector<cv::Point>& outline, const Notch& notch,
                                    double side_px) {
  const cv::Point& q = outline[static_cast<std::size_t>(notch.deepest)];
  if (const auto side = vertical_side(outline, notch, side_px))
    return {cv::Point(side->first, q.y - side->second), Vec2(0.0, side->second)};
  const cv::Point& a = outline[static_cast<std::size_t>(notch.from)];
  const cv::Point& b = outline[static_cast<std::size_t>(notch.to)];
  Vec2 normal(-(b.y - a.y), b.x - a.x);
  normal.normalize();
  if (normal.dot(Vec2(q.x - a.x, q.y - a.y)) < 0.0) normal = -normal;  // away from the chord
  return {q, normal};
}

/// A cut from a lone notch (lone_cut): its start and where it leaves the blob.
std::pair<cv::Point, cv::Point> across_from(const std::vector<cv::Point>& outline,
                                            const Notch& notch, const cv::Mat& blob,
                                            double side_px) {
  const auto [start, direction] = lone_cut(outline, notch, side_px);
  Vec2 p(start.x + 0.5, start.y + 0.5);
  cv::Point last = start;
  bool entered = false;
  for (int step = 0; step < blob.rows + blob.cols; ++step) {
    p += direction;
    const cv::Point at(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
    if (at.x < 0 || at.y < 0 || at.x >= blob.cols || at.y >= blob.rows) break;
    const bool in = blob.at<std::uint8_t>(at) != 0;
    if (entered && !in) break;
    entered |= in;
    last = at;
  }
  return {start, last};
}

/// One blob in a frame of its own: its bounding box grown by a pixel all round (so that its
/// outline closes inside) and its mask there; the picture's labels and departures beside it.
struct BlobFrame {
  cv::Rect box;
  cv::Mat blob;
  const cv::Mat& labels;
  const cv::Mat& dev;

  BlobFrame(const cv::Mat& labels_, const cv::Mat& dev_, int k, const cv::Rect& bounds)
      : box(bounds.x - 1, bounds.y - 1, bounds.width + 2, bounds.height + 2),
        blob(box.size(), CV_8UC1, cv::Scalar(0)),
        labels(labels_),
        dev(dev_) {
    for (int r = 0; r < bounds.height; ++r) {
      const int* __restrict in = labels.ptr<int>(bounds.y + r) + bounds.x;
      std::uint8_t* __restrict out = blob.ptr<std::uint8_t>(r + 1) + 1;
      for (int c = 0; c < bounds.width; ++c) out[c] = in[c] == k ? 255 : 0;
    }
  }
};

/// Whether open water of the picture's calm fills a notch: most of its pixels (between the
/// chord and the outline, not the blob's) no part holds, and they depart from their rows'
/// background on average no more than `calm` grey levels.
bool open_water_fills(const std::vector<cv::Point>& outline, const Notch& notch, const BlobFrame& f,
                      double calm) {
  constexpr double kWaterShare = 0.5;
  std::vector<cv::Point> polygon;
  const int n = static_cast<int>(outline.size());
  for (int i = notch.from;; i = (i + 1) % n) {
    polygon.push_back(outline[static_cast<std::size_t>(i)]);
    if (i == notch.to) break;
  }
  const cv::Rect bounds = cv::boundingRect(polygon);
  for (cv::Point& q : polygon) q -= bounds.tl();
  thread_local cv::Mat fill;
  fill.create(bounds.size(), CV_8UC1);
  fill.setTo(0);
  cv::fillPoly(fill, std::vector<std::vector<cv::Point>>{polygon}, 255);
  long water = 0, other = 0, departure = 0;
  for (int r = 0; r < bounds.height; ++r) {
    const std::uint8_t* in = fill.ptr<std::uint8_t>(r);
    const std::uint8_t* own = f.blob.ptr<std::uint8_t>(bounds.y + r) + bounds.x;
    const int y = f.box.y + bounds.y + r;
    for (int c = 0; c < bounds.width; ++c) {
      if (in[c] == 0 || own[c] != 0) continue;
      const int x = f.box.x + bounds.x + c;
      if (y < 0 || x < 0 || y >= f.labels.rows || x >= f.labels.cols || f.labels.at<int>(y, x)) {
        ++other;  // another part, or beyond the picture
      } else {
        ++water;
        departure += f.dev.at<std::uint8_t>(y, x);
      }
    }
  }
  return water > kWaterShare * static_cast<double>(water + other) &&
         static_cast<double>(departure) <= calm * static_cast<double>(water);
}

/// The line to cut a blob along, in its frame: between the deepest points of its two deepest
/// notches that are `depth_px` deep or more and filled by open water; with one such notch, from
/// its deepest point straight on to where the blob ends. None (an empty line) without.
std::pair<cv::Point, cv::Point> neck_cut(const BlobFrame& f, double depth_px, double calm) {
  // Outlines by their corners only (runs in one of the 8 directions compressed): a point's
  // distance from a chord is largest at a corner, the hull's vertices are corners, and the
  // hull of a few corners costs a tenth of the hull of every outline pixel.
  std::vector<std::vector<cv::Point>> outlines;
  cv::findContours(f.blob, outlines, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  if (outlines.empty()) return {};
  const auto steps = [](const std::vector<cv::Point>& corners) {  // the outline's pixels
    int n = 0;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const cv::Point d = corners[(i + 1) % corners.size()] - corners[i];
      n += std::max(std::abs(d.x), std::abs(d.y));
    }
    return n;
  };
  std::size_t longest = 0;  // the first of the outlines with the most pixels
  int most = -1;
  for (std::size_t i = 0; i < outlines.size(); ++i)
    if (const int n = steps(outlines[i]); n > most) most = n, longest = i;
  const std::vector<cv::Point>& outline = outlines[longest];
  if (outline.size() < 3 || most < 8) return {};
  // A quarter as deep counts beside a vertical side twice that long: a far column's sliver
  // beside a near one's side is only as deep as it is wide.
  const auto deep_enough = [&](const Notch& notch) {
    return notch.depth >= depth_px ||
           (notch.depth >= 0.25 * depth_px && vertical_side(outline, notch, 2.0 * depth_px));
  };
  std::vector<Notch> deep;
  for (const Notch& notch : notches(outline))
    if (deep_enough(notch)) deep.push_back(notch);
  std::stable_sort(deep.begin(), deep.end(),
                   [](const Notch& x, const Notch& y) { return x.depth > y.depth; });
  // The two deepest that open water fills, deepest first: the water test fills a polygon, so
  // it runs on the deepest ones only, until two pass.
  std::vector<Notch> open;
  for (std::size_t k = 0; k < deep.size() && open.size() < 2; ++k)
    if (open_water_fills(outline, deep[k], f, calm)) open.push_back(deep[k]);
  if (open.empty()) return {};
  if (open.size() == 1) return across_from(outline, open[0], f.blob, depth_px);
  return {outline[static_cast<std::size_t>(open[0].deepest)],
          outline[static_cast<std::size_t>(open[1].deepest)]};
}

/// Each label's bounding box (empty for a label no pixel has), and the mean departure of the
/// pixels no label holds: the water's, the noise seen through the detector's own statistic.
/// No pixel outside `area` is labelled.
std::pair<std::vector<cv::Rect>, double> label_boxes_and_calm(const cv::Mat& labels,
                                                              const cv::Mat& dev, int n,
                                                              const cv::Rect& area) {
  std::vector<std::array<int, 4>> extent(static_cast<std::size_t>(n),
                                         {labels.cols, labels.rows, -1, -1});
  long water = 0, departure = 0;
  for (int r = 0; r < dev.rows; ++r) {
    const std::uint8_t* __restrict d = dev.ptr<std::uint8_t>(r);
    int row_departure = 0;
    for (int c = 0; c < dev.cols; ++c) row_departure += d[c];
    water += dev.cols, departure += row_departure;
  }
  const int x0 = area.x, x1 = area.x + area.width;
  for (int r = area.y; r < area.y + area.height; ++r) {
    const int* __restrict row = labels.ptr<int>(r);
    const std::uint8_t* __restrict d = dev.ptr<std::uint8_t>(r);
    int row_labelled = 0, row_departure = 0;
    for (int c = x0; c < x1; ++c) {
      const int some = row[c] != 0;
      row_labelled += some;
      row_departure += some * d[c];
    }
    water -= row_labelled, departure -= row_departure;
    for (int c = x0; c < x1;) {  // a run of one label at a time
      const int id = row[c];
      int end = c + 1;
      while (end < x1 && row[end] == id) ++end;
      if (id != 0) {
        auto& e = extent[static_cast<std::size_t>(id)];
        e[0] = std::min(e[0], c), e[1] = std::min(e[1], r);
        e[2] = std::max(e[2], end - 1), e[3] = std::max(e[3], r);
      }
      c = end;
    }
  }
  std::vector<cv::Rect> boxes;
  for (const auto& e : extent)
    boxes.emplace_back(e[0], e[1], std::max(0, e[2] - e[0] + 1), std::max(0, e[3] - e[1] + 1));
  return {boxes, static_cast<double>(departure) / static_cast<double>(std::max(1L, water))};
}

/// Splits blobs that join two obstacles at a neck. Two obstacles at nearly one distance can
/// meet in nearly one colour, which neither the depth-edge cut nor the ramp test separates
/// (a sphere on a column's top, a column beside another); but a sphere's or a column's picture
/// is convex, and the union of two is not: it has notches where their outlines cross. A notch
/// counts when it is at least `depth_px` deep and open water fills it (neck_cut): where a
/// nearer obstacle fills a notch, the blob is an obstacle partly hidden, not two joined; where
/// the water there departs from its rows' background more than kCalm times the picture's water
/// does, it is likely part of the obstacle that the mask lost (a lit sphere's top against the
/// water above it). A blob is cut when both pieces keep `min_area` pixels; the pieces are
/// examined again in turn (up to kMaxNeckCuts per picture), and the cut line's pixels and any
/// crumbs go back to the pieces beside them.
void split_at_necks(cv::Mat& labels, int& n, const cv::Mat& dev, const cv::Rect& area,
                    double depth_px, int min_area) {
  constexpr int kMaxNeckCuts = 64;
  constexpr double kCalm = 1.5;
  auto [boxes, water_departure] = label_boxes_and_calm(labels, dev, n, area);
  const double calm = kCalm * water_departure;
  thread_local std::vector<int> freed, freed_col;  // given back to the pieces at the end
  freed.clear();
  freed_col.clear();
  int cuts = 0;
  for (int k = 1; k < n && cuts < kMaxNeckCuts; ++k) {
    const cv::Rect bounds = boxes[static_cast<std::size_t>(k)];
    if (bounds.width <= 2 * depth_px || bounds.height <= 2 * depth_px) continue;
    const BlobFrame f(labels, dev, k, bounds);
    const auto [from, to] = neck_cut(f, depth_px, calm);
    if (from == to) continue;
    cv::Mat pieces = f.blob.clone(), piece, stats, centroids;
    cv::line(pieces, from, to, 0, 1, cv::LINE_4);
    const int found = cv::connectedComponentsWithStats(pieces, piece, stats, centroids, 8, CV_32S);
    std::vector<int> order;  // the pieces, largest first; all but two are crumbs of the cut
    for (int q = 1; q < found; ++q) order.push_back(q);
    std::sort(order.begin(), order.end(), [&](int x, int y) {
      return stats.at<int>(x, cv::CC_STAT_AREA) > stats.at<int>(y, cv::CC_STAT_AREA);
    });
    if (order.size() < 2 || stats.at<int>(order[1], cv::CC_STAT_AREA) < min_area) continue;
    const int fresh = n++;
    for (int r = 0; r < f.box.height; ++r)
      for (int c = 0; c < f.box.width; ++c) {
        if (f.blob.at<std::uint8_t>(r, c) == 0) continue;
        const int q = piece.at<int>(r, c);
        const int label = q == order[0] ? k : q == order[1] ? fresh : 0;
        const int y = f.box.y + r, x = f.box.x + c;
        labels.at<int>(y, x) = label;
        if (label == 0) freed.push_back(y * labels.cols + x), freed_col.push_back(x);
      }
    const auto piece_box = [&](int q) {
      return cv::Rect(f.box.x + stats.at<int>(q, cv::CC_STAT_LEFT),
                      f.box.y + stats.at<int>(q, cv::CC_STAT_TOP),
                      stats.at<int>(q, cv::CC_STAT_WIDTH), stats.at<int>(q, cv::CC_STAT_HEIGHT));
    };
    boxes[static_cast<std::size_t>(k)] = piece_box(order[0]);
    boxes.push_back(piece_box(order[1]));
    ++cuts;
    --k;  // the kept piece is examined again, the new one in its turn
  }
  grow_into(labels, freed, freed_col, kRegrowSteps);
}

/// Per pixel, the largest departure of a channel from its row's background (grey levels).
cv::Mat row_departures(const Planes& planes, int tolerance) {
  const std::vector<Colour> background = tracked_background(planes, tolerance);
  cv::Mat dev(planes.rows(), planes.cols(), CV_8UC1);
  for (int r = 0; r < planes.rows(); ++r) {
    const std::uint8_t* d = planes.departures(r, background[static_cast<std::size_t>(r)]);
    std::copy_n(d, planes.cols(), dev.ptr<std::uint8_t>(r));
  }
  return dev;
}

/// The threshold of the file comment: max(min_contrast, noise_factor * 1.4826 * median
/// departure) over the background's pixels (those within `tolerance` of it), so that a
/// picture mostly filled by obstacles does not raise its own threshold above them.
double departure_threshold(const cv::Mat& dev, int tolerance, const DetectorParams& p) {
  const std::uint8_t* d = dev.ptr<std::uint8_t>(0);  // dev is continuous (row_departures)
  const std::size_t n = dev.total();
  const int cap = std::min(tolerance, 255);
  const long background = count_at_most(d, n, cap);
  const double sigma = background > 0 ? 1.4826 * lower_median_at_most(d, n, background, cap) : 0.0;
  return std::max(p.min_contrast, p.noise_factor * sigma);
}

/// Mean of the pixel centres on the blob's first and last column and row.
struct Extremes {
  int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
  double lo_sum = 0.0, hi_sum = 0.0;
  int lo_count = 0, hi_count = 0;

  /// `count` pixels at `key` whose other coordinates sum to `other`.
  void add(int key, double other, int count = 1) {
    if (key < lo) lo = key, lo_sum = 0.0, lo_count = 0;
    if (key == lo) lo_sum += other, lo_count += count;
    if (key > hi) hi = key, hi_sum = 0.0, hi_count = 0;
    if (key == hi) hi_sum += other, hi_count += count;
  }
};

/// Each label's detection (area 0 for a label no pixel has), in one pass over the picture,
/// a row's run of one label at a time: only a run's first and last pixel can be on its blob's
/// first or last column, and its sums of pixel centres are sums of halves, exact in any order.
std::vector<Detection> describe_blobs(const cv::Mat& labels, int n, const cv::Mat& bgr,
                                      const cv::Rect& area) {
  struct Sums {
    Vec2 position = Vec2::Zero();
    Vec3 colour = Vec3::Zero();
    int area = 0;
    Extremes columns, rows;
  };
  std::vector<Sums> sums(static_cast<std::size_t>(n));
  const int x1 = area.x + area.width;
  for (int r = area.y; r < area.y + area.height; ++r) {
    const int* row = labels.ptr<int>(r);
    const std::uint8_t* px = bgr.ptr<std::uint8_t>(r);
    for (int c = area.x; c < x1;) {
      const int id = row[c];
      if (id == 0) {
        ++c;
        continue;
      }
      std::array<int, 3> colour{};  // B, G, R
      int end = c;
      for (; end < x1 && row[end] == id; ++end)
        for (std::size_t ch = 0; ch < 3; ++ch) colour[ch] += px[3 * end + static_cast<int>(ch)];
      const int length = end - c;
      // The centres c + 0.5, ..., end - 0.5 sum to length (c + end) / 2.
      const double across = 0.5 * length * (c + end);
      Sums& b = sums[static_cast<std::size_t>(id)];
      b.position += Vec2(across, length * (r + 0.5));
      b.colour += Vec3(colour[2], colour[1], colour[0]);
      b.area += length;
      b.columns.add(c, r + 0.5);
      if (length > 1) b.columns.add(end - 1, r + 0.5);
      b.rows.add(r, across, length);
      c = end;
    }
  }
  std::vector<Detection> out(static_cast<std::size_t>(n));
  for (std::size_t id = 1; id < sums.size(); ++id) {
    const Sums& b = sums[id];
    if (b.area == 0) continue;
    Detection& d = out[id];
    d.area_px = b.area;
    d.centre = b.position / b.area;
    d.mean_rgb = b.colour / b.area;
    d.left = Vec2(b.columns.lo + 0.5, b.columns.lo_sum / b.columns.lo_count);
    d.right = Vec2(b.columns.hi + 0.5, b.columns.hi_sum / b.columns.hi_count);
    d.top = Vec2(b.rows.lo_sum / b.rows.lo_count, b.rows.lo + 0.5);
    d.bottom = Vec2(b.rows.hi_sum / b.rows.hi_count, b.rows.hi + 0.5);
  }
  return out;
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

// px: an extreme point this near a picture's edge is on its border (the outermost pixel
// centres are at 0.5 and size - 0.5).
constexpr double kBorder = 1.0;

/// Whether the blob reaches a border of the picture along the pair's baseline (the left or
/// right border for the horizontal pair, the top or bottom for the vertical).
bool cut_along(vision::StereoPair pair, const Detection& d, const vision::CameraIntrinsics& k) {
  if (pair == vision::StereoPair::horizontal)
    return d.left.x() < kBorder || d.right.x() > k.width - kBorder;
  return d.top.y() < kBorder || d.bottom.y() > k.height - kBorder;
}

/// How far apart the nearer pair of ends of two blobs lie across the baseline (their first or
/// last rows for the horizontal pair, columns for the vertical), px.
double ends_apart(vision::StereoPair pair, const Detection& a, const Detection& b) {
  if (pair == vision::StereoPair::horizontal)
    return std::min(std::abs(a.top.y() - b.top.y()), std::abs(a.bottom.y() - b.bottom.y()));
  return std::min(std::abs(a.left.x() - b.left.x()), std::abs(a.right.x() - b.right.x()));
}

/// Where both blobs reach the same one of the borders across the pair's baseline (the top or
/// the bottom for the horizontal pair, left or right for the vertical) and neither reaches the
/// other: how far apart their other ends lie, px; nullopt otherwise.
std::optional<double> free_ends_apart(vision::StereoPair pair, const Detection& a,
                                      const Detection& b, const vision::CameraIntrinsics& k) {
  const bool h = pair == vision::StereoPair::horizontal;
  const auto low_end = [h](const Detection& d) { return h ? d.top.y() : d.left.x(); };
  const auto high_end = [h](const Detection& d) { return h ? d.bottom.y() : d.right.x(); };
  const double size = h ? k.height : k.width;
  const auto at_low = [&](const Detection& d) { return low_end(d) < kBorder; };
  const auto at_high = [&](const Detection& d) { return high_end(d) > size - kBorder; };
  if (at_high(a) && at_high(b) && !at_low(a) && !at_low(b))
    return std::abs(low_end(a) - low_end(b));
  if (at_low(a) && at_low(b) && !at_high(a) && !at_high(b))
    return std::abs(high_end(a) - high_end(b));
  return std::nullopt;
}

/// Which of a blob's centre, left, right, top and bottom points are the obstacle's own, for a
/// pair whose baseline is `pair`'s. An extreme on the picture's border is where the picture
/// ends. An extreme across the baseline (top and bottom for the horizontal pair) is the mean
/// of its row, which a border along the baseline cuts differently in the two pictures. The
/// centroid of a blob that such a border cuts is not a point of the obstacle either; the
/// borders across the baseline cut the same rows (columns) of both pictures, so the same part
/// of it, but for the vertical pair they also cut the width that the face's half width is
/// taken from, so there only a whole blob's centroid counts.
std::array<bool, 5> own_points(const Detection& d, const vision::CameraIntrinsics& k,
                               vision::StereoPair pair) {
  // An extreme at a picture corner's row or column (the top row's mean on the right border)
  // is where the picture cuts the obstacle too.
  const auto inside = [&](const Vec2& q) {
    return q.x() > kBorder && q.x() < k.width - kBorder && q.y() > kBorder &&
           q.y() < k.height - kBorder;
  };
  const bool left = inside(d.left), right = inside(d.right);
  const bool top = inside(d.top), bottom = inside(d.bottom);
  const bool whole = left && right && top && bottom;
  if (pair == vision::StereoPair::horizontal)
    return {left && right, left, right, top && left && right, bottom && left && right};
  return {whole, left && top && bottom, right && top && bottom, top, bottom};
}

/// Which point pairs a match is measured on: those that are the obstacle's own in both
/// pictures, or all five when none is (an obstacle cut on every side).
std::array<bool, 5> counted_points(const Detection& a, const Detection& b,
                                   const vision::CameraIntrinsics& k, vision::StereoPair pair) {
  const std::array<bool, 5> own_a = own_points(a, k, pair), own_b = own_points(b, k, pair);
  std::array<bool, 5> counted{};
  for (std::size_t p = 0; p < 5; ++p) counted[p] = own_a[p] && own_b[p];
  if (std::none_of(counted.begin(), counted.end(), [](bool c) { return c; })) counted.fill(true);
  return counted;
}

/// MatchedObstacle::nearest_rig.
Vec3 nearest_point(const vision::StereoRig& rig, vision::StereoPair pair, const MatchedObstacle& m,
                   const std::array<std::pair<Vec2, Vec2>, 5>& points,
                   const std::array<bool, 5>& counted) {
  const Vec3& c = m.centre_rig;
  if (counted[0]) return c * std::max(0.0, 1.0 - m.half_width_m / c.norm());
  Vec3 nearest = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  for (std::size_t p = 1; p < 5; ++p) {
    if (!counted[p]) continue;
    const Vec3 q = vision::triangulate(rig, pair, points[p].first, points[p].second);
    if (q.allFinite() && !(q.norm() >= nearest.norm())) nearest = q;
  }
  return nearest;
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
  m.centre_rig = vision::triangulate(rig, pair, a.centre, b.centre);
  m.half_width_m = 0.5 * (a.right.x() - a.left.x()) * m.centre_rig.x() / rig.intrinsics().f_px;
  const std::array<std::pair<Vec2, Vec2>, 5> points = {
      std::pair{a.centre, b.centre}, std::pair{a.left, b.left}, std::pair{a.right, b.right},
      std::pair{a.top, b.top}, std::pair{a.bottom, b.bottom}};
  const std::array<bool, 5> counted = counted_points(a, b, rig.intrinsics(), pair);
  for (std::size_t p = 0; p < 5; ++p) {
    if (!counted[p]) continue;
    const vision::PairAngles at = angles(points[p].first, points[p].second);
    m.theta_windowed = std::max(m.theta_windowed, vision::windowed_parallax(at, rig.window(pair)));
  }
  m.nearest_rig = nearest_point(rig, pair, m, points, counted);
  // The centre and the silhouette are farther than the face nearest the rig, where the
  // geometric cameras' largest vergence angle is: without it a sphere 2 m away at 0.5 m
  // radius reads about a quarter low.
  if (m.nearest_rig.allFinite()) {
    const Vec4 at_origin = Vec4::Zero();  // the rig frame is the world at this pose, less mount_x
    const vision::PointParallax f = vision::point_parallax(
        rig, at_origin, m.nearest_rig + Vec3(rig.params().mount_x, 0.0, 0.0));
    m.theta_windowed =
        std::max(m.theta_windowed, pair == vision::StereoPair::horizontal ? f.theta_h : f.theta_v);
  }
  return m;
}

/// The 3 x 3 square that opens the mask and the cut (removing noise pixels and one-pixel
/// bridges).
const cv::Mat& opening_square() {
  static const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  return square;
}

/// The labelled parts of `mask`, all within `area` (the opened mask's box with a pixel round
/// it; see occupied and around; empty when the mask is), every pass keeping to it: with
/// edge_contrast > 0, cut at depth edges, opened, labelled, regrown and joined across shading
/// ramps, else labelled as it is. A continuous picture of labels (grow_into indexes it as one
/// array), 0 outside the parts; n is the number of labels, the background's 0 included.
cv::Mat label_blobs(const cv::Mat& mask, const cv::Mat& bgr, const cv::Rect& area, double noise,
                    const DetectorParams& p, int& n) {
  cv::Mat labels = cv::Mat::zeros(mask.size(), CV_32S);
  n = 1;
  if (area.empty()) return labels;
  const bool cut_edges = p.edge_contrast > 0.0;
  cv::Mat parts = cut_edges ? cut_at_depth_edges(mask, bgr, area, noise, p) : mask(area);
  if (cut_edges) cv::morphologyEx(parts, parts, cv::MORPH_OPEN, opening_square());
  cv::Mat in_area;
  n = cv::connectedComponents(parts, in_area, 8, CV_32S);
  in_area.copyTo(labels(area));
  if (cut_edges) {
    regrow(labels, mask, area, kRegrowSteps);
    join_across_ramps(labels, n, bgr, area, kJoinShare * p.edge_contrast, kPairNoise * noise);
  }
  return labels;
}

/// blobs(pixel) = k + 1 for the pixels of the k-th detection in the returned order, else 0.
void write_blob_labels(const cv::Mat& components, const cv::Rect& area, const std::vector<int>& ids,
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
  for (int r = area.y; r < area.y + area.height; ++r)
    for (int c = area.x; c < area.x + area.width; ++c) {
      const int id = components.at<int>(r, c);
      if (id > 0 && id <= largest)
        blobs.ids[static_cast<std::size_t>(r) * components.cols + c] =
            rank[static_cast<std::size_t>(id)];
    }
}

/// A Mat header on the image's buffer, for reading only: the detector never writes to it.
cv::Mat read_only_view(const Image& image) {
  return cv::Mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.bgr.data()));
}

/// The labels' detections of at least `min_area_px` pixels (describe_blobs), largest first
/// (ties in label order), and with `blobs` their label image in that order.
std::vector<Detection> largest_first(const cv::Mat& labels, int n, const cv::Mat& bgr,
                                     const cv::Rect& area, int min_area_px, LabelImage* blobs) {
  std::vector<Detection> out;
  std::vector<int> ids;
  const std::vector<Detection> blob = describe_blobs(labels, n, bgr, area);
  for (int id = 1; id < n; ++id) {
    const Detection& d = blob[static_cast<std::size_t>(id)];
    if (d.area_px < min_area_px) continue;  // a label left without pixels has area 0 < 1
    out.push_back(d);
    ids.push_back(id);
  }
  std::vector<std::size_t> order(out.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return out[a].area_px > out[b].area_px; });
  std::vector<Detection> sorted;
  sorted.reserve(out.size());
  for (std::size_t k : order) sorted.push_back(out[k]);
  if (blobs) write_blob_labels(labels, area, ids, order, *blobs);
  return sorted;
}

}  // namespace

Issues validate(const DetectorParams& p) {
  Issues issues;
  IssueSink sink(issues);
  sink.in_range("min_contrast", p.min_contrast, 1.0, 255.0);
  sink.in_range("noise_factor", p.noise_factor, 0.0, 100.0);
  sink.in_range("min_area_px", p.min_area_px, 1.0, 1e8);
  sink.in_range("edge_contrast", p.edge_contrast, 0.0, 2040.0);
  sink.in_range("neck_depth_px", p.neck_depth_px, 0.0, 10000.0);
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
  const cv::Mat bgr = read_only_view(image);
  const Planes planes(bgr);
  const double noise = neighbour_noise(planes);
  const int tolerance =
      static_cast<int>(std::lround(std::max(p.min_contrast, p.noise_factor * noise)));
  const cv::Mat dev = row_departures(planes, tolerance);
  cv::Mat mask;
  cv::threshold(dev, mask, departure_threshold(dev, tolerance, p), 255, cv::THRESH_BINARY);
  cv::Rect area;
  if (const cv::Rect raw = occupied(mask); !raw.empty()) {
    // Opening cannot add a pixel, so the opened mask's box lies within the raw one's.
    const cv::Rect around_raw = around(raw, 1, mask.size());
    cv::Mat opened = mask(around_raw);
    cv::morphologyEx(opened, opened, cv::MORPH_OPEN, opening_square());
    const cv::Rect blobs_at = occupied(opened) + around_raw.tl();
    if (!blobs_at.empty()) area = around(blobs_at, 1, mask.size());
  }
  int n = 1;
  cv::Mat labels = label_blobs(mask, bgr, area, noise, p, n);
  if (p.neck_depth_px > 0.0) split_at_necks(labels, n, dev, area, p.neck_depth_px, p.min_area_px);
  return largest_first(labels, n, bgr, area, p.min_area_px, blobs);
}

std::vector<Detection> detections_of_labels(const Image& image, const LabelImage& labels,
                                            int min_area_px, LabelImage* blobs) {
  require_nonempty(image, "detections_of_labels");
  if (!labels.well_formed() || labels.width != image.width || labels.height != image.height)
    throw ConfigError("detections_of_labels: the label image is " + std::to_string(labels.width) +
                      " x " + std::to_string(labels.height) + " for a " +
                      std::to_string(image.width) + " x " + std::to_string(image.height) +
                      " picture; expected the picture's size");
  if (min_area_px < 1)
    throw ConfigError("detections_of_labels: min_area_px " + std::to_string(min_area_px) +
                      "; expected at least 1");
  const cv::Mat bgr = read_only_view(image);
  cv::Mat ids(image.height, image.width, CV_32S);
  int n = 1;
  for (int r = 0; r < image.height; ++r) {
    int* row = ids.ptr<int>(r);
    for (int c = 0; c < image.width; ++c) {
      row[c] = labels.at(c, r);
      n = std::max(n, row[c] + 1);
    }
  }
  return largest_first(ids, n, bgr, cv::Rect(0, 0, image.width, image.height), min_area_px, blobs);
}

std::string to_string(ParallaxModel m) { return m == ParallaxModel::shapes ? "shapes" : "points"; }

bool parse_parallax_model(const std::string& text, ParallaxModel& out) {
  if (text == "points")
    out = ParallaxModel::points;
  else if (text == "shapes")
    out = ParallaxModel::shapes;
  else
    return false;
  return true;
}

double window_parallax(const MatchedObstacle& m, ParallaxModel model) noexcept {
  return model == ParallaxModel::shapes && m.shape ? m.theta_shape : m.theta_windowed;
}

const Vec3& nearest_located(const MatchedObstacle& m, ParallaxModel model) noexcept {
  return model == ParallaxModel::shapes && m.shape ? m.nearest_shape_rig : m.nearest_rig;
}

bool within_visible_distance(const vision::StereoRig& rig, const MatchedObstacle& m,
                             ParallaxModel model) noexcept {
  const Vec3& nearest = nearest_located(m, model);
  return nearest.allFinite() && rig.within_visible_distance(nearest);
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
      // In a rectified pair an obstacle spans the same rows (columns) in both pictures but
      // where something hides one end: one end at least must agree. The centres' slack alone
      // let a blob spanning every row pair with a sliver of another obstacle near its middle.
      const bool ends_agree = ends_apart(pair, a, b) <= p.epipolar_tolerance_px;
      // A border along the baseline cuts the obstacle at different points in the two
      // pictures, so each shows a part of it the other does not: the centres (a near column
      // cut by the side border), or the ends (an obstacle that widens beyond the top border of
      // C and D), may then disagree; either agreeing suffices, the centres without the slack.
      const bool cut = cut_along(pair, a, rig.intrinsics()) || cut_along(pair, b, rig.intrinsics());
      // Where both reach the same border across the baseline, each picture shows another part
      // of the obstacle above it (a near column's foot from two places), and the centres can
      // lie rows apart while the free ends agree: over 10000 paper poses 15 of 486 obstacles
      // no A/B match measured were matched so, with no more mismatched pairs (50 generated
      // scenes, seeds 1-3: 3 more, as many, 1 fewer; docs/perception/README.md).
      const std::optional<double> free_ends = free_ends_apart(pair, a, b, rig.intrinsics());
      const bool agree = cut ? off <= p.epipolar_tolerance_px || ends_agree
                             : (off <= p.epipolar_tolerance_px + slack && ends_agree) ||
                                   (free_ends && *free_ends <= p.epipolar_tolerance_px);
      if (p.rectified && !agree) continue;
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

// How far a lid's and its wall's sides may lie apart, as a share of the wider blob's width.
constexpr double kSideAgreement = 0.1;

std::vector<int> same_obstacle_as(const vision::StereoRig& rig, vision::StereoPair pair,
                                  const std::vector<MatchedObstacle>& matches,
                                  const std::vector<Detection>& first,
                                  const std::vector<Detection>& second) {
  // A lid and its wall meet along the lid's lower rim and are one column wide: the wall's
  // silhouette is widest at its top, nearest a rig that looks down on it, where the lid is as
  // wide. Two columns side by side, or a sphere on a column, differ in a side.
  const auto lid_and_wall = [](const Detection& a, const Detection& b) {
    constexpr double kGap = 1.5;  // px between the extreme pixels' centres: touching or one apart
    const double width = std::max(a.right.x() - a.left.x(), b.right.x() - b.left.x());
    const double sides = std::max(kSideAgreement * width, kGap + 1.0);
    return std::abs(a.left.x() - b.left.x()) <= sides &&
           std::abs(a.right.x() - b.right.x()) <= sides && a.top.y() <= b.bottom.y() + kGap &&
           b.top.y() <= a.bottom.y() + kGap;
  };
  std::vector<int> root(matches.size());
  for (std::size_t i = 0; i < root.size(); ++i) root[i] = static_cast<int>(i);
  const auto find = [&](int i) {
    while (root[static_cast<std::size_t>(i)] != i) i = root[static_cast<std::size_t>(i)];
    return i;
  };
  // A blob cut by a border along the baseline (a wall below the bottom of the vertical pair's
  // pictures) has its centroids at different points of the obstacle in the two pictures, and
  // their range is off; the match's nearest located point is then its best-placed one.
  std::vector<double> range(matches.size());
  for (std::size_t i = 0; i < matches.size(); ++i) {
    const MatchedObstacle& m = matches[i];
    const bool cut = cut_along(pair, first[static_cast<std::size_t>(m.first)], rig.intrinsics()) ||
                     cut_along(pair, second[static_cast<std::size_t>(m.second)], rig.intrinsics());
    range[i] = (cut && m.nearest_rig.allFinite() ? m.nearest_rig : m.centre_rig).norm();
  }
  for (std::size_t i = 0; i < matches.size(); ++i)
    for (std::size_t j = i + 1; j < matches.size(); ++j) {
      const MatchedObstacle &m = matches[i], &n = matches[j];
      const double apart = std::abs(range[i] - range[j]);
      if (!(apart <= std::max(std::abs(m.half_width_m), std::abs(n.half_width_m)))) continue;
      if (!lid_and_wall(first[static_cast<std::size_t>(m.first)],
                        first[static_cast<std::size_t>(n.first)]) ||
          !lid_and_wall(second[static_cast<std::size_t>(m.second)],
                        second[static_cast<std::size_t>(n.second)]))
        continue;
      const int a = find(static_cast<int>(i)), b = find(static_cast<int>(j));
      root[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
    }
  for (std::size_t i = 0; i < root.size(); ++i) root[i] = find(static_cast<int>(i));
  return root;
}

double sum_per_obstacle(const std::vector<int>& same_as, const std::vector<double>& values) {
  if (same_as.size() != values.size())
    throw Error("sum_per_obstacle: " + std::to_string(same_as.size()) + " groups for " +
                std::to_string(values.size()) + " values; expected one per value");
  std::vector<double> largest(values.size(), 0.0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (same_as[i] < 0 || static_cast<std::size_t>(same_as[i]) > i)
      throw Error("sum_per_obstacle: match " + std::to_string(i) + " joins " +
                  std::to_string(same_as[i]) + "; expected a match at or before it");
    double& l = largest[static_cast<std::size_t>(same_as[i])];
    l = std::max(l, values[i]);
  }
  double sum = 0.0;
  for (double l : largest) sum += l;
  return sum;
}

PairMeasurement measure_pair(const vision::StereoRig& rig, vision::StereoPair pair,
                             const Image& first, const Image& second,
                             const DetectorParams& detector, const MatchParams& match,
                             bool keep_blobs) {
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
  m.first = detect_obstacles(first, detector, keep_blobs ? &m.first_blobs : nullptr);
  m.second = detect_obstacles(second, detector, keep_blobs ? &m.second_blobs : nullptr);
  m.matches = match_pair(rig, pair, m.first, m.second, match);
  return m;
}

}  // namespace auvplan::perception
