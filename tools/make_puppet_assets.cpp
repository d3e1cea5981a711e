// make_puppet_assets: writes the render meshes (OBJ quads with UVs) and the dyed, carved hide
// textures (RGBA PNG) of a puppet from the outlines in its puppet.yaml.
//
//   make_puppet_assets puppets/scholar/puppet.yaml
//
// Each mesh is a quad covering its part's outline (plus a margin) in the joint's frame, UVs
// 0..1 over it; the texture over that quad is the part's hide: the dye inside the outline,
// translucent (alpha 0.8), a darker opaque edge, carved holes (alpha 0) in a lattice, and a
// rivet at the joint's pivot. Texture rows run top to bottom (row 0 is the top, v = 1).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

namespace {

constexpr double kPixelsPerMetre = 1400;
constexpr double kMargin = 0.008;  // m around the outline

struct Dye {
  cv::Scalar bgr;   // dye colour
  int pattern;      // 0 none, 1 diamond lattice, 2 rings, 3 dotted stripes
};

// Dye and carving per texture name: a blue scholar's robe with a red sash, black hat.
Dye dyeFor(const std::string& name) {
  static const std::map<std::string, Dye> table = {
      {"skirt", {cv::Scalar(150, 80, 30), 1}},       {"torso_head", {cv::Scalar(140, 70, 25), 2}},
      {"near_sleeve", {cv::Scalar(60, 40, 170), 3}}, {"far_sleeve", {cv::Scalar(50, 35, 140), 3}},
      {"near_cuff", {cv::Scalar(60, 40, 170), 0}},   {"far_cuff", {cv::Scalar(50, 35, 140), 0}},
      {"near_trouser", {cv::Scalar(40, 120, 60), 1}}, {"far_trouser", {cv::Scalar(35, 100, 50), 1}},
      {"near_boot", {cv::Scalar(30, 30, 40), 0}},    {"far_boot", {cv::Scalar(25, 25, 35), 0}},
  };
  auto it = table.find(name);
  return it == table.end() ? Dye{cv::Scalar(60, 90, 140), 0} : it->second;
}

std::string stem(const std::string& path) {
  auto slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  return name.substr(0, name.find_last_of('.'));
}

bool carved(int pattern, int x, int y) {
  switch (pattern) {
    case 1: {  // diamond lattice: small diamonds on a 22 px grid
      int cx = (x % 22) - 11, cy = (y % 22) - 11;
      return std::abs(cx) + std::abs(cy) < 5;
    }
    case 2: {  // rings ("cloud" carving)
      int cx = (x % 34) - 17, cy = (y % 34) - 17;
      double r = std::sqrt(cx * cx + cy * cy);
      return r > 7 && r < 10;
    }
    case 3: {  // dotted stripes across the sleeve
      if (y % 26 > 6) return false;
      int cx = (x % 12) - 6, cy = (y % 26) - 3;
      return cx * cx + cy * cy < 9;
    }
    default: return false;
  }
}

void writeTexture(const std::string& path, const std::vector<cv::Point2d>& outline, cv::Point2d lo, cv::Point2d hi,
                  const std::string& name, bool isHead) {
  int w = static_cast<int>(std::ceil((hi.x - lo.x) * kPixelsPerMetre));
  int h = static_cast<int>(std::ceil((hi.y - lo.y) * kPixelsPerMetre));
  auto toPixel = [&](cv::Point2d p) {
    return cv::Point(static_cast<int>(std::lround((p.x - lo.x) * kPixelsPerMetre)),
                     static_cast<int>(std::lround((hi.y - p.y) * kPixelsPerMetre)));
  };
  std::vector<cv::Point> poly;
  for (auto& p : outline) poly.push_back(toPixel(p));
  cv::Mat mask(h, w, CV_8U, cv::Scalar(0));
  cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{poly}, cv::Scalar(255), cv::LINE_AA);
  cv::Mat inner, deep;
  cv::erode(mask, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
  cv::erode(mask, deep, cv::getStructuringElement(cv::MORPH_ELLIPSE, {21, 21}));

  Dye dye = dyeFor(name);
  cv::Mat image(h, w, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uchar m = mask.at<uchar>(y, x);
      if (m == 0) continue;
      cv::Vec4b& px = image.at<cv::Vec4b>(y, x);
      // Grain of the hide: a slow, deterministic variation of the dye.
      double grain = 0.9 + 0.1 * std::sin(x * 0.21 + std::sin(y * 0.05) * 3.0) * std::cos(y * 0.13);
      if (inner.at<uchar>(y, x) < 128) {  // the darker, opaque cut edge
        px = cv::Vec4b(20, 25, 35, m);
        continue;
      }
      bool hole = deep.at<uchar>(y, x) > 128 && carved(dye.pattern, x, y);
      for (int c = 0; c < 3; ++c) px[c] = cv::saturate_cast<uchar>(dye.bgr[c] * grain);
      px[3] = hole ? 0 : 205;
    }
  }
  if (isHead) {
    // The scholar's face is carved open (a hero's "open face"): only the line of the profile,
    // an eye and a brow remain; the hat is solid black hide.
    cv::Mat face(h, w, CV_8U, cv::Scalar(0));
    std::vector<cv::Point> facePoly = {toPixel({0.0, 0.235}), toPixel({0.045, 0.25}), toPixel({0.068, 0.27}),
                                       toPixel({0.08, 0.30}), toPixel({0.065, 0.33}), toPixel({0.06, 0.345}),
                                       toPixel({-0.035, 0.345}), toPixel({-0.045, 0.29})};
    cv::fillPoly(face, std::vector<std::vector<cv::Point>>{facePoly}, cv::Scalar(255));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (face.at<uchar>(y, x)) image.at<cv::Vec4b>(y, x) = cv::Vec4b(150, 200, 235, 60);
    cv::ellipse(image, toPixel({0.045, 0.315}), {9, 4}, -10, 0, 360, cv::Scalar(20, 20, 25, 255), -1, cv::LINE_AA);
    cv::line(image, toPixel({0.025, 0.33}), toPixel({0.065, 0.335}), cv::Scalar(20, 20, 25, 255), 3, cv::LINE_AA);
    std::vector<cv::Point> hat = {toPixel({0.075, 0.36}), toPixel({0.06, 0.45}), toPixel({-0.04, 0.45}),
                                  toPixel({-0.11, 0.40}), toPixel({-0.11, 0.38}), toPixel({-0.05, 0.36})};
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{hat}, cv::Scalar(25, 20, 20, 240), cv::LINE_AA);
    cv::line(image, toPixel({-0.04, 0.40}), toPixel({0.06, 0.40}), cv::Scalar(40, 170, 220, 255), 4, cv::LINE_AA);
  }
  // Rivet at the pivot.
  cv::Point pivot = toPixel({0, 0});
  cv::circle(image, pivot, 7, cv::Scalar(30, 50, 70, 255), -1, cv::LINE_AA);
  cv::circle(image, pivot, 3, cv::Scalar(120, 190, 230, 255), -1, cv::LINE_AA);
  cv::imwrite(path, image, {cv::IMWRITE_PNG_COMPRESSION, 9});
}

