#include "stages/parse/asset_check.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "pipeline/image_header.h"
#include "pipeline/input_limits.h"
#include "pipeline/opencv_io.h"
#include "pipeline/quiet_stderr.h"

namespace sp {

StatusOr<std::string> readInputFile(FileSystem& fs, const std::string& kind, const std::string& relative,
                                    const std::string& path, std::uint64_t maxBytes) {
  if (!fs.exists(path)) return Status::badInput(kind + " file '" + relative + "' not found (looked for " + path + ")");
  auto bytes = fs.readFile(path, maxBytes);
  if (!bytes.isOk())
    return Status::badInput(kind + " file '" + relative + "' cannot be read: " + readErrorReason(bytes.status(), path));
  return bytes;
}

namespace {

std::string pixelsText(std::uint64_t width, std::uint64_t height) {
  return std::to_string(width) + " x " + std::to_string(height) + " pixels";
}

}  // namespace

StatusOr<std::vector<std::vector<Eigen::Vector2d>>> loadMeshTriangles(const std::string& bytes,
                                                                      const std::string& path,
                                                                      bool needUvs) {
  Assimp::Importer importer;
  auto dot = path.find_last_of('.');
  std::string hint = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (bytes.empty()) return Status::badInput("mesh file '" + path + "' cannot be loaded: it is empty");
  const aiScene* scene = nullptr;
  try {
    scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(),
                                        aiProcess_Triangulate | aiProcess_JoinIdenticalVertices, hint.c_str());
  } catch (const std::exception& e) {  // std::bad_alloc, where assimp lets one through
    return Status::badInput("mesh file '" + path + "' cannot be loaded: " + e.what());
  }
  if (!scene || !scene->mRootNode || scene->mNumMeshes == 0)
    return Status::badInput("mesh file '" + path + "' cannot be loaded: " +
                            (scene ? std::string("it holds no mesh") : importer.GetErrorString()));
  std::uint64_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  if (faces > kMaxMeshTriangles)
    return Status::badInput("mesh file '" + path + "' has " + std::to_string(faces) + " triangles; the limit is " +
                            std::to_string(kMaxMeshTriangles) + " (see docs/scene-format.md, Limits)");
  std::vector<std::vector<Eigen::Vector2d>> triangles;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (needUvs && !mesh->HasTextureCoords(0))
      return Status::badInput("mesh file '" + path + "' has no texture coordinates (UVs)");
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || std::abs(p.x) > 1e6 ||
          std::abs(p.y) > 1e6 || std::abs(p.z) > 1e6)
        return Status::badInput("mesh file '" + path + "' has a vertex (number " + std::to_string(v) +
                                ") that is not finite or lies beyond 1e6 from the origin");
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      std::vector<Eigen::Vector2d> tri;
      for (unsigned k = 0; k < 3; ++k) {
        const aiVector3D& v = mesh->mVertices[face.mIndices[k]];
        tri.emplace_back(v.x, v.y);
      }
      triangles.push_back(tri);
    }
  }
  if (triangles.empty()) return Status::badInput("mesh file '" + path + "' has no triangles");
  return triangles;
}


Status checkTexture(const std::string& bytes, const std::string& path, bool needAlpha) {
  SP_RETURN_IF_ERROR(checkImagePixels(bytes, "texture file '" + path + "'"));
  std::vector<unsigned char> buffer(bytes.begin(), bytes.end());
  cv::Mat image;
  if (!buffer.empty()) {
    QuietStderr quiet;  // libpng prints its own warnings about a damaged file
    try {
      image = opencv_io::imdecode(buffer, cv::IMREAD_UNCHANGED);
    } catch (const std::exception&) {  // cv::Exception, or std::bad_alloc for a huge image
      image.release();
    }
  }
  if (image.empty()) return Status::badInput("texture file '" + path + "' is not a readable image");
  if (static_cast<std::uint64_t>(image.total()) > kMaxImagePixels)
    return Status::badInput("texture file '" + path + "' is " +
                            pixelsText(static_cast<std::uint64_t>(image.cols), static_cast<std::uint64_t>(image.rows)) +
                            "; the limit is " + std::to_string(kMaxImagePixels / 1'000'000) +
                            " million pixels (see docs/scene-format.md, Limits)");
  if (needAlpha && image.channels() != 4)
    return Status::badInput("texture file '" + path + "' must be RGBA (4 channels); it has " +
                            std::to_string(image.channels()));
  return Status::ok();
}

}  // namespace sp
