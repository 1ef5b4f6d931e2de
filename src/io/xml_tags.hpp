#pragma once
// The little XML the readers of our own VTK files need (io/vtu_reader, io/pvd_reader,
// io/pvtu_reader): the tags of a header, one after the other, with their attributes unescaped.
// Not a general XML parser: no comments, CDATA or entities beyond the five that
// xml_escape_attribute writes.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace houle::xml {

struct Tag {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes; ///< values unescaped
  bool closing = false;                                        ///< </name>
  bool self_closing = false;                                   ///< <name .../>
  std::size_t offset = 0;                                      ///< of the '<' in the text

  /// The value of an attribute, or nullopt.
  std::optional<std::string_view> get(std::string_view key) const;
};

/// Every tag of `text` in order (the <?xml ...?> declaration is skipped). Throws
/// std::runtime_error naming the offset for an unterminated tag, a malformed attribute or an
/// unknown entity.
std::vector<Tag> parse_tags(std::string_view text);

/// parse_tags for the text of the file `path`: the readers' error, an IoError "cannot read
/// '<path>': <what is wrong>".
std::vector<Tag> parse_file_tags(const std::filesystem::path& path, std::string_view text);

/// Reverses xml_escape_attribute (&amp; &lt; &gt; &quot; &apos;). Throws std::runtime_error for
/// any other entity.
std::string unescape(std::string_view text);

} // namespace houle::xml
