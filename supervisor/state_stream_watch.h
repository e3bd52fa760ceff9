#pragma once
// The robot side's view of its own state stream on the bus, without the
// network: which states of its session it did not publish (forgeries), and
// whether the state it just published was displaced by one.
//
// wbcd and the scenario runner judge states by their seq (daemon/state_gate.h:
// within a session seq must grow). A state forged with this side's session
// and a seq at or above the one it publishes next, arriving before it, can be
// taken in its place: the real state is then refused ("seq not above the
// last accepted") and never answered. Without a key states are not signed,
// so the robot side cannot stop that; but it can see it: the bus delivers its own
// publication back to it, after whatever was sent before it. A state of its
// session that is not its own publication, with seq >= the published one,
// heard before that publication's copy came back (or before it was
// published), was ahead of it on the bus: the published state is displaced,
// and waiting for its answer (lockstep) may be waiting for nothing.
//
// With a key (--key: every receiver takes only signed states) a state
// without a valid tag displaces nothing and is not counted: only a holder
// of the key could forge one that is taken.
//
// Bounded memory: the last published payload and a few counters.

#include <cstdint>
#include <vector>

#include "supervisor/message_auth.h"
#include "wbc/robot_state_t.hpp"

namespace wbc::supervisor {

class StateStreamWatch {
 public:
  // authenticator: the key's (outlives the watch), or nullptr.
  explicit StateStreamWatch(int64_t session, const MessageAuthenticator* authenticator = nullptr)
      : session_(session), authenticator_(authenticator) {}

  // The state just published: its seq and its encoded payload (kept, to
  // tell its copy on the bus from a forgery).
  void Published(int64_t seq, const std::vector<uint8_t>& payload);

  // One payload heard on the state channel. Returns false when it is not
  // one wbc.robot_state_t (ignored).
  bool HandlePayload(const void* data, int size);

  // A forgery of this session with seq >= the published state's was heard
  // ahead of it (see above).
  bool displaced() const { return displaced_; }
  // The published state was answered all the same (the forgery ahead of it
  // was refused by its receivers): the forgeries heard so far displace no
  // later state.
  void Answered() { has_ahead_ = false; }
  // States of this session heard that this side did not publish, with a
  // seq at or above the published one (below it, a state may be this
  // side's own coming back late: not counted).
  int64_t forged() const { return forged_; }
  // Published states that were displaced.
  int64_t displaced_states() const { return displaced_states_; }

 private:
  void Displace();

  int64_t session_;
  const MessageAuthenticator* authenticator_;
  std::vector<uint8_t> published_payload_;
  int64_t published_seq_ = 0;
  bool has_published_ = false;
  bool echo_seen_ = false;
  bool displaced_ = false;
  // The highest seq of a forgery heard after the last publication's copy
  // came back: it is ahead of the next publication.
  bool has_ahead_ = false;
  int64_t ahead_seq_ = 0;
  int64_t forged_ = 0;
  int64_t displaced_states_ = 0;
  wbc::robot_state_t state_{};  // decoding target
};

}  // namespace wbc::supervisor
