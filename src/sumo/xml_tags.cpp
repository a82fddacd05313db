#include "sumo/xml_tags.hpp"

#include <cctype>
#include <regex>

namespace ergopark::sumo {
namespace {

std::regex opening(const std::string& name) { return std::regex("<" + name + R"re(\b[^>]*>)re"); }
std::regex assignment(const std::string& attribute) { return std::regex("(^|\\s)" + attribute + "=\"([^\"]*)\""); }

}  // namespace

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
  // A plain scan rather than the regular expression edit_tags uses: this reads whole nets (megabytes of lanes).
  std::vector<std::string> tags;
  const std::string open = "<" + name;
  for (std::size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at + 1)) {
    const char next = at + open.size() < xml.size() ? xml[at + open.size()] : '\0';
    if (!std::isspace(static_cast<unsigned char>(next)) && next != '>' && next != '/') continue;  // <lanes for <lane
    const std::size_t end = xml.find('>', at);
    if (end == std::string::npos) break;
    tags.push_back(xml.substr(at, end + 1 - at));
  }
  return tags;
}

std::string attribute_of(const std::string& tag, const std::string& attribute) {
  const std::string key = attribute + "=\"";
  for (std::size_t at = tag.find(key); at != std::string::npos; at = tag.find(key, at + 1))
    if (at > 0 && std::isspace(static_cast<unsigned char>(tag[at - 1]))) {  // not the tail of another name
      const std::size_t begin = at + key.size();
      return tag.substr(begin, tag.find('"', begin) - begin);
    }
  return "";
}

std::string with_attribute(std::string tag, const std::string& attribute, const std::string& value) {
  const std::regex present = assignment(attribute);
  if (std::regex_search(tag, present)) return std::regex_replace(tag, present, "$1" + attribute + "=\"" + value + "\"");
  const std::size_t end = tag.size() - (tag.ends_with("/>") ? 2 : 1);
  return tag.insert(end, " " + attribute + "=\"" + value + "\"");
}

}  // namespace ergopark::sumo
