#pragma once
// `fais run` to the end in an e2e test: the launcher must exit 0 before a deadline, and its run
// folder is the one folder under --runs. Shared by the run, fault and team tests.

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "e2e.hpp"

namespace fais_test {

/// The one run folder under `runs`.
inline std::filesystem::path run_folder(const std::filesystem::path& runs) {
  std::vector<std::filesystem::path> folders;
  for (const auto& e : std::filesystem::directory_iterator(runs)) {
    if (e.is_directory()) folders.push_back(e.path());
  }
  REQUIRE(folders.size() == 1);
  return folders.front();
}

/// Runs `argv` (a fais_run command line whose --runs is `runs`) with its output in `log`;
/// requires that it exits 0 within `timeout` (its output goes with a failure). Its run folder.
inline std::filesystem::path run_to_end(const std::vector<std::string>& argv, const std::filesystem::path& log,
                                        const std::filesystem::path& runs, std::chrono::seconds timeout) {
  fais::launch::Process run("fais_run", argv, log);
  const auto exit = run.wait_until(std::chrono::steady_clock::now() + timeout);
  INFO("fais_run output:\n" << read_file(log));
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  return run_folder(runs);
}

#ifdef FAIS_RUN_EXE
/// `fais run ARGS` of this build to the end, its runs under `dir`/`tag` and its output in
/// `dir`/`tag`.log; `prefix` goes before it (strace, a namespace).
inline std::filesystem::path fais_run_to_end(const ScratchDir& dir, const std::string& tag, const std::vector<std::string>& args,
                                             const std::vector<std::string>& prefix = {}) {
  std::vector<std::string> argv = prefix;
  for (const std::string& a : std::vector<std::string>{FAIS_RUN_EXE, "--root", FAIS_SOURCE_DIR, "--runs", (dir / tag).string()}) {
    argv.push_back(a);
  }
  argv.insert(argv.end(), args.begin(), args.end());
  return run_to_end(argv, dir / (tag + ".log"), dir / tag, std::chrono::seconds(300));
}
#endif

}  // namespace fais_test
