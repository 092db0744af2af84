#include "fais/process/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <poll.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>

#include "fais/core/error.hpp"

extern char** environ;

namespace fais::launch {
namespace {

ExitStatus decode(int raw) {
  ExitStatus s;
  if (WIFEXITED(raw)) s.code = WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) s.signal = WTERMSIG(raw);
  return s;
}

}  // namespace

std::string ExitStatus::describe() const {
  if (signal != 0) return std::string("killed by signal ") + std::to_string(signal) + " (" + strsignal(signal) + ")";
  return "exit code " + std::to_string(code);
}

Process::Process(std::string name, std::vector<std::string> argv, const std::optional<std::filesystem::path>& log,
                 const std::vector<std::string>& env, ChildStdio stdio)
    : name_(std::move(name)) {
  if (argv.empty()) throw Error("cannot start " + name_ + ": no command");
  std::vector<char*> args;
  for (std::string& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  std::vector<std::string> env_store;
  for (char** e = environ; *e != nullptr; ++e) env_store.emplace_back(*e);
  env_store.insert(env_store.end(), env.begin(), env.end());
  std::vector<char*> envp;
  for (std::string& e : env_store) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdio.in >= 0) posix_spawn_file_actions_adddup2(&actions, stdio.in, STDIN_FILENO);
  if (stdio.out >= 0) {
    posix_spawn_file_actions_adddup2(&actions, stdio.out, STDOUT_FILENO);
    if (log) posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log->string().c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  } else if (log) {
    const std::string path = log->string();
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  // The child gets its own process group, so a Ctrl-C in the terminal reaches the launcher only,
  // and the launcher decides the order in which processes stop.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // A launcher blocks SIGINT/SIGTERM for its StopSignal thread; children must start with the
  // default mask and handlers, or they would never see the SIGTERM of stop().
  sigset_t empty_mask;
  sigemptyset(&empty_mask);
  sigset_t default_signals;
  sigemptyset(&default_signals);
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGUSR2}) sigaddset(&default_signals, sig);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setsigmask(&attr, &empty_mask);
  posix_spawnattr_setsigdefault(&attr, &default_signals);
  const int rc = posix_spawn(&pid_, args[0], &actions, &attr, args.data(), envp.data());
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw Error("cannot start " + name_ + " (" + argv[0] + "): " + std::strerror(rc));
  // A pidfd becomes readable when the child ends, so waits block on the event itself.
  pidfd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid_, 0));
}

Process Process::adopt(std::string name, pid_t pid) {
  Process p;
  p.name_ = std::move(name);
  p.pid_ = pid;
  p.pidfd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
  return p;
}

Process::Process(Process&& other) noexcept
    : name_(std::move(other.name_)), pid_(other.pid_), pidfd_(other.pidfd_), status_(other.status_) {
  other.pid_ = -1;
  other.pidfd_ = -1;
}

Process::~Process() {
  if (pid_ > 0 && !status_) stop(std::chrono::milliseconds(1000));
  if (pidfd_ >= 0) ::close(pidfd_);
}

std::optional<ExitStatus> Process::poll() {
  if (status_ || pid_ <= 0) return status_;
  int raw = 0;
  if (waitpid(pid_, &raw, WNOHANG) == pid_) status_ = decode(raw);
  return status_;
}

std::optional<ExitStatus> Process::wait_until(std::chrono::steady_clock::time_point deadline) {
  while (!poll()) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) return std::nullopt;
    if (pidfd_ < 0) {  // no pidfd (old kernel): block in waitpid, the deadline cannot be kept
      int raw = 0;
      if (::waitpid(pid_, &raw, 0) == pid_) status_ = decode(raw);
      break;
    }
    pollfd pfd{pidfd_, POLLIN, 0};
    ::poll(&pfd, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
  }
  return status_;
}

void Process::signal(int sig) {
  // The child leads its own process group: signal the group, so what it started goes too (a
  // process run under strace keeps running when only strace is stopped, and serves its domain).
  if (pid_ > 0 && !poll()) ::kill(-pid_, sig);
}

ExitStatus Process::stop(std::chrono::milliseconds grace) { return stop_all({this}, grace).front(); }

std::vector<ExitStatus> Process::stop_all(const std::vector<Process*>& processes, std::chrono::milliseconds grace) {
  for (Process* p : processes) p->signal(SIGTERM);  // a no-op for one already ended
  const auto deadline = std::chrono::steady_clock::now() + grace;
  std::vector<ExitStatus> out;
  for (Process* p : processes) {
    if (!p->wait_until(deadline)) {
      p->signal(SIGKILL);
      p->wait_until(std::chrono::steady_clock::now() + std::chrono::seconds(5));
    }
    out.push_back(p->status_.value_or(ExitStatus{}));
  }
  return out;
}

std::filesystem::path executable_dir() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error("cannot find the running executable: " + ec.message());
  return self.parent_path();
}

std::filesystem::path sibling_executable(const std::string& name) {
  const auto path = executable_dir() / name;
  if (!std::filesystem::exists(path)) throw Error("cannot find " + path.string() + "; is the build complete?");
  return path;
}

}  // namespace fais::launch
