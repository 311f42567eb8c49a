#include "viewer/server/loopback.h"

#include <arpa/inet.h>
#include <netinet/in.h>

#include <algorithm>
#include <cctype>
#include <cstring>

namespace graspsim::viewer {

namespace {

bool isLocalhostName(const std::string& name) {
  static const std::string kName = "localhost";
  return name.size() == kName.size() &&
         std::equal(name.begin(), name.end(), kName.begin(), [](char a, char b) { return std::tolower(static_cast<unsigned char>(a)) == b; });
}

// inet_pton(AF_INET) takes exactly four decimal parts; glibc refuses leading zeros in them.
bool isIpv4Loopback(const std::string& name) {
  in_addr a{};
  return inet_pton(AF_INET, name.c_str(), &a) == 1 && (ntohl(a.s_addr) >> 24) == 127;
}

bool isIpv6Loopback(const std::string& name) {
  in6_addr a{};
  return inet_pton(AF_INET6, name.c_str(), &a) == 1 && std::memcmp(&a, &in6addr_loopback, sizeof a) == 0;
}

bool isPort(const std::string& s) {
  if (s.empty() || s.size() > 5 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) return false;
  return std::stoi(s) <= 65535;
}

// An IPv6 socket bound to ::ffff:127.x.y.z listens on IPv4 loopback.
bool isMappedIpv4Loopback(const std::string& name) {
  in6_addr a{};
  return inet_pton(AF_INET6, name.c_str(), &a) == 1 && IN6_IS_ADDR_V4MAPPED(&a) && a.s6_addr[12] == 127;
}

}  // namespace

bool isLoopbackAddress(const std::string& name) {
  return isLocalhostName(name) || isIpv4Loopback(name) || isIpv6Loopback(name) || isMappedIpv4Loopback(name);
}

bool isLoopbackHost(const std::string& host) {
  if (!host.empty() && host.front() == '[') {
    const size_t close = host.find(']');
    if (close == std::string::npos || !isIpv6Loopback(host.substr(1, close - 1))) return false;
    const std::string rest = host.substr(close + 1);
    return rest.empty() || (rest.front() == ':' && isPort(rest.substr(1)));
  }
  const size_t colon = host.find(':');
  const std::string name = host.substr(0, colon);
  if (colon != std::string::npos && !isPort(host.substr(colon + 1))) return false;
  return isLocalhostName(name) || isIpv4Loopback(name);
}

}  // namespace graspsim::viewer
