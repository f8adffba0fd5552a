// The built-in balance metrics, each an accumulator over the rows in time order (constant memory).
// Integrals use the rectangle rule over the tape's steps (row k holds over [t_k, t_{k+1}), exact
// for the zero-order-held force), summed in row order. The order here is the order of
// metrics.json.
#include <algorithm>
#include <cmath>
#include <limits>

#include "cartpole/metrics/metric_registry.h"

namespace cartpole {
namespace {

using RowValue = std::function<double(const Tape&, size_t)>;

double theta(const Tape& tape, size_t k) { return tape.true_state[k].theta; }

// max(0, max_k f(k)).
class Peak final : public MetricAccumulator {
 public:
  explicit Peak(RowValue f) : f_(std::move(f)) {}
  void add(const Tape& rows, size_t k) override { best_ = std::max(best_, f_(rows, k)); }
  std::optional<double> value() const override { return best_; }

 private:
  RowValue f_;
  double best_ = 0.0;
};

// Σ f(k)·(t_{k+1} − t_k) over the rows but the last.
class Integral final : public MetricAccumulator {
 public:
  explicit Integral(RowValue f) : f_(std::move(f)) {}
  void add(const Tape& rows, size_t k) override {
    const double t = rows.t[k];
    if (started_) sum_ += previous_ * (t - t_previous_);
    previous_ = f_(rows, k);
    t_previous_ = t;
    started_ = true;
  }
  std::optional<double> value() const override { return sum_; }

 private:
  RowValue f_;
  bool started_ = false;
  double previous_ = 0.0, t_previous_ = 0.0, sum_ = 0.0;
};

// f at the last row.
class Final final : public MetricAccumulator {
 public:
  explicit Final(RowValue f) : f_(std::move(f)) {}
  void add(const Tape& rows, size_t k) override { last_ = f_(rows, k); }
  std::optional<double> value() const override { return last_; }

 private:
  RowValue f_;
  std::optional<double> last_;
};

// sqrt((1/T) ∫θ² dt); |θ₀| for a run of one row.
class ThetaRms final : public MetricAccumulator {
 public:
  ThetaRms() : ise_([](const Tape& r, size_t k) { return theta(r, k) * theta(r, k); }) {}
  void add(const Tape& rows, size_t k) override {
    if (!started_) {
      t_first_ = rows.t[k];
      theta_first_ = theta(rows, k);
      started_ = true;
    }
    t_last_ = rows.t[k];
    ise_.add(rows, k);
  }
  std::optional<double> value() const override {
    const double duration = t_last_ - t_first_;
    return duration > 0.0 ? std::sqrt(*ise_.value() / duration) : std::abs(theta_first_);
  }

 private:
  Integral ise_;
  bool started_ = false;
  double t_first_ = 0.0, t_last_ = 0.0, theta_first_ = 0.0;
};

// The largest excursion opposite in sign to θ₀ (to the first non-zero θ if θ₀ = 0).
class ThetaUndershoot final : public MetricAccumulator {
 public:
  void add(const Tape& rows, size_t k) override {
    const double t = theta(rows, k);
    if (!started_) {
      reference_sign_ = t > 0 ? 1.0 : t < 0 ? -1.0 : 0.0;
      started_ = true;
    }
    if (reference_sign_ == 0.0 && t != 0.0) reference_sign_ = t > 0 ? 1.0 : -1.0;
    undershoot_ = std::max(undershoot_, -reference_sign_ * t);
  }
  std::optional<double> value() const override { return undershoot_; }

 private:
  bool started_ = false;
  double reference_sign_ = 0.0, undershoot_ = 0.0;
};

class Settling final : public MetricAccumulator {
 public:
  explicit Settling(double band) : within_(band) {}
  void add(const Tape& rows, size_t k) override { within_.add(rows.t[k], theta(rows, k)); }
  std::optional<double> value() const override { return within_.value(); }

 private:
  StayWithinBand within_;
};

class Constant final : public MetricAccumulator {
 public:
  explicit Constant(std::optional<double> v) : v_(v) {}
  void add(const Tape&, size_t) override {}
  std::optional<double> value() const override { return v_; }

 private:
  std::optional<double> v_;
};

// The peak of a controller channel; none when the controller has no such channel.
class ChannelPeak final : public MetricAccumulator {
 public:
  explicit ChannelPeak(int column) : column_(column) {}
  void add(const Tape& rows, size_t k) override {
    if (column_ >= 0) peak_ = std::max(peak_, rows.controller(k, static_cast<size_t>(column_)));
    any_ = true;
  }
  std::optional<double> value() const override {
    if (column_ < 0 || !any_) return std::nullopt;
    return peak_;
  }

