#include "ui/ModelChooser.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

namespace evograsp::ui {

ModelChooser::ModelChooser(Kind kind, const QStringList& builtins, QWidget* parent)
    : QDialog(parent), kind_(kind), list_(new QListWidget) {
  setObjectName(kind == Kind::Hand ? "handChooser" : "objectChooser");
  setWindowTitle(kind == Kind::Hand ? tr("Open hand") : tr("Open object"));
  list_->setObjectName("builtinList");
  list_->addItems(builtins);
  if (!builtins.isEmpty()) list_->setCurrentRow(0);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel);
  QPushButton* from_file = buttons->addButton(tr("From file…"), QDialogButtonBox::ActionRole);
  from_file->setObjectName("fromFileButton");
  connect(from_file, &QPushButton::clicked, this, &ModelChooser::chooseFile);
  connect(buttons, &QDialogButtonBox::accepted, this, [this] {
    if (QListWidgetItem* item = list_->currentItem()) {
      choice_ = item->text();
      accept();
    }
  });
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(list_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
    choice_ = item->text();
    accept();
  });
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Built-in:")));
  layout->addWidget(list_);
  layout->addWidget(buttons);
}

QString ModelChooser::fileFilter(Kind kind) {
  if (kind == Kind::Hand) return tr("GraspIt! robot XML (*.xml);;All files (*)");
  return tr(
      "All supported (*.xml *.obj *.stl *.ply *.off *.gltf *.glb *.iv *.wrl *.dae);;"
      "GraspIt! body XML (*.xml);;Meshes (*.obj *.stl *.ply *.off *.gltf *.glb *.dae);;"
      "Inventor / VRML (*.iv *.wrl);;All files (*)");
}

void ModelChooser::chooseFile() {
  const QString file = QFileDialog::getOpenFileName(
      this, kind_ == Kind::Hand ? tr("Open hand file") : tr("Open object file"), QString(),
      fileFilter(kind_));
  if (file.isEmpty()) return;
  choice_ = file;
  accept();
}

}  // namespace evograsp::ui
