// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Process-wide settings of the project's own programs (the cut_graph program and the benchmarks):
// how a process allocates and runs OpenMP regions is its owner's choice, so the library makes none.

#ifndef SURFACE_MESH_CUT_GRAPH_TOOLS_PROCESS_TUNING_H
#define SURFACE_MESH_CUT_GRAPH_TOOLS_PROCESS_TUNING_H

namespace Surface_mesh_cut_graph_tools {

/// Call first in `main`, with main's argv. Built with SMCG_TUNE_PROCESS (the CMake option), it:
/// - runs the program again, once, with glibc's malloc asking the kernel for transparent huge pages
///   (the `glibc.malloc.hugetlb=1` tunable, glibc 2.35 and later, which can only be set in the
///   environment before the program starts) when the kernel offers them on request; not if the
///   tunable is already set, if SMCG_DEFAULT_MALLOC is set, or if the program cannot be executed
///   again (it then carries on as it is). Large meshes touch gigabytes of fresh memory, and with
///   4 KiB pages every first touch is a page fault;
/// - unless SMCG_DEFAULT_MALLOC is set, makes glibc's malloc keep freed memory and serve large
///   blocks from its heap (mallopt), so that the later sparse factorizations of a run reuse pages
///   that are already mapped. Cost: the process keeps its peak heap.
/// The library of the same build then also has its one-thread OpenMP regions skip the runtime
/// (process_tuning.cpp defines GOMP_parallel). Without SMCG_TUNE_PROCESS, or outside Linux with
/// glibc, it does nothing.
void tune_process(char** argv);

} // namespace Surface_mesh_cut_graph_tools

#endif // SURFACE_MESH_CUT_GRAPH_TOOLS_PROCESS_TUNING_H
