#include "inject/fuzz_summary.h"

#include <fstream>
#include <utility>

namespace wbc::inject {

const char* FuzzKindName(FuzzKind kind) {
  switch (kind) {
    case FuzzKind::kRandom: return "random";
    case FuzzKind::kGarbage: return "garbage";
    case FuzzKind::kMutate: return "mutate";
    case FuzzKind::kSpoof: return "spoof";
    case FuzzKind::kReplay: return "replay";
  }
  return "unknown";
}

FuzzSummary::FuzzSummary(std::vector<std::string> channels)
    : channels_(std::move(channels)),
      sent_(channels_.size() * kNumFuzzKinds, 0),
      heard_(channels_.size(), 0) {}

int64_t FuzzSummary::sent(FuzzKind kind) const {
  int64_t n = 0;
  for (std::size_t c = 0; c < channels_.size(); ++c) n += sent(static_cast<int>(c), kind);
  return n;
}

int64_t FuzzSummary::sent() const {
  int64_t n = 0;
  for (int64_t s : sent_) n += s;
  return n;
}

void FuzzSummary::Print(std::ostream& out, long peak_rss_kb) const {
  int64_t heard = 0;
  for (int64_t h : heard_) heard += h;
  out << "wbc-busfuzz: sent=" << sent();
  for (int k = 0; k < kNumFuzzKinds; ++k)
    out << ' ' << FuzzKindName(static_cast<FuzzKind>(k)) << '=' << sent(static_cast<FuzzKind>(k));
  out << " heard=" << heard << " echoes=" << echoes_ << " peak_rss_kb=" << peak_rss_kb << '\n';
  for (std::size_t c = 0; c < channels_.size(); ++c) {
    out << "wbc-busfuzz:   " << channels_[c] << ':';
    for (int k = 0; k < kNumFuzzKinds; ++k)
      out << ' ' << FuzzKindName(static_cast<FuzzKind>(k)) << '='
          << sent(static_cast<int>(c), static_cast<FuzzKind>(k));
    out << " heard=" << heard_[c] << '\n';
  }
}

long PeakRssKb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmHWM:") {
      long kb = -1;
      status >> kb;
      return kb;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

}  // namespace wbc::inject
