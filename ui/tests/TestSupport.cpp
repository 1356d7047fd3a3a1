#include "TestSupport.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QSet>
#include <QTest>
#include <QTimer>
#include <QUuid>
#include <memory>

namespace evograsp::ui::test {

void typeInto(QLineEdit* edit, const QString& text) {
  edit->selectAll();
  QTest::keyClick(edit, Qt::Key_Backspace);
  QTest::keyClicks(edit, text);
}

int distinctColours(const QImage& image, int cap) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) {
      colours.insert(image.pixel(x, y) & 0xffffffu);
      if (colours.size() >= cap) return cap;
    }
  return colours.size();
}

bool looksRendered(const QImage& image, QString* why) {
  const auto fail = [&](const QString& reason) {
    if (why) *why = reason;
    return false;
  };
  if (image.isNull()) return fail("no image");
  if (image.width() < 200 || image.height() < 200)
    return fail(QString("only %1 x %2 pixels").arg(image.width()).arg(image.height()));
  // Shaded hand, object and arrows give hundreds of colours; a black or flat frame gives 1–2.
  const int colours = distinctColours(image);
  if (colours < 50) return fail(QString("only %1 distinct colours").arg(colours));
  // The background must not fill the whole frame: count pixels unlike the corner.
  const QRgb corner = image.pixel(image.width() - 1, image.height() - 1);
  long different = 0;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2)
      if ((image.pixel(x, y) & 0xffffffu) != (corner & 0xffffffu)) ++different;
  if (different < 500)
    return fail(QString("only %1 pixels differ from the background").arg(different));
  return true;
}

void closeNextMessageBox(QString& text, bool& seen, int timeout_ms) {
  auto clock = std::make_shared<QElapsedTimer>();
  clock->start();
  auto* timer = new QTimer(qApp);
  timer->setInterval(20);
  QObject::connect(timer, &QTimer::timeout, timer, [timer, clock, &text, &seen, timeout_ms] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      text = box->text();
      seen = true;
      box->close();
      timer->deleteLater();
    } else if (clock->elapsed() > timeout_ms) {
      timer->deleteLater();
    }
  });
  timer->start();
}

void isolateSettings() {
  const QString dir = QDir::temp().filePath("evograsp-ui-test-" +
                                            QUuid::createUuid().toString(QUuid::WithoutBraces));
  QDir().mkpath(dir);
  qputenv("XDG_CONFIG_HOME", dir.toUtf8());
}

}  // namespace evograsp::ui::test
