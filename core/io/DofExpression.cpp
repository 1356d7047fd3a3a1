#include "core/io/DofExpression.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace evograsp::io {

namespace {
DofExpressionParse failure(std::string why) {
  return {std::nullopt, std::move(why)};
}

// strtod on the rest of the string; returns the parsed length (0 = no number).
std::size_t readNumber(const std::string& s, std::size_t at, double& value) {
  const char* begin = s.c_str() + at;
  char* end = nullptr;
  value = std::strtod(begin, &end);
  return static_cast<std::size_t>(end - begin);
}
}  // namespace

DofExpressionParse parseDofExpression(const std::string& text) {
  std::string s;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) s += c;
  if (s.empty()) return failure("empty DOF expression");
  if (s[0] != 'd')
    return failure("DOF expression '" + text + "' must start with 'd' (e.g. d0, d1*0.5+40)");

  std::size_t i = 1;
  std::size_t digits_end = i;
  while (digits_end < s.size() && std::isdigit(static_cast<unsigned char>(s[digits_end])))
    ++digits_end;
  if (digits_end == i) return failure("DOF expression '" + text + "' has no DOF index after 'd'");
  DofExpression e;
  // Accumulated digit by digit so that an index beyond an int (d2147483648, d99999999999999999999)
  // is refused here instead of wrapping into a negative vector index.
  long long index = 0;
  for (std::size_t k = i; k < digits_end; ++k) {
    index = index * 10 + (s[k] - '0');
    if (index > std::numeric_limits<int>::max())
      return failure("DOF expression '" + text + "' has a DOF index beyond " +
                     std::to_string(std::numeric_limits<int>::max()));
  }
  e.dof = static_cast<int>(index);
  i = digits_end;

  if (i < s.size() && s[i] == '*') {
    const std::size_t n = readNumber(s, i + 1, e.ratio);
    if (n == 0 || !std::isfinite(e.ratio))
      return failure("DOF expression '" + text + "' has no valid ratio after '*'");
    i += 1 + n;
  }
  if (i < s.size() && s[i] == '+') {
    const std::size_t n = readNumber(s, i + 1, e.offset);
    if (n == 0 || !std::isfinite(e.offset))
      return failure("DOF expression '" + text + "' has no valid offset after '+'");
    i += 1 + n;
  }
  if (i < s.size()) {
    if (s[i] == '-')
      return failure("DOF expression '" + text +
                     "': a negative offset is written '+-<value>' (GraspIt! would silently drop "
                     "'-<value>')");
    return failure("DOF expression '" + text + "' has unexpected text '" + s.substr(i) +
                   "' (grammar: d<index>[*<ratio>][+<offset>])");
  }
  if (e.ratio == 0.0) return failure("DOF expression '" + text + "' has a zero ratio");
  return {e, {}};
}

}  // namespace evograsp::io
