// make_puppet_images: draws the shipped hide puppets as carved RGBA images, one per part, and
// writes each puppet's puppet.yaml (parts given by `image`, docs/puppet-format.md).
//
//   make_puppet_images puppets            # writes puppets/{scholar,lady,general}/
//   make_puppet_images puppets scholar    # only the scholar
//   make_puppet_images --scenery scenes/scenery   # the shipped scenes' carved scenery
//
// Each part is drawn in its joint's frame (metres), then rasterised at kPixelsPerMetre: the
// silhouette of the hide (alpha = how much light it stops), its dyes, and openwork panels
// where the hide is carved through, leaving motif lines of hide at least kLine wide (2 px at
// 720p on the shipped 3.2 m screen). The renderer adds leather grain, dark cut edges and the
// rivets at the pivots (docs/rendering.md). Deterministic: same program, same bytes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

double kPixelsPerMetre = 1200;  // px/m of the images being drawn (scenery sets its own)
constexpr double kMargin = 0.004;  // m of transparent border around a part
double kLine = 0.0065;             // m: width of the motif lines of hide left between carvings
double kRim = 0.0065;              // m: solid hide kept along the silhouette
constexpr int kShift = 4;          // sub-pixel bits for OpenCV's drawing
constexpr double kPi = 3.14159265358979323846;

using P = cv::Point2d;  // m, joint frame, y up
using Poly = std::vector<P>;
using Bgr = cv::Scalar;

// One part being drawn: the hide's cover, its dye and opacity, and what is carved through.
class Hide {
 public:
  Hide(P lo, P hi) : lo_(lo - P(kMargin, kMargin)), hi_(hi + P(kMargin, kMargin)) {
    w_ = static_cast<int>(std::ceil((hi_.x - lo_.x) * kPixelsPerMetre));
    h_ = static_cast<int>(std::ceil((hi_.y - lo_.y) * kPixelsPerMetre));
    cover_ = cv::Mat(h_, w_, CV_8U, cv::Scalar(0));
    carve_ = cv::Mat(h_, w_, CV_8U, cv::Scalar(0));
    keep_ = cv::Mat(h_, w_, CV_8U, cv::Scalar(0));
    dye_ = cv::Mat(h_, w_, CV_8UC3, cv::Scalar(0, 0, 0));
    opacity_ = cv::Mat(h_, w_, CV_8U, cv::Scalar(0));
  }

  // The pivot (joint origin) in pixels from the top-left corner.
  P pivotPx() const { return {-lo_.x * kPixelsPerMetre, hi_.y * kPixelsPerMetre}; }

  // Adds hide: the silhouette grows by `poly`, dyed `dye` with alpha `opacity` (0-255).
  void body(const Poly& poly, Bgr dye, int opacity) {
    fill(cover_, poly, 255);
    paint(poly, dye, opacity);
  }
  // Re-dyes hide inside `poly` (does not grow the silhouette).
  void paint(const Poly& poly, Bgr dye, int opacity) {
    fill(dye_, poly, dye);
    fill(opacity_, poly, opacity);
  }
  void paintLine(const Poly& line, double width, Bgr dye, int opacity) {
    stroke(dye_, line, width, dye);
    stroke(opacity_, line, width, opacity);
  }
  // An openwork panel: carved through inside `poly`, except its frame and the lines `motif` draws.
  void panel(const Poly& poly, const std::function<void(Hide&)>& motif) {
    cv::Mat global = keep_;
    keep_ = cv::Mat(h_, w_, CV_8U, cv::Scalar(0));  // the motif's own lines, clipped to this panel
    stroke(keep_, closed(poly), kLine, 255);
    motif(*this);
    cv::Mat area(h_, w_, CV_8U, cv::Scalar(0));
    fill(area, poly, 255);
    cv::Mat open = cv::min(area, 255 - keep_);
    carve_ = cv::max(carve_, open);
    keep_ = global;
  }
  // A hole carved through (kept lines still win).
  void hole(const Poly& poly) { fill(carve_, poly, 255); }
  void holeDisc(P c, double r) { disc(carve_, c, r, 255); }
  // A line of hide kept inside carved areas.
  void keep(const Poly& line, double width = kLine) { stroke(keep_, line, width, 255); }
  void keepDisc(P c, double r) { disc(keep_, c, r, 255); }
  void keepRing(P c, double r, double width = kLine) { keep(circle(c, r), width); }

  // The bounds, for motifs that tile a panel.
  P lo() const { return lo_; }
  P hi() const { return hi_; }

  // Carved share of the silhouette's area.
  double carvedShare() const {
    cv::Mat a = alpha();
    double hide = cv::countNonZero(cover_ >= 128), open = cv::countNonZero((cover_ >= 128) & (a < 128));
    return hide > 0 ? open / hide : 0;
  }

  cv::Mat alpha() const {
    cv::Mat inner;
    int rim = static_cast<int>(std::lround(kRim * kPixelsPerMetre));
    cv::erode(cover_, inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * rim + 1, 2 * rim + 1}));
    cv::Mat cover, carve, keep, inside, opacity;
    cover_.convertTo(cover, CV_32F, 1 / 255.0);
    carve_.convertTo(carve, CV_32F, 1 / 255.0);
    keep_.convertTo(keep, CV_32F, 1 / 255.0);
    inner.convertTo(inside, CV_32F, 1 / 255.0);
    opacity_.convertTo(opacity, CV_32F, 1 / 255.0);
    cv::Mat carved = carve.mul(1 - keep).mul(inside);
    cv::Mat a = cover.mul(opacity).mul(1 - carved);
    cv::Mat out;
    a.convertTo(out, CV_8U, 255);
    return out;
  }

  void write(const std::string& path) const {
    cv::Mat a = alpha();
    cv::Mat rgba;
    std::vector<cv::Mat> channels;
    cv::split(dye_, channels);
    // Fully carved texels keep no colour: smaller files, and nothing to bleed at the edges.
    for (auto& c : channels) c.setTo(0, a == 0);
    channels.push_back(a);
    cv::merge(channels, rgba);
    cv::imwrite(path, rgba, {cv::IMWRITE_PNG_COMPRESSION, 9});
  }

 private:
  static Poly closed(Poly p) {
    p.push_back(p.front());
    return p;
  }
  cv::Point px(P p) const {
    double s = kPixelsPerMetre * (1 << kShift);
    return {static_cast<int>(std::lround((p.x - lo_.x) * s)), static_cast<int>(std::lround((hi_.y - p.y) * s))};
  }
  std::vector<cv::Point> pxs(const Poly& poly) const {
    std::vector<cv::Point> out;
    for (const P& p : poly) out.push_back(px(p));
    return out;
  }
  void fill(cv::Mat& m, const Poly& poly, cv::Scalar value) const {
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{pxs(poly)}, value, cv::LINE_AA, kShift);
  }
  void stroke(cv::Mat& m, const Poly& line, double width, cv::Scalar value) const {
    int t = std::max(1, static_cast<int>(std::lround(width * kPixelsPerMetre)));
    cv::polylines(m, std::vector<std::vector<cv::Point>>{pxs(line)}, false, value, t, cv::LINE_AA, kShift);
  }
  void disc(cv::Mat& m, P c, double r, cv::Scalar value) const {
    cv::circle(m, px(c), static_cast<int>(std::lround(r * kPixelsPerMetre * (1 << kShift))), value, cv::FILLED,
               cv::LINE_AA, kShift);
  }

 public:
  static Poly circle(P c, double r, int n = 48) {
    Poly p;
    for (int i = 0; i <= n; ++i) p.push_back(c + r * P(std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)));
    return p;
  }
  static Poly ellipse(P c, double rx, double ry, double turn = 0, int n = 48) {
    Poly p;
    for (int i = 0; i < n; ++i) {
      double a = 2 * kPi * i / n;
      P q(rx * std::cos(a), ry * std::sin(a));
      p.push_back(c + P(q.x * std::cos(turn) - q.y * std::sin(turn), q.x * std::sin(turn) + q.y * std::cos(turn)));
    }
    return p;
  }

 private:
  P lo_, hi_;
  int w_ = 0, h_ = 0;
  cv::Mat cover_, carve_, keep_, dye_, opacity_;
};

// --- Motifs: lines of hide drawn over a panel's bounds (the panel clips them) ---------------

// The coin pattern (古钱纹): interlocking circles on a square grid.
std::function<void(Hide&)> coins(double pitch) {
  return [pitch](Hide& h) {
    double r = pitch / std::sqrt(2.0);
    for (double x = std::floor(h.lo().x / pitch) * pitch; x <= h.hi().x + pitch; x += pitch)
      for (double y = std::floor(h.lo().y / pitch) * pitch; y <= h.hi().y + pitch; y += pitch)
        h.keepRing({x, y}, r);
  };
}

// A diamond lattice (菱格): two families of lines at +-angle.
std::function<void(Hide&)> lattice(double pitch, double degrees) {
  return [pitch, degrees](Hide& h) {
    double a = degrees * kPi / 180, span = (h.hi().x - h.lo().x) + (h.hi().y - h.lo().y);
    P d(std::cos(a), std::sin(a)), e(-std::cos(a), std::sin(a));
    P centre = 0.5 * (h.lo() + h.hi());
    for (double s = -span; s <= span; s += pitch) {
      P n1(-d.y, d.x), n2(-e.y, e.x);
      h.keep({centre + s * n1 - span * d, centre + s * n1 + span * d});
      h.keep({centre + s * n2 - span * e, centre + s * n2 + span * e});
    }
  };
}

