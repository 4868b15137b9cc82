// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "Process_tuning.h"

#include <cstdlib> // defines __GLIBC__ with glibc

#if defined(SMCG_TUNE_PROCESS) && defined(__GLIBC__) && defined(__linux__)
#define SMCG_TUNE_THIS_PROCESS 1
#include <dlfcn.h>
#include <malloc.h>
#include <unistd.h>

#include <fstream>
#include <string>
#endif

namespace Surface_mesh_cut_graph_tools {

#ifdef SMCG_TUNE_THIS_PROCESS
namespace {

void restart_with_huge_pages(char** argv)
{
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
}

// By default blocks above 128 KiB are mapped afresh and returned on free, so every factorization
// pays a page fault on each first touch of its fronts and factors.
void keep_freed_memory_for_reuse()
{
  if(std::getenv("SMCG_DEFAULT_MALLOC")) return;
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 16 << 20);
}

} // namespace
#endif

void tune_process(char** argv)
{
#ifdef SMCG_TUNE_THIS_PROCESS
  restart_with_huge_pages(argv);
  keep_freed_memory_for_reuse();
#else
  (void)argv;
#endif
}

} // namespace Surface_mesh_cut_graph_tools

#ifdef SMCG_TUNE_THIS_PROCESS
// GCC's entry point for an OpenMP parallel region, interposed (the program's definition comes before
// libgomp's). A region opened while the calling thread's max-active-levels is 0 would run on that
// thread alone: its body then runs directly, as a region of one thread without a team
// (omp_get_level() reads 0 inside). Every other region goes to libgomp's GOMP_parallel. Why: the
// library keeps CHOLMOD's regions on the calling thread (internal::Serial_openmp_scope sets
// max-active-levels 0), and libgomp ends every region, even a one-thread one, with a futex system
// call; CHOLMOD's supernodal factorization opens a few regions per supernode.
extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned number_of_threads, unsigned flags)
{
  typedef void (*Entry)(void (*)(void*), void*, unsigned, unsigned);
  typedef int (*Query)();
  static const Entry libgomp = reinterpret_cast<Entry>(dlsym(RTLD_NEXT, "GOMP_parallel"));
  static const Query max_active_levels = reinterpret_cast<Query>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
  if(libgomp == nullptr || max_active_levels == nullptr || max_active_levels() == 0)
  {
    body(data);
    return;
  }
  libgomp(body, data, number_of_threads, flags);
}
#endif
