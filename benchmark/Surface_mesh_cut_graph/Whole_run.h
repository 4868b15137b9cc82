// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole cut_graph run as a user runs it (the program on a mesh file, writing its files), and
// the floor it is measured against: one sparse Cholesky factorization + solve of the same mesh's
// cotangent Laplacian, in the benchmark's process.

#ifndef SURFACE_MESH_CUT_GRAPH_BENCHMARK_WHOLE_RUN_H
#define SURFACE_MESH_CUT_GRAPH_BENCHMARK_WHOLE_RUN_H

#include <CGAL/Surface_mesh_cut_graph/internal/Cotangent_laplacian.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Sparse_linear_solvers.h>
#include <CGAL/boost/graph/helpers.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

extern char** environ;

namespace Surface_mesh_cut_graph_benchmark {

/// What one run of a program gave: its exit code (-1 if it could not be started or was killed),
/// wall time, CPU times (user, system) and the text of the report file it wrote (empty if none).
struct Program_run
{
  int exit_code = -1;
  double wall_milliseconds = 0.;
  double user_seconds = 0.;
  double system_seconds = 0.;
  std::string report;
};

/// Runs `program` with `arguments` (standard output to /dev/null, standard error kept), waits for
/// it, and reads `report_path` afterwards. The peak memory is the program's own figure (its
/// report): the kernel's figure for a spawned child also counts the parent's pages at the spawn.
inline Program_run run_program(const std::string& program, const std::vector<std::string>& arguments,
                               const std::string& report_path)
{
  Program_run run;
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for(const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if(spawned != 0) return run;
  int status = 0;
  struct rusage usage;
  if(wait4(pid, &status, 0, &usage) != pid) return run;
  run.wall_milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  run.user_seconds = double(usage.ru_utime.tv_sec) + 1e-6 * double(usage.ru_utime.tv_usec);
  run.system_seconds = double(usage.ru_stime.tv_sec) + 1e-6 * double(usage.ru_stime.tv_usec);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(report_path);
  run.report.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return run;
}

/// The number of member `key` of the first object named `object` in a JSON text written by the
/// cut_graph program (keys in the order written, numbers unquoted); NaN if there is none.
inline double report_number(const std::string& report, const std::string& object, const std::string& key)
{
  const std::size_t scope = report.find("\"" + object + "\"");
  if(scope == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t end = report.find('}', scope);
  const std::size_t at = report.find("\"" + key + "\"", scope);
  if(at == std::string::npos || at > end) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t colon = report.find(':', at);
  return std::strtod(report.c_str() + colon + 1, nullptr);
}

/// The exponent e of time = c n^e through two measurements.
inline double growth_exponent(double time_a, double size_a, double time_b, double size_b)
{
  return std::log(time_b / time_a) / std::log(size_b / size_a);
}

/// Wall milliseconds of one sparse Cholesky factorization (symbolic analysis included) + one solve
/// of the cotangent Laplacian of `tm`, shifted by a small multiple of its lumped masses so that it
/// is positive definite (a closed mesh's Laplacian is singular), through the solver the package uses.
template <class TriangleMesh>
double cholesky_floor_milliseconds(const TriangleMesh& tm)
{
  namespace SMCG = CGAL::Surface_mesh_cut_graph;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm);
  const auto vpm = get(CGAL::vertex_point, tm);
  const SMCG::internal::Sparse_matrix L = SMCG::internal::cotangent_stiffness_matrix(tm, vpm, vim);
  const Eigen::VectorXd area = SMCG::internal::lumped_vertex_areas(tm, vpm, vim);
  const SMCG::internal::Sparse_matrix A =
    L + (1e-6 * L.diagonal().sum() / area.sum()) * SMCG::internal::diagonal_matrix(area);
  const auto start = std::chrono::steady_clock::now();
  SMCG::internal::Symmetric_sparse_solver solver;
  solver.compute(A);
  const Eigen::VectorXd x = solver.solve(area);
  const double milliseconds =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if(!std::isfinite(x.sum())) return std::numeric_limits<double>::quiet_NaN();
  return milliseconds;
}

} // namespace Surface_mesh_cut_graph_benchmark

#endif // SURFACE_MESH_CUT_GRAPH_BENCHMARK_WHOLE_RUN_H
