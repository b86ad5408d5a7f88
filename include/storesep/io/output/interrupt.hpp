#pragma once
/// @file
/// SIGINT and SIGTERM as a request to stop: while an `interrupt_guard` lives, the first such
/// signal only sets a flag (async-signal-safe: a `volatile std::sig_atomic_t`), which the case
/// runner checks once per accepted step, so the run ends cleanly at the next step and its
/// files are written complete and marked "interrupted". The handler resets itself to the
/// default action (SA_RESETHAND): a second signal ends the program at once, as it would have
/// without the guard (the runner's staging directory is then left behind, the output directory
/// untouched). Interrupted system calls restart (SA_RESTART). POSIX only.

#include <csignal>

#include <signal.h>

namespace storesep::io::output {

namespace detail {
inline volatile std::sig_atomic_t interrupt_signal = 0;
inline void on_interrupt_signal(int sig) { interrupt_signal = sig; }
}  // namespace detail

/// The signal that asked the run to stop (SIGINT or SIGTERM), 0 when none.
inline int interrupt_requested() { return detail::interrupt_signal; }

/// Installs the handlers for its lifetime (and clears the flag); restores the previous ones.
class interrupt_guard {
 public:
  interrupt_guard() {
    detail::interrupt_signal = 0;
    struct sigaction sa {};
    sa.sa_handler = &detail::on_interrupt_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART | SA_RESETHAND;
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~interrupt_guard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  interrupt_guard(const interrupt_guard&) = delete;
  interrupt_guard& operator=(const interrupt_guard&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace storesep::io::output
