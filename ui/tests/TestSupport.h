#pragma once

#include <QImage>
#include <QString>
#include <functional>

namespace evograsp::ui::test {

// How many distinct colours an image holds (capped at `cap`); a blank or black frame has one.
int distinctColours(const QImage& image, int cap = 1000);

// A screenshot of the scene: readable, of a sensible size, and more than a flat background.
bool looksRendered(const QImage& image, QString* why = nullptr);

// Arms a timer that waits for the next application-modal QMessageBox, stores its text and
// closes it. `text` must outlive the wait; `seen` turns true once it was closed.
void closeNextMessageBox(QString& text, bool& seen, int timeout_ms = 20000);

// Points XDG_CONFIG_HOME into a fresh temporary directory so QSettings (recent files) never
// touches the user's configuration. Call before QApplication exists.
void isolateSettings();

}  // namespace evograsp::ui::test
