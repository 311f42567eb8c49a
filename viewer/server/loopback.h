// Loopback names and addresses, exactly: what the server accepts as its own Host when it is bound
// to loopback (a page elsewhere that rebinds its domain to 127.0.0.1 still sends its own name).
#pragma once

#include <string>

namespace graspsim::viewer {

// "localhost" (any case), an IPv4 address in 127.0.0.0/8 written as a dotted quad that parses as
// one (no "127.1", no octal or hex parts), the IPv6 loopback "::1", or IPv4 loopback mapped into
// IPv6 (::ffff:127.0.0.1). Nothing else. For the address the server binds.
bool isLoopbackAddress(const std::string& name);
// A Host header value naming this machine's loopback: localhost, a 127.0.0.0/8 dotted quad or
// [::1] (in brackets), each with or without ":port" (1 to 5 digits, at most 65535).
bool isLoopbackHost(const std::string& host_header);

}  // namespace graspsim::viewer
