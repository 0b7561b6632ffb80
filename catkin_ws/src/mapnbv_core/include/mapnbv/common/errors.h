#pragma once
// Errors for bad user input: each names the input (file, key, topic) and what was expected,
// so a node can report it and a command can exit non-zero without losing gathered data.
#include <stdexcept>
#include <string>

namespace mapnbv {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& input, const std::string& what_is_wrong)
      : std::runtime_error(input + ": " + what_is_wrong), input_(input) {}
  const std::string& input() const { return input_; }

 private:
  std::string input_;
};

}  // namespace mapnbv
