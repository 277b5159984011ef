// FNV-1a 64-bit hash of bytes: logged for every output file so that two runs can be compared at
// a glance (determinism), and cheap enough to run on every write. Not cryptographic.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace tetfront {

constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ull;

constexpr std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t hash = kFnvOffset) {
  for (char ch : bytes) {
    hash ^= static_cast<unsigned char>(ch);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

// The hash of a file's content, as 16 hex digits. Throws std::runtime_error if unreadable.
std::string file_fnv1a64(const std::filesystem::path& file);

}  // namespace tetfront
