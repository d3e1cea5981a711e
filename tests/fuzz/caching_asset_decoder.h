// The fuzz harness's asset cache: what another AssetDecoder decoded, kept by path and content,
// so that parsing input after input over the same meshes, images and traced outlines decodes
// each of them once. A path whose bytes change (an input that names itself as a mesh) is
// decoded again; the cache holds at most kMaxEntries answers of each kind.
#pragma once

#include <map>
#include <string>
#include <utility>

#include "stages/parse/asset_decoder.h"

namespace sp::fuzz {

class CachingAssetDecoder : public AssetDecoder {
 public:
  static constexpr size_t kMaxEntries = 256;

  explicit CachingAssetDecoder(AssetDecoder& inner) : inner_(inner) {}

  StatusOr<MeshTriangles> meshTriangles(const std::string& bytes, const std::string& path, bool needUvs) override {
    return cached(meshes_, path + (needUvs ? "\n+uv" : "\n-uv"), bytes,
                  [&] { return inner_.meshTriangles(bytes, path, needUvs); });
  }
  Status texture(const std::string& bytes, const std::string& path, bool needAlpha) override {
    return cached(textures_, path + (needAlpha ? "\n+alpha" : "\n-alpha"), bytes,
                  [&] { return inner_.texture(bytes, path, needAlpha); });
  }
  StatusOr<TracedImage> tracedImage(const std::string& bytes, const std::string& what) override {
    return cached(traced_, what, bytes, [&] { return inner_.tracedImage(bytes, what); });
  }
  StatusOr<double> audioSeconds(const std::string& bytes) override {
    return cached(audio_, "", bytes, [&] { return inner_.audioSeconds(bytes); });
  }

 private:
  // One cached answer: the bytes it was decoded from, and the answer.
  template <typename T>
  struct Entry {
    std::string bytes;
    T answer;
  };
  template <typename T>
  using Table = std::multimap<std::string, Entry<T>>;  // key (path and options) -> answers

  // The answer for (key, bytes): the kept one when the same bytes were decoded under the same
  // key, else decode() kept. A full table is emptied first.
  template <typename T, typename Decode>
  T cached(Table<T>& table, const std::string& key, const std::string& bytes, Decode decode) {
    auto [first, last] = table.equal_range(key);
    for (auto it = first; it != last; ++it)
      if (it->second.bytes == bytes) return it->second.answer;
    if (table.size() >= kMaxEntries) table.clear();
    T answer = decode();
    table.emplace(key, Entry<T>{bytes, answer});
    return answer;
  }

  AssetDecoder& inner_;
  Table<StatusOr<MeshTriangles>> meshes_;
  Table<Status> textures_;
  Table<StatusOr<TracedImage>> traced_;
  Table<StatusOr<double>> audio_;
};

}  // namespace sp::fuzz
