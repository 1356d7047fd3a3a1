// The planner dialog's contact-mode choice: the plan runs on the chosen contacts, whatever the
// loaded problem's mode, and a mode the hand cannot have is refused with the reason.
#include <QApplication>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QSignalSpy>
#include <QtTest>
#include <memory>

#include "TestSupport.h"
#include "core/evaluation/PreGraspEvaluator.h"
#include "core/io/HandLoader.h"
#include "core/io/ObjectLoader.h"
#include "ui/PlannerDialog.h"

using namespace evograsp;
using namespace evograsp::ui;

class PlannerDialogContactsTest : public QObject {
  Q_OBJECT

 private slots:
  void plansOnTheChosenContacts() {
    const std::filesystem::path r = EVOGRASP_TEST_RESOURCES;
    const auto problem = std::make_shared<const GraspProblem>(
        io::loadHand(r / "hands/barrett/barrett.xml"), io::loadObject(r / "objects/box.xml"));
    QCOMPARE(problem->contactMode(), ContactMode::Preset);
    PlannerDialog dialog;
    dialog.setProblem(problem);
    auto* contacts = test::namedChild<QComboBox>(dialog, "contacts");
    contacts->setCurrentIndex(contacts->findData("live"));
    test::typeInto(test::namedChild<QLineEdit>(dialog, "population"), "20");
    test::typeInto(test::namedChild<QLineEdit>(dialog, "generations"), "4");
    test::typeInto(test::namedChild<QLineEdit>(dialog, "seed"), "3");
    auto* planner = test::namedChild<QComboBox>(dialog, "plannerType");
    planner->setCurrentIndex(planner->findData("ga"));
    QVERIFY(dialog.settings().contacts == ContactMode::Live);

    QSignalSpy finished(&dialog, &PlannerDialog::planFinished);
    QVERIFY(dialog.start());
    QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 200000);
    const PlanResult& result = *dialog.result();
    QVERIFY(!result.best.empty());

    // The reported energy is the live one of that state, not the preset one.
    const auto live = withContactMode(*problem, ContactMode::Live);
    EvaluationScratch live_scratch(*live), preset_scratch(*problem);
    const double* state = result.best[0].state.data();
    const Evaluation e = evaluateState(*live, state, live_scratch);
    QVERIFY(e.legal);
    QCOMPARE(result.best[0].energy, e.energy);
    QVERIFY(evaluateState(*problem, state, preset_scratch).energy != e.energy);
  }
};

int main(int argc, char** argv) {
  test::isolateSettings();
  QApplication app(argc, argv);
  PlannerDialogContactsTest t;
  return QTest::qExec(&t, argc, argv);
}

#include "PlannerDialogContacts_test.moc"
