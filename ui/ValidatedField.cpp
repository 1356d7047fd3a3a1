#include "ui/ValidatedField.h"

#include <QLocale>
#include <QRegularExpression>
#include <cmath>

namespace evograsp::ui {

NumberValidator::NumberValidator(bool integer, Check check, QObject* parent)
    : QValidator(parent), integer_(integer), check_(std::move(check)) {}

QValidator::State NumberValidator::validate(QString& input, int& /*position*/) const {
  // Partial numbers ("", "-", "1e", "0.") must stay typeable on the way to a valid one.
  static const QRegularExpression integer_prefix(QStringLiteral("^[+-]?\\d*$"));
  static const QRegularExpression real_prefix(
      QStringLiteral("^[+-]?(\\d+\\.?\\d*|\\.\\d*)?([eE][+-]?\\d*)?$"));
  const auto& prefix = integer_ ? integer_prefix : real_prefix;
  if (!prefix.match(input).hasMatch()) return Invalid;
  return reason(input).isEmpty() ? Acceptable : Intermediate;
}

QString NumberValidator::reason(const QString& input) const {
  bool ok = false;
  // The C locale: parameters are written with a dot whatever the desktop's language.
  const double value = integer_ ? static_cast<double>(QLocale::c().toLongLong(input, &ok))
                                : QLocale::c().toDouble(input, &ok);
  if (!ok || !std::isfinite(value))
    return input.trimmed().isEmpty() ? tr("a value is required")
                                     : tr("'%1' is not a complete number").arg(input);
  return check_(value);
}

ValidatedField::ValidatedField(const QString& object_name, bool integer,
                               NumberValidator::Check check, const QString& help, QWidget* parent)
    : QLineEdit(parent),
      validator_(new NumberValidator(integer, std::move(check), this)),
      help_(help) {
  setObjectName(object_name);
  setToolTip(help_);
  setValidator(validator_);
  connect(this, &QLineEdit::textChanged, this, [this] { refresh(); });
}

QString ValidatedField::reason() const {
  return validator_->reason(text());
}

double ValidatedField::number() const {
  return QLocale::c().toDouble(text());
}

long ValidatedField::integer() const {
  return static_cast<long>(QLocale::c().toLongLong(text()));
}

void ValidatedField::setNumber(double value) {
  setText(QLocale::c().toString(value, 'g', 12));
}

void ValidatedField::refresh() {
  const QString why = reason();
  setStyleSheet(why.isEmpty() ? QString() : QStringLiteral("QLineEdit { border: 2px solid red; }"));
  setToolTip(why.isEmpty() ? help_ : why);
  emit validityChanged();
}

}  // namespace evograsp::ui
