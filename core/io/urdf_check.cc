#include "core/io/urdf_check.h"

#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <vector>

namespace graspsim {

namespace {

// Attributes URDF gives as numbers (one or several, whitespace separated).
const std::set<std::string> kNumericAttributes = {"xyz", "rpy", "value", "ixx", "ixy", "ixz", "iyy", "iyz", "izz",
                                                  "lower", "upper", "effort", "velocity", "size", "radius", "length",
                                                  "scale", "rgba", "multiplier", "offset", "damping", "friction"};
const std::set<std::string> kJointTypes = {"revolute", "continuous", "prismatic", "fixed"};

class UrdfChecker {
 public:
  UrdfChecker(const std::string& path, const LineIndex& lines, Diagnostics& diag) : path_(path), lines_(lines), diag_(diag) {}

  UrdfElements check(const pugi::xml_document& doc) {
    out_.robot = doc.document_element();
    if (std::string(out_.robot.name()) != "robot") {
      error(out_.robot, std::string("root element must be <robot> (a URDF file), got <") + out_.robot.name() + ">");
      return out_;
    }
    checkNumbers(out_.robot);
    collect();
    for (const auto& [name, joint] : out_.joints) checkJoint(name, joint);
    for (const auto& [name, link] : out_.links) checkMass(name, link);
    checkTree();
    return out_;
  }

 private:
  void error(pugi::xml_node n, const std::string& message) {
    diag_.error({path_, lines_.lineOf(n.offset_debug())}, message);
  }

  // Every numeric attribute anywhere in the document: finite numbers only.
  void checkNumbers(pugi::xml_node n) {
    for (pugi::xml_attribute a = n.first_attribute(); a; a = a.next_attribute()) {
      if (!kNumericAttributes.count(a.name())) continue;
      if (std::string(n.name()) == "mimic" && std::string(a.name()) == "joint") continue;
      std::istringstream in(a.value());
      std::string token;
      while (in >> token) {
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end == token.c_str() || *end != '\0' || !std::isfinite(v))
          error(n, "<" + std::string(n.name()) + "> attribute '" + a.name() + "': '" + token + "' is not a finite number");
      }
    }
    for (pugi::xml_node c = n.first_child(); c; c = c.next_sibling())
      if (c.type() == pugi::node_element) checkNumbers(c);
  }

  void collect() {
    for (pugi::xml_node n = out_.robot.first_child(); n; n = n.next_sibling()) {
      const std::string tag = n.name();
      if (tag != "link" && tag != "joint") continue;
      const std::string name = n.attribute("name").value();
      auto& table = tag == "link" ? out_.links : out_.joints;
      if (name.empty()) error(n, "<" + tag + "> needs a name");
      else if (!table.emplace(name, n).second) error(n, tag + " '" + name + "' is defined twice");
    }
    if (out_.links.empty()) error(out_.robot, "the robot has no <link>");
  }

  void checkJoint(const std::string& name, pugi::xml_node joint) {
    const std::string type = joint.attribute("type").value();
    if (!kJointTypes.count(type))
      error(joint, "joint '" + name + "': type '" + type + "' is not one graspsim has (revolute, continuous, prismatic, fixed)");
    for (const char* side : {"parent", "child"}) {
      const std::string link = joint.child(side).attribute("link").value();
      if (link.empty()) error(joint, "joint '" + name + "' needs <" + side + " link=\"...\"/>");
      else if (!out_.links.count(link)) error(joint, "joint '" + name + "': " + side + " link '" + link + "' is not a link of this robot");
    }
    if (pugi::xml_node mimic = joint.child("mimic")) {
      const std::string other = mimic.attribute("joint").value();
      if (!out_.joints.count(other)) error(mimic, "joint '" + name + "' mimics '" + other + "', which is not a joint of this robot");
    }
    if (pugi::xml_node limit = joint.child("limit"); limit && type != "continuous" && type != "fixed") {
      const double lower = limit.attribute("lower").as_double(0), upper = limit.attribute("upper").as_double(0);
      if (lower > upper) error(limit, "joint '" + name + "': lower limit above the upper one");
    } else if (type == "revolute" || type == "prismatic") {
      error(joint, "joint '" + name + "' (" + type + ") needs <limit lower=\"\" upper=\"\"/>");
    }
  }

  void checkMass(const std::string& name, pugi::xml_node link) {
    pugi::xml_node inertial = link.child("inertial");
    if (!inertial) return;
    pugi::xml_node mass = inertial.child("mass");
    if (!mass) return error(inertial, "link '" + name + "': <inertial> needs <mass value=\"\"/>");
    if (!(mass.attribute("value").as_double(0) > 0))
      error(mass, "link '" + name + "': mass must be > 0 [kg], got '" + mass.attribute("value").value() + "'");
  }

  // One parent joint per link, no cycle, one root.
  void checkTree() {
    std::map<std::string, std::string> parent_of;  // child link -> joint
    for (const auto& [name, joint] : out_.joints) {
      const std::string child = joint.child("child").attribute("link").value();
      if (child.empty() || !out_.links.count(child)) continue;
      if (auto [it, fresh] = parent_of.emplace(child, name); !fresh)
        error(joint, "link '" + child + "' is the child of two joints, '" + it->second + "' and '" + name + "'");
    }
    std::vector<std::string> roots;
    for (const auto& [link, node] : out_.links) {
      if (!parent_of.count(link)) roots.push_back(link);
      if (const std::string cycle = cycleThrough(link, parent_of); !cycle.empty())
        error(node, "joint cycle: " + cycle + " (a URDF robot is a tree)");
    }
    if (roots.size() > 1) {
      std::string names;
      for (const auto& r : roots) names += (names.empty() ? "'" : ", '") + r + "'";
      error(out_.robot, "the robot has " + std::to_string(roots.size()) + " root links (" + names + "); a URDF robot is one tree");
    }
  }

  // "a -> b -> a" when following parents from `start` comes back to it, "" otherwise; each cycle
  // is reported once, from its smallest link name.
  std::string cycleThrough(const std::string& start, const std::map<std::string, std::string>& parent_of) const {
    std::string chain = start, link = start;
    for (size_t hops = 0; hops <= out_.links.size(); ++hops) {
      auto it = parent_of.find(link);
      if (it == parent_of.end()) return "";
      link = out_.joints.at(it->second).child("parent").attribute("link").value();
      if (link < start) return "";
      chain += " -> " + link;
      if (link == start) return chain;
    }
    return "";
  }

  const std::string& path_;
  const LineIndex& lines_;
  Diagnostics& diag_;
  UrdfElements out_;
};

}  // namespace

UrdfElements checkUrdfDocument(const pugi::xml_document& doc, const std::string& path, const LineIndex& lines,
                               Diagnostics& diag) {
  return UrdfChecker(path, lines, diag).check(doc);
}

}  // namespace graspsim
