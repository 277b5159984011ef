// libFuzzer entry point for one reader, named by TETFRONT_FUZZ_READER at compile time.
#include <cstddef>
#include <cstdint>

#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tetfront::fuzz::read_one(TETFRONT_FUZZ_READER, data, size);
  return 0;
}
