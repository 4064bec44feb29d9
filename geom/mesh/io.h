#pragma once
// fishbone's own mesh readers and writers: OBJ, OFF, PLY (ascii and binary) and STL (ascii and
// binary), exact to the last bit where the format allows (docs/mesh-io.md).
//
// OpenMesh's IO goes through single precision and writes 6 digits; these do not. OBJ, OFF and
// ascii PLY write every coordinate with the shortest text that reads back as the same double
// (geom/mesh/number_format.h); binary PLY writes IEEE doubles. So write -> read gives the written
// doubles bit for bit and write -> read -> write gives the same bytes. STL is single precision
// by format: coordinates are rounded to float on write and STL vertices are welded on read.
//
// Every load is validated on the indexed triangle list before the Mesh is built
// (geom/mesh/validate.h): a file that cannot be used throws MeshFileError naming the file and the
// line; a usable file with defects is repaired into a 2-manifold Mesh and the defects come back
// as warnings. Every write goes to a temporary file in the target folder that is then renamed,
// so a failed write leaves neither a partial file nor a temporary one.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/mesh.h"
#include "geom/mesh/output_files.h"
#include "geom/mesh/validate.h"

namespace fishbone::geom {

enum class MeshFormat { obj, off, ply, stl };

// The format named by the file's extension (".obj", ".off", ".ply", ".stl", any case);
// empty for any other extension.
std::optional<MeshFormat> format_from_extension(const std::filesystem::path& path);

// "obj", "off", "ply" or "stl".
std::string_view format_name(MeshFormat format);

struct ReadOptions {
  // STL only: vertices closer than this (Euclidean distance, model units) are merged into the
  // earliest such vertex in file order. 0 merges exactly equal points only.
  double weld_tolerance = 0;
  // Every warning becomes a MeshFileError (line 0), so only a defect-free file loads.
  bool strict = false;
};

// mesh: a valid 2-manifold, possibly with boundary; report: see ValidationReport; warnings:
// what was wrong and what was done, one line each (empty for a clean, closed, connected mesh).
using LoadedMesh = BuiltMesh;

// Reads a mesh file; the format follows the extension, ascii/binary is detected.
// Throws MeshFileError(path, line, message) for a missing or unreadable file, a folder, a
// device or FIFO (see read_input_file), an unknown extension, a syntax error, an index out of
// range, a non-finite coordinate, a file shorter than its header promises (counts in a header are
// never trusted for memory: reservations are bounded by what the file's size can hold), and (with
// `strict`) any warning. Line 0 for binary data. Throws GeometryError for a negative or non-finite
// weld_tolerance.
LoadedMesh read_mesh(const std::filesystem::path& path, const ReadOptions& options = {});

// The whole of a regular file, as read_mesh reads it. Throws MeshFileError(path, 0, reason) for
// a missing or unreadable file, a folder ("cannot read file (it is a folder)") and anything
// that is not a regular file: a device, a FIFO, a socket ("cannot read file (not a regular
// file)"), which is refused without waiting for a writer or reading without end.
std::string read_input_file(const std::filesystem::path& path);

// Same as read_mesh for bytes already in memory; `display_name` stands for the path in errors.
LoadedMesh read_mesh_from_string(std::string_view bytes, MeshFormat format,
                                 std::string_view display_name, const ReadOptions& options = {});

struct WriteOptions {
  // Provenance text, possibly several lines, written as comments where the format has them:
  // OBJ/OFF "# " lines, PLY "comment " lines; STL keeps the first line only, truncated to 80
  // bytes (ascii: "solid <line>", binary: the 80-byte header). Never add timestamps.
  std::string comment;
  // PLY: binary_little_endian (true) or ascii; STL: binary (true) or ascii. OBJ/OFF ignore it.
  bool binary = true;
};

// The file's bytes. Same mesh and options -> same bytes. Deleted elements are left out and the
// others renumbered in index order. Throws GeometryError for a non-finite coordinate.
std::string format_mesh(const Mesh& mesh, MeshFormat format, const WriteOptions& options = {});

// The text of a file's vertex and face lines from the last write, kept for the next write of the
// same output (stdlib's file host keeps one per output path: a replay saves a mesh that shares
// most of its elements with the last one). The text formats (OBJ, OFF, ascii PLY) format their
// lines in chunks of 4096 elements; a chunk whose elements (the points' doubles, or the corners'
// indices) are bit for bit those a kept chunk was made from is written from the kept text. A
// line's text is a function of its element alone, so the bytes are format_mesh's whatever the
// cache holds: it never decides what is written, only whether it is formatted again. Binary
// formats do not use it.
struct FormatCache {
  struct Lines {
    std::string kind;                // the lines' keyword and index offset
    std::vector<std::string> input;  // per chunk: the bytes of its elements
    std::vector<std::string> text;   // per chunk: its lines
  };
  Lines points, triangles;
};

// The same bytes as format_mesh, handed to `write` in pieces, in order: binary PLY and binary
// STL in pieces of at most 64 KiB from one reused buffer, the text formats by chunks of 4096
// lines (from `cache` where it has them, see FormatCache), ascii STL whole. Throws GeometryError
// as format_mesh does, possibly after some pieces were written.
void format_mesh_to(const Mesh& mesh, MeshFormat format, const WriteOptions& options,
                    const ChunkWriter& write, FormatCache* cache = nullptr);

// Throws the GeometryError format_mesh throws for a non-finite coordinate, without formatting
// anything. OBJ, OFF and PLY have no other error; STL also refuses coordinates beyond float range.
void check_finite_points(const Mesh& mesh);

// format_mesh_to into the file named by `path` (format from its extension), written atomically.
// Throws MeshFileError for an unknown extension, a non-finite coordinate or a failed write.
void write_mesh(const Mesh& mesh, const std::filesystem::path& path,
                const WriteOptions& options = {});

// Writes `bytes` to a new temporary file in path's folder and renames it onto `path`
// (write_files_atomically in geom/mesh/output_files.h, for one file). On any failure (missing
// folder, no permission, disk full, `path` is a folder, a name too long) no temporary file is
// left and an existing file at `path` is untouched; throws MeshFileError(path, 0, reason).
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace fishbone::geom
