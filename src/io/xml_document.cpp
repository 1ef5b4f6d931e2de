#include "io/xml_document.hpp"

#include "io/atomic_file.hpp"

#include <fmt/format.h>

namespace houle {

void parse_xml(pugi::xml_document& doc, std::string_view text, const std::filesystem::path& path) {
  const pugi::xml_parse_result r =
      doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!r) {
    throw IoError(fmt::format("cannot read '{}': XML error at byte {}: {}", path.string(), r.offset,
                              r.description()));
  }
}

} // namespace houle
