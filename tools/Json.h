// A small JSON value for the command-line reports: objects keep the insertion order of keys.

#ifndef SMCG_TOOLS_JSON_H
#define SMCG_TOOLS_JSON_H

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace cut_graph_tool {

class Json
{
public:
  Json() : kind_(null_value) {}
  Json(bool b) : kind_(boolean), boolean_(b) {}
  Json(int x) : kind_(number), number_(x), is_integer_(true) {}
  Json(long x) : kind_(number), number_(double(x)), is_integer_(true) {}
  Json(long long x) : kind_(number), number_(double(x)), is_integer_(true) {}
  Json(unsigned long x) : kind_(number), number_(double(x)), is_integer_(true) {}
  Json(unsigned int x) : kind_(number), number_(x), is_integer_(true) {}
  Json(double x) : kind_(number), number_(x) {}
  Json(const char* s) : kind_(string), string_(s) {}
  Json(std::string s) : kind_(string), string_(std::move(s)) {}

  static Json object() { Json j; j.kind_ = object_value; return j; }
  static Json array() { Json j; j.kind_ = array_value; return j; }

  /// Object member (created in order on first access).
  Json& operator[](const std::string& key)
  {
    if(kind_ == null_value)
      kind_ = object_value;
    for(auto& member : members_)
      if(member.first == key)
        return member.second;
    members_.emplace_back(key, Json());
    return members_.back().second;
  }
  /// Appends to an array.
  Json& push_back(Json value)
  {
    if(kind_ == null_value)
      kind_ = array_value;
    items_.push_back(std::move(value));
    return items_.back();
  }

  std::string dump(int indent = 2) const
  {
    std::ostringstream out;
    write(out, indent, 0);
    return out.str();
  }

private:
  enum Kind { null_value, boolean, number, string, object_value, array_value };

  static void write_string(std::ostringstream& out, const std::string& s)
  {
    out << '"';
    for(char c : s)
    {
      switch(c)
      {
        case '"': out << "\\\""; break;
        case '\\': out << "\\\\"; break;
        case '\n': out << "\\n"; break;
        case '\t': out << "\\t"; break;
        default:
          if(static_cast<unsigned char>(c) < 0x20)
          {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            out << buffer;
          }
          else
            out << c;
      }
    }
    out << '"';
  }

  void write(std::ostringstream& out, int indent, int depth) const
  {
    const std::string pad(static_cast<std::size_t>(indent * (depth + 1)), ' ');
    const std::string end_pad(static_cast<std::size_t>(indent * depth), ' ');
    const char* newline = indent > 0 ? "\n" : "";
    switch(kind_)
    {
      case null_value: out << "null"; break;
      case boolean: out << (boolean_ ? "true" : "false"); break;
      case number:
        if(!std::isfinite(number_))
          out << "null";
        else if(is_integer_)
          out << static_cast<long long>(number_);
        else
        {
          char buffer[32];
          std::snprintf(buffer, sizeof buffer, "%.10g", number_);
          out << buffer;
        }
        break;
      case string: write_string(out, string_); break;
      case object_value:
        if(members_.empty()) { out << "{}"; break; }
        out << '{' << newline;
        for(std::size_t i = 0; i < members_.size(); ++i)
        {
          out << pad;
          write_string(out, members_[i].first);
          out << (indent > 0 ? ": " : ":");
          members_[i].second.write(out, indent, depth + 1);
          out << (i + 1 < members_.size() ? "," : "") << newline;
        }
        out << end_pad << '}';
        break;
      case array_value:
        if(items_.empty()) { out << "[]"; break; }
        out << '[' << newline;
        for(std::size_t i = 0; i < items_.size(); ++i)
        {
          out << pad;
          items_[i].write(out, indent, depth + 1);
          out << (i + 1 < items_.size() ? "," : "") << newline;
        }
        out << end_pad << ']';
        break;
    }
  }

  Kind kind_;
  bool boolean_ = false;
  double number_ = 0;
  bool is_integer_ = false;
  std::string string_;
  std::vector<std::pair<std::string, Json> > members_;
  std::vector<Json> items_;
};

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_JSON_H
