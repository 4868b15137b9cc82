// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_POLYGONAL_SCHEMA_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_POLYGONAL_SCHEMA_H

/// \file Polygonal_schema.h
/// The polygonal schema of a cut surface (section 2.2 of Patanè, Spagnuolo, Falcidieno,
/// "Families of cut-graphs for bordered meshes with arbitrary genus"): the cyclic word of labelled
/// sides read along the single boundary of the disk M̄, and the purely combinatorial gluing of that
/// word back into a closed or bordered surface (Euler characteristic, boundaries, genus,
/// orientability), which is how the schema is checked.
///
/// Notation of a side (used by `Polygonal_schema::to_string()` and `Polygonal_schema::from_string()`):
///
/// | text    | side                                                                   |
/// |---------|------------------------------------------------------------------------|
/// | `a3`    | α_3, a piece of input boundary 3 (a free side: it is never glued)      |
/// | `g2+`   | γ_2^+, the copy of meridian 2 walked along the meridian's orientation  |
/// | `g2-`   | γ_2^-, the copy of meridian 2 walked against it                        |
/// | `G1+`   | Γ_1^+, the copy of link path 1 walked from its start to its end        |
/// | `G1-`   | Γ_1^-, the copy of link path 1 walked from its end to its start        |
///
/// Indices are printed 1-based (`Boundary_label::index + 1`), as in the paper. When a copy is split
/// into several sides (a boundary of M* reached by several link paths, a link path carrying a
/// bifurcation), each side prints its rank along the copy in the curve's direction, 0-based:
/// `g2+#1`. A meridian is a closed curve and a link path an open one unless the side says
/// otherwise with a trailing `*` (`g3+*` is a piece of an open meridian, one whose ends lie on an input
/// boundary). The paper's torus γ₁β₁γ₁⁻¹β₁⁻¹ reads `g1+ G1+ g1- G1-` once its longitude is a link path.

#include <CGAL/Surface_mesh_cut_graph/Boundary_label.h>
#include <CGAL/Surface_mesh_cut_graph/internal/Union_find.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>
#include <iterator>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_cut_graph {

/// \addtogroup PkgSurfaceMeshCutGraphCut
/// @{

/// One side of a polygonal schema: a maximal run of border halfedges of the disk that carry the
/// same `Boundary_label`.
struct Polygonal_schema_side
{
  /// What the side comes from, and which copy of its curve it is.
  Boundary_label label;
  /// Rank of this side among the sides of the same copy (same label), in the curve's direction,
  /// 0-based. A closed curve's ranks are cyclic: only their cyclic order matters.
  std::size_t piece = 0;
  /// Whether the underlying meridian or link path is a closed curve (ignored for input boundaries).
  /// `Polygonal_schema::glue()` closes up a closed meridian; for a link path it only checks that
  /// both copies agree (see there).
  bool is_on_closed_curve = false;
  /// Number of mesh edges of the side (0 for a word read from text).
  std::size_t number_of_edges = 0;
};

/// The surface obtained by gluing the paired sides of a polygonal schema.
struct Glued_surface
{
  /// Vertices of the glued complex (classes of polygon corners).
  std::size_t vertices = 0;
  /// Edges of the glued complex (classes of sides: a glued pair is one edge).
  std::size_t edges = 0;
  /// The polygon: one face.
  std::size_t faces = 1;
  /// V - E + F.
  long euler_characteristic = 0;
  /// Boundary cycles of the glued surface (made of the unpaired sides, the input boundaries).
  std::size_t boundaries = 0;
  /// Whether each glued pair has a direct and a reversed copy; `false` when both have the same orientation
  /// (as in the word `a a`).
  bool is_orientable = true;
  /// Whether every point of the glued complex has a disk or half-disk neighbourhood. A word read
  /// from a valid cut always glues to a manifold; `false` flags a malformed word.
  bool is_manifold = true;
  /// Orientable genus `(2 - χ - b) / 2`, or, for a non-orientable surface, the number of cross-caps
  /// `2 - χ - b`.
  long genus = 0;
};

