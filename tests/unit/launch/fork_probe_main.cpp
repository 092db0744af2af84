// fork_probe: a fork server for test_fork_server.cpp. Each child prints its argv and its process
// group, and exits with the code in its argv[1] ("crash" raises SIGKILL instead).
#include <signal.h>
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <string>

#include "fais/process/fork_server.hpp"

int main(int argc, char** argv) {
  std::cerr << "fork_probe: serving" << std::endl;
  return fais::launch::serve_forks(STDIN_FILENO, STDOUT_FILENO, [&](std::vector<std::string>& args) {
    std::cout << "child of pid " << ::getppid() << ", group " << ::getpgrp() << ", self " << ::getpid() << ":";
    for (const auto& a : args) std::cout << " " << a;
    std::ifstream comm("/proc/self/comm");
    std::string name;
    std::getline(comm, name);
    std::ifstream cmdline("/proc/self/cmdline");
    std::string title;
    std::getline(cmdline, title, '\0');
    std::cout << std::endl << "comm " << name << ", cmdline " << title << std::endl;
    if (args.size() > 1 && args[1] == "crash") ::raise(SIGKILL);
    return args.size() > 1 ? std::stoi(args[1]) : 0;
  }, fais::launch::ServerArgs{argc, argv});
}
