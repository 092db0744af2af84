#pragma once
// `fais bench firesim`: see bench_firesim.cpp.

#include <filesystem>

namespace fais::bench {

int bench_firesim(const std::filesystem::path& maps, int cycles = 300);

}  // namespace fais::bench