namespace internal {

inline bool same_curve_copy(const Boundary_label& a, const Boundary_label& b)
{
  return a.kind == b.kind && a.index == b.index && a.is_reversed == b.is_reversed;
}

inline Boundary_label make_label(Boundary_label::Kind kind, std::size_t index, bool is_reversed)
{
  Boundary_label label;
  label.kind = kind;
  label.index = index;
  label.is_reversed = is_reversed;
  return label;
}

inline bool default_closedness(Boundary_label::Kind kind) { return kind == Boundary_label::meridian; }

// Exact rational position in [0, 1] along a curve: split points of two copies are compared exactly.
struct Curve_position
{
  long numerator;
  long denominator;
  bool operator<(const Curve_position& other) const
  { return numerator * other.denominator < other.numerator * denominator; }
  bool operator==(const Curve_position& other) const
  { return numerator * other.denominator == other.numerator * denominator; }
};

typedef Union_find Schema_union_find;

inline std::string side_to_string(const Polygonal_schema_side& side, bool print_piece)
{
  std::string text;
  switch(side.label.kind)
  {
  case Boundary_label::input_boundary: text = "a"; break;
  case Boundary_label::meridian: text = "g"; break;
  case Boundary_label::link_path: text = "G"; break;
  }
  text += std::to_string(side.label.index + 1);
  if(side.label.kind != Boundary_label::input_boundary)
    text += side.label.is_reversed ? "-" : "+";
  if(print_piece)
    text += "#" + std::to_string(side.piece);
  if(side.label.kind != Boundary_label::input_boundary &&
     side.is_on_closed_curve != default_closedness(side.label.kind))
    text += "*";
  return text;
}

// Sort key used to choose the canonical rotation of a word.
inline std::tuple<int, std::size_t, int, std::size_t> side_key(const Polygonal_schema_side& side)
{
  return std::make_tuple(static_cast<int>(side.label.kind), side.label.index,
                         side.label.is_reversed ? 1 : 0, side.piece);
}

// Number of sides of each copy (kind, index, is_reversed) of a word.
inline std::map<std::tuple<int, std::size_t, bool>, std::size_t>
count_copy_pieces(const std::vector<Polygonal_schema_side>& sides)
{
  std::map<std::tuple<int, std::size_t, bool>, std::size_t> count;
  for(const Polygonal_schema_side& side : sides)
    ++count[std::make_tuple(static_cast<int>(side.label.kind), side.label.index, side.label.is_reversed)];
  return count;
}


// The steps of `Polygonal_schema::glue()`, sharing the sides' curves and the union-finds of the
// polygon's corners: `group_curves()`, `add_curve_points()`, `walk_boundary()`, `check_links()`,
// `count_boundaries()`, then the genus.
class Schema_gluing
{
  typedef Curve_position Position;
  static constexpr std::size_t no_curve = std::size_t(-1);

  struct Curve
  {
    // Whether the curve's position 1 is its position 0: closed meridians only (see the comment
    // where it is set).
    bool is_closed = false;
    std::vector<Position> positions; // sorted split points of both copies, in [0, 1]
  };
  // A piece of the polygon's boundary between consecutive positions of its curve: its glued edge,
  // whether it is walked forward along the curve, and its end points (union-find elements).
  struct Sub_edge { std::size_t edge; bool forward; std::size_t start_vertex; std::size_t end_vertex; };

public:
  explicit Schema_gluing(const std::vector<Polygonal_schema_side>& sides)
    : sides_(sides), n_(sides.size()), curve_of_side_(n_, no_curve), pieces_of_side_(n_, 1),
      piece_of_side_(n_, 0), vertex_sets_(n_)
  {
    for(std::size_t i = 0; i < n_; ++i) piece_of_side_[i] = sides[i].piece;
  }

  // See `Polygonal_schema::glue()`.
  Glued_surface glue()
  {
    if(n_ == 0)
      throw std::invalid_argument("polygonal schema: the word is empty");
    group_curves();
    add_curve_points();
    walk_boundary();
    result_.vertices = vertex_sets_.number_of_classes();
    result_.edges = number_of_edges_;
    result_.faces = 1;
    result_.euler_characteristic = static_cast<long>(result_.vertices) - static_cast<long>(result_.edges) + 1;
    check_links();
    count_boundaries();
    const long two_minus = 2 - result_.euler_characteristic - static_cast<long>(result_.boundaries);
    if(result_.is_orientable)
    {
      if(two_minus % 2 != 0) result_.is_manifold = false;
      result_.genus = two_minus / 2;
    }
    else
      result_.genus = two_minus;
    return result_;
  }

private:
  // Groups the paired sides by curve, then splits each curve into its two copies (`add_curve()`).
  void group_curves()
  {
    std::map<std::pair<int, std::size_t>, std::vector<std::size_t> > curves;
    for(std::size_t i = 0; i < n_; ++i)
      if(sides_[i].label.kind != Boundary_label::input_boundary)
        curves[std::make_pair(static_cast<int>(sides_[i].label.kind), sides_[i].label.index)].push_back(i);
    for(const auto& curve : curves) add_curve(curve.second);
  }

