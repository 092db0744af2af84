#include "fais/predict/network.hpp"

#include <floatfann.h>

#include <cmath>
#include <fstream>

#include "fais/core/error.hpp"

namespace fais::predict {

Network::Network(int hidden, int outputs, bool linear_output, std::uint64_t seed) {
  net_ = fann_create_standard(3, static_cast<unsigned>(kFeatures), static_cast<unsigned>(hidden), static_cast<unsigned>(outputs));
  if (net_ == nullptr) throw Error("FANN could not create a network");
  fann_set_activation_function_hidden(net_, FANN_SIGMOID_SYMMETRIC);
  fann_set_activation_function_output(net_, linear_output ? FANN_LINEAR : FANN_SIGMOID);
  fann_set_training_algorithm(net_, FANN_TRAIN_RPROP);
  // FANN draws its initial weights from rand(): seeded here so that training is reproducible.
  std::srand(static_cast<unsigned>(seed));
  fann_randomize_weights(net_, -0.1f, 0.1f);
}

Network::Network(struct fann* net) : net_(net) {}
Network::Network(Network&& o) noexcept : net_(o.net_) { o.net_ = nullptr; }
Network& Network::operator=(Network&& o) noexcept {
  if (this != &o) {
    if (net_ != nullptr) fann_destroy(net_);
    net_ = o.net_;
    o.net_ = nullptr;
  }
  return *this;
}
Network::~Network() {
  if (net_ != nullptr) fann_destroy(net_);
}

Network Network::load(const std::filesystem::path& file, int outputs) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file.string() + ": no such network file");
  {
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    if (first.rfind("FANN_FLO_2.1", 0) != 0) throw InputError(file.string() + ": not a FANN 2.2 float network (its first line is '" + first.substr(0, 40) + "')");
  }
  fann_set_error_log(nullptr, nullptr);  // our InputError says it, naming the file
  struct fann* net = fann_create_from_file(file.c_str());
  if (net == nullptr) throw InputError(file.string() + ": FANN could not read this network (corrupt or truncated)");
  Network n(net);
  if (fann_get_num_input(net) != static_cast<unsigned>(kFeatures) || fann_get_num_output(net) != static_cast<unsigned>(outputs)) {
    throw InputError(file.string() + ": a network of " + std::to_string(fann_get_num_input(net)) + " inputs and " +
                     std::to_string(fann_get_num_output(net)) + " outputs; this version expects " + std::to_string(kFeatures) +
                     " inputs and " + std::to_string(outputs) + " outputs (make it again with ./fais train)");
  }
  return n;
}

void Network::train(std::span<const Features> x, std::span<const float> y, int epochs) {
  const unsigned outs = fann_get_num_output(net_);
  if (x.empty() || y.size() != x.size() * outs) throw Error("train: rows and targets do not match");
  struct fann_train_data* data = fann_create_train(static_cast<unsigned>(x.size()), static_cast<unsigned>(kFeatures), outs);
  for (std::size_t r = 0; r < x.size(); ++r) {
    for (int k = 0; k < kFeatures; ++k) data->input[r][k] = x[r][static_cast<std::size_t>(k)];
    for (unsigned o = 0; o < outs; ++o) data->output[r][o] = y[r * outs + o];
  }
  fann_train_on_data(net_, data, static_cast<unsigned>(epochs), 0, 0.0f);
  fann_destroy_train(data);
}

std::vector<float> Network::run(const Features& x) const {
  Features copy = x;  // fann_run takes a non-const pointer
  const fann_type* out = fann_run(net_, copy.data());
  return std::vector<float>(out, out + fann_get_num_output(net_));
}

void Network::save(const std::filesystem::path& file) const {
  if (fann_save(net_, file.c_str()) != 0) throw Error(file.string() + ": cannot write the network");
}

int Network::outputs() const { return static_cast<int>(fann_get_num_output(net_)); }

}  // namespace fais::predict

namespace fais::predict {

Predictor::Predictor(Network ignition, Network water, std::array<double, 3> thresholds)
    : ignition_(std::move(ignition)), water_(std::move(water)), thresholds_(thresholds) {}

Predictor Predictor::load(const std::filesystem::path& dir) {
  Network ignition = Network::load(dir / "ignition.net", 3);
  Network water = Network::load(dir / "water.net", 1);
  const auto file = dir / "thresholds.txt";
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": no thresholds file (./fais train writes it beside the networks)");
  std::array<double, 3> t{};
  if (!(in >> t[0] >> t[1] >> t[2]) || t[0] <= 0 || t[0] >= 1 || t[1] <= 0 || t[1] >= 1 || t[2] <= 0 || t[2] >= 1) {
    throw InputError(file.string() + ": expected three thresholds between 0 and 1");
  }
  return Predictor(std::move(ignition), std::move(water), t);
}

Predictor::Forecast Predictor::forecast(const Features& x) const {
  Forecast f;
  const auto p = ignition_.run(x);
  for (std::size_t h = 0; h < 3; ++h) {
    f.ignites[h] = p[h];
    f.likely[h] = p[h] >= thresholds_[h];
  }
  f.water_l = water_from_target(water_.run(x)[0]);
  return f;
}

}  // namespace fais::predict
