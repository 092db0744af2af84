#include "fais/core/stop_signal.hpp"

#include <pthread.h>
#include <signal.h>

#include <thread>

namespace fais {

struct StopSignal::Impl {
  sigset_t set{};
  std::thread waiter;
};

namespace {
// The waiter thread exits when it receives this (sent by the destructor).
constexpr int kQuitSignal = SIGUSR2;
}  // namespace

StopSignal::StopSignal(std::function<void(int)> on_stop) : impl_(std::make_unique<Impl>()) {
  sigemptyset(&impl_->set);
  sigaddset(&impl_->set, SIGINT);
  sigaddset(&impl_->set, SIGTERM);
  sigaddset(&impl_->set, SIGHUP);
  sigaddset(&impl_->set, kQuitSignal);
  pthread_sigmask(SIG_BLOCK, &impl_->set, nullptr);
  impl_->waiter = std::thread([set = impl_->set, on_stop = std::move(on_stop)] {
    for (;;) {
      int signal = 0;
      if (sigwait(&set, &signal) != 0) continue;
      if (signal == kQuitSignal) return;
      on_stop(signal);
    }
  });
}

StopSignal::~StopSignal() {
  pthread_kill(impl_->waiter.native_handle(), kQuitSignal);
  impl_->waiter.join();
}

}  // namespace fais
