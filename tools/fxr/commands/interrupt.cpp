#include "commands/interrupt.hpp"

#include <csignal>

namespace fxr::tools {
namespace {

volatile std::sig_atomic_t g_signal = 0;

struct sigaction g_previous_int {};
struct sigaction g_previous_term {};

extern "C" void note_signal(int signal_number) { g_signal = signal_number; }

}  // namespace

InterruptGuard::InterruptGuard() {
  g_signal = 0;
  struct sigaction action {};
  action.sa_handler = note_signal;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: the second signal has the default action (the process ends); SA_RESTART:
  // the write in flight completes.
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  // A signal the caller ignores (nohup, a background job of a script) stays ignored.
  sigaction(SIGINT, nullptr, &g_previous_int);
  sigaction(SIGTERM, nullptr, &g_previous_term);
  if (g_previous_int.sa_handler != SIG_IGN) {
    sigaction(SIGINT, &action, nullptr);
  }
  if (g_previous_term.sa_handler != SIG_IGN) {
    sigaction(SIGTERM, &action, nullptr);
  }
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
}

int InterruptGuard::signal_received() { return g_signal; }

const char* InterruptGuard::signal_name(int signal_number) {
  return signal_number == SIGINT ? "SIGINT" : signal_number == SIGTERM ? "SIGTERM" : "a signal";
}

}  // namespace fxr::tools
