#include "viewer/server/http_util.h"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace graspsim::viewer {

namespace fs = std::filesystem;
using json = nlohmann::json;

void sendJson(httplib::Response& res, const json& j, int status) {
  res.status = status;
  res.set_content(j.dump(), kJson);
}

void sendError(httplib::Response& res, int status, const std::string& message) {
  sendJson(res, json{{"error", message}}, status);
}

std::string contentType(const fs::path& p) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"}, {".js", kJavaScript},  {".mjs", kJavaScript},
      {".css", "text/css"},                  {".json", kJson},        {".png", "image/png"},
      {".svg", "image/svg+xml"},             {".ico", "image/x-icon"}, {".map", kJson},
      {".txt", "text/plain; charset=utf-8"}, {".wasm", "application/wasm"}};
  auto it = types.find(p.extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

bool readFile(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return true;
}

bool queryNumber(const httplib::Request& req, const char* key, double fallback, double& out) {
  if (!req.has_param(key)) {
    out = fallback;
    return true;
  }
  const std::string v = req.get_param_value(key);
  char* end = nullptr;
  out = std::strtod(v.c_str(), &end);
  return !v.empty() && end == v.c_str() + v.size() && std::isfinite(out);
}

}  // namespace graspsim::viewer
