// fuzz_replay READER PATH...: every file (or every file in every folder) given through the
// reader, as the fuzzer would. Exit 0 if each is read or refused with an InputError; 1 at the
// first other exception (a crash is a crash). The corpora in tests/fuzz/corpus/<reader>/ hold
// seeds and every finding, so that each finding stays a test.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "fuzz_readers.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: fuzz_replay READER PATH...\n");
    return 2;
  }
  const std::string reader = argv[1];
  std::vector<fs::path> files;
  for (int i = 2; i < argc; ++i) {
    const fs::path path = argv[i];
    if (fs::is_directory(path)) {
      for (const auto& entry : fs::recursive_directory_iterator(path))
        if (entry.is_regular_file()) files.push_back(entry.path());
    } else if (fs::exists(path)) {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  int read = 0, refused = 0;
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      if (tetfront::fuzz::read_one(reader, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()))
        ++read;
      else
        ++refused;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "FINDING: %s through reader %s: %s\n", file.c_str(), reader.c_str(), e.what());
      return 1;
    }
  }
  std::printf("%s: %zu inputs, %d read, %d refused as bad input\n", reader.c_str(), files.size(), read, refused);
  return files.empty() ? 1 : 0;
}
