#pragma once

// A fixture for loader tests that write hand files: each test gets a fresh folder, writes text
// to a file in it and loads it, or collects the LoadError it gives.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/Errors.h"
#include "core/io/HandLoader.h"
#include "support/TempDir.h"

namespace evograsp::test {

// `text` with its first `from` replaced by `to` (a failure when there is none).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

class HandFileTest : public ::testing::Test {
 protected:
  explicit HandFileTest(std::string default_name) : default_name_(std::move(default_name)) {}

  std::filesystem::path write(const std::string& text, const std::string& name = "") const {
    return dir.write(name.empty() ? default_name_ : name, text);
  }
  // What loading `text` throws, or "" when it loads.
  std::string errorOf(const std::string& text) const {
    try {
      io::loadHand(write(text));
    } catch (const LoadError& e) {
      return e.what();
    }
    return "";
  }

  TempDir dir;

 private:
  std::string default_name_;
};

}  // namespace evograsp::test
