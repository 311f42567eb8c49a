// Files that survive a crash of the writer: whole files replaced atomically, and JSON-lines files
// (results.jsonl, search.jsonl) appended one fsync'd line at a time, with their one reader.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/storage_error.h"

namespace graspsim {

// Every write below is checked: a failure (disk full, too many open files, no permission) throws
// StorageError (core/common/storage_error.h) naming the file and the system's reason, and leaves what was
// on disk before whole.

// Writes `text` to `path` atomically: a temporary file beside it, written, fsync'ed, renamed over
// `path`, then the directory fsync'ed, so after a crash or power loss `path` is the old version
// or the new one, never a mix or a truncated file.
void writeFileAtomically(const std::string& path, const std::string& text);

// Appends one JSON line and fsyncs it before returning (and the directory when the file is new);
// a torn last line (no newline: the writer died mid-line) is cut first, so the new line starts
// cleanly. A line that cannot be written whole is taken back before the error is thrown.
void appendJsonLine(const std::string& path, const nlohmann::json& item);

// fsync of a directory (its entries: created, renamed and linked files), and of every regular file
// in a directory and then the directory itself.
void syncDirectory(const std::string& dir);
void syncFilesIn(const std::string& dir);

struct JsonLines {
  std::vector<nlohmann::json> items;  // every complete line, in file order
  std::vector<int> line_numbers;      // 1-based line of each item (blank lines skipped)
  std::string torn_last_line;         // "" or what was skipped: "path:N: torn last line (...)"
};

// The one policy for a bad line: the last line, when it does not end in a newline and does not
// parse, is a write cut short by a crash: skipped and reported in torn_last_line (its item is
// simply done again). Any other line that does not parse as a JSON object is an InputError naming
// path:line. A missing file has no lines.
JsonLines readJsonLines(const std::string& path);

}  // namespace graspsim
