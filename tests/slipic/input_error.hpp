#pragma once
// The message of the InputError a call throws, for checks of what it names.
#include <functional>
#include <string>

#include "hoplab/core/errors.hpp"

namespace hoplab::test {

inline std::string input_error_message(const std::function<void()>& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

}  // namespace hoplab::test
