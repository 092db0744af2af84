#include "fais/station/station.hpp"

#include <algorithm>
#include <chrono>

#include "fais/core/error.hpp"

namespace fais::station {

StationConfig StationConfig::from(const Config& map_config, const Config& station_config) {
  StationConfig c;
  static_cast<MissionConfig&>(c) = MissionConfig::from(map_config, station_config);
  c.prediction = station_config.get_bool("station.prediction", c.prediction);
  c.prediction_networks = station_config.get_path("station.prediction.networks", c.prediction_networks).string();
  return c;
}

void switch_off(StationConfig& config, const std::vector<std::string>& modules) {
  // The forecast is the station's; the rest are its planner's.
  std::vector<std::string> planner_modules;
  for (const std::string& m : modules) {
    if (m == "prediction") {
      config.prediction = false;
    } else {
      planner_modules.push_back(m);
    }
  }
  switch_off(static_cast<MissionConfig&>(config), planner_modules);
}

Station::Station(const World& world, const RoadGraph& graph, EntityId me, StationConfig config)
    : world_(world),
      config_(config),
      beliefs_(world, me),
      roads_(graph),
      lp_(config.lp),
      planner_(world, graph, beliefs_, roads_, me, config, [this](const AssignmentProblem& p) { return lp_.solve(p); }) {}

void Station::set_predictor(std::shared_ptr<const predict::Predictor> predictor, predict::Radiation radiation) {
  predictor_ = std::move(predictor);
  if (predictor_) layout_.emplace(world_.map, std::move(radiation));
  known_.assign(world_.map.buildings.size(), predict::Seen{});
}

void Station::forecast() {
  forecast_ = Forecast{};
  if (!predictor_) return;
  const int cycle = beliefs_.cycle();
  for (const auto& [id, belief] : beliefs_.buildings()) {
    const Building* building = world_.map.building(id);
    if (building == nullptr) continue;
    auto& known = known_[static_cast<std::size_t>(building - world_.map.buildings.data())];
    if (belief.seen_cycle <= known.cycle) continue;
    known = known.then(belief.seen_cycle, belief.fieryness, static_cast<int>(belief.temperature_c));
  }
  // Each neighbour is asked once a cycle, however many fires it stands beside.
  std::map<int, bool> likely;
  for (const EntityId fire : beliefs_.fires()) {
    const Building* building = world_.map.building(fire);
    if (building == nullptr) continue;
    const int b = static_cast<int>(building - world_.map.buildings.data());
    forecast_.water_l[fire] = predictor_->forecast(predict::features(*layout_, known_, b, cycle)).water_l;
    for (const predict::Layout::Near& n : layout_->near(b)) {
      if (predict::known_burning(known_[static_cast<std::size_t>(n.building)])) continue;
      auto [it, fresh] = likely.try_emplace(n.building, false);
      if (fresh) it->second = predictor_->forecast(predict::features(*layout_, known_, n.building, cycle)).likely[1];
      if (it->second) ++forecast_.threatened[fire];
    }
  }
  forecast_.ignitions = static_cast<int>(std::count_if(likely.begin(), likely.end(), [](const auto& e) { return e.second; }));
}

void Station::observe(const agent::Sense& sense) {
  beliefs_.update(sense);
  roads_.follow(beliefs_);
  forecast();
  planner_.observe(predictor_ ? &forecast_ : nullptr);
}

std::vector<agent::Mission> Station::think(const agent::Sense& sense) {
  const auto t0 = std::chrono::steady_clock::now();
  observe(sense);
  std::vector<agent::Mission> out = planner_.plan();
  last_ = planner_.last_cycle();
  last_.think_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace fais::station
