// Scene text must be valid UTF-8: pugixml passes bytes through unchecked, and names or messages
// holding broken sequences would travel on into results, JSON and the viewer.
#pragma once

#include <string>
#include <string_view>

namespace graspsim {

// The offset of the first byte that does not belong to a well-formed UTF-8 sequence (overlong
// forms, surrogates and code points above U+10FFFF included), or of the first NUL byte;
// std::string_view::npos when the text is valid.
size_t findInvalidUtf8(std::string_view text);

// "invalid UTF-8 (byte 0xE9) at column 19; ..." (or "a NUL byte at ...") for the byte at `offset`
// that findInvalidUtf8 found; the column counts bytes from the start of its line, from 1.
std::string describeInvalidUtf8(std::string_view text, size_t offset);

}  // namespace graspsim
