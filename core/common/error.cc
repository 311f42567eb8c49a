#include "core/common/error.h"

#include <sstream>

namespace graspsim {

std::string SourceLoc::str() const {
  if (file.empty()) return "<input>";
  if (line <= 0) return file;
  return file + ":" + std::to_string(line);
}

std::string Diagnostic::str() const { return where.str() + ": " + message; }

void Diagnostics::error(const SourceLoc& where, const std::string& message) {
  items_.push_back({where, message});
}

std::string Diagnostics::str() const {
  std::ostringstream out;
  for (size_t i = 0; i < items_.size(); ++i) out << (i ? "\n" : "") << items_[i].str();
  return out.str();
}

void Diagnostics::throwIfAny() const {
  if (!items_.empty()) throw InputError(items_);
}

static std::string joinDiagnostics(const std::vector<Diagnostic>& d) {
  std::ostringstream out;
  for (size_t i = 0; i < d.size(); ++i) out << (i ? "\n" : "") << d[i].str();
  return out.str();
}

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joinDiagnostics(diagnostics)), diagnostics_(std::move(diagnostics)) {}

InputError::InputError(const SourceLoc& where, const std::string& message)
    : InputError(std::vector<Diagnostic>{{where, message}}) {}

void failInvariant(const char* condition, const char* file, int line, const std::string& what) {
  std::ostringstream out;
  out << "internal error (graspsim bug) at " << file << ":" << line << ": " << what << " [" << condition << "]";
  throw std::logic_error(out.str());
}

}  // namespace graspsim
