#include "stages/parse/asset_check.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <opencv2/imgcodecs.hpp>

#include "pipeline/quiet_stderr.h"

namespace sp {

StatusOr<std::vector<std::vector<Eigen::Vector2d>>> loadMeshTriangles(const std::string& bytes,
                                                                      const std::string& path,
                                                                      bool needUvs) {
  Assimp::Importer importer;
  auto dot = path.find_last_of('.');
  std::string hint = dot == std::string::npos ? "" : path.substr(dot + 1);
  const aiScene* scene = importer.ReadFileFromMemory(
      bytes.data(), bytes.size(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices, hint.c_str());
  if (!scene || !scene->mRootNode || scene->mNumMeshes == 0)
    return Status::badInput("mesh file '" + path + "' cannot be loaded: " +
                            (scene ? std::string("it holds no mesh") : importer.GetErrorString()));
  std::vector<std::vector<Eigen::Vector2d>> triangles;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (needUvs && !mesh->HasTextureCoords(0))
      return Status::badInput("mesh file '" + path + "' has no texture coordinates (UVs)");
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
  std::vector<unsigned char> buffer(bytes.begin(), bytes.end());
  cv::Mat image;
  if (!buffer.empty()) {
    QuietStderr quiet;  // libpng prints its own warnings about a damaged file
    try {
      image = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
    } catch (const cv::Exception&) {
      image.release();
    }
  }
  if (image.empty()) return Status::badInput("texture file '" + path + "' is not a readable image");
  if (needAlpha && image.channels() != 4)
    return Status::badInput("texture file '" + path + "' must be RGBA (4 channels); it has " +
                            std::to_string(image.channels()));
  return Status::ok();
}

}  // namespace sp
