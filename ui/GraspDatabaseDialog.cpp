#include "ui/GraspDatabaseDialog.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <map>

namespace evograsp::ui {

namespace {

const QStringList kColumns = {"ε",    "ν",       "force closure", "physics",
                              "hand", "planner", "seed",          "rank"};

QTableWidgetItem* cell(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

}  // namespace

GraspDatabaseDialog::GraspDatabaseDialog(const QString& file,
                                         std::vector<store::StoredGrasp> grasps, QWidget* parent)
    : QDialog(parent), grasps_(std::move(grasps)) {
  setObjectName("graspDatabaseDialog");
  setWindowTitle(tr("Grasp database — %1").arg(file));
  objects_ = new QListWidget(this);
  objects_->setObjectName("objectList");
  table_ = new QTableWidget(0, kColumns.size(), this);
  table_->setObjectName("graspTable");
  table_->setHorizontalHeaderLabels(kColumns);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setStretchLastSection(true);
  // Objects in the order of their best grasp (the database gives grasps best ε first).
  std::map<std::string, int> counts;
  for (const store::StoredGrasp& g : grasps_)
    if (counts[g.object.path]++ == 0) object_keys_.push_back(g.object.path);
  for (const std::string& key : object_keys_) {
    const auto it =
        std::find_if(grasps_.begin(), grasps_.end(),
                     [&key](const store::StoredGrasp& g) { return g.object.path == key; });
    objects_->addItem(
        tr("%1 (%2 grasps)").arg(QString::fromStdString(it->object.name)).arg(counts[key]));
  }
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(objects_, 1);
  layout->addWidget(table_, 3);
  if (grasps_.empty()) objects_->addItem(tr("(no grasps in this database)"));
  connect(objects_, &QListWidget::currentRowChanged, this, &GraspDatabaseDialog::showObject);
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] {
    const auto rows = table_->selectionModel()->selectedRows();
    if (rows.size() == 1 && static_cast<std::size_t>(rows[0].row()) < shown_.size())
      emit graspChosen(*shown_[static_cast<std::size_t>(rows[0].row())]);
  });
  resize(900, 420);
}

void GraspDatabaseDialog::showObject(int row) {
  shown_.clear();
  table_->setRowCount(0);
  if (row < 0 || static_cast<std::size_t>(row) >= object_keys_.size()) return;
  for (const store::StoredGrasp& g : grasps_)
    if (g.object.path == object_keys_[static_cast<std::size_t>(row)]) shown_.push_back(&g);
  table_->setRowCount(static_cast<int>(shown_.size()));
  for (int r = 0; r < table_->rowCount(); ++r) {
    const store::StoredGrasp& g = *shown_[static_cast<std::size_t>(r)];
    const QString physics = !g.grasp.physics_held   ? tr("—")
                            : *g.grasp.physics_held ? tr("held")
                                                    : tr("slipped");
    const QString values[] = {QString::number(g.grasp.epsilon, 'g', 4),
                              QString::number(g.grasp.volume, 'g', 4),
                              g.grasp.force_closure ? tr("yes") : tr("no"),
                              physics,
                              QString::fromStdString(g.hand.name),
                              QString::fromStdString(g.planner),
                              QString::number(g.seed),
                              QString::number(g.grasp.rank)};
    for (int c = 0; c < kColumns.size(); ++c) table_->setItem(r, c, cell(values[c]));
  }
}

}  // namespace evograsp::ui
