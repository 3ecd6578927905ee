#include "app/interruption.hpp"

#include <csignal>

namespace mmale {
namespace {

volatile std::sig_atomic_t received = 0;
struct sigaction previous_int {}, previous_term {};

extern "C" void on_signal(int signal) { received = signal; }

}  // namespace

InterruptionGuard::InterruptionGuard() {
  received = 0;
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;  // a second signal: the default action, at once
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

InterruptionGuard::~InterruptionGuard() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

int interruption_signal() { return received; }

const char* signal_name(int signal) { return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : "a signal"; }

}  // namespace mmale
