// FNV-1a 64-bit hash of bytes: logged for every output file so that two runs can be compared at
// a glance (determinism), and cheap enough to run on every write. Not cryptographic.
// Byte-serial (one multiply per byte, ~4 cycles per byte): prefer the hash AtomicFile computes
// while writing (io/atomic_file.hpp) to reading a file back.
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

// A hash as 16 lower-case hex digits, zero-padded (the form logged and put in reports).
std::string fnv1a64_hex_digits(std::uint64_t hash);

// The hash of a file's content, as 16 hex digits. Throws std::runtime_error if unreadable.
std::string file_fnv1a64(const std::filesystem::path& file);

}  // namespace tetfront