 private:
  int column_;
  bool any_ = false;
  double peak_ = -std::numeric_limits<double>::infinity();
};

template <class A>
MetricDefinition metric(std::string name, std::string unit, std::string definition, RowValue f) {
  return {std::move(name), std::move(unit), std::move(definition),
          [f](const Tape&, const MetricContext&) -> std::unique_ptr<MetricAccumulator> { return std::make_unique<A>(f); }};
}

template <class A>
MetricDefinition stateful(std::string name, std::string unit, std::string definition) {
  return {std::move(name), std::move(unit), std::move(definition),
          [](const Tape&, const MetricContext&) -> std::unique_ptr<MetricAccumulator> { return std::make_unique<A>(); }};
}

// A metric that is never negative (a magnitude, a time, an integral of a square or of |.|).
MetricDefinition never_negative(MetricDefinition definition) {
  definition.least = 0.0;
  return definition;
}

void register_builtin_metrics(MetricRegistry& r) {
  const RowValue abs_theta = [](const Tape& t, size_t k) { return std::abs(theta(t, k)); };
  r.add(never_negative(metric<Peak>("theta_peak_abs", "rad", "max |θ| over the run (includes θ₀)", abs_theta)));
  r.add(never_negative(stateful<ThetaUndershoot>(
      "theta_undershoot", "rad", "largest excursion opposite in sign to θ₀ (to the first non-zero θ if θ₀ = 0)")));
  r.add(never_negative(stateful<ThetaRms>("theta_rms", "rad", "sqrt((1/T) ∫θ² dt)")));
  r.add(never_negative(metric<Integral>("theta_iae", "rad*s", "∫|θ| dt", abs_theta)));
  r.add(never_negative(metric<Integral>("theta_ise", "rad^2*s", "∫θ² dt",
                                        [](const Tape& t, size_t k) { return theta(t, k) * theta(t, k); })));
  r.add(never_negative(metric<Integral>("theta_itae", "rad*s^2", "∫t|θ| dt",
                                        [](const Tape& t, size_t k) { return t.t[k] * std::abs(theta(t, k)); })));
  r.add(never_negative(
      {"settling_time", "s",
       "first time after which |θ| stays within settling_band; null if never, or if the run ended early",
       [](const Tape&, const MetricContext& context) -> std::unique_ptr<MetricAccumulator> {
         return std::make_unique<Settling>(context.settling_band);
       }}));
  r.add(never_negative(
      {"settling_band", "rad", "the band of settling_time and the recovery times (metrics.settling_band)",
       [](const Tape&, const MetricContext& context) -> std::unique_ptr<MetricAccumulator> {
         return std::make_unique<Constant>(context.settling_band);
       }}));
  r.add(never_negative(metric<Peak>("force_max_abs", "N", "max |F| of the applied force",
                                    [](const Tape& t, size_t k) { return std::abs(t.force_applied[k]); })));
  const RowValue force_squared = [](const Tape& t, size_t k) { return t.force_applied[k] * t.force_applied[k]; };
  r.add(never_negative(
      metric<Integral>("force_sq_integral", "N^2*s", "∫F² dt of the applied force (= ∫u² dt)", force_squared)));
  const RowValue limiting = [](const Tape& t, size_t k) { return t.actuator_limiting[k] != 0 ? 1.0 : 0.0; };
  r.add(never_negative(
      metric<Integral>("saturation_time", "s", "total time the actuator's force or rate limit acted", limiting)));
  r.add(metric<Final>("cart_x_final", "m", "cart position at the end", [](const Tape& t, size_t k) { return t.true_state[k].x; }));
  r.add(metric<Final>("cart_x_dot_final", "m/s", "cart velocity at the end",
                      [](const Tape& t, size_t k) { return t.true_state[k].x_dot; }));
  r.add(never_negative(metric<Peak>("cart_x_max_abs", "m", "max |x| over the run",
                                    [](const Tape& t, size_t k) { return std::abs(t.true_state[k].x); })));
  // The adaptive robust gain of (23): whether it stays bounded under noise is what the robust
  // adaptation options are judged by (docs/controller-extensions.md).
  r.add({"eta_hat_peak", "rad/s^2", "max of the controller channel eta_hat (PCT-RBFN's η̂); null for controllers without it",
         [](const Tape& layout, const MetricContext&) -> std::unique_ptr<MetricAccumulator> {
           return std::make_unique<ChannelPeak>(layout.controller_channel("eta_hat"));
         }});
}

}  // namespace

void StayWithinBand::add(double t, double theta_value) {
  if (!started_) {
    t_from_ = t;
    started_ = true;
  }
  if (std::abs(theta_value) > band_) {
    saw_outside_ = true;
    last_outside_ = true;
  } else if (last_outside_) {
    settled_at_ = t - t_from_;  // the row after the latest one outside
    last_outside_ = false;
  }
}

std::optional<double> StayWithinBand::value() const {
  if (!started_ || last_outside_) return std::nullopt;
  return saw_outside_ ? settled_at_ : 0.0;
}

MetricRegistry& metric_registry() {
  static MetricRegistry registry = [] {
    MetricRegistry r("metric");
    register_builtin_metrics(r);
    return r;
  }();
  return registry;
}

}  // namespace cartpole
