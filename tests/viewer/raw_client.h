// Test helpers for the viewer server's hostile-client tests: a raw TCP connection to 127.0.0.1
// (bytes exactly as written, from any loopback source address), and the memory of this process,
// which hosts the server under test.
#pragma once

#include <string>

namespace graspsim::viewer::testing {

class RawConnection {
 public:
  // Connects to 127.0.0.1:port, from `source` (another 127.x.y.z: another client) when given.
  explicit RawConnection(int port, const std::string& source = "");
  ~RawConnection();
  RawConnection(const RawConnection&) = delete;
  RawConnection& operator=(const RawConnection&) = delete;

  bool ok() const { return fd_ >= 0; }
  // False once the server has closed or reset the connection (or `bytes` did not fit in 2 s).
  bool send(const std::string& bytes);
  // True when the server has sent something or closed, within `timeout_s`.
  bool readable(double timeout_s) const;
  // What the server sends until it closes the connection (`closed` true) or `timeout_s` passes.
  std::string readUntilClosed(double timeout_s, bool* closed = nullptr);
  // Reads until `count` answers' heads and bodies (by Content-Length) arrived, or `timeout_s`.
  std::string readAnswers(int count, double timeout_s);
  // The server closed or reset the connection (checked within `timeout_s`, reading nothing).
  bool closedByServer(double timeout_s) const;

 private:
  int fd_ = -1;
};

// The status of the first answer in `bytes` ("HTTP/1.1 413 ..." -> 413), 0 when there is none.
int statusOf(const std::string& bytes);
// How many answers (status lines) `bytes` holds.
int answerCount(const std::string& bytes);
// The value of header `name` in the first answer's head, empty when absent.
std::string headerOf(const std::string& bytes, const std::string& name);

struct Memory {
  double rss_mib = 0;   // [MiB] resident now
  double peak_mib = 0;  // [MiB] resident at most since the last resetPeak()
};
Memory memoryNow();
// Restarts the peak (VmHWM) at the current resident size; false where the kernel does not allow it.
bool resetPeak();

}  // namespace graspsim::viewer::testing
