#include "stages/render/shadow_renderer.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <opencv2/core.hpp>

#include "pipeline/kinematics.h"
#include "stages/render/gl_program.h"
#include "stages/render/shadow_optics.h"

namespace sp {

namespace {

constexpr int kMaxGroups = 8;              // deeper layer groups the composite can take
constexpr int kMaxBlurPairs = 24;          // merged taps per side in blur.frag
constexpr double kBakedSigma = 2.5;        // px: still deep layers are drawn where their sigma is about this
constexpr double kLiveSigma = 1.5;         // px: the same for layers redrawn every frame
constexpr double kSharpSupersample = 2;    // still scenery on the screen is drawn at 2x and averaged
constexpr int kMaxDownscale = 16;
constexpr double kMinBlurSigma = 0.35;     // px: below this a blur pass changes nothing visible
constexpr double kObjectTextureTile = 0.25;  // m of scenery covered by one repeat of its texture
constexpr double kRodDiameter = 0.004;     // m (bamboo or wire)
constexpr double kRodOpacity = 0.7;
constexpr double kRodDepth = 0.4;          // m behind the puppet where the puppeteer's hand is
constexpr double kRodDrop = 0.45;          // m the rod falls towards the hand
constexpr int kRodSegments = 16;
constexpr double kWeavePitch = 0.0075;     // m between threads of the screen cloth

// An off-screen colour buffer, optionally with a stencil buffer.
struct Target {
  GLuint framebuffer = 0, colour = 0, stencil = 0;
  int width = 0, height = 0;  // px of this buffer
  double scale = 1;           // output px per buffer px (0.5: supersampled 2x)
};

// Pixels [x0, x1) x [y0, y1) of a buffer.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  long area() const { return static_cast<long>(x1 - x0) * (y1 - y0); }
};

// Gaussian weights folded into bilinear pairs, for blur.frag.
struct BlurKernel {
  float centre = 1;
  std::vector<float> offsets, weights;
};

// The layers at one depth behind the screen, drawn into one buffer and blurred once. A group
// without actors never changes: it is drawn once, into the background. A live group (one
// with an actor) is drawn every frame, at a coarser resolution.
struct LayerGroup {
  double depth = 0;
  double sigmaPx = 0;  // penumbra sigma, output px
  bool live = false;
  Target target, scratch;
  BlurKernel kernel;
  bool blurred = false;
  std::vector<int> layers;  // indices into Scene::layers
};

// Something drawn on a layer: a scenery object or an actor, in draw order.
struct DrawItem {
  bool actor = false;
  int index = 0;
  int drawOrder = 0;
};

// A contiguous run of vertices in a buffer.
struct Range {
  GLint first = 0;
  GLsizei count = 0;
  bool convex = false;  // a fan of it covers each pixel once: drawn without the stencil passes
};

// The GL state of one scenery object: its polygons in the shared static buffer.
struct ObjectGeometry {
  std::vector<Range> polygons;
  GLuint texture = 0;
};

// A part of an actor's puppet in draw order.
struct PartDraw {
  enum class Kind { kJoint, kProp, kDangling };
  Kind kind = Kind::kJoint;
  int jointIndex = 0;                 // kJoint: index in Puppet::joints; else in Puppet::props / dangling
  int drawOrder = 0;
  const MeshData* mesh = nullptr;
  GLuint texture = 0;
  bool leather = false;               // from an image: grain, thickness, cut edges
  Eigen::Vector2f span{1, 1};         // m the image covers
  bool rivet = false;                 // a rivet at the pivot (joints 2-10)
  Eigen::Vector2f rivetUv{0, 0};      // the pivot in texture coordinates
};

// The size an image covers, m (never zero: the shader divides by it).
Eigen::Vector2f imageSpan(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return (hi - lo).cwiseMax(1e-6).cast<float>();
}

// What to draw of a layer's items.
enum class Items { kObjects, kActors, kAll };

BlurKernel gaussianKernel(double sigma) {
  BlurKernel k;
  int radius = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  radius = std::min(radius, 2 * kMaxBlurPairs);
  std::vector<double> w(static_cast<size_t>(radius) + 1);
  double sum = 0;
  for (int i = 0; i <= radius; ++i) {
    w[static_cast<size_t>(i)] = std::exp(-0.5 * i * i / (sigma * sigma));
    sum += (i == 0 ? 1 : 2) * w[static_cast<size_t>(i)];
  }
  for (double& v : w) v /= sum;
  k.centre = static_cast<float>(w[0]);
  for (int i = 1; i <= radius; i += 2) {
    double a = w[static_cast<size_t>(i)], b = i + 1 <= radius ? w[static_cast<size_t>(i) + 1] : 0.0;
    k.weights.push_back(static_cast<float>(a + b));
    k.offsets.push_back(static_cast<float>((i * a + (i + 1) * b) / (a + b)));
  }
  return k;
}

}  // namespace

struct ShadowRenderer::Impl {
  const GlApi& gl;
  const Scene& scene;
  const RenderAssets& assets;
  RenderShortcuts shortcuts;
  int width = 0, height = 0;
  Eigen::Vector2d metresPerPixel{1, 1};

