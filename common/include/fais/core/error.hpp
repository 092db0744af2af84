#pragma once
// The error types every FAIS process maps to exit codes, once, in main (STYLE.md 5.10).

#include <stdexcept>
#include <string>

namespace fais {

/// Base of every error FAIS throws on purpose.
class Error : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Bad input: a map, scenario, config or option that cannot be used. Processes exit with
/// kExitBadInput. The message is one line: "<file>:<line>: <fault>" or "<file>: <element>: <fault>".
class InputError : public Error {
public:
  using Error::Error;
};

/// A DDS entity could not be created or a profile could not be loaded.
class TransportError : public Error {
public:
  using Error::Error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeError = 1;
inline constexpr int kExitBadInput = 2;

}  // namespace fais
