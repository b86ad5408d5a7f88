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

#include "storesep/core/config.hpp"

namespace storesep::io::output {

namespace detail {
inline volatile std::sig_atomic_t interrupt_signal = 0;
STORESEP_DECL void on_interrupt_signal(int sig);
}  // namespace detail

/// The signal that asked the run to stop (SIGINT or SIGTERM), 0 when none.
STORESEP_DECL int interrupt_requested();

/// Installs the handlers for its lifetime (and clears the flag); restores the previous ones.
class interrupt_guard {
 public:
  interrupt_guard();
  ~interrupt_guard();
  interrupt_guard(const interrupt_guard&) = delete;
  interrupt_guard& operator=(const interrupt_guard&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace storesep::io::output

#if defined(STORESEP_HEADER_ONLY)
#  include "storesep/io/output/impl/interrupt.ipp"
#endif
