#include "sumo/loaded_files.hpp"

#include "io/input_file.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <utility>

namespace ergopark::sumo {
namespace {

namespace fs = std::filesystem;

struct Tag {
  std::string name;
  std::size_t line = 0;
  std::vector<std::pair<std::string, std::string>> attributes;
};

bool space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// Every opening tag of an XML text with its attributes (either quote, spaces around '='), comments and
// CDATA skipped: a plain scan, as XML a parser would accept reads the same here.
std::vector<Tag> opening_tags(const std::string& xml) {
  std::vector<Tag> tags;
  std::size_t line = 1, counted = 0;
  for (std::size_t at = xml.find('<'); at != std::string::npos; at = xml.find('<', at + 1)) {
    const auto skip_to = [&](const char* end) { at = xml.find(end, at); };
    if (xml.compare(at, 4, "<!--") == 0) skip_to("-->");
    else if (xml.compare(at, 9, "<![CDATA[") == 0) skip_to("]]>");
    if (at == std::string::npos) break;
    if (at + 1 >= xml.size() || xml[at + 1] == '/' || xml[at + 1] == '?' || xml[at + 1] == '!' || xml[at + 1] == '-' ||
        xml[at + 1] == '[')
      continue;
    line += static_cast<std::size_t>(std::count(xml.begin() + static_cast<std::ptrdiff_t>(counted),
                                                xml.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    counted = at;
    Tag& tag = tags.emplace_back();
    tag.line = line;
    std::size_t i = at + 1;
    while (i < xml.size() && !space(xml[i]) && xml[i] != '>' && xml[i] != '/') tag.name += xml[i++];
    for (;;) {
      while (i < xml.size() && space(xml[i])) ++i;
      if (i >= xml.size() || xml[i] == '>' || xml[i] == '/') break;
      std::string name, value;
      while (i < xml.size() && !space(xml[i]) && xml[i] != '=' && xml[i] != '>' && xml[i] != '/') name += xml[i++];
      while (i < xml.size() && space(xml[i])) ++i;
      if (i < xml.size() && xml[i] == '=') {
        ++i;
        while (i < xml.size() && space(xml[i])) ++i;
        if (i < xml.size() && (xml[i] == '"' || xml[i] == '\'')) {
          const std::size_t end = std::min(xml.find(xml[i], i + 1), xml.size());
          value = xml.substr(i + 1, end - i - 1);
          i = end + 1;
        }
      }
      if (name.empty()) ++i;  // a stray character: step over it
      else tag.attributes.emplace_back(std::move(name), std::move(value));
    }
    at = std::min(i, xml.size()) - 1;  // the next '<' after this tag (a '>' in a value is no tag's end)
  }
  return tags;
}

void scan(const fs::path& file, std::set<fs::path>& seen, std::vector<std::string>& problems) {
  if (!seen.insert(fs::weakly_canonical(file)).second) return;  // included twice, or in a cycle
  const std::string xml = io::read_input(file);
  if (xml.find("<!DOCTYPE") != std::string::npos)
    problems.push_back(file.string() + ": a DOCTYPE (its entities would make SUMO read other files); expected none");
  for (const Tag& tag : opening_tags(xml)) {
    const auto where = [&](const std::string& attribute, const std::string& value) {
      return file.string() + ":" + std::to_string(tag.line) + ": <" + tag.name + "> " + attribute + "=\"" + value +
             "\"";
    };
    for (const auto& [name, value] : tag.attributes) {
      if (name == "file" || name == "output" || name == "dest" || name == "edgesFile")
        problems.push_back(where(name, value) +
                           ": makes SUMO write or open a file of the network's choosing (outside --out); expected no "
                           "file, output, dest or edgesFile attribute in the files SUMO loads");
      else if (tag.name == "param" && name == "key" && (value.ends_with(".file") || value.ends_with(".output")))
        problems.push_back(where(name, value) +
                           ": makes a SUMO device write a file of the network's choosing (outside --out); expected no "
                           "*.file or *.output param in the files SUMO loads");
      else if (tag.name == "include" && name == "href") {
        const fs::path included = (file.parent_path() / value).lexically_normal();
        try {
          io::check_input(included);
          scan(included, seen, problems);
        } catch (const io::InputFileError& e) {
          problems.push_back(where(name, value) + ": " + e.reason());
        }
      }
    }
  }
}

}  // namespace

std::vector<std::string> loaded_file_problems(const fs::path& file) {
  std::set<fs::path> seen;
  std::vector<std::string> problems;
  scan(file, seen, problems);
  return problems;
}

}  // namespace ergopark::sumo
