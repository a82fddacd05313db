#include "policy/lti.hpp"

#include <cassert>

namespace ergopark::policy {

LtiPolicy::LtiPolicy(std::vector<control::Controller> controllers) : controllers_(std::move(controllers)) {
  for (const auto& c : controllers_) {
    offset_.push_back(total_);
    total_ += c.nstates();
  }
}

void LtiPolicy::act(std::size_t /*k*/, const Inputs& in, std::span<const double> x, std::span<double> x_next,
                    std::span<double> offer) const {
  assert(offer.size() == controllers_.size() + 1);
  for (std::size_t j = 0; j < controllers_.size(); ++j) {
    const std::size_t n = controllers_[j].nstates();
    offer[j] = controllers_[j].step(x.subspan(offset_[j], n), in.error[j], x_next.subspan(offset_[j], n));
  }
}

std::string LtiPolicy::describe() const { return "each suburb's own controller on its error (LTI)"; }

}  // namespace ergopark::policy
