#include "core/io/mesh_importer/declared_sizes.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace graspsim::mesh_importer {

namespace {

std::string n2s(uint64_t n) { return std::to_string(n); }

// A line without its comment ('#' to the end) and surrounding blanks; form feeds and NULs count
// as blank because assimp's line reader takes them for line ends.
std::string dataOf(const std::string& line) {
  static const std::string blank(" \t\r\f\v\0", 6);
  const std::string s = line.substr(0, line.find('#'));
  const auto a = s.find_first_not_of(blank);
  return a == std::string::npos ? "" : s.substr(a, s.find_last_not_of(blank) - a + 1);
}

// `faces` (named `noun`) each give at least one triangle.
std::string checkCounts(uint64_t vertices, uint64_t faces, const SizeCaps& caps, const char* what, const char* noun) {
  if (faces > caps.max_triangles)
    return std::string(what) + " " + n2s(faces) + " " + noun + ", more than the triangle limit " + n2s(caps.max_triangles);
  if (vertices > caps.max_vertices)
    return std::string(what) + " " + n2s(vertices) + " vertices, more than the limit " + n2s(caps.max_vertices);
  return {};
}

// Reads a count that must be a non-negative integer.
bool readCount(std::istream& in, long long& n) { return bool(in >> n) && n >= 0; }

// OFF: "[ST][C][N][4]OFF", then "vertices faces edges" (on the same line or the next), then one
// line of data per vertex and per face: assimp reads line by line, and aborts when lines run out.
std::string checkOff(std::ifstream& in, const SizeCaps& caps) {
  std::string line, header;
  while (header.empty() && std::getline(in, line)) header = dataOf(line);
  const auto keyword = header.find("OFF");
  if (keyword == std::string::npos || header.find("BINARY") != std::string::npos) return {};  // assimp decides
  std::string counts = dataOf(header.substr(keyword + 3));
  while (counts.empty() && std::getline(in, line)) counts = dataOf(line);
  std::istringstream c(counts);
  long long nv = 0, nf = 0;
  if (!readCount(c, nv) || !readCount(c, nf)) return "OFF header: the vertex and face counts must be integers >= 0";
  if (auto e = checkCounts(uint64_t(nv), uint64_t(nf), caps, "OFF header declares", "faces"); !e.empty()) return e;
  const auto needed = uint64_t(nv) + uint64_t(nf);
  uint64_t data_lines = 0;
  while (data_lines < needed && std::getline(in, line))
    if (!dataOf(line).empty()) ++data_lines;
  if (data_lines < needed)
    return "OFF header declares " + n2s(nv) + " vertices and " + n2s(nf) + " faces, but only " + n2s(data_lines) +
           " lines of data follow";
  return {};
}

// Whitespace-separated words in `line` after its first `skip` characters.
uint64_t countWords(const std::string& line, size_t skip) {
  uint64_t words = 0;
  bool in_word = false;
  for (size_t i = skip; i < line.size(); ++i) {
    const bool blank = line[i] == ' ' || line[i] == '\t' || line[i] == '\r';
    words += !blank && !in_word;
    in_word = !blank;
  }
  return words;
}

// OBJ: triangles as the importer will make them from face lines (a k-gon gives k - 2), and
// vertex lines; the scan stops at the first cap crossed.
std::string checkObj(std::ifstream& in, const SizeCaps& caps) {
  std::string line;
  uint64_t vertices = 0, triangles = 0;
  while (std::getline(in, line)) {
    if (line.size() < 2 || (line[1] != ' ' && line[1] != '\t')) continue;
    if (line[0] == 'v' && ++vertices > caps.max_vertices)
      return "vertex lines declare more than " + n2s(caps.max_vertices) + " vertices (the limit)";
    if (line[0] != 'f') continue;
    const uint64_t k = countWords(line, 2);
    if (k > 2 && (triangles += k - 2) > caps.max_triangles)
      return "face lines declare more than " + n2s(caps.max_triangles) + " triangles (the limit)";
  }
  return {};
}

// STL: binary (80-byte header, a triangle count, 50 bytes per triangle) or ASCII ("solid",
// one "facet" per triangle). A file starting with "solid" whose size fits the binary form is binary.
std::string checkStl(std::ifstream& in, uint64_t file_bytes, const SizeCaps& caps) {
  char head[84] = {};
  in.read(head, sizeof head);
  uint32_t count = 0;
  std::memcpy(&count, head + 80, sizeof count);
  const bool fits_binary = in.gcount() == 84 && 84 + 50ull * count == file_bytes;
  if (std::strncmp(head, "solid", 5) != 0 || fits_binary) {
    if (in.gcount() < 84) return "binary STL shorter than its 84-byte header";
    if (84 + 50ull * count > file_bytes)
      return "binary STL declares " + n2s(count) + " triangles (" + n2s(84 + 50ull * count) + " bytes), but the file has " +
             n2s(file_bytes) + " bytes";
    return checkCounts(0, count, caps, "binary STL declares", "triangles");
  }
  in.seekg(0);
  std::string line;
  uint64_t facets = 0;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, 6, "facet ") == 0 && ++facets > caps.max_triangles)
      return "ASCII STL declares more than " + n2s(caps.max_triangles) + " facets (the triangle limit)";
  }
  return {};
}

