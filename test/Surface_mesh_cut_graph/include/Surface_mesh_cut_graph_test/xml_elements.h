// The elements of an XML document (the SVG pictures of IO/), read by a parser that shares no code
// with the writers and refuses what is not well-formed: a tag that is not closed or closed out of
// order, an attribute without a quoted value or given twice, a '<' or a '&' in text or in a value
// that starts no entity, text outside the root element.

#ifndef SURFACE_MESH_CUT_GRAPH_TEST_XML_ELEMENTS_H
#define SURFACE_MESH_CUT_GRAPH_TEST_XML_ELEMENTS_H

#include <cctype>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace Surface_mesh_cut_graph_test {

/// An element: its name, its attributes, the text directly inside it (entities decoded), the names
/// of its ancestors (the root first), and the `id` of the nearest ancestor that has one.
struct Xml_element
{
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;
  std::vector<std::string> ancestors;
  std::string enclosing_id;

  /// The attribute `key` as a number. \throws std::runtime_error when absent or not a number.
  double number(const std::string& key) const
  {
    const auto it = attributes.find(key);
    if(it == attributes.end()) throw std::runtime_error("<" + name + "> has no attribute " + key);
    std::size_t used = 0;
    const double value = std::stod(it->second, &used);
    if(used != it->second.size()) throw std::runtime_error("<" + name + "> " + key + " is not a number");
    return value;
  }
  /// Whether the element is inside an element named `ancestor`.
  bool is_inside(const std::string& ancestor) const
  {
    for(const std::string& a : ancestors)
      if(a == ancestor) return true;
    return false;
  }
};

namespace xml_detail {

inline std::string decode(const std::string& raw)
{
  static const std::map<std::string, std::string> entities = {
    {"lt", "<"}, {"gt", ">"}, {"amp", "&"}, {"quot", "\""}, {"apos", "'"}};
  std::string text;
  for(std::size_t i = 0; i < raw.size(); ++i)
  {
    if(raw[i] == '<') throw std::runtime_error("a '<' in text or in an attribute value");
    if(raw[i] != '&') { text += raw[i]; continue; }
    const std::size_t end = raw.find(';', i);
    if(end == std::string::npos) throw std::runtime_error("a '&' that starts no entity");
    const auto entity = entities.find(raw.substr(i + 1, end - i - 1));
    if(entity == entities.end()) throw std::runtime_error("unknown entity &" + raw.substr(i + 1, end - i - 1) + ";");
    text += entity->second;
    i = end;
  }
  return text;
}

inline bool is_name_character(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == ':' || c == '.'; }

} // namespace xml_detail

/// The elements of `document` in document order (a prolog `<?xml ...?>` and comments are skipped).
/// \throws std::runtime_error naming the problem when the document is not well-formed.
inline std::vector<Xml_element> parse_xml_elements(const std::string& document)
{
  std::vector<Xml_element> elements;
  std::vector<std::size_t> open; // indices into `elements`
  bool has_root = false;
  std::size_t at = 0;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error("not well-formed XML at character " + std::to_string(at) + ": " + what);
  };
  while(at < document.size())
  {
    const std::size_t tag = document.find('<', at);
    const std::string text = document.substr(at, (tag == std::string::npos ? document.size() : tag) - at);
    if(open.empty())
    {
      if(text.find_first_not_of(" \t\r\n") != std::string::npos) fail("text outside the root element");
    }
    else
      elements[open.back()].text += xml_detail::decode(text);
    if(tag == std::string::npos) break;
    at = tag;
    if(document.compare(at, 5, "<?xml") == 0 && elements.empty())
    {
      const std::size_t end = document.find("?>", at);
      if(end == std::string::npos) fail("an unclosed prolog");
      at = end + 2;
      continue;
    }
    if(document.compare(at, 4, "<!--") == 0)
    {
      const std::size_t end = document.find("-->", at);
      if(end == std::string::npos) fail("an unclosed comment");
      at = end + 3;
      continue;
    }
    const std::size_t end = document.find('>', at);
    if(end == std::string::npos) fail("an unclosed tag");
    std::size_t i = at + 1;
    const bool is_closing = document[i] == '/';
    if(is_closing) ++i;
    std::string name;
    while(i < end && xml_detail::is_name_character(document[i])) name += document[i++];
    if(name.empty()) fail("a tag without a name");
    if(is_closing)
    {
      if(document.find_first_not_of(" \t\r\n", i) != end) fail("a closing tag with attributes");
      if(open.empty() || elements[open.back()].name != name) fail("</" + name + "> closes no open <" + name + ">");
      open.pop_back();
      at = end + 1;
      continue;
    }
    if(open.empty() && has_root) fail("a second root element <" + name + ">");
    Xml_element element;
    element.name = name;
    for(std::size_t k : open)
    {
      element.ancestors.push_back(elements[k].name);
      const auto id = elements[k].attributes.find("id");
      if(id != elements[k].attributes.end()) element.enclosing_id = id->second;
    }
    bool is_empty = false;
    while(true)
    {
      while(i < end && std::isspace(static_cast<unsigned char>(document[i]))) ++i;
      if(i == end) break;
      if(document[i] == '/' && i + 1 == end) { is_empty = true; break; }
      std::string key;
      while(i < end && xml_detail::is_name_character(document[i])) key += document[i++];
      if(key.empty() || i + 1 >= end || document[i] != '=' || (document[i + 1] != '"' && document[i + 1] != '\''))
        fail("<" + name + "> has an attribute without a quoted value");
      const char quote = document[i + 1];
      const std::size_t close = document.find(quote, i + 2);
      if(close == std::string::npos || close > end) fail("<" + name + "> has an unterminated attribute value");
      if(!element.attributes.emplace(key, xml_detail::decode(document.substr(i + 2, close - i - 2))).second)
        fail("<" + name + "> has the attribute " + key + " twice");
      i = close + 1;
      if(i < end && !std::isspace(static_cast<unsigned char>(document[i])) && document[i] != '/')
        fail("<" + name + "> has attributes without a space between them");
    }
    has_root = true;
    elements.push_back(element);
    if(!is_empty) open.push_back(elements.size() - 1);
    at = end + 1;
  }
  if(!open.empty()) throw std::runtime_error("not well-formed XML: <" + elements[open.back()].name + "> is not closed");
  if(!has_root) throw std::runtime_error("not well-formed XML: no root element");
  return elements;
}

/// The elements of `elements` named `name`.
inline std::vector<Xml_element> elements_named(const std::vector<Xml_element>& elements, const std::string& name)
{
  std::vector<Xml_element> result;
  for(const Xml_element& e : elements)
    if(e.name == name) result.push_back(e);
  return result;
}

} // namespace Surface_mesh_cut_graph_test

#endif // SURFACE_MESH_CUT_GRAPH_TEST_XML_ELEMENTS_H
