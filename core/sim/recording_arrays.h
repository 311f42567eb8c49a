// The binary arrays of recording items (docs/recording-format.md): little-endian numbers in a CBOR
// byte string, packed and unpacked in one place for recording.cc and control_stream.cc.
#pragma once

#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/error.h"

namespace graspsim {

template <class T>
nlohmann::json::binary_t packRecordingArray(const T* data, size_t n) {
  std::vector<std::uint8_t> bytes(n * sizeof(T));
  if (n > 0) std::memcpy(bytes.data(), data, bytes.size());  // memcpy from an empty vector's null: UB
  return nlohmann::json::binary_t(std::move(bytes));
}

// InputError naming `file` and `field` unless `j` is a byte string of whole T's.
template <class T>
std::vector<T> unpackRecordingArray(const nlohmann::json& j, const std::string& file, const char* field) {
  if (!j.is_binary()) throw InputError(SourceLoc{file, 0}, std::string("recording field '") + field + "' is not binary");
  const auto& b = j.get_binary();
  if (b.size() % sizeof(T)) throw InputError(SourceLoc{file, 0}, std::string("recording field '") + field + "' has a bad size");
  std::vector<T> out(b.size() / sizeof(T));
  if (!out.empty()) std::memcpy(out.data(), b.data(), b.size());
  return out;
}

}  // namespace graspsim
