// A minimal closed loop for the controller tests (the simulator proper lives elsewhere): the
// controller runs every control period on ideal sensors (SensedState = true state at the control
// instant), its force is held (zero-order hold) over the plant steps until the next update, and
// an optional pole torque disturbance is applied per plant step. Also the metrics of the
// reference table of controller.md, computed from the recorded samples.
#pragma once

#include <functional>
#include <vector>

#include "cartpole/controllers/controller.h"
#include "cartpole/plant/plant.h"

namespace cartpole::testing {

struct ClosedLoopOptions {
  double duration = 20.0;     // s
  double control_period = 1e-3;  // s, an integer multiple of the plant's dt
  JointState initial{0.0, 0.0, 0.2, 0.0};
  // Pole joint torque [N m] applied during the plant step that starts at time t.
  std::function<double(double t)> pole_torque;
};

struct ClosedLoopSample {
  double t = 0.0;
  JointState state;              // true = sensed state at t
  double force = 0.0;            // F [N] held over [t, t + control_period)
  std::vector<double> channels;  // controller telemetry after the update at t
};

struct ClosedLoopRun {
  std::vector<ClosedLoopSample> samples;  // one per control instant in [0, duration)
  double control_period = 0.0;
  JointState final_state;  // at t = duration
};

// Throws whatever the controller throws (ControllerFault) with the samples so far discarded.
ClosedLoopRun run_closed_loop(Controller& controller, Plant& plant, const ClosedLoopOptions& options);

// The paper's case-2 disturbance: phi = 10 rad/s^2 on 2.5-7.5 s and 12.5-17.5 s, as the pole
// torque tau = phi m l^2 (4/3 - m/(M+m)) of the Table 1 plant (controller.md).
double paper_case2_pole_torque(double t);

// Metrics of controller.md's reference table. Integrals are sums over the control samples times
// the control period (exact for the held force).
struct ClosedLoopMetrics {
  double undershoot = 0.0;  // rad, largest excursion opposite to theta0
  double undershoot_time = 0.0;  // s
  double rms_theta = 0.0;   // rad
  double iae_theta = 0.0;   // rad s
  double ise_theta = 0.0;   // rad^2 s
  double max_abs_u = 0.0;   // N (|u| = |F|)
  double integral_u_squared = 0.0;  // N^2 s
  double final_x = 0.0;     // m
  double final_x_dot = 0.0; // m/s
};
ClosedLoopMetrics closed_loop_metrics(const ClosedLoopRun& run);
// max |theta| over samples with t in [t0, t1).
double peak_abs_theta(const ClosedLoopRun& run, double t0, double t1);

}  // namespace cartpole::testing
