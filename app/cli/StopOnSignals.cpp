#include "app/cli/StopOnSignals.h"

#include <pthread.h>
#include <unistd.h>

#include <ctime>
#include <iostream>

namespace evograsp::cli {

StopOnSignals::StopOnSignals(StopToken& stop) : stop_(stop) {
  sigemptyset(&signals_);
  for (const int signal : {SIGINT, SIGTERM}) {
    // A signal the parent ignores (nohup, a shell's background job) stays ignored: a blocked
    // signal would be queued for sigtimedwait instead of discarded.
    struct sigaction current {};
    sigaction(signal, nullptr, &current);
    if (current.sa_handler != SIG_IGN) sigaddset(&signals_, signal);
  }
  pthread_sigmask(SIG_BLOCK, &signals_, &previous_);
  watcher_ = std::thread([this] { watch(); });
}

StopOnSignals::~StopOnSignals() {
  done_ = true;
  watcher_.join();
  pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

void StopOnSignals::watch() {
  const timespec poll{0, 100'000'000};  // how soon the destructor's join returns
  while (!done_) {
    const int signal = sigtimedwait(&signals_, nullptr, &poll);
    if (signal < 0) continue;  // timeout or EINTR
    if (signalled_.exchange(true)) {
      // The second one: the default action, which ends the process (runs.jsonl keeps the rows).
      std::signal(signal, SIG_DFL);
      pthread_sigmask(SIG_UNBLOCK, &signals_, nullptr);
      raise(signal);
      continue;
    }
    std::cerr << "compare: stopping: no new runs, the running ones asked to stop; the finished "
                 "ones are written (signal again to quit at once)\n";
    stop_.requestStop();
  }
}

}  // namespace evograsp::cli
