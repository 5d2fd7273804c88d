#include "apps/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>

namespace tonerdem::cli {

namespace {

// The one piece of global state: a signal handler can reach nothing else.
std::atomic<int> received{0};
std::atomic<const char*> first_message{""}, second_message{""};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");

void say(const char* text) {
  const ssize_t ignored = ::write(STDERR_FILENO, text, std::strlen(text));
  (void)ignored;
}

extern "C" void on_signal(int sig) {
  int none = 0;
  if (received.compare_exchange_strong(none, sig)) {
    say(first_message.load());
    return;
  }
  say(second_message.load());
  ::_exit(128 + sig);
}

}  // namespace

SignalStop::SignalStop(const char* on_first, const char* on_second) {
  received = 0;
  first_message = on_first;
  second_message = on_second;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &previous_int_);
  sigaction(SIGTERM, &sa, &previous_term_);
}

SignalStop::~SignalStop() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

int SignalStop::signal() const { return received.load(); }

}  // namespace tonerdem::cli
