// Every wbc LCM type's decoder on arbitrary bytes (lcmtypes/lcm_codec.h).
// Property: a message that decodes re-encodes, and its encoding decodes and
// re-encodes to the same bytes (decode may accept a non-canonical input;
// what it produces is canonical).

#include <cstdint>
#include <vector>

#include "lcmtypes/lcm_codec.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

template <class Msg>
void RoundTrip(const uint8_t* data, size_t size) {
  Msg m{};
  if (wbc::lcmtypes::DecodeMessage(data, static_cast<int>(size), &m) != wbc::lcmtypes::DecodeStatus::kOk) return;
  std::vector<uint8_t> once, twice;
  WBC_FUZZ_CHECK(wbc::lcmtypes::EncodeMessage(m, &once) > 0);
  Msg again{};
  WBC_FUZZ_CHECK(wbc::lcmtypes::DecodeMessage(once.data(), static_cast<int>(once.size()), &again) ==
                 wbc::lcmtypes::DecodeStatus::kOk);
  WBC_FUZZ_CHECK(wbc::lcmtypes::EncodeMessage(again, &twice) > 0);
  WBC_FUZZ_CHECK(once == twice);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  RoundTrip<wbc::robot_state_t>(data, size);
  RoundTrip<wbc::joint_command_t>(data, size);
  RoundTrip<wbc::task_reference_t>(data, size);
  RoundTrip<wbc::controller_status_t>(data, size);
  RoundTrip<wbc::state_ack_t>(data, size);
  RoundTrip<wbc::estop_t>(data, size);
  RoundTrip<wbc::supervisor_status_t>(data, size);
  RoundTrip<wbc::bridge_status_t>(data, size);
  RoundTrip<wbc::plan_check_t>(data, size);
  RoundTrip<wbc::wrench_t>(data, size);
  return 0;
}
