// Reading of OFF, OBJ, PLY (ASCII, binary little and big endian) and STL (ASCII, binary) files into
// a flat polygon soup: the whole file is read into memory once, numbers are parsed with
// std::from_chars, and faces are stored as offsets into one index array (no allocation per face).

#ifndef SMCG_TOOLS_POLYGON_SOUP_READER_H
#define SMCG_TOOLS_POLYGON_SOUP_READER_H

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace cut_graph_tool {

/// A polygon soup in flat arrays: point `i` is `coordinates[3i..3i+2]`; face `f` is
/// `indices[face_start[f] .. face_start[f+1])`. An index the file gives outside [0, 2^32 - 1) is
/// stored as `out_of_range_index`, and the first such value of the file is kept in
/// `first_out_of_range_value` for the message.
struct Flat_polygon_soup
{
  static constexpr std::uint32_t out_of_range_index = std::numeric_limits<std::uint32_t>::max();

  std::vector<double> coordinates;
  std::vector<std::size_t> face_start{0};
  std::vector<std::uint32_t> indices;
  long long first_out_of_range_value = 0;
  bool has_out_of_range_index = false;

  std::size_t number_of_points() const { return coordinates.size() / 3; }
  std::size_t number_of_faces() const { return face_start.size() - 1; }
  std::size_t degree(std::size_t f) const { return face_start[f + 1] - face_start[f]; }

  void add_point(double x, double y, double z)
  {
    coordinates.push_back(x);
    coordinates.push_back(y);
    coordinates.push_back(z);
  }
  void add_index(long long value)
  {
    if(value < 0 || value >= static_cast<long long>(out_of_range_index))
    {
      if(!has_out_of_range_index)
        first_out_of_range_value = value;
      has_out_of_range_index = true;
      indices.push_back(out_of_range_index);
    }
    else
      indices.push_back(static_cast<std::uint32_t>(value));
  }
  void end_face() { face_start.push_back(indices.size()); }
};

namespace internal {

// A read position in a file held in memory. Every read returns false at the end of the data or on
// text that is not a number; none throws.
class Text_cursor
{
public:
  Text_cursor(const char* begin, const char* end) : position_(begin), end_(end) {}

  bool at_end() const { return position_ == end_; }
  const char* position() const { return position_; }

  // Skips blanks and line ends, and '#' comments up to the line end.
  void skip_space()
  {
    while(position_ != end_)
    {
      const char c = *position_;
      if(c == '#')
        skip_line();
      else if(c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v')
        ++position_;
      else
        return;
    }
  }
  // Skips blanks on the current line only; returns false at a line end, a comment or the end.
  bool skip_blanks()
  {
    while(position_ != end_ && (*position_ == ' ' || *position_ == '\t' || *position_ == '\r'))
      ++position_;
    return position_ != end_ && *position_ != '\n' && *position_ != '#';
  }
  void skip_line()
  {
    const void* newline = std::memchr(position_, '\n', static_cast<std::size_t>(end_ - position_));
    position_ = newline ? static_cast<const char*>(newline) + 1 : end_;
  }
  void skip_token()
  {
    while(position_ != end_ && !is_space(*position_)) ++position_;
  }
  std::string token()
  {
    skip_space();
    const char* first = position_;
    skip_token();
    return std::string(first, position_);
  }
  // Reads a number of type T (double or long long) after any blanks, line ends and comments.
  template <class T>
  bool read_number(T& value)
  {
    skip_space();
    if(position_ != end_ && *position_ == '+') ++position_;
    const auto result = std::from_chars(position_, end_, value);
    if(result.ec != std::errc())
      return false;
    position_ = result.ptr;
    return true;
  }
  bool read_double(double& value) { return read_number(value); }
  bool read_integer(long long& value) { return read_number(value); }
  // An integer followed by blanks, a line end or the end; returns false before anything else.
  bool read_integer_on_line(long long& value)
  {
    return skip_blanks() && read_integer(value);
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

private:
  const char* position_;
  const char* end_;
};

inline bool starts_with_word(const char* p, const char* end, const char* word)
{
  const std::size_t n = std::strlen(word);
  return static_cast<std::size_t>(end - p) >= n && std::memcmp(p, word, n) == 0 &&
         (static_cast<std::size_t>(end - p) == n || Text_cursor::is_space(p[n]));
}

inline std::string truncated_message(const char* element, std::size_t index, std::size_t count)
{
  return "the file is truncated: " + std::string(element) + " " + std::to_string(index) + " of " +
         std::to_string(count) + " is missing or incomplete";
}

/// OFF (also COFF, NOFF, CNOFF, STOFF): the counts, then one point per line (first three numbers;
/// colors and normals are skipped), then one face per line ("n i1 ... in", colors skipped).
inline bool read_off(const std::string& data, Flat_polygon_soup& soup, std::string& error)
{
  Text_cursor in(data.data(), data.data() + data.size());
  const std::string header = in.token();
  if(header.size() < 3 || header.compare(header.size() - 3, 3, "OFF") != 0)
  {
    error = "cannot parse the file as off (it does not start with OFF)";
    return false;
  }
  long long points = 0, faces = 0, edges = 0;
  in.skip_space();
  if(starts_with_word(in.position(), data.data() + data.size(), "BINARY"))
  {
    error = "cannot parse the file as off (binary OFF is not supported)";
    return false;
  }
  if(!in.read_integer(points) || !in.read_integer(faces) || !in.read_integer(edges) || points < 0 || faces < 0)
  {
    error = "cannot parse the file as off (bad header counts)";
    return false;
  }
  soup.coordinates.reserve(3 * static_cast<std::size_t>(std::min(points, 1LL << 28)));
  soup.face_start.reserve(static_cast<std::size_t>(std::min(faces, 1LL << 28)) + 1);
  soup.indices.reserve(3 * static_cast<std::size_t>(std::min(faces, 1LL << 28)));
  in.skip_line();
  for(long long v = 0; v < points; ++v)
  {
    double x, y, z;
    if(!in.read_double(x) || !in.read_double(y) || !in.read_double(z))
    {
      error = "cannot parse vertex " + std::to_string(v) + " (of " + std::to_string(points) + ")";
      return false;
    }
    soup.add_point(x, y, z);
    in.skip_line();
  }
  for(long long f = 0; f < faces; ++f)
  {
    long long degree = 0;
    if(!in.read_integer(degree) || degree < 0)
    {
      error = "cannot parse face " + std::to_string(f) + " (of " + std::to_string(faces) + ")";
      return false;
    }
    for(long long i = 0; i < degree; ++i)
    {
      long long index;
      if(!in.read_integer_on_line(index))
      {
        error = "cannot parse face " + std::to_string(f) + " (it announces " + std::to_string(degree) +
                " vertices)";
        return false;
      }
      soup.add_index(index);
    }
    soup.end_face();
    in.skip_line();
  }
  return true;
}

/// OBJ: `v x y z` lines and `f` lines (1-based or negative relative indices, `i/t/n` forms);
/// every other line is skipped.
inline bool read_obj(const std::string& data, Flat_polygon_soup& soup, std::string& error)
{
  Text_cursor in(data.data(), data.data() + data.size());
  const char* end = data.data() + data.size();
  while(true)
  {
    in.skip_space();
    if(in.at_end())
      return true;
    const char* p = in.position();
    if(p + 1 < end && p[0] == 'v' && (p[1] == ' ' || p[1] == '\t'))
    {
      double x, y, z;
      in.skip_token();
      if(!in.read_double(x) || !in.read_double(y) || !in.read_double(z))
      {
        error = "cannot parse vertex " + std::to_string(soup.number_of_points());
        return false;
      }
      soup.add_point(x, y, z);
    }
    else if(p + 1 < end && p[0] == 'f' && (p[1] == ' ' || p[1] == '\t'))
    {
      in.skip_token();
      long long index;
      while(in.read_integer_on_line(index))
      {
        if(index < 0)
          index += static_cast<long long>(soup.number_of_points()) + 1;
        soup.add_index(index == 0 ? -1 : index - 1);
        in.skip_token(); // the "/t/n" part
      }
      if(in.skip_blanks())
      {
        error = "cannot parse face " + std::to_string(soup.number_of_faces());
        return false;
      }
      soup.end_face();
    }
    in.skip_line();
  }
}

/// STL: the corners of each facet; exactly equal points (after -0 = 0) are merged into one vertex,
/// numbered in the order of their first corner. Cost: O(n) expected (open addressing hash).
inline void merge_equal_points(const std::vector<double>& corners, Flat_polygon_soup& soup)
{
  const std::size_t n = corners.size() / 3;
  std::size_t capacity = 16;
  while(capacity < 2 * n) capacity *= 2;
  std::vector<std::uint32_t> slot(capacity, Flat_polygon_soup::out_of_range_index);
  auto bits = [](double value) {
    if(value == 0) value = 0; // -0 and 0 are one point
    std::uint64_t b;
    std::memcpy(&b, &value, sizeof b);
    return b;
  };
  soup.indices.reserve(n);
  for(std::size_t c = 0; c < n; ++c)
  {
    const std::uint64_t x = bits(corners[3 * c]), y = bits(corners[3 * c + 1]), z = bits(corners[3 * c + 2]);
    std::uint64_t h = (x * 0x9E3779B97F4A7C15ULL) ^ (y * 0xC2B2AE3D27D4EB4FULL) ^ (z * 0x165667B19E3779F9ULL);
    h ^= h >> 29;
    for(std::size_t i = h & (capacity - 1);; i = (i + 1) & (capacity - 1))
    {
      const std::uint32_t v = slot[i];
      if(v == Flat_polygon_soup::out_of_range_index)
      {
        slot[i] = static_cast<std::uint32_t>(soup.number_of_points());
        soup.indices.push_back(slot[i]);
        soup.add_point(corners[3 * c], corners[3 * c + 1], corners[3 * c + 2]);
        break;
      }
      const double* p = &soup.coordinates[3 * std::size_t(v)];
      if(bits(p[0]) == x && bits(p[1]) == y && bits(p[2]) == z)
      {
        soup.indices.push_back(v);
        break;
      }
    }
  }
}

inline bool read_ascii_stl(const std::string& data, Flat_polygon_soup& soup, std::string& error)
{
  Text_cursor in(data.data(), data.data() + data.size());
  const char* end = data.data() + data.size();
  std::vector<double> corners;
  std::vector<std::size_t> face_end;
  std::size_t corners_in_face = 0;
  while(true)
  {
    in.skip_space();
    if(in.at_end())
      break;
    const char* p = in.position();
    if(starts_with_word(p, end, "vertex"))
    {
      in.skip_token();
      double x, y, z;
      if(!in.read_double(x) || !in.read_double(y) || !in.read_double(z))
      {
        error = "cannot parse a vertex of facet " + std::to_string(face_end.size());
        return false;
      }
      corners.insert(corners.end(), {x, y, z});
      ++corners_in_face;
    }
    else if(starts_with_word(p, end, "endfacet"))
    {
      face_end.push_back(corners.size() / 3);
      corners_in_face = 0;
      in.skip_token();
    }
    else
      in.skip_token();
  }
  if(corners_in_face != 0)
  {
    error = "the file is truncated: facet " + std::to_string(face_end.size()) + " has no endfacet";
    return false;
  }
  merge_equal_points(corners, soup);
  soup.face_start.insert(soup.face_start.end(), face_end.begin(), face_end.end());
  return true;
}

inline bool read_binary_stl(const std::string& data, Flat_polygon_soup& soup, std::string& error)
{
  std::uint32_t facets = 0;
  std::memcpy(&facets, data.data() + 80, 4);
  if(data.size() < 84 + 50 * std::size_t(facets))
  {
    error = truncated_message("facet", (data.size() - 84) / 50, facets);
    return false;
  }
  std::vector<double> corners(9 * std::size_t(facets));
  for(std::size_t f = 0; f < facets; ++f)
  {
    float values[9];
    std::memcpy(values, data.data() + 84 + 50 * f + 12, sizeof values); // after the normal
    std::copy(values, values + 9, corners.begin() + 9 * f);
  }
  merge_equal_points(corners, soup);
  soup.face_start.reserve(std::size_t(facets) + 1);
  for(std::size_t f = 1; f <= facets; ++f)
    soup.face_start.push_back(3 * f);
  return true;
}

/// STL: binary when the size matches the facet count of a binary header, ASCII when it starts
/// with "solid", binary otherwise.
inline bool read_stl(const std::string& data, Flat_polygon_soup& soup, std::string& error)
{
  std::uint32_t facets = 0;
  if(data.size() >= 84)
    std::memcpy(&facets, data.data() + 80, 4);
  const bool binary_size = data.size() >= 84 && data.size() == 84 + 50 * std::size_t(facets);
  std::size_t first = 0;
  while(first < data.size() && Text_cursor::is_space(data[first])) ++first;
  if(!binary_size && data.compare(first, 5, "solid") == 0)
    return read_ascii_stl(data, soup, error);
  if(data.size() < 84)
  {
    error = "cannot parse the file as stl (shorter than a binary STL header)";
    return false;
  }
  return read_binary_stl(data, soup, error);
}

} // namespace internal
} // namespace cut_graph_tool

#include "Ply_reader.h"

namespace cut_graph_tool {

/// Reads the whole file `path` into `data`. Returns false if it cannot be opened or read.
inline bool read_whole_file(const std::string& path, std::string& data)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if(!in)
    return false;
  const std::streamoff size = in.tellg();
  if(size < 0)
    return false;
  data.resize(static_cast<std::size_t>(size));
  in.seekg(0);
  return static_cast<bool>(in.read(data.data(), size)) || size == 0;
}

/// Parses `data`, the content of a file with extension `extension` ("off", "obj", "ply" or
/// "stl"), into `soup`. Indices are checked against nothing here (see check_polygon_soup).
/// On failure returns false and sets `error` to the problem (without the file name).
/// Cost: O(size of the file); STL adds a hash of the corners.
inline bool read_flat_polygon_soup(const std::string& data, const std::string& extension,
                                   Flat_polygon_soup& soup, std::string& error)
{
  soup = Flat_polygon_soup();
  if(extension == "off") return internal::read_off(data, soup, error);
  if(extension == "obj") return internal::read_obj(data, soup, error);
  if(extension == "ply") return internal::read_ply(data, soup, error);
  if(extension == "stl") return internal::read_stl(data, soup, error);
  error = "unsupported file format '" + extension + "'";
  return false;
}

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_POLYGON_SOUP_READER_H
