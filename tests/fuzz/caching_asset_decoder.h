// The fuzz harness's asset cache: what another AssetDecoder decoded, kept by content, so that
// parsing input after input over the same meshes, images and traced outlines decodes each of
// them once, however an input spells its path. A decoded answer depends only on the bytes and
// the options (and, for a mesh, the extension that tells assimp the format); only an error's
// wording names the path, so an error is kept for the path it names and decoded again for
// another. The cache holds at most kMaxEntries answers of each kind.
#pragma once

#include <map>
#include <string>
#include <unordered_map>
#include <utility>

#include "stages/parse/asset_decoder.h"

namespace sp::fuzz {

class CachingAssetDecoder : public AssetDecoder {
 public:
  static constexpr size_t kMaxEntries = 256;

  explicit CachingAssetDecoder(AssetDecoder& inner) : inner_(inner) {}

  StatusOr<MeshTriangles> meshTriangles(const std::string& bytes, const std::string& path, bool needUvs) override {
    auto dot = path.find_last_of('.');
    std::string kind = (needUvs ? "+uv." : "-uv.") + (dot == std::string::npos ? "" : path.substr(dot + 1));
    return cached(meshes_[kind], path, bytes, [&] { return inner_.meshTriangles(bytes, path, needUvs); });
  }
  Status texture(const std::string& bytes, const std::string& path, bool needAlpha) override {
    return cached(textures_[needAlpha], path, bytes, [&] { return inner_.texture(bytes, path, needAlpha); });
  }
  StatusOr<TracedImage> tracedImage(const std::string& bytes, const std::string& what) override {
    return cached(traced_, what, bytes, [&] { return inner_.tracedImage(bytes, what); });
  }
  StatusOr<double> audioSeconds(const std::string& bytes) override {
    return cached(audio_, "", bytes, [&] { return inner_.audioSeconds(bytes); });
  }

  // Answers that came from the inner decoder so far (not from the cache).
  int decoded() const { return decoded_; }

 private:
  // One cached answer and the path (or `what`) that an error's message names.
  template <typename T>
  struct Entry {
    std::string named;
    T answer;
  };
  template <typename T>
  using Table = std::unordered_map<std::string, Entry<T>>;  // bytes -> answer

  static bool isOk(const Status& s) { return s.isOk(); }
  template <typename T>
  static bool isOk(const StatusOr<T>& s) {
    return s.isOk();
  }

  // The kept answer for `bytes` when there is one that fits `named` (any success, or an error
  // about the same path), else decode() kept. A full table is emptied first.
  template <typename T, typename Decode>
  T cached(Table<T>& table, const std::string& named, const std::string& bytes, Decode decode) {
    auto it = table.find(bytes);
    if (it != table.end() && (isOk(it->second.answer) || it->second.named == named)) return it->second.answer;
    if (it == table.end() && table.size() >= kMaxEntries) table.clear();
    ++decoded_;
    T answer = decode();
    table.insert_or_assign(bytes, Entry<T>{named, answer});
    return answer;
  }

  AssetDecoder& inner_;
  std::map<std::string, Table<StatusOr<MeshTriangles>>> meshes_;  // by options and extension
  Table<Status> textures_[2];                                      // by needAlpha
  Table<StatusOr<TracedImage>> traced_;
  Table<StatusOr<double>> audio_;
  int decoded_ = 0;
};

}  // namespace sp::fuzz
