#include "cli/image_compare.h"

#include <sys/stat.h>

#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/quality.hpp>

#include "pipeline/file_system.h"
#include "pipeline/image_header.h"
#include "pipeline/input_limits.h"
#include "pipeline/opencv_io.h"

namespace sp {

StatusOr<ImageDiff> compareImages(const cv::Mat& a, const cv::Mat& b, const CompareTolerance& tolerance,
                                  cv::Mat* diffImage) {
  if (a.size() != b.size())
    return Status::badInput("the images differ in size: " + std::to_string(a.cols) + "x" + std::to_string(a.rows) +
                            " and " + std::to_string(b.cols) + "x" + std::to_string(b.rows));
  if (a.type() != b.type()) return Status::badInput("the images differ in channels");
  ImageDiff d;
  cv::Mat absDiff;
  cv::absdiff(a, b, absDiff);
  double maxValue = 0;
  cv::minMaxLoc(absDiff.reshape(1), nullptr, &maxValue);
  d.maxChannelDiff = static_cast<int>(maxValue);
  std::vector<cv::Mat> channels;
  cv::split(absDiff, channels);
  cv::Mat over = cv::Mat::zeros(a.size(), CV_8U);
  for (auto& c : channels) over |= (c > tolerance.threshold);
  d.shareOver = static_cast<double>(cv::countNonZero(over)) / static_cast<double>(a.total());
  if (d.maxChannelDiff == 0) {
    d.psnr = std::numeric_limits<double>::infinity();
    d.ssim = 1;
  } else {
    d.psnr = cv::PSNR(a, b);
    cv::Scalar ssim = cv::quality::QualitySSIM::compute(a, b, cv::noArray());
    int n = std::min(a.channels(), 4);
    d.ssim = 0;
    for (int i = 0; i < n; ++i) d.ssim += ssim[i] / n;
  }
  d.within = d.psnr >= tolerance.minPsnr && d.ssim >= tolerance.minSsim && d.shareOver <= tolerance.maxShareOver;
  if (diffImage) absDiff.convertTo(*diffImage, CV_8U, 8.0);
  return d;
}

namespace {

bool isDir(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// Through the FileSystem (a regular file of a bounded size) and the pixel limit, then decoded.
StatusOr<cv::Mat> readImage(const std::string& path) {
  RealFileSystem fs;
  auto bytes = fs.readFile(path, kMaxImageFileBytes);
  if (!bytes.isOk()) return Status::badInput(path + ": error: " + readErrorReason(bytes.status(), path));
  Status pixels = checkImagePixels(*bytes, "the image");
  if (!pixels.isOk()) return Status::badInput(path + ": error: " + pixels.message());
  cv::Mat image;
  try {
    image = opencv_io::imdecode(std::vector<unsigned char>(bytes->begin(), bytes->end()), cv::IMREAD_COLOR);
  } catch (const std::exception&) {  // cv::Exception, or std::bad_alloc for a huge image
    image.release();
  }
  if (image.empty()) return Status::badInput(path + ": error: not a readable image");
  return image;
}

}  // namespace

StatusOr<ImageDiff> comparePaths(const std::string& a, const std::string& b, const CompareTolerance& tolerance,
                                 const std::string& diffPath, std::string* worstFrame) {
  std::vector<std::pair<std::string, std::string>> pairs;
  if (isDir(a) != isDir(b)) return Status::badInput("compare two images or two folders, not one of each");
  if (isDir(a)) {
    std::vector<std::string> names;
    for (auto& entry : std::filesystem::directory_iterator(a))
      if (entry.path().extension() == ".png") names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    size_t inB = 0;
    for (auto& entry : std::filesystem::directory_iterator(b)) inB += entry.path().extension() == ".png";
    if (names.empty()) return Status::badInput(a + ": error: holds no PNG frames");
    for (auto& n : names) {
      std::string other = (std::filesystem::path(b) / n).string();
      if (!std::filesystem::exists(other)) return Status::badInput(other + ": error: frame missing (it is in " + a + ")");
      pairs.emplace_back((std::filesystem::path(a) / n).string(), other);
    }
    if (inB != names.size())
      return Status::badInput(b + ": error: holds " + std::to_string(inB) + " frames, " + a + " holds " +
                              std::to_string(names.size()));
  } else {
    pairs.emplace_back(a, b);
  }
  ImageDiff worst;
  worst.psnr = std::numeric_limits<double>::infinity();
  worst.ssim = 1;
  worst.within = true;
  cv::Mat worstDiff;
  bool first = true;
  for (auto& [pa, pb] : pairs) {
    auto ia = readImage(pa);
    if (!ia.isOk()) return ia.status();
    auto ib = readImage(pb);
    if (!ib.isOk()) return ib.status();
    cv::Mat diff;
    auto d = compareImages(*ia, *ib, tolerance, &diff);
    if (!d.isOk()) return Status::badInput(pa + " and " + pb + ": error: " + d.status().message());
    if (first || d->psnr < worst.psnr) {
      bool within = worst.within && d->within;
      worst = *d;
      worst.within = within;
      worstDiff = diff;
      if (worstFrame) *worstFrame = pa;
      first = false;
    } else {
      worst.within = worst.within && d->within;
      worst.maxChannelDiff = std::max(worst.maxChannelDiff, d->maxChannelDiff);
      worst.shareOver = std::max(worst.shareOver, d->shareOver);
      worst.ssim = std::min(worst.ssim, d->ssim);
    }
  }
  if (!diffPath.empty() && !opencv_io::imwrite(diffPath, worstDiff))
    return Status::ioError("cannot write the diff image " + diffPath);
  return worst;
}

}  // namespace sp
