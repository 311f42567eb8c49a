#include "tests/core/io/damaged_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <sstream>

namespace graspsim::test {

namespace {

void addGridFace(TriMesh& m, const Vec3& o, const Vec3& u, const Vec3& v, int n) {
  const int base = static_cast<int>(m.vertices.size());
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.vertices.push_back(o + u * (double(i) / n) + v * (double(j) / n));
  auto at = [&](int i, int j) { return base + i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
}

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

// The vertex positions as float32 and the indices as uint32, one after the other (glTF's buffer).
std::string gltfBuffer(const TriMesh& m) {
  std::string b;
  for (const Vec3& v : m.vertices)
    for (int k = 0; k < 3; ++k) put(b, static_cast<float>(v[k]));
  for (const auto& t : m.triangles)
    for (int k : t) put(b, static_cast<uint32_t>(k));
  return b;
}

std::string gltfJson(const TriMesh& m, const std::string& buffer_uri, size_t buffer_bytes) {
  const Eigen::AlignedBox3d box = m.bounds();
  const size_t position_bytes = m.vertices.size() * 12;
  std::ostringstream j;
  j.precision(9);
  j << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
    << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],"buffers":[{)" << buffer_uri
    << R"("byteLength":)" << buffer_bytes << R"(}],"bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":)"
    << position_bytes << R"(},{"buffer":0,"byteOffset":)" << position_bytes << R"(,"byteLength":)"
    << buffer_bytes - position_bytes << R"(}],"accessors":[{"bufferView":0,"componentType":5126,"count":)"
    << m.vertices.size() << R"(,"type":"VEC3","min":[)" << box.min().x() << "," << box.min().y() << "," << box.min().z()
    << R"(],"max":[)" << box.max().x() << "," << box.max().y() << "," << box.max().z()
    << R"(]},{"bufferView":1,"componentType":5125,"count":)" << 3 * m.triangles.size() << R"(,"type":"SCALAR"}]})";
  return j.str();
}

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < in.size(); i += 3) {
    uint32_t n = uint32_t(uint8_t(in[i])) << 16;
    if (i + 1 < in.size()) n |= uint32_t(uint8_t(in[i + 1])) << 8;
    if (i + 2 < in.size()) n |= uint32_t(uint8_t(in[i + 2]));
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < in.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < in.size() ? k[n & 63] : '=';
  }
  return out;
}

uint32_t crc32(const std::string& data) {
  uint32_t c = 0xffffffffu;
  for (unsigned char byte : data) {
    c ^= byte;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

// A zip archive of stored (uncompressed) entries.
std::string zipStored(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string out, central;
  for (const auto& [name, data] : entries) {
    const uint32_t offset = static_cast<uint32_t>(out.size()), crc = crc32(data), size = static_cast<uint32_t>(data.size());
    auto fields = [&](std::string& s) {
      put<uint16_t>(s, 0), put<uint16_t>(s, 0), put<uint16_t>(s, 0), put<uint16_t>(s, 0x21);  // flags, stored, time, date
      put(s, crc), put(s, size), put(s, size), put<uint16_t>(s, static_cast<uint16_t>(name.size())), put<uint16_t>(s, 0);
    };
    put<uint32_t>(out, 0x04034b50), put<uint16_t>(out, 20), fields(out);
    out += name + data;
    put<uint32_t>(central, 0x02014b50), put<uint16_t>(central, 20), put<uint16_t>(central, 20), fields(central);
    put<uint16_t>(central, 0), put<uint16_t>(central, 0), put<uint16_t>(central, 0), put<uint32_t>(central, 0);
    put(central, offset);
    central += name;
  }
  const uint32_t central_offset = static_cast<uint32_t>(out.size());
  out += central;
  put<uint32_t>(out, 0x06054b50), put<uint16_t>(out, 0), put<uint16_t>(out, 0);
  put<uint16_t>(out, static_cast<uint16_t>(entries.size())), put<uint16_t>(out, static_cast<uint16_t>(entries.size()));
  put(out, static_cast<uint32_t>(central.size())), put(out, central_offset), put<uint16_t>(out, 0);
  return out;
}

}  // namespace

TriMesh gridBox(const Vec3& size, int n, const Vec3& centre) {
  const Vec3 h = 0.5 * size;
  const Vec3 X(size.x(), 0, 0), Y(0, size.y(), 0), Z(0, 0, size.z());
  TriMesh m;
  addGridFace(m, Vec3(h.x(), -h.y(), -h.z()), Y, Z, n);
  addGridFace(m, Vec3(-h.x(), -h.y(), -h.z()), Z, Y, n);
  addGridFace(m, Vec3(-h.x(), h.y(), -h.z()), Z, X, n);
  addGridFace(m, Vec3(-h.x(), -h.y(), -h.z()), X, Z, n);
  addGridFace(m, Vec3(-h.x(), -h.y(), h.z()), X, Y, n);
  addGridFace(m, Vec3(-h.x(), -h.y(), -h.z()), Y, X, n);
  m.transform(makePose(centre));
  return m;
}

TriMesh prism(double radius, double height, int n, bool caps) {
  TriMesh m;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.0);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), height);
  }
  for (int i = 0; i < n; ++i) {
    const int b0 = 2 * i, t0 = b0 + 1, b1 = 2 * ((i + 1) % n), t1 = b1 + 1;
    m.triangles.push_back({b0, b1, t1});
    m.triangles.push_back({b0, t1, t0});
  }
  if (!caps) return m;
  for (int i = 1; i + 1 < n; ++i) {
    m.triangles.push_back({0, 2 * (i + 1), 2 * i});
    m.triangles.push_back({1, 2 * i + 1, 2 * (i + 1) + 1});
  }
  return m;
}

