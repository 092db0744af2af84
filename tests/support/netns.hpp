#pragma once
// Network namespaces of a test's own, for the tests that need more than loopback: several
// "hosts" on a private LAN (fais run on one, fais node on the others, discovery by multicast or
// through a discovery server), or a loopback of its own to capture with tshark.
//
// The network rule (README "Network safety", toolchain.md G2): nothing we send may leave the
// machine. The LAN profile and any non-loopback address are used only inside these namespaces:
// the hosts' veths are created directly inside them, join a bridge in a namespace of its own, and
// carry 10.250.<k>.0/24 with no route out. The root namespace never holds one of our interfaces.
// Each namespace is deleted by its destructor (veths go with it); names carry the test's pid, and
// a constructor first removes what tests that died (SIGKILL, crash) left behind.
//
// Needs root (ip netns). Processes started in a namespace must end before it is deleted, so
// declare the namespaces before the processes.

#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "e2e.hpp"
#include "fais/process/process.hpp"

namespace fais_test {

/// The absolute path of a program on $PATH or in /usr/sbin and /sbin (Process does not search).
inline std::filesystem::path find_program(const std::string& name) {
  std::string dirs = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  dirs += ":/usr/sbin:/sbin:/usr/bin:/bin";
  std::size_t at = 0;
  while (at <= dirs.size()) {
    const std::size_t colon = std::min(dirs.find(':', at), dirs.size());
    const std::filesystem::path candidate = std::filesystem::path(dirs.substr(at, colon - at)) / name;
    if (colon > at && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    at = colon + 1;
  }
  throw std::runtime_error("cannot find the program " + name + " (source launch/bootstrap.sh && fais_install)");
}

/// Runs a short command to its end; throws with its output when it fails or hangs.
inline void run_command(const std::vector<std::string>& argv) {
  static int counter = 0;
  const auto log = std::filesystem::temp_directory_path() /
                   ("fais_netns_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + ".log");
  std::optional<fais::launch::ExitStatus> exit;
  {
    fais::launch::Process p(argv[0], argv, log);
    exit = p.wait_until(std::chrono::steady_clock::now() + std::chrono::seconds(10));
  }
  const std::string output = read_file(log);
  std::error_code ignored;
  std::filesystem::remove(log, ignored);
  if (!exit || !exit->ok()) {
    std::string line;
    for (const auto& a : argv) line += a + " ";
    throw std::runtime_error(line + (exit ? "ended with " + exit->describe() : "did not end in 10 s") + ": " + output);
  }
}

/// A killed test process stays a zombie until its parent reaps it: dead all the same.
inline bool alive(pid_t pid) {
  if (::kill(pid, 0) != 0 && errno == ESRCH) return false;
  const std::string stat = read_file("/proc/" + std::to_string(pid) + "/stat");
  const auto end_of_name = stat.rfind(')');
  return end_of_name == std::string::npos || end_of_name + 2 >= stat.size() || stat[end_of_name + 2] != 'Z';
}

/// Our namespaces are "fais-<pid>-<role>"; those of test processes no longer alive are leftovers.
inline void remove_stale_namespaces() {
  const std::filesystem::path dir = "/run/netns";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  const std::regex ours(R"(fais-(\d+)-.+)");
  std::vector<std::string> stale;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    std::smatch m;
    if (!std::regex_match(name, m, ours)) continue;
    const long pid = std::stol(m[1]);
    if (pid != ::getpid() && !alive(static_cast<pid_t>(pid))) stale.push_back(name);
  }
  for (const auto& name : stale) {
    try {
      run_command({find_program("ip").string(), "netns", "del", name});
    } catch (const std::exception&) {
      // Another test process may have swept it first.
    }
  }
}

/// One network namespace with its loopback up; deleted by the destructor.
class Namespace {
public:
  /// `role` names it: "fais-<pid>-<role>".
  explicit Namespace(const std::string& role) : ip_(find_program("ip").string()), name_("fais-" + std::to_string(::getpid()) + "-" + role) {
    remove_stale_namespaces();
    if (std::filesystem::exists("/run/netns/" + name_)) run_command({ip_, "netns", "del", name_});  // ours, from an aborted case
    run_command({ip_, "netns", "add", name_});
    try {
      ip({"link", "set", "lo", "up"});
    } catch (...) {
      remove();
      throw;
    }
  }
  ~Namespace() { remove(); }
  Namespace(const Namespace&) = delete;
  Namespace& operator=(const Namespace&) = delete;

  const std::string& name() const { return name_; }
  /// `argv` run inside this namespace: {"ip", "netns", "exec", name, argv...}, for Process.
  std::vector<std::string> exec(const std::vector<std::string>& argv) const {
    std::vector<std::string> out = {ip_, "netns", "exec", name_};
    out.insert(out.end(), argv.begin(), argv.end());
    return out;
  }
  /// `ip -n NAME args...`, to its end.
  void ip(const std::vector<std::string>& args) const {
    std::vector<std::string> argv = {ip_, "-n", name_};
    argv.insert(argv.end(), args.begin(), args.end());
    run_command(argv);
  }
  /// What /proc/<pid>/ns/net reads for a process inside: "net:[<inode>]".
  std::string net_id() const {
    struct stat st {};
    if (::stat(("/run/netns/" + name_).c_str(), &st) != 0) throw std::runtime_error("no namespace " + name_);
    return "net:[" + std::to_string(st.st_ino) + "]";
  }

private:
  void remove() noexcept {
    try {
      run_command({ip_, "netns", "del", name_});
    } catch (const std::exception&) {
      // Nothing more to do here; the next test's constructor sweeps it.
    }
  }

  std::string ip_;
  std::string name_;
};

/// `hosts` namespaces ("h1", "h2", ...) on one bridge (namespace "br"), host i at 10.250.<subnet>.i/24.
/// The bridge does not snoop multicast, so SPDP multicast reaches every host (toolchain.md 8).
class VirtualLan {
public:
  VirtualLan(int subnet, int hosts) : subnet_(subnet) {
    if (subnet < 1 || subnet > 254) throw std::runtime_error("subnet " + std::to_string(subnet) + " is outside 1..254");
    bridge_ = std::make_unique<Namespace>("br");
    bridge_->ip({"link", "add", "br0", "type", "bridge"});
    bridge_->ip({"link", "set", "br0", "type", "bridge", "mcast_snooping", "0"});
    bridge_->ip({"link", "set", "br0", "up"});
    for (int i = 1; i <= hosts; ++i) {
      const Namespace& h = *hosts_.emplace_back(std::make_unique<Namespace>("h" + std::to_string(i)));
      const std::string port = "vh" + std::to_string(i);
      // Both ends are made inside their namespaces: no interface of ours ever exists in the root one.
      run_command({find_program("ip").string(), "link", "add", "veth0", "netns", h.name(), "type", "veth", "peer", "name", port, "netns",
                   bridge_->name()});
      bridge_->ip({"link", "set", port, "master", "br0"});
      bridge_->ip({"link", "set", port, "up"});
      h.ip({"addr", "add", address(i) + "/24", "dev", "veth0"});
      h.ip({"link", "set", "veth0", "up"});
    }
  }

  /// Host i, 1-based.
  const Namespace& host(int i) const { return *hosts_.at(static_cast<std::size_t>(i - 1)); }
  std::string address(int i) const { return "10.250." + std::to_string(subnet_) + "." + std::to_string(i); }

private:
  int subnet_;
  std::unique_ptr<Namespace> bridge_;
  std::vector<std::unique_ptr<Namespace>> hosts_;
};

}  // namespace fais_test
