// Tests of internal/Segment_tree.h: nearest-segment queries against a brute-force scan.

#include <CGAL/Surface_mesh_cut_graph/internal/Segment_tree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

namespace {

typedef CGAL::Surface_mesh_cut_graph::internal::Segment_tree Segment_tree;

// Short segments spread over the unit square, as the boundaries of an embedding are, with a cluster
// of tiny ones near a corner (the holes of a harmonic embedding shrink towards its border).
std::vector<Segment_tree::Segment> random_segments(std::size_t m, std::mt19937& rng)
{
  std::uniform_real_distribution<double> u(0., 1.), d(-0.02, 0.02);
  std::vector<Segment_tree::Segment> segments;
  for(std::size_t i = 0; i < m; ++i)
  {
    const double scale = (i % 5 == 0) ? 1e-3 : 1.;
    const std::array<double, 2> a{{i % 5 == 0 ? 0.9 + 1e-2 * u(rng) : u(rng), u(rng)}};
    const std::array<double, 2> b{{a[0] + scale * d(rng), a[1] + scale * d(rng)}};
    // Ids not in the order of the list: the tree reports the caller's id.
    segments.push_back(Segment_tree::Segment{a, b, 7 * i + 3});
  }
  return segments;
}

double brute_force(const std::vector<Segment_tree::Segment>& segments, const std::array<double, 2>& p)
{
  double best = std::numeric_limits<double>::infinity(), t = 0.;
  for(const Segment_tree::Segment& s : segments) best = (std::min)(best, Segment_tree::point_segment(p, s.a, s.b, t));
  return best;
}

TEST(Segment_tree, NearestIsTheBruteForceNearest)
{
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(-0.1, 1.1);
  for(std::size_t m : {1u, 3u, 5u, 100u, 2000u})
  {
    const std::vector<Segment_tree::Segment> segments = random_segments(m, rng);
    Segment_tree tree;
    tree.build(segments);
    for(int q = 0; q < 300; ++q)
    {
      const std::array<double, 2> p{{u(rng), u(rng)}};
      const double expected = brute_force(segments, p);
      const Segment_tree::Nearest nearest = tree.nearest(p);
      ASSERT_EQ(nearest.squared_distance, expected) << "m = " << m;
      ASSERT_EQ(nearest.id % 7, 3u);
      const Segment_tree::Segment& s = segments[nearest.id / 7];
      double t = 0.;
      EXPECT_EQ(Segment_tree::point_segment(p, s.a, s.b, t), expected);
      EXPECT_EQ(t, nearest.t);
    }
  }
}

TEST(Segment_tree, BoundPrunesOnlyWhatIsFarther)
{
  std::mt19937 rng(777);
  std::uniform_real_distribution<double> u(0., 1.);
  const std::vector<Segment_tree::Segment> segments = random_segments(1500, rng);
  Segment_tree tree;
  tree.build(segments);
  std::size_t found = 0, pruned = 0;
  for(int q = 0; q < 500; ++q)
  {
    const std::array<double, 2> p{{u(rng), u(rng)}};
    const double expected = brute_force(segments, p);
    const double bound = expected * (q % 2 == 0 ? 1.5 : 0.75) + (q % 10 == 0 ? 0. : 1e-300);
    const Segment_tree::Nearest nearest = tree.nearest(p, bound);
    if(expected < bound)
    {
      ++found;
      EXPECT_EQ(nearest.squared_distance, expected);
      EXPECT_NE(nearest.id, std::numeric_limits<std::size_t>::max());
    }
    else
    {
      ++pruned;
      EXPECT_EQ(nearest.id, std::numeric_limits<std::size_t>::max());
      EXPECT_EQ(nearest.squared_distance, bound);
    }
  }
  EXPECT_GT(found, 100u);
  EXPECT_GT(pruned, 100u);
}

// Erased segments are out of every query, and the tree counts them out.
TEST(Segment_tree, ErasedSegmentsAreNeverFound)
{
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(0., 1.);
  std::vector<Segment_tree::Segment> segments = random_segments(1200, rng);
  Segment_tree tree;
  tree.build(segments);
  std::vector<Segment_tree::Segment> kept;
  for(std::size_t i = 0; i < segments.size(); ++i)
    if(i % 3 != 0 || i > 900) kept.push_back(segments[i]); // whole runs of the list erased, as merged loops are
    else tree.erase(segments[i].id);
  tree.erase(segments[0].id); // twice: no effect
  EXPECT_EQ(tree.size(), kept.size());
  EXPECT_EQ(tree.built_size(), segments.size());
  for(int q = 0; q < 400; ++q)
  {
    const std::array<double, 2> p{{u(rng), u(rng)}};
    const Segment_tree::Nearest nearest = tree.nearest(p);
    ASSERT_EQ(nearest.squared_distance, brute_force(kept, p));
    ASSERT_TRUE(nearest.id % 21 != 3 || nearest.id / 7 > 900) << "an erased segment was found";
  }
  for(const Segment_tree::Segment& s : kept) tree.erase(s.id);
  EXPECT_EQ(tree.size(), 0u);
  EXPECT_EQ(tree.nearest({{0.5, 0.5}}).id, std::numeric_limits<std::size_t>::max());
}

TEST(Segment_tree, EmptyTreeFindsNothing)
{
  Segment_tree tree;
  tree.build({});
  EXPECT_TRUE(tree.empty());
  EXPECT_EQ(tree.nearest({{0.5, 0.5}}).id, std::numeric_limits<std::size_t>::max());
}

} // namespace
