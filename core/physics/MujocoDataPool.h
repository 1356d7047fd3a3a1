#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "core/io/MujocoCompile.h"

namespace evograsp {

// mjData of one model kept for reuse across tests: making one allocates its whole arena and
// faults every page of it in, which took a fifth of a short test's time. A lease resets the data
// (mj_resetData) and gives it back on destruction. Safe to use from many threads.
class MujocoDataPool {
 public:
  using Lease = std::unique_ptr<mjData, std::function<void(mjData*)>>;

  MujocoDataPool() = default;
  ~MujocoDataPool();
  MujocoDataPool(const MujocoDataPool&) = delete;
  MujocoDataPool& operator=(const MujocoDataPool&) = delete;

  // Data of `m` in its reset state; the pool must outlive the lease.
  Lease acquire(const mjModel& m);

 private:
  std::mutex mutex_;
  std::vector<mjData*> free_;
};

// What the next step depends on: MuJoCo's state and the solver's warm start. Saved after the
// squeeze and restored before each push instead of copying the whole mjData, whose arena is
// megabytes while this is a few hundred numbers. A step from a restored state is the step from
// the saved one: mj_step computes everything else from these.
class MujocoState {
 public:
  void save(const mjModel& m, const mjData& d);
  // Also clears the applied forces, which the saved state never has.
  void restore(const mjModel& m, mjData& d) const;
  const mjWarningStat* warnings() const { return warning_; }

 private:
  std::vector<mjtNum> qpos_, qvel_, act_, ctrl_, warmstart_, mocap_pos_, mocap_quat_;
  mjtNum time_ = 0;
  mjWarningStat warning_[mjNWARNING] = {};
};

}  // namespace evograsp
