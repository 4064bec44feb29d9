#pragma once
// The effect host of `fishbone run` and the REPL: `save`, `render` and `report` statements.
// Outputs are staged in memory while the effects run and written only on commit, all or none
// (geom::write_files_atomically: exclusive temporaries, then renames that a failure undoes), so
// a failing run leaves no file behind and a failed write leaves every old file as it was.
//
// A mesh saved as OBJ, OFF or PLY is checked when it is saved and written straight from the mesh
// on commit, in pieces, without a copy of the file in memory; the host keeps the text formats'
// lines per output path (geom::FormatCache) for the next commit, so a replay that saves a mesh
// sharing most of its elements with the last one formats only the chunks that changed.
//
// Output paths: relative paths are relative to the output folder when one is given (--out),
// otherwise to the script's folder. Mesh files carry the provenance text as a comment where the
// format allows it; nothing written depends on the clock.

#include <filesystem>
#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "geom/mesh/io.h"
#include "geom/render/render.h"
#include "lang/effects.h"
#include "lang/limits.h"

namespace fishbone::stdlib {

// The text formats' chunks of the last commit's mesh files, by output path (geom::FormatCache). A
// caller that makes a host per run (watch, the REPL) keeps one and gives it to every host, so each
// run's writes reuse the last run's; a host without one keeps its own.
using FormatCaches = std::map<std::filesystem::path, geom::FormatCache>;

// The last pictures of meshes, by output path: the renderer's and the PNG encoder's caches
// (geom::RenderCache, geom::PngCache: a replay whose mesh changed in a few places draws only the
// tiles it changed and compresses only around the rows they changed, with the bytes of a full
// picture). Given by the callers that run a script again (watch, the REPL); a host without one
// renders each picture whole and keeps nothing (a single run draws each path once: keeping the
// faces' records would only cost it time and memory).
struct PictureCache {
  geom::RenderCache render;
  geom::PngCache png;
};
using RenderCaches = std::map<std::filesystem::path, PictureCache>;

struct FileHostOptions {
  std::filesystem::path output_folder;  // empty: outputs are relative to the script's folder
  std::string provenance;               // comment for mesh files (script hash, parameters, version)
  geom::RenderOptions render;           // how `render` draws (the renderer's defaults)
  bool quiet = false;                   // no "wrote ..." lines
  lang::ResourceLimits limits;          // string_bytes bounds a JSON text
  std::shared_ptr<FormatCaches> format_caches;  // shared across hosts; null: the host's own
  std::shared_ptr<RenderCaches> render_caches;  // shared across hosts; null: no picture cache
};

class FileEffectHost : public lang::EffectHost {
 public:
  // Reports and "wrote ..." lines go to `out`.
  FileEffectHost(FileHostOptions options, std::ostream& out);

  void save(const lang::Value& value, const std::string& path,
            const lang::EffectContext& context) override;
  void render(const lang::Value& value, const std::string& path,
              const lang::EffectContext& context) override;
  void report(const std::vector<lang::ReportItem>& items,
              const lang::EffectContext& context) override;
  // Writes every staged file, all or none, and prints the reports. Throws geom::MeshFileError
  // when a file cannot be written; no temporary file is left then and no output changed.
  void commit() override;
  void rollback() override;

  // The files the last commit wrote, in statement order.
  const std::vector<std::filesystem::path>& written() const { return written_; }

 private:
  struct StagedFile {
    std::filesystem::path path;
    std::string bytes;
    // Or a mesh written on commit (format_mesh_to), with these options.
    std::shared_ptr<const class MeshObject> mesh = nullptr;
    geom::MeshFormat format = geom::MeshFormat::obj;
    geom::WriteOptions write = {};
  };
  std::filesystem::path output_path(const std::string& path,
                                    const lang::EffectContext& context) const;
  void stage(StagedFile file);

  FileHostOptions options_;
  std::ostream& out_;
  std::vector<StagedFile> staged_;
  std::vector<std::string> reports_;
  std::vector<std::filesystem::path> written_;
  std::shared_ptr<FormatCaches> format_caches_;  // of the last commit's files
  std::shared_ptr<RenderCaches> render_caches_;  // of the last pictures rendered, or null
};

}  // namespace fishbone::stdlib