// Cloud scrolls (云纹): a spiral in every cell, rows offset by half a cell.
std::function<void(Hide&)> scrolls(double pitch) {
  return [pitch](Hide& h) {
    int row = 0;
    for (double y = h.lo().y; y <= h.hi().y + pitch; y += pitch * 0.8, ++row)
      for (double x = h.lo().x + (row % 2) * pitch / 2 - pitch; x <= h.hi().x + pitch; x += pitch) {
        Poly spiral;
        for (int i = 0; i <= 60; ++i) {
          double t = i / 60.0, a = 2.2 * kPi * t, r = 0.46 * pitch * (1 - 0.75 * t);
          spiral.push_back(P(x, y) + r * P(std::cos(a), std::sin(a)));
        }
        h.keep(spiral);
      }
  };
}

// Fish scales (鱼鳞纹, armour): rows of arcs, each row offset by half a scale.
std::function<void(Hide&)> scales(double pitch) {
  return [pitch](Hide& h) {
    int row = 0;
    for (double y = h.hi().y + pitch; y >= h.lo().y - pitch; y -= pitch * 0.55, ++row)
      for (double x = h.lo().x - pitch + (row % 2) * pitch / 2; x <= h.hi().x + pitch; x += pitch) {
        Poly arc;
        for (int i = 0; i <= 24; ++i) {
          double a = kPi + kPi * i / 24;
          arc.push_back(P(x, y) + 0.5 * pitch * P(std::cos(a), std::sin(a)));
        }
        h.keep(arc);
      }
  };
}

// A flower rosette (团花) at c: a ring, a heart and petals.
std::function<void(Hide&)> rosette(P c, double r, int petals) {
  return [c, r, petals](Hide& h) {
    h.keepRing(c, r);
    h.keepDisc(c, 0.22 * r);
    for (int i = 0; i < petals; ++i) {
      double a = 2 * kPi * i / petals;
      P d(std::cos(a), std::sin(a));
      Poly petal = Hide::ellipse(c + 0.6 * r * d, 0.36 * r, 0.17 * r, a);
      petal.push_back(petal.front());
      h.keep(petal);
      h.keep({c + 0.22 * r * d, c + r * d});
    }
  };
}

// Several motifs over one panel.
std::function<void(Hide&)> both(std::function<void(Hide&)> a, std::function<void(Hide&)> b) {
  return [a, b](Hide& h) {
    a(h);
    b(h);
  };
}

// A row of carved drops along a band from a to b (a border).
void beadRow(Hide& h, P a, P b, double r) {
  double length = std::hypot(b.x - a.x, b.y - a.y);
  int n = std::max(1, static_cast<int>(length / (2 * r + kLine)));
  for (int i = 0; i < n; ++i) h.holeDisc(a + (i + 0.5) / n * (b - a), r);
}

// --- Puppets ---------------------------------------------------------------------------------

struct PartSpec {
  std::string name;
  std::function<void(Hide&)> draw;
  P lo, hi;  // m, the bounds the drawing stays in (joint frame)
};

struct JointSpec {
  int id, parent;
  std::string name;
  P pivot;
  double minDeg, maxDeg;
  double pendulumLength;  // 0: no pendulum
  int drawOrder;
  PartSpec part;
};

// A prop (rigid on its joint's part) or a dangling part (a pendulum hanging from it).
struct ExtraSpec {
  std::string name, comment;
  int joint;
  P at;                  // its pivot in the joint's frame, m
  double angleDeg;       // a prop's fixed angle
  double minDeg, maxDeg; // a dangling part's limits (dangling only)
  double length, damping;  // a dangling part's pendulum (length 0: a prop)
  int drawOrder;
  PartSpec part;         // drawn in its own frame: origin at the pivot, hanging along -y
};

struct PuppetSpec {
  std::string name, header;
  std::vector<JointSpec> joints;
  std::string rods, contact;
  std::vector<ExtraSpec> props, dangling;
};

Bgr bgr(int r, int g, int b) { return Bgr(b, g, r); }

// Shifts and mirrors a polygon (mirror: x -> -x).
Poly shifted(Poly p, P by) {
  for (P& q : p) q += by;
  return p;
}