  // The curve of the sides `members`: its two copies, their ranks, and its split positions.
  // \throws std::invalid_argument as `Polygonal_schema::glue()` says.
  void add_curve(const std::vector<std::size_t>& members)
  {
    const std::string name = side_to_string(sides_[members[0]], false);
    std::array<std::vector<std::size_t>, 2> copies;
    for(std::size_t i : members)
      copies[sides_[i].label.is_reversed ? 1 : 0].push_back(i);
    if(copies[0].empty() || copies[1].empty())
    {
      if(members.size() == 1)
        throw std::invalid_argument("polygonal schema: side '" + name + "' has no partner (unpaired side)");
      if(members.size() != 2)
        throw std::invalid_argument("polygonal schema: the " + std::to_string(members.size()) +
          " sides of '" + name + "' all have the same orientation: cannot tell its two copies apart");
      copies[0] = std::vector<std::size_t>(1, members[0]);
      copies[1] = std::vector<std::size_t>(1, members[1]);
      piece_of_side_[members[0]] = piece_of_side_[members[1]] = 0;
      result_.is_orientable = false;
    }
    Curve data;
    const bool closed = sides_[members[0]].is_on_closed_curve;
    for(std::size_t i : members)
      if(sides_[i].is_on_closed_curve != closed)
        throw std::invalid_argument("polygonal schema: the sides of '" + name +
                                    "' disagree on whether the curve is closed");
    // A closed link path (γ_i^+ to γ_i^-, closing into a longitude) ends at two copies of one
    // point of meridian i; the pieces of each meridian copy are placed below at r/k
    // independently, so those copies are in general different points here, and identifying the
    // link path's ends would pinch the meridian (genus one too high, a non-manifold vertex).
    // Glued as an arc, it gives the same surface up to homeomorphism. A closed meridian's pieces
    // close up on themselves, which no other side implies.
    data.is_closed = closed && sides_[members[0]].label.kind != Boundary_label::link_path;
    for(std::size_t c = 0; c < 2; ++c)
    {
      const std::size_t k = copies[c].size();
      std::vector<bool> seen(k, false);
      for(std::size_t i : copies[c])
      {
        if(piece_of_side_[i] >= k || seen[piece_of_side_[i]])
          throw std::invalid_argument("polygonal schema: the ranks of the " + std::to_string(k) +
            " sides of copy '" + side_to_string(sides_[i], false) + "' are not 0.." +
            std::to_string(k - 1));
        seen[piece_of_side_[i]] = true;
        pieces_of_side_[i] = k;
      }
      for(std::size_t r = 0; r <= k; ++r)
        data.positions.push_back(Position{static_cast<long>(r), static_cast<long>(k)});
    }
    std::sort(data.positions.begin(), data.positions.end());
    data.positions.erase(std::unique(data.positions.begin(), data.positions.end()), data.positions.end());
    for(std::size_t i : members)
      curve_of_side_[i] = curves_.size();
    curves_.push_back(data);
  }

  // Union-find elements: the n polygon corners (corner i starts side i), then the points of each
  // curve at its split positions (a closed curve's position 1 is its position 0).
  void add_curve_points()
  {
    first_point_.resize(curves_.size());
    for(std::size_t c = 0; c < curves_.size(); ++c)
    {
      first_point_[c] = vertex_sets_.size();
      const std::size_t count = curves_[c].positions.size() - (curves_[c].is_closed ? 1 : 0);
      for(std::size_t j = 0; j < count; ++j) vertex_sets_.add();
    }
  }

  std::size_t point_index(std::size_t c, std::size_t j) const
  {
    if(curves_[c].is_closed && j + 1 == curves_[c].positions.size()) j = 0;
    return first_point_[c] + j;
  }

  std::size_t position_index(std::size_t c, const Position& p) const
  {
    const std::vector<Position>& positions = curves_[c].positions;
    return static_cast<std::size_t>(std::lower_bound(positions.begin(), positions.end(), p) - positions.begin());
  }

