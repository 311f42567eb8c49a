// Errors for bad user input: every message names where it comes from (file:line) so a user can
// fix the input without reading our code. Internal invariants use assert/GRASPSIM_CHECK instead.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace graspsim {

// Where a piece of input came from. line 0 means "the whole file" (or not from a file).
struct SourceLoc {
  std::string file;
  int line = 0;
  std::string str() const;  // "file:line" or "file" or "<input>"
};

struct Diagnostic {
  SourceLoc where;
  std::string message;
  std::string str() const;  // "file:line: message"
};

// Collects every error found in one pass so a user sees them all at once.
class Diagnostics {
 public:
  void error(const SourceLoc& where, const std::string& message);
  bool empty() const { return items_.empty(); }
  size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  std::string str() const;  // one diagnostic per line
  // Throws InputError holding all diagnostics when any was recorded.
  void throwIfAny() const;

 private:
  std::vector<Diagnostic> items_;
};

// Bad input (scene, mesh, config, command line). Exit code 2 at the CLI.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> diagnostics);
  InputError(const SourceLoc& where, const std::string& message);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// A broken internal invariant: a bug in graspsim, never the user's fault.
[[noreturn]] void failInvariant(const char* condition, const char* file, int line, const std::string& what);

}  // namespace graspsim

#define GRASPSIM_CHECK(cond, what)                                          \
  do {                                                                       \
    if (!(cond)) ::graspsim::failInvariant(#cond, __FILE__, __LINE__, what); \
  } while (0)
