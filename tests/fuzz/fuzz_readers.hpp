// One fuzz input through one of tetfront's readers. Every reader must turn any bytes into a
// result or an InputError (bad input, exit 2): any other exception, a crash, a hang or a
// sanitizer report is a finding. Used by the libFuzzer targets (fuzz_main.cpp, built with
// -DTETFRONT_FUZZ=ON and clang) and by the corpus replay that runs as an ordinary test
// (replay_main.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace tetfront::fuzz {

// The readers by name: deck stl obj off ply medit msh vtu tetgen esri xyz csv geojson.
const std::vector<std::string_view>& reader_names();

// Runs the reader `reader` on the bytes. Returns true if they were read, false on an
// InputError; anything else propagates (a finding). Unknown reader: std::invalid_argument.
bool read_one(std::string_view reader, const std::uint8_t* data, std::size_t size);

}  // namespace tetfront::fuzz