  GlProgram layerProgram, blurProgram, lightProgram, rodProgram;
  std::map<int, GlProgram> compositePrograms;  // by number of filter inputs
  std::vector<LayerGroup> groups;  // layers behind the screen, one group per depth, deepest first
  std::vector<int> sharpLayers;    // layers on the screen (depth 0)
  std::vector<std::vector<DrawItem>> layerItems;  // per scene layer, in draw order
  Target background;  // the lit screen with every still thing's shadow, linear
  Target output;      // the frame, sRGB
  GLuint emptyVao = 0;
  GLuint objectVao = 0, objectBuffer = 0;
  GLuint actorVao = 0, actorBuffer = 0;
  GLuint rodVao = 0, rodBuffer = 0;
  std::vector<ObjectGeometry> objects;
  std::vector<std::vector<PartDraw>> actorParts;
  std::deque<MeshData> imageMeshes;  // the quads of parts given as images (stable addresses)
  std::vector<Kinematics> kinematics;
  std::vector<int> facings;  // per actor, the frame being drawn (empty: all facing right)
  std::vector<std::vector<double>> dangling;  // per actor, the frame's dangling-part angles (empty: rest)
  std::map<std::string, GLuint> textures;
  cv::Mat bottomUp;  // read-back scratch

  Impl(const GlApi& g, const Scene& s, const RenderAssets& a) : gl(g), scene(s), assets(a) {}

  ~Impl() {
    for (auto& [path, id] : textures) gl.DeleteTextures(1, &id);
    for (auto& g : groups) {
      freeTarget(g.target);
      freeTarget(g.scratch);
    }
    freeTarget(background);
    freeTarget(output);
    GLuint vaos[] = {emptyVao, objectVao, actorVao, rodVao};
    gl.DeleteVertexArrays(4, vaos);
    GLuint buffers[] = {objectBuffer, actorBuffer, rodBuffer};
    gl.DeleteBuffers(3, buffers);
  }

  void freeTarget(Target& t) {
    if (t.framebuffer) gl.DeleteFramebuffers(1, &t.framebuffer);
    if (t.colour) gl.DeleteTextures(1, &t.colour);
    if (t.stencil) gl.DeleteRenderbuffers(1, &t.stencil);
    t = Target{};
  }

