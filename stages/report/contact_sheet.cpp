#include "stages/report/contact_sheet.h"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "formats/frame_png.h"
#include "pipeline/opencv_io.h"

namespace sp {

std::vector<size_t> evenlySpaced(size_t total, size_t count) {
  std::vector<size_t> picks;
  if (total == 0 || count == 0) return picks;
  if (count >= total || count == 1) {
    for (size_t i = 0; i < (count == 1 ? 1 : total); ++i) picks.push_back(i);
    return picks;
  }
  for (size_t i = 0; i < count; ++i) picks.push_back(i * (total - 1) / (count - 1));
  return picks;
}

StatusOr<std::string> contactSheetPng(FileSystem& fs, const std::string& outDir,
                                      const std::vector<std::string>& frames, double fps,
                                      const ContactSheetLayout& layout) {
  if (frames.empty()) return Status::failed("report: no frames for the contact sheet");
  std::vector<size_t> picks = evenlySpaced(frames.size(), static_cast<size_t>(layout.maxFrames));
  const int columns = std::min<int>(layout.columns, static_cast<int>(picks.size()));
  const int rows = (static_cast<int>(picks.size()) + columns - 1) / columns;
  const int gap = 6, label = 18;
  int tileW = layout.tileWidth, tileH = 0;
  cv::Mat sheet;
  FramePngReader reader;
  for (size_t n = 0; n < picks.size(); ++n) {
    const std::string& name = frames[picks[n]];
    auto bytes = fs.readFile(joinPath(outDir, name));
    if (!bytes.isOk()) return bytes.status();
    cv::Mat frame = decodeFrameBgr(*bytes, reader);
    if (frame.empty()) return Status::failed("report: cannot decode frame " + name);
    if (sheet.empty()) {
      tileH = std::max(1, tileW * frame.rows / frame.cols);
      sheet = cv::Mat(rows * (tileH + label + gap) + gap, columns * (tileW + gap) + gap, CV_8UC3, cv::Scalar(40, 40, 40));
    }
    cv::Mat tile;
    cv::resize(frame, tile, cv::Size(tileW, tileH), 0, 0, cv::INTER_AREA);
    int col = static_cast<int>(n) % columns, row = static_cast<int>(n) / columns;
    int x = gap + col * (tileW + gap), y = gap + row * (tileH + label + gap);
    tile.copyTo(sheet(cv::Rect(x, y, tileW, tileH)));
    char text[64];
    std::snprintf(text, sizeof text, "frame %zu  t=%.2f s", picks[n] + 1, fps > 0 ? static_cast<double>(picks[n]) / fps : 0.0);
    cv::putText(sheet, text, cv::Point(x + 2, y + tileH + 13), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
  }
  std::vector<unsigned char> png;
  if (!opencv_io::imencode(".png", sheet, png)) return Status::failed("report: PNG encoding of the contact sheet failed");
  return std::string(png.begin(), png.end());
}

}  // namespace sp