void writeQuad(const std::string& path, cv::Point2d lo, cv::Point2d hi) {
  std::ofstream out(path);
  out << "# Quad carrying a hide texture; made by tools/make_puppet_assets\n";
  out << "v " << lo.x << " " << lo.y << " 0\nv " << hi.x << " " << lo.y << " 0\n";
  out << "v " << hi.x << " " << hi.y << " 0\nv " << lo.x << " " << hi.y << " 0\n";
  out << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n";
  out << "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
}

}  // namespace

// A carved wood texture for scenery (the bridge): grain with a lattice of open holes.
void writeWood(const std::string& path) {
  cv::Mat image(256, 256, CV_8UC4);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      double grain = 0.8 + 0.2 * std::sin(y * 0.35 + 2.0 * std::sin(x * 0.03));
      bool hole = (x % 64 > 26 && x % 64 < 38) && (y % 64 > 20 && y % 64 < 44);
      image.at<cv::Vec4b>(y, x) = cv::Vec4b(cv::saturate_cast<uchar>(40 * grain), cv::saturate_cast<uchar>(80 * grain),
                                            cv::saturate_cast<uchar>(120 * grain), hole ? 0 : 230);
    }
  cv::imwrite(path, image, {cv::IMWRITE_PNG_COMPRESSION, 9});
}

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--wood") {
    writeWood(argv[2]);
    return 0;
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_puppet_assets PUPPET.yaml | --wood OUT.png\n");
    return 2;
  }
  std::string file = argv[1];
  std::string dir = file.substr(0, file.find_last_of('/') + 1);
  YAML::Node root = YAML::LoadFile(file);
  for (const auto& joint : root["joints"]) {
    const YAML::Node& part = joint["part"];
    std::vector<cv::Point2d> outline;
    cv::Point2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const auto& p : part["outline"]) {
      cv::Point2d q(p[0].as<double>(), p[1].as<double>());
      outline.push_back(q);
      lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
      hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
    }
    lo -= cv::Point2d(kMargin, kMargin);
    hi += cv::Point2d(kMargin, kMargin);
    std::string mesh = part["mesh"].as<std::string>(), texture = part["texture"].as<std::string>();
    writeQuad(dir + mesh, lo, hi);
    writeTexture(dir + texture, outline, lo, hi, stem(texture), joint["id"].as<int>() == 2);
    std::printf("wrote %s%s and %s%s\n", dir.c_str(), mesh.c_str(), dir.c_str(), texture.c_str());
  }
  return 0;
}
