#pragma once
// Plain-text reads and edits of SUMO's XML files (a network's lanes and parking areas, its bus flows):
// opening tags found and rewritten, everything else kept byte for byte.
#include <functional>
#include <vector>
#include <string>

namespace ergopark::sumo {

// `xml` with every opening tag of element `name` replaced by edit(tag).
std::string edit_tags(const std::string& xml, const std::string& name, const std::function<std::string(std::string)>& edit);
// Every opening tag of element `name`, in order.
std::vector<std::string> tags_of(const std::string& xml, const std::string& name);
// An opening tag's attribute value, "" when it has none.
std::string attribute_of(const std::string& tag, const std::string& attribute);
// An opening tag with `attribute` set to `value` (replaced, or added at its end).
std::string with_attribute(std::string tag, const std::string& attribute, const std::string& value);

}  // namespace ergopark::sumo
