#pragma once
// Runs a callable that must fail with fais::InputError and returns the message, so tests can
// assert on it with Catch matchers. Any other exception escapes and fails the test.

#include <string>

#include "fais/core/error.hpp"

namespace fais_test {

inline const char* const kNoInputError = "<no fais::InputError was thrown>";

template <typename F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const fais::InputError& e) {
    return e.what();
  }
  return kNoInputError;
}

}  // namespace fais_test
