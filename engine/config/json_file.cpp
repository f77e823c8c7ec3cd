#include "engine/config/json_file.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace storesep::config {

std::optional<nlohmann::json> ParseJsonText(const std::string& text, const std::string& display_name,
                                            std::vector<std::string>& errors) {
  if (std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c); })) {
    errors.push_back(display_name + ": empty file (expected a JSON object)");
    return std::nullopt;
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    // error.byte is the 1-based offset of the character where parsing stopped.
    const std::size_t offset = std::min<std::size_t>(error.byte == 0 ? 0 : error.byte - 1, text.size());
    std::size_t line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    }
    const std::size_t column = offset - line_start + 1;
    // nlohmann's message starts "[json.exception.parse_error.101] parse error at line L, column C: ".
    std::string reason = error.what();
    if (const auto colon = reason.find(": "); colon != std::string::npos) reason = reason.substr(colon + 2);
    errors.push_back(display_name + ":" + std::to_string(line) + ":" + std::to_string(column) + ": malformed JSON: " + reason);
    return std::nullopt;
  }
}

std::optional<nlohmann::json> ReadJsonFile(const std::filesystem::path& path, const std::string& display_name,
                                           std::vector<std::string>& errors) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    errors.push_back(display_name + ": cannot open file");
    return std::nullopt;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return ParseJsonText(buffer.str(), display_name, errors);
}

}  // namespace storesep::config
