// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_UNION_FIND_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_UNION_FIND_H

// The package's one union-find, over indices 0..n-1. The root of a set is its smallest index (the
// larger root is linked below the smaller), so one increasing pass numbers the sets in the order of
// their first index (`relabel_classes`). The free functions work on the caller's container of
// parents (any random-access container of unsigned integers, such as a large temporary array);
// `Union_find` holds its own. With path halving and linking by index a sequence of m operations on
// n elements costs O(m log n) at most, and about O(m) in practice.

#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

/// The root of `x`. \pre `parent` holds a forest over 0..parent.size()-1 and `x < parent.size()`.
template <class Parents, class Index>
Index find_root(Parents& parent, Index x)
{
  while(parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

/// Joins the sets of `a` and `b`, the smaller root becoming the root of both.
template <class Parents, class Index>
void unite_sets(Parents& parent, Index a, Index b)
{
  a = find_root(parent, a);
  b = find_root(parent, b);
  if(a < b) parent[b] = a;
  else if(b < a) parent[a] = b;
}

/// Replaces every entry by the number of its set, the sets numbered in the order of their smallest
/// index; returns the number of sets. O(n). \pre every root is the smallest index of its set
/// (`unite_sets` keeps that).
template <class Parents>
typename Parents::value_type relabel_classes(Parents& parent)
{
  typedef typename Parents::value_type Index;
  Index count = 0;
  for(Index x = 0; x < parent.size(); ++x)
  {
    const Index p = parent[x];
    parent[x] = (p == x) ? count++ : parent[p];
  }
  return count;
}

/// A union-find over 0..size()-1 that holds its parents.
class Union_find
{
public:
  /// `n` singletons.
  explicit Union_find(std::size_t n = 0) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  /// Adds a singleton; returns its index.
  std::size_t add()
  {
    parent_.push_back(parent_.size());
    return parent_.size() - 1;
  }
  /// The root of `i`, the smallest index of its set.
  std::size_t find(std::size_t i) { return find_root(parent_, i); }
  /// Joins the sets of `a` and `b`; returns whether they were different.
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if(a == b) return false;
    unite_sets(parent_, a, b);
    return true;
  }
  /// The number of elements.
  std::size_t size() const { return parent_.size(); }
  /// The number of sets. O(n).
  std::size_t number_of_classes()
  {
    std::size_t count = 0;
    for(std::size_t i = 0; i < parent_.size(); ++i)
      if(find(i) == i) ++count;
    return count;
  }

private:
  std::vector<std::size_t> parent_;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_INTERNAL_UNION_FIND_H
