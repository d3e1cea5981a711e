// The shared model: the normalised intermediate representation the parse stage writes
// (scene.json) and every later stage reads. Units: metres, radians, seconds.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "pipeline/status.h"

namespace sp {

using Polygon = std::vector<Eigen::Vector2d>;

// Degrees of freedom of a puppet: pelvis x, y, theta, then joints 2..10.
inline constexpr int kDof = 12;
inline constexpr int kJointCount = 10;
using Configuration = std::array<double, kDof>;

// Index in a Configuration of a joint's angle (joint 1's angle is the pelvis theta).
constexpr int configIndexOfJoint(int jointId) { return jointId == 1 ? 2 : jointId + 1; }
// Name of a configuration entry as written in scene files: x, y, theta, j2 ... j10.
std::string configEntryName(int index);

// Simple pendulum parameters of a leg segment (joints 7-10).
struct Pendulum {
  double length = 0;   // m, pivot to centre of mass
  double damping = 0;  // 1/s
};

// How a foot holds the ground (issue 13): the parameters of the legs stage's contact model.
struct FootContact {
  double friction = 0.35;   // static friction coefficient: a planted foot holds while its leg leans at most atan(friction)
  double minSwing = 0.2;   // s: a lifted foot swings at least this long before it may land again
  double landing = 0.12;   // s: how long a landing foot takes to settle onto the surface (soft contact)
};

// The visible and colliding body attached to a joint.
struct Part {
  std::string name;
  Polygon outline;           // collision outline in the joint's frame, m (concave allowed)
  std::string mesh;          // render mesh file (OBJ/glTF with UVs)
  std::string meshHash;      // SHA-256 of the mesh file
  std::string texture;       // RGBA texture file
  std::string textureHash;   // SHA-256 of the texture file
  int drawOrder = 0;         // higher draws in front
  bool fromImage = false;    // given as one RGBA image: texture is that image, outline traced from it
  Eigen::Vector2d imageMin{0, 0}, imageMax{0, 0};  // m, joint frame: the rectangle the image covers (its render mesh)
};

// A revolute joint (joint 1 is the pelvis and also has x, y).
struct Joint {
  int id = 0;
  std::string name;
  int parent = 0;                     // 0 for the pelvis
  Eigen::Vector2d pivot{0, 0};        // in the parent's frame, m
  double minAngle = 0, maxAngle = 0;  // rad
  double rest = 0;                    // rad, used where a first key frame leaves it out
  std::optional<Pendulum> pendulum;   // joints 7-10
  Part part;
};

// A part beyond the ten joints (issue 14): a prop fixed to a joint's part (a fan in the hand, a
// sword), or a dangling part hanging from it that swings as a damped pendulum (a tassel, a plume).
struct ExtraPart {
  int joint = 0;                      // the joint whose frame carries it (1-10)
  Eigen::Vector2d at{0, 0};           // its pivot in that joint's frame, m
  double angle = 0;                   // rad: a prop's fixed angle in the joint's frame; a dangling part's rest angle
  double minAngle = 0, maxAngle = 0;  // rad, dangling only: its angle's limits in the joint's frame
  Pendulum pendulum;                  // dangling only: pivot to centre of mass, damping
  Part part;                          // outline, image and draw order in its own frame (origin at `at`)
};

// A control rod: where the puppeteer's stick meets the puppet.
struct Rod {
  int joint = 0;
  Eigen::Vector2d attach{0, 0};  // in the joint's frame, m
};

struct Puppet {
  std::string name;
  std::string file;
  std::vector<Joint> joints;  // sorted by id, ids 1..10
  std::vector<Rod> rods;
  FootContact contact;
  std::vector<ExtraPart> props;     // rigid parts fixed to a joint's part
  std::vector<ExtraPart> dangling;  // parts that swing from a joint's part (the legs stage moves them)

