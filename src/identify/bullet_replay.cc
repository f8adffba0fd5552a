#include "src/identify/bullet_replay.h"

#include <cmath>

#include "src/plant/bullet_plant.h"

namespace cartpole::identify {

ReplayError replay_on_bullet(const ModelDescription& model, const ExperimentLog& log, size_t log_index,
                             const std::vector<Segment>& segments, double gravity, double gain, double theta_offset,
                             int delay_steps, double horizon) {
  BulletPlantConfig config;
  config.dt = log.physics_step();
  config.gravity_W = Eigen::Vector3d(0.0, 0.0, -gravity);
  // The integrator of the shipped scenarios; the semi-implicit one is first order.
  config.integrator = BulletIntegrator::rk4;
  BulletPlant plant(model, config);
  const size_t horizon_samples = static_cast<size_t>(std::llround(horizon / log.sample_interval)) + 1;
  ReplayError error;
  error.horizon = static_cast<double>(horizon_samples - 1) * log.sample_interval;
  double sum_x = 0.0, sum_theta = 0.0;
  size_t n = 0;
  for (const Segment& s : segments) {
    if (s.log != log_index) continue;
    const size_t end = std::min(log.samples(), s.first + horizon_samples);
    plant.set_state(JointState{s.state[0], s.state[2], s.state[1], s.state[3]});
    long long step = static_cast<long long>(s.first) * log.substeps;
    for (size_t k = s.first; k < end; ++k) {
      const JointState q = plant.state();
      const double dx = log.x[k] - q.x, dtheta = log.theta[k] - theta_offset - q.theta;
      sum_x += dx * dx;
      sum_theta += dtheta * dtheta;
      ++n;
      if (k + 1 == end) break;
      for (int sub = 0; sub < log.substeps; ++sub, ++step) {
        const long long delayed = step - delay_steps;
        PlantInput input;
        input.cart_force = gain * log.force[static_cast<size_t>(delayed < 0 ? 0 : delayed / log.substeps)];
        plant.step(input);
      }
    }
    ++error.windows;
  }
  if (n > 0) {
    error.rms_x = std::sqrt(sum_x / static_cast<double>(n));
    error.rms_theta = std::sqrt(sum_theta / static_cast<double>(n));
  }
  return error;
}

}  // namespace cartpole::identify
