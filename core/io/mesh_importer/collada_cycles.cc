#include "core/io/mesh_importer/collada_cycles.h"

#include <cstring>
#include <map>
#include <vector>

#include <pugixml.hpp>

namespace graspsim::mesh_importer {

namespace {

// Nodes and what each leads to: its child nodes and the nodes it instances.
struct NodeGraph {
  std::vector<std::string> ids;          // "" for nodes without an id
  std::vector<std::vector<int>> children;            // by node index: the nodes directly inside it
  std::vector<std::vector<std::string>> instanced;  // by node index: the ids its instance_nodes name
  std::map<std::string, int> by_id;
};

// One pass over the document without recursion (its depth is the file's to choose).
NodeGraph buildGraph(const pugi::xml_document& doc) {
  NodeGraph g;
  std::vector<std::pair<pugi::xml_node, int>> todo{{doc.document_element(), -1}};  // element, enclosing node
  while (!todo.empty()) {
    auto [el, owner] = todo.back();
    todo.pop_back();
    if (std::strcmp(el.name(), "node") == 0) {
      const int self = static_cast<int>(g.ids.size());
      g.ids.push_back(el.attribute("id").value());
      g.children.emplace_back();
      g.instanced.emplace_back();
      if (!g.ids.back().empty()) g.by_id.emplace(g.ids.back(), self);
      if (owner >= 0) g.children[owner].push_back(self);
      owner = self;
    } else if (std::strcmp(el.name(), "instance_node") == 0 && owner >= 0) {
      const char* url = el.attribute("url").value();
      if (url[0] == '#') g.instanced[owner].push_back(url + 1);
    }
    for (pugi::xml_node c = el.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) todo.emplace_back(c, owner);
  }
  return g;
}

std::vector<int> successors(const NodeGraph& g, int n) {
  std::vector<int> next = g.children[n];
  for (const auto& id : g.instanced[n])
    if (auto it = g.by_id.find(id); it != g.by_id.end()) next.push_back(it->second);
  return next;
}

// Depth-first search with an explicit stack; a successor still on the stack closes a cycle.
int nodeOnCycle(const NodeGraph& g) {
  enum Colour : char { Unseen, OnStack, Done };
  std::vector<Colour> colour(g.ids.size(), Unseen);
  for (size_t root = 0; root < g.ids.size(); ++root) {
    if (colour[root] != Unseen) continue;
    std::vector<std::pair<int, std::vector<int>>> stack{{int(root), successors(g, int(root))}};
    colour[root] = OnStack;
    while (!stack.empty()) {
      auto& [n, next] = stack.back();
      if (next.empty()) {
        colour[n] = Done;
        stack.pop_back();
        continue;
      }
      const int m = next.back();
      next.pop_back();
      if (colour[m] == OnStack) return m;
      if (colour[m] == Unseen) {
        colour[m] = OnStack;
        stack.emplace_back(m, successors(g, m));
      }
    }
  }
  return -1;
}

}  // namespace

std::string findInstanceCycle(const std::string& path) {
  pugi::xml_document doc;
  if (!doc.load_file(path.c_str(), pugi::parse_minimal)) return {};
  const NodeGraph g = buildGraph(doc);
  const int n = nodeOnCycle(g);
  if (n < 0) return {};
  return g.ids[n].empty() ? "(a node without id)" : g.ids[n];
}

}  // namespace graspsim::mesh_importer
