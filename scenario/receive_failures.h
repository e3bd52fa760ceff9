#pragma once
// The runner's judgement of failed LCM receives (lcm::LCM::handleTimeout
// returning -1), without the network. handleTimeout fails when its select()
// does (EINTR: a signal, e.g. the SIGTERM that stops the run, which
// "stopped by a signal" reports, not this) or when the provider's handle
// fails; a flood of messages makes neither fail (the kernel drops what the
// socket's buffer cannot hold). One failure aborts no run: only
// kMaxInARow failures in a row, with no successful receive between them,
// do (a socket that stays broken).

namespace wbc::scenario {

class ReceiveFailures {
 public:
  static constexpr int kMaxInARow = 100;

  // rc: handleTimeout's result. Returns true when the run must abort.
  bool Failed(int rc) {
    if (rc >= 0) {
      in_a_row_ = 0;
      return false;
    }
    ++total_;
    return ++in_a_row_ >= kMaxInARow;
  }
  int in_a_row() const { return in_a_row_; }
  long total() const { return total_; }

 private:
  int in_a_row_ = 0;
  long total_ = 0;
};

}  // namespace wbc::scenario
