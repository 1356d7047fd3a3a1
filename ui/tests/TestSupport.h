#pragma once

#include <QImage>
#include <QLineEdit>
#include <QString>
#include <QWidget>
#include <functional>

namespace evograsp::ui::test {

// How many distinct colours an image holds (capped at `cap`); a blank or black frame has one.
int distinctColours(const QImage& image, int cap = 1000);

// A screenshot of the scene: readable, of a sensible size, and more than a flat background.
bool looksRendered(const QImage& image, QString* why = nullptr);

// Arms a timer that waits for the next application-modal QMessageBox, stores its text and
// closes it. `text` must outlive the wait; `seen` turns true once it was closed.
void closeNextMessageBox(QString& text, bool& seen, int timeout_ms = 20000);

// The child widget named `name` of `parent`; a missing one ends the test run with its name.
template <typename T>
T* namedChild(QWidget& parent, const char* name) {
  T* w = parent.findChild<T*>(name);
  if (!w) qFatal("no widget '%s' in %s", name, qPrintable(parent.objectName()));
  return w;
}

// Types into a field the way a user does: select all, delete, then type.
void typeInto(QLineEdit* edit, const QString& text);

// Points XDG_CONFIG_HOME into a fresh temporary directory so QSettings (recent files) never
// touches the user's configuration. Call before QApplication exists.
void isolateSettings();

}  // namespace evograsp::ui::test
