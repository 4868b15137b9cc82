// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A process-wide memory setting for the programs of the package (the command-line tool and the
// benchmarks). The library itself never calls it: how a process allocates is its owner's choice.

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_PROCESS_MEMORY_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_PROCESS_MEMORY_H

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <unistd.h>
#endif

#include <cstdlib>
#include <fstream>
#include <string>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// Makes glibc's malloc keep freed memory and serve large blocks from its heap, so that the second
/// and later sparse factorizations of a run (embedding, re-embeddings, unfolding: each allocates
/// and frees tens of megabytes) reuse pages that are already mapped. By default blocks above
/// 128 KiB are mapped afresh and returned on free, and every first touch of a page is a page fault:
/// about 20 microseconds each on the virtual machines measured here, which made a 10k-vertex
/// factorization 2-3x slower. No effect outside glibc. Cost: the process keeps its peak heap.
inline void keep_freed_memory_for_reuse()
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 16 << 20);
#endif
}

/// Runs the program again, once, with glibc's malloc asking the kernel for transparent huge pages
/// (the `glibc.malloc.hugetlb=1` tunable, glibc 2.35 and later, which can only be set in the
/// environment before the program starts), when the kernel offers them on request
/// (/sys/kernel/mm/transparent_hugepage/enabled is `madvise` or `always`). Large meshes touch
/// gigabytes of fresh memory (factors, copies of the mesh); with 4 KiB pages every first touch is a
/// page fault, and on the virtual machines measured here (2026-12-13) those faults were a quarter
/// of a genus-10 run at 1M vertices: 14.3 s with 4 KiB pages, 10.7 s with huge pages. Call it
/// first in `main`, with main's argv. Does nothing if the tunable is already set, if
/// SMCG_DEFAULT_MALLOC is set, outside Linux with glibc, or if the program cannot be executed
/// again (it then carries on as it is).
inline void restart_with_huge_pages(char** argv)
{
#if defined(__GLIBC__) && defined(__linux__)
  if(argv == nullptr || argv[0] == nullptr || std::getenv("SMCG_DEFAULT_MALLOC")) return;
  const char* current = std::getenv("GLIBC_TUNABLES");
  std::string tunables = current ? current : "";
  if(tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;
  std::ifstream policy("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  if(!std::getline(policy, modes) || modes.find("[never]") != std::string::npos) return;
  const std::string previous = tunables;
  tunables += (tunables.empty() ? "" : ":") + std::string("glibc.malloc.hugetlb=1");
  if(setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  // Still here: exec failed. Restore the environment the program was started with.
  if(current) setenv("GLIBC_TUNABLES", previous.c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
#else
  (void)argv;
#endif
}

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_PROCESS_MEMORY_H
