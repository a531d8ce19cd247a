// Checks of a text file before it is parsed: size, binary data, UTF-8, line ends.
#include "hribench/core/text_input.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>

#include <fmt/format.h>

#include "hribench/io/files.h"

namespace hribench::core {
namespace {

/// Length of the UTF-8 sequence at text[i], 0 when it is not a valid one (overlong forms,
/// surrogates and code points past U+10FFFF included).
size_t utf8_length(const std::string& text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  size_t n = 0;
  unsigned min = 0;
  unsigned cp = 0;
  if (b < 0x80) return 1;
  if (b >= 0xC2 && b <= 0xDF) {
    n = 2, min = 0x80, cp = b & 0x1Fu;
  } else if (b >= 0xE0 && b <= 0xEF) {
    n = 3, min = 0x800, cp = b & 0x0Fu;
  } else if (b >= 0xF0 && b <= 0xF4) {
    n = 4, min = 0x10000, cp = b & 0x07u;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0u) != 0x80u) return 0;
    cp = (cp << 6) | (byte(i + k) & 0x3Fu);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

}  // namespace

std::string checked_text(std::string text, const std::string& source, const char* what) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  int line = 1;
  int column = 1;
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) text[i] = '\n';
    if (text[i] == '\n') {
      ++line, column = 1, ++i;
      continue;
    }
    if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7F) {
      throw InputError(source, line, column,
                       fmt::format("not a text file: byte 0x{:02X} (a {} file is text)", c, what));
    }
    const size_t n = utf8_length(text, i);
    if (n == 0) {
      throw InputError(
          source, line, column,
          fmt::format("byte 0x{:02X} is not UTF-8 text (save the {} file as UTF-8)", c, what));
    }
    i += n;
    ++column;
  }
  return text;
}

std::string read_text_file(const std::string& path, size_t max_bytes, const char* what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path, 0, 0, fmt::format("cannot read the {}: it is a directory", what));
  }
  errno = 0;
  std::optional<std::string> text = io::read_file(path, max_bytes);
  if (!text && errno == EFBIG) {
    const auto size = std::filesystem::file_size(path, ec);
    throw InputError(
        path, 0, 0,
        ec ? fmt::format("the {} file is larger than {} bytes, the most read", what, max_bytes)
           : fmt::format("the {} file is {} bytes; at most {} are read", what, size, max_bytes));
  }
  if (!text) {
    throw InputError(path, 0, 0,
                     errno != 0 ? fmt::format("cannot open the {}: {}", what, std::strerror(errno))
                                : fmt::format("cannot read the {}", what));
  }
  return std::move(*text);
}

}  // namespace hribench::core