void removeTriangles(TriMesh& m, const std::vector<int>& which) {
  std::vector<std::array<int, 3>> kept;
  for (size_t t = 0; t < m.triangles.size(); ++t)
    if (std::find(which.begin(), which.end(), static_cast<int>(t)) == which.end()) kept.push_back(m.triangles[t]);
  m.triangles = std::move(kept);
}

void flipTriangles(TriMesh& m, int every) {
  for (size_t t = 0; t < m.triangles.size(); t += every) std::swap(m.triangles[t][1], m.triangles[t][2]);
}

TriMesh perFaceVertices(const TriMesh& m) {
  TriMesh out;
  for (const auto& t : m.triangles) {
    const int base = static_cast<int>(out.vertices.size());
    for (int k : t) out.vertices.push_back(m.vertices[k]);
    out.triangles.push_back({base, base + 1, base + 2});
  }
  return out;
}

BoxSolid boxSolid(const Vec3& s) {
  const double V = s.prod();
  return {V, Vec3(V * (s.y() * s.y() + s.z() * s.z()) / 12, V * (s.x() * s.x() + s.z() * s.z()) / 12,
                  V * (s.x() * s.x() + s.y() * s.y()) / 12)
                 .asDiagonal()};
}

std::string offText(const TriMesh& m) {
  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << m.vertices.size() << ' ' << m.triangles.size() << " 0\n";
  for (const Vec3& v : m.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : m.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return out.str();
}

std::string objText(const TriMesh& m) {
  std::ostringstream out;
  out.precision(17);
  for (const Vec3& v : m.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : m.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return out.str();
}

std::string plyAsciiText(const TriMesh& m) {
  std::ostringstream out;
  out.precision(17);
  out << "ply\nformat ascii 1.0\nelement vertex " << m.vertices.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << m.triangles.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : m.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : m.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return out.str();
}

std::string stlAsciiText(const TriMesh& m) {
  std::ostringstream out;
  out.precision(9);
  out << "solid test\n";
  for (const auto& t : m.triangles) {
    out << "facet normal 0 0 0\nouter loop\n";
    for (int k : t) out << "vertex " << m.vertices[k].x() << ' ' << m.vertices[k].y() << ' ' << m.vertices[k].z() << '\n';
    out << "endloop\nendfacet\n";
  }
  out << "endsolid test\n";
  return out.str();
}

std::string stlBinaryBytes(const TriMesh& m) {
  std::string out(80, ' ');
  put(out, static_cast<uint32_t>(m.triangles.size()));
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) put(out, 0.0f);
    for (int i : t)
      for (int k = 0; k < 3; ++k) put(out, static_cast<float>(m.vertices[i][k]));
    put<uint16_t>(out, 0);
  }
  return out;
}

