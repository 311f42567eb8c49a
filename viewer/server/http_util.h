// Small HTTP helpers of the viewer server: JSON and error answers, media types, file reading,
// query numbers. Internal to viewer/server (it includes cpp-httplib).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

// httplib pulls in <resolv.h>, whose `_res` macro clashes with Eigen's parameter names: include
// this header after every Eigen-using one.
#include <httplib.h>

namespace graspsim::viewer {

// Media types with parameters on purpose: cpp-httplib compresses bare "application/json" and any
// "text/*" answer with brotli at its slowest setting whenever the browser accepts it (Chromium
// always does), which took a trial's 7 MB of frames from 0.3 s to 12 s. On loopback, plain is best.
constexpr const char* kJson = "application/json; charset=utf-8";
constexpr const char* kJavaScript = "application/javascript; charset=utf-8";

void sendJson(httplib::Response& res, const nlohmann::json& j, int status = 200);
// {"error": message} with the status.
void sendError(httplib::Response& res, int status, const std::string& message);
// The media type for a static file, by extension.
std::string contentType(const std::filesystem::path& p);
// The whole file; false when it cannot be opened.
bool readFile(const std::string& path, std::string& out);
// A query parameter as a finite number (or `fallback` when absent); false when malformed.
bool queryNumber(const httplib::Request& req, const char* key, double fallback, double& out);

}  // namespace graspsim::viewer
