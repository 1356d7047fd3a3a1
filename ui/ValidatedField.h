#pragma once

#include <QLineEdit>
#include <QString>
#include <QValidator>
#include <functional>

namespace evograsp::ui {

// Refuses keystrokes that can never form a number of the field's kind (Invalid) and marks
// numbers the planner would reject (Intermediate), keeping a human-readable reason for them.
class NumberValidator final : public QValidator {
  Q_OBJECT

 public:
  // Returns an empty string when the value is acceptable, else the reason ("p_c must be within
  // [0, 1]").
  using Check = std::function<QString(double)>;

  NumberValidator(bool integer, Check check, QObject* parent = nullptr);

  State validate(QString& input, int& position) const override;
  // Why `input` is not acceptable; empty when it is.
  QString reason(const QString& input) const;

 private:
  bool integer_;
  Check check_;
};

// A line edit for one planner parameter: it shows a red border and the reason as its tooltip
// while the value is not acceptable, and reports its state to whoever listens.
class ValidatedField final : public QLineEdit {
  Q_OBJECT

 public:
  // `help` is the tooltip while the value is acceptable.
  ValidatedField(const QString& object_name, bool integer, NumberValidator::Check check,
                 const QString& help, QWidget* parent = nullptr);

  bool valid() const { return reason().isEmpty(); }
  QString reason() const;
  double number() const;  // only meaningful when valid()
  long integer() const;
  void setNumber(double value);

 signals:
  void validityChanged();

 private:
  void refresh();

  NumberValidator* validator_;
  QString help_;
};

}  // namespace evograsp::ui