  Status makeTarget(Target& t, int w, int h, double scale, GLenum format, bool withStencil) {
    t.width = w;
    t.height = h;
    t.scale = scale;
    gl.GenTextures(1, &t.colour);
    gl.BindTexture(GL_TEXTURE_2D, t.colour);
    GLenum type = format == GL_RGBA16F ? GL_FLOAT : GL_UNSIGNED_BYTE;
    gl.TexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), w, h, 0, GL_RGBA, type, nullptr);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.GenFramebuffers(1, &t.framebuffer);
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.colour, 0);
    if (withStencil) {
      gl.GenRenderbuffers(1, &t.stencil);
      gl.BindRenderbuffer(GL_RENDERBUFFER, t.stencil);
      gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, w, h);
      gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, t.stencil);
    }
    if (gl.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      return Status::failed("render: an off-screen buffer of " + std::to_string(w) + "x" + std::to_string(h) +
                            " is incomplete");
    return Status::ok();
  }

  // A group's buffer: coarse enough that its sigma is about `targetSigma` buffer px.
  Status makeGroupTargets(LayerGroup& g, double targetSigma) {
    int scale = std::clamp(static_cast<int>(std::floor(g.sigmaPx / targetSigma)), 1, kMaxDownscale);
    int w = (width + scale - 1) / scale, h = (height + scale - 1) / scale;
    SP_RETURN_IF_ERROR(makeTarget(g.target, w, h, scale, GL_RGBA8, true));
    double sigma = g.sigmaPx / scale;
    g.blurred = sigma >= kMinBlurSigma;
    if (g.blurred) {
      g.kernel = gaussianKernel(sigma);
      SP_RETURN_IF_ERROR(makeTarget(g.scratch, w, h, scale, GL_RGBA8, false));
    }
    return Status::ok();
  }

  GLuint uploadTexture(const std::string& path, bool repeat) {
    auto found = textures.find(path);
    if (found != textures.end()) return found->second;
    const TextureImage& image = assets.textures.at(path);
    GLuint id = 0;
    gl.GenTextures(1, &id);
    gl.BindTexture(GL_TEXTURE_2D, id);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, image.width, image.height, 0, GL_RGBA, GL_FLOAT, image.rgba.data());
    gl.GenerateMipmap(GL_TEXTURE_2D);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    GLint wrap = repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
    textures[path] = id;
    return id;
  }

  void setupVertexArray(GLuint& vao, GLuint& buffer, int firstSize, int secondSize) {
    gl.GenVertexArrays(1, &vao);
    gl.BindVertexArray(vao);
    gl.GenBuffers(1, &buffer);
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer);
    GLsizei stride = static_cast<GLsizei>((firstSize + secondSize) * sizeof(float));
    gl.VertexAttribPointer(0, firstSize, GL_FLOAT, GL_FALSE, stride, nullptr);
    gl.EnableVertexAttribArray(0);
    gl.VertexAttribPointer(1, secondSize, GL_FLOAT, GL_FALSE, stride,
                           reinterpret_cast<const void*>(firstSize * sizeof(float)));
    gl.EnableVertexAttribArray(1);
  }

  Status buildPrograms() {
    struct Spec {
      GlProgram* program;
      const char *vertex, *fragment, *label;
    };
    const Spec specs[] = {{&layerProgram, "layer.vert", "layer.frag", "layer"},
                          {&blurProgram, "fullscreen.vert", "blur.frag", "blur"},
                          {&lightProgram, "fullscreen.vert", "light.frag", "light"},
                          {&rodProgram, "rod.vert", "rod.frag", "rod"}};
    for (const Spec& spec : specs) {
      auto program = GlProgram::create(gl, assets.shaders.at(spec.vertex), assets.shaders.at(spec.fragment), spec.label);
      if (!program.isOk()) return program.status();
      *spec.program = std::move(*program);
    }
    return Status::ok();
  }

  // The composite variant for `count` filter inputs (GROUP_COUNT defined after #version).
  Status buildComposite(int count) {
    if (compositePrograms.count(count)) return Status::ok();
    std::string source = assets.shaders.at("composite.frag");
    size_t lineEnd = source.find('\n');
    source.insert(lineEnd == std::string::npos ? source.size() : lineEnd + 1,
                  "#define GROUP_COUNT " + std::to_string(count) + "\n");
    auto program = GlProgram::create(gl, assets.shaders.at("fullscreen.vert"), source, "composite");
    if (!program.isOk()) return program.status();
    compositePrograms.emplace(count, std::move(*program));
    return Status::ok();
  }

  void buildDrawItems() {
    layerItems.assign(scene.layers.size(), {});
    auto layerIndex = [&](const std::string& name) {
      for (size_t i = 0; i < scene.layers.size(); ++i)
        if (scene.layers[i].name == name) return static_cast<int>(i);
      return -1;
    };
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      int layer = layerIndex(scene.objects[i].layer);
      if (layer >= 0)
        layerItems[static_cast<size_t>(layer)].push_back({false, static_cast<int>(i), scene.objects[i].drawOrder});
    }
    for (size_t i = 0; i < scene.actors.size(); ++i) {
      int layer = layerIndex(scene.actors[i].layer);
      if (layer >= 0)
        layerItems[static_cast<size_t>(layer)].push_back({true, static_cast<int>(i), scene.actors[i].drawOrder});
    }
    for (auto& items : layerItems)
      std::stable_sort(items.begin(), items.end(),
                       [](const DrawItem& a, const DrawItem& b) { return a.drawOrder < b.drawOrder; });
  }

  Status buildGroups() {
    const Lantern& lantern = scene.lantern;
    double ppm = pixelsPerMetre(scene.screen);
    std::vector<int> order(scene.layers.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return scene.layers[a].depth > scene.layers[b].depth; });
    for (int index : order) {
      double depth = scene.layers[static_cast<size_t>(index)].depth;
      if (depth <= 0) {
        sharpLayers.push_back(index);
        continue;
      }
      if (groups.empty() || groups.back().depth != depth) {
        if (static_cast<int>(groups.size()) == kMaxGroups - 1)
          return Status::badInput(scene.file + ": error: the renderer takes at most " +
                                  std::to_string(kMaxGroups - 1) + " distinct layer depths behind the screen");
        LayerGroup g;
        g.depth = depth;
        g.sigmaPx = penumbraSigma(lantern, depth) * ppm;
        groups.push_back(std::move(g));
      }
      groups.back().layers.push_back(index);
      for (const DrawItem& item : layerItems[static_cast<size_t>(index)]) groups.back().live |= item.actor;
    }
    for (auto& g : groups) SP_RETURN_IF_ERROR(makeGroupTargets(g, g.live ? kLiveSigma : kBakedSigma));
    return Status::ok();
  }

  void uploadObjects() {
    setupVertexArray(objectVao, objectBuffer, 2, 2);
    std::vector<float> vertices;
    for (const SceneObject& object : scene.objects) {
      ObjectGeometry geometry;
      if (object.fromImage) {  // the image's rectangle, UVs over it; its outlines only collide
        Range r{static_cast<GLint>(vertices.size() / 4), 4, true};
        const Eigen::Vector2d &lo = object.imageMin, &hi = object.imageMax;
        vertices.insert(vertices.end(), {static_cast<float>(lo.x()), static_cast<float>(lo.y()), 0, 0,
                                         static_cast<float>(hi.x()), static_cast<float>(lo.y()), 1, 0,
                                         static_cast<float>(hi.x()), static_cast<float>(hi.y()), 1, 1,
                                         static_cast<float>(lo.x()), static_cast<float>(hi.y()), 0, 1});
        geometry.polygons.push_back(r);
        geometry.texture = uploadTexture(object.texture, false);
        objects.push_back(geometry);
        continue;
      }
      for (const Polygon& polygon : object.outlines) {
        Range r{static_cast<GLint>(vertices.size() / 4), static_cast<GLsizei>(polygon.size())};
        for (const Eigen::Vector2d& p : polygon)
          vertices.insert(vertices.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                           static_cast<float>(p.x() / kObjectTextureTile),
                                           static_cast<float>(p.y() / kObjectTextureTile)});
        if (r.count >= 3) geometry.polygons.push_back(r);
      }
      if (!object.texture.empty()) geometry.texture = uploadTexture(object.texture, true);
      objects.push_back(geometry);
    }
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
                  GL_STATIC_DRAW);
  }

  void prepareActors() {
    setupVertexArray(actorVao, actorBuffer, 2, 2);
    setupVertexArray(rodVao, rodBuffer, 2, 3);
    for (const Actor& actor : scene.actors) {
      kinematics.emplace_back(actor.puppet);
      std::vector<PartDraw> parts;
      // One part of hide: from an image (the leather model, a rivet at `rivetAtPivot`) or a mesh.
      auto addPart = [&](PartDraw::Kind kind, size_t index, const Part& part, bool rivetAtPivot) {
        PartDraw d;
        d.kind = kind;
        d.jointIndex = static_cast<int>(index);
        d.drawOrder = part.drawOrder;
        if (part.fromImage) {
          imageMeshes.push_back(imageQuad(part.imageMin, part.imageMax));
          d.mesh = &imageMeshes.back();
          d.leather = true;
          d.span = imageSpan(part.imageMin, part.imageMax);
          d.rivet = rivetAtPivot;
          d.rivetUv = (-part.imageMin).cast<float>().cwiseQuotient(d.span);
        } else {
          if (part.mesh.empty() || !assets.meshes.count(part.mesh)) return;
          d.mesh = &assets.meshes.at(part.mesh);
        }
        d.texture = part.texture.empty() ? 0 : uploadTexture(part.texture, false);
        parts.push_back(d);
      };
      for (size_t j = 0; j < actor.puppet.joints.size(); ++j)  // the pelvis hangs from no joint: no rivet
        addPart(PartDraw::Kind::kJoint, j, actor.puppet.joints[j].part, actor.puppet.joints[j].id != 1);
      // A prop sits in its holder's slot (no rivet); a dangling part hangs from a knotted thread.
      for (size_t p = 0; p < actor.puppet.props.size(); ++p)
        addPart(PartDraw::Kind::kProp, p, actor.puppet.props[p].part, false);
      for (size_t p = 0; p < actor.puppet.dangling.size(); ++p)
        addPart(PartDraw::Kind::kDangling, p, actor.puppet.dangling[p].part, true);
      std::stable_sort(parts.begin(), parts.end(),
                       [](const PartDraw& a, const PartDraw& b) { return a.drawOrder < b.drawOrder; });
      actorParts.push_back(std::move(parts));
    }
  }

  // 2 / (metres a target covers), for the vertex shaders.
  Eigen::Vector2f ndcFromScreen(const Target& t) const {
    return {static_cast<float>(2.0 / (t.width * t.scale * metresPerPixel.x())),
            static_cast<float>(2.0 / (t.height * t.scale * metresPerPixel.y()))};
  }

  void bindForDrawing(const Target& t) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
    gl.Viewport(0, 0, t.width, t.height);
  }

  // Filters multiply (light through two pieces of hide passes both); coverage adds up "over".
  void enableFilterBlending() {
    gl.Enable(GL_BLEND);
    gl.BlendFuncSeparate(GL_DST_COLOR, GL_ZERO, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }

  void clearFilter() {
    gl.ClearColor(1, 1, 1, 0);
    gl.ClearStencil(0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  }

  // Fills a polygon of any shape with the even-odd rule: a fan toggles the stencil, then a
  // second fan draws where the stencil is odd and clears it for the next polygon. A triangle
  // or a convex polygon (an image's rectangle) is its own fan's coverage: one pass, the same
  // fragments, and its fragment shader (the leather's) runs once instead of twice.
  void fillPolygon(const Range& r) {
    if (r.count == 3) {
      gl.DrawArrays(GL_TRIANGLES, r.first, 3);
      return;
    }
    if (r.convex) {  // the stencil passes' second fan, alone
      gl.DrawArrays(GL_TRIANGLE_FAN, r.first, r.count);
      return;
    }
    gl.Enable(GL_STENCIL_TEST);
    gl.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    gl.StencilMask(0xFF);
    gl.StencilFunc(GL_ALWAYS, 0, 0xFF);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    gl.DrawArrays(GL_TRIANGLE_FAN, r.first, r.count);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.StencilFunc(GL_NOTEQUAL, 0, 0xFF);
    gl.StencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
    gl.DrawArrays(GL_TRIANGLE_FAN, r.first, r.count);
    gl.Disable(GL_STENCIL_TEST);
  }

  void drawObject(int index) {
    const SceneObject& object = scene.objects[static_cast<size_t>(index)];
    const ObjectGeometry& geometry = objects[static_cast<size_t>(index)];
    gl.BindVertexArray(objectVao);
    gl.Uniform1i(layerProgram.uniform("uTextured"), geometry.texture != 0);
    gl.Uniform1i(layerProgram.uniform("uLeather"), object.fromImage);
    gl.Uniform1i(layerProgram.uniform("uRivet"), 0);
    Eigen::Vector2f span = imageSpan(object.imageMin, object.imageMax);
    gl.Uniform2f(layerProgram.uniform("uSpan"), span.x(), span.y());
    gl.Uniform3f(layerProgram.uniform("uDensity"), opticalDensity(static_cast<float>(object.colour.x())),
                 opticalDensity(static_cast<float>(object.colour.y())), opticalDensity(static_cast<float>(object.colour.z())));
    gl.Uniform1f(layerProgram.uniform("uOpacity"), static_cast<float>(object.opacity));
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, geometry.texture);
    for (const Range& r : geometry.polygons) fillPolygon(r);
  }

  // Actor a's facing on the frame being drawn: 1, or -1 mirrored about its pelvis's vertical.
  int facingOf(size_t a) const { return a < facings.size() && facings[a] < 0 ? -1 : 1; }

  // The world frame of a part: its joint's, or that of the prop or dangling part it is.
  Frame2 partFrame(const Puppet& puppet, size_t actor, const std::array<Frame2, kJointCount>& frames,
                   const PartDraw& part) const {
    const size_t i = static_cast<size_t>(part.jointIndex);
    switch (part.kind) {
      case PartDraw::Kind::kProp:
        return extraPartFrame(frames, puppet.props[i], puppet.props[i].angle);
      case PartDraw::Kind::kDangling: {
        const ExtraPart& extra = puppet.dangling[i];
        const bool given = actor < dangling.size() && i < dangling[actor].size();
        return extraPartFrame(frames, extra, given ? dangling[actor][i] : extra.angle);
      }
      case PartDraw::Kind::kJoint:
        break;
    }
    return frames[i];
  }

  void drawActor(int index, const Configuration& q) {
    auto frames = kinematics[static_cast<size_t>(index)].jointFrames(q, facingOf(static_cast<size_t>(index)));
    const auto& parts = actorParts[static_cast<size_t>(index)];
    std::vector<float> vertices;
    std::vector<Range> ranges;
    const Puppet& puppet = scene.actors[static_cast<size_t>(index)].puppet;
    for (const PartDraw& part : parts) {
      const Frame2 worldFromJoint = partFrame(puppet, static_cast<size_t>(index), frames, part);
      Range r{static_cast<GLint>(vertices.size() / 4), static_cast<GLsizei>(part.mesh->vertices.size() / 4)};
      for (size_t v = 0; v < part.mesh->vertices.size(); v += 4) {
        Eigen::Vector2d w = worldFromJoint * Eigen::Vector2d(part.mesh->vertices[v], part.mesh->vertices[v + 1]);
        vertices.insert(vertices.end(), {static_cast<float>(w.x()), static_cast<float>(w.y()),
                                         part.mesh->vertices[v + 2], part.mesh->vertices[v + 3]});
      }
      ranges.push_back(r);
    }
    gl.BindVertexArray(actorVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, actorBuffer);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
                  GL_STREAM_DRAW);
    // A part without a texture: plain undyed hide.
    gl.Uniform3f(layerProgram.uniform("uDensity"), opticalDensity(0.2f), opticalDensity(0.15f), opticalDensity(0.1f));
    gl.Uniform1f(layerProgram.uniform("uOpacity"), 1.0f);
    gl.ActiveTexture(GL_TEXTURE0);
    for (size_t i = 0; i < parts.size(); ++i) {
      gl.Uniform1i(layerProgram.uniform("uTextured"), parts[i].texture != 0);
      gl.Uniform1i(layerProgram.uniform("uLeather"), parts[i].leather);
      gl.Uniform2f(layerProgram.uniform("uSpan"), parts[i].span.x(), parts[i].span.y());
      gl.Uniform1i(layerProgram.uniform("uRivet"), parts[i].rivet);
      gl.Uniform2f(layerProgram.uniform("uRivetUv"), parts[i].rivetUv.x(), parts[i].rivetUv.y());
      gl.BindTexture(GL_TEXTURE_2D, parts[i].texture);
      gl.DrawArrays(GL_TRIANGLES, ranges[i].first, ranges[i].count);
    }
  }

  // Draws the chosen items of `layers` into the bound target `t` (filter blending on).
  void drawLayers(const Target& t, const std::vector<int>& layers, Items which,
                  const std::vector<Configuration>* poses) {
    enableFilterBlending();
    gl.UseProgram(layerProgram.id());
    const Lantern& lantern = scene.lantern;
    Eigen::Vector2f ndc = ndcFromScreen(t);
    gl.Uniform2f(layerProgram.uniform("uLantern"), static_cast<float>(lantern.position.x()),
                 static_cast<float>(lantern.position.y()));
    gl.Uniform2f(layerProgram.uniform("uNdcFromScreen"), ndc.x(), ndc.y());
    gl.Uniform1i(layerProgram.uniform("uHide"), 0);
    for (int layer : layers) {
      double depth = scene.layers[static_cast<size_t>(layer)].depth;
      gl.Uniform1f(layerProgram.uniform("uMagnify"), static_cast<float>(shadowMagnification(lantern, depth)));
      for (const DrawItem& item : layerItems[static_cast<size_t>(layer)]) {
        if (item.actor && which != Items::kObjects && poses)
          drawActor(item.index, (*poses)[static_cast<size_t>(item.index)]);
        if (!item.actor && which != Items::kActors) drawObject(item.index);
      }
    }
    gl.Disable(GL_BLEND);
  }

  // Where a still group's scenery lands in its buffer (each object's bounding box, a pixel
  // beyond), or nothing for a live group (its actors move). Outside these the buffer holds
  // its clear value.
  std::vector<PixelRect> stillRects(const LayerGroup& g) const {
    if (g.live || !shortcuts.blurNearSceneryOnly) return {};
    std::vector<PixelRect> rects;
    const double pxX = 1.0 / (metresPerPixel.x() * g.target.scale), pxY = 1.0 / (metresPerPixel.y() * g.target.scale);
    for (int layer : g.layers) {
      double depth = scene.layers[static_cast<size_t>(layer)].depth;
      for (const DrawItem& item : layerItems[static_cast<size_t>(layer)]) {
        if (item.actor) return {};
        const SceneObject& object = scene.objects[static_cast<size_t>(item.index)];
        std::vector<Eigen::Vector2d> corners;
        if (object.fromImage) {
          corners = {object.imageMin, object.imageMax};
        } else {
          for (const Polygon& polygon : object.outlines) corners.insert(corners.end(), polygon.begin(), polygon.end());
        }
        if (corners.empty()) continue;
        Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
        for (const Eigen::Vector2d& c : corners) {
          Eigen::Vector2d p = screenFromLayer(scene.lantern, depth, c);
          lo = lo.cwiseMin(p);
          hi = hi.cwiseMax(p);
        }
        auto clampX = [&](double v) { return static_cast<int>(std::clamp(v, -1.0, g.target.width + 1.0)); };
        auto clampY = [&](double v) { return static_cast<int>(std::clamp(v, -1.0, g.target.height + 1.0)); };
        rects.push_back({clampX(std::floor(lo.x() * pxX) - 1), clampY(std::floor(lo.y() * pxY) - 1),
                         clampX(std::ceil(hi.x() * pxX) + 1), clampY(std::ceil(hi.y() * pxY) + 1)});
      }
    }
    return rects;
  }

  // Blurs a group's buffer. A still group's is blurred only near its scenery (`rects`, when
  // they cover less than the buffer): the blur of the clear value elsewhere is the clear value
  // again (the weights sum to 1), so the picture is the same to the bit, for a fraction of the
  // lantern blur's fetches.
  void blurGroup(LayerGroup& g, const std::vector<PixelRect>& rects = {}) {
    if (!g.blurred) return;
    // How far a tap reaches: the farthest merged pair's offset, its bilinear neighbour, a pixel more.
    float reach = 0;
    for (float o : g.kernel.offsets) reach = std::max(reach, o);
    const int margin = static_cast<int>(std::ceil(reach)) + 2;
    std::vector<PixelRect> regions;
    long area = 0;
    for (const PixelRect& r : rects) {
      PixelRect e{std::max(0, r.x0 - margin), std::max(0, r.y0 - margin), std::min(g.target.width, r.x1 + margin),
                  std::min(g.target.height, r.y1 + margin)};
      if (e.x0 >= e.x1 || e.y0 >= e.y1) continue;
      regions.push_back(e);
      area += e.area();
    }
    const bool scissored = !rects.empty() && area < static_cast<long>(g.target.width) * g.target.height;
    gl.UseProgram(blurProgram.id());
    gl.BindVertexArray(emptyVao);
    gl.Uniform1i(blurProgram.uniform("uSource"), 0);
    gl.Uniform1f(blurProgram.uniform("uCentreWeight"), g.kernel.centre);
    gl.Uniform1i(blurProgram.uniform("uPairCount"), static_cast<GLint>(g.kernel.weights.size()));
    gl.Uniform1fv(blurProgram.uniform("uOffsets"), static_cast<GLsizei>(g.kernel.offsets.size()), g.kernel.offsets.data());
    gl.Uniform1fv(blurProgram.uniform("uWeights"), static_cast<GLsizei>(g.kernel.weights.size()), g.kernel.weights.data());
    gl.ActiveTexture(GL_TEXTURE0);
    // Draws the full-screen triangle, inside each region when scissored.
    auto pass = [&] {
      if (!scissored) return gl.DrawArrays(GL_TRIANGLES, 0, 3);
      gl.Enable(GL_SCISSOR_TEST);
      for (const PixelRect& r : regions) {
        gl.Scissor(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
      }
      gl.Disable(GL_SCISSOR_TEST);
    };
    // Across, into the scratch buffer; then down, back into the group's buffer.
    bindForDrawing(g.scratch);
    if (scissored) {  // what the pass across leaves outside the regions: the clear value
      gl.ClearColor(1, 1, 1, 0);
      gl.Clear(GL_COLOR_BUFFER_BIT);
    }
    gl.BindTexture(GL_TEXTURE_2D, g.target.colour);
    gl.Uniform2f(blurProgram.uniform("uStep"), 1.0f / g.target.width, 0.0f);
    pass();
    bindForDrawing(g.target);
    gl.BindTexture(GL_TEXTURE_2D, g.scratch.colour);
    gl.Uniform2f(blurProgram.uniform("uStep"), 0.0f, 1.0f / g.target.height);
    pass();
  }

  void drawGroup(LayerGroup& g, Items which, const std::vector<Configuration>* poses) {
    bindForDrawing(g.target);
    clearFilter();
    drawLayers(g.target, g.layers, which, poses);
    blurGroup(g, stillRects(g));
  }

  // The rods: from where they hold the puppet, down and back to the puppeteer's hand; their
  // shadow widens and blurs with the distance from the screen.
  void drawRods(const Target& t, const std::vector<Configuration>& poses) {
    if (!scene.render.rods) return;
    const Lantern& lantern = scene.lantern;
    std::vector<float> vertices;
    for (size_t a = 0; a < scene.actors.size(); ++a) {
      const Actor& actor = scene.actors[a];
      const Layer* layer = scene.findLayer(actor.layer);
      double baseDepth = layer ? layer->depth : 0.0;
      auto frames = kinematics[a].jointFrames(poses[a], facingOf(a));
      for (const Rod& rod : actor.puppet.rods) {
        if (rod.joint < 1 || rod.joint > kJointCount) continue;
        Eigen::Vector2d hold = frames[static_cast<size_t>(rod.joint - 1)] * rod.attach;
        Eigen::Vector2d hand = hold + Eigen::Vector2d(0, -kRodDrop);
        std::vector<Eigen::Vector2d> centre;
        std::vector<double> halfWidth, sigma;
        for (int s = 0; s <= kRodSegments; ++s) {
          double f = static_cast<double>(s) / kRodSegments;
          double depth = baseDepth + 0.004 + f * kRodDepth;
          centre.push_back(screenFromLayer(lantern, depth, hold + f * (hand - hold)));
          halfWidth.push_back(0.5 * kRodDiameter * shadowMagnification(lantern, depth));
          sigma.push_back(std::max(penumbraSigma(lantern, depth), 0.5 * metresPerPixel.x()));
        }
        for (int s = 0; s < kRodSegments; ++s) {
          Eigen::Vector2d dir = (centre[s + 1] - centre[s]).normalized();
          Eigen::Vector2d normal(-dir.y(), dir.x());
          auto corner = [&](int i, double side) {
            double reach = halfWidth[i] + 3 * sigma[i];
            Eigen::Vector2d p = centre[i] + side * reach * normal;
            vertices.insert(vertices.end(), {static_cast<float>(p.x()), static_cast<float>(p.y()),
                                             static_cast<float>(side * reach), static_cast<float>(halfWidth[i]),
                                             static_cast<float>(sigma[i])});
          };
          corner(s, -1), corner(s, 1), corner(s + 1, 1);
          corner(s, -1), corner(s + 1, 1), corner(s + 1, -1);
        }
      }
    }
    if (vertices.empty()) return;
    gl.BindVertexArray(rodVao);
    gl.BindBuffer(GL_ARRAY_BUFFER, rodBuffer);
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(),
                  GL_STREAM_DRAW);
    enableFilterBlending();
    gl.UseProgram(rodProgram.id());
    Eigen::Vector2f ndc = ndcFromScreen(t);
    gl.Uniform2f(rodProgram.uniform("uNdcFromScreen"), ndc.x(), ndc.y());
    gl.Uniform1f(rodProgram.uniform("uOpacity"), static_cast<float>(kRodOpacity));
    gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size() / 5));
    gl.Disable(GL_BLEND);
  }

  // A filter buffer to multiply in, with its depth's saturation and dimming.
  struct FilterInput {
    const Target* target;
    float saturation, dimming;
  };

  // Draws base * baseScale * every filter into the bound target, a full-screen pass.
  void composite(const Target& base, float baseScale, const std::vector<FilterInput>& filters) {
    GlProgram& p = compositePrograms.at(static_cast<int>(filters.size()));
    gl.UseProgram(p.id());
    gl.BindVertexArray(emptyVao);
    gl.Uniform2f(p.uniform("uOutputSize"), static_cast<float>(width), static_cast<float>(height));
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, base.colour);
    gl.Uniform1i(p.uniform("uBase"), 0);
    gl.Uniform1f(p.uniform("uBaseScale"), baseScale);
    std::vector<float> scales, saturation, dimming;
    for (size_t i = 0; i < static_cast<size_t>(kMaxGroups); ++i) {
      const Target& t = i < filters.size() ? *filters[i].target : base;
      gl.ActiveTexture(static_cast<GLenum>(GL_TEXTURE1 + i));
      gl.BindTexture(GL_TEXTURE_2D, t.colour);
      gl.Uniform1i(p.uniform(("uGroup" + std::to_string(i)).c_str()), static_cast<GLint>(1 + i));
      scales.push_back(static_cast<float>(width / (t.width * t.scale)));
      scales.push_back(static_cast<float>(height / (t.height * t.scale)));
      saturation.push_back(i < filters.size() ? filters[i].saturation : 1.0f);
      dimming.push_back(i < filters.size() ? filters[i].dimming : 1.0f);
    }
    gl.Uniform2fv(p.uniform("uGroupUvScale"), kMaxGroups, scales.data());
    gl.Uniform1fv(p.uniform("uGroupSaturation"), kMaxGroups, saturation.data());
    gl.Uniform1fv(p.uniform("uGroupDimming"), kMaxGroups, dimming.data());
    gl.DrawArrays(GL_TRIANGLES, 0, 3);
    gl.ActiveTexture(GL_TEXTURE0);
  }

  FilterInput filterOf(const LayerGroup& g) const {
    return {&g.target, static_cast<float>(layerSaturation(scene.lantern, g.depth)),
            static_cast<float>(layerDimming(scene.lantern, g.depth))};
  }

  // Everything that never moves, once: the lit screen through the cloth, times the blurred
  // shadows of every still group, times the still scenery on the screen (drawn at 2x).
  Status bakeBackground() {
    const Lantern& lantern = scene.lantern;
    Target light;
    SP_RETURN_IF_ERROR(makeTarget(light, width, height, 1, GL_RGBA16F, false));
    bindForDrawing(light);
    GlProgram& p = lightProgram;
    gl.UseProgram(p.id());
    gl.BindVertexArray(emptyVao);
    gl.Uniform2f(p.uniform("uMetresPerPixel"), static_cast<float>(metresPerPixel.x()), static_cast<float>(metresPerPixel.y()));
    gl.Uniform2f(p.uniform("uLantern"), static_cast<float>(lantern.position.x()), static_cast<float>(lantern.position.y()));
    gl.Uniform1f(p.uniform("uLanternDistance"), static_cast<float>(lantern.distance));
    gl.Uniform3f(p.uniform("uLanternColour"), static_cast<float>(lantern.colour.x()), static_cast<float>(lantern.colour.y()),
                 static_cast<float>(lantern.colour.z()));
    gl.Uniform1f(p.uniform("uVignette"), static_cast<float>(scene.render.vignette));
    gl.Uniform1f(p.uniform("uWeave"), static_cast<float>(scene.render.weave));
    gl.Uniform1f(p.uniform("uWeavePitch"), static_cast<float>(kWeavePitch));
    gl.DrawArrays(GL_TRIANGLES, 0, 3);

    Target sharpStill;
    int s = static_cast<int>(kSharpSupersample);
    SP_RETURN_IF_ERROR(makeTarget(sharpStill, width * s, height * s, 1.0 / s, GL_RGBA8, true));
    bindForDrawing(sharpStill);
    clearFilter();
    drawLayers(sharpStill, sharpLayers, Items::kObjects, nullptr);

    std::vector<FilterInput> filters{{&sharpStill, 1.0f, 1.0f}};
    for (auto& g : groups) {
      if (g.live) continue;
      drawGroup(g, Items::kAll, nullptr);
      filters.push_back(filterOf(g));
    }
    SP_RETURN_IF_ERROR(buildComposite(static_cast<int>(filters.size())));
    SP_RETURN_IF_ERROR(makeTarget(background, width, height, 1, GL_RGBA16F, false));
    bindForDrawing(background);
    composite(light, 1.0f, filters);
    gl.Finish();
    freeTarget(light);
    freeTarget(sharpStill);
    for (auto& g : groups)
      if (!g.live) {
        freeTarget(g.target);
        freeTarget(g.scratch);
      }
    return Status::ok();
  }

  void drawFrame(long frame, const std::vector<Configuration>& poses) {
    std::vector<FilterInput> filters;
    for (auto& g : groups) {
      if (!g.live) continue;
      drawGroup(g, Items::kAll, &poses);
      filters.push_back(filterOf(g));
    }
    bindForDrawing(output);
    gl.Enable(GL_FRAMEBUFFER_SRGB);  // blend in linear light, store sRGB
    double intensity = lanternIntensity(scene.lantern, scene.screen.fps, frame, scene.planner.seed);
    composite(background, static_cast<float>(intensity), filters);
    drawLayers(output, sharpLayers, Items::kActors, &poses);
    drawRods(output, poses);
    gl.Disable(GL_FRAMEBUFFER_SRGB);
  }
};

