// Copyright (c) 2026 The Surface_mesh_cut_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SURFACE_MESH_CUT_GRAPH_IO_INTERNAL_BUFFERED_TEXT_WRITER_H
#define CGAL_SURFACE_MESH_CUT_GRAPH_IO_INTERNAL_BUFFERED_TEXT_WRITER_H

#include <charconv>
#include <cstddef>
#include <cstring>
#include <ios>
#include <limits>
#include <memory>
#include <ostream>
#include <string>

namespace CGAL {
namespace Surface_mesh_cut_graph {
namespace internal {

// Text output into a fixed 64 KiB buffer handed to an std::ostream block by block; numbers are
// formatted with std::to_chars in the stream's floatfield and precision (the same characters as
// `out << value`), except that at the default floatfield and a precision of max_digits10 (17) or
// more, where `out << value` reads back exactly, a double is written in the shortest form that
// reads back exactly (the same value, in fewer or as many digits). No allocation per element.
// The caller calls flush() at the end.
class Buffered_text_writer
{
public:
  explicit Buffered_text_writer(std::ostream& out)
    : out_(out), precision_(static_cast<int>(out.precision())), buffer_(new char[capacity])
  {
    const std::ios_base::fmtflags field = out.flags() & std::ios_base::floatfield;
    format_ = field == std::ios_base::fixed ? std::chars_format::fixed
            : field == std::ios_base::scientific ? std::chars_format::scientific
            : field == (std::ios_base::fixed | std::ios_base::scientific) ? std::chars_format::hex
            : std::chars_format::general;
    shortest_ = format_ == std::chars_format::general && precision_ >= std::numeric_limits<double>::max_digits10;
  }
  Buffered_text_writer(const Buffered_text_writer&) = delete;
  Buffered_text_writer& operator=(const Buffered_text_writer&) = delete;

  Buffered_text_writer& operator<<(char c)
  {
    make_room(1);
    buffer_[size_++] = c;
    return *this;
  }
  Buffered_text_writer& operator<<(const char* text)
  {
    return write(text, std::strlen(text));
  }
  Buffered_text_writer& write(const char* text, std::size_t length)
  {
    if(length > capacity - size_)
    {
      flush();
      if(length > capacity)
      {
        out_.write(text, static_cast<std::streamsize>(length));
        return *this;
      }
    }
    std::memcpy(buffer_.get() + size_, text, length);
    size_ += length;
    return *this;
  }
  Buffered_text_writer& operator<<(const std::string& text)
  {
    return write(text.data(), text.size());
  }
  Buffered_text_writer& operator<<(double value)
  {
    make_room(max_number_length);
    const auto result = shortest_ ? std::to_chars(buffer_.get() + size_, buffer_.get() + capacity, value)
      : format_ == std::chars_format::hex
      ? std::to_chars(buffer_.get() + size_, buffer_.get() + capacity, value, format_)
      : std::to_chars(buffer_.get() + size_, buffer_.get() + capacity, value, format_, precision_);
    size_ = static_cast<std::size_t>(result.ptr - buffer_.get());
    return *this;
  }
  Buffered_text_writer& operator<<(std::size_t value)
  {
    make_room(max_number_length);
    size_ = static_cast<std::size_t>(std::to_chars(buffer_.get() + size_, buffer_.get() + capacity, value).ptr - buffer_.get());
    return *this;
  }
  void flush()
  {
    out_.write(buffer_.get(), static_cast<std::streamsize>(size_));
    size_ = 0;
  }

private:
  static constexpr std::size_t capacity = 1 << 16;
  // Longest double in any format with a precision up to 17 digits, or a 64-bit integer.
  static constexpr std::size_t max_number_length = 400;

  void make_room(std::size_t n)
  {
    if(size_ + n > capacity) flush();
  }

  std::ostream& out_;
  int precision_;
  std::chars_format format_;
  bool shortest_;
  std::size_t size_ = 0;
  std::unique_ptr<char[]> buffer_;
};

} // namespace internal
} // namespace Surface_mesh_cut_graph
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_CUT_GRAPH_IO_INTERNAL_BUFFERED_TEXT_WRITER_H
