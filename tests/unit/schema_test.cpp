// scenarios/schema/scenario.schema.json against the loader, both ways: every key the loader asks for
// (scenario::KeysRead, over every bundled and test scenario, good and bad) is declared in the schema with
// a type that admits what the loader reads, and every key the schema declares is one the loader asks for.
#include "scenario/scenario.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

namespace ergopark::scenario {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kSource = ERGOPARK_SOURCE_DIR;

json load_schema() {
  std::ifstream in(kSource / "scenarios/schema/scenario.schema.json");
  return json::parse(in);
}

// Follows a local "$ref": "#/definitions/<name>".
const json& resolved(const json& schema, const json& node) {
  if (!node.contains("$ref")) return node;
  const std::string ref = node["$ref"];
  return resolved(schema, schema["definitions"][ref.substr(ref.rfind('/') + 1)]);
}

// The alternatives a node admits: itself, or the members of its oneOf/anyOf.
std::vector<const json*> alternatives(const json& schema, const json& node) {
  const json& n = resolved(schema, node);
  std::vector<const json*> out{&n};
  for (const char* key : {"oneOf", "anyOf"})
    if (n.contains(key))
      for (const json& member : n[key])
        for (const json* a : alternatives(schema, member)) out.push_back(a);
  return out;
}

// The schema's key paths, in the loader's spelling with lists as [] and named keys (suburbs, classes,
// attributes) as *, each with the JSON types its value may take.
// A list's items are no keys of their own (the loader reads a list whole): only their keys count.
void declared(const json& schema, const json& node, const std::string& path, std::map<std::string, std::set<std::string>>& out,
              bool key = true) {
  for (const json* n : alternatives(schema, node)) {
    if (key && n->contains("type")) {
      if ((*n)["type"].is_string()) out[path].insert((*n)["type"].get<std::string>());
      else for (const auto& t : (*n)["type"]) out[path].insert(t.get<std::string>());
    }
    if (key && n->contains("enum")) out[path].insert("string");
    const std::string prefix = path.empty() ? "" : path + ".";
    if (n->contains("properties"))
      for (const auto& [name, value] : (*n)["properties"].items()) declared(schema, value, prefix + name, out);
    if (n->contains("additionalProperties") && (*n)["additionalProperties"].is_object())
      declared(schema, (*n)["additionalProperties"], prefix + "*", out);
    if (n->contains("items") && (*n)["items"].is_object()) declared(schema, (*n)["items"], path + "[]", out, false);
  }
}

// A read path in the schema's spelling: indices become [], and a key the schema does not name at that
// place becomes * where the schema has named keys there.
std::string normalised(const std::string& read, const std::map<std::string, std::set<std::string>>& schema_keys) {
  const std::string indexed = std::regex_replace(read, std::regex(R"(\[\d+\])"), "[]");
  std::string out;
  std::size_t start = 0;
  while (start <= indexed.size()) {
    const std::size_t dot = indexed.find('.', start);
    std::string part = indexed.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const std::string prefix = out.empty() ? "" : out + ".";
    if (!schema_keys.count(prefix + part)) {
      const std::size_t bracket = part.find('[');
      const std::string star = "*" + (bracket == std::string::npos ? "" : part.substr(bracket));
      if (schema_keys.count(prefix + star)) part = star;
    }
    out = prefix + part;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return out;
}

std::vector<fs::path> scenarios() {
  std::vector<fs::path> out;
  for (const char* dir : {"scenarios", "tests/data", "tests/data/bad", "tests/data/schema"})
    for (const auto& entry : fs::directory_iterator(kSource / dir))
      if (entry.path().extension() == ".yaml") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

KeysRead keys_read_by_loader() {
  KeysRead keys;
  for (const auto& path : scenarios()) {
    try {
      (void)load_scenario(path, &keys);
    } catch (const InputError& e) {  // the bad ones (and a town not fetched): what they read before failing counts too
      // The scenarios written for this test count only if they load in full.
      EXPECT_NE(path.parent_path().filename(), "schema") << path << " is meant to load: " << e.what();
    }
  }
  return keys;
}

TEST(Schema, DeclaresEveryKeyTheLoaderReadsWithItsType) {
  const json schema = load_schema();
  std::map<std::string, std::set<std::string>> schema_keys;
  declared(schema, schema, "", schema_keys);
  const std::map<std::string, std::set<std::string>> admits{
      {"number", {"number"}}, {"integer", {"integer", "number"}}, {"string", {"string"}}, {"boolean", {"boolean"}}};
  for (const auto& [read, kinds] : keys_read_by_loader()) {
    const std::string key = normalised(read, schema_keys);
    const auto found = schema_keys.find(key);
    if (found == schema_keys.end()) {
      ADD_FAILURE() << "the loader reads " << read << " (" << key << "), which the schema does not declare";
      continue;
    }
    for (const auto& kind : kinds) {
      if (kind == "any") continue;
      bool ok = false;
      for (const auto& type : admits.at(kind)) ok = ok || found->second.count(type);
      EXPECT_TRUE(ok) << read << ": the loader reads " << kind << ", the schema does not admit it";
    }
  }
}

TEST(Schema, DeclaresOnlyKeysTheLoaderReads) {
  const json schema = load_schema();
  std::map<std::string, std::set<std::string>> schema_keys;
  declared(schema, schema, "", schema_keys);
  std::set<std::string> read;
  for (const auto& entry : keys_read_by_loader()) read.insert(normalised(entry.first, schema_keys));
  for (const auto& entry : schema_keys)
    if (!entry.first.empty() && !read.count(entry.first))
      ADD_FAILURE() << "the schema declares " << entry.first << ", which the loader never reads";
}

}  // namespace
}  // namespace ergopark::scenario