  // Subdivides the polygon boundary: every side becomes a run of sub-edges between consecutive
  // positions of its curve, and its corners are identified with its curve's end points.
  // Glued edge ids: first the free sides, then each curve's intervals.
  void walk_boundary()
  {
    std::vector<std::size_t> first_interval(curves_.size());
    for(std::size_t c = 0; c < curves_.size(); ++c)
    {
      first_interval[c] = number_of_edges_; // shifted past the free sides below
      number_of_edges_ += curves_[c].positions.size() - 1;
    }
    for(std::size_t i = 0; i < n_; ++i)
      if(curve_of_side_[i] == no_curve) ++free_edges_;
    for(std::size_t c = 0; c < curves_.size(); ++c)
      first_interval[c] += free_edges_;
    number_of_edges_ += free_edges_;

    std::size_t next_free_edge = 0;
    for(std::size_t i = 0; i < n_; ++i)
    {
      const std::size_t start_corner = i, end_corner = (i + 1) % n_;
      const std::size_t c = curve_of_side_[i];
      if(c == no_curve)
      {
        boundary_walk_.push_back(Sub_edge{next_free_edge++, true, start_corner, end_corner});
        continue;
      }
      const long k = static_cast<long>(pieces_of_side_[i]);
      const long r = static_cast<long>(piece_of_side_[i]);
      // A '+' side is walked along the curve, a '-' side against it.
      const bool forward = !sides_[i].label.is_reversed;
      const std::size_t low = position_index(c, Position{r, k});
      const std::size_t high = position_index(c, Position{r + 1, k});
      vertex_sets_.unite(forward ? start_corner : end_corner, point_index(c, low));
      vertex_sets_.unite(forward ? end_corner : start_corner, point_index(c, high));
      std::vector<Sub_edge> run;
      for(std::size_t j = low; j < high; ++j)
        run.push_back(Sub_edge{first_interval[c] + j, forward, point_index(c, j), point_index(c, j + 1)});
      if(!forward)
      {
        std::reverse(run.begin(), run.end());
        for(Sub_edge& sub_edge : run) std::swap(sub_edge.start_vertex, sub_edge.end_vertex);
      }
      boundary_walk_.insert(boundary_walk_.end(), run.begin(), run.end());
    }
  }

  // Links of the vertices: nodes are edge ends (edge, 0 = low end / 1 = high end); each boundary
  // point between consecutive sub-edges is a wedge joining the two ends it separates. A manifold
  // has exactly one link (a circle or an arc) per vertex.
  void check_links()
  {
    Schema_union_find link_sets(2 * number_of_edges_);
    const std::size_t m = boundary_walk_.size();
    for(std::size_t t = 0; t < m; ++t)
    {
      const Sub_edge& in_edge = boundary_walk_[t];
      const Sub_edge& out_edge = boundary_walk_[(t + 1) % m];
      const std::size_t in_end = 2 * in_edge.edge + (in_edge.forward ? 1 : 0);
      const std::size_t out_end = 2 * out_edge.edge + (out_edge.forward ? 0 : 1);
      link_sets.unite(in_end, out_end);
      vertex_sets_.unite(in_edge.end_vertex, out_edge.start_vertex);
    }
    result_.is_manifold = (link_sets.number_of_classes() == result_.vertices) &&
                          (vertex_sets_.number_of_classes() == result_.vertices);
  }

  // Boundary cycles: the free sides, joined at shared vertices. A manifold boundary vertex bounds
  // exactly two free edge ends.
  void count_boundaries()
  {
    std::map<std::size_t, std::size_t> free_vertex;
    Schema_union_find boundary_sets(0);
    for(const Sub_edge& sub_edge : boundary_walk_)
    {
      if(sub_edge.edge >= free_edges_) continue;
      const std::size_t element = boundary_sets.add();
      for(std::size_t v : {vertex_sets_.find(sub_edge.start_vertex), vertex_sets_.find(sub_edge.end_vertex)})
      {
        auto found = free_vertex.find(v);
        if(found == free_vertex.end()) free_vertex.emplace(v, element);
        else boundary_sets.unite(found->second, element);
      }
    }
    result_.boundaries = boundary_sets.number_of_classes();
    std::map<std::size_t, std::size_t> free_ends;
    for(const Sub_edge& sub_edge : boundary_walk_)
      if(sub_edge.edge < free_edges_)
      {
        ++free_ends[vertex_sets_.find(sub_edge.start_vertex)];
        ++free_ends[vertex_sets_.find(sub_edge.end_vertex)];
      }
    for(const auto& v : free_ends)
      if(v.second != 2) result_.is_manifold = false;
  }

  const std::vector<Polygonal_schema_side>& sides_;
  const std::size_t n_;
  Glued_surface result_;
  std::vector<Curve> curves_;
  std::vector<std::size_t> curve_of_side_, pieces_of_side_, piece_of_side_;
  Schema_union_find vertex_sets_;
  std::vector<std::size_t> first_point_;
  std::vector<Sub_edge> boundary_walk_;
  std::size_t number_of_edges_ = 0, free_edges_ = 0;
};

} // namespace internal

/// A polygonal schema: the cyclic word of sides met when walking once around the boundary of a
/// disk M̄, rotated to a canonical start. Section 2.2 of the paper. `compute_polygonal_schema()`
/// walks along the border halfedges (for faces oriented counter-clockwise, clockwise around the
/// disk); a side's sign is the `Boundary_label::is_reversed` of its border halfedges.
class Polygonal_schema
{
public:
  /// The sides in boundary order; the word is cyclic.
  std::vector<Polygonal_schema_side> sides;

