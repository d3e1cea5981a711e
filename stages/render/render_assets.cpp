#include "stages/render/render_assets.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <opencv2/imgcodecs.hpp>

#include "pipeline/opencv_io.h"

namespace sp {

namespace {

// sRGB 8-bit code -> linear value.
const std::vector<float>& srgbToLinearTable() {
  static const std::vector<float> table = [] {
    std::vector<float> t(256);
    for (int i = 0; i < 256; ++i) {
      double c = i / 255.0;
      t[static_cast<size_t>(i)] =
          static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table;
}

}  // namespace

float opticalDensity(float transmission) { return -std::log(std::max(transmission, kMinTransmission)); }

namespace {

std::string extensionOf(const std::string& path) {
  auto dot = path.find_last_of('.');
  return dot == std::string::npos ? "" : path.substr(dot + 1);
}

}  // namespace

StatusOr<TextureImage> decodeTexture(const std::string& bytes, const std::string& path) {
  cv::Mat encoded(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
  cv::Mat image = opencv_io::imdecode(encoded, cv::IMREAD_UNCHANGED);
  if (image.empty() || image.depth() != CV_8U) return Status::badInput(path + ": error: not an 8-bit image");
  const auto& linear = srgbToLinearTable();
  TextureImage out;
  out.width = image.cols;
  out.height = image.rows;
  out.rgba.resize(static_cast<size_t>(out.width) * out.height * 4);
  int channels = image.channels();
  for (int y = 0; y < image.rows; ++y) {
    const uchar* row = image.ptr<uchar>(image.rows - 1 - y);  // flip: GL row 0 is v = 0
    for (int x = 0; x < image.cols; ++x) {
      const uchar* px = row + x * channels;
      float alpha = channels == 4 ? px[3] / 255.0f : 1.0f;
      float b = linear[channels >= 3 ? px[0] : px[0]];
      float g = linear[channels >= 3 ? px[1] : px[0]];
      float r = linear[channels >= 3 ? px[2] : px[0]];
      float* dst = &out.rgba[(static_cast<size_t>(y) * out.width + x) * 4];
      dst[0] = opticalDensity(r) * alpha;
      dst[1] = opticalDensity(g) * alpha;
      dst[2] = opticalDensity(b) * alpha;
      dst[3] = alpha;
    }
  }
  return out;
}

StatusOr<MeshData> decodeMesh(const std::string& bytes, const std::string& path) {
  Assimp::Importer importer;
  std::string hint = extensionOf(path);
  const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                                     aiProcess_Triangulate | aiProcess_JoinIdenticalVertices,
                                                     hint.c_str());
  if (scene == nullptr || scene->mNumMeshes == 0)
    return Status::badInput(path + ": error: cannot load mesh: " + importer.GetErrorString());
  MeshData out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!mesh->HasTextureCoords(0)) return Status::badInput(path + ": error: mesh has no texture coordinates");
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no hide
      for (unsigned k = 0; k < 3; ++k) {
        unsigned i = face.mIndices[k];
        out.vertices.insert(out.vertices.end(), {mesh->mVertices[i].x, mesh->mVertices[i].y,
                                                 mesh->mTextureCoords[0][i].x, mesh->mTextureCoords[0][i].y});
      }
    }
  }
  if (out.vertices.empty()) return Status::badInput(path + ": error: mesh has no triangles");
  return out;
}

MeshData imageQuad(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  float x0 = static_cast<float>(lo.x()), y0 = static_cast<float>(lo.y());
  float x1 = static_cast<float>(hi.x()), y1 = static_cast<float>(hi.y());
  MeshData quad;
  quad.vertices = {x0, y0, 0, 0, x1, y0, 1, 0, x1, y1, 1, 1, x0, y0, 0, 0, x1, y1, 1, 1, x0, y1, 0, 1};
  return quad;
}

StatusOr<RenderAssets> loadRenderAssets(FileSystem& fs, const Scene& scene, const std::string& shaderDir) {
  RenderAssets assets;
  auto shaders = loadShaderSources(fs, shaderDir);
  if (!shaders.isOk()) return shaders.status();
  assets.shaders = std::move(*shaders);

  auto addTexture = [&](const std::string& path) -> Status {
    if (path.empty() || assets.textures.count(path)) return Status::ok();
    auto bytes = fs.readFile(path);
    if (!bytes.isOk()) return Status::ioError("render: cannot read texture " + path);
    auto image = decodeTexture(*bytes, path);
    if (!image.isOk()) return image.status();
    assets.textures[path] = std::move(*image);
    return Status::ok();
  };
  auto addMesh = [&](const std::string& path) -> Status {
    if (path.empty() || assets.meshes.count(path)) return Status::ok();
    auto bytes = fs.readFile(path);
    if (!bytes.isOk()) return Status::ioError("render: cannot read mesh " + path);
    auto mesh = decodeMesh(*bytes, path);
    if (!mesh.isOk()) return mesh.status();
    assets.meshes[path] = std::move(*mesh);
    return Status::ok();
  };
  for (const SceneObject& object : scene.objects) SP_RETURN_IF_ERROR(addTexture(object.texture));
  for (const Actor& actor : scene.actors)
    for (const Joint& joint : actor.puppet.joints) {
      SP_RETURN_IF_ERROR(addTexture(joint.part.texture));
      SP_RETURN_IF_ERROR(addMesh(joint.part.mesh));
    }
  for (const Actor& actor : scene.actors)
    for (const auto* extras : {&actor.puppet.props, &actor.puppet.dangling})
      for (const ExtraPart& extra : *extras) {
        SP_RETURN_IF_ERROR(addTexture(extra.part.texture));
        SP_RETURN_IF_ERROR(addMesh(extra.part.mesh));
      }
  return assets;
}

}  // namespace sp
