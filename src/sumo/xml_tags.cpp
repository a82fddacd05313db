#include "sumo/xml_tags.hpp"

#include <fstream>
#include <iterator>
#include <regex>

namespace ergopark::sumo {
namespace {

std::regex opening(const std::string& name) { return std::regex("<" + name + R"re(\b[^>]*>)re"); }
std::regex assignment(const std::string& attribute) { return std::regex("(^|\\s)" + attribute + "=\"([^\"]*)\""); }

}  // namespace

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string edit_tags(const std::string& xml, const std::string& name, const std::function<std::string(std::string)>& edit) {
  const std::regex element = opening(name);
  std::string edited;
  auto last = xml.cbegin();
  for (std::sregex_iterator it(xml.begin(), xml.end(), element), end; it != end; ++it) {
    edited.append(last, (*it)[0].first).append(edit(it->str()));
    last = (*it)[0].second;
  }
  return edited.append(last, xml.cend());
}

std::vector<std::string> tags_of(const std::string& xml, const std::string& name) {
  std::vector<std::string> tags;
  edit_tags(xml, name, [&tags](std::string tag) {
    tags.push_back(tag);
    return tag;
  });
  return tags;
}

std::string attribute_of(const std::string& tag, const std::string& attribute) {
  std::smatch match;
  return std::regex_search(tag, match, assignment(attribute)) ? match[2].str() : std::string();
}

std::string with_attribute(std::string tag, const std::string& attribute, const std::string& value) {
  const std::regex present = assignment(attribute);
  if (std::regex_search(tag, present)) return std::regex_replace(tag, present, "$1" + attribute + "=\"" + value + "\"");
  const std::size_t end = tag.size() - (tag.ends_with("/>") ? 2 : 1);
  return tag.insert(end, " " + attribute + "=\"" + value + "\"");
}

}  // namespace ergopark::sumo
