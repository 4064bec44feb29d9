#include "stdlib/file_host.h"
#include "stdlib/picture.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <ostream>
#include <system_error>

#include "geom/mesh/errors.h"
#include "geom/mesh/io.h"
#include "lang/json.h"
#include "lang/report.h"
#include "stdlib/objects.h"

namespace fishbone::stdlib {

FileEffectHost::FileEffectHost(FileHostOptions options, std::ostream& out)
    : options_(std::move(options)), out_(out) {}

std::filesystem::path FileEffectHost::output_path(const std::string& path,
                                                  const lang::EffectContext& context) const {
  std::filesystem::path file(path);
  if (file.is_relative()) {
    const std::filesystem::path base = options_.output_folder.empty()
                                           ? std::filesystem::path(context.script_folder)
                                           : options_.output_folder;
    file = base / file;
  }
  return file.lexically_normal();
}

void FileEffectHost::stage(std::filesystem::path path, std::string bytes) {
  // A later statement writing the same file replaces the earlier one.
  std::erase_if(staged_, [&](const StagedFile& file) { return file.path == path; });
  staged_.push_back({std::move(path), std::move(bytes)});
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
      throw geom::ArgumentError("path", fmt::format(
          "a mesh is saved as .obj, .off, .ply or .stl, not '{}'", file.filename().string()));
    geom::WriteOptions write;
    write.comment = options_.provenance;
    stage(std::move(file), geom::format_mesh(mesh->mesh(), *format, write));
    return;
  }
  if (extension != ".json")
    throw geom::ArgumentError("path", fmt::format("{} is saved as .json, not '{}'",
                                            lang::with_article(lang::type_name(value)),
                                            file.filename().string()));
  stage(std::move(file), lang::to_json(value) + "\n");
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
    throw geom::ArgumentError("path", "render writes a .png picture, not '" + file.filename().string() + "'");
  const std::vector<std::uint8_t> png =
      geom::encode_png(picture ? picture->draw(options_.render) : geom::render(mesh->mesh(), options_.render));
  stage(std::move(file), std::string(png.begin(), png.end()));
}

void FileEffectHost::report(const std::vector<lang::ReportItem>& items,
                            const lang::EffectContext&) {
  reports_.push_back(lang::format_report(items));
}

namespace {

std::filesystem::path temporary_name(const std::filesystem::path& path, std::size_t index) {
  return path.parent_path() / fmt::format(".{}.fishbone-{}.tmp", path.filename().string(), index);
}

void write_temporary(const std::filesystem::path& temporary, const std::filesystem::path& path,
                     const std::string& bytes) {
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file)
    throw geom::MeshFileError(path.string(), 0,
                              fmt::format("cannot create file ({})", std::strerror(errno)));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::filesystem::remove(temporary);
    throw geom::MeshFileError(path.string(), 0, "cannot write file (disk full?)");
  }
}

}  // namespace

void FileEffectHost::commit() {
  written_.clear();
  std::vector<std::filesystem::path> temporaries;
  auto remove_temporaries = [&] {
    std::error_code ignored;
    for (const auto& temporary : temporaries) std::filesystem::remove(temporary, ignored);
  };
  try {
    for (std::size_t i = 0; i < staged_.size(); ++i) {
      const auto& file = staged_[i];
      if (std::filesystem::is_directory(file.path))
        throw geom::MeshFileError(file.path.string(), 0, "is a folder");
      temporaries.push_back(temporary_name(file.path, i));
      write_temporary(temporaries.back(), file.path, file.bytes);
    }
    for (std::size_t i = 0; i < staged_.size(); ++i) {
      std::error_code error;
      std::filesystem::rename(temporaries[i], staged_[i].path, error);
      if (error)
        throw geom::MeshFileError(staged_[i].path.string(), 0,
                                  "cannot rename into place (" + error.message() + ")");
      written_.push_back(staged_[i].path);
    }
  } catch (...) {
    remove_temporaries();
    staged_.clear();
    reports_.clear();
    throw;
  }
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