std::string colladaText(const TriMesh& m) {
  std::ostringstream out;
  out.precision(17);
  out << R"(<?xml version="1.0"?><COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">)"
      << R"(<asset><unit meter="1"/><up_axis>Z_UP</up_axis></asset><library_geometries><geometry id="g"><mesh>)"
      << R"(<source id="p"><float_array id="pa" count=")" << 3 * m.vertices.size() << "\">";
  for (const Vec3& v : m.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << ' ';
  out << R"(</float_array><technique_common><accessor source="#pa" count=")" << m.vertices.size()
      << R"(" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>)"
      << R"(</accessor></technique_common></source><vertices id="v"><input semantic="POSITION" source="#p"/></vertices>)"
      << R"(<triangles count=")" << m.triangles.size() << R"("><input semantic="VERTEX" source="#v" offset="0"/><p>)";
  for (const auto& t : m.triangles) out << t[0] << ' ' << t[1] << ' ' << t[2] << ' ';
  out << R"(</p></triangles></mesh></geometry></library_geometries><library_visual_scenes><visual_scene id="s">)"
      << R"(<node id="n"><instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>)"
      << R"(<scene><instance_visual_scene url="#s"/></scene></COLLADA>)";
  return out.str();
}

std::string gltfText(const TriMesh& m) {
  const std::string buffer = gltfBuffer(m);
  return gltfJson(m, R"("uri":"data:application/octet-stream;base64,)" + base64(buffer) + "\",", buffer.size());
}

std::string glbBytes(const TriMesh& m) {
  std::string buffer = gltfBuffer(m);
  std::string json = gltfJson(m, "", buffer.size());
  while (json.size() % 4) json += ' ';
  while (buffer.size() % 4) buffer += '\0';
  std::string out = "glTF";
  put<uint32_t>(out, 2);
  put(out, static_cast<uint32_t>(12 + 8 + json.size() + 8 + buffer.size()));
  put(out, static_cast<uint32_t>(json.size()));
  out += "JSON" + json;
  put(out, static_cast<uint32_t>(buffer.size()));
  out += std::string("BIN\0", 4) + buffer;
  return out;
}

std::string threeMfBytes(const TriMesh& m) {
  std::ostringstream model;
  model.precision(9);
  model << R"(<?xml version="1.0" encoding="UTF-8"?><model unit="millimeter" xml:lang="en-US" )"
        << R"(xmlns="http://schemas.microsoft.com/3dmanufacturing/core/2015/02"><resources><object id="1" type="model">)"
        << "<mesh><vertices>";
  for (const Vec3& v : m.vertices) model << "<vertex x=\"" << v.x() << "\" y=\"" << v.y() << "\" z=\"" << v.z() << "\"/>";
  model << "</vertices><triangles>";
  for (const auto& t : m.triangles) model << "<triangle v1=\"" << t[0] << "\" v2=\"" << t[1] << "\" v3=\"" << t[2] << "\"/>";
  model << R"(</triangles></mesh></object></resources><build><item objectid="1"/></build></model>)";
  const std::string types =
      R"(<?xml version="1.0" encoding="UTF-8"?><Types xmlns="http://schemas.openxmlformats.org/package/2006/content-types">)"
      R"(<Default Extension="rels" ContentType="application/vnd.openxmlformats-package.relationships+xml"/>)"
      R"(<Default Extension="model" ContentType="application/vnd.ms-package.3dmanufacturing-3dmodel+xml"/></Types>)";
  const std::string rels =
      R"(<?xml version="1.0" encoding="UTF-8"?><Relationships xmlns="http://schemas.openxmlformats.org/package/2006/relationships">)"
      R"(<Relationship Target="/3D/3dmodel.model" Id="rel0" Type="http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel"/>)"
      R"(</Relationships>)";
  return zipStored({{"[Content_Types].xml", types}, {"_rels/.rels", rels}, {"3D/3dmodel.model", model.str()}});
}

}  // namespace graspsim::test
