#include "stdlib/file_host.h"
#include "stdlib/picture.h"

#include <fmt/format.h>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <system_error>

#include "geom/mesh/errors.h"
#include "geom/mesh/io.h"
#include "geom/mesh/output_files.h"
#include "lang/json.h"
#include "lang/report.h"
#include "stdlib/objects.h"

namespace fishbone::stdlib {

FileEffectHost::FileEffectHost(FileHostOptions options, std::ostream& out)
    : options_(std::move(options)),
      out_(out),
      format_caches_(options_.format_caches ? options_.format_caches
                                            : std::make_shared<FormatCaches>()),
      render_caches_(options_.render_caches) {}

std::filesystem::path FileEffectHost::output_path(const std::string& path,
                                                  const lang::EffectContext& context) const {
  std::filesystem::path file(path);
  const std::filesystem::path base = options_.output_folder.empty()
                                         ? std::filesystem::path(context.script_folder)
                                         : options_.output_folder;
  if (file.is_relative()) file = base / file;
  file = file.lexically_normal();
  // Confined to the output folder (or a folder allowed by --allow-path): a script cannot write
  // over ../../something or an absolute path.
  if (!lang::path_is_within(file.string(), base.string(), options_.limits.files))
    throw geom::ArgumentError(
        "path",
        lang::outside_message("a script writes",
                              options_.output_folder.empty() ? "its folder" : "the output folder",
                              base.string(), path));
  return file;
}

void FileEffectHost::stage(StagedFile file) {
  // A later statement writing the same file replaces the earlier one.
  std::erase_if(staged_, [&](const StagedFile& staged) { return staged.path == file.path; });
  staged_.push_back(std::move(file));
}

void FileEffectHost::save(const lang::Value& value, const std::string& path,
                          const lang::EffectContext& context) {
  std::filesystem::path file = output_path(path, context);
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (auto mesh = value.as<MeshObject>()) {
    const auto format = geom::format_from_extension(file);
    if (!format)
      throw geom::ArgumentError("path",
                                fmt::format("a mesh is saved as .obj, .off, .ply or .stl, not '{}'",
                                            file.filename().string()));
    geom::WriteOptions write;
    write.comment = options_.provenance;
    if (*format == geom::MeshFormat::stl) {  // its float range is checked by formatting it
      stage({std::move(file), geom::format_mesh(mesh->mesh(), *format, write)});
      return;
    }
    geom::check_finite_points(mesh->mesh());  // the one error the others have: found here
    stage({std::move(file), {}, std::move(mesh), *format, std::move(write)});
    return;
  }
  if (extension != ".json")
    throw geom::ArgumentError(
        "path", fmt::format("{} is saved as .json, not '{}'",
                            lang::with_article(lang::type_name(value)), file.filename().string()));
  stage({std::move(file), lang::to_json(value, 2, options_.limits.string_bytes) + "\n"});
}

void FileEffectHost::render(const lang::Value& value, const std::string& path,
                            const lang::EffectContext& context) {
  auto mesh = value.as<MeshObject>();
  auto picture = value.as<PictureObject>();
  if (!mesh && !picture)
    throw geom::ArgumentError("value", fmt::format("render draws a mesh or a picture, not {}",
                                                   lang::with_article(lang::type_name(value))));
  std::filesystem::path file = output_path(path, context);
  std::string extension = file.extension().string();
  if (extension != ".png" && extension != ".PNG")
    throw geom::ArgumentError(
        "path", "render writes a .png picture, not '" + file.filename().string() + "'");
  std::vector<std::uint8_t> png;
  if (picture) {
    png = geom::encode_png(picture->draw(options_.render));
  } else if (!render_caches_) {
    png = geom::encode_png(geom::render(mesh->mesh(), options_.render));
  } else {
    PictureCache& cache = (*render_caches_)[file];
    png = geom::encode_png(geom::render(mesh->mesh(), options_.render, cache.render), cache.png);
  }
  stage({std::move(file), std::string(png.begin(), png.end())});
}

void FileEffectHost::report(const std::vector<lang::ReportItem>& items,
                            const lang::EffectContext&) {
  reports_.push_back(lang::format_report(items));
}

void FileEffectHost::commit() {
  written_.clear();
  // The caches of files not written this time are dropped (they would only hold memory).
  std::erase_if(*format_caches_, [&](const auto& entry) {
    return std::none_of(staged_.begin(), staged_.end(), [&](const StagedFile& file) {
      return file.mesh && file.path == entry.first;
    });
  });
  if (render_caches_)
    std::erase_if(*render_caches_, [&](const auto& entry) {
      return std::none_of(staged_.begin(), staged_.end(),
                          [&](const StagedFile& file) { return file.path == entry.first; });
    });
  std::vector<geom::OutputFile> files;
  for (const auto& file : staged_) {
    if (!file.mesh) {
      files.push_back({file.path, file.bytes});
      continue;
    }
    geom::FormatCache* cache = &(*format_caches_)[file.path];
    files.push_back({file.path, {}, [&file, cache](const geom::ChunkWriter& write) {
                       geom::format_mesh_to(file.mesh->mesh(), file.format, file.write, write,
                                            cache);
                     }});
  }
  try {
    geom::write_files_atomically(files);
  } catch (...) {
    staged_.clear();
    reports_.clear();
    throw;
  }
  for (const auto& file : staged_) written_.push_back(file.path);
  for (const auto& text : reports_) out_ << text;
  if (!options_.quiet)
    for (const auto& path : written_) out_ << "wrote " << path.string() << '\n';
  staged_.clear();
  reports_.clear();
}

void FileEffectHost::rollback() {
  staged_.clear();
  reports_.clear();
}

}  // namespace fishbone::stdlib
