// What every text file the bench reads (a scenario, a sweep, a CSV table) must be before a
// parser sees it: not too large, text and not binary data, UTF-8. The readers call it so
// that a hostile or mistaken file (a 100 MB file, an image, a file saved with old Mac line
// ends) gets a message that says what is wrong with it, at its position.
#ifndef HRIBENCH_CORE_TEXT_INPUT_H_
#define HRIBENCH_CORE_TEXT_INPUT_H_

#include <cstddef>
#include <string>

#include "hribench/core/input_error.h"

namespace hribench::core {

/// Largest scenario or sweep file read, bytes (1 MiB; shipped ones are under 4 KiB, and a
/// larger file is refused before it is parsed, so it cannot exhaust memory).
inline constexpr size_t kMaxYamlBytes = size_t{1} << 20;
/// Largest CSV table read, bytes (256 MiB: the trace of a run of hours).
inline constexpr size_t kMaxCsvBytes = size_t{256} << 20;

/// `text` made ready for a parser, or an InputError in `source` at the offending byte's
/// line and column: a control character other than tab, LF and CR (binary data: "not a
/// text file: byte 0x00 at ...") or bytes that are not UTF-8. A leading UTF-8 byte order
/// mark is removed, and old Mac line ends (a CR alone) become LF, so such a file reads
/// with its lines as an editor shows them (CRLF is left as it is: both parsers take it).
/// `what` names the kind of file in messages ("scenario", "sweep", "CSV table").
std::string checked_text(std::string text, const std::string& source, const char* what);

/// The whole file `path`, at most `max_bytes` long; a larger file, a directory or a file
/// that cannot be read is an InputError naming the file, without a position ("the WHAT
/// file is 104857600 bytes; at most 1048576 are read").
std::string read_text_file(const std::string& path, size_t max_bytes, const char* what);

}  // namespace hribench::core

#endif  // HRIBENCH_CORE_TEXT_INPUT_H_
