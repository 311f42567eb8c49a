#include "core/io/strict_json.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace graspsim {

using json = nlohmann::json;

namespace {

std::string shortNumber(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string joined(const std::vector<std::string>& items, const std::string& last_separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? last_separator : ", ") + items[i];
  return out;
}

// Comparisons of a JSON integer with a bound. nlohmann keeps non-negative integers read from text
// as unsigned and others as signed, so both representations are handled without wrapping.
bool atLeast(const json& v, std::int64_t lo) {
  if (v.is_number_unsigned()) return lo <= 0 || v.get<std::uint64_t>() >= static_cast<std::uint64_t>(lo);
  return v.get<std::int64_t>() >= lo;
}
bool atMost(const json& v, std::uint64_t hi) {
  if (v.is_number_unsigned()) return v.get<std::uint64_t>() <= hi;
  return v.get<std::int64_t>() < 0 || static_cast<std::uint64_t>(v.get<std::int64_t>()) <= hi;
}
bool atMost(const json& v, std::int64_t hi) {
  if (hi >= 0) return atMost(v, static_cast<std::uint64_t>(hi));
  return !v.is_number_unsigned() && v.get<std::int64_t>() <= hi;
}

const json& emptyObject() {
  static const json empty = json::object();
  return empty;
}

}  // namespace

// ---- FieldPath ----

FieldPath FieldPath::operator/(const std::string& key) const { return {file, path.empty() ? key : path + "." + key}; }

FieldPath FieldPath::operator[](size_t index) const { return {file, path + "[" + std::to_string(index) + "]"}; }

std::string FieldPath::message(const std::string& what) const { return path.empty() ? what : path + ": " + what; }

void FieldPath::fail(const std::string& what) const { throw InputError(SourceLoc{file, 0}, message(what)); }

// ---- ranges ----

bool NumberRange::contains(double v) const {
  const bool above_lo = lo_open ? v > lo : v >= lo;
  const bool below_hi = hi_open ? v < hi : v <= hi;
  return above_lo && below_hi;
}