// The scholar (书生): blue robe, red borders, a black winged hat, hollow face. Joint layout and
// proportions as the first, hand-made scholar: 0.85 m hat to sole, pivots unchanged.
PuppetSpec scholar() {
  const Bgr robe = bgr(70, 120, 175), robeDark = bgr(45, 85, 140), trim = bgr(185, 60, 40),
            gold = bgr(215, 160, 60), black = bgr(25, 22, 20), skin = bgr(240, 205, 160),
            trouser = bgr(70, 135, 95), boot = bgr(30, 28, 26), sole = bgr(225, 215, 190);
  PuppetSpec s;
  s.name = "scholar";
  s.header =
      "# The scholar (书生): a Chinese shadow-play puppet in profile, facing +x (to the right).\n"
      "# Proportions follow real hide puppets: a large head with a scholar's winged hat (about a\n"
      "# quarter of the height), long arms in wide sleeves that reach the knees, and a robe whose\n"
      "# skirt hangs over the thighs. Height, hat to sole: 0.85 m. Units: metres and degrees.\n";

  PartSpec skirt{"skirt", [=](Hide& h) {
    Poly shape = {{-0.055, 0.09}, {0.058, 0.09}, {0.068, 0.03}, {0.08, -0.06}, {0.095, -0.15}, {0.10, -0.175},
                  {0.092, -0.196}, {0.05, -0.192}, {0.0, -0.2}, {-0.05, -0.197}, {-0.085, -0.19},
                  {-0.092, -0.168}, {-0.08, -0.07}, {-0.066, 0.02}};
    h.body(shape, robe, 210);
    Poly hem = {{-0.095, -0.2}, {0.1, -0.2}, {0.098, -0.152}, {-0.088, -0.152}};
    h.paint(hem, trim, 215);
    // Two panels of coin openwork either side of the front pleat; a border of drops at the hem.
    h.panel({{-0.056, 0.082}, {0.004, 0.082}, {0.004, -0.146}, {-0.082, -0.146}, {-0.066, -0.02}}, coins(0.034));
    h.panel({{0.016, 0.082}, {0.056, 0.082}, {0.072, -0.04}, {0.088, -0.146}, {0.016, -0.146}}, coins(0.034));
    h.keep({{0.01, 0.085}, {0.01, -0.2}}, 2 * kLine);
    beadRow(h, {-0.082, -0.176}, {0.09, -0.176}, 0.0055);
  }, {-0.1, -0.2}, {0.1, 0.09}};

  PartSpec torso{"torso_head", [=](Hide& h) {
    Poly body = {{-0.06, 0.0},    {0.06, 0.0},     {0.072, 0.06},   {0.078, 0.13},   {0.072, 0.185},
                 {0.035, 0.205},  {0.02, 0.216},   {0.03, 0.228},   {0.045, 0.236},  {0.058, 0.249},
                 {0.052, 0.256},  {0.063, 0.263},  {0.062, 0.275},  {0.088, 0.29},   {0.07, 0.314},
                 {0.074, 0.33},   {0.068, 0.352},  {0.078, 0.362},  {0.07, 0.40},    {0.055, 0.43},
                 {0.02, 0.447},   {-0.02, 0.447},  {-0.05, 0.432},  {-0.06, 0.405},  {-0.058, 0.36},
                 {-0.058, 0.33},  {-0.05, 0.29},   {-0.03, 0.25},   {-0.028, 0.222}, {-0.065, 0.19},
                 {-0.072, 0.12},  {-0.068, 0.05}};
    h.body(body, robe, 210);
    // The hat's wing (帽翅): a stem back from the hat to an oval paddle, and the front stub.
    h.body({{-0.05, 0.397}, {-0.1, 0.404}, {-0.1, 0.412}, {-0.05, 0.408}}, black, 245);
    h.body(Hide::ellipse({-0.122, 0.41}, 0.026, 0.016), black, 245);
    // Head: hair and the black hat over it; the face is carved open but for its profile line.
    h.paint({{-0.07, 0.222}, {0.0, 0.222}, {0.0, 0.36}, {-0.07, 0.36}}, black, 235);
    h.paint({{-0.07, 0.356}, {0.1, 0.356}, {0.1, 0.46}, {-0.07, 0.46}}, black, 245);
    h.paint({{-0.03, 0.205}, {0.1, 0.205}, {0.1, 0.356}, {0.0, 0.356}, {0.0, 0.222}}, skin, 170);
    h.paint({{-0.03, 0.205}, {0.03, 0.205}, {0.072, 0.19}, {0.08, 0.17}, {-0.03, 0.17}}, robe, 210);
    h.hole({{0.004, 0.233}, {0.09, 0.233}, {0.09, 0.35}, {0.004, 0.35}});
    h.keep({{0.012, 0.329}, {0.032, 0.335}, {0.058, 0.334}, {0.07, 0.328}}, 1.2 * kLine);  // brow
    h.keep(Hide::ellipse({0.05, 0.314}, 0.017, 0.0048, 0.1), kLine);                 // eye
    h.keep({{0.024, 0.303}, {0.03, 0.3}}, kLine);
    h.keepDisc({0.054, 0.3145}, 0.0042);
    h.keep({{0.004, 0.29}, {0.012, 0.27}, {0.004, 0.255}}, kLine);                   // ear
    h.keep({{0.045, 0.255}, {0.056, 0.258}}, kLine);                                 // mouth
    // The hat's ornament: a band of gold, a rosette on the crown, a ring carved in the wing.
    h.paintLine({{-0.058, 0.372}, {0.075, 0.372}}, 0.008, gold, 230);
    h.panel({{-0.045, 0.384}, {0.065, 0.384}, {0.058, 0.418}, {0.035, 0.437}, {-0.02, 0.438}, {-0.045, 0.42}},
            coins(0.026));
    h.panel(Hide::ellipse({-0.122, 0.41}, 0.017, 0.008), [](Hide&) {});
    // The robe: a red crossed collar, a jade belt, and openwork on the chest and back.
    h.paint({{0.02, 0.216}, {0.07, 0.19}, {0.03, 0.1}, {0.012, 0.11}}, trim, 215);
    h.paint({{-0.065, 0.025}, {0.065, 0.025}, {0.066, 0.055}, {-0.068, 0.055}}, trim, 220);
    h.panel({{-0.06, 0.03}, {0.06, 0.03}, {0.06, 0.05}, {-0.06, 0.05}}, [](Hide& m) {
      for (double x = -0.04; x <= 0.05; x += 0.025) m.keep({{x, 0.02}, {x, 0.06}});
    });
    h.panel({{-0.062, 0.062}, {0.004, 0.062}, {0.008, 0.198}, {-0.026, 0.206}, {-0.06, 0.185}, {-0.07, 0.12}},
            lattice(0.024, 45));
    h.panel({{0.016, 0.062}, {0.07, 0.062}, {0.076, 0.13}, {0.07, 0.172}, {0.052, 0.168}, {0.024, 0.108}},
            scrolls(0.034));
    h.keep({{0.002, 0.06}, {0.01, 0.2}}, 1.5 * kLine);
    (void)robeDark;
  }, {-0.15, 0.0}, {0.09, 0.45}};

  auto sleeve = [=](Bgr dye) {
    return PartSpec{"sleeve", [=](Hide& h) {
      Poly shape = {{-0.026, 0.022}, {0.026, 0.022}, {0.03, -0.08}, {0.033, -0.172}, {-0.031, -0.172},
                    {-0.029, -0.08}};
      h.body(shape, dye, 210);
      h.paint({{-0.04, -0.145}, {0.04, -0.145}, {0.04, -0.18}, {-0.04, -0.18}}, trim, 215);
      h.panel({{-0.022, 0.008}, {0.022, 0.008}, {0.026, -0.136}, {-0.024, -0.136}}, scrolls(0.03));
      beadRow(h, {-0.026, -0.159}, {0.028, -0.159}, 0.005);
    }, {-0.035, -0.175}, {0.035, 0.025}};
  };
  auto cuff = [=](Bgr dye) {
    return PartSpec{"cuff", [=](Hide& h) {
      h.body({{-0.023, 0.012}, {0.023, 0.012}, {0.03, -0.14}, {-0.032, -0.14}}, dye, 210);
      h.body({{-0.018, -0.135}, {0.02, -0.135}, {0.032, -0.165}, {0.034, -0.19}, {0.022, -0.21}, {0.004, -0.23},
              {-0.012, -0.216}, {-0.02, -0.186}}, skin, 150);
      h.paint({{-0.04, -0.112}, {0.04, -0.112}, {0.04, -0.142}, {-0.04, -0.142}}, trim, 215);
      h.panel({{-0.016, -0.005}, {0.017, -0.005}, {0.021, -0.1}, {-0.022, -0.1}}, lattice(0.018, 60));
      beadRow(h, {-0.024, -0.127}, {0.026, -0.127}, 0.0048);
      h.hole({{-0.006, -0.165}, {0.02, -0.165}, {0.022, -0.188}, {0.006, -0.2}, {-0.008, -0.185}});
      h.keep({{0.003, -0.17}, {0.01, -0.197}}, kLine);  // fingers
    }, {-0.035, -0.232}, {0.036, 0.014}};
  };
  auto thigh = [=](Bgr dye) {
    return PartSpec{"trouser", [=](Hide& h) {
      // The first scholar's thigh outline, drawn half a millimetre inside it (tracing adds that).
      h.body({{-0.0245, 0.0095}, {0.0245, 0.0095}, {0.0195, -0.1495}, {-0.0195, -0.1495}}, dye, 210);
      h.panel({{-0.018, -0.002}, {0.018, -0.002}, {0.015, -0.138}, {-0.015, -0.138}}, lattice(0.022, 60));
    }, {-0.028, -0.155}, {0.028, 0.014}};
  };
  auto shin = [=](Bgr dye) {
    return PartSpec{"boot", [=](Hide& h) {
      // The first scholar's shin and boot outline (heel (-0.02, -0.17), toe (0.075, -0.17), the
      // instep rising to (0.07, -0.155)), drawn half a millimetre inside it (tracing adds that).
      h.body({{-0.0175, 0.0095}, {0.0175, 0.0095}, {0.0155, -0.1495}, {0.0695, -0.1545}, {0.0743, -0.1693},
              {-0.0193, -0.1693}, {-0.0195, -0.1495}}, dye, 210);
      h.paint({{-0.03, -0.115}, {0.03, -0.115}, {0.03, -0.15}, {0.08, -0.15}, {0.08, -0.18}, {-0.03, -0.18}}, boot, 240);
      h.paint({{-0.03, -0.162}, {0.08, -0.162}, {0.08, -0.175}, {-0.03, -0.175}}, sole, 200);
      h.panel({{-0.012, -0.005}, {0.012, -0.005}, {0.011, -0.1}, {-0.013, -0.1}}, lattice(0.016, 60));
      h.panel(Hide::ellipse({0.002, -0.138}, 0.009, 0.007), [](Hide&) {});
    }, {-0.022, -0.172}, {0.077, 0.014}};
  };
  auto named = [](PartSpec p, const std::string& name) {
    p.name = name;
    return p;
  };
  s.joints = {
      {1, 0, "pelvis", {0, 0}, -25, 25, 0, 4, skirt},
      {2, 1, "torso", {0.0, 0.08}, -20, 30, 0, 5, torso},
      {3, 2, "near_upper_arm", {0.005, 0.19}, -70, 70, 0, 6, named(sleeve(bgr(80, 130, 185)), "near_sleeve")},
      {4, 3, "near_forearm", {0.0, -0.17}, -10, 100, 0, 6, named(cuff(bgr(80, 130, 185)), "near_cuff")},
      {5, 2, "far_upper_arm", {-0.005, 0.19}, -70, 70, 0, 2, named(sleeve(robeDark), "far_sleeve")},
      {6, 5, "far_forearm", {0.0, -0.17}, -10, 100, 0, 2, named(cuff(robeDark), "far_cuff")},
      {7, 1, "near_thigh", {0.01, 0.0}, -60, 70, 0.075, 3, named(thigh(trouser), "near_trouser")},
      {8, 7, "near_shin", {0.0, -0.15}, -110, 5, 0.09, 3, named(shin(trouser), "near_boot")},
      {9, 1, "far_thigh", {-0.01, 0.0}, -60, 70, 0.075, 1, named(thigh(bgr(55, 110, 75)), "far_trouser")},
      {10, 9, "far_shin", {0.0, -0.15}, -110, 5, 0.09, 1, named(shin(bgr(55, 110, 75)), "far_boot")},
  };
  s.rods = "rods:\n  - {joint: 2, at: [0.0, 0.22]}\n  - {joint: 4, at: [0.0, -0.2]}\n  - {joint: 6, at: [0.0, -0.2]}\n";
  return s;
}

// Common limbs: a sleeve, a cuff with its hand, a trouser leg, a shin with its boot. `len`
// scales their lengths (the scholar's are 1).
PartSpec sleevePart(const std::string& name, Bgr dye, Bgr border, double len, double width,
                    const std::function<void(Hide&)>& motif) {
  return PartSpec{name, [=](Hide& h) {
    double l = 0.172 * len, w = 0.026 * width;
    h.body({{-w, 0.022}, {w, 0.022}, {w * 1.15, -0.47 * l}, {w * 1.27, -l}, {-w * 1.2, -l}, {-w * 1.1, -0.47 * l}}, dye,
           210);
    h.paint({{-0.06, -l + 0.027}, {0.06, -l + 0.027}, {0.06, -l - 0.01}, {-0.06, -l - 0.01}}, border, 215);
    h.panel({{-w + 0.004, 0.008}, {w - 0.004, 0.008}, {w * 1.27 - 0.007, -l + 0.036}, {-w * 1.2 + 0.007, -l + 0.036}},
            motif);
    beadRow(h, {-w, -l + 0.013}, {w * 1.1, -l + 0.013}, 0.005);
  }, {-0.045, -0.175 * len - 0.01}, {0.045, 0.025}};
}

PartSpec cuffPart(const std::string& name, Bgr dye, Bgr border, Bgr skin, double len, double width) {
  return PartSpec{name, [=](Hide& h) {
    double l = 0.14 * len, w = 0.023 * width;
    h.body({{-w, 0.012}, {w, 0.012}, {w + 0.007, -l}, {-w - 0.009, -l}}, dye, 210);
    h.body(shifted({{-0.018, 0.005}, {0.02, 0.005}, {0.032, -0.025}, {0.034, -0.05}, {0.022, -0.07}, {0.004, -0.09},
                    {-0.012, -0.076}, {-0.02, -0.046}}, {0, -l}), skin, 150);
    h.paint({{-0.05, -l + 0.028}, {0.05, -l + 0.028}, {0.05, -l - 0.002}, {-0.05, -l - 0.002}}, border, 215);
    h.panel({{-w + 0.007, -0.005}, {w - 0.006, -0.005}, {w - 0.002, -l + 0.04}, {-w + 0.001, -l + 0.04}},
            lattice(0.018, 60));
    beadRow(h, {-w - 0.001, -l + 0.013}, {w + 0.003, -l + 0.013}, 0.0048);
    h.hole(shifted({{-0.006, -0.025}, {0.02, -0.025}, {0.022, -0.048}, {0.006, -0.06}, {-0.008, -0.045}}, {0, -l}));
    h.keep(shifted({{0.003, -0.03}, {0.01, -0.057}}, {0, -l}));
  }, {-0.045, -0.14 * len - 0.095}, {0.045, 0.014}};
}

