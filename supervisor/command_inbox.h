#pragma once
// The receiving end of <prefix>COMMAND, without the network: decodes a raw
// LCM payload, checks it (with a key: that its tag verifies; CheckCommand;
// that it answers one of the last states published: no command moves the
// robot before a state went out and an answer to it came back; with a key:
// that it is not a replay; and that it comes from the one sender that owns
// the stream: the first accepted, until its commands expire) and hands
// accepted commands to the CommandSupervisor. A rejected payload changes
// nothing that is applied.
//
// The replay rule (with a key), in bounded memory whatever arrives: the
// inbox remembers the last accepted seq of the owner and of the owner
// before it, and refuses a command of either whose seq is not above it.
// Any other sender's commands are refused while the owner's are fresh
// (foreign), and once they expired a command must still answer one of the
// last max_state_age + 1 states: so a recorded command of a sender that is
// neither can be replayed only within that window (about one command
// expiry) after the state it answered was published, never later, and
// only while no fresh owner drives. Without a key seq is not checked (any
// local process can forge a fresh one).

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "supervisor/message_auth.h"
#include "supervisor/command_supervisor.h"
#include "wbc/joint_command_t.hpp"

namespace wbc::supervisor {

class CommandInbox {
 public:
  // joint_names: the bus order; both arguments must outlive the inbox. A
  // command's state_seq must name one of the last max_state_age + 1 states
  // published (SetLastPublished), max_state_age >= 0. authenticator: the
  // key's (outlives the inbox), or nullptr: no key, tags are ignored.
  CommandInbox(const std::vector<std::string>& joint_names,
               CommandSupervisor* supervisor, int64_t max_state_age,
               const MessageAuthenticator* authenticator = nullptr);

  // The seq of the state just published (non-decreasing).
  void SetLastPublished(int64_t state_seq) { last_published_ = state_seq; }

  // Context of the payloads handled next: the sim time (us) and the measured
  // joint positions q (n x 1, rad), which must stay valid until the next call.
  void SetNow(int64_t now_us, const double* q) {
    now_us_ = now_us;
    q_ = q;
  }
  // Lockstep: answered() becomes true when a decodable command with
  // state_seq == state_seq arrives (accepted or not: the sender answered),
  // with a key only when its tag verifies (a forged answer does not make
  // the robot step on).
  void ExpectAnswerTo(int64_t state_seq) {
    expected_state_seq_ = state_seq;
    answered_ = false;
  }
  bool answered() const { return answered_; }

  struct Result {
    bool accepted = false;
    // The rejection reason when this problem was not seen before (report it
    // once), else nullptr. Points into the inbox; valid until destroyed.
    const std::string* new_problem = nullptr;
  };
  // The distinct rejection texts kept and reported; beyond, rejections are
  // counted (rejected(), unreported()) but not reported.
  static constexpr std::size_t kMaxReported = 64;
  // Handles one payload of `size` bytes. Allocates only for a problem not
  // seen before. Throws nothing but std::bad_alloc.
  Result HandlePayload(const void* data, int size);

  int64_t received() const { return received_; }
  int64_t rejected() const { return rejected_; }
  // Rejections whose text was new after kMaxReported texts were kept.
  int64_t unreported() const { return unreported_; }
  // Rejected as coming from a sender other than the owner.
  int64_t foreign() const { return foreign_; }
  // With a key: rejected without a tag or with a tag that does not verify,
  // and rejected for their seq alone (a replay: see the rule above).
  int64_t unauthenticated() const { return unauthenticated_; }
  int64_t replayed() const { return replayed_; }
  // The last decoded command (valid or not).
  const wbc::joint_command_t& last_command() const { return cmd_; }

 private:
  // A sender whose commands were accepted, with the seq of its last one.
  struct Sender {
    bool known = false;
    int64_t id = 0;
    int64_t last_seq = 0;
    // cmd is from this sender and its seq not above the last accepted.
    bool Replays(const wbc::joint_command_t& cmd) const {
      return known && cmd.sender == id && cmd.seq <= last_seq;
    }
  };

  // Decodes the payload into cmd_ and returns why it is rejected (counting
  // it as unauthenticated, replayed or foreign), or an empty string.
  std::string Problem(const void* data, int size);

  const std::vector<std::string>& joint_names_;
  CommandSupervisor* supervisor_;
  wbc::joint_command_t cmd_;
  std::set<std::string> reported_;  // at most kMaxReported
  int64_t unreported_ = 0;
  int64_t now_us_ = 0;
  const double* q_ = nullptr;
  int64_t expected_state_seq_ = -1;
  int64_t max_state_age_;
  int64_t last_published_ = -1;  // none yet
  const MessageAuthenticator* authenticator_;
  Sender owner_, previous_owner_;  // previous_owner_: the owner before owner_ took over
  int64_t owner_last_us_ = 0;   // when the owner's last command was accepted
  int64_t foreign_ = 0;
  int64_t unauthenticated_ = 0;
  int64_t replayed_ = 0;
  bool answered_ = false;
  int64_t received_ = 0;
  int64_t rejected_ = 0;
};

}  // namespace wbc::supervisor
