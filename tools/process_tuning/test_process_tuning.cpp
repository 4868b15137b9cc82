// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The interposed GOMP_parallel of process_tuning.cpp, linked into a program with libgomp: a region
// opened the way CHOLMOD opens one runs its body directly, without a team, while the thread's
// max-active-levels is 0 (omp_get_level() reads 0 there, where libgomp's own region of one thread
// reads 1), and goes to libgomp otherwise.

#include "Process_tuning.h"

#include <omp.h>

#include <gtest/gtest.h>

extern "C" void GOMP_parallel(void (*body)(void*), void* data, unsigned number_of_threads, unsigned flags);

namespace {

void record_level(void* level) { *static_cast<int*>(level) = omp_get_level(); }

TEST(Process_tuning, OneThreadRegionsSkipTheRuntime)
{
  Surface_mesh_cut_graph_tools::tune_process(nullptr); // no argv: no re-exec
  const int before = omp_get_max_active_levels();
  ASSERT_GT(before, 0);
  int level = -1;
  GOMP_parallel(record_level, &level, 1, 0);
  EXPECT_EQ(level, 1);
  omp_set_max_active_levels(0);
  GOMP_parallel(record_level, &level, 4, 0);
  EXPECT_EQ(level, 0);
  omp_set_max_active_levels(before);
  GOMP_parallel(record_level, &level, 1, 0);
  EXPECT_EQ(level, 1);
}

// A region of several threads outside a serial setting still gets its team.
TEST(Process_tuning, OtherRegionsKeepTheirTeam)
{
  int threads = 0;
  GOMP_parallel([](void* count) {
    if(omp_get_thread_num() == 0) *static_cast<int*>(count) = omp_get_num_threads();
  }, &threads, 2, 0);
  EXPECT_EQ(threads, 2);
}

} // namespace
