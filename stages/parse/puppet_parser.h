// Reads and validates a puppet file (docs/puppet-format.md) into the shared model.
#pragma once

#include <string>
#include <vector>

#include "pipeline/file_system.h"
#include "pipeline/scene_model.h"
#include "stages/parse/asset_decoder.h"
#include "stages/parse/image_outline.h"
#include "stages/parse/yaml_reader.h"

namespace sp {

class PuppetLoader;

// Files the parser read, for the stage engine's dependency record, and who decodes them.
struct ParseDeps {
  std::vector<std::string> files;
  AssetDecoder* decoder = nullptr;  // null: a DirectAssetDecoder (decoded afresh every parse)
  YamlLoader* yaml = nullptr;       // null: every file's text parsed afresh (YamlSource::load)
  PuppetLoader* puppets = nullptr;  // null: every actor's puppet file parsed afresh (parsePuppetFile)
  // The decoder to use.
  AssetDecoder& assets();
  // The tree of a scene or puppet file, through `yaml` when there is one.
  StatusOr<YAML::Node> loadYaml(const YamlSource& source);
  // An actor's puppet, through `puppets` when there is one.
  StatusOr<Puppet> loadPuppet(FileSystem& fs, const std::string& path);
};

// Where the scene parser gets an actor's puppet from, when not from parsePuppetFile itself
// (the fuzz harness keeps the shipped puppet it built once).
class PuppetLoader {
 public:
  virtual ~PuppetLoader() = default;
  // What parsePuppetFile(fs, path, deps) answers, with the same files added to deps.files.
  virtual StatusOr<Puppet> load(FileSystem& fs, const std::string& path, ParseDeps& deps) = 0;
};

// Resolves `relative` against the folder of `fromFile`, lexically normalised.
std::string resolveRelative(const std::string& fromFile, const std::string& relative);

// Parses puppets/<name>/puppet.yaml. Errors are bad-input Statuses with file:line:col, except
// that a file which cannot be read (missing, not a regular file, too large) is an I/O error.
// Reads the `image` of a part or scene object: checks the file, traces its pieces of hide
// (refusing an image with none), records it and its hash. Errors are located at `image`.
StatusOr<TracedImage> readTracedImage(const YamlMap& map, const std::string& ownerFile, FileSystem& fs,
                                      ParseDeps& deps, std::string& path, std::string& hash);

StatusOr<Puppet> parsePuppetFile(FileSystem& fs, const std::string& path, ParseDeps& deps);

}  // namespace sp
