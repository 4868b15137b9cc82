// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// GCC's entry point for an OpenMP parallel region, interposed: inside an
// internal::Serial_openmp_scope the region's body runs directly on the calling thread, as a region
// of one thread without a team; everywhere else the region goes to libgomp's GOMP_parallel. Why:
// see Serial_openmp_scope.h. The package's CMake target compiles this file into every program that
// links it (one definition per program: a program that links the target into two of its own shared
// libraries gets the first one loaded, which is just as good).

#include <CGAL/Surface_mesh_cut_graph/internal/Serial_openmp_scope.h>

#include <dlfcn.h>

extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned number_of_threads, unsigned flags)
{
  typedef void (*Entry)(void (*)(void*), void*, unsigned, unsigned);
  static const Entry libgomp = reinterpret_cast<Entry>(dlsym(RTLD_NEXT, "GOMP_parallel"));
  if(CGAL::Surface_mesh_cut_graph::internal::Serial_openmp_scope::is_active() || libgomp == nullptr)
  {
    body(data);
    return;
  }
  libgomp(body, data, number_of_threads, flags);
}
