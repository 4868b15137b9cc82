// The PLY part of Polygon_soup_reader.h: ASCII, binary little endian and binary big endian; the
// vertex element's x, y, z and the face element's vertex_indices (or vertex_index) list are kept,
// every other property and element is skipped.

#ifndef SMCG_TOOLS_PLY_READER_H
#define SMCG_TOOLS_PLY_READER_H

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace cut_graph_tool {
namespace internal {

enum class Ply_type { int8, uint8, int16, uint16, int32, uint32, float32, float64, unknown };

inline Ply_type ply_type(const std::string& name)
{
  if(name == "char" || name == "int8") return Ply_type::int8;
  if(name == "uchar" || name == "uint8") return Ply_type::uint8;
  if(name == "short" || name == "int16") return Ply_type::int16;
  if(name == "ushort" || name == "uint16") return Ply_type::uint16;
  if(name == "int" || name == "int32") return Ply_type::int32;
  if(name == "uint" || name == "uint32") return Ply_type::uint32;
  if(name == "float" || name == "float32") return Ply_type::float32;
  if(name == "double" || name == "float64") return Ply_type::float64;
  return Ply_type::unknown;
}

inline std::size_t ply_size(Ply_type type)
{
  switch(type)
  {
    case Ply_type::int8: case Ply_type::uint8: return 1;
    case Ply_type::int16: case Ply_type::uint16: return 2;
    case Ply_type::int32: case Ply_type::uint32: case Ply_type::float32: return 4;
    default: return 8;
  }
}

struct Ply_property
{
  std::string name;
  Ply_type type = Ply_type::unknown;
  bool is_list = false;
  Ply_type count_type = Ply_type::unknown;
};

struct Ply_element
{
  std::string name;
  std::size_t count = 0;
  std::vector<Ply_property> properties;
};

enum class Ply_format { ascii, binary_little_endian, binary_big_endian };

// Reads the header up to "end_header"; sets `data_begin` to the first byte after its line.
inline bool read_ply_header(const std::string& data, Ply_format& format, std::vector<Ply_element>& elements,
                            std::size_t& data_begin, std::string& error)
{
  std::size_t position = 0;
  bool has_format = false;
  for(bool first = true;; first = false)
  {
    const std::size_t newline = data.find('\n', position);
    if(newline == std::string::npos)
    {
      error = "cannot parse the file as ply (the header has no end_header)";
      return false;
    }
    std::istringstream line(data.substr(position, newline - position));
    position = newline + 1;
    std::string keyword;
    line >> keyword;
    if(first && keyword != "ply")
    {
      error = "cannot parse the file as ply (it does not start with ply)";
      return false;
    }
    if(keyword == "format")
    {
      std::string name;
      line >> name;
      has_format = true;
      if(name == "ascii") format = Ply_format::ascii;
      else if(name == "binary_little_endian") format = Ply_format::binary_little_endian;
      else if(name == "binary_big_endian") format = Ply_format::binary_big_endian;
      else has_format = false;
    }
    else if(keyword == "element")
    {
      Ply_element element;
      long long count = -1;
      line >> element.name >> count;
      if(!line || count < 0)
      {
        error = "cannot parse the file as ply (no name or record count in '" + line.str() + "')";
        return false;
      }
      element.count = static_cast<std::size_t>(count);
      elements.push_back(element);
    }
    else if(keyword == "property" && !elements.empty())
    {
      Ply_property property;
      std::string type;
      line >> type;
      if(type == "list")
      {
        std::string count_type;
        line >> count_type >> type;
        property.is_list = true;
        property.count_type = ply_type(count_type);
      }
      property.type = ply_type(type);
      line >> property.name;
      if(property.type == Ply_type::unknown || (property.is_list && property.count_type == Ply_type::unknown))
      {
        error = "cannot parse the file as ply (unknown type in '" + line.str() + "')";
        return false;
      }
      elements.back().properties.push_back(property);
    }
    else if(keyword == "end_header")
      break;
  }
  if(!has_format)
  {
    error = "cannot parse the file as ply (no known format line)";
    return false;
  }
  data_begin = position;
  return true;
}

// Reads one value of `type` at `p` (binary, `swap` for the other byte order) as a double.
inline double read_ply_binary_value(const char* p, Ply_type type, bool swap)
{
  unsigned char bytes[8];
  const std::size_t size = ply_size(type);
  std::memcpy(bytes, p, size);
  if(swap)
    for(std::size_t i = 0; i < size / 2; ++i) std::swap(bytes[i], bytes[size - 1 - i]);
  switch(type)
  {
    case Ply_type::int8: { std::int8_t v; std::memcpy(&v, bytes, 1); return v; }
    case Ply_type::uint8: { std::uint8_t v; std::memcpy(&v, bytes, 1); return v; }
    case Ply_type::int16: { std::int16_t v; std::memcpy(&v, bytes, 2); return v; }
    case Ply_type::uint16: { std::uint16_t v; std::memcpy(&v, bytes, 2); return v; }
    case Ply_type::int32: { std::int32_t v; std::memcpy(&v, bytes, 4); return v; }
    case Ply_type::uint32: { std::uint32_t v; std::memcpy(&v, bytes, 4); return v; }
    case Ply_type::float32: { float v; std::memcpy(&v, bytes, 4); return v; }
    default: { double v; std::memcpy(&v, bytes, 8); return v; }
  }
}

// The values of one PLY element record, read one after the other from ASCII or binary data.
class Ply_value_reader
{
public:
  Ply_value_reader(const std::string& data, std::size_t begin, Ply_format format)
    : text_(data.data() + begin, data.data() + data.size()), position_(data.data() + begin),
      end_(data.data() + data.size()), format_(format)
  {
    const std::uint16_t one = 1;
    unsigned char first_byte;
    std::memcpy(&first_byte, &one, 1);
    const bool little_endian_host = first_byte == 1;
    swap_ = (format == Ply_format::binary_little_endian) != little_endian_host;
  }

  // Returns false at the end of the data or on text that is not a number.
  bool read(Ply_type type, double& value)
  {
    if(format_ == Ply_format::ascii)
    {
      if(type == Ply_type::float32 || type == Ply_type::float64)
        return text_.read_double(value);
      long long integer;
      if(!text_.read_integer(integer))
        return false;
      value = static_cast<double>(integer);
      return true;
    }
    const std::size_t size = ply_size(type);
    if(static_cast<std::size_t>(end_ - position_) < size)
      return false;
    value = read_ply_binary_value(position_, type, swap_);
    position_ += size;
    return true;
  }

private:
  Text_cursor text_;
  const char* position_;
  const char* end_;
  Ply_format format_;
  bool swap_ = false;
};

// Reads the records of `element` into `soup` (points for "vertex", faces for "face").
inline bool read_ply_element(const Ply_element& element, Ply_value_reader& reader, Flat_polygon_soup& soup,
                             std::string& error)
{
  const bool is_vertex = element.name == "vertex", is_face = element.name == "face";
  const char* record_name = is_vertex ? "vertex" : is_face ? "face" : element.name.c_str();
  if(is_vertex) soup.coordinates.reserve(3 * element.count);
  if(is_face) { soup.face_start.reserve(element.count + 1); soup.indices.reserve(3 * element.count); }
  for(std::size_t r = 0; r < element.count; ++r)
  {
    double xyz[3] = {0, 0, 0};
    for(const Ply_property& property : element.properties)
    {
      double value;
      const bool keep_list = is_face && (property.name == "vertex_indices" || property.name == "vertex_index");
      if(!reader.read(property.is_list ? property.count_type : property.type, value))
      {
        error = truncated_message(record_name, r, element.count);
        return false;
      }
      if(!property.is_list)
      {
        if(is_vertex && property.name.size() == 1 && property.name[0] >= 'x' && property.name[0] <= 'z')
          xyz[property.name[0] - 'x'] = value;
        continue;
      }
      const long long length = static_cast<long long>(value);
      for(long long i = 0; i < length; ++i)
      {
        if(!reader.read(property.type, value))
        {
          error = truncated_message(record_name, r, element.count);
          return false;
        }
        if(keep_list)
          soup.add_index(static_cast<long long>(value));
      }
    }
    if(is_vertex) soup.add_point(xyz[0], xyz[1], xyz[2]);
    if(is_face) soup.end_face();
  }
  return true;
}

// The fewest bytes one record of `element` takes: its binary scalars (a list at least its count), or
// in ASCII one digit and one separator per property.
inline std::size_t ply_smallest_record(const Ply_element& element, Ply_format format)
{
  std::size_t bytes = 0;
  for(const Ply_property& property : element.properties)
    bytes += format == Ply_format::ascii ? 2 : ply_size(property.is_list ? property.count_type : property.type);
  return bytes;
}

// Refuses a header whose record counts the data after it cannot hold, before anything is reserved:
// a count from a corrupt header would otherwise allocate, or loop, without bound.
inline bool check_ply_counts(const std::vector<Ply_element>& elements, Ply_format format, std::size_t data_bytes,
                             std::string& error)
{
  for(const Ply_element& element : elements)
  {
    const std::size_t smallest = ply_smallest_record(element, format);
    if(element.count > 0 && smallest == 0)
    {
      error = "the ply header declares " + std::to_string(element.count) + " '" + element.name +
              "' records without any property";
      return false;
    }
    if(smallest > 0 && element.count > data_bytes / smallest)
    {
      error = "the ply header declares " + std::to_string(element.count) + " '" + element.name +
              "' records, more than the " + std::to_string(data_bytes) + " bytes after the header can hold";
      return false;
    }
  }
  return true;
}

inline bool read_ply(const std::string& data, Flat_polygon_soup& soup, std::string& error)
{
  Ply_format format = Ply_format::ascii;
  std::vector<Ply_element> elements;
  std::size_t begin = 0;
  if(!read_ply_header(data, format, elements, begin, error) ||
     !check_ply_counts(elements, format, data.size() - begin, error))
    return false;
  Ply_value_reader reader(data, begin, format);
  for(const Ply_element& element : elements)
    if(!read_ply_element(element, reader, soup, error))
      return false;
  return true;
}

} // namespace internal
} // namespace cut_graph_tool

#endif // SMCG_TOOLS_PLY_READER_H
