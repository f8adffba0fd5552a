#include "render/frame_sampler.h"

#include <algorithm>
#include <cmath>

#include "cartpole/core/error.h"

namespace cartpole {

FrameSampler::FrameSampler(const Tape& tape, double fps) : tape_(tape), fps_(fps) {
  if (tape.rows() == 0) throw Error("video: the run's tape has no rows to render");
  const double duration = tape.t.back() - tape.t.front();
  frame_count_ = std::max(1L, std::lround(duration * fps));
}

FrameState FrameSampler::sample(long frame) {
  FrameState state;
  state.t = tape_.t.front() + static_cast<double>(frame) / fps_;
  const size_t last = tape_.rows() - 1;
  while (row_ < last && tape_.t[row_ + 1] <= state.t) ++row_;
  const JointState& a = tape_.true_state[row_];
  if (row_ < last && tape_.t[row_ + 1] > tape_.t[row_]) {
    const JointState& b = tape_.true_state[row_ + 1];
    const double s = std::clamp((state.t - tape_.t[row_]) / (tape_.t[row_ + 1] - tape_.t[row_]), 0.0, 1.0);
    state.q.x = a.x + s * (b.x - a.x);
    state.q.x_dot = a.x_dot + s * (b.x_dot - a.x_dot);
    state.q.theta = a.theta + s * (b.theta - a.theta);
    state.q.theta_dot = a.theta_dot + s * (b.theta_dot - a.theta_dot);
  } else {
    state.q = a;
  }
  state.cart_force = tape_.force_applied[row_];

  const size_t columns = tape_.disturbance_columns.size();
  state.disturbance_values.assign(columns, 0.0);
  const size_t first = std::min(next_unseen_, row_);
  for (size_t column = 0; column < columns; ++column) {
    double strongest = 0.0;
    for (size_t r = first; r <= row_; ++r) {
      const double v = tape_.disturbance(r, column);
      if (std::abs(v) > std::abs(strongest)) strongest = v;
    }
    state.disturbance_values[column] = strongest;
  }
  next_unseen_ = row_ + 1;
  return state;
}

}  // namespace cartpole
