#include "fais/launch/record_folder.hpp"

#include <unistd.h>

#include <ctime>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "fais/core/error.hpp"

namespace fais::launch {

std::string local_time(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  std::ostringstream out;
  out << std::put_time(&tm, format);
  return out.str();
}

RecordFolder::RecordFolder(const std::filesystem::path& runs_dir, const std::string& stem, std::string file) : file_(std::move(file)) {
  dir_ = std::filesystem::absolute(runs_dir / (stem + "-" + local_time("%Y%m%d-%H%M%S") + "-" + std::to_string(::getpid())));
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw InputError(dir_.string() + ": cannot create the folder: " + ec.message());
}

void RecordFolder::save() {
  const auto tmp = dir_ / (file_ + ".tmp");
  {
    std::ofstream out(tmp);
    out << data_.dump(2) << "\n";
    if (!out) throw Error(tmp.string() + ": cannot write the record");
  }
  std::filesystem::rename(tmp, dir_ / file_);
}

std::string RecordFolder::finish(const std::string& what, const std::string& outcome, int exit_code, double seconds) {
  // What each lossy process dropped (--drop), next to the outcome.
  if (auto drops = transport_drops()) data_["transport_drops"] = *drops;
  data_["status"] = outcome;
  data_["exit_code"] = exit_code;
  data_["duration_s"] = seconds;
  data_["finished"] = local_time("%Y-%m-%dT%H:%M:%S%z");
  save();
  std::ostringstream end;
  end << std::fixed << std::setprecision(1) << what << (exit_code == 0 ? " finished" : " FAILED") << " in " << seconds
      << " s: " << outcome << "; record " << dir_.string();
  return end.str();
}

std::optional<nlohmann::json> RecordFolder::transport_drops() const {
  if (!std::filesystem::is_directory(dir_ / "drops")) return std::nullopt;
  nlohmann::json drops = nlohmann::json::object();
  for (const auto& entry : std::filesystem::directory_iterator(dir_ / "drops")) {
    if (entry.path().extension() != ".json") continue;
    try {
      drops[entry.path().stem().string()] = nlohmann::json::parse(std::ifstream(entry.path()));
    } catch (const nlohmann::json::exception& e) {
      drops[entry.path().stem().string()] = {{"error", e.what()}};
    }
  }
  return drops;
}

std::string RecordFolder::child_failure(const std::string& name, const std::string& how, const std::string& status) const {
  std::ifstream in(dir_ / (name + ".log"));
  std::string why;
  for (std::string line; std::getline(in, line);) {
    if (line.find("error:") != std::string::npos) why = line;
  }
  return name + " " + how + " (" + status + ")" + (why.empty() ? "" : ": " + why) + "; see its log in " + dir_.string();
}

}  // namespace fais::launch
