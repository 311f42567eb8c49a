// Checks of a parsed scene document as a whole, before any element of it is read: nesting no
// deeper than the load allows (the reader recurses once per level, so depth is stack), and no
// attribute given twice on one element (pugixml keeps both, and a reader asking by name would
// silently get the first).
#pragma once

#include <string>

#include <pugixml.hpp>

#include "core/common/error.h"
#include "core/io/xml_element.h"

namespace graspsim {

// `base_depth` is the depth of the <include> that brought the file in (0 for the top-level
// file), so depth counts through includes; the root element is at base_depth + 1. Reports every
// duplicate attribute and the first element deeper than `max_depth`; returns false when the
// document is too deep to be read at all.
bool checkDocumentShape(pugi::xml_node root, int base_depth, int max_depth, const std::string& file,
                        const LineIndex& lines, Diagnostics& diag);

// The depth of `element` within its document (the root element is 1).
int depthInDocument(pugi::xml_node element);

}  // namespace graspsim