  const Joint& joint(int id) const { return joints.at(static_cast<size_t>(id - 1)); }
};

struct Screen {
  Eigen::Vector2d size{0, 0};  // world width, height, m; origin bottom-left, y up
  int width = 0, height = 0;   // output resolution, px
  double fps = 0;
};

struct Lantern {
  Eigen::Vector2d position{0, 0};  // projection on the screen, m
  double distance = 0;             // behind the screen, m
  double size = 0;                 // flame diameter, m
  Eigen::Vector3d colour{1, 1, 1}; // linear RGB 0..1
  double flicker = 0;              // relative brightness variation 0..1
};

struct Layer {
  std::string name;
  double depth = 0;  // distance from the screen towards the lantern, m
};

struct SceneObject {
  std::string name;
  std::string layer;
  std::vector<Polygon> outlines;  // world space, m (from `polygon` or from the mesh)
  std::string mesh;               // optional mesh file the outlines came from
  std::string meshHash;
  std::string texture;            // optional texture file
  std::string textureHash;
  Eigen::Vector3d colour{0.3, 0.2, 0.1};
  double opacity = 1;
  int drawOrder = 0;
  bool fromImage = false;    // given as one RGBA image (the texture): outlines traced from it
  Eigen::Vector2d imageMin{0, 0}, imageMax{0, 0};  // world m: the rectangle the image covers
};

// A key frame: a time and a possibly partial configuration (missing entries are free).
struct KeyFrame {
  double time = 0;
  std::array<std::optional<double>, kDof> q;
  std::string facing;  // "auto" | "left" | "right", or empty: the actor's (see motion/facing.h)
  std::string stance;  // "ground" | "free", or empty: the actor's (from this key frame to the next)
  std::string where;  // "file:line:col" of the key frame; kept out of scene.json (see sourcemap)
};

// A group of joints that swings together (one arm).
struct SwingGroup {
  std::string name;
  std::vector<int> joints;                            // first one is the shoulder
  std::vector<std::pair<double, double>> limits;      // per joint, rad
  bool startForward = true;
};

// The motion pattern (paper section 4.2): arms swing between limits at a pace.
struct MotionPattern {
  bool enabled = true;
  double stride = 0;  // pelvis travel per full swing cycle, m
  std::vector<SwingGroup> groups;
};

struct Actor {
  std::string name;
  std::string layer;
  int drawOrder = 0;
  std::string facing = "auto";  // auto (the way it travels) | left | right: key frames that name none
  std::string stance = "ground";  // ground (the legs stage stands it on the surface) | free: key frames that name none
  Puppet puppet;
  std::vector<KeyFrame> keyframes;
  std::optional<MotionPattern> pattern;  // the actor's own swing pattern; none: the scene's
  std::vector<std::string> avoid;        // actors this one must never touch (planned before it)
  std::string where;                     // "file:line:col" of the actor; kept out of scene.json
  std::vector<std::string> avoidWhere;   // where each `avoid` entry was written (idem)
};

struct PlannerSettings {
  unsigned long long seed = 1;
  double step = 0.05;       // EXTEND step in configuration-space distance
  long iterations = 20000;  // budget per phase
  int restarts = 4;         // attempts the budget is split over
};

struct TimingSettings {
  std::string easing = "walk";  // walk | ease | linear
};

struct RenderSettings {
  bool rods = true;
  double weave = 0.15;       // screen cloth weave strength 0..1
  double vignette = 0.6;     // fall-off towards the edges 0..1
  int pngCompression = 1;    // 0..9
};

struct VideoSettings {
  int quality = 90;          // 1..100
  std::string format = "mp4";  // mp4 | png
  std::string captions = "track";  // track (a subtitle track and a .vtt) | burn (drawn into the frames) | none
};

// One sound clip of the soundtrack, placed on the film's time line.
struct AudioClip {
  std::string file;      // WAV, FLAC, Ogg Vorbis/Opus or MP3
  std::string fileHash;  // SHA-256 of the file
  double start = 0;      // s, where the clip's first sample plays
  double gain = 0;       // dB
  double fadeIn = 0;     // s, linear fade from silence at the clip's start
  double fadeOut = 0;    // s, linear fade to silence at the clip's end
};

// One caption line, shown from `start` until `end`.
struct Caption {
  double start = 0, end = 0;  // s
  std::string text;           // UTF-8
};

struct Scene {
  std::string name;
  std::string file;
  Screen screen;
  Lantern lantern;
  std::vector<Layer> layers;
  std::vector<SceneObject> objects;
  std::vector<Actor> actors;
  MotionPattern pattern;
  PlannerSettings planner;
  TimingSettings timing;
  RenderSettings render;
  VideoSettings video;
  std::vector<AudioClip> audio;     // mixed by the mix stage
  std::vector<Caption> captions;    // in time order, never overlapping

  const Layer* findLayer(const std::string& name) const;
  // The swing pattern `actor` moves by: its own, or the scene's.
  const MotionPattern& patternOf(const Actor& actor) const { return actor.pattern ? *actor.pattern : pattern; }
};

// Canonical JSON text of a scene (stable key order, fixed number format).
std::string sceneToJson(const Scene& scene);
// The same as a JSON value, for stages that key on a part of the scene.
nlohmann::json sceneJsonValue(const Scene& scene);
// scene.json's text without the named top-level sections, for a stage's cache key: a stage
// keys on what it reads, so a change to another stage's settings (video.quality) leaves it be.
// Text that is not a JSON object is returned as it is.
std::string sceneJsonWithout(const std::string& sceneJson, const std::vector<std::string>& sections);
// Reads the JSON that sceneToJson wrote.
StatusOr<Scene> sceneFromJson(const std::string& text);

}  // namespace sp
