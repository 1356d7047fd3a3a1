#pragma once

#include <stdexcept>
#include <string>

namespace evograsp {

// Errors a user can cause (bad files, bad parameters). Broken invariants are asserts instead.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file that cannot be read or does not follow its format. what() names the file and, when
// known, the element, so the CLI and GUI can show it as it is.
class LoadError : public Error {
 public:
  LoadError(std::string file, std::string element, std::string message)
      : Error(compose(file, element, message)),
        file_(std::move(file)),
        element_(std::move(element)),
        message_(std::move(message)) {}

  const std::string& file() const { return file_; }
  const std::string& element() const { return element_; }
  const std::string& message() const { return message_; }

 private:
  static std::string compose(const std::string& file, const std::string& element,
                             const std::string& message) {
    std::string s = file;
    if (!element.empty()) s += ": <" + element + ">";
    return s + ": " + message;
  }
  std::string file_, element_, message_;
};

// A parameter or value outside what the engine accepts.
class InvalidArgument : public Error {
 public:
  using Error::Error;
};

}  // namespace evograsp
