#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace evograsp::io {

// Walks the text of a mesh file token by token and knows the line it is on, so that every
// error can name it. Never reads past the end of the text.
class TextCursor {
 public:
  TextCursor(std::string_view text, std::size_t offset = 0, long line = 1);

  // The next whitespace-separated token, or an empty view at the end of the text. With
  // `same_line`, stops (empty view) at the end of the current line instead.
  std::string_view token(bool same_line = false);
  // Moves to the start of the next line that holds something other than a '#' comment;
  // false at the end of the text.
  bool nextDataLine();
  // The rest of the current line is ignored (extra vertex colours, face colours, ...).
  void skipLine();

  long line() const { return line_; }
  std::size_t offset() const { return at_; }
  std::size_t remaining() const { return text_.size() - at_; }

 private:
  std::string_view text_;
  std::size_t at_;
  long line_;
};

// A finite decimal number, in single precision as assimp and Coin store coordinates, and
// rounded exactly as assimp rounded it, so a mesh reads the same as it did through assimp.
// nullopt for anything that is not a plain decimal number or not finite ("nan", "inf", 1e999).
std::optional<double> parseCoordinate(std::string_view token);
// A whole decimal number from lo to hi; nullopt otherwise (overflow included).
std::optional<long long> parseWhole(std::string_view token, long long lo, long long hi);

// The token as it may be quoted in an error (long tokens cut).
std::string quoted(std::string_view token);

}  // namespace evograsp::io
