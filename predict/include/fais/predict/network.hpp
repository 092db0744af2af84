#pragma once
// The prediction networks (FANN 2.2, float): one for ignition within kHorizons cycles (sigmoid
// outputs, one per horizon), one for the water a burning building needs (a linear output of
// log1p(litres) / 10). Loading checks the file against this version's features, so a missing or
// mismatched file is a clear error naming the file and what was expected.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

#include "fais/predict/dataset.hpp"

struct fann;

namespace fais::predict {

class Network {
public:
  /// A new network: kFeatures inputs, `hidden` sigmoid units, `outputs` outputs (sigmoid or linear).
  Network(int hidden, int outputs, bool linear_output, std::uint64_t seed);
  /// Loads `file`; InputError "<file>: <fault>" if it is missing, not a FANN network, or has not
  /// kFeatures inputs and `outputs` outputs.
  static Network load(const std::filesystem::path& file, int outputs);
  Network(Network&&) noexcept;
  Network& operator=(Network&&) noexcept;
  ~Network();

  /// Trains with RPROP for `epochs` over rows x (kFeatures each) and targets y (outputs each).
  void train(std::span<const Features> x, std::span<const float> y, int epochs);
  std::vector<float> run(const Features& x) const;
  void save(const std::filesystem::path& file) const;
  int outputs() const;

private:
  explicit Network(struct fann* net);
  struct fann* net_ = nullptr;
};

/// Water need as the network's target and back.
inline float water_target(double litres) { return static_cast<float>(std::log1p(std::max(0.0, litres)) / 10.0); }
/// Clamped to the targets' range (up to e^16 l, ~9 million: more than any building holds).
inline double water_from_target(float t) { return std::expm1(std::clamp(static_cast<double>(t), 0.0, 1.6) * 10.0); }

}  // namespace fais::predict

namespace fais::predict {

/// What the station asks each cycle: both networks and the F1 thresholds they were trained with,
/// from a folder of ignition.net, water.net and thresholds.txt (./fais train --out).
class Predictor {
public:
  /// InputError naming the file for anything missing or mismatched.
  static Predictor load(const std::filesystem::path& dir);
  struct Forecast {
    std::array<float, 3> ignites{};  ///< scores per kHorizons
    std::array<bool, 3> likely{};    ///< score >= its threshold
    double water_l = 0;
  };
  Forecast forecast(const Features& x) const;

private:
  Predictor(Network ignition, Network water, std::array<double, 3> thresholds);
  Network ignition_;
  Network water_;
  std::array<double, 3> thresholds_;
};

}  // namespace fais::predict
