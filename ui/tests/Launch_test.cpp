// evograsp as scripts use it: a planned screenshot, and errors on stderr with a non-zero exit.
#include <QApplication>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include "TestSupport.h"

using namespace evograsp::ui;

class LaunchTest : public QObject {
  Q_OBJECT

 private:
  struct Run {
    int exit_code = -1;
    QString err;
  };
  static Run launch(const QStringList& args) {
    QProcess p;
    p.start(EVOGRASP_GUI_EXE, args);
    Run r;
    if (!p.waitForFinished(240000)) {
      p.kill();
      p.waitForFinished();
      r.err = "timed out";
      return r;
    }
    r.exit_code = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.err = QString::fromLocal8Bit(p.readAllStandardError());
    return r;
  }

 private slots:
  void plansAndSavesAScreenshot() {
    QTemporaryDir dir;
    const QString png = dir.filePath("X.png");
    const Run r = launch({"--hand", "barrett", "--object", "glass", "--plan", "--generations", "5",
                          "--screenshot", png, "--quit"});
    QVERIFY2(r.exit_code == 0, qPrintable(r.err));
    QVERIFY2(r.err.contains("after 5 generations"), qPrintable(r.err));
    QImage image(png);
    QString why;
    QVERIFY2(test::looksRendered(image, &why), qPrintable(why));
  }

  // The README's main job with a display: the window plans at once, without a click.
  void runMainPlansAtOnceWithADisplay() {
    QTemporaryDir dir;
    const QString png = dir.filePath("main.png");
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    QVERIFY2(env.contains("DISPLAY"), "the GUI test runner provides a display");
    env.insert("BUILD_DIR", QFileInfo(EVOGRASP_GUI_EXE).absoluteDir().absoluteFilePath(".."));
    p.setProcessEnvironment(env);
    p.start(QString(EVOGRASP_SOURCE_DIR) + "/scripts/run-main.sh",
            {"--generations", "20", "--screenshot", png, "--quit"});
    QVERIFY(p.waitForFinished(240000));
    const QString err = QString::fromLocal8Bit(p.readAllStandardError());
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, qPrintable(err));
    QVERIFY2(err.contains("generations"), qPrintable(err));
    const QImage image(png);
    QString why;
    QVERIFY2(test::looksRendered(image, &why), qPrintable(why));
    // Planning happened in the view: the elitists glow red, the final grasps are green ghosts.
    int red = 0, green = 0;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x) {
        const QColor c = image.pixelColor(x, y);
        red += c.red() > 150 && c.green() < 90 && c.blue() < 90;
        green += c.green() > c.red() + 40 && c.green() > c.blue() + 40;
      }
    QVERIFY2(red > 20 && green > 200,
             qPrintable(QString("red pixels %1, green pixels %2").arg(red).arg(green)));
  }

  void badHandFailsOnStderr() {
    const Run r = launch({"--hand", "no_such_hand", "--quit"});
    QVERIFY(r.exit_code != 0);
    QVERIFY2(r.err.contains("no such built-in hand"), qPrintable(r.err));
  }

  void badOptionFails() {
    const Run r = launch({"--generations", "zero", "--quit"});
    QCOMPARE(r.exit_code, 2);
    QVERIFY2(r.err.contains("--generations"), qPrintable(r.err));
  }
};

int main(int argc, char** argv) {
  test::isolateSettings();
  QApplication app(argc, argv);  // QImage and the test runner only; no window
  LaunchTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "Launch_test.moc"