PartSpec shinPart(const std::string& name, Bgr dye, Bgr boot, Bgr sole, double len, double toe) {
  return PartSpec{name, [=](Hide& h) {
    double l = 0.17 * len;  // pivot to sole
    h.body({{-0.019, 0.012}, {0.019, 0.012}, {0.018, -l + 0.05}, {-0.02, -l + 0.05}}, dye, 210);
    h.body({{-0.02, -l + 0.055}, {0.018, -l + 0.055}, {0.022, -l + 0.028}, {0.02 + 0.5 * toe, -l + 0.02},
            {0.02 + toe, -l + 0.014}, {0.02 + toe, -l}, {-0.02, -l}}, boot, 240);
    h.paint({{-0.03, -l + 0.008}, {0.03 + toe, -l + 0.008}, {0.03 + toe, -l - 0.005}, {-0.03, -l - 0.005}}, sole, 200);
    h.panel({{-0.012, -0.005}, {0.012, -0.005}, {0.011, -l + 0.07}, {-0.013, -l + 0.07}}, lattice(0.016, 60));
    h.panel(Hide::ellipse({0.002, -l + 0.032}, 0.009, 0.007), [](Hide&) {});
  }, {-0.022, -0.17 * len - 0.002}, {0.022 + toe, 0.014}};
}

PartSpec thighPart(const std::string& name, Bgr dye, double len) {
  return PartSpec{name, [=](Hide& h) {
    double l = 0.152 * len;
    h.body({{-0.026, 0.012}, {0.026, 0.012}, {0.022, -l}, {-0.022, -l}}, dye, 210);
    h.panel({{-0.02, 0.0}, {0.02, 0.0}, {0.017, -l + 0.012}, {-0.017, -l + 0.012}}, lattice(0.022, 60));
  }, {-0.028, -0.152 * len - 0.003}, {0.028, 0.014}};
}

// A hollow face in profile (空脸): the face carved open inside the head's rim, leaving the
// profile line, a brow, a long eye and the mouth; `at` is the chin's position.
void hollowFace(Hide& h, P at, Bgr skin) {
  h.paint(shifted({{-0.05, -0.03}, {0.08, -0.03}, {0.08, 0.12}, {-0.02, 0.12}, {-0.02, 0.0}}, at), skin, 170);
  h.hole(shifted({{-0.016, -0.003}, {0.07, -0.003}, {0.07, 0.114}, {-0.016, 0.114}}, at));
  h.keep(shifted({{-0.008, 0.093}, {0.012, 0.099}, {0.038, 0.098}, {0.05, 0.092}}, at), 1.2 * kLine);
  h.keep(shifted(Hide::ellipse({0.03, 0.078}, 0.017, 0.0048, 0.1), at));
  h.keepDisc(at + P(0.034, 0.0785), 0.0042);
  h.keep(shifted({{0.025, 0.019}, {0.036, 0.022}}, at));
}

// The lady (旦): a long pleated skirt over small steps, a carved cloud collar (云肩), long water
// sleeves, a hollow face and a bun with hair ornaments: a phoenix pin, flowers and pearls.
PuppetSpec lady() {
  const Bgr skirtDye = bgr(200, 70, 95), jacket = bgr(90, 160, 120), jacketDark = bgr(65, 125, 95),
            collar = bgr(230, 170, 60), black = bgr(25, 22, 20), skin = bgr(245, 215, 175),
            sleeveWhite = bgr(235, 230, 215), trouser = bgr(200, 90, 110), shoe = bgr(175, 40, 60);
  PuppetSpec s;
  s.name = "lady";
  s.header =
      "# The lady (旦): a shadow-play heroine in profile, facing +x. A long pleated skirt hangs to\n"
      "# her small shoes (her steps are short), a carved cloud collar lies on her shoulders, water\n"
      "# sleeves fall past her hands, and her bun carries a phoenix pin, flowers and pearls.\n"
      "# Height, ornaments to sole: 0.80 m. Units: metres and degrees.\n";
  PartSpec skirt{"skirt", [=](Hide& h) {
    Poly shape = {{-0.05, 0.08}, {0.05, 0.08}, {0.062, 0.0}, {0.085, -0.12}, {0.1, -0.215}, {0.06, -0.222},
                  {0.0, -0.226}, {-0.06, -0.222}, {-0.1, -0.215}, {-0.082, -0.12}, {-0.06, 0.0}};
    h.body(shape, skirtDye, 205);
    h.paint({{-0.11, -0.18}, {0.11, -0.18}, {0.11, -0.23}, {-0.11, -0.23}}, collar, 215);
    // Pleats: panels of rosettes and scrolls between solid pleat lines.
    h.panel({{-0.046, 0.06}, {-0.006, 0.06}, {-0.008, -0.17}, {-0.086, -0.17}, {-0.066, -0.04}},
            both(scrolls(0.03), [](Hide&) {}));
    h.panel({{0.006, 0.06}, {0.046, 0.06}, {0.066, -0.04}, {0.086, -0.17}, {0.008, -0.17}}, coins(0.03));
    h.keep({{0.0, 0.08}, {0.0, -0.226}}, 2 * kLine);
    beadRow(h, {-0.094, -0.2}, {0.094, -0.2}, 0.0055);
  }, {-0.11, -0.23}, {0.11, 0.08}};
  PartSpec torso{"torso_head", [=](Hide& h) {
    Poly body = {{-0.05, 0.0},   {0.05, 0.0},    {0.06, 0.08},   {0.064, 0.15},  {0.03, 0.178},  {0.017, 0.19},
                 {0.026, 0.2},   {0.04, 0.208},  {0.05, 0.219},  {0.045, 0.226}, {0.054, 0.232}, {0.052, 0.243},
                 {0.074, 0.256}, {0.058, 0.278}, {0.062, 0.293}, {0.056, 0.31},  {0.04, 0.33},   {0.01, 0.338},
                 {-0.03, 0.335}, {-0.06, 0.318}, {-0.075, 0.29}, {-0.07, 0.262}, {-0.04, 0.25},  {-0.028, 0.222},
                 {-0.026, 0.196}, {-0.055, 0.16}, {-0.06, 0.08}};
    h.body(body, jacket, 210);
    h.paint({{-0.08, 0.19}, {0.02, 0.19}, {0.02, 0.36}, {-0.08, 0.36}}, black, 240);  // hair
    h.paint({{-0.08, 0.305}, {0.08, 0.305}, {0.08, 0.36}, {-0.08, 0.36}}, black, 240);
    hollowFace(h, {0.02, 0.19}, skin);
    // The bun and its ornaments: a phoenix pin rising back, flowers, a string of pearls.
    h.body(Hide::ellipse({-0.045, 0.345}, 0.035, 0.024, 0.3), black, 240);
    h.body({{-0.06, 0.36}, {-0.1, 0.395}, {-0.125, 0.41}, {-0.128, 0.402}, {-0.104, 0.384}, {-0.066, 0.35}}, collar, 235);
    h.body(Hide::ellipse({-0.135, 0.41}, 0.013, 0.009, 0.5), collar, 235);
    for (P c : {P(-0.02, 0.36), P(-0.065, 0.372), P(0.01, 0.345)}) {
      h.body(Hide::circle(c, 0.013), collar, 230);
      h.panel(Hide::circle(c, 0.009), [c](Hide& m) { m.keepDisc(c, 0.003); });
    }
    for (int i = 0; i < 4; ++i) h.body(Hide::circle({-0.08 - 0.004 * i, 0.335 - 0.016 * i}, 0.0055), sleeveWhite, 200);
    h.body({{-0.08, 0.345}, {-0.078, 0.345}, {-0.09, 0.29}, {-0.092, 0.29}}, sleeveWhite, 200);
    // The cloud collar (云肩): a scalloped cape over the shoulders, carved with scrolls.
    Poly cape = {{-0.05, 0.19}, {0.03, 0.19}, {0.062, 0.15}, {0.064, 0.11}, {0.04, 0.1}, {0.02, 0.118},
                 {0.0, 0.1}, {-0.025, 0.118}, {-0.05, 0.1}, {-0.062, 0.12}, {-0.058, 0.16}};
    h.paint(cape, collar, 220);
    h.panel({{-0.048, 0.178}, {0.026, 0.178}, {0.05, 0.148}, {0.048, 0.125}, {-0.05, 0.125}}, scrolls(0.028));
    h.panel({{-0.045, 0.09}, {0.05, 0.09}, {0.05, 0.012}, {-0.045, 0.012}}, lattice(0.022, 45));
    h.paint({{-0.06, 0.0}, {0.06, 0.0}, {0.06, 0.02}, {-0.06, 0.02}}, collar, 220);
  }, {-0.15, 0.0}, {0.08, 0.42}};
  // Water sleeves: the forearm's cuff continues in a long white sleeve past the hand.
  auto waterSleeve = [=](const std::string& name, Bgr dye) {
    return PartSpec{name, [=](Hide& h) {
      h.body({{-0.022, 0.012}, {0.022, 0.012}, {0.028, -0.1}, {-0.03, -0.1}}, dye, 210);
      h.body({{-0.03, -0.095}, {0.028, -0.095}, {0.04, -0.2}, {0.03, -0.235}, {0.0, -0.245}, {-0.03, -0.23},
              {-0.036, -0.19}}, sleeveWhite, 185);
      h.panel({{-0.016, -0.0}, {0.016, -0.0}, {0.02, -0.085}, {-0.022, -0.085}}, lattice(0.018, 60));
      h.panel({{-0.026, -0.11}, {0.026, -0.11}, {0.034, -0.19}, {-0.03, -0.19}}, scrolls(0.03));
    }, {-0.04, -0.25}, {0.045, 0.014}};
  };
  s.joints = {
      {1, 0, "pelvis", {0, 0}, -20, 20, 0, 4, skirt},
      {2, 1, "torso", {0.0, 0.07}, -20, 25, 0, 5, torso},
      {3, 2, "near_upper_arm", {0.005, 0.165}, -70, 70, 0, 6,
       sleevePart("near_sleeve", jacket, collar, 0.85, 0.85, scrolls(0.028))},
      {4, 3, "near_forearm", {0.0, -0.146}, -10, 100, 0, 6, waterSleeve("near_water_sleeve", jacket)},
      {5, 2, "far_upper_arm", {-0.005, 0.165}, -70, 70, 0, 2,
       sleevePart("far_sleeve", jacketDark, collar, 0.85, 0.85, scrolls(0.028))},
      {6, 5, "far_forearm", {0.0, -0.146}, -10, 100, 0, 2, waterSleeve("far_water_sleeve", jacketDark)},
      {7, 1, "near_thigh", {0.008, 0.0}, -45, 55, 0.065, 3, thighPart("near_trouser", trouser, 0.85)},
      {8, 7, "near_shin", {0.0, -0.129}, -100, 5, 0.08, 3, shinPart("near_shoe", trouser, shoe, collar, 0.82, 0.03)},
      {9, 1, "far_thigh", {-0.008, 0.0}, -45, 55, 0.065, 1, thighPart("far_trouser", trouser, 0.85)},
      {10, 9, "far_shin", {0.0, -0.129}, -100, 5, 0.08, 1, shinPart("far_shoe", trouser, shoe, collar, 0.82, 0.03)},
  };
  s.rods = "rods:\n  - {joint: 2, at: [0.0, 0.19]}\n  - {joint: 4, at: [0.0, -0.18]}\n  - {joint: 6, at: [0.0, -0.18]}\n";
  s.contact = "# Small steps: she rides high on her legs and lands softly.\ncontact: {friction: 0.25, min_swing: 0.25, landing: 0.15}\n";
  // A folding fan in her near hand, opened upwards and forwards out of the water sleeve.
  PartSpec fan{"fan", [=](Hide& h) {
    const double r = 0.1, inner = 0.022, spread = 62 * kPi / 180;
    Poly leaf, guard;
    for (int i = 0; i <= 40; ++i) {
      double a = -spread + 2 * spread * i / 40.0;
      leaf.push_back({r * std::sin(a), r * std::cos(a)});
    }
    for (int i = 40; i >= 0; --i) {
      double a = -spread + 2 * spread * i / 40.0;
      leaf.push_back({inner * std::sin(a), inner * std::cos(a)});
    }
    h.body(leaf, collar, 215);
    h.body({{-0.007, 0.03}, {0.007, 0.03}, {0.005, -0.035}, {-0.005, -0.035}}, bgr(120, 70, 40), 235);  // the guard sticks
    h.body(Hide::circle({0, -0.037}, 0.007), bgr(120, 70, 40), 235);
    // The leaf carved between its ribs, a band of scrolls along the rim left in hide.
    Poly open;
    for (int i = 0; i <= 40; ++i) {
      double a = -spread + 0.06 + (2 * spread - 0.12) * i / 40.0;
      open.push_back({(r - 0.022) * std::sin(a), (r - 0.022) * std::cos(a)});
    }
    for (int i = 40; i >= 0; --i) {
      double a = -spread + 0.06 + (2 * spread - 0.12) * i / 40.0;
      open.push_back({(inner + 0.01) * std::sin(a), (inner + 0.01) * std::cos(a)});
    }
    h.panel(open, [=](Hide& m) {
      for (int k = 0; k <= 8; ++k) {
        double a = -spread + 2 * spread * k / 8.0;
        m.keep({{0, 0}, {r * std::sin(a), r * std::cos(a)}});
      }
      m.keepRing({0, 0}, 0.055);
    });
    h.paint(Hide::circle({0, 0}, 0.03), skirtDye, 225);
  }, {-0.095, -0.046}, {0.095, 0.102}};
  s.props = {{"fan", "a folding fan held in the near hand", 4, {0.012, -0.205}, -35, 0, 0, 0, 0, 7, fan}};
  // A ribbon from her bun, falling behind her back: it swings as she walks and turns.
  PartSpec ribbon{"hair_ribbon", [=](Hide& h) {
    Poly upper, lower;
    for (int i = 0; i <= 24; ++i) {
      double t = i / 24.0, y = -0.19 * t, x = 0.008 * std::sin(kPi * 2.2 * t), w = 0.009 + 0.006 * t;
      upper.push_back({x + w, y});
      lower.insert(lower.begin(), P(x - w, y));
    }
    Poly band = upper;
    band.insert(band.end(), lower.begin(), lower.end());
    h.body(band, skirtDye, 215);
    h.body(Hide::circle({0, 0}, 0.011), collar, 235);  // the knot at the bun
    for (int i = 5; i <= 21; i += 4) {
      double t = i / 24.0;
      P c(0.008 * std::sin(kPi * 2.2 * t), -0.19 * t);
      h.hole({c + P(0, 0.009), c + P(0.0045, 0), c + P(0, -0.009), c + P(-0.0045, 0)});
    }
  }, {-0.03, -0.195}, {0.03, 0.012}};
  s.dangling = {{"hair_ribbon", "a ribbon hanging from her bun", 2, {-0.075, 0.335}, 0, -75, 75, 0.08, 1.2, 4, ribbon}};
  return s;
}

