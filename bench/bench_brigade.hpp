#pragma once
// `fais bench brigade`: the FAIS brigade's think time (issue 12). One `fais run --team fais` on
// sakae with 48 brigades and on paris with 90, lockstep; each brigade process reports the median
// and the worst milliseconds it took from a sense to its command. Printed, never asserted.

#include <filesystem>

namespace fais::bench {

int bench_brigade(const std::filesystem::path& maps, bool keep);

}  // namespace fais::bench
