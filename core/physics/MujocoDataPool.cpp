#include "core/physics/MujocoDataPool.h"

#include <algorithm>

#include "core/Errors.h"

namespace evograsp {

MujocoDataPool::~MujocoDataPool() {
  for (mjData* d : free_) mj_deleteData(d);
}

MujocoDataPool::Lease MujocoDataPool::acquire(const mjModel& m) {
  mjData* d = nullptr;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!free_.empty()) {
      d = free_.back();
      free_.pop_back();
    }
  }
  if (d)
    mj_resetData(&m, d);
  else
    d = mj_makeData(&m);
  if (!d) throw Error("physics: MuJoCo could not allocate its data");
  return Lease(d, [this](mjData* back) {
    const std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(back);
  });
}

namespace {

void copyOut(const mjtNum* from, int n, std::vector<mjtNum>& to) {
  to.assign(from, from + n);
}

void copyIn(const std::vector<mjtNum>& from, mjtNum* to) {
  std::copy(from.begin(), from.end(), to);
}

}  // namespace

void MujocoState::save(const mjModel& m, const mjData& d) {
  copyOut(d.qpos, m.nq, qpos_);
  copyOut(d.qvel, m.nv, qvel_);
  copyOut(d.act, m.na, act_);
  copyOut(d.ctrl, m.nu, ctrl_);
  copyOut(d.qacc_warmstart, m.nv, warmstart_);
  copyOut(d.mocap_pos, 3 * m.nmocap, mocap_pos_);
  copyOut(d.mocap_quat, 4 * m.nmocap, mocap_quat_);
  time_ = d.time;
  std::copy(d.warning, d.warning + mjNWARNING, warning_);
}

void MujocoState::restore(const mjModel& m, mjData& d) const {
  copyIn(qpos_, d.qpos);
  copyIn(qvel_, d.qvel);
  copyIn(act_, d.act);
  copyIn(ctrl_, d.ctrl);
  copyIn(warmstart_, d.qacc_warmstart);
  copyIn(mocap_pos_, d.mocap_pos);
  copyIn(mocap_quat_, d.mocap_quat);
  std::fill(d.xfrc_applied, d.xfrc_applied + 6 * m.nbody, 0.0);
  std::fill(d.qfrc_applied, d.qfrc_applied + m.nv, 0.0);
  d.time = time_;
  std::copy(warning_, warning_ + mjNWARNING, d.warning);
}

}  // namespace evograsp
