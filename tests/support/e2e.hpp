#pragma once
// Helpers for multi-process tests: the executables of this build, a private DDS domain per test
// process, scratch folders, and log reading. Processes are fais::launch::Process (the launcher's
// own), so tests start children exactly as `fais run` does.

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fais/process/process.hpp"

namespace fais_test {

/// A domain derived from the pid: where a lease search starts.
inline int pid_domain() { return 1 + static_cast<int>(::getpid() % 232); }

/// A DDS domain of this test process's own, held while the lease lives: an exclusive flock on
/// /tmp/fais_e2e_domain_<d>.lock. Two test processes whose pids differ by 232 would otherwise
/// share a domain, and their processes join each other's runs. 230 and 231 come first because
/// fais run (1 + pid % 200) never uses them (fais bench kernel takes 200-229). Not 232 first:
/// its discovery ports for high participant ids pass 65535.
class DomainLease {
public:
  DomainLease() {
    std::vector<int> order = {230, 231};
    for (int i = 0; i < 232; ++i) order.push_back(1 + (pid_domain() - 1 + i) % 232);
    for (int domain : order) {
      const auto file = std::filesystem::temp_directory_path() / ("fais_e2e_domain_" + std::to_string(domain) + ".lock");
      const int fd = ::open(file.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        fd_ = fd;
        domain_ = domain;
        return;
      }
      ::close(fd);
    }
    throw std::runtime_error("no DDS domain free for this test");
  }
  ~DomainLease() {
    if (fd_ >= 0) ::close(fd_);
  }
  DomainLease(const DomainLease&) = delete;
  DomainLease& operator=(const DomainLease&) = delete;
  int domain() const { return domain_; }

private:
  int fd_ = -1;
  int domain_ = 0;
};

/// This test process's domain, leased for the life of the process (ctest runs each test case in
/// its own process).
inline int private_domain() {
  static const DomainLease lease;
  return lease.domain();
}

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

/// A scratch folder removed with its contents at the end of the test.
class ScratchDir {
public:
  explicit ScratchDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("fais_e2e_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" + tag);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    // FAIS_KEEP_SCRATCH=1 keeps the folders (runs, logs, records) to look into a failure.
    if (std::getenv("FAIS_KEEP_SCRATCH") != nullptr) return;
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

inline std::filesystem::path bundled_map(const std::string& name) { return std::filesystem::path(FAIS_SOURCE_DIR) / "maps" / name; }

/// `argv` run under strace, which logs every sendto/sendmsg of it and its children to `trace`
/// (the network-safety checks: no datagram may leave the machine).
inline std::vector<std::string> traced(const std::filesystem::path& trace, std::vector<std::string> argv) {
  std::vector<std::string> out = {"/usr/bin/strace", "-f", "-qq", "-e", "trace=sendto,sendmsg", "-o", trace.string()};
  out.insert(out.end(), argv.begin(), argv.end());
  return out;
}

/// Destination address -> number of sends, over every IPv4/IPv6 send in an strace log.
inline std::map<std::string, int> send_destinations(const std::string& log) {
  std::map<std::string, int> out;
  const std::regex v4(R"re(inet_addr\("([0-9.]+)"\))re");
  const std::regex v6(R"re(inet_pton\(AF_INET6, "([^"]+)")re");
  for (const std::regex* re : {&v4, &v6}) {
    for (auto it = std::sregex_iterator(log.begin(), log.end(), *re); it != std::sregex_iterator(); ++it) ++out[(*it)[1]];
  }
  return out;
}

}  // namespace fais_test
