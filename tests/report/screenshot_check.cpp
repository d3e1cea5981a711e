// Exits 0 when an image is not blank: its channels vary (standard deviation over 8) and it has
// at least 16 distinct colours; else prints why and exits 1 (2 when it cannot be read).
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: screenshot_check IMAGE.png\n");
    return 2;
  }
  cv::Mat img = cv::imread(argv[1], cv::IMREAD_COLOR);
  if (img.empty()) {
    std::fprintf(stderr, "screenshot_check: cannot read %s\n", argv[1]);
    return 2;
  }
  cv::Scalar mean, stddev;
  cv::meanStdDev(img, mean, stddev);
  std::set<unsigned> colours;
  for (int y = 0; y < img.rows; y += 2)
    for (int x = 0; x < img.cols; x += 2) {
      cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
  double sd = std::max({stddev[0], stddev[1], stddev[2]});
  std::printf("screenshot_check: %dx%d, largest channel stddev %.1f, %zu colours\n", img.cols, img.rows, sd,
              colours.size());
  if (sd <= 8 || colours.size() < 16) {
    std::printf("screenshot_check: %s looks blank\n", argv[1]);
    return 1;
  }
  return 0;
}
