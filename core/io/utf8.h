// Scene text must be valid UTF-8: pugixml passes bytes through unchecked, and names or messages
// holding broken sequences would travel on into results, JSON and the viewer.
#pragma once

#include <string_view>

namespace graspsim {

// The offset of the first byte that does not belong to a well-formed UTF-8 sequence (overlong
// forms, surrogates and code points above U+10FFFF included), or of the first NUL byte;
// std::string_view::npos when the text is valid.
size_t findInvalidUtf8(std::string_view text);

}  // namespace graspsim