ShadowRenderer::ShadowRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ShadowRenderer::~ShadowRenderer() = default;

int ShadowRenderer::width() const { return impl_->width; }
int ShadowRenderer::height() const { return impl_->height; }

StatusOr<std::unique_ptr<ShadowRenderer>> ShadowRenderer::create(const GlApi& gl, const Scene& scene,
                                                                 const RenderAssets& assets, RenderShortcuts shortcuts) {
  auto impl = std::make_unique<Impl>(gl, scene, assets);
  impl->shortcuts = shortcuts;
  impl->width = scene.screen.width;
  impl->height = scene.screen.height;
  if (impl->width <= 0 || impl->height <= 0 || scene.screen.size.x() <= 0 || scene.screen.size.y() <= 0)
    return Status::badInput(scene.file + ": error: the screen needs a positive size and resolution");
  if (scene.lantern.distance <= 0)
    return Status::badInput(scene.file + ": error: the lantern must stand behind the screen (distance > 0)");
  impl->metresPerPixel = {scene.screen.size.x() / impl->width, scene.screen.size.y() / impl->height};
  SP_RETURN_IF_ERROR(impl->buildPrograms());
  gl.GenVertexArrays(1, &impl->emptyVao);
  impl->buildDrawItems();
  impl->uploadObjects();
  impl->prepareActors();
  SP_RETURN_IF_ERROR(impl->buildGroups());
  SP_RETURN_IF_ERROR(impl->makeTarget(impl->output, impl->width, impl->height, 1, GL_SRGB8_ALPHA8, false));
  SP_RETURN_IF_ERROR(impl->bakeBackground());
  int live = 0;
  for (auto& g : impl->groups) live += g.live;
  SP_RETURN_IF_ERROR(impl->buildComposite(live));
  std::string error = gl.errorText("render: setting up");
  if (!error.empty()) return Status::failed(error);
  return std::unique_ptr<ShadowRenderer>(new ShadowRenderer(std::move(impl)));
}