// The general (武将): fish-scale armour, a tiger-faced belt, broad shoulders, a helmet with two
// long pheasant plumes sweeping back, a beard, heavy boots. Height, helmet to sole: 0.92 m.
PuppetSpec general() {
  const Bgr armour = bgr(190, 150, 60), armourDark = bgr(150, 115, 45), red = bgr(190, 45, 35),
            black = bgr(25, 22, 20), skin = bgr(235, 190, 140), green = bgr(60, 120, 80), boot = bgr(30, 28, 26),
            sole = bgr(225, 215, 190), plume = bgr(215, 120, 40);
  PuppetSpec s;
  s.name = "general";
  s.header =
      "# The general (武将): a warrior in profile, facing +x, in fish-scale armour with a tiger-faced\n"
      "# belt, broad shoulders, a beard, heavy boots and a helmet whose two pheasant plumes sweep\n"
      "# back over his head. Height, helmet to sole (plumes above): 0.92 m. Units: metres, degrees.\n";
  PartSpec skirt{"armour_skirt", [=](Hide& h) {
    Poly shape = {{-0.065, 0.09}, {0.07, 0.09}, {0.085, 0.0}, {0.105, -0.15}, {0.09, -0.17}, {0.0, -0.162},
                  {-0.09, -0.17}, {-0.105, -0.15}, {-0.08, 0.0}};
    h.body(shape, armour, 215);
    h.paint({{-0.12, -0.135}, {0.12, -0.135}, {0.12, -0.18}, {-0.12, -0.18}}, red, 215);
    h.panel({{-0.07, 0.075}, {0.075, 0.075}, {0.092, -0.125}, {-0.092, -0.125}}, scales(0.028));
    beadRow(h, {-0.09, -0.15}, {0.095, -0.15}, 0.0055);
  }, {-0.11, -0.172}, {0.11, 0.09}};
  PartSpec torso{"torso_head", [=](Hide& h) {
    Poly body = {{-0.072, 0.0},  {0.075, 0.0},   {0.09, 0.07},   {0.095, 0.15},  {0.085, 0.2},   {0.04, 0.222},
                 {0.025, 0.232}, {0.035, 0.246}, {0.05, 0.254},  {0.062, 0.266}, {0.056, 0.273}, {0.066, 0.28},
                 {0.066, 0.292}, {0.092, 0.307}, {0.074, 0.332}, {0.078, 0.348}, {0.074, 0.37},  {0.09, 0.378},
                 {0.08, 0.42},   {0.055, 0.452}, {0.01, 0.466},  {-0.035, 0.458}, {-0.068, 0.43}, {-0.075, 0.38},
                 {-0.062, 0.33}, {-0.045, 0.28}, {-0.035, 0.24}, {-0.085, 0.21}, {-0.09, 0.13},  {-0.082, 0.05}};
    h.body(body, armour, 215);
    // Plumes: two long strips rising from the helmet's crown and sweeping back (quadratic
    // curves from one base inside the helmet), tapering, beaded along their length.
    for (int k = 0; k < 2; ++k) {
      const P base(0.0, 0.445), control(0.03 + 0.02 * k, 0.66 + 0.02 * k), tip(-0.2 - 0.015 * k, 0.6 - 0.07 * k);
      auto at = [&](double t) { return (1 - t) * (1 - t) * base + 2 * t * (1 - t) * control + t * t * tip; };
      Poly upper, lower;
      for (int i = 0; i <= 30; ++i) {
        double t = i / 30.0;
        P d = at(std::min(1.0, t + 0.01)) - at(std::max(0.0, t - 0.01));
        P n(-d.y, d.x);
        n *= (0.009 * (1 - 0.45 * t)) / std::hypot(n.x, n.y);
        upper.push_back(at(t) + n);
        lower.insert(lower.begin(), at(t) - n);
      }
      Poly strip = upper;
      strip.insert(strip.end(), lower.begin(), lower.end());
      h.body(strip, plume, 225);
      for (int i = 4; i < 30; i += 4) h.holeDisc(at(i / 30.0), 0.0024);
    }
    // Hair under the helmet, a hollow face, and a beard falling from the chin.
    h.paint({{-0.09, 0.24}, {0.005, 0.24}, {0.005, 0.37}, {-0.09, 0.37}}, black, 240);
    hollowFace(h, {0.025, 0.232}, skin);
    h.body({{0.03, 0.262}, {0.062, 0.266}, {0.06, 0.24}, {0.05, 0.2}, {0.036, 0.17}, {0.03, 0.2}, {0.02, 0.25}}, black,
           240);
    h.panel({{0.034, 0.25}, {0.05, 0.25}, {0.046, 0.215}, {0.038, 0.2}}, [](Hide& m) {
      m.keep({{0.042, 0.26}, {0.04, 0.19}});
    });
    // Helmet: red and gold, a carved rosette on its crown, a spike in front.
    h.paint({{-0.1, 0.37}, {0.1, 0.37}, {0.1, 0.48}, {-0.1, 0.48}}, red, 235);
    h.paintLine({{-0.075, 0.382}, {0.088, 0.382}}, 0.009, armour, 235);
    h.panel(Hide::ellipse({0.005, 0.42}, 0.032, 0.027), rosette({0.005, 0.42}, 0.027, 6));
    // Breastplate of fish scales, a tiger-faced belt, shoulder guards.
    h.panel({{-0.07, 0.06}, {0.08, 0.06}, {0.085, 0.15}, {0.072, 0.195}, {0.03, 0.205}, {-0.07, 0.19}}, scales(0.026));
    h.paint({{-0.09, 0.015}, {0.1, 0.015}, {0.1, 0.055}, {-0.09, 0.055}}, red, 220);
    h.body(Hide::circle({0.085, 0.035}, 0.026), armour, 230);
    h.panel(Hide::circle({0.085, 0.035}, 0.019), [](Hide& m) {
      m.keepDisc({0.078, 0.042}, 0.004);
      m.keepDisc({0.094, 0.042}, 0.004);
      m.keep({{0.075, 0.025}, {0.085, 0.03}, {0.095, 0.025}});
    });
    h.paint(Hide::ellipse({-0.05, 0.19}, 0.04, 0.025, -0.3), green, 225);
    (void)armourDark;
  }, {-0.23, 0.0}, {0.1, 0.69}};
  s.joints = {
      {1, 0, "pelvis", {0, 0}, -25, 25, 0, 4, skirt},
      {2, 1, "torso", {0.0, 0.085}, -20, 30, 0, 5, torso},
      {3, 2, "near_upper_arm", {0.01, 0.2}, -80, 80, 0, 6, sleevePart("near_pauldron", armour, red, 1.0, 1.25, scales(0.024))},
      {4, 3, "near_forearm", {0.0, -0.17}, -10, 110, 0, 6, cuffPart("near_vambrace", armour, red, skin, 1.05, 1.15)},
      {5, 2, "far_upper_arm", {-0.01, 0.2}, -80, 80, 0, 2, sleevePart("far_pauldron", armourDark, red, 1.0, 1.25, scales(0.024))},
      {6, 5, "far_forearm", {0.0, -0.17}, -10, 110, 0, 2, cuffPart("far_vambrace", armourDark, red, skin, 1.05, 1.15)},
      {7, 1, "near_thigh", {0.012, 0.0}, -65, 75, 0.08, 3, thighPart("near_trouser", green, 1.05)},
      {8, 7, "near_shin", {0.0, -0.16}, -115, 5, 0.095, 3, shinPart("near_boot", green, boot, sole, 1.06, 0.06)},
      {9, 1, "far_thigh", {-0.012, 0.0}, -65, 75, 0.08, 1, thighPart("far_trouser", bgr(50, 100, 65), 1.05)},
      {10, 9, "far_shin", {0.0, -0.16}, -115, 5, 0.095, 1, shinPart("far_boot", bgr(50, 100, 65), boot, sole, 1.06, 0.06)},
  };
  s.rods = "rods:\n  - {joint: 2, at: [0.0, 0.23]}\n  - {joint: 4, at: [0.0, -0.21]}\n  - {joint: 6, at: [0.0, -0.21]}\n";
  s.contact = "contact: {friction: 0.4}\n";
  // A straight sword (剑) in his near hand, its blade rising in front of him.
  PartSpec sword{"sword", [=](Hide& h) {
    const Bgr steel = bgr(175, 190, 205), gold = armour;
    h.body({{-0.0125, 0.045}, {0.0125, 0.045}, {0.0115, 0.33}, {0.0, 0.36}, {-0.0115, 0.33}}, steel, 200);
    h.body({{-0.034, 0.03}, {0.034, 0.03}, {0.03, 0.048}, {-0.03, 0.048}}, gold, 235);  // the guard
    h.body({{-0.008, -0.045}, {0.008, -0.045}, {0.008, 0.032}, {-0.008, 0.032}}, red, 235);  // the grip
    h.body(Hide::circle({0, -0.05}, 0.012), gold, 235);  // the pommel
    h.hole({{-0.0025, 0.085}, {0.0025, 0.085}, {0.0025, 0.29}, {0.0, 0.3}, {-0.0025, 0.29}});  // the fuller, carved through
    h.panel(Hide::circle({0, -0.05}, 0.0075), [](Hide&) {});
  }, {-0.036, -0.064}, {0.036, 0.362}};
  s.props = {{"sword", "a straight sword held in the near hand", 4, {0.012, -0.2}, -35, 0, 0, 0, 0, 7, sword}};
  // A red tassel (缨) from the back of his helmet.
  PartSpec tassel{"helmet_tassel", [=](Hide& h) {
    h.body({{-0.003, 0.004}, {0.003, 0.004}, {0.003, -0.03}, {-0.003, -0.03}}, red, 230);  // the cord
    h.body(Hide::circle({0, -0.036}, 0.011), armour, 235);                               // the knot
    h.body({{-0.009, -0.044}, {0.009, -0.044}, {0.022, -0.13}, {-0.022, -0.13}}, red, 220);
    h.panel({{-0.008, -0.056}, {0.008, -0.056}, {0.015, -0.12}, {-0.015, -0.12}}, [](Hide& m) {
      for (double x : {-0.0125, 0.0, 0.0125}) m.keep({{x * 0.5, -0.05}, {x, -0.13}});
    });
  }, {-0.024, -0.132}, {0.024, 0.006}};
  s.dangling = {{"helmet_tassel", "a red tassel hanging from the back of his helmet", 2, {-0.085, 0.40}, 0, -70, 70,
                 0.07, 1.5, 4, tassel}};
  return s;
}