std::string NumberRange::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + shortNumber(lo) + ", " + shortNumber(hi) + (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + shortNumber(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + shortNumber(hi);
  return "a number";
}

std::string Length::describe() const {
  auto count = [](size_t n) { return std::to_string(n) + (n == 1 ? " number" : " numbers"); };
  if (min == max) return count(min);
  if (max == std::numeric_limits<size_t>::max()) return min == 0 ? "a list of numbers" : "at least " + count(min);
  return std::to_string(min) + " to " + count(max);
}

// ---- FieldReader ----

FieldReader::FieldReader(const json& value, FieldPath where, Diagnostics* collect)
    : value_(&value), where_(std::move(where)), collect_(collect) {
  if (!value.is_object()) {
    usable_ = false;
    report(where_, "expected an object (key: value pairs)");
  }
}

void FieldReader::report(const FieldPath& at, const std::string& what) {
  if (!collect_) at.fail(what);
  collect_->error(SourceLoc{at.file, 0}, at.message(what));
}

bool FieldReader::has(const std::string& key) {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.push_back(key);
  return usable_ && value_->contains(key);
}

const json* FieldReader::lookup(const std::string& key, bool required) {
  if (!has(key)) {
    if (required && usable_) report(where_ / key, "required");
    return nullptr;
  }
  return &*value_->find(key);
}

const json* FieldReader::list(const std::string& key, bool required) {
  const json* v = lookup(key, required);
  if (v && !v->is_array()) {
    report(where_ / key, "expected a list");
    return nullptr;
  }
  return v;
}

bool FieldReader::checkNumber(const FieldPath& at, const json& v, const NumberRange& range) {
  if (!v.is_number()) {
    report(at, "expected a number");
    return false;
  }
  const double d = v.get<double>();
  if (!std::isfinite(d)) {
    report(at, "must be finite");
    return false;
  }
  if (!range.contains(d)) {
    report(at, "must be " + range.describe());
    return false;
  }
  return true;
}

bool FieldReader::checkInteger(const FieldPath& at, const json& v, std::int64_t type_lo, std::uint64_t type_hi,
                               const std::optional<IntRange>& range) {
  // Whole numbers only: 0.5, 2.0, true or "3" are not converted.
  const bool whole = v.is_number_integer();
  const bool in_type = whole && atLeast(v, type_lo) && atMost(v, type_hi);
  if (in_type && (!range || (atLeast(v, range->lo) && atMost(v, range->hi)))) return true;
  if (range)
    report(at, "must be an integer in " + std::to_string(range->lo) + ".." + std::to_string(range->hi));
  else if (type_lo == 0 && (!whole || !atLeast(v, 0)))
    report(at, "expected a whole number >= 0");
  else if (!whole)
    report(at, "expected a whole number");
  else
    report(at, "expected a whole number in " + std::to_string(type_lo) + ".." + std::to_string(type_hi));
  return false;
}

double FieldReader::number(const std::string& key, const NumberRange& range) {
  const json* v = lookup(key, true);
  return v && checkNumber(where_ / key, *v, range) ? v->get<double>() : 0.0;
}

double FieldReader::number(const std::string& key, double fallback, const NumberRange& range) {
  const json* v = lookup(key, false);
  return v && checkNumber(where_ / key, *v, range) ? v->get<double>() : fallback;
}

void FieldReader::numberFields(std::initializer_list<std::pair<const char*, double*>> fields) {
  for (auto [key, field] : fields) *field = number(key, *field);
}

bool FieldReader::boolean(const std::string& key, bool fallback) {
  const json* v = lookup(key, false);
  if (!v) return fallback;
  if (v->is_boolean()) return v->get<bool>();
  report(where_ / key, "expected true or false");
  return fallback;
}

std::string FieldReader::string(const std::string& key) {
  const json* v = lookup(key, true);
  if (v && !v->is_string()) report(where_ / key, "expected a string");
  return v && v->is_string() ? v->get<std::string>() : std::string();
}

std::string FieldReader::string(const std::string& key, const std::string& fallback) {
  const json* v = lookup(key, false);
  if (v && !v->is_string()) report(where_ / key, "expected a string");
  return v && v->is_string() ? v->get<std::string>() : fallback;
}

std::string FieldReader::choice(const std::string& key, const std::vector<std::string>& choices, const std::string& fallback) {
  const json* v = lookup(key, false);
  if (!v) return fallback;
  if (v->is_string() && std::find(choices.begin(), choices.end(), v->get<std::string>()) != choices.end())
    return v->get<std::string>();
  std::vector<std::string> quoted;
  for (const auto& c : choices) quoted.push_back("\"" + c + "\"");
  report(where_ / key, "expected " + (quoted.size() > 2 ? "one of " : std::string()) + joined(quoted, " or "));
  return fallback;
}

std::vector<double> FieldReader::readNumbers(const FieldPath& at, const json& v, Length length) {
  bool ok = v.is_array() && v.size() >= length.min && v.size() <= length.max;
  for (size_t i = 0; ok && i < v.size(); ++i) ok = v[i].is_number();
  if (!ok) {
    report(at, "expected " + length.describe());
    return std::vector<double>(length.min, 0.0);
  }
  std::vector<double> out = v.get<std::vector<double>>();
  if (!std::all_of(out.begin(), out.end(), [](double x) { return std::isfinite(x); })) report(at, "must be finite");
  return out;
}

std::vector<double> FieldReader::numbers(const std::string& key, Length length) {
  const json* v = lookup(key, true);
  return v ? readNumbers(where_ / key, *v, length) : std::vector<double>(length.min, 0.0);
}

std::vector<double> FieldReader::numbers(const std::string& key, const std::vector<double>& fallback, Length length) {
  const json* v = lookup(key, false);
  return v ? readNumbers(where_ / key, *v, length) : fallback;
}

std::vector<std::string> FieldReader::strings(const std::string& key, const std::vector<std::string>& fallback) {
  const json* v = list(key, false);
  if (!v) return fallback;
  std::vector<std::string> out;
  for (size_t i = 0; i < v->size(); ++i) {
    if ((*v)[i].is_string()) out.push_back((*v)[i].get<std::string>());
    else report((where_ / key)[i], "expected a string");
  }
  return out;
}

FieldReader FieldReader::object(const std::string& key) {
  const json* v = lookup(key, false);
  return FieldReader(v ? *v : emptyObject(), where_ / key, collect_);
}

std::vector<FieldReader> FieldReader::objects(const std::string& key) {
  std::vector<FieldReader> out;
  const json* v = list(key, true);
  for (size_t i = 0; v && i < v->size(); ++i) out.emplace_back((*v)[i], (where_ / key)[i], collect_);
  return out;
}

void FieldReader::finish(const std::string& noun) {
  if (!usable_) return;
  const std::string known = asked_.empty() ? "" : " (known: " + joined(asked_, ", ") + ")";
  for (const auto& [key, value] : value_->items())
    if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) report(where_, "unknown " + noun + " '" + key + "'" + known);
}

}  // namespace graspsim
