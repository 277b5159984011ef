#include "core/hash.hpp"

#include <fstream>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace tetfront {

std::string file_fnv1a64(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::vector<char> buffer(1 << 20);
  std::uint64_t hash = kFnvOffset;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    hash = fnv1a64(std::string_view(buffer.data(), static_cast<std::size_t>(in.gcount())), hash);
  }
  return fnv1a64_hex_digits(hash);
}

std::string fnv1a64_hex_digits(std::uint64_t hash) { return fmt::format("{:016x}", hash); }

}  // namespace tetfront
