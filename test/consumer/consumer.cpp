// Copyright (c) 2026 The Surface_mesh_cut_graph authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A user's program: the smallest eigenpairs of the Laplacian of a mesh (a sparse Cholesky
// factorization: CHOLMOD when the package found it, Eigen's otherwise). Fails unless lambda_1 is 0
// with a constant eigenvector and lambda_2 is positive (a connected mesh).
// Usage: consumer MESH

#include <CGAL/Surface_mesh_cut_graph/scalar_functions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <iostream>

int main(int argc, char** argv)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
  CGAL::Surface_mesh<Kernel::Point_3> mesh;
  if(argc != 2 || !CGAL::IO::read_polygon_mesh(argv[1], mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "usage: consumer MESH (a triangle mesh)\n";
    return 2;
  }
  const CGAL::Surface_mesh_cut_graph::Laplacian_spectrum spectrum =
      CGAL::Surface_mesh_cut_graph::laplacian_spectrum(mesh, 2);
  const std::vector<double>& constant = spectrum.eigenvectors[0];
  const auto range = std::minmax_element(constant.begin(), constant.end());
  std::cout << "lambda_1 = " << spectrum.eigenvalues[0] << ", lambda_2 = " << spectrum.eigenvalues[1] << "\n";
  const bool valid = std::abs(spectrum.eigenvalues[0]) < 1e-8 * spectrum.eigenvalues[1] &&
                     *range.second - *range.first < 1e-8 * std::abs(*range.second) && spectrum.eigenvalues[1] > 0;
  if(!valid) std::cerr << "consumer: not the spectrum of a connected mesh\n";
  return valid ? 0 : 1;
}
