#pragma once
// The radiation table of a map for the prediction's features (features.hpp, Incoming): built from
// the fire simulator's own view factors and building constants, so the station's idea of which
// building warms which is the fire model's (rcrs-model.md 1.8). A map fact, like the outlines.
#include <filesystem>
#include <optional>

#include "fais/core/config.hpp"
#include "fais/predict/features.hpp"
#include "fais/sim_fire/fire_model.hpp"
#include "fais/sim_fire/view_factors.hpp"

namespace fais::predict {

/// Per receiving building, each source's degrees per cycle per kelvin^4.
Radiation radiation_into(const Map& map, const sim_fire::FireConfig& fire, const sim_fire::ViewFactors& factors);

/// The same from a loaded map and its config (resq-fire keys), the view factors computed or read
/// from `cache_dir` (empty: none) as the fire simulator does, with its seed (the run's, else the
/// world's).
Radiation radiation_of(const World& world, const Config& config, std::uint64_t seed, const std::filesystem::path& cache_dir);

}  // namespace fais::predict