  /// Number of sides of the polygon.
  std::size_t number_of_sides() const { return sides.size(); }

  /// Rotates the word so that it starts at its lexicographically smallest rotation, with sides
  /// ordered by (kind: input boundary < meridian < link path, index, + before -, piece). Two
  /// schemas that differ by a rotation then compare equal. Returns the index (in the old word)
  /// of the new first side. Cost: O(n^2) for n sides in the worst case (words are short).
  std::size_t rotate_to_canonical_start()
  {
    const std::size_t n = sides.size();
    if(n == 0) return 0;
    std::size_t best = 0;
    for(std::size_t start = 1; start < n; ++start)
    {
      for(std::size_t k = 0; k < n; ++k)
      {
        const auto a = internal::side_key(sides[(start + k) % n]);
        const auto b = internal::side_key(sides[(best + k) % n]);
        if(a < b) { best = start; break; }
        if(b < a) break;
      }
    }
    std::rotate(sides.begin(), sides.begin() + static_cast<std::ptrdiff_t>(best), sides.end());
    return best;
  }

  /// Prints the word in the notation of `Polygonal_schema.h`, sides separated by one space, as in
  /// `a1 G1+ g1+#0 G2+ g2+ G2- g1+#1 G1-`. The rank of a piece is printed only when its copy
  /// has several sides.
  std::string to_string() const
  {
    const auto pieces = internal::count_copy_pieces(sides);
    std::string text;
    for(const Polygonal_schema_side& side : sides)
    {
      if(!text.empty()) text += ' ';
      const bool several = pieces.at(std::make_tuple(static_cast<int>(side.label.kind),
                                                     side.label.index, side.label.is_reversed)) > 1;
      text += internal::side_to_string(side, several);
    }
    return text;
  }

  /// Reads a word written in the notation of the file comment (whitespace-separated sides).
  /// The paper's inverse notation is accepted too: `g1^-1` is `g1-`, and a meridian or link path
  /// without a sign is `+`. Pieces without an explicit `#rank` are ranked in word order for a `+`
  /// copy and in reverse word order for a `-` copy (which is the order a planar boundary walk
  /// produces; for an open curve cut into several sides give the ranks explicitly).
  /// The word is kept in the given order (call `rotate_to_canonical_start()` to normalise it).
  /// \throws std::invalid_argument on a side that cannot be read or inconsistent ranks.
  static Polygonal_schema from_string(const std::string& text)
  {
    Polygonal_schema schema;
    std::vector<bool> has_rank;
    std::istringstream in(text);
    std::string token;
    while(in >> token)
    {
      Polygonal_schema_side side;
      std::size_t pos = 0;
      const char letter = token[0];
      Boundary_label::Kind kind;
      if(letter == 'a') kind = Boundary_label::input_boundary;
      else if(letter == 'g') kind = Boundary_label::meridian;
      else if(letter == 'G') kind = Boundary_label::link_path;
      else throw std::invalid_argument("polygonal schema: side '" + token + "' must start with a, g or G");
      ++pos;
      std::size_t digits = pos;
      while(digits < token.size() && std::isdigit(static_cast<unsigned char>(token[digits]))) ++digits;
      if(digits == pos)
        throw std::invalid_argument("polygonal schema: side '" + token + "' has no index");
      const std::size_t index = std::stoul(token.substr(pos, digits - pos));
      if(index == 0)
        throw std::invalid_argument("polygonal schema: side '" + token + "' has index 0 (indices are 1-based)");
      pos = digits;
      bool reversed = false, signed_side = false;
      if(token.compare(pos, 3, "^-1") == 0) { reversed = true; signed_side = true; pos += 3; }
      else if(pos < token.size() && (token[pos] == '+' || token[pos] == '-'))
      { reversed = (token[pos] == '-'); signed_side = true; ++pos; }
      bool ranked = false;
      std::size_t piece = 0;
      if(pos < token.size() && token[pos] == '#')
      {
        ++pos;
        std::size_t end = pos;
        while(end < token.size() && std::isdigit(static_cast<unsigned char>(token[end]))) ++end;
        if(end == pos)
          throw std::invalid_argument("polygonal schema: side '" + token + "' has '#' without a rank");
        piece = std::stoul(token.substr(pos, end - pos));
        ranked = true;
        pos = end;
      }
      bool toggled = false;
      if(pos < token.size() && token[pos] == '*') { toggled = true; ++pos; }
      if(pos != token.size())
        throw std::invalid_argument("polygonal schema: cannot read side '" + token + "'");
      if(kind == Boundary_label::input_boundary && signed_side)
        throw std::invalid_argument("polygonal schema: input boundary side '" + token + "' takes no sign");
      side.label = internal::make_label(kind, index - 1, reversed);
      side.piece = piece;
      side.is_on_closed_curve = internal::default_closedness(kind) != toggled;
      schema.sides.push_back(side);
      has_rank.push_back(ranked);
    }

    // Infer the ranks that were not given, copy by copy.
    std::map<std::tuple<int, std::size_t, bool>, std::vector<std::size_t> > copies;
    for(std::size_t i = 0; i < schema.sides.size(); ++i)
    {
      const Boundary_label& l = schema.sides[i].label;
      copies[std::make_tuple(static_cast<int>(l.kind), l.index, l.is_reversed)].push_back(i);
    }
    for(auto& copy : copies)
    {
      const std::vector<std::size_t>& members = copy.second;
      std::size_t ranked = 0;
      for(std::size_t i : members) ranked += has_rank[i] ? 1 : 0;
      if(ranked != 0 && ranked != members.size())
        throw std::invalid_argument("polygonal schema: some sides of '" +
          internal::side_to_string(schema.sides[members[0]], false) + "' have a '#rank' and others do not");
      if(ranked == 0)
      {
        const std::size_t k = members.size();
        for(std::size_t j = 0; j < k; ++j)
          schema.sides[members[j]].piece = std::get<2>(copy.first) ? (k - j) % k : j;
      }
    }
    return schema;
  }

