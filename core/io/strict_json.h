// Strict reading of configuration values (a JSON value, from a JSON or YAML file): every field is
// read with its type, numbers are checked rather than converted (0.5 or 2^40 where an int goes, a
// string, NaN or infinity where a number goes are errors), and a key nobody read is an error. Every
// error is an InputError naming the file and the full field path, e.g.
//   "campaign.yaml: control.b2: expected a number"  or  "search.yaml: parameters[1]: unknown field 'step'".
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/error.h"

namespace graspsim {

// Where a value sits: the file (or another named source) and the field path inside it.
struct FieldPath {
  std::string file;
  std::string path;  // "" = the whole file; "control.b2", "trials[3].object"

  // A whole file (or source): implicit, so a plain name works wherever a FieldPath is expected.
  FieldPath(std::string file_name, std::string field_path = "") : file(std::move(file_name)), path(std::move(field_path)) {}
  FieldPath(const char* file_name) : file(file_name) {}

  FieldPath operator/(const std::string& key) const;  // the field `key` of this object
  FieldPath operator[](size_t index) const;           // the element `index` of this list
  std::string message(const std::string& what) const;  // "path: what", or `what` for the whole file
  // InputError at the file: "path: what".
  [[noreturn]] void fail(const std::string& what) const;
};

// Runs `check` (e.g. a config struct's own validate(), whose InputError names a field but not the
// file) and rethrows its InputError at `where`, so the message says which file and object it is.
template <class Check>
void validateAt(const FieldPath& where, Check&& check);

// Number ranges for checked reads; the message says the range ("must be > 0").
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;  // open: the bound itself is outside
  static NumberRange above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
  static NumberRange atLeast(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  bool contains(double v) const;
  std::string describe() const;  // "> 0", ">= 0", "in [0, 1)"
};

// Inclusive bounds for an integer, on top of its C++ type's own.
struct IntRange {
  std::int64_t lo, hi;
};

// How many numbers a list holds.
struct Length {
  size_t min = 0, max = std::numeric_limits<size_t>::max();
  static Length exactly(size_t n) { return {n, n}; }
  std::string describe() const;  // "3 numbers", "a list of numbers", "2 to 7 numbers"
};

// Reads the fields of one JSON object. Every accessor taking a fallback reads an optional field
// (the fallback when absent); the others a required one. finish() makes every key that no accessor
// asked for an error. Child readers (object(), objects()) share the parent's file and way of
// reporting errors, and must not outlive the JSON value they read.
//
// Errors throw at once by default. Given a Diagnostics, they are recorded there instead and reading
// goes on with the fallback (or zero) value, so one pass lists every problem in a file; the caller
// throws them all at the end (Diagnostics::throwIfAny). A reader over something that is not an
// object reports that once, then reads nothing and reports nothing more.
class FieldReader {
 public:
  FieldReader(const nlohmann::json& value, FieldPath where, Diagnostics* collect = nullptr);

  const FieldPath& where() const { return where_; }
  const nlohmann::json& value() const { return *value_; }
  // Whether `key` is there; it then counts as read (finish() does not call it unknown).
  bool has(const std::string& key);

  double number(const std::string& key, const NumberRange& range = {});
  double number(const std::string& key, double fallback, const NumberRange& range = {});
  // Each of these optional numbers read over the value it points at (a table of struct fields).
  void numberFields(std::initializer_list<std::pair<const char*, double*>> fields);
  // Int: int, uint64_t, ... Without a range, the type's own limits apply.
  template <class Int>
  Int integer(const std::string& key, Int fallback, std::optional<IntRange> range = std::nullopt);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string(const std::string& key, const std::string& fallback);
  // One of `choices` (the message lists them).
  std::string choice(const std::string& key, const std::vector<std::string>& choices, const std::string& fallback);

  // Finite numbers, as many as `length` allows.
  std::vector<double> numbers(const std::string& key, Length length = {});
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback, Length length = {});
  std::vector<std::string> strings(const std::string& key, const std::vector<std::string>& fallback);
  template <class Int>
  std::vector<Int> integers(const std::string& key, const std::vector<Int>& fallback);

  // The object at `key` (an empty one when absent); its own finish() checks its keys.
  FieldReader object(const std::string& key);
  // The list of objects at `key` (required), one reader per element.
  std::vector<FieldReader> objects(const std::string& key);

  // An error at the field `key` of this object ("" = the object itself), thrown or recorded.
  void error(const std::string& key, const std::string& what) { report(key.empty() ? where_ : where_ / key, what); }
  // Every key no accessor asked for is an error: "unknown <noun> 'key' (known: ...)".
  void finish(const std::string& noun = "field");

 private:
  void report(const FieldPath& at, const std::string& what);
  const nlohmann::json* lookup(const std::string& key, bool required);
  const nlohmann::json* list(const std::string& key, bool required);
  bool checkNumber(const FieldPath& at, const nlohmann::json& v, const NumberRange& range);
  bool checkInteger(const FieldPath& at, const nlohmann::json& v, std::int64_t type_lo, std::uint64_t type_hi,
                    const std::optional<IntRange>& range);
  std::vector<double> readNumbers(const FieldPath& at, const nlohmann::json& v, Length length);

  const nlohmann::json* value_;
  FieldPath where_;
  Diagnostics* collect_;
  bool usable_ = true;               // false: not an object (already reported)
  std::vector<std::string> asked_;  // keys any accessor asked for, in order
};

// ---- templates ----

template <class Check>
void validateAt(const FieldPath& where, Check&& check) {
  try {
    check();
  } catch (const InputError& e) {
    std::vector<Diagnostic> moved;
    for (const Diagnostic& d : e.diagnostics()) moved.push_back({SourceLoc{where.file, 0}, where.message(d.message)});
    throw InputError(moved);
  }
}

template <class Int>
Int FieldReader::integer(const std::string& key, Int fallback, std::optional<IntRange> range) {
  static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>);
  const nlohmann::json* v = lookup(key, false);
  if (!v || !checkInteger(where_ / key, *v, std::numeric_limits<Int>::min(), std::numeric_limits<Int>::max(), range))
    return fallback;
  return v->get<Int>();
}

template <class Int>
std::vector<Int> FieldReader::integers(const std::string& key, const std::vector<Int>& fallback) {
  static_assert(std::is_integral_v<Int> && !std::is_same_v<Int, bool>);
  const nlohmann::json* v = list(key, false);
  if (!v) return fallback;
  std::vector<Int> out;
  for (size_t i = 0; i < v->size(); ++i)
    if (checkInteger((where_ / key)[i], (*v)[i], std::numeric_limits<Int>::min(), std::numeric_limits<Int>::max(), std::nullopt))
      out.push_back((*v)[i].template get<Int>());
  return out;
}

}  // namespace graspsim
