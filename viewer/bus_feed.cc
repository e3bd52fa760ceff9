#include "viewer/bus_feed.h"

#include "lcmtypes/lcm_codec.h"

namespace wbc::viewer {

BusFeed::BusFeed(lcm::LCM* lcm, const std::string& prefix,
                 std::map<std::string, std::string> base_links)
    : lcm_(lcm), targets_(std::move(base_links)) {
  lcm->subscribe(prefix + "STATE", &BusFeed::OnState, this);
  lcm->subscribe(prefix + "STATUS", &BusFeed::OnStatus, this);
  lcm->subscribe(prefix + "REFERENCE", &BusFeed::OnReference, this);
}

void BusFeed::Poll() {
  while (lcm_->handleTimeout(0) > 0) {
  }
}

void BusFeed::OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  wbc::robot_state_t state;
  if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &state) != wbc::lcmtypes::DecodeStatus::kOk) {
    ++undecodable_;
    return;
  }
  state_ = std::move(state);
  has_state_ = true;
  ++states_;
}

void BusFeed::OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  wbc::controller_status_t status;
  if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &status) != wbc::lcmtypes::DecodeStatus::kOk) {
    ++undecodable_;
    return;
  }
  NoteTorqueLimits(status, &limits_);
  predicted_ = PredictedLoads(status);
}

void BusFeed::OnReference(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  wbc::task_reference_t reference;
  if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &reference) != wbc::lcmtypes::DecodeStatus::kOk) {
    ++undecodable_;
    return;
  }
  targets_.Note(reference);
}

}  // namespace wbc::viewer