  /// Glues the word back into a surface, purely combinatorially (no mesh): the polygon is one
  /// face; every meridian and link-path copy is identified with its partner (γ_i^+ with γ_i^-,
  /// Γ_k^+ with Γ_k^-), pieces of a copy being placed along the curve in the order of their ranks;
  /// input-boundary sides stay free. The polygon's corners are then identified into vertices
  /// (union-find), which gives χ = V - E + 1, the number of boundary cycles made by the free
  /// sides, orientability (each pair must be walked in opposite directions) and the genus. The
  /// link of every vertex is checked too, so a word that glues to a pinched complex is reported
  /// with `is_manifold == false`. Cost: O(n α(n)) for n sides, plus a sort per curve.
  ///
  /// Where the split points of the two copies of a curve lie relative to each other does not
  /// matter: moving them is an isotopy of the gluing map, so any placement gives the same surface.
  /// Hence the `*` of a link path identifies nothing: on a valid cut, the two ends of a closed link
  /// path are copies of one point of the meridian it joins (γ_i^+ to γ_i^-), so that they coincide
  /// is a matter of how the meridian's copies are placed, which only matters up to isotopy.
  /// Identifying the ends as well would pinch two points of the meridian (χ one too low). The ends
  /// of a closed meridian are identified.
  ///
  /// \throws std::invalid_argument if a meridian or link path has a single side (an unpaired
  /// side), if two copies cannot be told apart (more than two sides of one curve, all with the
  /// same orientation), if the ranks of a copy are not 0..k-1, or if the sides of one curve
  /// disagree on whether it is closed. Two single sides with the same orientation are glued
  /// (the result is then non-orientable).
  Glued_surface glue() const
  {
    return internal::Schema_gluing(sides).glue();
  }

  /// The number of sides of the canonical schema (eq.\ (1) of the paper) of an orientable surface
  /// of genus `g` with `b` boundaries: 4g + 3b, and 2 for the sphere (γ₁γ₁⁻¹).
  static long canonical_number_of_sides(long g, long b)
  {
    return (g == 0 && b == 0) ? 2 : 4 * g + 3 * b;
  }

  /// Number of redundant edges: the number of sides minus that of the canonical schema of the
  /// glued surface, `number_of_sides() - canonical_number_of_sides(g, b)`, as in section 2.2
  /// (4g + b - 4 without bifurcations when g >= 1, 2g through an interior source point).
  /// The value is signed: it is negative when the word is shorter than eq. (1), which happens because eq. (1)
  /// gives every boundary its own link path while a word may use one boundary as its base
  /// (3b̄ - 2 sides through a source point on a boundary, 1 side for a disk).
  /// \throws what `glue()` throws.
  long number_of_redundant_edges() const
  {
    const Glued_surface surface = glue();
    return static_cast<long>(number_of_sides()) -
           canonical_number_of_sides(surface.genus, static_cast<long>(surface.boundaries));
  }
};

