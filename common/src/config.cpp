#include "fais/core/config.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>

#include "fais/core/error.hpp"

namespace fais {
namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return std::string(s.substr(b, e - b + 1));
}

std::string where(const Config::Origin& o) { return o.file + ":" + std::to_string(o.line); }

}  // namespace

Config Config::load(const std::filesystem::path& file) {
  Config c;
  c.merge_file(file);
  return c;
}

void Config::merge_file(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> stack;
  read(file, stack);
}

void Config::read(const std::filesystem::path& file, std::vector<std::filesystem::path>& stack) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open config file");
  const auto canonical = std::filesystem::weakly_canonical(file);
  stack.push_back(canonical);
  files_.push_back(file.string());
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    // A '#' starts a comment anywhere on the line (kernel.cfg has "300000 # 5 minute startup").
    std::string line = trim(std::string_view(raw).substr(0, raw.find('#')));
    if (line.empty()) continue;
    const Origin here{file.string(), line_no};
    if (line.rfind("!include", 0) == 0) {
      const std::string target = trim(std::string_view(line).substr(8));
      if (target.empty()) throw InputError(where(here) + ": !include without a file name");
      const auto path = file.parent_path() / target;
      if (!std::filesystem::is_regular_file(path)) {
        throw InputError(where(here) + ": included file '" + path.string() + "' does not exist or is not a file");
      }
      const auto canon = std::filesystem::weakly_canonical(path);
      if (std::find(stack.begin(), stack.end(), canon) != stack.end()) {
        throw InputError(where(here) + ": include cycle through '" + path.string() + "'");
      }
      read(path, stack);
      continue;
    }
    // The first ':' or '=' separates key and value; "+:" appends.
    const auto sep = line.find_first_of(":=");
    if (sep == std::string::npos || sep == 0) {
      throw InputError(where(here) + ": expected 'key: value', got '" + line + "'");
    }
    bool append = line[sep] == '=';  // Config.java sends "key = value" through the additive rule
    std::string key = trim(std::string_view(line).substr(0, sep));
    if (!key.empty() && key.back() == '+') {
      append = true;
      key = trim(std::string_view(key).substr(0, key.size() - 1));
    }
    if (key.empty()) throw InputError(where(here) + ": empty key");
    std::string value = trim(std::string_view(line).substr(sep + 1));
    auto it = values_.find(key);
    if (append && it != values_.end() && !it->second.value.empty()) {
      it->second.value += " " + value;
      it->second.origin = here;
    } else {
      values_[key] = Entry{std::move(value), here};
    }
  }
  stack.pop_back();
}

void Config::overlay(const Config& other) {
  for (const auto& [key, entry] : other.values_) values_[key] = entry;
  files_.insert(files_.end(), other.files_.begin(), other.files_.end());
}

void Config::set(const std::string& key, const std::string& value, const std::string& origin) {
  values_[key] = Entry{value, Origin{origin, 0}};
}

bool Config::has_prefix(const std::string& prefix) const {
  for (const auto& [key, entry] : values_) {
    if (key.starts_with(prefix)) return true;
  }
  return false;
}

std::optional<std::string> Config::find(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) return std::nullopt;
  return it->second.value;
}

std::optional<Config::Origin> Config::origin(const std::string& key) const {
  auto it = values_.find(key);
  if (it == values_.end()) return std::nullopt;
  return it->second.origin;
}

std::filesystem::path Config::get_path(const std::string& key, const std::filesystem::path& fallback) const {
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  std::filesystem::path value = it->second.value;
  if (value.is_relative() && !it->second.origin.file.empty()) value = std::filesystem::path(it->second.origin.file).parent_path() / value;
  return value;
}

std::string Config::get_string(const std::string& key, const std::string& fallback) const {
  return find(key).value_or(fallback);
}

void Config::wrong_type(const std::string& key, const Entry& e, const char* expected) const {
  throw InputError(where(e.origin) + ": " + key + ": expected " + expected + ", got '" + e.value + "'");
}

std::int64_t Config::get_int(const std::string& key, std::int64_t fallback) const {
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const std::string& v = it->second.value;
  std::int64_t out = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || end != v.data() + v.size()) wrong_type(key, it->second, "an integer");
  return out;
}

double Config::get_double(const std::string& key, double fallback) const {
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  const std::string& v = it->second.value;
  double out = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || end != v.data() + v.size()) wrong_type(key, it->second, "a number");
  return out;
}

bool Config::get_bool(const std::string& key, bool fallback) const {
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  std::string v = it->second.value;
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char ch) { return std::tolower(ch); });
  // Config.java's getBooleanValue accepts true/yes/1 and false/no/0.
  if (v == "true" || v == "yes" || v == "1") return true;
  if (v == "false" || v == "no" || v == "0") return false;
  wrong_type(key, it->second, "true or false");
}

}  // namespace fais