std::string number(double v) {
  std::ostringstream s;
  s << std::round(v * 10000) / 10000;
  return s.str();
}

// Draws every part of `spec` into dir/parts/ and writes dir/puppet.yaml.
int writePuppet(const PuppetSpec& spec, const std::string& dir) {
  std::filesystem::create_directories(dir + "/parts");
  std::ostringstream yaml;
  yaml << spec.header
       << "# Each part is one RGBA image (docs/puppet-format.md): colour = the hide's dye, alpha = how much\n"
          "# light it stops (0 = carved through). Drawn by tools/make_puppet_images.cpp, which also writes\n"
          "# this file: `build/make_puppet_images puppets " << spec.name << "`.\n"
       << "name: " << spec.name << "\njoints:\n";
  for (const JointSpec& j : spec.joints) {
    Hide hide(j.part.lo, j.part.hi);
    j.part.draw(hide);
    std::string file = "parts/" + j.part.name + ".png";
    hide.write(dir + "/" + file);
    P pivot = hide.pivotPx();
    std::printf("%s/%s: carved %.1f %%\n", dir.c_str(), file.c_str(), 100 * hide.carvedShare());
    yaml << "  - id: " << j.id << "\n    name: " << j.name << "\n    parent: "
         << (j.parent ? std::to_string(j.parent) : "none") << "\n";
    if (j.id != 1) yaml << "    pivot: [" << number(j.pivot.x) << ", " << number(j.pivot.y) << "]\n";
    yaml << "    limits: [" << j.minDeg << ", " << j.maxDeg << "]\n";
    if (j.pendulumLength > 0) yaml << "    pendulum: {length: " << number(j.pendulumLength) << ", damping: 2.0}\n";
    // Limbs keep their joint's name as the part's name (motion.json and the tests name them so).
    yaml << "    part:\n";
    if (j.id <= 2) yaml << "      name: " << j.part.name << "\n";
    yaml << "      image: " << file
         << "\n      pixels_per_metre: " << kPixelsPerMetre << "\n      pivot_px: [" << number(pivot.x) << ", "
         << number(pivot.y) << "]\n      draw_order: " << j.drawOrder << "\n";
  }
  yaml << "# Where the puppeteer's rods hold the puppet.\n" << spec.rods << spec.contact;
  auto writeExtras = [&](const char* key, const char* comment, const std::vector<ExtraSpec>& extras) {
    if (extras.empty()) return;
    yaml << comment << key << ":\n";
    for (const ExtraSpec& e : extras) {
      Hide hide(e.part.lo, e.part.hi);
      e.part.draw(hide);
      std::string file = "parts/" + e.part.name + ".png";
      hide.write(dir + "/" + file);
      P pivot = hide.pivotPx();
      std::printf("%s/%s: carved %.1f %%\n", dir.c_str(), file.c_str(), 100 * hide.carvedShare());
      yaml << "  - name: " << e.name << "    # " << e.comment << "\n    joint: " << e.joint << "\n    at: ["
           << number(e.at.x) << ", " << number(e.at.y) << "]\n";
      if (e.length > 0)
        yaml << "    limits: [" << e.minDeg << ", " << e.maxDeg << "]\n    pendulum: {length: " << number(e.length)
             << ", damping: " << number(e.damping) << "}\n";
      else
        yaml << "    angle: " << e.angleDeg << "\n";
      yaml << "    part:\n      image: " << file << "\n      pixels_per_metre: " << kPixelsPerMetre
           << "\n      pivot_px: [" << number(pivot.x) << ", " << number(pivot.y) << "]\n      draw_order: "
           << e.drawOrder << "\n";
    }
  };
  writeExtras("props", "# Props: rigid parts fixed to a joint's part (they collide as that part does).\n", spec.props);
  writeExtras("dangling", "# Dangling parts: they swing as damped pendulums from the point they hang from.\n",
              spec.dangling);
  std::ofstream(dir + "/puppet.yaml") << yaml.str();
  return 0;
}

// --- Scenery: carved images for scenes/scenery/ (world metres, bottom-left at `position`) -----