namespace internal {

// The border halfedges of the single boundary cycle of `disk`, starting at a label change so that
// no side straddles the start. O(n) for n halfedges.
// \throws std::invalid_argument if `disk` has no or several boundary cycles, or an unlabelled border halfedge.
template <class TriangleMesh, class BorderLabelMap>
std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>
single_border_cycle(const TriangleMesh& disk, BorderLabelMap labels)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  halfedge_descriptor start = GT::null_halfedge();
  std::size_t cycles = 0;
  {
    auto visited = get(CGAL::dynamic_halfedge_property_t<bool>(), disk);
    for(halfedge_descriptor h : halfedges(disk)) put(visited, h, false);
    for(halfedge_descriptor h : halfedges(disk))
    {
      if(!is_border(h, disk) || get(visited, h)) continue;
      ++cycles;
      start = h;
      for(halfedge_descriptor c : halfedges_around_face(h, disk)) put(visited, c, true);
    }
  }
  if(cycles != 1)
    throw std::invalid_argument("compute_polygonal_schema: the cut mesh has " + std::to_string(cycles) +
                                " boundary cycles; a disk has exactly one");

  std::vector<halfedge_descriptor> cycle;
  for(halfedge_descriptor h : halfedges_around_face(start, disk)) cycle.push_back(h);
  {
    auto vertex_index = CGAL::get_initialized_vertex_index_map(disk);
    for(halfedge_descriptor h : cycle)
      if(!get(labels, h).is_set())
        throw std::invalid_argument("compute_polygonal_schema: the border halfedge from vertex " +
          std::to_string(get(vertex_index, source(h, disk))) + " to vertex " +
          std::to_string(get(vertex_index, target(h, disk))) + " carries no Boundary_label");
  }
  const std::size_t length = cycle.size();
  std::size_t offset = 0;
  for(std::size_t i = 0; i < length; ++i)
    if(!same_curve_copy(get(labels, cycle[(i + length - 1) % length]), get(labels, cycle[i])))
    { offset = i; break; }
  std::rotate(cycle.begin(), cycle.begin() + static_cast<std::ptrdiff_t>(offset), cycle.end());
  return cycle;
}

// The order along its curve of the k pieces of one copy, from the curve-direction start and end
// point of each piece: chained by equal points, or, when the chain is ambiguous, the order of a planar
// boundary walk (word order, reversed for a '-' copy). Sets `closed` to whether the chain closes
// (`default_closedness(kind)` when ambiguous). O(k^2).
template <class Key>
std::vector<std::size_t> order_pieces(const std::vector<Key>& curve_start, const std::vector<Key>& curve_end,
                                      bool reversed, Boundary_label::Kind kind, bool& closed)
{
  const std::size_t k = curve_start.size();
  std::vector<std::size_t> successor(k, std::size_t(-1));
  std::vector<std::size_t> predecessor_count(k, 0);
  bool chain_is_ambiguous = false;
  for(std::size_t a = 0; a < k; ++a)
    for(std::size_t b = 0; b < k; ++b)
      if(curve_end[a] == curve_start[b] && (a != b || k == 1))
      {
        if(successor[a] != std::size_t(-1)) chain_is_ambiguous = true;
        successor[a] = b;
        ++predecessor_count[b];
      }
  std::size_t first = std::size_t(-1);
  for(std::size_t a = 0; a < k; ++a)
    if(predecessor_count[a] == 0) { if(first != std::size_t(-1)) chain_is_ambiguous = true; first = a; }
  closed = (first == std::size_t(-1));
  std::vector<std::size_t> order;
  if(!chain_is_ambiguous)
  {
    std::size_t current = closed ? 0 : first;
    for(std::size_t step = 0; step < k && current != std::size_t(-1); ++step)
    {
      order.push_back(current);
      current = successor[current];
    }
    if(order.size() != k) chain_is_ambiguous = true;
    if(!closed && successor[order.back()] != std::size_t(-1)) chain_is_ambiguous = true;
  }
  if(chain_is_ambiguous)
  {
    order.clear();
    for(std::size_t j = 0; j < k; ++j) order.push_back(reversed ? (k - j) % k : j);
    closed = default_closedness(kind);
  }
  return order;
}

// Both copies of a curve must agree: a curve seen closed on one copy is closed. O(n log n).
inline void agree_on_closedness(std::vector<Polygonal_schema_side>& sides)
{
  std::map<std::pair<int, std::size_t>, bool> curve_closed;
  for(const Polygonal_schema_side& side : sides)
    if(side.label.kind != Boundary_label::input_boundary)
    {
      auto it = curve_closed.emplace(std::make_pair(static_cast<int>(side.label.kind), side.label.index),
                                     side.is_on_closed_curve).first;
      it->second = it->second || side.is_on_closed_curve;
    }
  for(Polygonal_schema_side& side : sides)
    if(side.label.kind != Boundary_label::input_boundary)
      side.is_on_closed_curve = curve_closed[std::make_pair(static_cast<int>(side.label.kind), side.label.index)];
}

} // namespace internal

