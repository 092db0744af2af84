// fork_probe: a fork server for test_fork_server.cpp. Each child prints its argv and its process
// group, and exits with the code in its argv[1] ("crash" raises SIGKILL instead).
#include <signal.h>
#include <unistd.h>

#include <iostream>
#include <string>

#include "fais/launch/fork_server.hpp"

int main() {
  std::cerr << "fork_probe: serving" << std::endl;
  return fais::launch::serve_forks(STDIN_FILENO, STDOUT_FILENO, [](std::vector<std::string>& argv) {
    std::cout << "child of pid " << ::getppid() << ", group " << ::getpgrp() << ", self " << ::getpid() << ":";
    for (const auto& a : argv) std::cout << " " << a;
    std::cout << std::endl;
    if (argv.size() > 1 && argv[1] == "crash") ::raise(SIGKILL);
    return argv.size() > 1 ? std::stoi(argv[1]) : 0;
  });
}
