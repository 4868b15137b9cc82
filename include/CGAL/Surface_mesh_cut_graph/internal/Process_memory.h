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

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_PROCESS_MEMORY_H
