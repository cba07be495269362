#include "segment/faces.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <queue>
#include <set>
#include <tuple>

namespace vitrail::seg {
namespace {

struct Detectors {
  std::vector<cv::CascadeClassifier> cascades;
  std::string missing;
};

// Loaded once per process (parsing the cascades' XML costs more than a search); a search
// holds the lock, since OpenCV does not promise that one classifier may run on two threads.
Detectors& detectors() {
  static Detectors d = [] {
    Detectors out;
    const char* env = std::getenv("VITRAIL_CASCADE_DIR");
    const std::string dir = env && *env ? env : "/usr/share/opencv4/haarcascades";
    for (const char* name : {"haarcascade_frontalface_alt2.xml", "haarcascade_frontalcatface_extended.xml"}) {
      cv::CascadeClassifier c;
      if (c.load(dir + "/" + name)) out.cascades.push_back(std::move(c));
    }
    if (out.cascades.empty())
      out.missing = "no face detector in " + dir + " (Debian's opencv-data; VITRAIL_CASCADE_DIR)";
    return out;
  }();
  return d;
}
std::mutex search_lock;

} // namespace

FaceSearch find_faces(const cv::Mat& rgb8) {
  FaceSearch out;
  Detectors& d = detectors();
  out.missing = d.missing;
  if (d.cascades.empty()) return out;
  cv::Mat grey;
  cv::cvtColor(rgb8, grey, cv::COLOR_RGB2GRAY);
  // Faces a painter would draw: at least 6% of the shorter side (smaller ones are crowd).
  // The search runs on a copy scaled so that such a face is 24 px, the cascades' own window:
  // the same faces, in a third of the time at the default working size.
  const double want = 0.06 * std::min(grey.cols, grey.rows);
  const double k = std::min(1.0, 24.0 / std::max(1.0, want));
  if (k < 1.0) cv::resize(grey, grey, cv::Size(), k, k, cv::INTER_AREA);
  cv::equalizeHist(grey, grey);
  const int smallest = 24;
  {
    std::lock_guard<std::mutex> hold(search_lock);
    for (auto& c : d.cascades) {
      std::vector<cv::Rect> found;
      // Scale steps of 1.2 and 6 neighbouring detections: at OpenCV's customary 1.1 and 3-5, a
      // crowd and a striped shirt gave false faces (a footballer's photo had three, two false),
      // each then cut as one odd piece; this finds the same true faces in half the time.
      c.detectMultiScale(grey, found, 1.2, 6, 0, cv::Size(smallest, smallest));
      for (const cv::Rect& f : found)
        out.faces.emplace_back(static_cast<int>(std::lround(f.x / k)), static_cast<int>(std::lround(f.y / k)),
                               static_cast<int>(std::lround(f.width / k)), static_cast<int>(std::lround(f.height / k)));
    }
  }
  std::sort(out.faces.begin(), out.faces.end(), [](const cv::Rect& a, const cv::Rect& b) {
    return std::tie(a.y, a.x, a.width, a.height) < std::tie(b.y, b.x, b.width, b.height);
  });
  return out;
}

int merge_face_pieces(cv::Mat1i& labels, const std::vector<cv::Rect>& faces) {
  int merged = 0;
  for (const cv::Rect& face : faces) {
    double max_label = 0;
    cv::minMaxLoc(labels, nullptr, &max_label);
    const std::size_t n = static_cast<std::size_t>(max_label) + 1;
    std::vector<double> area(n, 0), inside(n, 0);
    std::vector<std::set<int>> next(n);
    // The detectors' box runs from the brows to the mouth: the core reaches a little lower,
    // to the chin, so that the mouth is inside the face's piece.
    const double cx = face.x + face.width / 2.0, cy = face.y + 0.6 * face.height;
    const double rx = face.width / 2.0, ry = 0.6 * face.height;
    for (int y = 0; y < labels.rows; ++y)
      for (int x = 0; x < labels.cols; ++x) {
        const int l = labels(y, x);
        area[l] += 1;
        const double u = (x + 0.5 - cx) / rx, v = (y + 0.5 - cy) / ry;
        inside[l] += u * u + v * v <= 1.0;
        if (x + 1 < labels.cols && labels(y, x + 1) != l) next[l].insert(labels(y, x + 1)), next[labels(y, x + 1)].insert(l);
        if (y + 1 < labels.rows && labels(y + 1, x) != l) next[l].insert(labels(y + 1, x)), next[labels(y + 1, x)].insert(l);
      }
    const int centre = labels(std::clamp(static_cast<int>(cy), 0, labels.rows - 1),
                              std::clamp(static_cast<int>(cx), 0, labels.cols - 1));
    // Grown from the centre's piece over neighbours, so the face stays one connected piece.
    std::vector<char> in_face(n, 0);
    std::queue<int> todo;
    in_face[centre] = 1;
    todo.push(centre);
    while (!todo.empty()) {
      const int l = todo.front();
      todo.pop();
      for (int m : next[l])
        if (!in_face[m] && inside[m] > 0.5 * area[m]) in_face[m] = 1, todo.push(m), ++merged;
    }
    for (int y = 0; y < labels.rows; ++y)
      for (int x = 0; x < labels.cols; ++x)
        if (in_face[labels(y, x)]) labels(y, x) = centre;
  }
  return merged;
}

} // namespace vitrail::seg
