#pragma once
// The definitions of output/interrupt.hpp (core/config.hpp): included by the header in the header-only
// form, compiled once in src/case_file_output.cpp otherwise.

#include "storesep/io/output/interrupt.hpp"

namespace storesep::io::output {
namespace detail {
STORESEP_DECL void on_interrupt_signal(int sig) { interrupt_signal = sig; }

}  // namespace detail
STORESEP_DECL int interrupt_requested() { return detail::interrupt_signal; }

STORESEP_DECL interrupt_guard::interrupt_guard() {
  detail::interrupt_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = &detail::on_interrupt_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART | SA_RESETHAND;
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

STORESEP_DECL interrupt_guard::~interrupt_guard() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

}  // namespace storesep::io::output
