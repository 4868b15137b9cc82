// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_INTERNAL_ATOMIC_FILE_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_INTERNAL_ATOMIC_FILE_H

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <unistd.h>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

// Writes a file through `write(std::ostream&)` into a temporary file of the same folder, then
// renames it over `filename` (atomic on POSIX file systems), so that a failure, an exception or
// a crash never leaves a half-written output behind.
// Throws std::runtime_error if the file cannot be created, written or renamed; rethrows what
// `write` throws, after removing the temporary file.
template <class Writer>
void write_file_atomically(const std::string& filename, Writer write)
{
  namespace fs = std::filesystem;
  const fs::path target(filename);
  static std::atomic<unsigned long> counter(0);
  const std::string unique = std::to_string(static_cast<long>(::getpid())) + "-" +
    std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) + "-" +
    std::to_string(counter++);
  const fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".tmp-" + unique);
  auto remove_temporary = [&]() { std::error_code ignored; fs::remove(temporary, ignored); };
  {
    std::ofstream out(temporary, std::ios::out | std::ios::trunc);
    if(!out)
      throw std::runtime_error("cannot create '" + temporary.string() + "' to write '" + filename + "'");
    out.precision(17);
    try
    {
      write(out);
    }
    catch(...)
    {
      out.close();
      remove_temporary();
      throw;
    }
    out.close();
    if(out.fail())
    {
      remove_temporary();
      throw std::runtime_error("writing '" + filename + "' failed (disk full?)");
    }
  }
  std::error_code error;
  fs::rename(temporary, target, error);
  if(error)
  {
    remove_temporary();
    throw std::runtime_error("cannot rename the temporary file to '" + filename + "': " + error.message());
  }
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_INTERNAL_ATOMIC_FILE_H