// Draws one scenery image over [lo, hi] (world m) and prints its scene-file object.
void writeScenery(const std::string& dir, const std::string& name, const std::string& layer, P lo, P hi,
                  const std::function<void(Hide&)>& draw, P placedBy = {0, 0}) {
  Hide hide(lo, hi);
  draw(hide);
  hide.write(dir + "/" + name + ".png");
  P corner = lo - P(kMargin, kMargin) + placedBy;
  std::printf("  - {name: %s, layer: %s, image: scenery/%s.png, pixels_per_metre: %g, position: [%s, %s]}"
              "  # carved %.0f %%\n", name.c_str(), layer.c_str(), name.c_str(), kPixelsPerMetre,
              number(corner.x).c_str(), number(corner.y).c_str(), 100 * hide.carvedShare());
}

// The bridge scene's scenery: the railing along the deck (on a layer of its own at depth 0, so
// it is sharp but no obstacle), a willow with carved leaves and a pavilion with lattice windows
// (on the trees layer, 0.2 m behind the screen: coarser lines, since its penumbra blurs them).
void bridgeScenery(const std::string& dir) {
  std::filesystem::create_directories(dir);
  const Bgr wood = bgr(120, 70, 35), leaf = bgr(70, 120, 50), trunk = bgr(70, 50, 30), roof = bgr(60, 45, 40),
            red = bgr(160, 50, 35);
  kPixelsPerMetre = 500;
  kLine = 0.007, kRim = 0.007;
  // The deck's top, as in bridge.yaml's polygon.
  const Poly deck = {{0.85, 0.25}, {1.1, 0.34}, {1.35, 0.41}, {1.6, 0.44}, {1.85, 0.41}, {2.1, 0.34}, {2.35, 0.25}};
  auto deckAt = [&](double x) {
    for (size_t i = 0; i + 1 < deck.size(); ++i)
      if (x <= deck[i + 1].x) return deck[i].y + (x - deck[i].x) / (deck[i + 1].x - deck[i].x) * (deck[i + 1].y - deck[i].y);
    return deck.back().y;
  };
  writeScenery(dir, "railing", "rail", {0.86, 0.25}, {2.34, 0.56}, [&](Hide& h) {
    const double railHeight = 0.1, bottom = -0.006;  // the foot of the railing sits into the deck
    Poly top, bottomLine;
    for (double x = 0.87; x <= 2.331; x += 0.02) {
      top.push_back({x, deckAt(x) + railHeight});
      bottomLine.push_back({x, deckAt(x) + bottom});
    }
    Poly band = top;
    band.insert(band.end(), bottomLine.rbegin(), bottomLine.rend());
    h.body(band, wood, 225);
    // Posts with round knobs; between them lattice panels, carved through.
    for (double x = 0.88; x <= 2.33; x += 0.1625) {
      double y = deckAt(x);
      h.body({{x - 0.011, y + bottom}, {x + 0.011, y + bottom}, {x + 0.011, y + railHeight + 0.02},
              {x - 0.011, y + railHeight + 0.02}}, red, 235);
      h.body(Hide::circle({x, y + railHeight + 0.03}, 0.014), red, 235);
      double x1 = std::min(x + 0.1625, 2.33);
      if (x1 - x < 0.05) continue;
      h.panel({{x + 0.018, deckAt(x + 0.018) + bottom + 0.012}, {x1 - 0.018, deckAt(x1 - 0.018) + bottom + 0.012},
               {x1 - 0.018, deckAt(x1 - 0.018) + railHeight - 0.014}, {x + 0.018, deckAt(x + 0.018) + railHeight - 0.014}},
              lattice(0.032, 45));
    }
  });
  kPixelsPerMetre = 300;
  kLine = 0.014, kRim = 0.014;
  writeScenery(dir, "willow", "trees", {2.3, 0.25}, {2.95, 1.32}, [&](Hide& h) {
    h.body({{2.55, 0.25}, {2.63, 0.25}, {2.62, 0.6}, {2.64, 0.9}, {2.6, 0.95}, {2.57, 0.88}, {2.575, 0.6}}, trunk, 235);
    h.panel({{2.565, 0.32}, {2.615, 0.32}, {2.61, 0.55}, {2.57, 0.55}}, [](Hide&) {});  // a knot hole
    // Drooping branches: from the crown they arch out and fall, leaves along them.
    for (int b = 0; b < 9; ++b) {
      double side = b % 2 ? 1 : -1, reach = 0.08 + 0.03 * (b % 4), start = 0.96 + 0.035 * (b / 2);
      P root(2.6, start);
      Poly branch;
      for (int i = 0; i <= 24; ++i) {
        double t = i / 24.0;
        branch.push_back(root + P(side * reach * std::sin(kPi * 0.6 * t) + side * 0.12 * t,
                                  0.14 * std::sin(kPi * t * 0.5) - (0.5 + 0.05 * (b % 3)) * t * t));
      }
      Poly strand;
      for (size_t i = 0; i < branch.size(); ++i) strand.push_back(branch[i]);
      for (size_t i = 0; i + 1 < strand.size(); ++i) {
        Poly seg{strand[i], strand[i + 1]};
        P d = strand[i + 1] - strand[i], n(-d.y, d.x);
        double len = std::hypot(n.x, n.y);
        n *= 0.006 / len;
        h.body({strand[i] + n, strand[i + 1] + n, strand[i + 1] - n, strand[i] - n}, leaf, 215);
        if (i % 2 == 0 && i > 3) {
          for (double s2 : {-1.0, 1.0}) {
            P c = strand[i] + s2 * 5.0 * n;
            double turn = std::atan2(d.y, d.x) + s2 * 0.7;
            Poly leafShape = Hide::ellipse(c, 0.03, 0.011, turn, 20);
            h.body(leafShape, leaf, 215);
            h.hole(Hide::ellipse(c, 0.016, 0.0035, turn, 16));  // the carved midrib
          }
        }
      }
    }
  });
  writeScenery(dir, "pavilion", "trees", {0.08, 0.25}, {0.78, 1.02}, [&](Hide& h) {
    // Platform, two columns, a lattice window between them, a roof with upturned eaves.
    h.body({{0.12, 0.25}, {0.74, 0.25}, {0.72, 0.32}, {0.14, 0.32}}, wood, 230);
    h.body({{0.17, 0.32}, {0.21, 0.32}, {0.21, 0.74}, {0.17, 0.74}}, red, 235);
    h.body({{0.65, 0.32}, {0.69, 0.32}, {0.69, 0.74}, {0.65, 0.74}}, red, 235);
    h.body({{0.2, 0.44}, {0.66, 0.44}, {0.66, 0.72}, {0.2, 0.72}}, wood, 225);
    h.panel({{0.225, 0.465}, {0.42, 0.465}, {0.42, 0.7}, {0.225, 0.7}}, lattice(0.05, 45));
    h.panel({{0.44, 0.465}, {0.635, 0.465}, {0.635, 0.7}, {0.44, 0.7}}, coins(0.06));
    h.body({{0.1, 0.72}, {0.76, 0.72}, {0.78, 0.78}, {0.73, 0.76}, {0.6, 0.86}, {0.43, 0.94}, {0.26, 0.86},
            {0.13, 0.76}, {0.08, 0.78}}, roof, 240);
    h.body(Hide::circle({0.43, 0.955}, 0.025), red, 235);
    h.panel({{0.2, 0.75}, {0.66, 0.75}, {0.58, 0.83}, {0.43, 0.9}, {0.28, 0.83}}, [](Hide& m) {
      for (double x = 0.16; x <= 0.72; x += 0.045) m.keep({{x, 0.72}, {0.43 + 0.4 * (x - 0.43), 0.95}});
    });
    beadRow(h, {0.16, 0.285}, {0.7, 0.285}, 0.012);
  }, {0.3, 0});  // drawn at x 0.08-0.78, placed 0.3 m to the right (clear of the screen's edge)
  kPixelsPerMetre = 1200;
  kLine = 0.0065, kRim = 0.0065;
}

// Brickwork (砖纹): courses of height `course`, joints every `brick`, every other course offset.
std::function<void(Hide&)> bricks(double brick, double course) {
  return [=](Hide& h) {
    int row = 0;
    for (double y = h.lo().y; y < h.hi().y; y += course, ++row) {
      h.keep({{h.lo().x, y}, {h.hi().x, y}});
      for (double x = h.lo().x + (row % 2) * brick / 2; x < h.hi().x; x += brick) h.keep({{x, y}, {x, y + course}});
    }
  };
}

// Rising flames: tongues of hide, waving, between carved gaps.
std::function<void(Hide&)> flames(double pitch) {
  return [=](Hide& h) {
    for (double x = h.lo().x; x < h.hi().x; x += pitch) {
      Poly tongue;
      for (int i = 0; i <= 16; ++i) {
        double t = i / 16.0;
        tongue.push_back({x + 0.3 * pitch * std::sin(kPi * 2 * t + x * 40), h.lo().y + t * (h.hi().y - h.lo().y)});
      }
      h.keep(tongue);
    }
  };
}

// The lowest and highest corner of polygons.
void boundsOfPolys(const std::vector<Poly>& polys, P& lo, P& hi) {
  lo = hi = polys.front().front();
  for (const Poly& poly : polys)
    for (const P& p : poly) lo = P(std::min(lo.x, p.x), std::min(lo.y, p.y)), hi = P(std::max(hi.x, p.x), std::max(hi.y, p.y));
}

// A carved piece of scenery whose silhouette is exactly `polys` (world m): each one hide dyed
// `dye`, carved through inside its rim with `motif`, then `extra` drawn over it.
void carvedScenery(const std::string& dir, const std::string& name, const std::string& layer,
                   const std::vector<Poly>& polys, Bgr dye, int opacity, const std::function<void(Hide&)>& motif,
                   const std::function<void(Hide&)>& extra = {}) {
  P lo, hi;
  boundsOfPolys(polys, lo, hi);
  writeScenery(dir, name, layer, lo, hi, [&](Hide& h) {
    for (const Poly& poly : polys) h.body(poly, dye, opacity);
    for (const Poly& poly : polys) h.panel(poly, motif);
    if (extra) extra(h);
  });
}

