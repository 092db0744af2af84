#include "fais/process/fork_server.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "fais/core/error.hpp"

namespace fais::launch {
namespace {

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error(std::string("fork server: cannot write to its pipe: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

std::vector<std::string> split_tabs(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == '\t') {
      out.emplace_back();
    } else {
      out.back().push_back(c);
    }
  }
  return out;
}

/// In the child, between fork and its main: what posix_spawn does for Process children.
void become_child(int in_fd, int out_fd, const std::string& log) {
  ::close(in_fd);
  ::close(out_fd);
  ::setpgid(0, 0);
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) {
    std::cerr << "fork server child: cannot open its log " << log << ": " << std::strerror(errno) << std::endl;
    std::_Exit(1);
  }
  ::dup2(fd, STDOUT_FILENO);
  ::dup2(fd, STDERR_FILENO);
  ::close(fd);
}

/// The kernel shows a process's arguments from the area its argv strings occupy (contiguous,
/// from argv[0] to the end of the last): the child writes its own there, cut to fit.
void retitle(ServerArgs server, const std::vector<std::string>& argv, const std::string& name) {
  ::prctl(PR_SET_NAME, name.substr(0, 15).c_str());
  if (server.argc <= 0 || server.argv == nullptr) return;
  char* begin = server.argv[0];
  char* end = server.argv[server.argc - 1] + std::strlen(server.argv[server.argc - 1]);
  const std::size_t room = static_cast<std::size_t>(end - begin);
  std::string title;
  for (const std::string& a : argv) title += (title.empty() ? "" : " ") + a;
  std::memset(begin, 0, room + 1);
  std::memcpy(begin, title.data(), std::min(room, title.size()));
}

}  // namespace

int serve_forks(int in_fd, int out_fd, const std::function<int(std::vector<std::string>&)>& child_main, ServerArgs server) {
  std::string buffer;
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(in_fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return 0;  // the launcher closed the requests (or died): the children run on
    buffer.append(chunk, static_cast<std::size_t>(n));
    for (std::size_t eol; (eol = buffer.find('\n')) != std::string::npos;) {
      std::vector<std::string> fields = split_tabs(buffer.substr(0, eol));
      buffer.erase(0, eol + 1);
      if (fields.size() < 2 || fields[0].empty() || fields[1].empty()) {
        write_all(out_fd, "error: a request is a log file and a command, tab-separated\n");
        continue;
      }
      const std::string log = fields[0];
      std::vector<std::string> argv(fields.begin() + 1, fields.end());
      std::cout.flush();
      std::cerr.flush();
      const pid_t pid = ::fork();
      if (pid < 0) {
        write_all(out_fd, std::string("error: fork: ") + std::strerror(errno) + "\n");
        continue;
      }
      if (pid == 0) {
        become_child(in_fd, out_fd, log);
        retitle(server, argv, std::filesystem::path(log).stem().string());
        int rc = 1;
        try {
          rc = child_main(argv);
        } catch (const std::exception& e) {
          std::cerr << argv[0] << ": " << e.what() << std::endl;
        }
        std::cout.flush();
        std::exit(rc);  // as when its main returns: static destructors and atexit run
      }
      write_all(out_fd, std::to_string(pid) + "\n");
    }
  }
}

void become_subreaper() {
  if (::prctl(PR_SET_CHILD_SUBREAPER, 1) != 0) throw Error(std::string("cannot become a subreaper: ") + std::strerror(errno));
}

namespace {

struct Pipe {
  int read = -1;
  int write = -1;
};

Pipe make_pipe() {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw Error(std::string("cannot make a pipe: ") + std::strerror(errno));
  return {fds[0], fds[1]};
}

Process start_server(std::vector<std::string> argv, const std::filesystem::path& log, int& requests, int& answers) {
  const Pipe in = make_pipe();
  const Pipe out = make_pipe();
  try {
    Process server("fork_server", std::move(argv), log, {}, ChildStdio{in.read, out.write});
    ::close(in.read);
    ::close(out.write);
    requests = in.write;
    answers = out.read;
    return server;
  } catch (...) {
    for (int fd : {in.read, in.write, out.read, out.write}) ::close(fd);
    throw;
  }
}

}  // namespace

ForkClient::ForkClient(std::vector<std::string> argv, const std::filesystem::path& log)
    : server_(start_server(std::move(argv), log, requests_, answers_)) {
  // A request to a server that has died must be an error, not a SIGPIPE that kills the
  // launcher. Children are unaffected: Process resets SIGPIPE to its default in each.
  ::signal(SIGPIPE, SIG_IGN);
}

ForkClient::~ForkClient() {
  if (requests_ >= 0) ::close(requests_);
  if (answers_ >= 0) ::close(answers_);
}

pid_t ForkClient::fork(const std::vector<std::string>& argv, const std::filesystem::path& log, std::chrono::steady_clock::time_point deadline) {
  if (requests_ < 0) throw Error("fork server: already finished");
  std::string line = log.string();
  for (const std::string& a : argv) line += "\t" + a;
  if (line.find('\n') != std::string::npos || log.string().find('\t') != std::string::npos ||
      std::count(line.begin(), line.end(), '\t') != static_cast<std::ptrdiff_t>(argv.size())) {
    throw Error("fork server: an argument of " + (argv.empty() ? std::string("?") : argv[0]) + " holds a tab or a newline");
  }
  // A server that is gone closes its end of the pipe: the write fails (EPIPE) or the answer
  // never comes (below), by timing. Either way, say that it ended and how.
  const auto ended = [&]() -> Error {
    const auto status = server_.wait_until(std::chrono::steady_clock::now() + std::chrono::seconds(1));
    return Error("fork server ended (" + (status ? status->describe() : std::string("still running")) + ") before forking " + argv[0]);
  };
  try {
    write_all(requests_, line + "\n");
  } catch (const Error&) {
    throw ended();
  }
  for (;;) {
    if (const auto eol = pending_.find('\n'); eol != std::string::npos) {
      const std::string answer = pending_.substr(0, eol);
      pending_.erase(0, eol + 1);
      if (answer.starts_with("error: ")) throw Error("fork server: " + answer.substr(7));
      return static_cast<pid_t>(std::stol(answer));
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw Error("fork server: no answer before the deadline");
    pollfd pfd{answers_, POLLIN, 0};
    if (::poll(&pfd, 1, static_cast<int>(std::min<long long>(left.count(), 1000))) <= 0) continue;
    char chunk[256];
    const ssize_t n = ::read(answers_, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw ended();
    pending_.append(chunk, static_cast<std::size_t>(n));
  }
}

ExitStatus ForkClient::finish(std::chrono::steady_clock::time_point deadline) {
  if (requests_ >= 0) {
    ::close(requests_);
    requests_ = -1;
  }
  if (auto status = server_.wait_until(deadline)) return *status;
  return server_.stop();
}

}  // namespace fais::launch
