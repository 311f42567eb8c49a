#include "core/io/xml_document_checks.h"

#include <cstring>
#include <set>
#include <utility>
#include <vector>

namespace graspsim {

namespace {

struct CStrLess {
  bool operator()(const char* a, const char* b) const { return std::strcmp(a, b) < 0; }
};

void reportDuplicateAttributes(pugi::xml_node el, const std::string& file, const LineIndex& lines, Diagnostics& diag) {
  std::set<const char*, CStrLess> seen;
  for (pugi::xml_attribute a = el.first_attribute(); a; a = a.next_attribute())
    if (!seen.insert(a.name()).second)
      diag.error({file, lines.lineOf(el.offset_debug())},
                 std::string("<") + el.name() + "> gives attribute '" + a.name() + "' more than once");
}

}  // namespace

bool checkDocumentShape(pugi::xml_node root, int base_depth, int max_depth, const std::string& file,
                        const LineIndex& lines, Diagnostics& diag) {
  // Iterative: the document's depth is not yet known to be safe for recursion.
  std::vector<std::pair<pugi::xml_node, int>> todo{{root, base_depth + 1}};
  while (!todo.empty()) {
    const auto [el, depth] = todo.back();
    todo.pop_back();
    if (depth > max_depth) {
      diag.error({file, lines.lineOf(el.offset_debug())},
                 "<" + std::string(el.name()) + "> is nested " + std::to_string(depth) + " elements deep (through " +
                     "includes), more than the limit " + std::to_string(max_depth));
      return false;
    }
    reportDuplicateAttributes(el, file, lines, diag);
    for (pugi::xml_node c = el.last_child(); c; c = c.previous_sibling())
      if (c.type() == pugi::node_element) todo.emplace_back(c, depth + 1);
  }
  return true;
}

int depthInDocument(pugi::xml_node element) {
  int depth = 0;
  for (pugi::xml_node n = element; n && n.type() == pugi::node_element; n = n.parent()) ++depth;
  return depth;
}

}  // namespace graspsim
