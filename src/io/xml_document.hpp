#pragma once
// The XML of the VTK files houle reads back (.vtu headers, .pvtu, .pvd), parsed by pugixml
// (Debian libpugixml-dev): the readers walk its document; this file only turns pugixml's parse
// status into the readers' error.
#include <filesystem>
#include <pugixml.hpp>
#include <string_view>

namespace houle {

/// Parses `text`, the XML of the file `path`, into `doc`. Throws IoError "cannot read '<path>':
/// XML error at byte N: <pugixml's description>".
void parse_xml(pugi::xml_document& doc, std::string_view text, const std::filesystem::path& path);

/// The value of attribute `name` of `node`, or an empty view where it has none.
inline std::string_view attribute(const pugi::xml_node& node, const char* name) {
  return node.attribute(name).as_string();
}

} // namespace houle
