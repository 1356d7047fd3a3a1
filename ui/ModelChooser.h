#pragma once

#include <QDialog>
#include <QString>
#include <QStringList>

class QListWidget;

namespace evograsp::ui {

// File ▸ Open hand / Open object: the built-in names, plus "From file…" for anything a loader
// reads. Returns a built-in name or a path, as the command line takes them.
class ModelChooser final : public QDialog {
  Q_OBJECT

 public:
  enum class Kind { Hand, Object };
  ModelChooser(Kind kind, const QStringList& builtins, QWidget* parent = nullptr);

  QString choice() const { return choice_; }
  static QString fileFilter(Kind kind);

 private:
  void chooseFile();

  Kind kind_;
  QListWidget* list_;
  QString choice_;
};

}  // namespace evograsp::ui
