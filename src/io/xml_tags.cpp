#include "io/xml_tags.hpp"

#include "io/atomic_file.hpp"

#include <fmt/format.h>
#include <stdexcept>

namespace houle::xml {

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == ':' || c == '.';
}

/// The tag whose body (between '<' and '>') is `body`.
Tag parse_body(std::string_view body, std::size_t offset) {
  Tag tag;
  tag.offset = offset;
  std::size_t i = 0;
  if (i < body.size() && body[i] == '/') {
    tag.closing = true;
    ++i;
  }
  if (!body.empty() && body.back() == '/') {
    tag.self_closing = true;
    body.remove_suffix(1);
  }
  const std::size_t name_begin = i;
  while (i < body.size() && is_name_char(body[i]))
    ++i;
  tag.name = std::string(body.substr(name_begin, i - name_begin));
  if (tag.name.empty())
    throw std::runtime_error(fmt::format("tag without a name at byte {}", offset));
  for (;;) {
    while (i < body.size() && is_space(body[i]))
      ++i;
    if (i == body.size()) break;
    const std::size_t key_begin = i;
    while (i < body.size() && is_name_char(body[i]))
      ++i;
    const std::string_view key = body.substr(key_begin, i - key_begin);
    if (key.empty() || i + 1 >= body.size() || body[i] != '=' || body[i + 1] != '"') {
      throw std::runtime_error(
          fmt::format("malformed attribute in tag <{}> at byte {}", tag.name, offset));
    }
    i += 2;
    const std::size_t end = body.find('"', i);
    if (end == std::string_view::npos) {
      throw std::runtime_error(
          fmt::format("unterminated attribute value in tag <{}> at byte {}", tag.name, offset));
    }
    tag.attributes.emplace_back(std::string(key), unescape(body.substr(i, end - i)));
    i = end + 1;
  }
  return tag;
}

} // namespace

std::optional<std::string_view> Tag::get(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return std::string_view(v);
  return std::nullopt;
}

std::vector<Tag> parse_tags(std::string_view text) {
  std::vector<Tag> tags;
  for (std::size_t at = text.find('<'); at != std::string_view::npos; at = text.find('<', at)) {
    const std::size_t end = text.find('>', at);
    if (end == std::string_view::npos) {
      throw std::runtime_error(fmt::format("unterminated tag at byte {}", at));
    }
    const std::string_view body = text.substr(at + 1, end - at - 1);
    if (!(body.size() >= 2 && body.front() == '?' && body.back() == '?')) {
      tags.push_back(parse_body(body, at));
    }
    at = end + 1;
  }
  return tags;
}

std::vector<Tag> parse_file_tags(const std::filesystem::path& path, std::string_view text) {
  try {
    return parse_tags(text);
  } catch (const std::runtime_error& e) {
    throw IoError(fmt::format("cannot read '{}': {}", path.string(), e.what()));
  }
}

std::string unescape(std::string_view text) {
  static constexpr std::pair<std::string_view, char> kEntities[] = {
      {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] != '&') {
      out += text[i++];
      continue;
    }
    bool replaced = false;
    for (const auto& [entity, c] : kEntities) {
      if (text.substr(i, entity.size()) == entity) {
        out += c;
        i += entity.size();
        replaced = true;
        break;
      }
    }
    if (!replaced)
      throw std::runtime_error(fmt::format("unknown XML entity at '{}'", text.substr(i, 8)));
  }
  return out;
}

} // namespace houle::xml
