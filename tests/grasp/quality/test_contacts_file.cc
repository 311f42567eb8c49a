// The contact set file of `graspsim quality`: what is written reads back exactly, and a bad file
// lists every problem at once, each naming the file and the field.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/common/error.h"
#include "grasp/quality/contacts_file.h"

namespace graspsim {
namespace {

using json = nlohmann::json;

ContactsFile threeFingerGrasp() {
  ContactsFile f;
  for (int i = 0; i < 3; ++i) {
    const double a = 2 * kPi * i / 3 + 0.1;
    const Vec3 u(std::cos(a), std::sin(a), 0.0);
    f.contacts.push_back({0.05 * u + Vec3(0.001, -0.002, 0.03), -u, 0.4 + 0.1 * i});
  }
  f.com = Vec3(0.001, -0.002, 0.03);
  f.options.rho = 0.05;
  f.options.edges = 12;
  return f;
}

std::vector<std::string> problemsOf(const json& doc) {
  std::vector<std::string> out;
  try {
    contactsFromJson(doc, "bad.json");
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics()) out.push_back(d.str());
  }
  return out;
}

TEST(ContactsFile, WrittenFileReadsBackExactly) {
  const ContactsFile f = threeFingerGrasp();
  const json written = contactsToJson(f);
  const ContactsFile back = contactsFromJson(json::parse(written.dump()), "round trip");
  ASSERT_EQ(back.contacts.size(), 3u);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.contacts[i].p, f.contacts[i].p);
    EXPECT_EQ(back.contacts[i].n, f.contacts[i].n);
    EXPECT_EQ(back.contacts[i].mu, f.contacts[i].mu);
  }
  EXPECT_EQ(back.com, f.com);
  EXPECT_EQ(back.options.rho, f.options.rho);
  EXPECT_EQ(back.options.edges, 12);
  EXPECT_EQ(contactsToJson(back), written);
  // Three contacts 120° apart with friction hold the object: the quality is the struct's, bit for bit.
  const GraspQuality from_file = evaluateGrasp(back.contacts, back.com, back.options);
  EXPECT_TRUE(from_file.force_closure);
  EXPECT_EQ(from_file.epsilon, evaluateGrasp(f.contacts, f.com, f.options).epsilon);
}

TEST(ContactsFile, EdgesDefaultToEight) {
  json doc = contactsToJson(threeFingerGrasp());
  doc.erase("edges");
  EXPECT_EQ(contactsFromJson(doc, "t").options.edges, 8);
}

TEST(ContactsFile, EveryProblemIsListedOnce) {
  const json doc = json::parse(R"({"contacts": [{"p": [0, 0], "n": [0, 0, 2], "mu": -1}, {"p": [0, 0, 0], "mu": 0.5, "normal": [1, 0, 0]}],
                                   "com": [0, null, 0], "rho": 0, "edges": 65, "units": "m"})");
  EXPECT_EQ(problemsOf(doc), (std::vector<std::string>{
                                 "bad.json: contacts[0].p: expected 3 numbers",
                                 "bad.json: contacts[0].n: not a unit vector (|n| = 2)",
                                 "bad.json: contacts[0].mu: must be >= 0",
                                 "bad.json: contacts[1].n: required",
                                 "bad.json: contacts[1]: unknown field 'normal' (known: p, n, mu)",
                                 "bad.json: com: expected 3 numbers",
                                 "bad.json: rho: must be > 0",
                                 "bad.json: edges: must be an integer in 3..64",
                                 "bad.json: unknown field 'units' (known: contacts, com, rho, edges)"}));
  // A contact that is not an object is one problem, not one per missing field.
  EXPECT_EQ(problemsOf(json::parse(R"({"contacts": [7], "com": [0, 0, 0], "rho": 0.05})")),
            (std::vector<std::string>{"bad.json: contacts[0]: expected an object (key: value pairs)"}));
  EXPECT_EQ(problemsOf(json::array()), (std::vector<std::string>{"bad.json: expected an object (key: value pairs)"}));
}

TEST(ContactsFile, NormalsMustBeUnitWithinRoundOff) {
  json doc = contactsToJson(threeFingerGrasp());
  doc["contacts"][1]["n"] = {0.0, 0.0, 1.0 + 1e-7};
  EXPECT_NO_THROW(contactsFromJson(doc, "t"));
  doc["contacts"][1]["n"] = {0.0, 0.0, 1.0 + 1e-5};
  EXPECT_EQ(problemsOf(doc).size(), 1u);
}

TEST(ContactsFile, YamlReadsLikeJson) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string stem = "graspsim_contacts_" + std::to_string(::getpid());
  const std::string js = (dir / (stem + ".json")).string(), yaml = (dir / (stem + ".yaml")).string();
  std::ofstream(js) << contactsToJson(threeFingerGrasp()).dump();
  std::ofstream(yaml) << "contacts:\n  - {p: [0.05, 0, 0], n: [-1, 0, 0], mu: 0.5}\ncom: [0, 0, 0]\nrho: 0.05\n";
  EXPECT_EQ(contactsToJson(readContactsFile(js)), contactsToJson(threeFingerGrasp()));
  const ContactsFile y = readContactsFile(yaml);
  ASSERT_EQ(y.contacts.size(), 1u);
  EXPECT_EQ(y.contacts[0].n, Vec3(-1, 0, 0));
  EXPECT_EQ(y.options.rho, 0.05);
  std::filesystem::remove(js);
  std::filesystem::remove(yaml);
  try {
    readContactsFile(js);
    ADD_FAILURE() << "a missing file must be an error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().front().str(), js + ": cannot open contacts file");
  }
}

}  // namespace
}  // namespace graspsim