// Line widths and resolution for a layer at `depth` behind the screen: its penumbra blurs fine
// lines away, so deeper scenery is carved coarser (and drawn at fewer pixels per metre).
void carveFor(double depth) {
  if (depth <= 0) kPixelsPerMetre = 500, kLine = 0.018, kRim = 0.014;  // bold: ground and blocks are big
  else if (depth < 0.35) kPixelsPerMetre = 300, kLine = 0.014, kRim = 0.014;
  else kPixelsPerMetre = 200, kLine = 0.022, kRim = 0.022;
}

// The carved scenery of the other shipped scenes (issue 14, item 5). A stage-layer obstacle
// keeps its polygon in the scene file as its collision outline (drawn with opacity 0); its look
// is the image below, whose silhouette is that polygon, on a depth-0 layer of its own.
void otherScenery(const std::string& dir) {
  const Bgr earth = bgr(110, 70, 35), stone = bgr(85, 80, 72), iron = bgr(62, 62, 70), hill = bgr(115, 90, 65),
            brick = bgr(120, 85, 55), fire = bgr(235, 120, 30), moon = bgr(225, 210, 150), step = bgr(120, 85, 45),
            red = bgr(160, 50, 35), reed = bgr(80, 105, 40);
  // Far hills (there-and-back, stairs): ridges of scales, soft behind the penumbra.
  carveFor(0.45);
  const Poly hills = {{0.0, 0.2}, {0.6, 0.7}, {1.2, 0.5}, {1.9, 0.9}, {2.5, 0.6}, {3.2, 0.8}, {3.2, 0.2}};
  carvedScenery(dir, "far_hills", "hills", {hills}, hill, 150, scales(0.11));
  const Poly bridgeHills = {{0.0, 0.2}, {0.5, 0.75}, {0.9, 0.55}, {1.5, 0.95}, {2.1, 0.6}, {2.6, 0.85}, {3.2, 0.5},
                            {3.2, 0.2}};
  carvedScenery(dir, "bridge_hills", "hills", {bridgeHills}, hill, 150, scales(0.11));
  // The moon (terrain): a disc with a band of carved clouds across it.
  carvedScenery(dir, "moon", "sky", {Hide::circle({2.64, 1.58}, 0.1)}, moon, 130, scrolls(0.06));
  // The kitchen (boiler): a brick stove wall and its fire.
  carveFor(0.3);
  carvedScenery(dir, "stove_wall", "kitchen", {{{0.6, 0.2}, {2.0, 0.2}, {2.0, 1.0}, {1.8, 1.3}, {0.8, 1.3}, {0.6, 1.0}}},
                brick, 130, bricks(0.16, 0.08));
  carvedScenery(dir, "fire", "kitchen",
                {{{1.0, 0.2}, {1.5, 0.2}, {1.4, 0.35}, {1.3, 0.28}, {1.25, 0.4}, {1.18, 0.28}, {1.1, 0.36}}}, fire, 180,
                flames(0.05));
  // Reeds by the bridge's water: stems with long leaves.
  writeScenery(dir, "reeds", "trees", {1.05, 0.1}, {2.05, 0.5}, [&](Hide& h) {
    for (double x0 : {1.16, 1.95}) {
      const double lean = x0 < 1.5 ? 0.03 : -0.03;
      h.body({{x0 - 0.01, 0.1}, {x0 + 0.01, 0.1}, {x0 + lean + 0.008, 0.44}, {x0 + lean - 0.008, 0.44}}, reed, 200);
      h.body(Hide::ellipse({x0 + lean, 0.46}, 0.012, 0.035), bgr(120, 80, 40), 220);  // the reed's head
      for (int k = 0; k < 4; ++k) {
        const double y = 0.14 + 0.07 * k, side = k % 2 ? 1 : -1;
        const P c(x0 + side * 0.045 + lean * (y - 0.1) / 0.34, y + 0.04);
        Poly leaf = Hide::ellipse(c, 0.055, 0.011, side * 0.9, 24);
        h.body(leaf, reed, 200);
        h.hole(Hide::ellipse(c, 0.03, 0.0035, side * 0.9, 16));  // the carved midrib
      }
    }
  });
  // The stage's obstacles, drawn to their collision polygons.
  carveFor(0.0);
  auto groundBand = [&](Hide& h, const Poly& top) {  // a red border just under the walking line
    Poly band = top;
    for (auto it = top.rbegin(); it != top.rend(); ++it) band.push_back(*it + P(0, -0.03));
    h.paint(band, red, 220);
  };
  carvedScenery(dir, "ground", "decor", {{{0.0, 0.0}, {3.2, 0.0}, {3.2, 0.2}, {0.0, 0.2}}}, earth, 230,
                scrolls(0.1), [&](Hide& h) { groundBand(h, {{0.0, 0.2}, {3.2, 0.2}}); });
  carvedScenery(dir, "boiler_ground", "decor", {{{0.0, 0.0}, {3.2, 0.0}, {3.2, 0.22}, {0.0, 0.22}}}, earth, 230,
                scrolls(0.1), [&](Hide& h) { groundBand(h, {{0.0, 0.22}, {3.2, 0.22}}); });
  const Poly boiler = {{1.02, 0.22}, {1.48, 0.22}, {1.48, 0.72}, {1.51, 0.76}, {1.41, 0.76}, {1.41, 0.3},
                       {1.09, 0.3},  {1.09, 0.76}, {0.99, 0.76}, {1.02, 0.72}};
  kLine = 0.009, kRim = 0.009;  // the boiler's walls and the rocks are narrow: finer carving
  writeScenery(dir, "boiler", "decor", {0.99, 0.22}, {1.51, 0.76}, [&](Hide& h) {
    h.body(boiler, iron, 240);
    // Riveted bands, coin-carved walls, a lattice in the floor.
    for (double x : {1.055, 1.445}) {
      h.panel({{x - 0.021, 0.32}, {x + 0.021, 0.32}, {x + 0.021, 0.69}, {x - 0.021, 0.69}}, coins(0.035));
      for (double y = 0.34; y < 0.7; y += 0.06) h.holeDisc({x, y}, 0.0035);
    }
    h.panel({{1.1, 0.235}, {1.4, 0.235}, {1.4, 0.288}, {1.1, 0.288}}, lattice(0.03, 45));
    h.paint({{0.99, 0.72}, {1.09, 0.72}, {1.09, 0.76}, {0.99, 0.76}}, bgr(150, 110, 50), 240);  // brass rims
    h.paint({{1.41, 0.72}, {1.51, 0.72}, {1.51, 0.76}, {1.41, 0.76}}, bgr(150, 110, 50), 240);
  });
  carveFor(0.0);
  const Poly terrainGround = {{0.0, 0.0}, {3.2, 0.0}, {3.2, 0.38}, {2.0, 0.38}, {2.0, 0.27}, {1.7, 0.26}, {1.4, 0.23},
                              {1.1, 0.24}, {0.8, 0.21}, {0.5, 0.22}, {0.2, 0.2}, {0.0, 0.21}};
  carvedScenery(dir, "terrain_ground", "decor", {terrainGround}, earth, 230, lattice(0.06, 60), [&](Hide& h) {
    groundBand(h, {{0.0, 0.21}, {0.2, 0.2}, {0.5, 0.22}, {0.8, 0.21}, {1.1, 0.24}, {1.4, 0.23}, {1.7, 0.26},
                   {2.0, 0.27}, {2.0, 0.38}, {3.2, 0.38}});
  });
  kLine = 0.009, kRim = 0.009;
  carvedScenery(dir, "rocks", "decor",
                {{{0.95, 0.23}, {1.0, 0.28}, {1.07, 0.3}, {1.13, 0.27}, {1.16, 0.235}},
                 {{1.55, 0.24}, {1.6, 0.3}, {1.68, 0.31}, {1.72, 0.26}}},
                stone, 235, lattice(0.03, 60));
  carveFor(0.0);
  const Poly stairs = {{0.0, 0.0}, {3.2, 0.0}, {3.2, 0.2}, {2.5, 0.2}, {2.5, 0.25}, {2.3, 0.25}, {2.3, 0.3},
                       {2.1, 0.3}, {2.1, 0.35}, {1.9, 0.35}, {1.9, 0.4}, {1.4, 0.4}, {1.4, 0.35}, {1.2, 0.35},
                       {1.2, 0.3}, {1.0, 0.3},  {1.0, 0.25}, {0.8, 0.25}, {0.8, 0.2}, {0.0, 0.2}};
  carvedScenery(dir, "stairs", "decor", {stairs}, step, 230, bricks(0.1, 0.05));
  carvedScenery(dir, "bridge_ground", "decor",
                {{{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.25}, {0.0, 0.25}}, {{2.2, 0.0}, {3.2, 0.0}, {3.2, 0.25}, {2.2, 0.25}}},
                earth, 230, scrolls(0.1), [&](Hide& h) {
                  groundBand(h, {{0.0, 0.25}, {1.0, 0.25}});
                  groundBand(h, {{2.2, 0.25}, {3.2, 0.25}});
                });
  kPixelsPerMetre = 1200;
  kLine = 0.0065, kRim = 0.0065;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--scenery") {
    bridgeScenery(argv[2]);
    otherScenery(argv[2]);
    return 0;
  }
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: make_puppet_images PUPPETS_DIR [scholar|lady|general] | --scenery DIR\n");
    return 2;
  }
  std::string root = argv[1], only = argc == 3 ? argv[2] : "";
  std::map<std::string, std::function<PuppetSpec()>> puppets = {
      {"scholar", scholar}, {"lady", lady}, {"general", general}};
  if (!only.empty() && !puppets.count(only)) {
    std::fprintf(stderr, "make_puppet_images: no puppet '%s'\n", only.c_str());
    return 2;
  }
  for (auto& [name, make] : puppets)
    if (only.empty() || only == name) writePuppet(make(), root + "/" + name);
  return 0;
}
