#include "inject/busfuzz_options.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

#include "model/command_line.h"

namespace wbc::inject {
namespace {

using model::UsageError;

uint64_t ParseSeed(const std::string& text) {
  char* end = nullptr;
  errno = 0;
  const unsigned long long seed = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || errno != 0 || end != text.c_str() + text.size())
    throw UsageError("--seed: expected an integer >= 0, got '" + text + "'");
  return seed;
}

// "random,spoof" or "all" into kinds; --log given or not.
std::vector<FuzzKind> ParseModes(const std::string& text, bool have_log) {
  std::vector<FuzzKind> kinds;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string mode = text.substr(start, comma - start);
    if (mode == "random") {
      kinds.insert(kinds.end(), {FuzzKind::kRandom, FuzzKind::kGarbage});
    } else if (mode == "mutate") {
      kinds.push_back(FuzzKind::kMutate);
    } else if (mode == "spoof") {
      kinds.push_back(FuzzKind::kSpoof);
    } else if (mode == "replay") {
      if (!have_log) throw UsageError("--mode replay: needs --log RUN.lcmlog");
      kinds.push_back(FuzzKind::kReplay);
    } else if (mode == "all") {
      kinds.insert(kinds.end(), {FuzzKind::kRandom, FuzzKind::kGarbage, FuzzKind::kMutate,
                                 FuzzKind::kSpoof});
      if (have_log) kinds.push_back(FuzzKind::kReplay);
    } else {
      throw UsageError("--mode: unknown mode '" + mode +
                       "' (random, mutate, spoof, replay, all, or a comma-separated list)");
    }
    start = comma + 1;
  }
  return kinds;
}

}  // namespace

BusfuzzOptions ParseBusfuzzOptions(const std::vector<std::string>& args) {
  BusfuzzOptions o;
  std::string modes = "all";
  for (model::ArgumentCursor a(args); a.Next();) {
    if (a.name() == "--help" || a.name() == "-h") {
      a.NoValue();
      o.help = true;
    } else if (a.name() == "--lcm-url") {
      o.lcm_url = a.Value();
    } else if (a.name() == "--channel-prefix") {
      o.prefix = a.Value();
    } else if (a.name() == "--seed") {
      o.seed = ParseSeed(a.Value());
    } else if (a.name() == "--rate") {
      o.rate_hz = a.Number(0.0, false);
    } else if (a.name() == "--duration") {
      o.duration_s = a.Number(0.0, true);
    } else if (a.name() == "--mode") {
      modes = a.Value();
    } else if (a.name() == "--log") {
      o.log = a.Value();
      if (o.log.empty()) throw UsageError("--log: expects a file");
    } else {
      a.Unknown();
    }
  }
  o.kinds = ParseModes(modes, !o.log.empty());
  return o;
}

std::string BusfuzzUsage() {
  return R"(usage: wbc-busfuzz [--lcm-url URL] [--channel-prefix P] [--seed N] [--rate HZ]
                   [--duration S] [--mode MODES] [--log RUN.lcmlog]

Sends hostile messages on every wbc channel (PREFIX STATE, COMMAND, STATUS,
REFERENCE, STATE_ACK, ESTOP, SUPERVISOR, BRIDGE, PLAN), each of its type,
while listening to the real ones, to check that wbcd, wbc-sim, wbc-hwbridge
and wbc-scenario refuse what they must and stay up. Modes:
  random   well-typed messages with random values (NaN, inf, huge,
           invented and real names, out-of-range enums), and garbage:
           random bytes, truncated, bit-flipped or overlong encodings,
           another type's encoding, negative counts
  mutate   the latest real message of a channel, grossly changed: scaled
           wrenches and torques, shifted joints, utime leaps, seq bumps,
           another session or sender id
  spoof    the latest real message with its session or sender id, the
           next seq and utime, and values altered slightly
  replay   the messages of an lcm-logger file (--log), re-sent with their
           seq, utime and values altered (needs --log)
  all      every mode above (replay only with --log); the default
MODES is one of them or a comma-separated list. No well-typed e-stop sent
is a STOP. Keeps only the latest real message of each channel and reads
the log one event at a time: memory stays bounded. The same --seed and the
same messages heard give the same messages sent. At the end (--duration,
SIGINT, SIGTERM) prints the messages sent per channel and kind.

options:
  --lcm-url URL       LCM provider (default udpm://239.255.76.67:7667?ttl=0)
  --channel-prefix P  channel prefix (default WBC_)
  --seed N            the random generator's seed, an integer >= 0 (default 1)
  --rate HZ           messages per second, all channels together (default 200)
  --duration S        seconds of wall time, 0: until SIGINT or SIGTERM
                      (default 10)
  --mode MODES        (default all)
  --log FILE          the recording the replay mode re-sends
  --help              this text

Exit status: 0 done, 1 LCM could not be opened, 2 bad usage or an unreadable log.
)";
}

}  // namespace wbc::inject
