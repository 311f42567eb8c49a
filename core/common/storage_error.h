// A file graspsim writes could not be written (disk full, too many open files, no permission):
// the storage failed, not the input. The message names the file and the system's reason.
// Campaigns stop on it (nothing is recorded for the trial that hit it) rather than record it as
// the trial's outcome. Exit code 1 at the CLI.
#pragma once

#include <stdexcept>

namespace graspsim {

class StorageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace graspsim