Status ShadowRenderer::draw(long frame, const std::vector<Configuration>& poses, const std::vector<int>& facings,
                           const std::vector<std::vector<double>>& dangling) {
  Impl& r = *impl_;
  r.facings = facings;
  r.dangling = dangling;
  if (poses.size() != r.scene.actors.size())
    return Status::internal("render: " + std::to_string(poses.size()) + " poses for " +
                            std::to_string(r.scene.actors.size()) + " actors");
  r.drawFrame(frame, poses);
  r.gl.Finish();
  std::string error = r.gl.errorText("render: frame " + std::to_string(frame + 1));
  return error.empty() ? Status::ok() : Status::failed(error);
}

Status ShadowRenderer::drawNothing() {
  Impl& r = *impl_;
  r.bindForDrawing(r.output);
  r.gl.ClearColor(0.5f, 0.4f, 0.3f, 1);
  r.gl.Clear(GL_COLOR_BUFFER_BIT);
  r.gl.Finish();
  return Status::ok();
}

Status ShadowRenderer::readBack(cv::Mat& bgr) {
  Impl& r = *impl_;
  r.bottomUp.create(r.height, r.width, CV_8UC3);
  r.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, r.output.framebuffer);
  r.gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  r.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  r.gl.ReadPixels(0, 0, r.width, r.height, GL_BGR, GL_UNSIGNED_BYTE, r.bottomUp.data);
  std::string error = r.gl.errorText("render: reading back");
  if (!error.empty()) return Status::failed(error);
  cv::flip(r.bottomUp, bgr, 0);  // GL rows run bottom-up; images top-down
  return Status::ok();
}

Status ShadowRenderer::readBackBottomUpRgb(cv::Mat& rgb) {
  Impl& r = *impl_;
  rgb.create(r.height, r.width, CV_8UC3);
  r.gl.BindFramebuffer(GL_READ_FRAMEBUFFER, r.output.framebuffer);
  r.gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  r.gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  r.gl.ReadPixels(0, 0, r.width, r.height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data);
  std::string error = r.gl.errorText("render: reading back");
  return error.empty() ? Status::ok() : Status::failed(error);
}

}  // namespace sp