// Header counts are up to 2^63: sums of products saturate rather than wrap.
uint64_t saturatingMul(uint64_t a, uint64_t b) { return b != 0 && a > UINT64_MAX / b ? UINT64_MAX : a * b; }
uint64_t saturatingAdd(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }

// Bytes of one PLY scalar type; 0 for a name we do not know (the check is then only looser).
uint64_t plyTypeBytes(const std::string& type) {
  for (const char* t : {"char", "uchar", "int8", "uint8"})
    if (type == t) return 1;
  for (const char* t : {"short", "ushort", "int16", "uint16"})
    if (type == t) return 2;
  for (const char* t : {"int", "uint", "float", "int32", "uint32", "float32"})
    if (type == t) return 4;
  return type == "double" || type == "float64" ? 8 : 0;
}

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  uint64_t properties = 0;  // ASCII: at least one number each (a list at least its length)
  uint64_t min_bytes = 0;   // binary: at least the scalars and the list lengths
};

// The header up to "end_header"; "" or the problem.
std::string readPlyHeader(std::ifstream& in, std::string& format, std::vector<PlyElement>& elements) {
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream t(line);
    std::string word, type;
    t >> word;
    if (word == "end_header") return {};
    if (word == "format") t >> format;
    if (word == "element") {
      PlyElement e;
      long long n = 0;
      if (!(t >> e.name) || !readCount(t, n)) return "PLY header: element counts must be integers >= 0";
      e.count = uint64_t(n);
      elements.push_back(e);
    }
    if (word == "property" && !elements.empty() && (t >> type)) {
      if (type == "list") t >> type;  // the list's length type
      elements.back().properties += 1;
      elements.back().min_bytes += plyTypeBytes(type);
    }
  }
  return "PLY header has no end_header";
}

// PLY: elements with counts; the data must hold at least that many records.
std::string checkPly(std::ifstream& in, uint64_t file_bytes, const SizeCaps& caps) {
  std::string format;
  std::vector<PlyElement> elements;
  if (auto e = readPlyHeader(in, format, elements); !e.empty()) return e;
  uint64_t vertices = 0, faces = 0, min_tokens = 0, min_bytes = 0;
  for (const auto& e : elements) {
    if (e.name == "vertex") vertices = e.count;
    if (e.name == "face") faces = e.count;
    min_tokens = saturatingAdd(min_tokens, saturatingMul(e.count, e.properties));
    min_bytes = saturatingAdd(min_bytes, saturatingMul(e.count, e.min_bytes));
  }
  if (auto e = checkCounts(vertices, faces, caps, "PLY header declares", "faces"); !e.empty()) return e;
  const auto data_bytes = file_bytes - static_cast<uint64_t>(in.tellg());
  if (format != "ascii" && min_bytes > data_bytes)
    return "PLY header declares records of at least " + n2s(min_bytes) + " bytes, but only " + n2s(data_bytes) + " follow";
  uint64_t tokens = 0;
  for (std::string t; format == "ascii" && tokens < min_tokens && in >> t;) ++tokens;
  if (format == "ascii" && tokens < min_tokens)
    return "PLY header declares at least " + n2s(min_tokens) + " numbers of data, but only " + n2s(tokens) + " follow";
  return {};
}

}  // namespace

std::string checkDeclaredSizes(const std::string& path, const std::string& ext, const SizeCaps& caps) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot be opened";
  in.seekg(0, std::ios::end);
  const auto file_bytes = static_cast<uint64_t>(in.tellg());
  in.seekg(0);
  if (ext == ".off") return checkOff(in, caps);
  if (ext == ".obj") return checkObj(in, caps);
  if (ext == ".stl") return checkStl(in, file_bytes, caps);
  if (ext == ".ply") return checkPly(in, file_bytes, caps);
  return {};
}

}  // namespace graspsim::mesh_importer
