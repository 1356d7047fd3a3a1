#pragma once

#include <optional>
#include <string>

namespace evograsp::io {

// A joint's DOF coupling as GraspIt! writes it: "d<index>[*<ratio>][+<offset>]", e.g.
// "d1*0.333333333+40". The offset stays in file units (degrees or mm); the caller converts.
struct DofExpression {
  int dof = 0;
  double ratio = 1.0;
  double offset = 0.0;
};

// Parses an expression, or returns an explanation of why it does not parse. Stricter than
// GraspIt! where GraspIt! silently loses information: "d1-5" is refused (GraspIt! drops the
// offset), and so is any trailing text.
struct DofExpressionParse {
  std::optional<DofExpression> expression;
  std::string error;
};
DofExpressionParse parseDofExpression(const std::string& text);

}  // namespace evograsp::io
