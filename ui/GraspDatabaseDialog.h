#pragma once

#include <QDialog>
#include <vector>

#include "core/store/GraspRecord.h"

class QListWidget;
class QTableWidget;
class QLabel;

namespace evograsp::ui {

// File ▸ Open grasp database: the objects of a batch's database, each with its grasps (best ε
// first); choosing a grasp asks the window to show it.
class GraspDatabaseDialog final : public QDialog {
  Q_OBJECT

 public:
  // `grasps`: every grasp of the database, as GraspDatabase::grasps() gives them.
  GraspDatabaseDialog(const QString& file, std::vector<store::StoredGrasp> grasps,
                      QWidget* parent = nullptr);

  QListWidget* objectList() const { return objects_; }
  QTableWidget* graspTable() const { return table_; }
  // The grasps of the object now selected, in the table's order.
  const std::vector<const store::StoredGrasp*>& shown() const { return shown_; }

 signals:
  void graspChosen(const evograsp::store::StoredGrasp& grasp);

 private:
  void showObject(int row);

  std::vector<store::StoredGrasp> grasps_;
  std::vector<std::string> object_keys_;  // per list row: the object's path
  std::vector<const store::StoredGrasp*> shown_;
  QListWidget* objects_ = nullptr;
  QTableWidget* table_ = nullptr;
};

}  // namespace evograsp::ui