/// Reads the polygonal schema of the disk `disk` (the mesh cut along its cut-graph) by walking its
/// single boundary along its border halfedges (`next()` of a halfedge with no face): consecutive border halfedges with the same label (kind, index, orientation)
/// form one side. Pieces of one copy are ranked along the curve by chaining their end points
/// (the two copies of a cut curve and the pieces of one copy meet at points with equal
/// coordinates), which also tells whether the curve is closed. The word is rotated to its
/// canonical start. Cost: O(n log n) for a boundary of n edges.
///
/// \tparam TriangleMesh a model of `FaceListGraph`.
/// \tparam BorderLabelMap a readable property map, key `halfedge_descriptor`, value `Boundary_label`;
///         it is read on border halfedges only (those with no incident face).
/// \param disk the cut surface: a topological disk whose border halfedges carry labels.
/// \param labels the label of each border halfedge.
/// \param side_halfedges if not null, receives the first border halfedge of each side, in word order.
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh}
///     \cgalParamType{a readable vertex property map whose value type is a point type of a CGAL kernel}
///     \cgalParamDefault{`get_const_property_map(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \pre `disk` has exactly one boundary cycle.
/// \throws std::invalid_argument if the mesh has no boundary or several boundary cycles, or if a
/// border halfedge carries an unset label.
template <class TriangleMesh, class BorderLabelMap,
          class NamedParameters = parameters::Default_named_parameters>
Polygonal_schema compute_polygonal_schema(
  const TriangleMesh& disk, BorderLabelMap labels,
  std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>* side_halfedges = nullptr,
  const NamedParameters& np = parameters::default_values())
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type Vpm;
  Vpm vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                             get_const_property_map(vertex_point, disk));

  const std::vector<halfedge_descriptor> cycle = internal::single_border_cycle(disk, labels);
  Polygonal_schema schema;
  std::vector<halfedge_descriptor> first_of_side, last_of_side;
  for(std::size_t i = 0; i < cycle.size(); ++i)
  {
    const Boundary_label label = get(labels, cycle[i]);
    if(i == 0 || !internal::same_curve_copy(label, schema.sides.back().label))
    {
      Polygonal_schema_side side;
      side.label = label;
      side.is_on_closed_curve = internal::default_closedness(label.kind);
      schema.sides.push_back(side);
      first_of_side.push_back(cycle[i]);
      last_of_side.push_back(cycle[i]);
    }
    ++schema.sides.back().number_of_edges;
    last_of_side.back() = cycle[i];
  }

  // Rank the pieces of each copy by chaining their end points along the curve's direction.
  typedef typename boost::property_traits<Vpm>::reference Point_reference;
  auto key = [&](halfedge_descriptor h, bool at_target) {
    Point_reference p = get(vpm, at_target ? target(h, disk) : source(h, disk));
    return std::make_tuple(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  std::map<std::tuple<int, std::size_t, bool>, std::vector<std::size_t> > copies;
  for(std::size_t i = 0; i < schema.sides.size(); ++i)
  {
    const Boundary_label& l = schema.sides[i].label;
    if(l.kind != Boundary_label::input_boundary)
      copies[std::make_tuple(static_cast<int>(l.kind), l.index, l.is_reversed)].push_back(i);
  }
  for(auto& copy : copies)
  {
    const std::vector<std::size_t>& members = copy.second;
    const bool reversed = std::get<2>(copy.first);
    // Curve-direction start and end of each piece.
    std::vector<std::tuple<double, double, double> > curve_start, curve_end;
    for(std::size_t i : members)
    {
      const auto walk_start = key(first_of_side[i], false);
      const auto walk_end = key(last_of_side[i], true);
      curve_start.push_back(reversed ? walk_end : walk_start);
      curve_end.push_back(reversed ? walk_start : walk_end);
    }
    bool closed = false;
    const std::vector<std::size_t> order = internal::order_pieces(
      curve_start, curve_end, reversed, static_cast<Boundary_label::Kind>(std::get<0>(copy.first)), closed);
    for(std::size_t r = 0; r < members.size(); ++r)
    {
      schema.sides[members[order[r]]].piece = r;
      schema.sides[members[order[r]]].is_on_closed_curve = closed;
    }
  }
  internal::agree_on_closedness(schema.sides);

  const std::size_t rotation = schema.rotate_to_canonical_start();
  if(side_halfedges != nullptr)
  {
    side_halfedges->clear();
    for(std::size_t i = 0; i < first_of_side.size(); ++i)
      side_halfedges->push_back(first_of_side[(rotation + i) % first_of_side.size()]);
  }
  return schema;
}

/// @}

} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_POLYGONAL_SCHEMA_H
